#!/usr/bin/env python3
"""Kuka-domain method comparison in the shape of paper Fig. 8: success, cost and time of
TOM, MILP, exhaustive search, random split and single arm, single-shot and lazy, on
generated two-iiwa instances (docs/kuka.md, "Planning for the Kuka arms").

For every n in --objects and seed in 1..--seeds:
  duet generate kuka --objects n --seed s --out P
  duet solve P --method M [--lazy] --planner PL --time-limit L --json --out S
  duet check P S --json                      (a plan counts only when the checker accepts it)
M in --methods (default tom, milp, exhaustive, random, single), eager and/or lazy
(--modes). Writes one CSV row per run (bench/out/kuka_methods.csv by default) with the
duet version, commit, host and load in '#' lines, and prints a summary per (method,
mode, n): solved/valid count, mean cost relative to the best valid cost of the same
instance, mean wall time.

Usage: nice -n 5 bench/kuka_methods.py [--duet build/bin/duet] [--objects 2,4,6,8]
          [--seeds 3] [--limit 60] [--planner drrt] [--modes eager,lazy]
          [--methods tom,milp,exhaustive,random,single] [--out bench/out/kuka_methods.csv]
Run one at a time (it uses one core per solve).
"""
import argparse
import csv
import json
import os
import platform
import subprocess
import sys
import tempfile
import time


def run(cmd):
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p, time.time() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duet", default="build/bin/duet")
    ap.add_argument("--out", default="bench/out/kuka_methods.csv")
    ap.add_argument("--objects", default="2,4,6,8", help="comma-separated object counts")
    ap.add_argument("--seeds", type=int, default=3, help="seeds 1..N per object count")
    ap.add_argument("--limit", type=float, default=60.0, help="time limit per solve, seconds")
    ap.add_argument("--planner", default="drrt", help="duet --planner value for kuka (drrt, straight)")
    ap.add_argument("--modes", default="eager,lazy", help="eager and/or lazy")
    ap.add_argument("--methods", default="tom,milp,exhaustive,random,single")
    ap.add_argument("--generate-args", default="", help="extra arguments for duet generate kuka (e.g. '--blocks 2')")
    a = ap.parse_args()
    duet = os.path.abspath(a.duet)
    version = subprocess.run([duet, "--version"], capture_output=True, text=True).stdout.strip()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    load = os.getloadavg()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)) or ".", exist_ok=True)
    work = tempfile.mkdtemp(prefix="kuka_methods_")
    ns = [int(x) for x in a.objects.split(",") if x]
    methods = [m for m in a.methods.split(",") if m]
    modes = [m for m in a.modes.split(",") if m]
    rows = []
    started = time.time()
    for n in ns:
        for seed in range(1, a.seeds + 1):
            prob = os.path.join(work, f"k{n}-{seed}.json")
            g, _ = run([duet, "generate", "kuka", "--objects", str(n), "--seed", str(seed), "--out", prob]
                       + a.generate_args.split())
            if g.returncode != 0:
                rows.append({"objects": n, "seed": seed, "status": "generate_error",
                             "reason": g.stderr.strip().replace("\n", " | ")[:300], "valid": 0})
                print(f"n={n} seed={seed}: generate failed: {g.stderr.strip()[:200]}", flush=True)
                continue
            for mode in modes:
                for method in methods:
                    sol = os.path.join(work, f"s{n}-{seed}-{method}-{mode}.json")
                    cmd = [duet, "solve", prob, "--method", method, "--planner", a.planner, "--time-limit",
                           str(a.limit), "--json", "--out", sol]
                    if mode == "lazy":
                        cmd.append("--lazy")
                    s, wall = run(cmd)
                    try:
                        js = json.loads(s.stdout)
                    except json.JSONDecodeError:
                        js = {"status": "error"}
                    row = {"objects": n, "seed": seed, "method": method, "mode": mode, "status": js.get("status"),
                           "cost": js.get("cost"), "time_s": js.get("time_s"), "wall_s": round(wall, 3),
                           "planning_s": js.get("planning_time_s"), "queries": js.get("planner_queries"),
                           "failed_queries": js.get("failed_queries"), "rounds": js.get("rounds")}
                    valid, reason = 0, ""
                    if js.get("status") == "solved" and os.path.exists(sol):
                        c, _ = run([duet, "check", prob, sol, "--json"])
                        try:
                            cj = json.loads(c.stdout)
                        except json.JSONDecodeError:
                            cj = {"valid": False, "violations": [c.stderr.strip()]}
                        valid = 1 if cj.get("valid") and c.returncode == 0 else 0
                        if not valid:
                            reason = "check: " + json.dumps(cj.get("violations"))[:300]
                        os.remove(sol)
                    elif js.get("status") != "solved":
                        reason = (js.get("message") or (s.stderr.strip().splitlines() or [""])[-1])[:300]
                    row.update(valid=valid, reason=reason)
                    rows.append(row)
                    print(f"n={n} seed={seed} {mode:5s} {method:10s} {str(row['status']):10s} valid={valid} "
                          f"cost={row['cost']} {wall:.1f}s {reason[:120]}", flush=True)
    total = time.time() - started
    # Relative cost: to the best valid cost of the same instance.
    best = {}
    for r in rows:
        if r.get("valid"):
            key = (r["objects"], r["seed"])
            best[key] = min(best.get(key, float("inf")), r["cost"])
    for r in rows:
        key = (r.get("objects"), r.get("seed"))
        r["cost_ratio"] = round(r["cost"] / best[key], 4) if r.get("valid") and best.get(key) else ""
    fields = ["objects", "seed", "method", "mode", "status", "valid", "cost", "cost_ratio", "time_s", "wall_s",
              "planning_s", "queries", "failed_queries", "rounds", "reason"]
    tmp = a.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(f"# duet kuka methods; {version} (git {commit or 'unknown'}); host {platform.node()}; "
                f"load at start {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; planner {a.planner}; limit {a.limit} s; "
                f"{time.strftime('%Y-%m-%d %H:%M:%S')}; total {total:.1f} s\n")
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})
    os.replace(tmp, a.out)
    print(f"\n{'mode':5s} {'method':10s} {'n':>3s} {'valid':>7s} {'cost/best':>9s} {'wall s':>8s}")
    for mode in modes:
        for method in methods:
            for n in ns:
                sel = [r for r in rows if r.get("method") == method and r.get("mode") == mode and r["objects"] == n]
                if not sel:
                    continue
                ok = [r for r in sel if r["valid"]]
                ratio = sum(r["cost_ratio"] for r in ok) / len(ok) if ok else float("nan")
                wall = sum(r["wall_s"] for r in sel) / len(sel)
                print(f"{mode:5s} {method:10s} {n:3d} {len(ok):3d}/{len(sel):<3d} {ratio:9.3f} {wall:8.1f}")
    print(f"total {total:.1f} s; CSV {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
