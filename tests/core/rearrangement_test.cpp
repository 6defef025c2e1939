// Task-level methods (core/rearrangement.h) on `duet generate picker` instances with
// r = 0 and no obstacles, straight-line oracle, against independent references:
//  * a brute-force enumeration of every plan of the space, costed by core::planCost
//    over core::straightLineLengths (not by the oracle, not by the DP);
//  * a brute-force minimum-weight perfect matching of the transfer graph;
//  * the plan checker (check/plan_checker.h, what `duet check` runs) on every solution;
//  * the query counts of paper Eqs. 6 and 12.
// The big sweep (n = 1..8, 50 seeds, both spaces, with and without split reach) is
// labelled `full`; CI runs a few seeds of the same battery.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "duet/check/plan_checker.h"
#include "duet/core/motion_oracle.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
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
  g.pick_drop = seed % 2 == 0 ? 0.0 : 0.05;  // with and without pick/drop cost
  return core::generatePicker(g);
}

double permutations(int n, int k) {
  double p = 1.0;
  for (int i = 0; i < k; ++i) p *= n - i;
  return n >= k ? p : 0.0;
}

bool relClose(double a, double b, double rel = 1e-9) { return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)}); }

// Eq. 4 cost of a plan by the foundation's code, independently of the oracle.
double referenceCost(const core::Problem& p, const core::Plan& plan) {
  return core::planCost(p.cost, plan, core::straightLineLengths(p, plan)).total;
}

// Minimum over every plan of the space, by plain enumeration of transfer sequences.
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

// Eq. 4 cost of one transfer, from the geometry directly.
double transferCostRef(const core::Problem& p, const Transfer& t) {
  double worst = 0.0;
  for (int arm = 0; arm < 2; ++arm) {
    const int o = t.object[static_cast<std::size_t>(arm)];
    if (o == kIdle) continue;
    const auto& obj = p.objects[static_cast<std::size_t>(o)];
    worst = std::max(worst, p.cost.per_unit * core::distance(obj.start.planar(), obj.goal.planar()) + p.cost.pick_drop);
  }
  return worst;
}

// Brute-force minimum-weight perfect matching of the objects (paired space, even n).
double bruteForceMatching(const core::Problem& p) {
  const int n = p.numObjects();
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  std::function<double()> rec = [&]() -> double {
    int i = 0;
    while (i < n && used[static_cast<std::size_t>(i)]) ++i;
    if (i == n) return 0.0;
    used[static_cast<std::size_t>(i)] = 1;
    double best = kInf;
    for (int j = i + 1; j < n; ++j) {
      if (used[static_cast<std::size_t>(j)]) continue;
      double w = kInf;
      if (p.reaches(0, i) && p.reaches(1, j)) w = std::min(w, transferCostRef(p, Transfer{{i, j}}));
      if (p.reaches(0, j) && p.reaches(1, i)) w = std::min(w, transferCostRef(p, Transfer{{j, i}}));
      if (!std::isfinite(w)) continue;
      used[static_cast<std::size_t>(j)] = 1;
      best = std::min(best, w + rec());
      used[static_cast<std::size_t>(j)] = 0;
    }
    used[static_cast<std::size_t>(i)] = 0;
    return best;
  };
  return rec();
}

double planTransferCost(const core::Problem& p, const core::Plan& plan) {
  double s = 0.0;
  for (const Transfer& t : plan.transfers) s += transferCostRef(p, t);
  return s;
}

struct Outcome {
  core::SolveResult result;
  bool valid = false;  // solution passes the checker (when solved)
};

Outcome run(const core::Problem& p, const std::string& method, PlanSpace space, core::Evaluation eval,
            core::MotionOracle* oracle_in = nullptr) {
  core::StraightLineOracle own(p);
  core::MotionOracle& oracle = oracle_in ? *oracle_in : own;
  auto m = core::makeMethod(method, 7);
  REQUIRE(m);
  Outcome o;
  o.result = core::solveRearrangement(oracle, *m, {.space = space, .evaluation = eval, .time_limit_s = 60.0});
  if (o.result.status == SolveStatus::kSolved) {
    const core::Solution s = core::toSolution(oracle, o.result);
    const check::CheckReport report = check::checkSolution(p, s);
    if (!report.valid()) {
      for (const auto& v : report.violations) WARN(method << ": op " << v.operation << " [" << v.rule << "] " << v.message);
    }
    o.valid = report.valid();
    CHECK(!core::planDefect(p, o.result.plan, o.result.space));
    CHECK(relClose(o.result.cost, referenceCost(p, o.result.plan)));
  }
  return o;
}

void battery(int n, std::uint64_t seed, bool split) {
  const core::Problem p = instance(n, seed, split);
  const double general_brute = n <= 6 ? bruteForceOptimum(p, PlanSpace::kGeneral) : kInf;
  for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
    INFO("n = " << n << ", seed " << seed << ", split " << split << ", space " << core::planSpaceName(space));
    const bool infeasible = core::spaceInfeasibility(p, space).has_value();
    const Outcome ex = run(p, "exhaustive", space, core::Evaluation::kEager);
    if (infeasible) {
      // Every method says so with a clear status, eagerly and lazily.
      for (const char* m : {"exhaustive", "tom", "random"}) {
        for (auto e : {core::Evaluation::kEager, core::Evaluation::kLazy}) {
          const Outcome o = run(p, m, space, e);
          CHECK(o.result.status == SolveStatus::kInfeasible);
          CHECK(!o.result.message.empty());
        }
      }
      continue;
    }
    REQUIRE(ex.result.status == SolveStatus::kSolved);
    CHECK(ex.valid);
    const double opt = ex.result.cost;
    const bool brute = space == PlanSpace::kPaired ? n <= 8 : n <= 6;
    if (brute) CHECK(relClose(opt, space == PlanSpace::kGeneral ? general_brute : bruteForceOptimum(p, space)));

    const Outcome tom = run(p, "tom", space, core::Evaluation::kEager);
    REQUIRE(tom.result.status == SolveStatus::kSolved);
    CHECK(tom.valid);
    CHECK(tom.result.cost >= opt - 1e-9 * std::max(1.0, opt));
    if (space == PlanSpace::kPaired && n % 2 == 0) {
      CHECK(relClose(planTransferCost(p, tom.result.plan), bruteForceMatching(p)));
    }
    if (space == PlanSpace::kPaired && n % 2 == 0 && !split && n >= 2) {
      // Eq. 6 and Eq. 12's denominator.
      const double eq6 = permutations(n, 2) + permutations(n, 2) * permutations(n - 2, 2) + 2 * permutations(n, 2);
      CHECK(static_cast<double>(ex.result.planner_queries) == eq6);
      CHECK(static_cast<double>(tom.result.planner_queries) == permutations(n, 2) + permutations(n / 2 + 1, 2));
      const Outcome lazy_tom = run(p, "tom", space, core::Evaluation::kLazy);
      CHECK(lazy_tom.result.planner_queries < tom.result.planner_queries);
    }
    for (const char* m : {"tom", "exhaustive", "random", "single"}) {
      for (auto e : {core::Evaluation::kEager, core::Evaluation::kLazy}) {
        INFO(m << " " << core::evaluationName(e));
        const Outcome o = run(p, m, space, e);
        if (std::string(m) == "single") {
          bool one_arm = false;
          for (int arm = 0; arm < 2; ++arm) {
            bool all = true;
            for (int i = 0; i < n; ++i) all = all && p.reaches(arm, i);
            one_arm = one_arm || all;
          }
          if (!one_arm) {
            CHECK(o.result.status == SolveStatus::kInfeasible);
            continue;
          }
          REQUIRE(o.result.status == SolveStatus::kSolved);
          CHECK(o.result.space == PlanSpace::kGeneral);
          if (n <= 6) CHECK(o.result.cost >= general_brute - 1e-9);
        } else {
          REQUIRE(o.result.status == SolveStatus::kSolved);
          CHECK(o.result.cost >= opt - 1e-9 * std::max(1.0, opt));
        }
        CHECK(o.valid);
        // Straight-line estimates are exact, so lazy exhaustive is exact too.
        if (std::string(m) == "exhaustive") CHECK(relClose(o.result.cost, opt));
      }
    }
  }
}

}  // namespace

TEST_CASE("methods against brute force on small picker instances (CI subset)", "[core][rearrangement]") {
  for (int n = 1; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= (n <= 6 ? 3u : 2u); ++seed) {
      battery(n, seed, false);
      battery(n, seed, true);
    }
  }
}

TEST_CASE("methods against brute force: n = 1..8, 50 seeds", "[core][rearrangement][full]") {
  for (int n = 1; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      battery(n, seed, false);
      battery(n, seed, true);
    }
  }
}

TEST_CASE("query counts of Eqs. 6 and 12 for even n", "[core][rearrangement]") {
  for (int n : {2, 4, 6, 8}) {
    const core::Problem p = instance(n, 11, false);
    const Outcome ex = run(p, "exhaustive", PlanSpace::kPaired, core::Evaluation::kEager);
    const Outcome tom = run(p, "tom", PlanSpace::kPaired, core::Evaluation::kEager);
    const Outcome lazy = run(p, "tom", PlanSpace::kPaired, core::Evaluation::kLazy);
    const double np2 = permutations(n, 2);
    CHECK(static_cast<double>(ex.result.planner_queries) == np2 + np2 * permutations(n - 2, 2) + 2 * np2);
    CHECK(static_cast<double>(tom.result.planner_queries) == np2 + permutations(n / 2 + 1, 2));
    // Lazy TOM plans one candidate: n/2 transfers and n/2 + 1 transits.
    CHECK(lazy.result.planner_queries == n + 1);
    CHECK(lazy.result.planner_queries < tom.result.planner_queries);
    // Eq. 12 closed form.
    const double ratio = static_cast<double>(ex.result.planner_queries) / static_cast<double>(tom.result.planner_queries);
    CHECK(relClose(ratio, 4.0 * (n - 1) * ((n - 5) * n + 9) / (5.0 * n - 2)));
  }
}

TEST_CASE("the paired space with unbalanced reach has no plan", "[core][rearrangement]") {
  core::Problem p = instance(4, 3, false);
  // Arm 1 reaches nothing of objects 0..2: arm 0 would have to carry 3 of 4 objects.
  p.arms[1].reach.box = core::Box2{{0.0, 0.0}, {0.0, 0.0}};
  p.objects[3].start.x = p.objects[3].start.y = 0.0;
  p.objects[3].goal.x = p.objects[3].goal.y = 0.0;
  REQUIRE(core::spaceInfeasibility(p, PlanSpace::kPaired));
  for (const char* m : {"tom", "exhaustive", "random"}) {
    CHECK(run(p, m, PlanSpace::kPaired, core::Evaluation::kEager).result.status == SolveStatus::kInfeasible);
    CHECK(run(p, m, PlanSpace::kPaired, core::Evaluation::kLazy).result.status == SolveStatus::kInfeasible);
    const Outcome general = run(p, m, PlanSpace::kGeneral, core::Evaluation::kEager);
    CHECK(general.result.status == SolveStatus::kSolved);
    CHECK(general.valid);
  }
  CHECK(run(p, "single", PlanSpace::kGeneral, core::Evaluation::kEager).result.status == SolveStatus::kSolved);
  p.arms[0].reach.box = core::Box2{{0.4, 0.4}, {0.6, 0.6}};  // now arm 0 misses object 3
  CHECK(run(p, "single", PlanSpace::kGeneral, core::Evaluation::kEager).result.status == SolveStatus::kInfeasible);
}

namespace {

bool usesFailedMotion(const test::FailingOracle& oracle, const core::Plan& plan) {
  Transfer prev = core::kHome;
  for (const Transfer& t : plan.transfers) {
    if (oracle.fails(prev, t) || oracle.fails(t)) return true;
    prev = t;
  }
  return !plan.transfers.empty() && oracle.fails(prev, core::kHome);
}

}  // namespace

TEST_CASE("lazy evaluation with 20% of the motions failing", "[core][rearrangement][lazy]") {
  int solved = 0, total = 0;
  for (int n = 2; n <= 7; ++n) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      for (bool split : {false, true}) {
        const core::Problem p = instance(n, seed, split);
        for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
          if (core::spaceInfeasibility(p, space)) continue;
          INFO("n = " << n << ", seed " << seed << ", split " << split << ", " << core::planSpaceName(space));
          // Reference: the eager exhaustive optimum over the plans that avoid every failure.
          test::FailingOracle ref_oracle(p, {.random_fraction = 0.2, .seed = seed * 31 + static_cast<std::uint64_t>(n)});
          const Outcome ref = run(p, "exhaustive", space, core::Evaluation::kEager, &ref_oracle);
          if (ref.result.status == SolveStatus::kSolved) CHECK(!usesFailedMotion(ref_oracle, ref.result.plan));
          for (const char* m : {"tom", "exhaustive", "random", "single"}) {
            INFO(m);
            test::FailingOracle oracle(p, {.random_fraction = 0.2, .seed = seed * 31 + static_cast<std::uint64_t>(n)});
            const Outcome o = run(p, m, space, core::Evaluation::kLazy, &oracle);
            ++total;
            if (o.result.status == SolveStatus::kSolved) {
              ++solved;
              CHECK(o.valid);
              CHECK(!usesFailedMotion(oracle, o.result.plan));
              if (std::string(m) != "single") {
                REQUIRE(ref.result.status == SolveStatus::kSolved);
                CHECK(o.result.cost >= ref.result.cost - 1e-9);
              }
              // Lazy exhaustive on exact estimates is exact over the surviving plans.
              if (std::string(m) == "exhaustive") CHECK(relClose(o.result.cost, ref.result.cost));
            } else {
              CHECK(o.result.status != SolveStatus::kSolved);
              CHECK(!o.result.message.empty());
              if (std::string(m) == "exhaustive") CHECK(ref.result.status != SolveStatus::kSolved);
            }
          }
        }
      }
    }
  }
  CHECK(solved > total / 2);  // the battery is not vacuous
}

TEST_CASE("iterative TOM explores another matching when no tour exists", "[core][rearrangement][lazy]") {
  const core::Problem p = instance(4, 5, false);
  core::StraightLineOracle plain(p);
  const Outcome first = run(p, "tom", PlanSpace::kPaired, core::Evaluation::kEager, &plain);
  REQUIRE(first.result.status == SolveStatus::kSolved);
  const Transfer w = first.result.plan.transfers.front();
  // Every transit into or out of w (either orientation of its pair) fails: no tour over
  // TOM's first matching exists.
  const Transfer w_rev{{w.object[1], w.object[0]}};
  std::vector<Transfer> all{core::kHome};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i != j) all.push_back(Transfer{{i, j}});
    }
  }
  for (auto e : {core::Evaluation::kEager, core::Evaluation::kLazy}) {
    test::FailingOracle o2(p, {});
    for (const Transfer& t : {w, w_rev}) {
      for (const Transfer& u : all) {
        if (u == t) continue;
        o2.failTransit(u, t);
        o2.failTransit(t, u);
      }
    }
    const Outcome o = run(p, "tom", PlanSpace::kPaired, e, &o2);
    REQUIRE(o.result.status == SolveStatus::kSolved);
    CHECK(o.valid);
    CHECK(!usesFailedMotion(o2, o.result.plan));
    for (const Transfer& t : o.result.plan.transfers) {
      CHECK(!(t == w));
      CHECK(!(t == w_rev));
    }
  }
}

TEST_CASE("tour solver: exact and heuristic tours are valid", "[core][tour]") {
  for (int n : {5, 12, 15, 16, 30, 80}) {
    milp::tsp::CostMatrix c(n);
    std::uint64_t s = static_cast<std::uint64_t>(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        c(i, j) = i == j ? 0.0 : static_cast<double>(s >> 40) / 16777216.0;
      }
    }
    const core::TourResult r = core::TourSolver::solve(c, {.start = 2});
    REQUIRE(r.hasTour());
    CHECK(milp::tsp::isHamiltonianCycle(n, r.tour));
    CHECK(r.tour.front() == 2);
    CHECK(relClose(r.length, milp::tsp::tourLength(c, r.tour)));
    if (n <= 15) CHECK(r.status == core::TourStatus::kOptimal);
    CHECK(r.lower_bound <= r.length + 1e-9);
    if (r.status == core::TourStatus::kOptimal) CHECK(relClose(r.lower_bound, r.length));
    if (n <= 15) {
      // The heuristic never beats the proven optimum.
      const core::TourResult h = core::TourSolver::solve(c, {.start = 2, .exact_max_nodes = 1});
      REQUIRE(h.hasTour());
      CHECK(h.length >= r.length - 1e-9);
    }
  }
}
