#!/usr/bin/env python3
"""Table of `duet_bench_kuka_oracle PROBLEM --modes --csv FILE` (docs/drrt.md, "Modes").

usage: kuka_modes_table.py CSV [CSV ...]

Per dRRT* variant: queries planned, cost max(length0, length1) against the best known
(the minimum over the variants of the same query), time to the first solution, query
times. Queries are told apart by file and name.
"""
import csv
import statistics
import sys
from collections import defaultdict

rows = []
for f in sys.argv[1:]:
    for r in csv.DictReader(open(f)):
        r["key"] = f + ":" + r["query"]
        rows.append(r)
best = defaultdict(lambda: float("inf"))
for r in rows:
    if r["status"] == "planned":
        best[r["key"]] = min(best[r["key"]], max(float(r["length0"]), float(r["length1"])))
variants = []
for r in rows:
    if r["variant"] not in variants:
        variants.append(r["variant"])
print("| variant | planned | mean / max cost ratio to best known | > 1 % | first solution: median / max [s] "
      "| query time: total / max [s] | converged |")
print("|---|---:|---:|---:|---:|---:|---:|")
for v in variants:
    rs = [r for r in rows if r["variant"] == v]
    ok = [r for r in rs if r["status"] == "planned"]
    ratios = [max(float(r["length0"]), float(r["length1"])) / best[r["key"]] for r in ok]
    first = [float(r["first_solution_s"]) for r in ok if float(r["first_solution_s"]) >= 0]
    times = [float(r["time_s"]) for r in rs]
    print(f"| {v} | {len(ok)} / {len(rs)} | {statistics.mean(ratios):.4f} / {max(ratios):.4f} | "
          f"{sum(x > 1.01 for x in ratios)} | {statistics.median(first):.4f} / {max(first):.3f} | "
          f"{sum(times):.2f} / {max(times):.3f} | {sum(r['converged'] == '1' for r in rs)} |")
