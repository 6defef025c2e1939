// The rearrangement MILP (core/rearrangement_milp.h) beyond the shared battery of
// rearrangement_test.cpp (which checks MILP = exhaustive = brute force, the plan
// checker and Eq. 6 on n = 1..8): lazy evaluation with failing motions, and the
// exported compact (MTZ) model solved by our branch-and-cut without handlers against
// the brute-force optimum (rearrangement_test_util.h).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "duet/core/motion_oracle.h"
#include "duet/core/rearrangement.h"
#include "duet/core/rearrangement_milp.h"
#include "duet/milp/mip_solver.h"
#include "rearrangement_test_util.h"
#include "test_oracles.h"

using namespace duet;
using core::PlanSpace;
using core::SolveStatus;

namespace {

using test::bruteForceOptimum;
using test::Outcome;
using test::relClose;

core::Problem instance(int n, std::uint64_t seed, bool split) { return test::pickerInstance(n, seed, split); }

Outcome run(const core::Problem& p, const std::string& method, PlanSpace space, core::Evaluation eval,
            core::MotionOracle* oracle_in = nullptr) {
  return test::runMethod(p, method, space, eval, oracle_in);
}

}  // namespace

TEST_CASE("lazy MILP with 20% of the motions failing", "[core][milp][lazy]") {
  int solved = 0;
  for (int n = 2; n <= 6; ++n) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const core::Problem p = instance(n, seed, seed % 2 == 0);
      for (PlanSpace space : {PlanSpace::kPaired, PlanSpace::kGeneral}) {
        if (core::spaceInfeasibility(p, space)) continue;
        INFO("n = " << n << ", seed " << seed << ", " << duet::toString(space));
        const test::FailingOracle::Options fo{.random_fraction = 0.2, .seed = seed * 31 + static_cast<std::uint64_t>(n)};
        test::FailingOracle ref_oracle(p, fo);
        const Outcome ref = run(p, "exhaustive", space, core::Evaluation::kEager, &ref_oracle);
        test::FailingOracle oracle(p, fo);
        const Outcome o = run(p, "milp", space, core::Evaluation::kLazy, &oracle);
        if (o.result.status == SolveStatus::kSolved) {
          ++solved;
          CHECK(o.valid);
          CHECK(!test::usesFailedMotion(oracle, o.result.plan));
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
        INFO("n = " << n << ", seed " << seed << ", " << duet::toString(space));
        core::StraightLineOracle oracle(p);
        core::MotionCosts costs(oracle, core::CostMode::kPlanned);
        const core::RearrangementMilp m = core::buildRearrangementMilp(costs, space, core::SubtourFormulation::kCompactMtz);
        REQUIRE(m.infeasible.empty());
        milp::MipSolver solver;
        const milp::MipResult r = solver.solve(m.model);
        REQUIRE(r.status == milp::MipStatus::kOptimal);
        CHECK(relClose(r.objective, bruteForceOptimum(p, space), 1e-7));
      }
    }
  }
}
