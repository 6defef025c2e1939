#!/usr/bin/env python3
"""Every discovered Catch2 ctest entry must select at least one test case.

catch_discover_tests turns each TEST_CASE into a ctest entry that runs the test
executable with the case's name as a test spec. If a name and its spec disagree (a
`;` in the name splits it, an escaping slip, a case renamed after discovery), the entry
selects nothing, and Catch2 without `-w NoTests` then exits 0: a passing entry that
ran no test. This check asks ctest for every entry (ctest --show-only=json-v1), runs
each Catch2 entry's command with --list-test-names-only, and fails naming every entry
whose spec matches no test case, and every Catch2 entry discovered without -w NoTests.

    check_entries.py BUILD_DIR [CTEST]
"""
import concurrent.futures
import json
import os
import subprocess
import sys


def main() -> int:
    build = sys.argv[1]
    ctest = sys.argv[2] if len(sys.argv) > 2 else "ctest"
    shown = subprocess.run([ctest, "--show-only=json-v1"], cwd=build, check=True,
                           capture_output=True, text=True).stdout
    entries = []
    for test in json.loads(shown)["tests"]:
        command = test.get("command") or []
        if len(command) < 2 or not os.path.basename(command[0]).endswith("_tests"):
            continue
        if "--list-test-names-only" in command:
            continue
        entries.append((test["name"], command))
    if not entries:
        print("check_entries: no Catch2 entries found", file=sys.stderr)
        return 1

    def listed(entry):
        name, command = entry
        # The entry's own spec and options, listing instead of running. Reporter
        # options (-r / --reporter / -o / --out) would hide the list; drop them.
        args, skip = [], False
        for a in command[1:]:
            if skip:
                skip = False
                continue
            if a in ("-r", "--reporter", "-o", "--out"):
                skip = True
                continue
            args.append(a)
        out = subprocess.run([command[0], *args, "--list-test-names-only"], capture_output=True,
                             text=True)
        names = [line for line in out.stdout.splitlines() if line.strip()]
        return name, command, len(names)

    # The check itself must be able to fail: a spec that names no test case lists nothing.
    probe = subprocess.run([entries[0][1][0], "duet: no such test case", "--list-test-names-only"],
                           capture_output=True, text=True).stdout
    if probe.strip():
        print("check_entries: a spec naming no test case still listed some", file=sys.stderr)
        return 1

    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=int(os.environ.get("JOBS", "2"))) as pool:
        for name, command, count in pool.map(listed, entries):
            if count == 0:
                failures.append(f"{name}: its spec selects no test case")
            if "NoTests" not in command:
                failures.append(f"{name}: discovered without -w NoTests")
    for f in failures:
        print("check_entries:", f, file=sys.stderr)
    print(f"check_entries: {len(entries)} Catch2 entries, {len(failures)} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
