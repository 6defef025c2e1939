#!/usr/bin/env bash
# Every C++ source and header of the tree is formatted as .clang-format says
# (clang-format --dry-run --Werror); prints the files that are not and exits 1.
# Fix them with:  clang-format -i $(git ls-files '*.cpp' '*.h')
#   check_format.sh SOURCE_DIR
set -euo pipefail
src="$1"
cd "$src"
command -v clang-format >/dev/null || { echo "clang-format is not installed (scripts/debian-packages.txt lists it)"; exit 1; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
else
  mapfile -t files < <(find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.h' \) -print)
fi
bad=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ "${#bad[@]}" -gt 0 ]; then
  echo "${#bad[@]} of ${#files[@]} files differ from .clang-format:"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "all ${#files[@]} C++ files follow .clang-format ($(clang-format --version))"
