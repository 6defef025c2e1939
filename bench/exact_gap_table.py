#!/usr/bin/env python3
"""Markdown table of bench/exact_gap_bench CSVs (docs/benchmarks.md, "Exact optima and
certified gaps"): per n, proven optima, TOM's true and certified gaps, the root bound's
distance below the optimum, and the exact method's times.
Usage: exact_gap_table.py A.csv [B.csv ...]"""
import csv
import statistics as st
import sys


def main(paths):
    # Instances whose space has no plan (paired space, unbalanced split reach) are left out.
    rows = [r for p in paths for r in csv.DictReader(open(p)) if r["exact_status"] != "infeasible"]
    by = {}
    for r in rows:
        by.setdefault((r["space"], int(r["n"])), []).append(r)
    print("| space | n | seeds | optimum proven | TOM / optimum - 1: mean (max) | "
          "TOM's certified gap, bound of `tom --bound`: mean (max) | "
          "root bound below the optimum: mean (max) | exact wall s: median (max) | exact CPU s: median (max) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (space, n), rs in sorted(by.items()):
        proven = [r for r in rs if r["exact_status"] == "solved"]
        true_gap = [float(r["tom_gap_true"]) for r in rs if r["tom_gap_true"]]
        cert = [float(r["tom_cost"]) / float(r["tom_bound"]) - 1.0 for r in rs if r["tom_bound"]]
        below = [1.0 - float(r["tom_bound"]) / float(r["exact_cost"]) for r in proven]
        wall = [float(r["exact_time_s"]) for r in rs]
        cpu = [float(r["exact_cpu_s"]) for r in rs if r.get("exact_cpu_s")]

        def mm(v, pct=True):
            if not v:
                return "–"
            f = (lambda x: f"{100 * x:.1f} %") if pct else (lambda x: f"{x:.1f}")
            return f"{f(st.mean(v) if pct else st.median(v))} ({f(max(v))})"

        print(f"| {space} | {n} | {len(rs)} | {len(proven)}/{len(rs)} | {mm(true_gap)} | {mm(cert)} | "
              f"{mm(below)} | {mm(wall, False)} | {mm(cpu, False)} |")


if __name__ == "__main__":
    main(sys.argv[1:])
