// TOM against the optimum on generated picker instances (docs/benchmarks.md, "Exact
// optima and certified gaps"): for each n and seed, `duet generate picker -n N --seed S
// --radius 0` (no obstacles, pick_drop 0), straight motions, then through the facade
// (duet::solve, what `duet solve` runs):
//   tom    --bound: TOM's plan and the lower bound of core/rearrangement_bound.h;
//   exact  --bound: the exact method within the time limit: the proven optimum, or its
//          best plan and certified bound;
//   exhaustive (--reference, n <= 14): the DP's optimum, to check the exact one.
// One CSV row per instance on stdout (or --csv FILE):
//   n,seed,space,tom_cost,tom_bound,tom_time_s (TOM and its bound, wall),exact_status,exact_cost,exact_bound,
//   exact_time_s,tom_gap_true,tom_gap_certified,exhaustive_cost,exhaustive_time_s,
//   tom_cpu_s,exact_cpu_s   (times: wall of the whole duet::solve call; CPU of this process)
// tom_gap_true = TOM / optimum - 1 when the exact method proved its plan, else empty;
// tom_gap_certified = (TOM - best bound) / best bound (an upper bound on the true gap).
// Usage: exact_gap_bench --n 14,16 --seeds 1-10 [--space paired|general]
//        [--time-limit 300] [--reference] [--split] [--csv FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement_bound.h"
#include "duet/facade/solve.h"

namespace {

std::vector<int> parseList(const std::string& s) {
  std::vector<int> out;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = s.find(',', i);
    if (j == std::string::npos) j = s.size();
    const std::string item = s.substr(i, j - i);
    const std::size_t dash = item.find('-');
    if (dash != std::string::npos) {
      for (int k = std::stoi(item.substr(0, dash)); k <= std::stoi(item.substr(dash + 1)); ++k)
        out.push_back(k);
    } else {
      out.push_back(std::stoi(item));
    }
    i = j + 1;
  }
  return out;
}

std::string num(double x) {
  if (std::isnan(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> ns{14}, seeds{1};
  std::string space_name = "paired", csv;
  double time_limit = 300.0;
  bool reference = false, split = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--n") {
      ns = parseList(next());
    } else if (a == "--seeds") {
      seeds = parseList(next());
    } else if (a == "--space") {
      space_name = next();
    } else if (a == "--time-limit") {
      time_limit = std::stod(next());
    } else if (a == "--reference") {
      reference = true;
    } else if (a == "--split") {
      split = true;
    } else if (a == "--csv") {
      csv = next();
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const auto space = duet::parseEnum<duet::core::PlanSpace>(space_name);
  if (!space) {
    std::fprintf(stderr, "--space must be paired or general\n");
    return 2;
  }
  std::FILE* out = csv.empty() ? stdout : std::fopen(csv.c_str(), "w");
  if (out == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", csv.c_str());
    return 2;
  }
  std::fprintf(out,
               "n,seed,space,tom_cost,tom_bound,tom_time_s,exact_status,exact_cost,exact_bound,exact_time_s,"
               "tom_gap_true,tom_gap_certified,exhaustive_cost,exhaustive_time_s,tom_cpu_s,exact_cpu_s\n");
  int disagreements = 0;
  for (int n : ns) {
    for (int seed : seeds) {
      duet::core::PickerGeneratorOptions g;
      g.objects = n;
      g.seed = static_cast<std::uint64_t>(seed);
      g.arm_radius = 0.0;
      g.split_reach = split;
      const duet::core::Problem problem = duet::core::generatePicker(g);
      duet::SolveRequest request;
      request.planner = "straight";
      request.space = *space;
      request.time_limit_s = time_limit;
      request.bound = true;
      request.method = "tom";
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const duet::SolveReport tom = duet::solve(problem, request);
      const double tom_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double tom_cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      request.method = "exact";
      const std::clock_t c1 = std::clock();
      const duet::SolveReport exact = duet::solve(problem, request);
      const double exact_cpu = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
      const bool proven =
          exact.result.status == duet::core::SolveStatus::kSolved && exact.result.tour_optimal;
      const double tom_cost = tom.result.cost;
      const double best_bound = std::max(tom.bound, exact.bound);
      const double true_gap = proven ? tom_cost / exact.result.cost - 1.0 : std::nan("");
      double ex_cost = std::nan(""), ex_time = std::nan("");
      if (reference && n <= 14) {
        request.method = "exhaustive";
        request.bound = false;
        const duet::SolveReport ex = duet::solve(problem, request);
        if (ex.result.status == duet::core::SolveStatus::kSolved) {
          ex_cost = ex.result.cost;
          ex_time = ex.result.time_s;
          const double tol = 1e-9 * std::max(1.0, ex_cost);
          if ((proven && std::abs(exact.result.cost - ex_cost) > tol) || exact.bound > ex_cost + tol ||
              tom.bound > ex_cost + tol) {
            ++disagreements;
            std::fprintf(
                stderr,
                "DISAGREEMENT n = %d seed %d: exact %.12g bound %.12g tom bound %.12g exhaustive %.12g\n", n,
                seed, exact.result.cost, exact.bound, tom.bound, ex_cost);
          }
        }
      }
      std::fprintf(out, "%d,%d,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", n, seed, space_name.c_str(),
                   num(tom_cost).c_str(), num(tom.bound).c_str(), num(tom_wall).c_str(),
                   std::string(duet::toString(exact.result.status)).c_str(), num(exact.result.cost).c_str(),
                   num(exact.bound).c_str(), num(exact.result.time_s).c_str(), num(true_gap).c_str(),
                   num(duet::core::certifiedGap(tom_cost, best_bound)).c_str(), num(ex_cost).c_str(),
                   num(ex_time).c_str(), num(tom_cpu).c_str(), num(exact_cpu).c_str());
      std::fflush(out);
    }
  }
  if (out != stdout) std::fclose(out);
  if (disagreements > 0) std::fprintf(stderr, "%d disagreements\n", disagreements);
  return disagreements > 0 ? 1 : 0;
}
