// The lower bound and the exact method (core/rearrangement_bound.h) against the exact
// references: the brute-force enumeration of every plan (rearrangement_test_util.h,
// costed independently of the oracle) for small n, and the exhaustive search's DP
// (a different algorithm over the same space) up to n = 12. Both spaces, with and
// without split reach, and with 20 % of the motions failing. The 50-seed sweep is
// labelled `full`.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "duet/core/motion_costs.h"
#include "duet/core/rearrangement.h"
#include "duet/core/rearrangement_bound.h"
#include "rearrangement_test_util.h"
#include "test_oracles.h"

using namespace duet;
using core::PlanSpace;
using core::SolveStatus;

namespace {

double tolerance(double x) { return 1e-9 * std::max(1.0, std::abs(x)); }

// exact = exhaustive (= brute force for small n), every bound <= the optimum, on one instance.
void battery(int n, std::uint64_t seed, bool split) {
  const core::Problem p = test::pickerInstance(n, seed, split);
  for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
    if (core::spaceInfeasibility(p, space)) continue;
    INFO("n = " << n << ", seed " << seed << ", split " << split << ", " << duet::toString(space));
    const test::Outcome ex = test::runMethod(p, "exhaustive", space, core::Evaluation::kEager);
    REQUIRE(ex.result.status == SolveStatus::kSolved);
    const double opt = ex.result.cost;
    if (n <= 6 || (n <= 8 && space == PlanSpace::kPaired))
      CHECK(test::relClose(opt, test::bruteForceOptimum(p, space)));
    const test::Outcome exact = test::runMethod(p, "exact", space, core::Evaluation::kEager);
    REQUIRE(exact.result.status == SolveStatus::kSolved);
    CHECK(exact.valid);
    CHECK(exact.result.tour_optimal);
    CHECK(test::relClose(exact.result.cost, opt));
    CHECK(exact.result.bound <= opt + tolerance(opt));
    CHECK(test::relClose(exact.result.bound, opt));
    // The bound alone, on planned costs and on the estimates.
    for (core::CostMode mode : {core::CostMode::kPlanned, core::CostMode::kEstimated}) {
      core::StraightLineOracle oracle(p);
      core::MotionCosts costs(oracle, mode);
      const core::PlanBound b = core::planLowerBound(costs, space, duet::Termination{});
      CHECK_FALSE(b.stopped);
      CHECK(std::isfinite(b.value));
      CHECK(b.value <= opt + tolerance(opt));
      CHECK(b.matching <= b.value + tolerance(b.value));
      if (b.plan_found) CHECK(test::relClose(b.value, opt));
    }
  }
}

}  // namespace

TEST_CASE("exact method and bound against exhaustive search (CI subset)", "[core][bound]") {
  for (int n = 1; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      battery(n, seed, false);
      battery(n, seed, true);
    }
  }
  for (int n : {10, 12}) {
    battery(n, 1, false);
    battery(n, 2, true);
  }
}

TEST_CASE("exact method and bound against exhaustive search: n = 1..8, 50 seeds", "[core][bound][full]") {
  for (int n = 1; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      battery(n, seed, false);
      battery(n, seed, true);
    }
  }
}

TEST_CASE("exact method with failing motions equals exhaustive search", "[core][bound]") {
  int compared = 0;
  for (int n = 3; n <= 8; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const core::Problem p = test::pickerInstance(n, seed, seed % 2 == 0);
      for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
        if (core::spaceInfeasibility(p, space)) continue;
        INFO("n = " << n << ", seed " << seed << ", " << duet::toString(space));
        const test::FailingOracle::Options fo{.random_fraction = 0.2,
                                              .seed = seed * 7 + static_cast<std::uint64_t>(n)};
        test::FailingOracle ref_oracle(p, fo);
        const test::Outcome ref =
            test::runMethod(p, "exhaustive", space, core::Evaluation::kEager, &ref_oracle);
        test::FailingOracle oracle(p, fo);
        const test::Outcome o = test::runMethod(p, "exact", space, core::Evaluation::kEager, &oracle);
        if (ref.result.status != SolveStatus::kSolved) {
          CHECK(o.result.status == SolveStatus::kNoPlan);
          continue;
        }
        ++compared;
        REQUIRE(o.result.status == SolveStatus::kSolved);
        CHECK(!test::usesFailedMotion(oracle, o.result.plan));
        CHECK(test::relClose(o.result.cost, ref.result.cost));
        CHECK(o.result.bound <= ref.result.cost + tolerance(ref.result.cost));
        // Lazy exact on exact estimates is exact over the surviving plans too.
        test::FailingOracle lazy_oracle(p, fo);
        const test::Outcome lazy = test::runMethod(p, "exact", space, core::Evaluation::kLazy, &lazy_oracle);
        REQUIRE(lazy.result.status == SolveStatus::kSolved);
        CHECK(test::relClose(lazy.result.cost, ref.result.cost));
      }
    }
  }
  CHECK(compared > 10);
}

TEST_CASE("exact method stopped by its state cap returns a plan and a valid gap", "[core][bound]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const core::Problem p = test::pickerInstance(10, seed, false);
    const test::Outcome ex = test::runMethod(p, "exhaustive", PlanSpace::kPaired, core::Evaluation::kEager);
    REQUIRE(ex.result.status == SolveStatus::kSolved);
    core::StraightLineOracle oracle(p);
    core::ExactMethod::Options options;
    options.max_states = 2;
    core::ExactMethod method(options);
    const core::SolveResult r =
        core::solveRearrangement(oracle, method, {.space = PlanSpace::kPaired, .time_limit_s = 120.0});
    INFO("seed " << seed << ": " << r.message);
    REQUIRE(r.has_plan);
    CHECK(r.cost >= ex.result.cost - tolerance(ex.result.cost));
    REQUIRE(std::isfinite(r.bound));
    CHECK(r.bound <= ex.result.cost + tolerance(ex.result.cost));
    CHECK(r.bound <= r.cost + tolerance(r.cost));
    if (r.status == SolveStatus::kTimeLimit) {
      CHECK_FALSE(r.tour_optimal);
      CHECK(r.message.find("state cap") != std::string::npos);
    } else {
      CHECK(test::relClose(r.cost, ex.result.cost));  // the beam or the root proved it before the cap
    }
    CHECK(std::isnan(core::certifiedGap(r.cost, std::nan(""))));
    CHECK(core::certifiedGap(r.cost, r.bound) >= 0.0);
  }
}
