#!/usr/bin/env bash
# Install the build tree into a temporary prefix, then build the consumer project of
# consumer/ against it twice, with CMake (find_package(duet)) and with pkg-config, and
# solve examples/picker-6.json with each; both must print the cost `duet solve` prints.
#   run.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"; src="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
test -x "$prefix/bin/duet"
test -f "$prefix/lib/cmake/duet/duetConfig.cmake"
test -f "$prefix/lib/pkgconfig/duet.pc"
test -f "$prefix/include/duet/duet.h"
example="$src/examples/picker-6.json"
want="$("$prefix/bin/duet" solve "$example" --method tom --json | /usr/bin/python3 -c 'import json,sys; print("%.6f" % json.load(sys.stdin)["cost"])')"

cmake -S "$src/tests/install/consumer" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/cmake-build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
got="$("$work/cmake-build/consumer" "$example")"
echo "cmake consumer: $got (duet solve: $want)"
[ "$got" = "solved $want valid" ]

flags="$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs --static duet)"
# shellcheck disable=SC2086
g++ -O1 "$src/tests/install/consumer/main.cpp" -o "$work/pc-consumer" $flags
got="$("$work/pc-consumer" "$example")"
echo "pkg-config consumer: $got"
[ "$got" = "solved $want valid" ]
echo "install consumer: OK"
