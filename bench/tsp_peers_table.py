#!/usr/bin/env python3
"""Markdown table of bench/tsp_peers.sh output (one or more TSV files, e.g. the two halves
of a side-by-side run): per instance duet, CBC and HiGHS status and time, and each peer's time
as a ratio to duet's. A run counts as solved when the solver reports optimality at the
published length (|value - optimum| < 0.5). Unsolved runs count at LIMIT in the shifted
geometric mean (shift 10 s). Usage: tsp_peers_table.py [--limit 300] FILE.tsv [FILE.tsv ...]"""
import argparse
import csv
import math

ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
ap.add_argument("--limit", type=float, default=300.0)
ap.add_argument("files", nargs="+")
args = ap.parse_args()

rows = []
for f in args.files:
    with open(f, newline="") as fh:
        rows += list(csv.DictReader(fh, delimiter="\t"))
order = {}
with open(__file__.rsplit("/", 2)[0] + "/../shared/data/tsplib-atsp/optima.tsv") as fh:
    for i, line in enumerate(fh.read().split("\n")[1:]):
        if line.strip():
            order[line.split("\t")[0]] = i
rows.sort(key=lambda r: order.get(r["name"], 1e9))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def solved(status, value, opt):
    v = num(value)
    return status in ("optimal", "Optimal_solution_found") and v is not None and abs(v - opt) < 0.5


def sgm(ts, shift=10.0):
    return math.exp(sum(math.log(t + shift) for t in ts) / len(ts)) - shift


def fmt_status(status, ok):
    if ok:
        return "optimal"
    if status == "none":
        return "not finished (killed at limit + 60 s wall)"
    return status.replace("_", " ").lower()


times = {"duet": [], "cbc": [], "highs": []}
count = {"duet": 0, "cbc": 0, "highs": 0}
print("| instance | optimum | duet (s) | CBC | CBC (s) | CBC / duet | HiGHS | HiGHS (s) | HiGHS / duet |")
print("|---|---:|---:|---|---:|---:|---|---:|---:|")
for r in rows:
    opt = float(r["optimum"])
    d_ok = solved(r["duet_status"], r["duet_length"], opt)
    c_ok = solved(r["cbc_status"], r["cbc_obj"], opt)
    h_ok = solved(r["highs_status"], r["highs_obj"], opt)
    d = num(r["duet_s"]) if d_ok else args.limit
    c = num(r["cbc_s"]) if c_ok else args.limit
    h = num(r["highs_s"]) if h_ok else args.limit
    for k, t, ok in (("duet", d, d_ok), ("cbc", c, c_ok), ("highs", h, h_ok)):
        times[k].append(t)
        count[k] += ok
    cr = ("%.0f" % (c / d)) if c_ok else (">%.0f" % (args.limit / d))
    hr = ("%.0f" % (h / d)) if h_ok else (">%.0f" % (args.limit / d))
    print(f"| {r['name']} | {opt:.0f} | {d:.2f}{'' if d_ok else ' (' + r['duet_status'] + ')'} | "
          f"{fmt_status(r['cbc_status'], c_ok)} | {num(r['cbc_s']):.1f} | {cr} | "
          f"{fmt_status(r['highs_status'], h_ok)} | {num(r['highs_s']):.1f} | {hr} |")
n = len(rows)
print()
print("| solver | optimal | shifted geometric mean (s, shift 10, unsolved at %g s) | ratio to duet |" % args.limit)
print("|---|---:|---:|---:|")
base = sgm(times["duet"])
for k, label in (("duet", "duet"), ("cbc", "CBC"), ("highs", "HiGHS")):
    g = sgm(times[k])
    print(f"| {label} | {count[k]} / {n} | {g:.2f} | {g / base:.1f} |")
