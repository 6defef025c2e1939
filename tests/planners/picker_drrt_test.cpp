// dRRT* in the picker domain: the fallback of PickerOracle and --planner drrt, with
// every returned path checked by the exact tests `duet check` uses.
#include <catch2/catch.hpp>

#include <cmath>

#include "duet/check/plan_checker.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
#include "duet/geometry/clearance.h"
#include "duet/planners/picker_oracle.h"
#include "duet/planners/two_disc_coordination.h"
#include "duet/scene/obstacles.h"

using namespace duet;

namespace {

core::Pose at(double x, double y) { return core::Pose::onTable(x, y); }

core::Obstacle rect(double x0, double y0, double x1, double y1) {
  return core::Obstacle{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// A corridor y in [0.47, 0.53] through x in [0.3, 0.7] with a side pocket
// x in [0.46, 0.54], y up to 0.6; arms of radius 0.02 swap ends of the corridor.
core::Problem corridorProblem() {
  core::Problem p;
  p.arms = {core::Arm{}, core::Arm{}};
  p.arms[0].name = "a0";
  p.arms[0].home = at(-0.1, 0.5);
  p.arms[0].radius = 0.02;
  p.arms[1].name = "a1";
  p.arms[1].home = at(1.1, 0.5);
  p.arms[1].radius = 0.02;
  p.objects = {core::Object::picker("o0", at(0.2, 0.5), at(0.85, 0.5), 0.01),
               core::Object::picker("o1", at(0.8, 0.5), at(0.15, 0.5), 0.01)};
  p.obstacles = {rect(0.3, 0.1, 0.7, 0.47), rect(0.3, 0.53, 0.46, 0.9), rect(0.54, 0.53, 0.7, 0.9),
                 rect(0.46, 0.6, 0.54, 0.9)};
  return p;
}

planners::TimedPath timed(const std::vector<core::Waypoint>& w) {
  planners::TimedPath out;
  for (const core::Waypoint& p : w) out.push_back({p.t, planners::Point2(p.q[0], p.q[1])});
  return out;
}

// Exact tests of the checker on one operation's paths: arm discs apart, obstacles clear.
void requireCollisionFree(const core::Problem& p, const core::OperationPaths& paths) {
  CHECK(planners::minSeparation(timed(paths[0]), timed(paths[1])) >=
        p.arms[0].radius + p.arms[1].radius - 1e-9);
  for (int k = 0; k < 2; ++k) {
    std::vector<geometry::Point2> poly;
    for (const core::Waypoint& w : paths[static_cast<std::size_t>(k)]) poly.emplace_back(w.q[0], w.q[1]);
    CHECK(geometry::polylineClearance(scene::obstaclePolygons(p), poly) >=
          p.arms[static_cast<std::size_t>(k)].radius - 1e-9);
  }
}

}  // namespace

TEST_CASE("picker dRRT*: corridor swap fails for the fast planner, the fallback plans it",
          "[planners][drrt][picker]") {
  const core::Problem p = corridorProblem();
  const core::Transfer swap{{0, 1}};
  planners::PickerOracle::Options fast_only;
  fast_only.drrt_fallback = false;
  fast_only.detours = false;
  planners::PickerOracle fast(p, fast_only);
  CHECK_FALSE(fast.transfer(swap).planned());
  CHECK(fast.lastFailure().find("no_schedule") != std::string::npos);

  planners::PickerOracle::Options opt;
  opt.drrt.time_limit_s = 0.0;  // deterministic: iteration limit only
  opt.drrt.max_iterations = 20000;
  planners::PickerOracle oracle(p, opt);
  const core::MotionResult r = oracle.transfer(swap);
  INFO(oracle.lastFailure());
  REQUIRE(r.planned());
  CHECK(oracle.drrtQueries() == 1);
  const core::OperationPaths paths = oracle.transferPaths(swap);
  REQUIRE(paths[0].front().q == std::vector<double>{0.2, 0.5});
  REQUIRE(paths[0].back().q == std::vector<double>{0.85, 0.5});
  REQUIRE(paths[1].front().q == std::vector<double>{0.8, 0.5});
  REQUIRE(paths[1].back().q == std::vector<double>{0.15, 0.5});
  CHECK(core::arcLength(paths[0]) == Approx(r.length[0]).epsilon(1e-12));
  CHECK(core::arcLength(paths[1]) == Approx(r.length[1]).epsilon(1e-12));
  requireCollisionFree(p, paths);
  // Each arm travels at least the straight distance between its ends (0.65), and not
  // more than that plus a loop around the whole wall block grown by the arm radius
  // (x in [0.28, 0.72], y in [0.08, 0.92]: perimeter 2 (0.44 + 0.84) = 2.56).
  const double loop = 2.0 * ((0.7 - 0.3 + 0.04) + (0.9 - 0.1 + 0.04));
  for (int k = 0; k < 2; ++k) {
    INFO("arm " << k << " length " << r.length[static_cast<std::size_t>(k)]);
    CHECK(r.length[static_cast<std::size_t>(k)] >= 0.65 - 1e-12);
    CHECK(r.length[static_cast<std::size_t>(k)] <= 0.65 + loop);
  }
}

TEST_CASE("picker dRRT*: --planner drrt plans pass the exact checker", "[planners][drrt][picker]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    core::PickerGeneratorOptions gen;
    gen.objects = 3 + static_cast<int>(seed);
    gen.obstacles = static_cast<int>(seed % 3);
    gen.seed = seed;
    const core::Problem problem = core::generatePicker(gen);
    planners::PickerOracle::Options opt;
    opt.planner = planners::PickerOracle::Options::Planner::kDrrt;
    opt.drrt.time_limit_s = 0.0;  // deterministic: iteration limit only
    opt.drrt.max_iterations = 20000;
    planners::PickerOracle oracle(problem, opt);
    auto method = core::makeMethod("tom", 1);
    const core::SolveResult r = core::solveRearrangement(
        oracle, *method,
        {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 60.0});
    INFO("seed " << seed << ": " << oracle.lastFailure());
    REQUIRE(r.status == core::SolveStatus::kSolved);
    CHECK(oracle.drrtQueries() > 0);
    const core::Solution solution = core::toSolution(oracle, r);
    const check::CheckReport report = check::checkSolution(problem, solution);
    INFO((report.violations.empty() ? std::string() : report.violations.front().message));
    CHECK(report.valid());
    // Estimates (roadmap shortest paths) never exceed the planned lengths.
    for (const core::Transfer& t : r.plan.transfers) {
      const auto est = oracle.estimateTransfer(t);
      const core::MotionResult* m = oracle.cachedTransfer(t);
      REQUIRE(m);
      CHECK(est[0] <= m->length[0] + 1e-12);
      CHECK(est[1] <= m->length[1] + 1e-12);
    }
  }
}

TEST_CASE("picker dRRT*: same seed, same roadmap and paths", "[planners][drrt][picker]") {
  const core::Problem p = corridorProblem();
  const auto run = [&] {
    planners::PickerOracle::Options opt;
    opt.planner = planners::PickerOracle::Options::Planner::kDrrt;
    opt.drrt.time_limit_s = 0.0;
    opt.drrt.max_iterations = 3000;
    planners::PickerOracle oracle(p, opt);
    const core::Transfer t{{0, core::kIdle}};
    REQUIRE(oracle.transfer(t).planned());
    const auto paths = oracle.transferPaths(t);
    std::vector<double> flat;
    for (const auto& w : paths[0]) flat.insert(flat.end(), {w.t, w.q[0], w.q[1]});
    for (const auto& w : paths[1]) flat.insert(flat.end(), {w.t, w.q[0], w.q[1]});
    // The idle arm stayed at home.
    for (const auto& w : paths[1]) CHECK(w.q == std::vector<double>{1.1, 0.5});
    const auto& rm = oracle.roadmap(0);
    for (int v = 0; v < rm.vertexCount(); v += 97) flat.insert(flat.end(), {rm.state(v)[0], rm.state(v)[1]});
    return flat;
  };
  CHECK(run() == run());
}
