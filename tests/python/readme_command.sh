#!/usr/bin/env bash
# The README's Python sentence run exactly as written (from the repository root, after
# `export PYTHONPATH=$PWD/build/python`), its output compared with `duet solve --json`.
# Usage: readme_command.sh SOURCE_DIR BUILD_DIR DUET_CLI
set -euo pipefail
src="$1" build="$2" cli="$3"
cd "$src"
command=$(grep -o "python3 -c \"import duet; print(duet.solve(duet.read_problem('examples/picker-6.json'), method='tom').cost)\"" README.md | head -n 1)
if [ -z "$command" ]; then echo "the README has no such python3 command" >&2; exit 1; fi
grep -q 'export PYTHONPATH=\$PWD/build/python' README.md || { echo "the README does not export PYTHONPATH" >&2; exit 1; }
# The README's build tree is build/; a test build elsewhere stands in for it.
export PYTHONPATH="$build/python"
got=$(eval "$command")
want=$("$cli" solve examples/picker-6.json --method tom --json | /usr/bin/python3 -c "import json, sys; print(repr(json.load(sys.stdin)['cost']))")
echo "python3: $got, duet solve: $want"
[ "$got" = "$want" ]
