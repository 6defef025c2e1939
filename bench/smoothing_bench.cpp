// Smoothing of TOM plans (planners/smoothing.h; paper Section VIII-C, Fig. 9): for picker
// instances (obstacles) and Kuka instances over n and seeds, plan with TOM (lazy
// evaluation) on the domain's motion oracle, smooth, verify the schedule with the
// independent checker, and write one CSV row per (instance, stage):
//
//   duet_bench_smoothing [--domain picker|kuka|both] [--picker-n 4,8,...] [--kuka-n 2,4,...]
//                        [--seeds 1,2] [--obstacles 3] [--dwell 0] [--csv FILE] [--example PREFIX]
//                        [--kuka-side 0.05]
//
// Columns: domain, n, seed, method, synchronous duration (s), diagram duration (s), refined
// duration (s), improvement (% of the synchronous duration, by the best schedule), the
// lower bound max_k T_k (s),
// diagram time (s), refine time (s), plus the refine status and whether the checker
// accepted the schedule. A header comment records the version, host and options.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "duet/base/version.h"
#include "duet/check/plan_checker.h"
#include "duet/core/duration.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/core/kuka_generator.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
#include "duet/planners/kuka_oracle.h"
#include "duet/planners/picker_oracle.h"
#include "duet/planners/smoothing.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/picker_reachability.h"

using namespace duet;

namespace {

std::vector<int> parseList(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stoi(item));
  return out;
}

struct Args {
  std::string domain = "both";
  std::vector<int> picker_n{4, 8, 12, 16, 20, 24};
  std::vector<int> kuka_n{2, 4, 6, 8};
  std::vector<int> seeds{1, 2};
  int obstacles = 3;
  double dwell = 0.0;
  double kuka_side = 0.05;  // Kuka cuboid footprint side, metres (height twice that)
  std::string csv;
};

std::string
    g_example;  // --example PREFIX: write PREFIX-problem.json and PREFIX-smoothed.json of the last row

void row(std::ostream& out, const char* domain, int n, int seed, const core::Solution& sync,
         const core::Problem& p) {
  const planners::SmoothingResult r = planners::smoothSolution(p, sync);
  if (!g_example.empty()) {
    core::writeFileAtomic(g_example + "-problem.json", core::formatProblem(p));
    core::writeFileAtomic(g_example + "-smoothed.json", core::formatSolution(r.solution, p));
  }
  const check::CheckReport rep = check::checkSolution(p, r.solution);
  const double best = r.duration();
  const double improvement =
      r.synchronous_duration > 0.0 ? 100.0 * (r.synchronous_duration - best) / r.synchronous_duration : 0.0;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s,%d,%d,tom,%.6f,%.6f,%.6f,%.3f,%.6f,%.4f,%.4f,%.4f,%s,%zu,%lld,%d,\"%s\",%s\n", domain, n,
                seed, r.synchronous_duration, r.diagram_duration, r.refined_duration, improvement,
                r.lower_bound, r.diagram_time_s, r.refine_time_s, r.total_time_s, r.diagram_status.c_str(),
                r.diagram_nodes, r.collision_tests, r.diagram_rounds, r.refine_status.c_str(),
                rep.valid() ? "valid" : ("INVALID " + rep.violations.front().rule).c_str());
  out << line;
  out.flush();
  if (&out != &std::cout) std::cerr << line;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--domain")
      a.domain = v;
    else if (k == "--picker-n")
      a.picker_n = parseList(v);
    else if (k == "--kuka-n")
      a.kuka_n = parseList(v);
    else if (k == "--seeds")
      a.seeds = parseList(v);
    else if (k == "--obstacles")
      a.obstacles = std::stoi(v);
    else if (k == "--dwell")
      a.dwell = std::stod(v);
    else if (k == "--csv")
      a.csv = v;
    else if (k == "--kuka-side")
      a.kuka_side = std::stod(v);
    else if (k == "--example")
      g_example = v;
    else {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  std::ofstream file;
  if (!a.csv.empty()) file.open(a.csv);
  std::ostream& out = a.csv.empty() ? std::cout : file;
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  out << "# duet_bench_smoothing, " << duet::versionLine() << ", host " << host << ", obstacles "
      << a.obstacles << ", dwell " << a.dwell << " s, kuka cuboid side " << a.kuka_side
      << " m, TOM lazy, general space\n";
  out << "domain,n,seed,method,synchronous_duration_s,diagram_duration_s,refined_duration_s,improvement_pct,"
         "lower_bound_s,diagram_time_s,refine_time_s,total_time_s,diagram_status,diagram_nodes,collision_"
         "tests,diagram_"
         "rounds,refine_status,check\n";
  auto method = core::makeMethod("tom", 1);
  const core::SolveOptions solve{
      .space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 120.0};
  if (a.domain == "picker" || a.domain == "both") {
    for (int n : a.picker_n) {
      for (int seed : a.seeds) {
        core::PickerGeneratorOptions gen;
        gen.objects = n;
        gen.obstacles = a.obstacles;
        gen.seed = static_cast<std::uint64_t>(seed);
        gen.pose_reachable = scene::pickerReachabilityHook();
        core::Problem p = core::generatePicker(gen);
        p.timing.dwell = a.dwell;
        planners::PickerOracle oracle(p);
        const core::SolveResult sr = core::solveRearrangement(oracle, *method, solve);
        if (sr.status != core::SolveStatus::kSolved) {
          std::cerr << "picker n=" << n << " seed=" << seed << ": TOM found no plan\n";
          continue;
        }
        row(out, "picker", n, seed, core::toSolution(oracle, sr), p);
      }
    }
  }
  if (a.domain == "kuka" || a.domain == "both") {
    for (int n : a.kuka_n) {
      for (int seed : a.seeds) {
        core::KukaGeneratorOptions gen;
        gen.objects = n;
        gen.seed = static_cast<std::uint64_t>(seed);
        gen.object_size = {a.kuka_side, a.kuka_side, 2.0 * a.kuka_side};
        gen.home_tool_point = scene::homeToolPoint;
        gen.pose_reachable = scene::kukaReachabilityHook();
        core::Problem p;
        try {
          p = core::generateKuka(gen);
        } catch (const core::ModelError& e) {
          std::cerr << "kuka n=" << n << " seed=" << seed << ": " << e.what() << "\n";
          continue;
        }
        p.timing.dwell = a.dwell;
        planners::KukaOracle oracle(p);
        const core::SolveResult sr = core::solveRearrangement(oracle, *method, solve);
        if (sr.status != core::SolveStatus::kSolved) {
          std::cerr << "kuka n=" << n << " seed=" << seed << ": TOM found no plan: " << sr.message << "\n";
          continue;
        }
        row(out, "kuka", n, seed, core::toSolution(oracle, sr), p);
      }
    }
  }
  return 0;
}
