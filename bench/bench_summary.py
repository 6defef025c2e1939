#!/usr/bin/python3
"""Markdown tables of a merged `duet bench` CSV (docs/results.md).

Usage: bench_summary.py MERGED.csv

Per figure, domain, evaluation and method, against n: successes / runs, the mean of
cost / best_cost over the successful runs (best_cost: the least cost any method's
checked, solved plan reached on that instance), and the mean wall time of the runs.
Fig. 5: mean and 10 / 90 % quantiles of the ratio per n. Fig. 9: mean smoothing gain
(% of the synchronous duration, and seconds) and mean smoothing time.
"""
import csv
import sys
from collections import defaultdict

from bench_stats import num, quantile as q


def main():
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    figs = defaultdict(list)
    for r in rows:
        figs[(int(r["figure"]), r["domain"])].append(r)
    for (fig, dom), sub in sorted(figs.items()):
        if fig == 5:
            print(f"\n**Fig. 5 ({dom})**: ratio of synchronous two-arm to single-arm transfer cost\n")
            print("| n | runs | random pairing mean [10 %, 90 %] | TOM pairing mean [10 %, 90 %] |")
            print("|---:|---:|---|---|")
            by = defaultdict(lambda: defaultdict(list))
            for r in sub:
                by[int(r["n"])][r["method"]].append(float(r["ratio"]))
            for n in sorted(by):
                cells = []
                for m in ("random-pairing", "tom-pairing"):
                    v = by[n][m]
                    cells.append(f"{sum(v)/len(v):.3f} [{q(v, .1):.3f}, {q(v, .9):.3f}]" if v else "-")
                print(f"| {n} | {len(by[n]['random-pairing'])} | {cells[0]} | {cells[1]} |")
            continue
        ns = sorted({int(r["n"]) for r in sub})
        for ev in ("single-shot", "lazy"):
            es = [r for r in sub if r["evaluation"] == ev]
            if not es:
                continue
            print(f"\n**Fig. {fig} ({dom}, {ev})**: successes/runs, mean cost / best cost, mean wall time (s)\n")
            print("| method | " + " | ".join(f"n = {n}" for n in ns) + " |")
            print("|---|" + "---|" * len(ns))
            methods = []
            for r in es:
                if r["method"] not in methods:
                    methods.append(r["method"])
            for m in methods:
                cells = []
                for n in ns:
                    c = [r for r in es if r["method"] == m and int(r["n"]) == n]
                    if not c:
                        cells.append("")
                        continue
                    ok = [r for r in c if r["success"] == "1"]
                    ratio = [num(r["cost"]) / num(r["best_cost"]) for r in ok
                             if num(r["cost"]) is not None and num(r["best_cost"])]
                    t = [num(r["time_s"]) for r in c if num(r["time_s"]) is not None]
                    skipped = all(r["status"] == "skipped" for r in c)
                    if skipped:
                        cells.append("skipped")
                        continue
                    cells.append(f"{len(ok)}/{len(c)}, "
                                 + (f"{sum(ratio)/len(ratio):.3f}" if ratio else "-")
                                 + f", {sum(t)/len(t):.2f}")
                print(f"| {m} | " + " | ".join(cells) + " |")
        if fig == 9:
            print(f"\n**Fig. 9 ({dom})**: smoothing: mean gain in % of the synchronous duration, mean seconds saved, "
                  "mean smoothing time (s)\n")
            print("| method | " + " | ".join(f"n = {n}" for n in ns) + " |")
            print("|---|" + "---|" * len(ns))
            for m in sorted({r["method"] for r in sub}):
                cells = []
                for n in ns:
                    c = [r for r in sub if r["method"] == m and int(r["n"]) == n
                         and num(r["smooth_improvement_pct"]) is not None]
                    if not c:
                        cells.append("-")
                        continue
                    g = [num(r["smooth_improvement_pct"]) for r in c]
                    saved = [num(r["duration_s"]) - num(r["smoothed_duration_s"]) for r in c]
                    t = [num(r["smooth_time_s"]) or 0.0 for r in c]
                    cells.append(f"{sum(g)/len(g):.1f} %, {sum(saved)/len(saved):.2f} s, {sum(t)/len(t):.2f} s")
                print(f"| {m} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
