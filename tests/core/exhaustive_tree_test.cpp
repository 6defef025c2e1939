// The paper's exhaustive search tree (core/exhaustive_tree.h) against the memoised
// programme `exhaustive` and a brute-force enumeration of every plan
// (rearrangement_test_util.h), both spaces, with and without failing motions; and the
// random split drawn once (`random`) against the redrawing variant (`random-redraw`).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "duet/core/exhaustive_tree.h"
#include "duet/core/motion_oracle.h"
#include "duet/core/rearrangement.h"
#include "rearrangement_test_util.h"
#include "test_oracles.h"

using namespace duet;
using core::PlanSpace;
using core::SolveStatus;

TEST_CASE("exhaustive-tree equals exhaustive and brute force on small n, both spaces",
          "[core][exhaustive-tree]") {
  for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
    const int max_n = space == PlanSpace::kPaired ? 7 : 5;
    for (int n = 1; n <= max_n; ++n) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        for (bool split : {false, true}) {
          INFO("n " << n << " seed " << seed << " split " << split << " space " << duet::toString(space));
          const core::Problem p = test::pickerInstance(n, seed, split);
          const double brute = test::bruteForceOptimum(p, space);
          const test::Outcome tree = test::runMethod(p, "exhaustive-tree", space, core::Evaluation::kEager);
          const test::Outcome dp = test::runMethod(p, "exhaustive", space, core::Evaluation::kEager);
          if (!std::isfinite(brute)) {
            CHECK(tree.result.status != SolveStatus::kSolved);
            continue;
          }
          REQUIRE(tree.result.status == SolveStatus::kSolved);
          REQUIRE(dp.result.status == SolveStatus::kSolved);
          CHECK(tree.valid);
          CHECK(test::relClose(tree.result.cost, brute));
          CHECK(test::relClose(tree.result.cost, dp.result.cost));
          CHECK(tree.result.tour_optimal);
          // Plan reuse: every distinct motion is planned once, as by the programme.
          CHECK(tree.result.planner_queries == dp.result.planner_queries);
          if (space == PlanSpace::kPaired && n % 2 == 0 && !split) {
            CHECK(static_cast<double>(tree.result.planner_queries) == test::eq6Queries(n));
          }
          const test::Outcome lazy = test::runMethod(p, "exhaustive-tree", space, core::Evaluation::kLazy);
          REQUIRE(lazy.result.status == SolveStatus::kSolved);
          CHECK(lazy.valid);
          // Straight-line estimates are exact: lazy is still exact.
          CHECK(test::relClose(lazy.result.cost, brute));
        }
      }
    }
  }
}

TEST_CASE("exhaustive-tree avoids failing motions like exhaustive", "[core][exhaustive-tree]") {
  for (int n = 2; n <= 6; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO("n " << n << " seed " << seed);
      const core::Problem p = test::pickerInstance(n, seed, false);
      const test::FailingOracle::Options fo{.random_fraction = 0.2,
                                            .seed = seed * 31 + static_cast<std::uint64_t>(n)};
      test::FailingOracle a(p, fo), b(p, fo);
      const test::Outcome tree =
          test::runMethod(p, "exhaustive-tree", PlanSpace::kPaired, core::Evaluation::kEager, &a);
      const test::Outcome dp =
          test::runMethod(p, "exhaustive", PlanSpace::kPaired, core::Evaluation::kEager, &b);
      REQUIRE(tree.result.status == dp.result.status);
      if (dp.result.status != SolveStatus::kSolved) continue;
      CHECK(tree.valid);
      CHECK(!test::usesFailedMotion(a, tree.result.plan));
      CHECK(test::relClose(tree.result.cost, dp.result.cost));
    }
  }
}

TEST_CASE("exhaustive-tree stops at the time limit with its best leaf", "[core][exhaustive-tree]") {
  const core::Problem p = test::pickerInstance(12, 1, false);
  core::StraightLineOracle oracle(p);
  core::ExhaustiveTreeMethod m;
  const core::SolveResult r = core::solveRearrangement(
      oracle, m, {.space = PlanSpace::kPaired, .evaluation = core::Evaluation::kEager, .time_limit_s = 0.2});
  // 12! leaves do not fit in 0.2 s; the search ends by the limit, with or without a leaf.
  CHECK(r.status == SolveStatus::kTimeLimit);
  if (r.has_plan) CHECK(!core::planDefect(p, r.plan, r.space));
}

TEST_CASE("random draws once eagerly, random-redraw redraws", "[core][random]") {
  int differ = 0;
  for (int n = 2; n <= 6; ++n) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      INFO("n " << n << " seed " << seed);
      const core::Problem p = test::pickerInstance(n, seed, false);
      const test::FailingOracle::Options fo{.random_fraction = 0.3,
                                            .seed = seed * 7 + static_cast<std::uint64_t>(n)};
      test::FailingOracle a(p, fo), b(p, fo);
      const test::Outcome once =
          test::runMethod(p, "random", PlanSpace::kPaired, core::Evaluation::kEager, &a);
      const test::Outcome redraw =
          test::runMethod(p, "random-redraw", PlanSpace::kPaired, core::Evaluation::kEager, &b);
      // One draw: its own motions only (n/2 transfers + n/2 + 1 transits at most, even n).
      CHECK(once.result.planner_queries <= 2 * n + 1);
      if (once.result.status == SolveStatus::kSolved) {
        // The same generator: the first draw is the redrawing variant's first draw too.
        CHECK(redraw.result.status == SolveStatus::kSolved);
        CHECK(test::relClose(once.result.cost, redraw.result.cost));
      } else {
        CHECK(once.result.status == SolveStatus::kNoPlan);
        if (redraw.result.status == SolveStatus::kSolved) ++differ;
      }
    }
  }
  // With 30 % of the motions failing some first draws fail where a redraw succeeds.
  CHECK(differ > 0);
}
