// The rearrangement MILP (core/rearrangement_milp.h) against independent references on
// `duet generate picker` instances (r = 0, no obstacles, straight-line oracle):
//  * a brute-force enumeration of every plan of the space, costed by core::planCost
//    over core::straightLineLengths (not by the oracle, not by the MILP);
//  * the exhaustive DP (itself tested against the same brute force);
//  * the plan checker (what `duet check` runs) on every solution;
//  * the query count of paper Eq. 6 for even n in the paired space;
//  * the exported compact (MTZ) model solved by our branch-and-cut without handlers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "duet/check/plan_checker.h"
#include "duet/core/motion_oracle.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
#include "duet/core/rearrangement_milp.h"
#include "duet/milp/mip_solver.h"
#include "test_oracles.h"

using namespace duet;
using core::kIdle;
using core::PlanSpace;
using core::SolveStatus;
using core::Transfer;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

core::Problem instance(int n, std::uint64_t seed, bool split) {
  core::PickerGeneratorOptions g;
  g.objects = n;
  g.seed = seed;
  g.arm_radius = 0.0;
  g.object_radius = 0.01;
  g.split_reach = split;
  g.pick_drop = seed % 2 == 0 ? 0.0 : 0.05;
  return core::generatePicker(g);
}

double permutations(int n, int k) {
  double p = 1.0;
  for (int i = 0; i < k; ++i) p *= n - i;
  return n >= k ? p : 0.0;
}

bool relClose(double a, double b, double rel = 1e-9) {
  return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}

double referenceCost(const core::Problem& p, const core::Plan& plan) {
  return core::planCost(p.cost, plan, core::straightLineLengths(p, plan)).total;
}

// Minimum over every plan of the space by plain enumeration of transfer sequences.
double bruteForceOptimum(const core::Problem& p, PlanSpace space) {
  const int n = p.numObjects();
  if (n == 0) return 0.0;
  std::vector<char> moved(static_cast<std::size_t>(n), 0);
  core::Plan plan;
  double best = kInf;
  int idle_used = 0;
  std::function<void(int)> rec = [&](int left) {
    if (left == 0) {
      best = std::min(best, referenceCost(p, plan));
      return;
    }
    for (int a = -1; a < n; ++a) {
      if (a >= 0 && (moved[static_cast<std::size_t>(a)] || !p.reaches(0, a))) continue;
      for (int b = -1; b < n; ++b) {
        if (b >= 0 && (b == a || moved[static_cast<std::size_t>(b)] || !p.reaches(1, b))) continue;
        if (a < 0 && b < 0) continue;
        const bool idle = a < 0 || b < 0;
        if (idle && space == PlanSpace::kPaired && idle_used >= n % 2) continue;
        if (a >= 0) moved[static_cast<std::size_t>(a)] = 1;
        if (b >= 0) moved[static_cast<std::size_t>(b)] = 1;
        idle_used += idle ? 1 : 0;
        plan.transfers.push_back(Transfer{{a, b}});
        rec(left - (idle ? 1 : 2));
        plan.transfers.pop_back();
        idle_used -= idle ? 1 : 0;
        if (a >= 0) moved[static_cast<std::size_t>(a)] = 0;
        if (b >= 0) moved[static_cast<std::size_t>(b)] = 0;
      }
    }
  };
  rec(n);
  return best;
}

struct Outcome {
  core::SolveResult result;
  bool valid = false;
};

Outcome run(const core::Problem& p, const std::string& method, PlanSpace space, core::Evaluation eval,
            core::MotionOracle* oracle_in = nullptr) {
  core::StraightLineOracle own(p);
  core::MotionOracle& oracle = oracle_in ? *oracle_in : own;
  auto m = core::makeMethod(method, 7);
  REQUIRE(m);
  Outcome o;
  o.result = core::solveRearrangement(oracle, *m, {.space = space, .evaluation = eval, .time_limit_s = 120.0});
  if (o.result.status == SolveStatus::kSolved) {
    const check::CheckReport report = check::checkSolution(p, core::toSolution(oracle, o.result));
    for (const auto& v : report.violations) WARN(method << ": op " << v.operation << " [" << v.rule << "] " << v.message);
    o.valid = report.valid();
    CHECK(!core::planDefect(p, o.result.plan, o.result.space));
    CHECK(relClose(o.result.cost, referenceCost(p, o.result.plan)));
  }
  return o;
}

void battery(int n, std::uint64_t seed, bool split, bool brute) {
  const core::Problem p = instance(n, seed, split);
  for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
    INFO("n = " << n << ", seed " << seed << ", split " << split << ", space " << core::planSpaceName(space));
    const Outcome mi = run(p, "milp", space, core::Evaluation::kEager);
    if (core::spaceInfeasibility(p, space)) {
      CHECK(mi.result.status == SolveStatus::kInfeasible);
      CHECK(!mi.result.message.empty());
      continue;
    }
    REQUIRE(mi.result.status == SolveStatus::kSolved);
    CHECK(mi.valid);
    CHECK(mi.result.tour_optimal);
    const Outcome ex = run(p, "exhaustive", space, core::Evaluation::kEager);
    REQUIRE(ex.result.status == SolveStatus::kSolved);
    CHECK(relClose(mi.result.cost, ex.result.cost));
    if (brute) CHECK(relClose(mi.result.cost, bruteForceOptimum(p, space)));
    if (space == PlanSpace::kPaired && n % 2 == 0 && !split) {
      const double eq6 = permutations(n, 2) + permutations(n, 2) * permutations(n - 2, 2) + 2 * permutations(n, 2);
      CHECK(static_cast<double>(mi.result.planner_queries) == eq6);
    }
  }
}

}  // namespace

TEST_CASE("MILP optimum equals exhaustive and brute force, n = 1..6", "[core][milp]") {
  for (int n = 1; n <= 6; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (bool split : {false, true}) battery(n, seed, split, n <= 5);
    }
  }
}

TEST_CASE("MILP optimum equals exhaustive: n = 1..8, 20 seeds", "[core][milp][full]") {
  for (int n = 1; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      for (bool split : {false, true}) battery(n, seed, split, n <= 6);
    }
  }
}

TEST_CASE("lazy MILP with 20% of the motions failing", "[core][milp][lazy]") {
  int solved = 0;
  for (int n = 2; n <= 6; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const core::Problem p = instance(n, seed, seed % 2 == 0);
      for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
        if (core::spaceInfeasibility(p, space)) continue;
        INFO("n = " << n << ", seed " << seed << ", " << core::planSpaceName(space));
        const test::FailingOracle::Options fo{.random_fraction = 0.2, .seed = seed * 31 + static_cast<std::uint64_t>(n)};
        test::FailingOracle ref_oracle(p, fo);
        const Outcome ref = run(p, "exhaustive", space, core::Evaluation::kEager, &ref_oracle);
        test::FailingOracle oracle(p, fo);
        const Outcome o = run(p, "milp", space, core::Evaluation::kLazy, &oracle);
        if (o.result.status == SolveStatus::kSolved) {
          ++solved;
          CHECK(o.valid);
          REQUIRE(ref.result.status == SolveStatus::kSolved);
          // Straight-line estimates are exact: lazy MILP is exact over the surviving plans.
          CHECK(relClose(o.result.cost, ref.result.cost, 1e-7));
        } else {
          CHECK(!o.result.message.empty());
          CHECK(ref.result.status != SolveStatus::kSolved);
        }
      }
    }
  }
  CHECK(solved > 5);
}

TEST_CASE("the compact MTZ model has the same optimum", "[core][milp]") {
  for (int n = 1; n <= 5; ++n) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const core::Problem p = instance(n, seed, seed == 2);
      for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
        if (core::spaceInfeasibility(p, space)) continue;
        INFO("n = " << n << ", seed " << seed << ", " << core::planSpaceName(space));
        core::StraightLineOracle oracle(p);
        core::MotionCosts costs(oracle, core::CostMode::kPlanned);
        const core::RearrangementMilp m = core::buildRearrangementMilp(costs, space, core::SubtourFormulation::kCompactMtz);
        REQUIRE(m.infeasible.empty());
        milp::MipSolver solver;
        const milp::MipResult r = solver.solve(m.model);
        REQUIRE(r.status == milp::MipStatus::optimal);
        CHECK(relClose(r.objective, bruteForceOptimum(p, space), 1e-7));
      }
    }
  }
}
