// Benchmark of dRRT* against the fast two-disc planner on single two-disc operations
// (paper Section VI, dRRT* [10], [11]; results in docs/benchmarks.md, "dRRT*").
//
//   duet_bench_drrt [--random N] [--corridors M] [--time-limit S] [--vertices V]
//                   [--long-subset K] [--long-runs R] [--long-time S] [--best-first P]
//                   [--iterations I] [--csv FILE]
//   duet_bench_drrt --knn N     kd-tree vs brute-force k nearest (N points, d = 2, 7)
//   duet_bench_drrt --modes FILE [--anytime-time S]   the dRRT* modes on the same queries:
//          sweep, paper (fixed roadmaps, as the oracles run it), paper-densify (the
//          DrrtOptions defaults: grown roadmaps), and paper-densify-anytime (no early
//          stop, S seconds each); results in docs/drrt.md
//
// Queries: N transfers (o_i by arm 0, o_j by arm 1: the first pair whose start and goal
// configurations are collision-free) on generated picker instances with
// 1-4 obstacles (arm radius 0.02 or 0.04, six objects, seed 100 + i), and M corridor
// swaps: a corridor barely wider than the disc with a side pocket, the two arms
// swapping its ends (random corridor position, length, width and pocket). For each:
//   fast   PickerOracle without fallback (shortest paths + time coordination);
//   drrt   PickerOracle --planner drrt, time limit S per query (roadmaps, built once
//          per instance, are timed separately);
// every dRRT* path is checked with the exact tests of `duet check` (closest approach of
// the discs, segment clearance to the obstacles). For the first K queries (corridors
// first) R further runs with other roadmap and dRRT* seeds and --long-time each give
// the best known cost; the ratio of the S-second cost to it is reported.
// Wall and CPU seconds are both reported (the machine is shared).
//
// Deterministic mode: --iterations I gives every dRRT* query an iteration limit of I and
// no time limit (the --time-limit and --long-time values are then ignored), so that costs,
// iteration counts and statuses depend only on the seeds and can be compared between
// builds (only the *_wall_s / *_cpu_s columns vary).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "duet/core/picker_generator.h"
#include "duet/core/random.h"
#include "duet/geometry/clearance.h"
#include "duet/planners/picker_oracle.h"
#include "duet/planners/roadmap.h"
#include "duet/planners/two_disc_coordination.h"
#include "duet/scene/obstacles.h"
#include "picker_ops.h"

using namespace duet;
using namespace duet::bench_ops;

namespace {

double cpuNow() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct DrrtRun {
  bool ok = false;
  double cost = 0.0, wall = 0.0, cpu = 0.0, roadmap_wall = 0.0;
  long iterations = 0;
  double lower_bound = 0.0;
  const char* status = "";
  bool converged = false, valid = true;
};

double g_best_first = 1.0;
long g_iterations = 0;  // > 0: deterministic mode (iteration limit, no time limit)

// A dRRT* variant of the mode comparison (--modes).
struct Variant {
  const char* name;
  planners::DrrtMode mode;
  bool densify;  // the DrrtOptions defaults (grown roadmaps) instead of the oracle's fixed ones
  bool anytime;  // no early stop: neither the lower bound nor the certification sweep
};
const Variant* g_variant = nullptr;
planners::DrrtResult g_last;  // the last query's full result (mode comparison)

DrrtRun runDrrt(const core::Problem& p, double time_limit, int vertices, std::uint64_t seed) {
  planners::PickerOracle::Options opt;
  opt.drrt.best_first_probability = g_best_first;
  if (g_variant) {
    const planners::DrrtOptions defaults;
    opt.drrt.mode = g_variant->mode;
    if (g_variant->densify) opt.drrt.densify_every = defaults.densify_every;
    if (g_variant->anytime) {
      opt.drrt.stop_at_lower_bound = false;
      opt.drrt.patience = 0;
      opt.drrt.certify = false;
    }
  }
  opt.planner = planners::PickerOracle::Options::Planner::kDrrt;
  opt.drrt.time_limit_s = g_iterations > 0 ? 0.0 : time_limit;
  opt.drrt.max_iterations = g_iterations;
  opt.drrt.seed = seed;
  opt.prm.vertices = vertices;
  opt.prm.seed = 1 + 2 * (seed - 1);
  planners::PickerOracle oracle(p, opt);
  DrrtRun out;
  const double w0 = wallNow();
  oracle.roadmap(0);
  out.roadmap_wall = wallNow() - w0;
  const core::Transfer t = feasibleTransfer(p);
  const double w1 = wallNow(), c1 = cpuNow();
  const core::MotionResult m = oracle.transfer(t);
  out.wall = wallNow() - w1;
  out.cpu = cpuNow() - c1;
  out.ok = m.planned();
  out.iterations = oracle.lastDrrt().iterations;
  out.lower_bound = oracle.lastDrrt().lower_bound;
  out.status = duet::toString(oracle.lastDrrt().status).data();
  out.converged = oracle.lastDrrt().converged;
  g_last = oracle.lastDrrt();
  if (out.ok) {
    out.cost = std::max(m.length[0], m.length[1]);
    out.valid = exactValid(p, oracle.transferPaths(t));
  }
  return out;
}

// k-nearest queries of every point among n uniform points in [0, 1]^d (PRM* k), by the
// kd-tree and by brute force; prints both times and checks that the answers agree.
int knnBench(int n, int d) {
  core::Xoshiro256 rng(9);
  std::vector<planners::State> pts;
  for (int i = 0; i < n; ++i) {
    planners::State p(d);
    for (int j = 0; j < d; ++j) p[j] = rng.uniform01();
    pts.push_back(p);
  }
  const int k = planners::prmStarK(n, d) + 1;
  const double c0 = cpuNow();
  const planners::KdTree tree(pts);
  std::vector<std::vector<int>> a;
  for (const auto& p : pts) a.push_back(tree.nearest(p, k));
  const double c1 = cpuNow();
  std::vector<std::vector<int>> b;
  for (const auto& p : pts) b.push_back(planners::bruteForceNearest(pts, p, k));
  const double c2 = cpuNow();
  std::printf(
      "knn n=%d d=%d k=%d: kd-tree (build + %d queries) %.4f s CPU, brute force %.4f s CPU, answers %s\n", n,
      d, k, n, c1 - c0, c2 - c1, a == b ? "equal" : "DIFFER");
  return a == b ? 0 : 1;
}

// Mode comparison: every query with each variant; one CSV row per (query, variant). The
// improvements column lists "seconds:cost" at every improvement (anytime curve).
int modesBench(const std::string& csv, int n_random, int n_corridor, double time_limit, double anytime_time,
               int vertices) {
  static const Variant kVariants[] = {
      {"sweep", planners::DrrtMode::kSweep, false, false},
      {"paper", planners::DrrtMode::kPaper, false, false},
      {"paper-densify", planners::DrrtMode::kPaper, true, false},
      {"paper-densify-anytime", planners::DrrtMode::kPaper, true, true},
  };
  std::ofstream out(csv);
  if (!out) {
    std::cerr << "duet_bench_drrt: cannot write " << csv << "\n";
    return 2;
  }
  out << "query,kind,variant,ok,valid,cost,wall_s,cpu_s,first_solution_s,iterations,converged,lower_bound,"
         "informed,random,best_first,rewires,added0,added1,certify_iteration,status,improvements\n";
  for (int q = 0; q < n_corridor + n_random; ++q) {
    const bool is_corridor = q < n_corridor;
    const core::Problem p =
        is_corridor ? corridor(static_cast<std::uint64_t>(q + 1)) : randomInstance(q - n_corridor);
    for (const Variant& v : kVariants) {
      g_variant = &v;
      const DrrtRun d = runDrrt(p, v.anytime ? anytime_time : time_limit, vertices, 1);
      const planners::DrrtResult& r = g_last;
      std::string imp;
      for (std::size_t i = 0; i < r.improvements.size(); ++i) {
        char b[64];
        std::snprintf(b, sizeof b, "%s%.6f:%.9f", i ? ";" : "", r.improvement_times_s[i],
                      r.improvements[i].second);
        imp += b;
      }
      char line[1024];
      std::snprintf(line, sizeof line,
                    "%d,%s,%s,%d,%d,%.9f,%.4f,%.4f,%.6f,%ld,%d,%.9f,%ld,%ld,%ld,%ld,%d,%d,%ld,%s,", q,
                    is_corridor ? "corridor" : "random", v.name, d.ok ? 1 : 0, d.valid ? 1 : 0, d.cost,
                    d.wall, d.cpu, r.improvement_times_s.empty() ? -1.0 : r.improvement_times_s.front(),
                    d.iterations, d.converged ? 1 : 0, d.lower_bound, r.informed_expansions,
                    r.random_expansions, r.best_first_expansions, r.rewires, r.added_vertices[0],
                    r.added_vertices[1], r.certify_iteration, d.status);
      out << line << imp << "\n";
      std::cout << line << std::endl;
    }
    g_variant = nullptr;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int n_random = 70, n_corridor = 30, vertices = 1500, long_subset = 10, long_runs = 3;
  double time_limit = 3.0, long_time = 10.0;
  std::string csv = "bench/out/drrt.csv", modes_csv;
  double anytime_time = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout
          << "duet_bench_drrt [--random N] [--corridors M] [--time-limit S] [--vertices V] [--long-subset "
             "K]\n"
             "                [--long-runs R] [--long-time S] [--best-first P] [--iterations I]\n"
             "                [--csv FILE]\n"
             "duet_bench_drrt --modes FILE [--anytime-time S] [--random N] [--corridors M]  (dRRT* modes)\n"
             "duet_bench_drrt --knn N   (kd-tree against brute-force k nearest, N points, d = 2 and 7)\n";
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "duet_bench_drrt: option " << a << " needs a value\n";
      return 2;
    }
    const std::string v = argv[++i];
    try {
      if (a == "--random")
        n_random = std::stoi(v);
      else if (a == "--corridors")
        n_corridor = std::stoi(v);
      else if (a == "--time-limit")
        time_limit = std::stod(v);
      else if (a == "--vertices")
        vertices = std::stoi(v);
      else if (a == "--long-subset")
        long_subset = std::stoi(v);
      else if (a == "--long-runs")
        long_runs = std::stoi(v);
      else if (a == "--long-time")
        long_time = std::stod(v);
      else if (a == "--csv")
        csv = v;
      else if (a == "--best-first")
        g_best_first = std::stod(v);
      else if (a == "--iterations")
        g_iterations = std::stol(v);
      else if (a == "--modes")
        modes_csv = v;
      else if (a == "--anytime-time")
        anytime_time = std::stod(v);
      else if (a == "--knn")
        return knnBench(std::stoi(v), 2) | knnBench(std::stoi(v), 7);
      else {
        std::cerr << "duet_bench_drrt: unknown option " << a << "\n";
        return 2;
      }
    } catch (const std::exception&) {
      std::cerr << "duet_bench_drrt: bad value for " << a << ": " << v << "\n";
      return 2;
    }
  }
  if (!modes_csv.empty())
    return modesBench(modes_csv, n_random, n_corridor, time_limit, anytime_time, vertices);
  std::ofstream out(csv);
  if (!out) {
    std::cerr << "duet_bench_drrt: cannot write " << csv << "\n";
    return 2;
  }
  out << "query,kind,fast_ok,fast_cost,fast_wall_s,drrt_ok,drrt_cost,drrt_wall_s,drrt_cpu_s,iterations,"
         "converged,"
         "valid,roadmap_wall_s,best_long,ratio,shortest_paths_max,roadmap_lower_bound,drrt_status\n";
  int fast_ok = 0, drrt_ok = 0, both = 0, fast_above = 0, invalid = 0, converged = 0;
  double max_wall = 0.0, max_cpu = 0.0, max_ratio = 0.0, sum_ratio = 0.0, min_fast_over_drrt = 1e300;
  int ratios = 0, corridor_ok = 0;
  const int total = n_random + n_corridor;
  for (int q = 0; q < total; ++q) {
    const bool is_corridor = q < n_corridor;
    const core::Problem p =
        is_corridor ? corridor(static_cast<std::uint64_t>(q + 1)) : randomInstance(q - n_corridor);
    planners::PickerOracle::Options fo;
    fo.drrt_fallback = false;
    planners::PickerOracle fast(p, fo);
    const double w0 = wallNow();
    const core::Transfer query = feasibleTransfer(p);
    const core::MotionResult fm = fast.transfer(query);
    const double fast_wall = wallNow() - w0;
    const double fast_cost = fm.planned() ? std::max(fm.length[0], fm.length[1]) : 0.0;
    const core::OperationLengths sp = fast.estimateTransfer(query);
    const DrrtRun d = runDrrt(p, time_limit, vertices, 1);
    fast_ok += fm.planned();
    drrt_ok += d.ok;
    corridor_ok += is_corridor && d.ok;
    invalid += d.ok && !d.valid;
    converged += d.converged;
    max_wall = std::max(max_wall, d.wall);
    max_cpu = std::max(max_cpu, d.cpu);
    if (fm.planned() && d.ok) {
      ++both;
      fast_above += fast_cost > d.cost * (1.0 + 1e-9);
      min_fast_over_drrt = std::min(min_fast_over_drrt, d.cost / fast_cost);
    }
    double best_long = 0.0, ratio = 0.0;
    if (q < long_subset && d.ok) {
      best_long = d.cost;
      for (int run = 0; run < long_runs; ++run) {
        const DrrtRun l = runDrrt(p, long_time, vertices, static_cast<std::uint64_t>(2 + run));
        if (l.ok && l.valid) best_long = std::min(best_long, l.cost);
      }
      ratio = d.cost / best_long;
      max_ratio = std::max(max_ratio, ratio);
      sum_ratio += ratio;
      ++ratios;
    }
    char line[640];
    std::snprintf(line, sizeof line,
                  "%d,%s,%d,%.9f,%.4f,%d,%.9f,%.4f,%.4f,%ld,%d,%d,%.3f,%.9f,%.6f,%.9f,%.9f,%s", q,
                  is_corridor ? "corridor" : "random", fm.planned() ? 1 : 0, fast_cost, fast_wall,
                  d.ok ? 1 : 0, d.cost, d.wall, d.cpu, d.iterations, d.converged ? 1 : 0, d.valid ? 1 : 0,
                  d.roadmap_wall, best_long, ratio, std::max(sp[0], sp[1]), d.lower_bound, d.status);
    out << line << "\n";
    std::cout << line << std::endl;
  }
  std::printf("\nqueries %d (%d corridor swaps, %d random)\n", total, n_corridor, n_random);
  std::printf("fast planner: %d/%d planned\n", fast_ok, total);
  std::printf(
      "dRRT* (%.1f s): %d/%d planned (corridors %d/%d), %d converged (certificate), %d invalid paths\n",
      time_limit, drrt_ok, total, corridor_ok, n_corridor, converged, invalid);
  std::printf("dRRT* per query: max wall %.3f s, max CPU %.3f s\n", max_wall, max_cpu);
  std::printf("both planned %d: fast cost above dRRT* in %d; min dRRT*/fast cost %.9f\n", both, fast_above,
              both ? min_fast_over_drrt : 0.0);
  if (ratios)
    std::printf("cost vs best of %d runs x %.0f s (first %d queries): mean ratio %.5f, max %.5f\n",
                long_runs + 1, long_time, ratios, sum_ratio / ratios, max_ratio);
  return 0;
}
