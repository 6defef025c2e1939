#!/usr/bin/env python3
"""The command tours of README.md and docs/*.md, run and compared with what they show.

Every fenced block holding lines that start with "$ " is a tour: each such line (with
its "\\" continuation lines) is a command, and the lines after it up to the next command
are the output it shows. The commands of one markdown file run in order in one scratch
directory (so that a file written by one is there for the next), with examples/ and
scripts/ of the source tree linked in, build/bin/duet standing for the binary under
test and $PWD/build/python for the build's Python module. A command must exit 0 unless
its shown output says otherwise (an "exit N" comment: "$ cmd    # exit 1"). Its output
(stdout and stderr together) must match the shown lines, where

  - a line "..." (any indentation) stands for any number of lines, and
  - text matched by a block's masks is not compared: a comment
    <!-- tour-mask: REGEX --> before the block (one per mask, Python syntax) names
    what varies from run to run, such as times in seconds.

A command with no output shown is run and its exit status checked only.

    check_tours.py SOURCE_DIR DUET_BINARY [BUILD_DIR]
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```")
MASK = re.compile(r"^<!--\s*tour-mask:\s*(.*?)\s*-->\s*$")
EXIT = re.compile(r"#\s*exit\s+(\d+)\s*$")


def tours(text):
    """(first line number, masks, [(command, expected exit, [shown lines])]) per block."""
    lines = text.splitlines()
    masks, out, i = [], [], 0
    while i < len(lines):
        m = MASK.match(lines[i])
        if m:
            masks.append(m.group(1))
            i += 1
            continue
        if not FENCE.match(lines[i]):
            if lines[i].strip():
                masks = []
            i += 1
            continue
        start = i + 1
        j = start
        while j < len(lines) and not FENCE.match(lines[j]):
            j += 1
        block = lines[start:j]
        i = j + 1
        if not any(l.startswith("$ ") for l in block):
            masks = []
            continue
        commands, k = [], 0
        while k < len(block):
            line = block[k]
            if line.startswith("$ "):
                cmd = line[2:]
                while cmd.endswith("\\") and k + 1 < len(block):
                    k += 1
                    cmd = cmd[:-1] + " " + block[k].strip()
                m = EXIT.search(cmd)
                commands.append([cmd, int(m.group(1)) if m else 0, []])
            elif commands:
                commands[-1][2].append(line)
            k += 1
        out.append((start, masks, commands))
        masks = []
    return out


def matches(shown, got, masks):
    def norm(line):
        for m in masks:
            line = re.sub(m, "<masked>", line)
        return line.rstrip()

    shown = [norm(l) for l in shown]
    got = [norm(l) for l in got]
    while shown and not shown[-1]:
        shown.pop()
    while got and not got[-1]:
        got.pop()

    def rec(a, b):
        if a == len(shown):
            return b == len(got)
        if shown[a].strip() == "...":
            return any(rec(a + 1, c) for c in range(b, len(got) + 1))
        return b < len(got) and shown[a] == got[b] and rec(a + 1, b + 1)

    return rec(0, 0)


def main():
    source = pathlib.Path(sys.argv[1]).resolve()
    binary = pathlib.Path(sys.argv[2]).resolve()
    build = pathlib.Path(sys.argv[3]).resolve() if len(sys.argv) > 3 else binary.parent.parent
    files = [source / "README.md"] + sorted((source / "docs").glob("*.md"))
    failures, ran = [], 0
    for md in files:
        found = tours(md.read_text())
        if not found:
            continue
        with tempfile.TemporaryDirectory(prefix="duet-tour-") as tmp:
            for name in ("examples", "scripts"):
                os.symlink(source / name, pathlib.Path(tmp) / name)
            env = dict(os.environ)
            env.pop("CI", None)
            for line_no, masks, commands in found:
                for cmd, want_exit, shown in commands:
                    where = f"{md.relative_to(source)}:{line_no}: $ {cmd}"
                    run = cmd.replace("build/bin/duet", str(binary))
                    run = run.replace("$PWD/build/python", str(build / "python"))
                    if run.startswith("export "):
                        key, _, value = run[len("export "):].partition("=")
                        env[key.strip()] = value.strip()
                        continue
                    if "import duet" in run and not (build / "python").is_dir():
                        print(f"skipped (no Python module in this build): {where}")
                        continue
                    ran += 1
                    p = subprocess.run(["bash", "-c", run], cwd=tmp, env=env, stdout=subprocess.PIPE,
                                       stderr=subprocess.STDOUT, text=True, timeout=600)
                    got = p.stdout.splitlines()
                    if p.returncode != want_exit:
                        failures.append(f"{where}\n  exit {p.returncode}, expected {want_exit}\n  "
                                        + "\n  ".join(got[-20:]))
                    elif shown and not matches(shown, got, masks):
                        failures.append(f"{where}\n  shown:\n    " + "\n    ".join(shown) +
                                        "\n  got:\n    " + "\n    ".join(got))
    for f in failures:
        print("FAIL", f, file=sys.stderr)
    print(f"check_tours: {ran} commands run, {len(failures)} failed")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
