#!/usr/bin/env bash
# Install the build into a temporary prefix and import the installed package from there
# (Debian's python3, PYTHONPATH=<prefix>/<python install dir>), away from the source tree.
# Usage: install_check.sh BUILD_DIR SOURCE_DIR PYTHON3 PYTHON_INSTALL_DIR
set -euo pipefail
build="$1" src="$2" py="$3" sub="$4"
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/$sub/duet/__init__.py"
cd "$prefix"
PYTHONPATH="$prefix/$sub" "$py" - "$src" "$prefix/$sub" <<'PY'
import os, sys
import duet
src, where = sys.argv[1], sys.argv[2]
assert os.path.dirname(duet.__file__) == os.path.join(where, "duet"), duet.__file__
r = duet.solve(os.path.join(src, "examples", "picker-6.json"), method="tom")
assert r.status == "solved" and r.valid, r
print("installed duet at", os.path.dirname(duet.__file__), "cost", r.cost)
PY
