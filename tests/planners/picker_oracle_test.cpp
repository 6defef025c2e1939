#include "duet/planners/picker_oracle.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "duet/check/plan_checker.h"
#include "duet/core/errors.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"

using namespace duet;

namespace {

double waypointLength(const std::vector<core::Waypoint>& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    s += std::hypot(path[i].q[0] - path[i - 1].q[0], path[i].q[1] - path[i - 1].q[1]);
  return s;
}

core::Pose at(double x, double y) { return core::Pose::onTable(x, y); }

core::Problem generated(int n, int obstacles, std::uint64_t seed) {
  core::PickerGeneratorOptions gen;
  gen.objects = n;
  gen.obstacles = obstacles;
  gen.arm_radius = 0.02;
  gen.seed = seed;
  return core::generatePicker(gen);
}

}  // namespace

TEST_CASE("picker oracle: lazy TOM plans pass the exact checker", "[planners][picker_oracle]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const int n = 4 + static_cast<int>(seed);
    const int k = 1 + static_cast<int>(seed % 2);
    INFO("n = " << n << ", obstacles = " << k << ", seed = " << seed);
    const core::Problem problem = generated(n, k, seed);
    REQUIRE(problem.obstacles.size() == static_cast<std::size_t>(k));
    planners::PickerOracle oracle(problem);
    auto method = core::makeMethod("tom", 1);
    REQUIRE(method);
    const core::SolveResult r = core::solveRearrangement(
        oracle, *method,
        {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 60.0});
    REQUIRE(r.status == core::SolveStatus::kSolved);
    const core::Solution solution = core::toSolution(oracle, r);
    const check::CheckReport report = check::checkSolution(problem, solution);
    INFO((report.violations.empty() ? std::string() : report.violations.front().message));
    CHECK(report.valid());
    // The plan's cost is at least the plain straight-line cost of the same plan
    // (shortest paths among obstacles are never shorter than segments).
    core::StraightLineOracle straight(problem);
    const auto lengths = core::plannedLengths(straight, r.plan);
    REQUIRE(lengths);
    CHECK(r.cost >= core::planCost(problem.cost, r.plan, *lengths).total - 1e-9);
  }
}

TEST_CASE("picker oracle: estimates never exceed the planned lengths", "[planners][picker_oracle]") {
  const core::Problem problem = generated(5, 2, 11);
  planners::PickerOracle oracle(problem);
  std::vector<core::Transfer> transfers;
  for (int a = core::kIdle; a < problem.numObjects(); ++a) {
    for (int b = core::kIdle; b < problem.numObjects(); ++b) {
      if (a == b) continue;  // also skips both idle
      transfers.push_back(core::Transfer{{a, b}});
    }
  }
  int planned = 0;
  const auto checkQuery = [&](const core::OperationLengths& est, const core::MotionResult& res,
                              const core::OperationPaths* paths) {
    if (!res.planned()) return;
    ++planned;
    for (std::size_t k = 0; k < 2; ++k) {
      CHECK(est[k] <= res.length[k] + 1e-12);
      if (paths) CHECK(waypointLength((*paths)[k]) == Approx(res.length[k]).margin(1e-9));
    }
  };
  for (const core::Transfer& t : transfers) {
    const core::OperationLengths est = oracle.estimateTransfer(t);
    const core::MotionResult res = oracle.transfer(t);
    const core::OperationPaths paths = res.planned() ? oracle.transferPaths(t) : core::OperationPaths{};
    checkQuery(est, res, res.planned() ? &paths : nullptr);
    // Transits out of home and back.
    checkQuery(oracle.estimateTransit(core::kHome, t), oracle.transit(core::kHome, t), nullptr);
    checkQuery(oracle.estimateTransit(t, core::kHome), oracle.transit(t, core::kHome), nullptr);
  }
  CHECK(planned > 0);
}

TEST_CASE("picker oracle: a transfer that cannot be coordinated is reported failed",
          "[planners][picker_oracle]") {
  core::Problem p;
  p.arms = {core::Arm{}, core::Arm{}};
  p.arms[0].name = "a0";
  p.arms[0].home = at(-0.2, 0.5);
  p.arms[0].radius = 0.02;
  p.arms[1].name = "a1";
  p.arms[1].home = at(1.2, 0.5);
  p.arms[1].radius = 0.02;
  // Arm 1 "carries" o1 without moving it, standing on arm 0's only (straight) path.
  p.objects = {core::Object::picker("o0", at(0.2, 0.5), at(0.8, 0.5), 0.01),
               core::Object::picker("o1", at(0.5, 0.5), at(0.5, 0.5), 0.01)};
  planners::PickerOracle::Options no_fallback;
  no_fallback.drrt_fallback = false;
  no_fallback.detours = false;
  planners::PickerOracle oracle(p, no_fallback);
  const core::Transfer both{{0, 1}};
  CHECK(oracle.estimateTransfer(both)[0] == Approx(0.6));
  const core::MotionResult r = oracle.transfer(both);
  CHECK(r.status == core::MotionStatus::kFailed);
  CHECK(oracle.stats().failed_queries == 1);
  CHECK(oracle.lastFailure().find("no_schedule") != std::string::npos);
  CHECK_THROWS_AS(oracle.transferPaths(both), core::ModelError);
  // Alone, arm 0 can carry o0.
  CHECK(oracle.transfer(core::Transfer{{0, core::kIdle}}).planned());
}

TEST_CASE("picker oracle: a detour around the other arm plans what the shortest paths cannot",
          "[planners][picker_oracle]") {
  core::Problem p;
  p.arms = {core::Arm{}, core::Arm{}};
  p.arms[0].name = "a0";
  p.arms[0].home = at(-0.2, 0.5);
  p.arms[0].radius = 0.02;
  p.arms[1].name = "a1";
  p.arms[1].home = at(1.2, 0.5);
  p.arms[1].radius = 0.02;
  // Arm 1 stands on arm 0's straight path for the whole transfer: arm 0 must go round it.
  p.objects = {core::Object::picker("o0", at(0.2, 0.5), at(0.8, 0.5), 0.01),
               core::Object::picker("o1", at(0.5, 0.5), at(0.5, 0.5), 0.01)};
  planners::PickerOracle::Options no_fallback;
  no_fallback.drrt_fallback = false;
  planners::PickerOracle oracle(p, no_fallback);
  const core::Transfer both{{0, 1}};
  const core::MotionResult r = oracle.transfer(both);
  REQUIRE(r.planned());
  // Longer than straight (0.6), shorter than round a 0.04 + 0.02 disc by far.
  CHECK(r.length[0] > 0.6 + 1e-6);
  CHECK(r.length[0] < 0.7);
  CHECK(r.length[1] == 0.0);
  const core::OperationPaths paths = oracle.transferPaths(both);
  CHECK(core::arcLength(paths[0]) == Approx(r.length[0]).epsilon(1e-12));
  std::array<planners::TimedPath, 2> timed;
  for (std::size_t k = 0; k < 2; ++k)
    for (const core::Waypoint& w : paths[k]) timed[k].push_back({w.t, planners::Point2(w.q[0], w.q[1])});
  CHECK(planners::minSeparation(timed[0], timed[1]) >= 0.04);
  CHECK(oracle.drrtQueries() == 0);
}

TEST_CASE("picker oracle: paths bend around an obstacle", "[planners][picker_oracle]") {
  core::Problem p;
  p.arms = {core::Arm{}, core::Arm{}};
  p.arms[0].name = "a0";
  p.arms[0].home = at(-0.2, 0.2);
  p.arms[0].radius = 0.02;
  p.arms[1].name = "a1";
  p.arms[1].home = at(1.2, 0.9);
  p.arms[1].radius = 0.02;
  p.objects = {core::Object::picker("o0", at(0.2, 0.5), at(0.8, 0.5), 0.01)};
  p.obstacles = {core::Obstacle{{{0.45, 0.3}, {0.55, 0.3}, {0.55, 0.7}, {0.45, 0.7}}}};
  planners::PickerOracle oracle(p);
  const core::Transfer t{{0, core::kIdle}};
  const core::MotionResult r = oracle.transfer(t);
  REQUIRE(r.planned());
  // Around the grown box corner (0.45 - r', 0.3 - r') ... : strictly longer than 0.6, at most
  // the polygonal detour via the points grown by the circumradius.
  CHECK(r.length[0] > 0.6 + 1e-3);
  const double R = 0.02 / std::cos(M_PI / 32) + 1e-6;
  const double detour = 2 * std::hypot(0.25 + R, 0.2 + R) + 0.1;
  CHECK(r.length[0] <= detour);
  CHECK(oracle.estimateTransfer(t)[0] == Approx(r.length[0]).margin(1e-12));
}

TEST_CASE("picker oracle: two arms swapping along one line pass by a dodge at the least cost",
          "[planners][picker_oracle]") {
  core::Problem p;
  p.arms = {core::Arm{}, core::Arm{}};
  p.arms[0].name = "a0";
  p.arms[0].home = at(-0.2, 0.5);
  p.arms[0].radius = 0.02;
  p.arms[1].name = "a1";
  p.arms[1].home = at(1.2, 0.5);
  p.arms[1].radius = 0.02;
  // Head on along y = 0.5: arm 0 goes 0.6 to the right, arm 1 0.7 to the left. No
  // schedule along the straight lines; keeping clear of the other's start or goal
  // costs more than 0.7; arm 0 stepping aside while arm 1 passes costs exactly 0.7.
  p.objects = {core::Object::picker("o0", at(0.2, 0.5), at(0.8, 0.5), 0.01),
               core::Object::picker("o1", at(0.75, 0.5), at(0.05, 0.5), 0.01)};
  planners::PickerOracle::Options no_fallback;
  no_fallback.drrt_fallback = false;
  planners::PickerOracle oracle(p, no_fallback);
  const core::Transfer swap{{0, 1}};
  const core::MotionResult r = oracle.transfer(swap);
  INFO(oracle.lastFailure());
  REQUIRE(r.planned());
  CHECK(r.length[1] == Approx(0.7).epsilon(1e-12));  // arm 1 straight
  CHECK(r.length[0] > 0.6 + 1e-3);                   // arm 0 steps aside
  CHECK(r.length[0] <= 0.7 + 1e-12);                 // within arm 1's length: cost 0.7
  const core::OperationPaths paths = oracle.transferPaths(swap);
  CHECK(core::arcLength(paths[0]) == Approx(r.length[0]).epsilon(1e-12));
  std::array<planners::TimedPath, 2> timed;
  for (std::size_t k = 0; k < 2; ++k)
    for (const core::Waypoint& w : paths[k]) timed[k].push_back({w.t, planners::Point2(w.q[0], w.q[1])});
  CHECK(planners::minSeparation(timed[0], timed[1]) >= 0.04);
}

TEST_CASE("picker oracle: drrt with exact_first is never costlier than dRRT*, and estimates stay admissible",
          "[planners][picker_oracle][drrt]") {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const core::Problem problem = generated(4, 2, seed);
    planners::PickerOracle::Options pure;
    pure.planner = planners::PickerOracle::Options::Planner::kDrrt;
    pure.drrt.time_limit_s = 0.0;  // deterministic: iteration limit only
    pure.drrt.max_iterations = 3000;
    planners::PickerOracle::Options first = pure;
    first.exact_first = true;
    planners::PickerOracle drrt(problem, pure), exact(problem, first);
    const auto cost = [&](const core::Transfer& t, const core::MotionResult& m) {
      return core::transferCost(problem.cost, t, m.length);
    };
    const int n = problem.numObjects();
    int compared = 0;
    for (int a = -1; a < n; ++a) {
      for (int b = -1; b < n; ++b) {
        if (a == b) continue;
        const core::Transfer t{{a, b}};
        const core::MotionResult e = exact.transfer(t);
        const core::MotionResult d = drrt.transfer(t);
        INFO("seed " << seed << " transfer (" << a << ", " << b << ")");
        if (d.planned()) {
          REQUIRE(e.planned());
          CHECK(cost(t, e) <= cost(t, d) + 1e-12);
          ++compared;
        }
        if (e.planned()) {
          const core::OperationLengths est = exact.estimateTransfer(t);
          CHECK(est[0] <= e.length[0] + 1e-12);
          CHECK(est[1] <= e.length[1] + 1e-12);
          const core::OperationPaths paths = exact.transferPaths(t);
          CHECK(core::arcLength(paths[0]) == Approx(e.length[0]).margin(1e-12).epsilon(1e-9));
          CHECK(core::arcLength(paths[1]) == Approx(e.length[1]).margin(1e-12).epsilon(1e-9));
        }
      }
    }
    CHECK(compared > 0);
    // The exact fast paths answered some motions without dRRT*.
    CHECK(exact.drrtQueries() < drrt.drrtQueries());
    // Lazy TOM on the exact_first oracle: every plan passes the checker.
    auto method = core::makeMethod("tom", 1);
    const core::SolveResult r = core::solveRearrangement(
        exact, *method,
        {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 60.0});
    REQUIRE(r.status == core::SolveStatus::kSolved);
    const check::CheckReport report = check::checkSolution(problem, core::toSolution(exact, r));
    CHECK(report.valid());
  }
}
