#!/usr/bin/env python3
"""Tables and anytime curve of `duet_bench_drrt --modes` (docs/drrt.md, "Modes").

usage: drrt_modes_table.py MODES_CSV [--reference docs/benchmarks-drrt.csv] [--svg OUT.svg]

The best known cost of a query is the minimum over every valid run in MODES_CSV and the
best_long column of the reference CSV (the same 100 queries, best of 11 long runs).
"""
import argparse
import csv
import math
import statistics
from collections import defaultdict

TIMES = [0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--reference", default=None)
    ap.add_argument("--svg", default=None)
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.csv)))
    best = defaultdict(lambda: math.inf)
    for r in rows:
        if r["ok"] == "1" and r["valid"] == "1":
            best[r["query"]] = min(best[r["query"]], float(r["cost"]))
    if a.reference:
        for r in csv.DictReader(open(a.reference)):
            if float(r["best_long"]) > 0:
                best[r["query"]] = min(best[r["query"]], float(r["best_long"]))
    variants = []
    for r in rows:
        if r["variant"] not in variants:
            variants.append(r["variant"])
    print("| variant | planned (valid) | converged | mean / max cost ratio to best known | > 1 % | "
          "first solution: median / max [s] | query wall: mean / max [s] | informed / random / best-first "
          "expansions (mean) | vertices added per arm (mean) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    curves = {}
    for v in variants:
        rs = [r for r in rows if r["variant"] == v]
        ok = [r for r in rs if r["ok"] == "1" and r["valid"] == "1"]
        ratios = [float(r["cost"]) / best[r["query"]] for r in ok]
        first = [float(r["first_solution_s"]) for r in ok]
        wall = [float(r["wall_s"]) for r in rs]
        mean = lambda key: statistics.mean(float(r[key]) for r in rs)
        print(f"| {v} | {len(ok)} / {len(rs)} | {sum(r['converged'] == '1' for r in rs)} | "
              f"{statistics.mean(ratios):.4f} / {max(ratios):.4f} | {sum(x > 1.01 for x in ratios)} | "
              f"{statistics.median(first):.4f} / {max(first):.3f} | {statistics.mean(wall):.3f} / {max(wall):.3f} | "
              f"{mean('informed'):.0f} / {mean('random'):.0f} / {mean('best_first'):.0f} | "
              f"{(mean('added0') + mean('added1')) / 2:.0f} |")
        pts = []
        for t in TIMES:
            solved, rat = 0, []
            for r in rs:
                cost = None
                if r["improvements"]:
                    for item in r["improvements"].split(";"):
                        ts, c = item.split(":")
                        if float(ts) <= t:
                            cost = float(c)
                if cost is not None and r["valid"] == "1":
                    solved += 1
                    rat.append(cost / best[r["query"]])
            pts.append((t, solved, statistics.mean(rat) if rat else float("nan"), sum(x <= 1.01 for x in rat)))
        curves[v] = pts
    print()
    print("Anytime: queries solved by time t / within 1 % of the best known / mean cost ratio to the best "
          "known over the solved ones")
    print()
    print("| t [s] | " + " | ".join(variants) + " |")
    print("|---:|" + "---:|" * len(variants))
    for i, t in enumerate(TIMES):
        print(f"| {t:g} | " + " | ".join(f"{curves[v][i][1]} / {curves[v][i][3]} / {curves[v][i][2]:.4f}" for v in variants) + " |")
    if a.svg:
        open(a.svg, "w").write(svgPlot(curves, len(set(r["query"] for r in rows))))


COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]


def svgPlot(curves, n_queries):
    """Two panels (queries solved, mean cost ratio) against log time, as plain SVG."""
    W, H, L, R, T, B = 420, 300, 60, 15, 30, 45
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W}" height="{H + 40}" '
           f'font-family="sans-serif" font-size="11"><rect width="100%" height="100%" fill="white"/>']
    lx = [math.log10(t) for t in TIMES]
    panels = [("queries solved by time t", 0, n_queries, 1),
              ("queries within 1 % of the best known cost by time t", 0, n_queries, 3)]
    for k, (label, y0, y1, col) in enumerate(panels):
        ox = k * W
        X = lambda v: ox + L + (v - lx[0]) / (lx[-1] - lx[0]) * (W - L - R)
        Y = lambda v: T + (1 - (v - y0) / (y1 - y0)) * (H - T - B)
        out.append(f'<rect x="{ox + L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" stroke="black"/>')
        for t, x in zip(TIMES, lx):
            out.append(f'<line x1="{X(x):.1f}" y1="{T}" x2="{X(x):.1f}" y2="{H - B}" stroke="#ddd"/>')
            out.append(f'<text x="{X(x):.1f}" y="{H - B + 14}" text-anchor="middle">{t:g}</text>')
        for i in range(5):
            v = y0 + (y1 - y0) * i / 4
            out.append(f'<line x1="{ox + L}" y1="{Y(v):.1f}" x2="{ox + W - R}" y2="{Y(v):.1f}" stroke="#ddd"/>')
            out.append(f'<text x="{ox + L - 4}" y="{Y(v) + 4:.1f}" text-anchor="end">'
                       f'{v:.0f}</text>')
        out.append(f'<text x="{ox + (L + W - R) / 2}" y="{H - 12}" text-anchor="middle">'
                   f'wall time per query [s], log scale</text>')
        out.append(f'<text x="{ox + L}" y="{T - 10}">{label}</text>')
        for c, (v, pts) in enumerate(curves.items()):
            xy = [(X(x), Y(p[col])) for x, p in zip(lx, pts) if not math.isnan(p[col])]
            colour = COLOURS[c % len(COLOURS)]
            out.append('<polyline fill="none" stroke-width="2" stroke="' + colour + '" points="' +
                       " ".join(f"{x:.1f},{y:.1f}" for x, y in xy) + '"/>')
            for x, y in xy:
                out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colour}"/>')
            if k == 0:
                out.append(f'<rect x="{ox + L + 10}" y="{T + 10 + 15 * c}" width="12" height="3" fill="{colour}"/>')
                out.append(f'<text x="{ox + L + 26}" y="{T + 15 + 15 * c}">{v}</text>')
    out.append(f'<text x="{W}" y="{H + 30}" text-anchor="middle">dRRT* modes on the 100 picker operations '
               f'(shared 2-core machine): the best cost found by time t</text>')
    out.append("</svg>")
    return "\n".join(out)


if __name__ == "__main__":
    main()
