// Parallel evaluation of the eager methods' motion queries (core::MotionOracle::prefetch)
// with the picker oracle: the same plans, costs, query counts and paths whatever the
// number of worker threads.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "duet/check/plan_checker.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
#include "duet/planners/picker_oracle.h"

using namespace duet;

namespace {

struct Outcome {
  core::SolveResult result;
  std::string solution;  // the solution file without its timing statistics
};

Outcome solveWith(const core::Problem& p, const std::string& method, int threads) {
  planners::PickerOracle oracle(p);
  oracle.setThreads(threads);
  auto m = core::makeMethod(method, 1);
  Outcome out;
  out.result = core::solveRearrangement(oracle, *m, {.space = core::PlanSpace::kGeneral});
  core::Solution s = core::toSolution(oracle, out.result);
  s.stats.clear();
  out.solution = core::formatSolution(s, p);
  const check::CheckReport rep = check::checkSolution(p, core::toSolution(oracle, out.result));
  CHECK(rep.valid());
  return out;
}

}  // namespace

TEST_CASE("parallel queries: eager TOM and exhaustive give the same results for 1, 2 and 4 threads",
          "[planners][parallel]") {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    core::PickerGeneratorOptions gen;
    gen.objects = 6;
    gen.obstacles = 3;
    gen.seed = seed;
    const core::Problem p = core::generatePicker(gen);
    for (const std::string method : {"tom", "exhaustive"}) {
      INFO("seed " << seed << ", " << method);
      const Outcome one = solveWith(p, method, 1);
      REQUIRE(one.result.status == core::SolveStatus::kSolved);
      for (int threads : {2, 4}) {
        INFO(threads << " threads");
        const Outcome many = solveWith(p, method, threads);
        CHECK(many.result.status == one.result.status);
        CHECK(many.result.cost == one.result.cost);
        CHECK(many.result.planner_queries == one.result.planner_queries);
        CHECK(many.result.failed_queries == one.result.failed_queries);
        CHECK(many.solution == one.solution);
      }
    }
  }
}

TEST_CASE("parallel queries: prefetched results are counted only when asked", "[planners][parallel]") {
  core::PickerGeneratorOptions gen;
  gen.objects = 4;
  gen.obstacles = 2;
  gen.seed = 3;
  const core::Problem p = core::generatePicker(gen);
  planners::PickerOracle serial(p), parallel(p);
  serial.setThreads(1);
  parallel.setThreads(3);
  std::vector<core::Transfer> ts;
  for (int a = -1; a < 4; ++a)
    for (int b = -1; b < 4; ++b)
      if (a != b || a == -1) ts.push_back(core::Transfer{{a, b}});
  parallel.prefetch(ts, {{core::kHome, core::Transfer{{0, 1}}}});
  CHECK(parallel.stats().queries() == 0);
  for (const core::Transfer& t : ts) {
    if (t == core::kHome) continue;
    const core::MotionResult a = serial.transfer(t), b = parallel.transfer(t);
    CHECK(a.status == b.status);
    CHECK(a.length == b.length);
  }
  CHECK(parallel.stats().transfer_queries == serial.stats().transfer_queries);
  CHECK(parallel.stats().failed_queries == serial.stats().failed_queries);
  CHECK(parallel.stats().transit_queries == 0);
  CHECK(parallel.transit(core::kHome, core::Transfer{{0, 1}}).status ==
        serial.transit(core::kHome, core::Transfer{{0, 1}}).status);
  CHECK(parallel.stats().transit_queries == 1);
  CHECK_THROWS_AS(parallel.setThreads(0), core::ModelError);
}
