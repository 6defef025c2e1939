// The picker planners' costs and where dRRT* still runs (docs/benchmarks.md, "Picker
// planners: exact fast paths in --planner drrt and the default planner's cost").
//
//   duet_bench_picker_planner --problem FILE [--threads T]
//       eager TOM (general space) with the `drrt` planner's oracle (PickerOracle, kDrrt,
//       exact_first): cost, time, queries, dRRT* queries and how many of them ran
//       because no bound proved the fast motion no costlier.
//   duet_bench_picker_planner --ops REF.csv [--csv OUT] [--only Q]
//       the 100 two-disc operations of duet_bench_drrt (30 corridor swaps, 70 random
//       transfers; same generators and seeds, copied from bench/drrt_bench.cpp), each
//       planned by the default planner (fast: shortest paths, coordination, detours,
//       dRRT* fallback), fast-only and drrt (exact_first). REF.csv is a duet_bench_drrt
//       CSV (docs/benchmarks-drrt.csv): its dRRT* costs (3 s run and the best of the long
//       runs) join the best known cost, the minimum over every planner and run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "duet/core/picker_generator.h"
#include "duet/core/random.h"
#include "duet/core/rearrangement.h"
#include "duet/facade/io.h"
#include "duet/geometry/clearance.h"
#include "duet/planners/picker_oracle.h"
#include "duet/planners/two_disc_coordination.h"
#include "duet/scene/obstacles.h"
#include "picker_ops.h"

using namespace duet;
using namespace duet::bench_ops;

namespace {

bool g_verbose = false;  // --only: print each planner's paths

struct Run {
  bool ok = false, valid = false;
  double cost = 0.0, wall = 0.0;
  int drrt = 0;
};

Run runOne(const core::Problem& p, const planners::PickerOracle::Options& opt) {
  planners::PickerOracle oracle(p, opt);
  const core::Transfer t = feasibleTransfer(p);
  const double w0 = wallNow();
  const core::MotionResult m = oracle.transfer(t);
  Run r;
  r.wall = wallNow() - w0;
  r.ok = m.planned();
  r.drrt = oracle.drrtQueries();
  if (r.ok) {
    r.cost = std::max(m.length[0], m.length[1]);
    const core::OperationPaths paths = oracle.transferPaths(t);
    r.valid = exactValid(p, paths);
    if (g_verbose) {
      const core::OperationLengths sp = oracle.estimateTransfer(t);
      std::printf("transfer (%d, %d): lengths %.9f %.9f, estimates %.9f %.9f\n", t.object[0], t.object[1],
                  m.length[0], m.length[1], sp[0], sp[1]);
      for (std::size_t k = 0; k < 2; ++k) {
        std::printf("  arm %zu:", k);
        for (const core::Waypoint& w : paths[k]) std::printf(" %.4f:(%.5f, %.5f)", w.t, w.q[0], w.q[1]);
        std::printf("\n");
      }
    }
  }
  return r;
}

int opsBench(const std::string& ref_csv, const std::string& out_csv, int only) {
  // query -> (drrt_ok, drrt_cost, best_long) of the reference CSV.
  std::map<int, std::array<double, 3>> ref;
  {
    std::ifstream in(ref_csv);
    if (!in) {
      std::cerr << "cannot read " << ref_csv << "\n";
      return 2;
    }
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      if (f.size() < 16) continue;
      ref[std::stoi(f[0])] = {std::stod(f[5]), std::stod(f[6]), std::stod(f[13])};
    }
  }
  std::ofstream out(out_csv);
  out << "query,kind,default_ok,default_cost,default_wall_s,default_drrt,fast_only_ok,fast_only_cost,"
         "exact_first_ok,exact_first_cost,exact_first_drrt,ref_drrt_cost,ref_best_long,best_known,ratio,"
         "valid\n";
  int within = 0, planned = 0, n = 0;
  double worst = 0.0, sum = 0.0, max_wall = 0.0;
  for (int q = 0; q < 100; ++q) {
    if (only >= 0 && q != only) continue;
    const bool is_corridor = q < 30;
    const core::Problem p =
        is_corridor ? corridor(static_cast<std::uint64_t>(q + 1)) : randomInstance(q - 30);
    planners::PickerOracle::Options dflt;
    planners::PickerOracle::Options fo;
    fo.drrt_fallback = false;
    planners::PickerOracle::Options ef;
    ef.planner = planners::PickerOracle::Options::Planner::kDrrt;
    ef.exact_first = true;
    const Run d = runOne(p, dflt), f = runOne(p, fo), e = runOne(p, ef);
    double best = 1e300;
    for (const Run* r : {&d, &f, &e})
      if (r->ok && r->valid) best = std::min(best, r->cost);
    const auto it = ref.find(q);
    double ref_drrt = 0.0, ref_long = 0.0;
    if (it != ref.end()) {
      if (it->second[0] > 0.5) {
        ref_drrt = it->second[1];
        best = std::min(best, ref_drrt);
      }
      if (it->second[2] > 0.0) {
        ref_long = it->second[2];
        best = std::min(best, ref_long);
      }
    }
    const double ratio = d.ok && best < 1e300 ? d.cost / best : 0.0;
    ++n;
    if (d.ok) {
      ++planned;
      within += ratio <= 1.005;
      worst = std::max(worst, ratio);
      sum += ratio;
    }
    max_wall = std::max(max_wall, d.wall);
    char line[512];
    std::snprintf(line, sizeof line, "%d,%s,%d,%.9f,%.4f,%d,%d,%.9f,%d,%.9f,%d,%.9f,%.9f,%.9f,%.6f,%d", q,
                  is_corridor ? "corridor" : "random", d.ok, d.cost, d.wall, d.drrt, f.ok, f.cost, e.ok,
                  e.cost, e.drrt, ref_drrt, ref_long, best < 1e300 ? best : 0.0, ratio, d.ok ? d.valid : 1);
    out << line << "\n";
    std::cout << line << std::endl;
  }
  std::printf(
      "default planner: %d/%d planned, %d within 0.5 %% of the best known, mean ratio %.5f, max %.5f, "
      "max wall %.3f s\n",
      planned, n, within, planned ? sum / planned : 0.0, worst, max_wall);
  return 0;
}

int problemBench(const std::string& file, int threads) {
  const core::Problem p = readProblem(file);
  planners::PickerOracle::Options opt;
  opt.planner = planners::PickerOracle::Options::Planner::kDrrt;
  opt.exact_first = true;
  planners::PickerOracle oracle(p, opt);
  if (threads > 0) oracle.setThreads(threads);
  auto method = core::makeMethod("tom", 1);
  const double w0 = wallNow();
  const core::SolveResult r = core::solveRearrangement(
      oracle, *method,
      {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kEager, .time_limit_s = 300.0});
  std::printf("cost %.9f wall %.3f queries %lld failed %lld drrt %d (found %d) unproven %d\n", r.cost,
              wallNow() - w0, static_cast<long long>(oracle.stats().queries()),
              static_cast<long long>(oracle.stats().failed_queries), oracle.drrtQueries(),
              oracle.drrtSuccesses(), oracle.exactFirstDrrtRuns());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string problem, ops, csv = "bench/out/picker-planner-ops.csv";
  int threads = 0, only = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--problem")
      problem = v;
    else if (a == "--ops")
      ops = v;
    else if (a == "--csv")
      csv = v;
    else if (a == "--only") {
      only = std::stoi(v);
      g_verbose = true;
    } else if (a == "--threads")
      threads = std::stoi(v);
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  if (!problem.empty()) return problemBench(problem, threads);
  if (!ops.empty()) return opsBench(ops, csv, only);
  std::cerr << "usage: duet_bench_picker_planner --problem FILE [--threads T] | --ops REF.csv [--csv OUT]\n";
  return 2;
}
