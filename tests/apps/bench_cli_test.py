#!/usr/bin/python3
"""`duet bench` end to end (docs/results.md), on a small deterministic grid (picker, the
straight-line planner, so that every non-timing column is reproducible):

  1. shards: the union of 3 shards (`duet bench merge`) equals the unsharded run in
     every column that is not a timing (wall times, host, date);
  2. kill -9 mid-run, plus a cut-off last line, then the same command again: no
     duplicate or partial rows, and the same final rows as the uninterrupted run;
  3. every success row passed the plan checker; on every instance where they all
     succeed, MILP = exhaustive = exhaustive-tree and TOM >= that optimum, and
     bench/bench_consistency.py agrees (and flags a doctored MILP cost);
  4. `duet bench plot` writes both the SVG and the PNG (Figs. 7 and 5).

Usage: bench_cli_test.py DUET PLOT_SCRIPT
"""
import csv
import os
import signal
import subprocess
import sys
import tempfile
import time

DUET, SCRIPT = sys.argv[1], sys.argv[2]
GRID = ["--figure", "7", "--planner", "straight", "--instances", "2", "--n", "2,3,4",
        "--methods", "exhaustive,exhaustive-tree,milp,tom,random,single", "--time-limit", "60", "--quiet"]
TIMING = {"time_s", "planning_time_s", "smooth_time_s", "host", "date"}
KEY = ["figure", "domain", "n", "seed", "method", "evaluation", "space", "planner"]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(args, **kw):
    r = subprocess.run([DUET] + args, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"duet {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def stable(rows):
    return [{k: v for k, v in r.items() if k not in TIMING} for r in rows]


def main():
    w = tempfile.mkdtemp(prefix="duet_bench_test_")
    full, shards, killed = (os.path.join(w, d) for d in ("full", "shards", "killed"))
    run(["bench", "run"] + GRID + ["--out", full])
    for i in (1, 2, 3):
        run(["bench", "run"] + GRID + ["--shard", f"{i}/3", "--out", shards])
    run(["bench", "merge", full, "--out", os.path.join(w, "a.csv")])
    run(["bench", "merge", shards, "--out", os.path.join(w, "b.csv")])
    a, b = rows_of(os.path.join(w, "a.csv")), rows_of(os.path.join(w, "b.csv"))
    check(len(a) == 2 * 3 * 6 * 2, f"unsharded run has {len(a)} rows, expected 72")
    check(stable(a) == stable(b), "the union of 3 shards differs from the unsharded run")
    sizes = [len(rows_of(os.path.join(shards, f"fig7.shard-{i}-of-3.csv"))) for i in (1, 2, 3)]
    check(sum(sizes) == len(a) and min(sizes) > 0, f"shard sizes {sizes}")

    # 2. kill -9 after a few rows, cut the last line, run again.
    csv_path = os.path.join(killed, "fig7.csv")
    p = subprocess.Popen([DUET, "bench", "run"] + GRID + ["--out", killed])
    deadline = time.time() + 60
    while time.time() < deadline and p.poll() is None:
        if os.path.exists(csv_path):
            with open(csv_path) as f:
                if sum(1 for _ in f) >= 4:
                    break
        time.sleep(0.002)
    p.send_signal(signal.SIGKILL)
    p.wait()
    with open(csv_path) as f:
        before = sum(1 for _ in f) - 1
    print(f"killed after {before} rows (the process {'had ended' if p.returncode == 0 else 'was running'})")
    # A write cut short by the kill: a last line without its newline.
    with open(csv_path, "a") as f:
        f.write("7,picker,4,2,milp,lazy,paired,str")
    run(["bench", "run"] + GRID + ["--out", killed])
    with open(csv_path) as f:
        text = f.read()
    check(text.endswith("\n"), "the resumed CSV ends in a partial line")
    k = rows_of(csv_path)
    keys = [tuple(r[c] for c in KEY) for r in k]
    check(len(keys) == len(set(keys)), "duplicate rows after resume")
    check(all(None not in r.values() and len(r) == len(a[0]) for r in k), "a partial row after resume")
    run(["bench", "merge", killed, "--out", os.path.join(w, "c.csv")])
    check(stable(rows_of(os.path.join(w, "c.csv"))) == stable(a),
          f"kill -9 after {before} rows and resume: final rows differ from the uninterrupted run")

    # 3. checker and optimality.
    inst = {}
    for r in a:
        if r["success"] == "1":
            check(r["check"] == "ok", f"success row without the checker's ok: {r}")
            inst.setdefault((r["n"], r["seed"], r["evaluation"]), {})[r["method"]] = float(r["cost"])
    compared = 0
    for key, c in inst.items():
        exact = [c[m] for m in ("milp", "exhaustive", "exhaustive-tree") if m in c]
        if len(exact) == 3 and key[2] == "single-shot":
            compared += 1
            check(max(exact) - min(exact) <= 1e-7 * max(1.0, min(exact)), f"{key}: exact methods differ {exact}")
            if "tom" in c:
                check(c["tom"] >= min(exact) * (1 - 1e-7), f"{key}: TOM {c['tom']} below the optimum {min(exact)}")
    check(compared >= 3, f"only {compared} instances where every exact method succeeded")
    # The same relations by bench/bench_consistency.py (docs/results.md uses it on the
    # dRRT* CSVs): clean on this CSV, and it flags a MILP cost raised by 1 %.
    consistency = os.path.join(os.path.dirname(SCRIPT), "bench_consistency.py")
    merged = os.path.join(w, "a.csv")
    r = subprocess.run([sys.executable, consistency, merged], capture_output=True, text=True)
    check(r.returncode == 0 and "0 violations" in r.stdout, f"bench_consistency on the run: {r.stdout}{r.stderr}")
    doctored = os.path.join(w, "doctored.csv")
    with open(merged, newline="") as f:
        rd = csv.DictReader(f)
        fields, rows = rd.fieldnames, list(rd)
    hit = next(x for x in rows if x["method"] == "milp" and x["success"] == "1" and x["evaluation"] == "single-shot")
    hit["cost"] = repr(float(hit["cost"]) * 1.01)
    with open(doctored, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=fields)
        wr.writeheader()
        wr.writerows(rows)
    r = subprocess.run([sys.executable, consistency, doctored], capture_output=True, text=True)
    check(r.returncode == 1 and "milp" in r.stdout, f"bench_consistency missed a raised MILP cost: {r.stdout}")

    # 4. plots.
    run(["bench", "plot", full, "--script", SCRIPT])
    for ext in ("svg", "png"):
        path = os.path.join(full, f"fig7.{ext}")
        check(os.path.exists(path) and os.path.getsize(path) > 1000, f"no {path}")
    f5 = os.path.join(w, "f5")
    run(["bench", "run", "--figure", "5", "--n", "2,4,8", "--instances", "5", "--quiet", "--out", f5])
    run(["bench", "plot", f5, "--script", SCRIPT])
    for ext in ("svg", "png"):
        check(os.path.exists(os.path.join(f5, f"fig5.{ext}")), f"no fig5.{ext}")
    r5 = rows_of(os.path.join(f5, "fig5.csv"))
    check(len(r5) == 3 * 5 * 2 and all(0.0 < float(r["ratio"]) <= 1.0 for r in r5), "figure 5 rows")
    if failures:
        sys.exit(f"{len(failures)} failures")
    print("ok")


if __name__ == "__main__":
    main()
