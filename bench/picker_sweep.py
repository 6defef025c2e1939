#!/usr/bin/env python3
"""Picker-domain sweep (paper Section VIII-A, docs/benchmarks.md): lazy TOM with the fast planner on 300
generated instances, every plan checked by `duet check`.

Grid (300 instances, in this order; instance i = 1..300 gets seed i):
    obstacles K in 0, 1, 2, 3, 4
      arm radius r in 0.02, 0.04
        objects n in 4, 8, 12, 16, 20, 24
          repetition 1..5
  duet generate picker --objects n --seed i --radius r --obstacles K
  duet solve P --method tom --lazy --planner PL --time-limit 60 --json --out S   (PL: --planner, default fast)
  duet check P S --json

Writes one CSV row per instance (bench/out/picker_sweep.csv by default) with the duet
version, host and limits in '#' comment lines, and prints a summary. A plan counts as
valid when solve reports "solved" AND the independent checker accepts it.

Usage: bench/picker_sweep.py [--duet build/bin/duet] [--out bench/out/picker_sweep.csv]
                             [--limit 60] [--only N]   (--only: first N instances, for a smoke run)
Run it niced, one at a time: nice -n 5 bench/picker_sweep.py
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


def grid():
    i = 0
    for k in range(5):
        for r in (0.02, 0.04):
            for n in (4, 8, 12, 16, 20, 24):
                for _ in range(5):
                    i += 1
                    yield i, n, r, k


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duet", default="build/bin/duet")
    ap.add_argument("--out", default="bench/out/picker_sweep.csv")
    ap.add_argument("--planner", default="fast", help="duet --planner value (fast, fast-only, drrt, straight)")
    ap.add_argument("--limit", type=float, default=60.0, help="time limit per solve, seconds")
    ap.add_argument("--only", type=int, default=0, help="run only the first N instances")
    a = ap.parse_args()
    duet = os.path.abspath(a.duet)
    version = subprocess.run([duet, "--version"], capture_output=True, text=True).stdout.strip()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    version += f" (git {commit or 'unknown'})"
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    rows = []
    work = tempfile.mkdtemp(prefix="picker_sweep_")
    started = time.time()
    for i, n, r, k in grid():
        if a.only and i > a.only:
            break
        prob = os.path.join(work, f"p{i}.json")
        sol = os.path.join(work, f"s{i}.json")
        row = {"id": i, "objects": n, "radius": r, "obstacles": k, "seed": i}
        g = subprocess.run([duet, "generate", "picker", "--objects", str(n), "--seed", str(i), "--radius", str(r),
                            "--obstacles", str(k), "--out", prob], capture_output=True, text=True)
        if g.returncode != 0:
            row.update(status="generate_error", valid=0, reason=g.stderr.strip().replace("\n", " | "))
            rows.append(row)
            continue
        t0 = time.time()
        s = subprocess.run([duet, "solve", prob, "--method", "tom", "--lazy", "--planner", a.planner, "--time-limit",
                            str(a.limit), "--json", "--out", sol], capture_output=True, text=True)
        row["wall_s"] = round(time.time() - t0, 3)
        try:
            js = json.loads(s.stdout)
        except json.JSONDecodeError:
            js = {"status": "error"}
        row.update(status=js.get("status"), cost=js.get("cost"), time_s=js.get("time_s"),
                   combinatorial_s=js.get("combinatorial_time_s"), planning_s=js.get("planning_time_s"),
                   queries=js.get("planner_queries"), failed_queries=js.get("failed_queries"),
                   rounds=js.get("rounds"))
        valid = 0
        reason = ""
        if js.get("status") == "solved" and os.path.exists(sol):
            c = subprocess.run([duet, "check", prob, sol, "--json"], capture_output=True, text=True)
            try:
                cj = json.loads(c.stdout)
            except json.JSONDecodeError:
                cj = {"valid": False, "violations": [c.stderr.strip()]}
            valid = 1 if cj.get("valid") and c.returncode == 0 else 0
            if not valid:
                reason = "check: " + json.dumps(cj.get("violations"))[:300]
        else:
            reason = (s.stderr.strip().splitlines() or [""])[-1][:300] + f" (exit {s.returncode})"
        row.update(valid=valid, reason=reason)
        rows.append(row)
        print(f"{i:3d} n={n:2d} r={r} K={k} {row['status']:<10} valid={valid} {row['wall_s']:.2f}s {reason}",
              flush=True)
    total = time.time() - started
    fields = ["id", "objects", "radius", "obstacles", "seed", "status", "valid", "cost", "time_s", "combinatorial_s",
              "planning_s", "wall_s", "queries", "failed_queries", "rounds", "reason"]
    tmp = a.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(f"# duet picker sweep; {version}; host {platform.node()}; limit {a.limit} s; "
                f"lazy TOM, planner {a.planner}; {time.strftime('%Y-%m-%d %H:%M:%S')}; total {total:.1f} s\n")
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for row in rows:
            w.writerow({k: row.get(k, "") for k in fields})
    os.replace(tmp, a.out)
    ok = sum(r["valid"] for r in rows)
    print(f"valid {ok}/{len(rows)} = {100.0 * ok / max(1, len(rows)):.1f} %; total {total:.1f} s; CSV {a.out}")
    for r in rows:
        if not r["valid"]:
            print(f"  FAIL id={r['id']} n={r['objects']} r={r['radius']} K={r['obstacles']}: {r['status']} {r['reason']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
