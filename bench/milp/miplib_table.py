#!/usr/bin/python3
"""Turns a bench/milp/run_peers.sh CSV into the markdown of docs/benchmarks.md.

A run counts as solved when the solver reports optimal and its objective is
within 1e-6 (relative, at least 1e-6 absolute) of the manifest optimum.
Unsolved runs count as the time limit in the shifted geometric mean
(shift 10 s), reported as a ratio to CBC. An unsolved cell shows the status
and, when the solver reported both an incumbent and a bound, the final gap
|objective - bound| / max(|objective|, 1e-9); a run that claims optimal with
an objective off the manifest optimum is shown as WRONG.

Usage: bench/milp/miplib_table.py results.csv
"""
import csv
import math
import sys


def unsolved(r):
    """Status (and final gap when known) of a run that did not solve."""
    if r["status"] == "optimal":
        return f"WRONG {r['objective']}"
    try:
        obj, bound = float(r["objective"]), float(r["bound"])
    except ValueError:
        return r["status"]
    gap = abs(obj - bound) / max(abs(obj), 1e-9)
    return f"{r['status']}, gap {100.0 * gap:.2f}%"


def main(path):
    rows = list(csv.DictReader(open(path)))
    solvers = []
    for r in rows:
        if r["solver"] not in solvers:
            solvers.append(r["solver"])
    limit = float(rows[0]["limit_s"]) if rows else 300.0
    table = {}
    for r in rows:
        opt = float(r["optimum"])
        ok = False
        if r["status"] == "optimal" and r["objective"]:
            ok = abs(float(r["objective"]) - opt) <= 1e-6 * max(1.0, abs(opt))
        t = float(r["time_s"]) if ok else limit
        table.setdefault(r["instance"], {})[r["solver"]] = (ok, t, r)
    print(f"Run: {rows[0]['version']} on {rows[0]['host']}, {rows[0]['date']}, limit {limit:g} s per instance.\n")
    print("| solver | solved | shifted geo. mean (s, shift 10) | ratio to CBC |")
    print("|---|---:|---:|---:|")
    sgm = {}
    for s in solvers:
        ts = [table[i][s][1] for i in table if s in table[i]]
        sgm[s] = math.exp(sum(math.log(t + 10.0) for t in ts) / len(ts)) - 10.0 if ts else float("nan")
    for s in solvers:
        solved = sum(1 for i in table if s in table[i] and table[i][s][0])
        ratio = sgm[s] / sgm["cbc"] if "cbc" in sgm and sgm["cbc"] > 0 else float("nan")
        print(f"| {s} | {solved} / {len(table)} | {sgm[s]:.2f} | {ratio:.2f} |")
    print()
    print("| instance | " + " | ".join(solvers) + " |")
    print("|---|" + "---:|" * len(solvers))
    for i in table:
        cells = []
        for s in solvers:
            if s not in table[i]:
                cells.append("-")
                continue
            ok, t, r = table[i][s]
            cells.append(f"{float(r['time_s']):.1f}" if ok else f"({unsolved(r)})")
        print(f"| {i} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
