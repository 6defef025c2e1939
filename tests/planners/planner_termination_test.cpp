// The termination condition inside the planners (duet/base/termination.h): a deadline or
// a cancel flag cuts a PRM* construction, a coordination search and a dRRT* query short;
// the oracles answer such a query MotionStatus::kStopped, which MotionOracle neither
// counts nor caches, and the same query asked again without the stop is planned.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "duet/base/termination.h"
#include "duet/core/io.h"
#include "duet/planners/box_space.h"
#include "duet/planners/drrt.h"
#include "duet/planners/kuka_oracle.h"
#include "duet/planners/picker_oracle.h"
#include "duet/planners/roadmap.h"
#include "duet/planners/two_disc_coordination.h"

using namespace duet;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

core::Pose at(double x, double y) { return core::Pose::onTable(x, y); }

core::Obstacle rect(double x0, double y0, double x1, double y1) {
  return core::Obstacle{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// The corridor swap of picker_drrt_test.cpp: a corridor one disc wide with a side pocket,
// the two arms swapping its ends (the fast planner cannot coordinate it).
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

// dRRT* that never ends by itself before its time limit: no certificate, no stop at the
// lower bound (so a query is "hard" for as long as the budget lasts).
planners::DrrtOptions endless(double time_limit_s) {
  planners::DrrtOptions d;
  d.time_limit_s = time_limit_s;
  d.certify = false;
  d.stop_at_lower_bound = false;
  return d;
}

}  // namespace

TEST_CASE("PRM*: a stopped construction returns what it built and says so", "[planners][termination]") {
  const planners::BoxArmSpace space(planners::State::Zero(2), planners::State::Ones(2), {});
  planners::PrmOptions o;
  o.vertices = 400;
  const planners::Roadmap full = planners::buildPrm(space, {}, o, Termination());
  CHECK_FALSE(full.stopped());
  CHECK(full.vertexCount() == 400);
  CHECK(full.edgeCount() > 0);
  const planners::Roadmap cut = planners::buildPrm(space, {}, o, Termination::after(0.0));
  CHECK(cut.stopped());
  CHECK(cut.vertexCount() < 400);
  CHECK(cut.edgeCount() == 0);
}

TEST_CASE("coordination: an expired termination gives no_schedule / stopped", "[planners][termination]") {
  const std::array<std::vector<planners::Point2>, 2> paths{
      std::vector<planners::Point2>{{0.0, 0.0}, {1.0, 0.0}},
      std::vector<planners::Point2>{{0.5, -0.5}, {0.5, 0.5}}};
  const planners::TwoDiscCoordinator c;
  const planners::CoordinationResult free_run = c.solve(paths, {0.05, 0.05}, Termination());
  CHECK(free_run.status == planners::CoordinationStatus::kFound);
  const planners::CoordinationResult cut = c.solve(paths, {0.05, 0.05}, Termination::after(0.0));
  CHECK(cut.status == planners::CoordinationStatus::kNoSchedule);
  CHECK(cut.reason == planners::NoScheduleReason::kStopped);
}

TEST_CASE("picker dRRT*: a 0.2 s termination ends a hard query in time, kStopped, not cached",
          "[planners][termination][drrt]") {
  const core::Problem p = corridorProblem();
  const core::Transfer swap{{0, 1}};
  planners::PickerOracle::Options o;
  o.planner = planners::PickerOracle::Options::Planner::kDrrt;
  o.drrt = endless(1.5);
  planners::PickerOracle oracle(p, o);
  oracle.roadmap(0);  // both roadmaps, outside the measured query

  oracle.setTermination(Termination::after(0.2));
  const auto t0 = Clock::now();
  const core::MotionResult cut = oracle.transfer(swap);
  const double wall = secondsSince(t0);
  CHECK(cut.stopped());
  CHECK(wall < 0.2 + 0.5);
  CHECK(oracle.lastDrrt().stopped);
  CHECK(oracle.lastDrrt().time_s < 0.2 + 0.5);
  CHECK(oracle.cachedTransfer(swap) == nullptr);
  CHECK(oracle.stats().queries() == 0);
  CHECK(oracle.stats().failed_queries == 0);
  CHECK(oracle.stats().stopped_queries == 1);
  CHECK(oracle.drrtQueries() == 0);

  // Without the stop the same query runs to its own budget and plans.
  oracle.setTermination(Termination());
  const core::MotionResult again = oracle.transfer(swap);
  CHECK(again.planned());
  CHECK_FALSE(oracle.lastDrrt().stopped);
  CHECK(oracle.lastDrrt().time_s >= 1.5);
  REQUIRE(oracle.cachedTransfer(swap) != nullptr);
  CHECK(oracle.cachedTransfer(swap)->planned());
  CHECK(oracle.stats().transfer_queries == 1);
  CHECK(oracle.drrtQueries() == 1);
}

TEST_CASE("picker dRRT*: running out of the query's own budget is a failure, not a stop",
          "[planners][termination][drrt]") {
  const core::Problem p = corridorProblem();
  planners::PickerOracle::Options o;
  o.planner = planners::PickerOracle::Options::Planner::kDrrt;
  o.drrt = endless(0.2);
  planners::PickerOracle oracle(p, o);
  oracle.roadmap(0);
  // Far-away deadline: the 0.2 s budget ends the search; it found the swap (a planned
  // motion), and the result does not say stopped.
  oracle.setTermination(Termination::after(60.0));
  const core::MotionResult r = oracle.transfer(core::Transfer{{0, 1}});
  CHECK_FALSE(oracle.lastDrrt().stopped);
  CHECK(r.planned() == (oracle.lastDrrt().status == planners::DrrtStatus::kFound));
  CHECK(oracle.stats().stopped_queries == 0);
}

TEST_CASE("picker dRRT*: a stop during the roadmap construction keeps no roadmap",
          "[planners][termination][drrt]") {
  const core::Problem p = corridorProblem();
  planners::PickerOracle::Options o;
  o.planner = planners::PickerOracle::Options::Planner::kDrrt;
  o.drrt.time_limit_s = 0.0;
  o.drrt.max_iterations = 20000;
  planners::PickerOracle oracle(p, o);
  const core::Transfer swap{{0, 1}};
  // The oracle itself answers kStopped before calling the planner while the condition
  // says stop, so the condition must expire inside the query: a deadline shorter than
  // the roadmap construction (1500 vertices and exact edge checks per arm).
  oracle.setTermination(Termination::after(0.02));
  const core::MotionResult cut = oracle.transfer(swap);
  // Either the deadline passed inside the construction or before the query began; in
  // both cases the answer is kStopped and nothing was cached.
  CHECK(cut.stopped());
  CHECK(oracle.cachedTransfer(swap) == nullptr);
  oracle.setTermination(Termination());
  const core::MotionResult again = oracle.transfer(swap);
  CHECK(again.planned());
  // The roadmaps built now are complete: the same as a fresh oracle's.
  planners::PickerOracle fresh(p, o);
  CHECK(fresh.roadmap(0).vertexCount() == oracle.roadmap(0).vertexCount());
  CHECK(fresh.roadmap(1).edgeCount() == oracle.roadmap(1).edgeCount());
  CHECK_FALSE(oracle.roadmap(0).stopped());
  const core::MotionResult reference = fresh.transfer(swap);
  REQUIRE(reference.planned());
  CHECK(reference.length[0] == again.length[0]);
  CHECK(reference.length[1] == again.length[1]);
}

TEST_CASE("kuka dRRT*: a cancel flag set from another thread stops a query within 0.5 s",
          "[planners][termination][kuka]") {
  const std::filesystem::path file = std::filesystem::path(DUET_SOURCE_DIR) / "examples" / "kuka-4.json";
  const core::Problem p = core::parseProblemFile(file);
  planners::KukaOracle::Options o;
  o.straight_first = false;  // dRRT* for every motion
  o.prm.vertices = 300;
  o.drrt = endless(1.5);
  planners::KukaOracle oracle(p, o);
  oracle.roadmap(0);                         // both roadmaps, outside the measured query
  const core::Transfer t{{core::kIdle, 0}};  // arm 1 carries object 0, arm 0 stays home

  CancelFlag flag;
  oracle.setTermination(Termination::onCancel(&flag));
  std::atomic<Clock::rep> set_at{0};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    set_at.store(Clock::now().time_since_epoch().count());
    flag.request();
  });
  const auto t0 = Clock::now();
  const core::MotionResult cut = oracle.transfer(t);
  const auto t1 = Clock::now();
  canceller.join();
  const Clock::time_point requested{Clock::duration(set_at.load())};
  CHECK(cut.stopped());
  CHECK(oracle.lastDrrt().stopped);
  CHECK(std::chrono::duration<double>(t1 - requested).count() < 0.5);
  CHECK(std::chrono::duration<double>(t1 - t0).count() < 1.5);  // well before its own budget
  CHECK(oracle.cachedTransfer(t) == nullptr);
  CHECK(oracle.stats().failed_queries == 0);
  CHECK(oracle.stats().stopped_queries == 1);
  CHECK(oracle.drrtQueries() == 0);

  // Asking again without the stop plans it (and caches it).
  flag.reset();
  const core::MotionResult again = oracle.transfer(t);
  CHECK(again.planned());
  CHECK_FALSE(oracle.lastDrrt().stopped);
  REQUIRE(oracle.cachedTransfer(t) != nullptr);
  CHECK(oracle.cachedTransfer(t)->planned());
  CHECK(oracle.drrtQueries() == 1);
}
