#!/usr/bin/python3
"""Checks the optimality relations of a `duet bench` CSV (docs/results.md).

Usage: bench_consistency.py CSV... [--tolerance REL]

Per instance (figure, domain, n, seed, space, planner) and evaluation, over the runs that
succeeded (status solved and check = ok):
- the exact methods agree: MILP = exhaustive = exhaustive-tree (single-shot: the optimum
  over the planned motion costs; lazy: the same candidate, the optimum over the
  estimates with the same failed motions blocked, planned by the same deterministic
  queries), within REL relative tolerance (default 1e-6);
- no two-arm method's cost, single-shot or lazy, is below the single-shot optimum of
  the instance (every such plan is made of motions the single-shot optimum could have
  used). The single arm (`single`) plans in another space, one arm doing every
  transfer, and may be cheaper than the best plan of the paired space.
  Lazy exact methods are not optimal (the paper, Section VI), so a lazy TOM below a
  lazy MILP is no violation.
Also, every success row's plan must have passed the checker. Prints one line per
violation and a summary; exits 1 when there is any violation.
"""
import csv
import sys
from collections import defaultdict

EXACT = ("milp", "exhaustive", "exhaustive-tree")
OTHER_SPACE = ("single",)  # plans outside the two-arm space of the exact methods


def main(argv):
    tol = 1e-6
    files = []
    i = 0
    while i < len(argv):
        if argv[i] == "--tolerance":
            tol = float(argv[i + 1])
            i += 2
            continue
        files.append(argv[i])
        i += 1
    if not files:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    groups = defaultdict(dict)
    bad = 0
    rows = 0
    for path in files:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if r["figure"] == "5":
                    continue
                rows += 1
                if r["success"] == "1" and r["check"] != "ok":
                    print(f"{path}: success row without a valid check: {r['method']} n={r['n']} "
                          f"seed={r['seed']} check={r['check']}")
                    bad += 1
                if r["success"] != "1":
                    continue
                key = (r["figure"], r["domain"], r["n"], r["seed"], r["space"], r["planner"])
                groups[key][(r["evaluation"], r["method"])] = float(r["cost"])
    instances = compared = 0
    for key, costs in sorted(groups.items()):
        name = "fig{} {} n={} seed={} {} {}".format(*key)
        optimum = None
        for evaluation in ("single-shot", "lazy"):
            exact = {m: c for (e, m), c in costs.items() if e == evaluation and m in EXACT}
            if not exact:
                continue
            instances += 1
            low = min(exact.values())
            if evaluation == "single-shot":
                optimum = low
            if len(exact) > 1:
                compared += 1
                for m, c in exact.items():
                    if c > low * (1 + tol) + 1e-12:
                        print(f"{name} {evaluation}: {m} {c:.9g} differs from {min(exact, key=exact.get)} "
                              f"{low:.9g}")
                        bad += 1
        if optimum is None:
            continue
        for (e, m), c in costs.items():
            if m in OTHER_SPACE:
                continue
            if c < optimum * (1 - tol) - 1e-12:
                print(f"{name}: {e} {m} {c:.9g} below the single-shot optimum {optimum:.9g}")
                bad += 1
    print(f"{rows} rows, {instances} (instance, evaluation) pairs with an exact success, {compared} with "
          f"two or more exact successes compared: {bad} violations")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
