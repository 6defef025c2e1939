#!/usr/bin/env python3
"""Picker-domain method comparison (the table in docs/benchmarks.md): for n = 8, 16, 24
objects, 10 instances each (seeds 1..10), arm radius 0.02, 2 obstacles:

    duet generate picker --objects n --seed s --radius 0.02 --obstacles 2
    duet compare P --methods tom,lazy-tom,random,single --planner PL --time-limit 60 --csv C   (PL: --planner, default fast)

and tabulates, per n, the mean cost of each method, its mean ratio to TOM's cost on the
same instance, and the mean time split into the combinatorial part (matching, tours,
search) and motion planning (planner queries), as duet compare --csv reports them.
Rows are written to bench/out/picker_compare.csv (one per instance and method); the
Markdown table goes to stdout.

Usage: bench/picker_compare.py [--duet build/bin/duet] [--out bench/out/picker_compare.csv]
Run niced, one at a time.
"""
import argparse
import csv
import io
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

METHODS = ["tom", "lazy-tom", "random", "single"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duet", default="build/bin/duet")
    ap.add_argument("--out", default="bench/out/picker_compare.csv")
    ap.add_argument("--planner", default="fast", help="duet --planner value (fast, fast-only, drrt, straight)")
    ap.add_argument("--limit", type=float, default=60.0)
    a = ap.parse_args()
    duet = os.path.abspath(a.duet)
    version = subprocess.run([duet, "--version"], capture_output=True, text=True).stdout.strip()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    version += f" (git {commit or 'unknown'})"
    work = tempfile.mkdtemp(prefix="picker_compare_")
    rows = []
    for n in (8, 16, 24):
        for s in range(1, 11):
            prob = os.path.join(work, f"n{n}-s{s}.json")
            out = os.path.join(work, f"n{n}-s{s}.csv")
            subprocess.run([duet, "generate", "picker", "--objects", str(n), "--seed", str(s), "--radius", "0.02",
                            "--obstacles", "2", "--out", prob], check=True)
            subprocess.run([duet, "--quiet", "compare", prob, "--methods", ",".join(METHODS), "--planner", a.planner,
                            "--time-limit", str(a.limit), "--csv", out], check=True, capture_output=True)
            with open(out) as f:
                text = "".join(l for l in f if not l.startswith("#"))
            for r in csv.DictReader(io.StringIO(text)):
                r.update(objects=n, seed=s)
                rows.append(r)
            print(f"n={n} seed={s} done", file=sys.stderr, flush=True)
    fields = ["objects", "seed", "method", "status", "cost", "ratio", "planner_queries", "combinatorial_time_s",
              "planning_time_s", "check"]
    tmp = a.out + ".tmp"
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(tmp, "w", newline="") as f:
        f.write(f"# duet picker compare; {version}; host {platform.node()}; limit {a.limit} s; planner {a.planner}; radius 0.02; "
                f"2 obstacles; {time.strftime('%Y-%m-%d %H:%M:%S')}\n")
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, a.out)

    print("| n | method | solved & checked | mean cost | mean cost / TOM | mean queries | comb. [ms] | planning [ms] |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|")
    for n in (8, 16, 24):
        tom = {r["seed"]: float(r["cost"]) for r in rows if r["objects"] == n and r["method"] == "tom"
               and r["status"] == "solved"}
        for m in METHODS:
            sel = [r for r in rows if r["objects"] == n and r["method"] == m]
            ok = [r for r in sel if r["status"] == "solved" and r["check"] == "ok"]
            cost = statistics.mean(float(r["cost"]) for r in ok) if ok else float("nan")
            rel = [float(r["cost"]) / tom[r["seed"]] for r in ok if r["seed"] in tom]
            print(f"| {n} | {m} | {len(ok)}/{len(sel)} | {cost:.3f} | {statistics.mean(rel):.3f} | "
                  f"{statistics.mean(float(r['planner_queries']) for r in sel):.0f} | "
                  f"{1000 * statistics.mean(float(r['combinatorial_time_s']) for r in sel):.1f} | "
                  f"{1000 * statistics.mean(float(r['planning_time_s']) for r in sel):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
