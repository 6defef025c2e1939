#!/usr/bin/env python3
"""Summarise duet_bench_smoothing CSV files as a Markdown table (docs/smoothing.md).

Usage: smoothing_table.py FILE.csv...   One row per (domain, n): means over the seeds of
the synchronous, diagram and refined durations, the improvement (%), the lower bound
max_k T_k, the diagram and refine times (mean and max), the instances where the
refinement was accepted, and the checker's verdicts.
"""
import csv
import sys
from collections import defaultdict

rows = defaultdict(list)
for path in sys.argv[1:]:
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows[(r["domain"], int(r["n"]))].append(r)

print("| domain | n | seeds | synchronous (s) | diagram (s) | refined (s) | improvement (%) | at lower bound | "
      "diagram time (s) mean / max | refine time (s) mean / max | total time (s) mean / max | refined shorter | checker |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for (domain, n), rs in sorted(rows.items()):
    def mean(key):
        return sum(float(r[key]) for r in rs) / len(rs)
    def most(key):
        return max(float(r[key]) for r in rs)
    best = [min(float(r["diagram_duration_s"]), float(r["refined_duration_s"])) for r in rs]
    at_bound = sum(1 for b, r in zip(best, rs) if b <= float(r["lower_bound_s"]) * (1 + 1e-9))
    refined = sum(1 for r in rs if float(r["refined_duration_s"]) < float(r["diagram_duration_s"]) - 1e-9)
    valid = sum(1 for r in rs if r["check"] == "valid")
    print(f"| {domain} | {n} | {len(rs)} | {mean('synchronous_duration_s'):.3f} | {mean('diagram_duration_s'):.3f} | "
          f"{mean('refined_duration_s'):.3f} | {mean('improvement_pct'):.1f} | {at_bound}/{len(rs)} | "
          f"{mean('diagram_time_s'):.3f} / {most('diagram_time_s'):.3f} | {mean('refine_time_s'):.3f} / {most('refine_time_s'):.3f} | "
          f"{mean('total_time_s'):.3f} / {most('total_time_s'):.3f} | "
          f"{refined}/{len(rs)} | {valid}/{len(rs)} valid |")
