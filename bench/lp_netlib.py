#!/usr/bin/python3
"""LP peer benchmark on Netlib: duet, CLP, GLPK and HiGHS in one run.

    /usr/bin/python3 bench/lp_netlib.py [--time-limit 120] [--out bench-lp.csv]
        [--solvers duet,clp,glpk,highs] [--instances afiro,25fv47,...]
    /usr/bin/python3 bench/lp_netlib.py --table bench-lp.csv > table.md

Each (instance, solver) pair is one process on the same MPS file of
../shared/data/netlib, one at a time, with the per-instance time limit given to
the solver and a hard kill at limit + 30 s. Commands:
  duet   build/bin/duet lp FILE --json --time-limit T          (presolve on, dual simplex)
  clp    clp FILE -sec T -dualsimplex                          (CLP's presolve on, dual simplex)
  glpk   glpsol --mps FILE --tmlim T                           (GLPK defaults: primal simplex)
  highs  node bench/highs_solve.js FILE T                      (npm `highs`, WebAssembly, simplex)
Times: wall-clock time of the solver process for duet, CLP and GLPK (MPS reading
included); for HiGHS the time measured inside node around reading the model and
solving it (excluding node start-up and the WebAssembly compilation, which would
otherwise dominate small instances). Iterations are as the solvers report them.

The CSV has one row per run and a header of '#' lines with the version of each
solver, the host, the date and the limits. An objective is `ok` when it is
within rel 1e-6 of the manifest value v, of v + c or of v - c, where c is the
objective constant of the file (e226: CLP and HiGHS report v + c, GLPK v - c).

Peers are installed when missing: the Debian packages of scripts/bench-packages.txt
(apt-get, as root) and the npm package `highs` into ~/.cache/duet-bench.
"""
import argparse
import csv
import datetime
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HIGHS_VERSION = "1.15.3"


def sh(cmd, timeout):
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout, text=True)
        return p.returncode, p.stdout, time.monotonic() - t0
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        return None, out, time.monotonic() - t0


def ensure_peers(solvers):
    need_apt = [("clp", "clp"), ("glpk", "glpsol"), ("highs", "node")]
    missing = [b for s, b in need_apt if s in solvers and shutil.which(b) is None]
    if missing:
        pkgs = [l.strip() for l in open(os.path.join(ROOT, "scripts", "bench-packages.txt"))
                if l.strip() and not l.startswith("#")]
        print(f"installing peers ({', '.join(missing)} missing): apt-get install {' '.join(pkgs)}", file=sys.stderr)
        subprocess.run(["apt-get", "install", "-y", *pkgs], check=True)
    highs_js = None
    if "highs" in solvers:
        cache = os.path.join(os.path.expanduser("~"), ".cache", "duet-bench")
        highs_js = os.path.join(cache, "node_modules", "highs")
        if os.environ.get("HIGHS_JS"):
            highs_js = os.environ["HIGHS_JS"]
        if not os.path.exists(os.path.join(highs_js, "package.json")):
            os.makedirs(cache, exist_ok=True)
            subprocess.run(["npm", "install", "--no-audit", "--no-fund", "--prefix", cache, f"highs@{HIGHS_VERSION}"],
                           check=True)
    return highs_js


def versions(solvers, duet, highs_js):
    v = {}
    if "duet" in solvers:
        v["duet"] = sh([duet, "--version"], 30)[1].strip()
        try:
            v["duet"] += " (git " + subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                                                     stdout=subprocess.PIPE, text=True).stdout.strip() + ")"
        except OSError:
            pass
    if "clp" in solvers:
        m = re.search(r"Coin LP version (\S+)", sh(["clp", "-quit"], 30)[1])
        v["clp"] = "CLP " + (m.group(1).rstrip(",") if m else "?")
    if "glpk" in solvers:
        v["glpk"] = sh(["glpsol", "--version"], 30)[1].splitlines()[0].strip()
    if "highs" in solvers:
        v["highs"] = "HiGHS (npm highs " + json.load(open(os.path.join(highs_js, "package.json")))["version"] + ")"
    return v


def run_duet(duet, f, limit):
    rc, out, wall = sh([duet, "lp", f, "--json", "--time-limit", str(limit)], limit + 30)
    if rc is None:
        return "killed", None, None, wall
    try:
        j = json.loads(out.strip().splitlines()[-1])
        return j["status"], j.get("objective"), j.get("iterations"), wall
    except (ValueError, IndexError, KeyError):
        return "error", None, None, wall


def run_clp(f, limit):
    rc, out, wall = sh(["clp", f, "-sec", str(limit), "-dualsimplex"], limit + 30)
    if rc is None:
        return "killed", None, None, wall
    m = re.search(r"^(Optimal|Primal infeasible|Dual infeasible|Stopped on time|Stopped on iterations|"
                  r"Problem proven infeasible|Problem proven unbounded)[^\n]*?objective\s+(\S+)\s+-\s+(\d+)\s+iterations",
                  out, re.M)
    if not m:
        return "error", None, None, wall
    status = {"Optimal": "optimal", "Primal infeasible": "infeasible", "Dual infeasible": "unbounded",
              "Stopped on time": "time_limit", "Stopped on iterations": "iteration_limit"}.get(m.group(1), m.group(1))
    return status, float(m.group(2)) if status == "optimal" else None, int(m.group(3)), wall


def run_glpk(f, limit):
    rc, out, wall = sh(["glpsol", "--mps", f, "--tmlim", str(int(math.ceil(limit)))], limit + 30)
    if rc is None:
        return "killed", None, None, wall
    its = re.findall(r"^[*\s]\s*(\d+): obj =\s+(\S+)", out, re.M)
    if "OPTIMAL LP SOLUTION FOUND" in out:
        status = "optimal"
    elif "PROBLEM HAS NO PRIMAL FEASIBLE SOLUTION" in out:
        status = "infeasible"
    elif "PROBLEM HAS UNBOUNDED SOLUTION" in out:
        status = "unbounded"
    elif "TIME LIMIT EXCEEDED" in out:
        status = "time_limit"
    else:
        status = "error"
    obj = float(its[-1][1]) if its and status == "optimal" else None
    return status, obj, int(its[-1][0]) if its else None, wall


def run_highs(highs_js, f, limit):
    env = dict(os.environ, HIGHS_JS=highs_js)
    t0 = time.monotonic()
    try:
        p = subprocess.run(["node", os.path.join(ROOT, "bench", "highs_solve.js"), f, str(limit)],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=limit + 60, text=True, env=env)
    except subprocess.TimeoutExpired:
        return "killed", None, None, time.monotonic() - t0
    try:
        j = json.loads(p.stdout.strip().splitlines()[-1])
        return j["status"], j.get("objective"), j.get("iterations"), j.get("time_s")
    except (ValueError, IndexError, KeyError):
        return "error", None, None, time.monotonic() - t0


def manifest(data):
    rows = {}
    with open(os.path.join(data, "optima.tsv")) as fh:
        for r in csv.DictReader(fh, delimiter="\t"):
            rows[r["name"]] = float(r["optimal_objective"])
    return rows


def objective_constant(f):
    """Minus the RHS of the objective row (the file's objective constant), read directly."""
    rows, obj, section, rhs = {}, None, None, 0.0
    with open(f) as fh:
        for line in fh:
            if not line.strip() or line.startswith("*"):
                continue
            if not line[0].isspace():
                section = line.split()[0]
                if section == "ENDATA":
                    break
                continue
            if section == "ROWS":
                t = line.split()
                if t[0] == "N" and obj is None:
                    obj = line[4:12].strip() if len(line) > 4 else t[1]
            elif section == "RHS" and obj is not None:
                # fixed fields 15-22 / 25-36 and 40-47 / 50-61
                for a, b in ((14, 22), (39, 47)):
                    if line[a:b].strip() == obj:
                        rhs = float(line[b + 2:b + 14])
    return -rhs


def run(args):
    solvers = args.solvers.split(",")
    data = os.path.abspath(args.data)
    duet = os.path.abspath(args.duet)
    highs_js = ensure_peers(solvers)
    ref = manifest(data)
    names = args.instances.split(",") if args.instances else list(ref)
    ver = versions(solvers, duet, highs_js)
    with open(args.out, "w", newline="") as fh:
        fh.write(f"# duet LP benchmark on Netlib, {datetime.datetime.now(datetime.timezone.utc).isoformat()}\n")
        fh.write(f"# host {platform.node()}, {platform.processor() or platform.machine()}, {os.cpu_count()} cpus, "
                 f"{platform.platform()}\n")
        fh.write(f"# time limit {args.time_limit} s per instance and solver; one process at a time\n")
        for s in solvers:
            fh.write(f"# {s}: {ver.get(s, '?')}\n")
        w = csv.writer(fh)
        w.writerow(["instance", "solver", "status", "objective", "expected", "ok", "iterations", "time_s"])
        for name in names:
            f = os.path.join(data, name + ".mps")
            c = objective_constant(f)
            v = ref[name]
            for s in solvers:
                if s == "duet":
                    st, obj, it, t = run_duet(duet, f, args.time_limit)
                elif s == "clp":
                    st, obj, it, t = run_clp(f, args.time_limit)
                elif s == "glpk":
                    st, obj, it, t = run_glpk(f, args.time_limit)
                else:
                    st, obj, it, t = run_highs(highs_js, f, args.time_limit)
                ok = obj is not None and any(abs(obj - e) <= 1e-6 * max(1.0, abs(e)) for e in (v + c, v - c, v))
                w.writerow([name, s, st, "" if obj is None else repr(obj), repr(v + c), int(ok),
                            "" if it is None else it, f"{t:.4f}"])
                fh.flush()
                print(f"{name:10s} {s:6s} {st:16s} {obj!s:>22s} ok={int(ok)} it={it} {t:.3f}s", file=sys.stderr)


def sgm(times, shift=0.1):
    return math.exp(sum(math.log(t + shift) for t in times) / len(times)) - shift


def table(path):
    header, rows = [], []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                header.append(line[1:].strip())
            else:
                rows.append(line)
    runs = list(csv.DictReader(rows))
    solvers = list(dict.fromkeys(r["solver"] for r in runs))
    names = list(dict.fromkeys(r["instance"] for r in runs))
    by = {(r["instance"], r["solver"]): r for r in runs}
    limit = float(re.search(r"time limit (\S+)", " ".join(header)).group(1))
    out = []
    out.append("Run: " + "; ".join(header))
    out.append("")
    # Shifted geometric mean over all instances; a run that is not solved
    # correctly counts as the time limit.
    sg = {}
    for s in solvers:
        ts = []
        for n in names:
            r = by.get((n, s))
            ok = r is not None and r["ok"] == "1" and r["status"] == "optimal"
            ts.append(float(r["time_s"]) if ok else limit)
        sg[s] = sgm(ts)
    solved = {s: sum(1 for n in names if by.get((n, s), {}).get("ok") == "1") for s in solvers}
    base = sg.get("clp")
    out.append("| solver | solved correctly | shifted geometric mean of time (s, shift 0.1) | ratio to CLP |")
    out.append("|---|---:|---:|---:|")
    for s in solvers:
        ratio = f"{sg[s] / base:.2f}" if base else "-"
        out.append(f"| {s} | {solved[s]} / {len(names)} | {sg[s]:.4f} | {ratio} |")
    out.append("")
    out.append("Failures and wrong answers count as the time limit in the mean.")
    out.append("")
    out.append("| instance | " + " | ".join(f"{s} time (s) | {s} iters" for s in solvers) + " |")
    out.append("|---|" + "---:|---:|" * len(solvers))
    for n in names:
        cells = []
        for s in solvers:
            r = by.get((n, s))
            if r is None:
                cells += ["-", "-"]
                continue
            mark = "" if r["ok"] == "1" else f" ({r['status']}{'' if r['status'] != 'optimal' else ', wrong'})"
            cells += [f"{float(r['time_s']):.3f}{mark}", r["iterations"] or "-"]
        out.append(f"| {n} | " + " | ".join(cells) + " |")
    print("\n".join(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--time-limit", type=float, default=120.0, help="seconds per instance and solver")
    ap.add_argument("--out", default="bench-lp-netlib.csv")
    ap.add_argument("--solvers", default="duet,clp,glpk,highs")
    ap.add_argument("--instances", default="", help="comma-separated names (default: all of optima.tsv)")
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data", "netlib"))
    ap.add_argument("--duet", default=os.path.join(ROOT, "build", "bin", "duet"))
    ap.add_argument("--table", metavar="CSV", help="print the markdown table of a CSV and exit")
    args = ap.parse_args()
    if args.table:
        table(args.table)
    else:
        run(args)


if __name__ == "__main__":
    main()
