// Task-level methods (core/rearrangement.h, core/rearrangement_milp.h) on `duet
// generate picker` instances with r = 0 and no obstacles, straight-line oracle, against
// independent references (rearrangement_test_util.h):
//  * a brute-force enumeration of every plan of the space, costed by core::planCost
//    over core::straightLineLengths (not by the oracle, not by the DP or the MILP);
//  * a brute-force minimum-weight perfect matching of the transfer graph;
//  * the plan checker (check/plan_checker.h, what `duet check` runs) on every solution;
//  * the query counts of paper Eqs. 6 and 12;
//  * Held-Karp for the tour stage.
// The acceptance sweep (n = 1..8, 50 seeds, both spaces, with and without split reach:
// exhaustive = MILP, TOM >= optimum, TOM's transfers = brute-force matching) is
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
#include "duet/core/rearrangement_milp.h"
#include "rearrangement_test_util.h"
#include "test_oracles.h"

using namespace duet;
using core::kIdle;
using core::PlanSpace;
using core::SolveStatus;
using core::Transfer;

namespace {

using test::bruteForceOptimum;
using test::eq6Queries;
using test::kInf;
using test::Outcome;
using test::permutations;
using test::relClose;

core::Problem instance(int n, std::uint64_t seed, bool split) { return test::pickerInstance(n, seed, split); }

Outcome run(const core::Problem& p, const std::string& method, PlanSpace space, core::Evaluation eval,
            core::MotionOracle* oracle_in = nullptr) {
  return test::runMethod(p, method, space, eval, oracle_in);
}

// Eq. 4 cost of one transfer, from the geometry directly.
double transferCostRef(const core::Problem& p, const Transfer& t) {
  double worst = 0.0;
  for (int arm = 0; arm < 2; ++arm) {
    const int o = t.object[static_cast<std::size_t>(arm)];
    if (o == kIdle) continue;
    const auto& obj = p.objects[static_cast<std::size_t>(o)];
    worst = std::max(
        worst, p.cost.per_unit * core::distance(obj.start.planar(), obj.goal.planar()) + p.cost.pick_drop);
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

void battery(int n, std::uint64_t seed, bool split) {
  const core::Problem p = instance(n, seed, split);
  const double general_brute = n <= 6 ? bruteForceOptimum(p, PlanSpace::kGeneral) : kInf;
  for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
    INFO("n = " << n << ", seed " << seed << ", split " << split << ", space " << duet::toString(space));
    const bool infeasible = core::spaceInfeasibility(p, space).has_value();
    const Outcome ex = run(p, "exhaustive", space, core::Evaluation::kEager);
    if (infeasible) {
      // Every method says so with a clear status, eagerly and lazily.
      for (const char* m : {"exhaustive", "milp", "tom", "random"}) {
        for (auto e : {core::Evaluation::kEager, core::Evaluation::kLazy}) {
          INFO(m << " " << duet::toString(e));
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
    if (brute)
      CHECK(relClose(opt, space == PlanSpace::kGeneral ? general_brute : bruteForceOptimum(p, space)));

    // The MILP (Eqs. A-I, lazy subtour rows) proves the same optimum.
    const Outcome mi = run(p, "milp", space, core::Evaluation::kEager);
    REQUIRE(mi.result.status == SolveStatus::kSolved);
    CHECK(mi.valid);
    CHECK(mi.result.tour_optimal);
    CHECK(relClose(mi.result.cost, opt));

    const Outcome paper = run(p, "paper-tom", space, core::Evaluation::kEager);
    REQUIRE(paper.result.status == SolveStatus::kSolved);
    CHECK(paper.valid);
    CHECK(paper.result.cost >= opt - 1e-9 * std::max(1.0, opt));
    if (space == PlanSpace::kPaired && n % 2 == 0) {
      CHECK(relClose(planTransferCost(p, paper.result.plan), bruteForceMatching(p)));
    }
    // TOM with the orientations chosen with the tour: the same pairs, the best order and
    // orientations of them (by enumeration), never above the paper's TOM.
    const Outcome tom = run(p, "tom", space, core::Evaluation::kEager);
    REQUIRE(tom.result.status == SolveStatus::kSolved);
    CHECK(tom.valid);
    CHECK(tom.result.cost >= opt - 1e-9 * std::max(1.0, opt));
    CHECK(tom.result.cost <= paper.result.cost + 1e-9 * std::max(1.0, paper.result.cost));
    CHECK(relClose(tom.result.cost, test::bestOrientedTour(p, paper.result.plan.transfers)));
    const auto pairs = [](const core::Plan& plan) {
      std::vector<std::pair<int, int>> out;
      for (const core::Transfer& t : plan.transfers)
        out.emplace_back(std::min(t.object[0], t.object[1]), std::max(t.object[0], t.object[1]));
      std::sort(out.begin(), out.end());
      return out;
    };
    CHECK(pairs(tom.result.plan) == pairs(paper.result.plan));
    if (space == PlanSpace::kPaired && n % 2 == 0 && !split && n >= 2) {
      // Eq. 6 and Eq. 12's denominator.
      CHECK(static_cast<double>(ex.result.planner_queries) == eq6Queries(n));
      CHECK(static_cast<double>(mi.result.planner_queries) == eq6Queries(n));
      CHECK(static_cast<double>(paper.result.planner_queries) ==
            permutations(n, 2) + permutations(n / 2 + 1, 2));
      const Outcome lazy_tom = run(p, "tom", space, core::Evaluation::kLazy);
      CHECK(lazy_tom.result.planner_queries < tom.result.planner_queries);
    }
    for (const char* m : {"tom", "exhaustive", "milp", "random", "single"}) {
      for (auto e : {core::Evaluation::kEager, core::Evaluation::kLazy}) {
        if (std::string(m) == "milp" && e == core::Evaluation::kEager) continue;  // mi above
        INFO(m << " " << duet::toString(e));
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
        // Straight-line estimates are exact, so lazy exhaustive and lazy MILP are exact too.
        if (std::string(m) == "exhaustive" || std::string(m) == "milp") CHECK(relClose(o.result.cost, opt));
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
    // The paper's TOM (Eq. 12 counts its queries; the oriented tour asks more transits).
    const Outcome tom = run(p, "paper-tom", PlanSpace::kPaired, core::Evaluation::kEager);
    const Outcome lazy = run(p, "paper-tom", PlanSpace::kPaired, core::Evaluation::kLazy);
    const Outcome mi = run(p, "milp", PlanSpace::kPaired, core::Evaluation::kEager);
    const double np2 = permutations(n, 2);
    CHECK(static_cast<double>(ex.result.planner_queries) == np2 + np2 * permutations(n - 2, 2) + 2 * np2);
    CHECK(mi.result.planner_queries == ex.result.planner_queries);
    CHECK(static_cast<double>(tom.result.planner_queries) == np2 + permutations(n / 2 + 1, 2));
    // Lazy TOM plans one candidate: n/2 transfers and n/2 + 1 transits.
    CHECK(lazy.result.planner_queries == n + 1);
    CHECK(lazy.result.planner_queries < tom.result.planner_queries);
    // Eq. 12 closed form.
    const double ratio =
        static_cast<double>(ex.result.planner_queries) / static_cast<double>(tom.result.planner_queries);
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
  for (const char* m : {"tom", "exhaustive", "milp", "random"}) {
    INFO(m);
    CHECK(run(p, m, PlanSpace::kPaired, core::Evaluation::kEager).result.status == SolveStatus::kInfeasible);
    CHECK(run(p, m, PlanSpace::kPaired, core::Evaluation::kLazy).result.status == SolveStatus::kInfeasible);
    const Outcome general = run(p, m, PlanSpace::kGeneral, core::Evaluation::kEager);
    CHECK(general.result.status == SolveStatus::kSolved);
    CHECK(general.valid);
  }
  CHECK(run(p, "single", PlanSpace::kGeneral, core::Evaluation::kEager).result.status ==
        SolveStatus::kSolved);
  p.arms[0].reach.box = core::Box2{{0.4, 0.4}, {0.6, 0.6}};  // now arm 0 misses object 3
  CHECK(run(p, "single", PlanSpace::kGeneral, core::Evaluation::kEager).result.status ==
        SolveStatus::kInfeasible);
}

using test::usesFailedMotion;

TEST_CASE("TOM's oriented tour with 20% of the motions failing (eager)", "[core][rearrangement]") {
  // The oriented tour must never pass through a failed motion, and it is the best order
  // and orientation of the paper TOM's pairs among the plans that avoid every failure.
  int compared = 0;
  for (int n = 2; n <= 7; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (bool split : {false, true}) {
        const core::Problem p = instance(n, seed, split);
        for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
          if (core::spaceInfeasibility(p, space)) continue;
          INFO("n = " << n << ", seed " << seed << ", split " << split << ", " << duet::toString(space));
          const test::FailingOracle::Options fail{.random_fraction = 0.2,
                                                  .seed = seed * 17 + static_cast<std::uint64_t>(n)};
          test::FailingOracle paper_oracle(p, fail);
          const Outcome paper = run(p, "paper-tom", space, core::Evaluation::kEager, &paper_oracle);
          if (paper.result.status != SolveStatus::kSolved) continue;
          test::FailingOracle oracle(p, fail);
          const Outcome tom = run(p, "tom", space, core::Evaluation::kEager, &oracle);
          REQUIRE(tom.result.status == SolveStatus::kSolved);
          CHECK(tom.valid);
          CHECK(!usesFailedMotion(oracle, tom.result.plan));
          CHECK(tom.result.cost <= paper.result.cost + 1e-9 * std::max(1.0, paper.result.cost));
          CHECK(relClose(tom.result.cost,
                         test::bestOrientedTour(p, paper.result.plan.transfers, [&](const core::Plan& plan) {
                           return !usesFailedMotion(oracle, plan);
                         })));
          ++compared;
        }
      }
    }
  }
  CHECK(compared >= 20);
}

TEST_CASE("lazy evaluation with 20% of the motions failing", "[core][rearrangement][lazy]") {
  int solved = 0, total = 0;
  for (int n = 2; n <= 7; ++n) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      for (bool split : {false, true}) {
        const core::Problem p = instance(n, seed, split);
        for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
          if (core::spaceInfeasibility(p, space)) continue;
          INFO("n = " << n << ", seed " << seed << ", split " << split << ", " << duet::toString(space));
          // Reference: the eager exhaustive optimum over the plans that avoid every failure.
          test::FailingOracle ref_oracle(
              p, {.random_fraction = 0.2, .seed = seed * 31 + static_cast<std::uint64_t>(n)});
          const Outcome ref = run(p, "exhaustive", space, core::Evaluation::kEager, &ref_oracle);
          if (ref.result.status == SolveStatus::kSolved)
            CHECK(!usesFailedMotion(ref_oracle, ref.result.plan));
          for (const char* m : {"tom", "exhaustive", "random", "single"}) {
            INFO(m);
            test::FailingOracle oracle(
                p, {.random_fraction = 0.2, .seed = seed * 31 + static_cast<std::uint64_t>(n)});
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

TEST_CASE("iterative TOM tries the other orientation of a pair before blocking it", "[core][rearrangement]") {
  // n = 2 in the paired space: one pair, two orientations. When every transit of the
  // orientation TOM matches first fails, the other orientation still plans; blocking the
  // pair at once (both orientations) would leave no matching at all.
  const core::Problem p = instance(2, 3, false);
  core::StraightLineOracle plain(p);
  const Outcome first = run(p, "tom", PlanSpace::kPaired, core::Evaluation::kEager, &plain);
  REQUIRE(first.result.status == SolveStatus::kSolved);
  REQUIRE(first.result.plan.transfers.size() == 1);
  const Transfer w = first.result.plan.transfers.front();
  const Transfer w_rev{{w.object[1], w.object[0]}};
  test::FailingOracle o2(p, {});
  o2.failTransit(core::kHome, w);
  o2.failTransit(w, core::kHome);
  const Outcome o = run(p, "tom", PlanSpace::kPaired, core::Evaluation::kEager, &o2);
  REQUIRE(o.result.status == SolveStatus::kSolved);
  CHECK(o.valid);
  CHECK(!usesFailedMotion(o2, o.result.plan));
  REQUIRE(o.result.plan.transfers.size() == 1);
  CHECK(o.result.plan.transfers.front() == w_rev);
  // And when both orientations fail, TOM reports no plan instead of looping (a fresh
  // oracle: the first one has cached the motions it planned).
  test::FailingOracle o3(p, {});
  for (const Transfer& t : {w, w_rev}) {
    o3.failTransit(core::kHome, t);
    o3.failTransit(t, core::kHome);
  }
  const Outcome none = run(p, "tom", PlanSpace::kPaired, core::Evaluation::kEager, &o3);
  CHECK(none.result.status == SolveStatus::kNoPlan);
}

namespace {

// A random dense ATSP matrix (deterministic LCG), entries in [0, 1).
milp::tsp::CostMatrix randomMatrix(int n, std::uint64_t seed) {
  milp::tsp::CostMatrix c(n);
  std::uint64_t s = seed;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      c(i, j) = i == j ? 0.0 : static_cast<double>(s >> 40) / 16777216.0;
    }
  }
  return c;
}

void checkTour(const milp::tsp::CostMatrix& c, const core::TourResult& r, int start) {
  REQUIRE(r.hasTour());
  CHECK(milp::tsp::isHamiltonianCycle(c.size(), r.tour));
  CHECK(r.tour.front() == start);
  CHECK(relClose(r.length, milp::tsp::tourLength(c, r.tour)));
  CHECK(r.lower_bound <= r.length + 1e-9);
  if (r.status == core::TourStatus::kOptimal) CHECK(relClose(r.lower_bound, r.length));
}

// The three paths of TourSolver at a size Held-Karp still solves: Held-Karp itself,
// heuristic + branch-and-cut (exact_max_nodes = 1 forces it past Held-Karp), and the
// heuristic alone.
core::TourResult heldKarp(const milp::tsp::CostMatrix& c, int start) {
  return core::TourSolver::solve(c, {.start = start, .exact_max_nodes = 15});
}
core::TourResult branchAndCut(const milp::tsp::CostMatrix& c, int start) {
  return core::TourSolver::solve(c,
                                 {.start = start, .method = core::TourMethod::kExact, .exact_max_nodes = 1});
}
core::TourResult heuristicOnly(const milp::tsp::CostMatrix& c, int start) {
  return core::TourSolver::solve(
      c, {.start = start, .method = core::TourMethod::kHeuristic, .exact_max_nodes = 1});
}

}  // namespace

TEST_CASE("tour solver: branch-and-cut and heuristic paths against Held-Karp, 13-15 nodes", "[core][tour]") {
  int by_branch_and_cut = 0;
  for (int n : {13, 14, 15}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      milp::tsp::CostMatrix c = randomMatrix(n, seed * 1000 + static_cast<std::uint64_t>(n));
      if (seed % 3 == 0) {  // forbid a third of the arcs (the tour must avoid them)
        std::uint64_t s = seed;
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) {
            s = s * 6364136223846793005ull + 1442695040888963407ull;
            if (i != j && (s >> 33) % 3 == 0) c(i, j) = milp::tsp::kForbidden;
          }
        }
      }
      if (seed % 3 == 1) {  // integral costs with ties
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) c(i, j) = std::floor(c(i, j) * 5.0);
        }
      }
      INFO("n = " << n << ", seed " << seed);
      const int start = static_cast<int>(seed) % n;
      const core::TourResult hk = heldKarp(c, start);
      if (hk.status == core::TourStatus::kInfeasible) {
        CHECK(branchAndCut(c, start).status == core::TourStatus::kInfeasible);
        continue;
      }
      REQUIRE(hk.status == core::TourStatus::kOptimal);
      CHECK(hk.method == "held-karp");
      checkTour(c, hk, start);
      const core::TourResult bc = branchAndCut(c, start);
      REQUIRE(bc.status == core::TourStatus::kOptimal);
      checkTour(c, bc, start);
      CHECK(relClose(bc.length, hk.length));
      by_branch_and_cut += bc.method == "branch-and-cut" ? 1 : 0;
      const core::TourResult h = heuristicOnly(c, start);
      checkTour(c, h, start);
      CHECK(h.length >= hk.length - 1e-9);
      CHECK(h.nodes == 0);
    }
  }
  CHECK(by_branch_and_cut > 0);  // not every tour was proven by the assignment bound alone
}

TEST_CASE("tour solver: no tour avoids the forbidden arcs", "[core][tour]") {
  for (int n : {14, 20, 40}) {
    INFO("n = " << n);
    // Two cliques {0..h-1} and {h-1..n-1} sharing node h-1: strongly connected and with
    // a finite cycle cover (no assignment-bound proof), yet every Hamiltonian cycle
    // would pass the shared node twice.
    const int h = n / 2;
    milp::tsp::CostMatrix bowtie = randomMatrix(n, static_cast<std::uint64_t>(n));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const bool left = i < h && j < h, right = i >= h - 1 && j >= h - 1;
        if (i != j && !left && !right) bowtie(i, j) = milp::tsp::kForbidden;
      }
    }
    // Node 3 has no way out: the assignment problem proves it.
    milp::tsp::CostMatrix sink = randomMatrix(n, static_cast<std::uint64_t>(n) + 1);
    for (int j = 0; j < n; ++j) {
      if (j != 3) sink(3, j) = milp::tsp::kForbidden;
    }
    for (const milp::tsp::CostMatrix* c : {&bowtie, &sink}) {
      if (n <= 15) CHECK(heldKarp(*c, 0).status == core::TourStatus::kInfeasible);
      const core::TourResult bc = branchAndCut(*c, 0);
      CHECK(bc.status == core::TourStatus::kInfeasible);
      CHECK(bc.tour.empty());
      const core::TourResult h = heuristicOnly(*c, 0);
      CHECK(!h.hasTour());  // the heuristic finds none either (kNotFound, or kInfeasible when proven)
    }
  }
}

TEST_CASE("tour solver: larger tours, default options, and a spent time limit", "[core][tour]") {
  for (int n : {16, 30, 80, 120}) {
    INFO("n = " << n);
    const milp::tsp::CostMatrix c = randomMatrix(n, static_cast<std::uint64_t>(n));
    const core::TourResult r = core::TourSolver::solve(c, {.start = 2});
    checkTour(c, r, 2);
    CHECK(r.status == core::TourStatus::kOptimal);  // auto: exact up to branch_and_cut_max_nodes
    const core::TourResult h = heuristicOnly(c, 2);
    checkTour(c, h, 2);
    CHECK(h.length >= r.length - 1e-9);
    // With (almost) no time the branch-and-cut cannot run: the heuristic's tour with
    // the assignment bound, not claimed optimal unless the bound proves it.
    const core::TourResult t = core::TourSolver::solve(c, {.start = 2, .time_limit_s = 1e-9});
    checkTour(c, t, 2);
    CHECK(t.length >= r.length - 1e-9);
    CHECK(t.lower_bound <= r.length + 1e-9);
    if (t.status == core::TourStatus::kOptimal) CHECK(relClose(t.length, r.length));
  }
  CHECK_THROWS(core::TourSolver::solve(randomMatrix(5, 1), {.time_limit_s = 0.0}));
}
