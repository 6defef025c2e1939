// Shared by the task-level method tests (rearrangement_test.cpp,
// rearrangement_milp_test.cpp): generated instances, independent references (plain
// enumeration of every plan of a space, costed by core::planCost over
// core::straightLineLengths — not by the oracle, the DP or the MILP), and running a
// method with the plan checker (what `duet check` runs) on its solution.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "duet/check/plan_checker.h"
#include "duet/core/motion_oracle.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
#include "test_oracles.h"

namespace duet::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// `duet generate picker` with r = 0, no obstacles; odd seeds with pick/drop cost 0.05.
inline core::Problem pickerInstance(int n, std::uint64_t seed, bool split) {
  core::PickerGeneratorOptions g;
  g.objects = n;
  g.seed = seed;
  g.arm_radius = 0.0;
  g.object_radius = 0.01;
  g.split_reach = split;
  g.pick_drop = seed % 2 == 0 ? 0.0 : 0.05;
  return core::generatePicker(g);
}

/// nPk, the number of ordered k-selections of n (0 when k > n).
inline double permutations(int n, int k) {
  double p = 1.0;
  for (int i = 0; i < k; ++i) p *= n - i;
  return n >= k ? p : 0.0;
}

/// Paper Eq. 6: distinct planner queries of exhaustive search, even n, paired space.
inline double eq6Queries(int n) {
  return permutations(n, 2) + permutations(n, 2) * permutations(n - 2, 2) + 2 * permutations(n, 2);
}

inline bool relClose(double a, double b, double rel = 1e-9) {
  return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}

/// Eq. 4 cost of a plan by the foundation's code, independently of the oracle.
inline double referenceCost(const core::Problem& p, const core::Plan& plan) {
  return core::planCost(p.cost, plan, core::straightLineLengths(p, plan)).total;
}

/// Minimum over every plan of the space, by plain enumeration of transfer sequences.
inline double bruteForceOptimum(const core::Problem& p, core::PlanSpace space) {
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
        if (idle && space == core::PlanSpace::kPaired && idle_used >= n % 2) continue;
        if (a >= 0) moved[static_cast<std::size_t>(a)] = 1;
        if (b >= 0) moved[static_cast<std::size_t>(b)] = 1;
        idle_used += idle ? 1 : 0;
        plan.transfers.push_back(core::Transfer{{a, b}});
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
  bool valid = false;  ///< the solution passes the plan checker (when solved)
};

/// Solve with `method` (eager or lazy) on `oracle_in`, or a fresh straight-line oracle;
/// a solved result is checked (checker, plan validity in its space, cost recomputed).
inline Outcome runMethod(const core::Problem& p, const std::string& method, core::PlanSpace space,
                         core::Evaluation eval, core::MotionOracle* oracle_in = nullptr,
                         double time_limit_s = 120.0) {
  core::StraightLineOracle own(p);
  core::MotionOracle& oracle = oracle_in ? *oracle_in : own;
  // "paper-tom": TOM as in the paper (the matching's orientations), not a registry name.
  auto m = method == "paper-tom" ? core::makeMethod("tom", 7, {}, false) : core::makeMethod(method, 7);
  REQUIRE(m);
  Outcome o;
  o.result = core::solveRearrangement(oracle, *m,
                                      {.space = space, .evaluation = eval, .time_limit_s = time_limit_s});
  if (o.result.status == core::SolveStatus::kSolved) {
    const check::CheckReport report = check::checkSolution(p, core::toSolution(oracle, o.result));
    for (const auto& v : report.violations)
      WARN(method << ": op " << v.operation << " [" << v.rule << "] " << v.message);
    o.valid = report.valid();
    CHECK(!core::planDefect(p, o.result.plan, o.result.space));
    CHECK(relClose(o.result.cost, referenceCost(p, o.result.plan)));
  }
  return o;
}

/// The least Eq. 4 cost over every order of `transfers` and every orientation of each
/// (its two objects swapped between the arms, or a lone object carried by the other arm)
/// that the arms reach, by plain enumeration: the reference of TOM's oriented tour.
/// `usable` (when set) rejects plans, e.g. those that use a failed motion.
inline double bestOrientedTour(const core::Problem& p, std::vector<core::Transfer> transfers,
                               const std::function<bool(const core::Plan&)>& usable = {}) {
  const auto possible = [&](const core::Transfer& t) {
    for (int arm = 0; arm < 2; ++arm) {
      const int o = t.object[static_cast<std::size_t>(arm)];
      if (o != core::kIdle && !p.reaches(arm, o)) return false;
    }
    return true;
  };
  const std::size_t m = transfers.size();
  double best = kInf;
  std::vector<int> order(m);
  for (std::size_t i = 0; i < m; ++i) order[i] = static_cast<int>(i);
  do {
    for (std::uint32_t flips = 0; flips < (1u << m); ++flips) {
      core::Plan plan;
      bool ok = true;
      for (std::size_t k = 0; k < m && ok; ++k) {
        core::Transfer t = transfers[static_cast<std::size_t>(order[k])];
        if ((flips >> order[k]) & 1u) t = core::Transfer{{t.object[1], t.object[0]}};
        ok = possible(t);
        plan.transfers.push_back(t);
      }
      if (ok && (!usable || usable(plan))) best = std::min(best, referenceCost(p, plan));
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

/// Whether the plan uses a motion that `oracle` fails.
inline bool usesFailedMotion(const FailingOracle& oracle, const core::Plan& plan) {
  core::Transfer prev = core::kHome;
  for (const core::Transfer& t : plan.transfers) {
    if (oracle.fails(prev, t) || oracle.fails(t)) return true;
    prev = t;
  }
  return !plan.transfers.empty() && oracle.fails(prev, core::kHome);
}

}  // namespace duet::test
