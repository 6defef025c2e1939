// The plan checker on asynchronous schedules (core::Schedule): a schedule written here by
// hand for a picker plan (valid), and broken copies of it, each rejected naming its rule.
// The checker is never given schedules of the smoother here (see tests/planners).
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "duet/check/plan_checker.h"
#include "duet/core/duration.h"
#include "duet/core/io.h"
#include "duet/core/solution.h"

using namespace duet;

namespace {

core::Pose at(double x, double y) { return core::Pose::onTable(x, y); }

// Along y = 0.5: arm 0 carries 'a' from 0.4 to 0.9 and goes home; arm 1 then carries 'b'
// from 1.3 to 0.3 behind it. Discs of radius 0.05, 1 m/s, dwell 0.5 s.
core::Problem lineProblem() {
  core::Problem p;
  p.table = {{0.0, 0.0}, {2.0, 1.0}};
  p.arms = {core::Arm::picker("left", at(-0.5, 0.5), 0.05), core::Arm::picker("right", at(2.5, 0.5), 0.05)};
  p.objects = {core::Object::picker("a", at(0.4, 0.5), at(0.9, 0.5), 0.01),
               core::Object::picker("b", at(1.3, 0.5), at(0.3, 0.5), 0.01)};
  p.timing.dwell = 0.5;
  return p;
}

core::Waypoint w(double t, double x) { return {t, {x, 0.5}}; }

// The plan at full speed with the hand-made schedule: arm 1 runs from t = 0, waits at
// x = 1.0 (0.1 from arm 0 resting at its drop) until arm 0 leaves at 2.4, and follows it.
core::Solution scheduled(const core::Problem& p) {
  const core::Plan plan{{core::Transfer{{0, core::kIdle}}, core::Transfer{{core::kIdle, 1}}}};
  core::Solution s = core::straightLineSolution(p, plan, core::PlanSpace::kGeneral, "hand");
  core::Schedule sch;
  sch.arms[0] = {{w(0.0, -0.5), w(0.9, 0.4)},
                 {w(1.4, 0.4), w(1.9, 0.9)},
                 {w(2.4, 0.9), w(3.8, -0.5)},
                 {w(3.8, -0.5)},
                 {w(3.8, -0.5)}};
  sch.arms[1] = {{w(0.0, 2.5)},
                 {w(0.0, 2.5)},
                 {w(0.0, 2.5), w(1.2, 1.3)},
                 {w(1.7, 1.3), w(2.0, 1.0), w(2.4, 1.0), w(3.1, 0.3)},
                 {w(3.6, 0.3), w(5.8, 2.5)}};
  s.schedule = sch;
  return s;
}

bool names(const check::CheckReport& r, const std::string& rule) {
  return std::any_of(r.violations.begin(), r.violations.end(),
                     [&](const check::Violation& v) { return v.rule == rule; });
}
std::string all(const check::CheckReport& r) {
  std::string s;
  for (const auto& v : r.violations) s += "[" + v.rule + "] " + v.message + "\n";
  return s;
}

}  // namespace

TEST_CASE("schedule checker: a hand-made asynchronous schedule is valid", "[check][schedule]") {
  const core::Problem p = lineProblem();
  const core::Solution s = scheduled(p);
  const check::CheckReport r = check::checkSolution(p, s);
  INFO(all(r));
  CHECK(r.valid());
  CHECK(s.schedule->duration() == 5.8);
  CHECK(core::synchronousDuration(p, s) == Approx(8.0).epsilon(1e-12));
  REQUIRE_FALSE(r.notes.empty());
  CHECK(r.notes.back().find("5.8") != std::string::npos);
  // Through the file format and back.
  const core::Solution back = core::parseSolution(core::formatSolution(s, p), p);
  REQUIRE(back.schedule);
  CHECK(check::checkSolution(p, back).valid());
}

TEST_CASE("schedule checker: broken schedules name their rule", "[check][schedule]") {
  const core::Problem p = lineProblem();
  SECTION("collision: arm 1 does not wait for arm 0") {
    core::Solution s = scheduled(p);
    s.schedule->arms[1][3] = {w(1.7, 1.3), w(2.7, 0.3)};
    s.schedule->arms[1][4] = {w(3.2, 0.3), w(5.4, 2.5)};
    const auto r = check::checkSolution(p, s);
    INFO(all(r));
    CHECK(names(r, "arm-collision"));
  }
  SECTION("speeding: arm 0 reaches its first object too early") {
    core::Solution s = scheduled(p);
    s.schedule->arms[0][0] = {w(0.0, -0.5), w(0.8, 0.4)};
    const auto r = check::checkSolution(p, s);
    INFO(all(r));
    CHECK(names(r, "velocity"));
    CHECK_FALSE(names(r, "dwell"));
  }
  SECTION("no rest at the pick") {
    core::Solution s = scheduled(p);
    s.schedule->arms[0][1] = {w(1.0, 0.4), w(1.5, 0.9)};
    const auto r = check::checkSolution(p, s);
    INFO(all(r));
    CHECK(names(r, "dwell"));
  }
  SECTION("wrong order: arm 1 starts its transfer before its transit ends") {
    core::Solution s = scheduled(p);
    s.schedule->arms[1][3] = {w(1.0, 1.3), w(1.3, 1.0), w(2.4, 1.0), w(3.1, 0.3)};
    const auto r = check::checkSolution(p, s);
    INFO(all(r));
    CHECK(names(r, "schedule-timing"));
  }
  SECTION("wrong path: arm 1 runs its transfer backwards") {
    core::Solution s = scheduled(p);
    s.schedule->arms[1][3] = {w(1.7, 1.3), w(2.0, 1.0), w(2.4, 1.2), w(3.1, 0.3)};
    const auto r = check::checkSolution(p, s);
    INFO(all(r));
    CHECK(names(r, "schedule-path"));
  }
  SECTION("wrong path: a detour off the operation's segment") {
    core::Solution s = scheduled(p);
    s.schedule->arms[0][2] = {w(2.4, 0.9), {3.0, {0.3, 0.6}}, w(3.8, -0.5)};
    const auto r = check::checkSolution(p, s);
    INFO(all(r));
    CHECK(names(r, "schedule-path"));
  }
  SECTION("shape: a missing operation") {
    core::Solution s = scheduled(p);
    s.schedule->arms[0].pop_back();
    const auto r = check::checkSolution(p, s);
    CHECK(names(r, "schedule-shape"));
  }
}
