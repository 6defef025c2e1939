#!/usr/bin/python3
"""Plots of `duet bench` CSVs in the paper's layout (docs/results.md).

Usage: plot_bench.py MERGED.csv --out DIR        (what `duet bench plot DIR` runs)

For each figure present in the CSV it writes DIR/figF.svg and DIR/figF.png:
  Figs. 7, 8, 10  three rows against n: success rate (top; success = solved and the plan
                  checker accepted it), mean cost of the successful runs (middle), mean
                  wall time of all runs (bottom, log scale); single-shot runs left, lazy
                  runs right; one line per method.
  Fig. 5          the ratio of the synchronous two-arm transfer cost to the single-arm
                  cost against the number of transfers: mean and 10-90 % band for random
                  pairing and TOM's pairing, with the paper's 0.636 and the limit 1/2.
  Fig. 9          per domain (columns): smoothing improvement in % of the synchronous
                  duration (top) and smoothing time (bottom) against n, per method.
Needs matplotlib (Debian python3-matplotlib).
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bench_stats import num, quantile  # noqa: E402

METHOD_ORDER = ["exhaustive", "exhaustive-tree", "milp", "tom", "random", "random-redraw", "single"]
STYLE = {
    "exhaustive": dict(color="tab:blue", marker="o"),
    "exhaustive-tree": dict(color="tab:cyan", marker="v"),
    "milp": dict(color="tab:orange", marker="s"),
    "tom": dict(color="tab:green", marker="^"),
    "random": dict(color="tab:red", marker="x"),
    "random-redraw": dict(color="tab:pink", marker="+"),
    "single": dict(color="tab:gray", marker="d"),
    "random-pairing": dict(color="tab:red", marker="x"),
    "tom-pairing": dict(color="tab:green", marker="^"),
}
DOMAIN_TITLE = {"picker": "picker", "kuka": "Kuka", "kuka-reachability": "Kuka reachability",
                "unit-square": "unit square"}


def mean(v):
    return sum(v) / len(v) if v else None


def methods_of(rows):
    present = {r["method"] for r in rows}
    return [m for m in METHOD_ORDER if m in present] + sorted(present - set(METHOD_ORDER))


def save(fig, out, name):
    for ext in ("svg", "png"):
        path = os.path.join(out, f"{name}.{ext}")
        fig.savefig(path, dpi=110 if ext == "png" else None, bbox_inches="tight")
        print(f"wrote {path}")
    plt.close(fig)


def plot_methods(rows, figure, out):
    domain = rows[0]["domain"]
    fig, axes = plt.subplots(3, 2, figsize=(10, 10), sharex=True)
    for col, evaluation in enumerate(["single-shot", "lazy"]):
        sub = [r for r in rows if r["evaluation"] == evaluation]
        for m in methods_of(rows):
            by_n = defaultdict(list)
            for r in sub:
                if r["method"] == m:
                    by_n[int(r["n"])].append(r)
            ns = sorted(by_n)
            if not ns:
                continue
            succ = [100.0 * sum(r["success"] == "1" for r in by_n[n]) / len(by_n[n]) for n in ns]
            cost_n, cost = [], []
            for n in ns:
                c = [num(r["cost"]) for r in by_n[n] if r["success"] == "1" and num(r["cost"]) is not None]
                if c:
                    cost_n.append(n)
                    cost.append(mean(c))
            time_n, times = [], []
            for n in ns:
                t = [num(r["time_s"]) for r in by_n[n] if r["status"] != "skipped" and num(r["time_s"]) is not None]
                if t:
                    time_n.append(n)
                    times.append(max(mean(t), 1e-4))
            st = STYLE.get(m, {})
            axes[0][col].plot(ns, succ, label=m, **st)
            if cost:
                axes[1][col].plot(cost_n, cost, label=m, **st)
            if times:
                axes[2][col].plot(time_n, times, label=m, **st)
        axes[0][col].set_title(f"{DOMAIN_TITLE.get(domain, domain)}, {evaluation}")
        axes[0][col].set_ylim(-5, 105)
        axes[0][col].set_ylabel("success (%)")
        axes[1][col].set_ylabel("cost (mean of successes)")
        axes[2][col].set_ylabel("computation time (s)")
        axes[2][col].set_yscale("log")
        axes[2][col].set_xlabel("number of objects n")
        for a in axes[:, col]:
            a.grid(True, alpha=0.3)
    axes[0][1].legend(loc="best", fontsize="small")
    fig.suptitle(f"Fig. {figure}: success (top), cost (middle), computation time (bottom)")
    fig.tight_layout()
    save(fig, out, f"fig{figure}")


def plot_fig5(rows, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for m in ["random-pairing", "tom-pairing"]:
        by_n = defaultdict(list)
        for r in rows:
            if r["method"] == m and num(r["ratio"]) is not None:
                by_n[int(r["n"])].append(num(r["ratio"]))
        ns = sorted(by_n)
        if not ns:
            continue
        st = STYLE[m]
        ax.plot(ns, [mean(by_n[n]) for n in ns], label=f"{m} (mean)", **st)
        ax.fill_between(ns, [quantile(by_n[n], 0.1) for n in ns], [quantile(by_n[n], 0.9) for n in ns],
                        color=st["color"], alpha=0.2, label=f"{m} (10-90 %)")
    ax.axhline(0.636, color="k", ls="--", lw=1, label="0.636 (Theorem 2)")
    ax.axhline(0.5, color="k", ls=":", lw=1, label="1/2")
    ax.set_xscale("log", base=2)
    ax.set_xlabel("number of transfers n")
    ax.set_ylabel("synchronous two-arm cost / single-arm cost")
    ax.set_title("Fig. 5: unit square, c_pd = 0, r = 0")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    save(fig, out, "fig5")


def plot_fig9(rows, out):
    domains = [d for d in ["picker", "kuka"] if any(r["domain"] == d for r in rows)]
    if not domains:
        return
    fig, axes = plt.subplots(2, len(domains), figsize=(5 * len(domains), 7), squeeze=False)
    for col, d in enumerate(domains):
        sub = [r for r in rows if r["domain"] == d and num(r["smooth_improvement_pct"]) is not None]
        for m in methods_of(sub):
            by_n = defaultdict(list)
            for r in sub:
                if r["method"] == m:
                    by_n[int(r["n"])].append(r)
            ns = sorted(by_n)
            st = STYLE.get(m, {})
            axes[0][col].plot(ns, [mean([num(r["smooth_improvement_pct"]) for r in by_n[n]]) for n in ns],
                              label=m, **st)
            axes[1][col].plot(ns, [mean([num(r["smooth_time_s"]) or 0.0 for r in by_n[n]]) for n in ns],
                              label=m, **st)
        axes[0][col].set_title(DOMAIN_TITLE.get(d, d))
        axes[0][col].set_ylabel("duration saved by smoothing (%)")
        axes[1][col].set_ylabel("smoothing time (s)")
        axes[1][col].set_xlabel("number of objects n")
        for a in axes[:, col]:
            a.grid(True, alpha=0.3)
        axes[0][col].legend(fontsize="small")
    fig.suptitle("Fig. 9: smoothing improvement (top) and smoothing time (bottom)")
    fig.tight_layout()
    save(fig, out, "fig9")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{a.csv}: no rows")
    os.makedirs(a.out, exist_ok=True)
    by_fig = defaultdict(list)
    for r in rows:
        by_fig[int(r["figure"])].append(r)
    for figure, sub in sorted(by_fig.items()):
        if figure == 5:
            plot_fig5(sub, a.out)
        elif figure == 9:
            plot_fig9(sub, a.out)
        else:
            plot_methods(sub, figure, a.out)


if __name__ == "__main__":
    main()
