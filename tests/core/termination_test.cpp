// The termination condition in the task-level driver: a deadline or a cancel flag stops
// every method within about one motion query, with the status that says why, keeps a
// plan only when it is complete, and never records a stopped query as a failed motion.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "duet/base/termination.h"
#include "duet/core/motion_oracle.h"
#include "duet/core/picker_generator.h"
#include "duet/core/rearrangement.h"
#include "duet/core/rearrangement_milp.h"

namespace {

using namespace duet;
using Clock = std::chrono::steady_clock;

// The straight-line oracle with a fixed planning time per query (a stand-in for a
// motion planner) that also honours the oracle's termination inside the query.
class SlowOracle : public core::StraightLineOracle {
 public:
  SlowOracle(const core::Problem& p, double seconds) : StraightLineOracle(p), seconds_(seconds) {}

 protected:
  core::MotionResult computeTransfer(const core::Transfer& t) override {
    if (!wait()) return {core::MotionStatus::kStopped, {0.0, 0.0}};
    return StraightLineOracle::computeTransfer(t);
  }
  core::MotionResult computeTransit(const core::Transfer& from, const core::Transfer& to) override {
    if (!wait()) return {core::MotionStatus::kStopped, {0.0, 0.0}};
    return StraightLineOracle::computeTransit(from, to);
  }

 private:
  bool wait() const {
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds_));
    while (Clock::now() < end) {
      if (termination().stop()) return false;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return true;
  }
  double seconds_;
};

core::Problem instance(int n) {
  core::PickerGeneratorOptions g;
  g.objects = n;
  g.seed = 3;
  g.arm_radius = 0.0;
  return core::generatePicker(g);
}

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

TEST_CASE("a stopped query is answered kStopped, neither counted nor cached", "[core][termination]") {
  const core::Problem p = instance(4);
  core::StraightLineOracle oracle(p);
  CancelFlag flag;
  flag.request();
  oracle.setTermination(Termination::onCancel(&flag));
  const core::Transfer t{{0, 1}};
  CHECK(oracle.transfer(t).stopped());
  CHECK(oracle.transit(core::kHome, t).stopped());
  CHECK(oracle.cachedTransfer(t) == nullptr);
  CHECK(oracle.stats().queries() == 0);
  CHECK(oracle.stats().failed_queries == 0);
  CHECK(oracle.stats().stopped_queries == 2);
  oracle.setTermination(Termination());
  CHECK(oracle.transfer(t).planned());
  CHECK(oracle.stats().transfer_queries == 1);
}

TEST_CASE("every method stops at a deadline within about one query", "[core][termination]") {
  const core::Problem p = instance(8);
  for (const char* name : {"tom", "exhaustive", "milp", "random", "single"}) {
    for (const core::Evaluation ev : {core::Evaluation::kEager, core::Evaluation::kLazy}) {
      INFO(name << " " << duet::toString(ev));
      SlowOracle oracle(p, 0.02);  // 8 objects: thousands of queries, far more than 0.3 s
      auto method = core::makeMethod(name, 1);
      const auto t0 = Clock::now();
      const core::SolveResult r =
          core::solveRearrangement(oracle, *method, {.space = core::PlanSpace::kPaired, .evaluation = ev, .time_limit_s = 0.3});
      const double took = secondsSince(t0);
      CHECK(took < 0.3 + 0.5);
      if (r.status != core::SolveStatus::kSolved) {
        CHECK(r.status == core::SolveStatus::kTimeLimit);
      }
      // A plan that comes back is complete and planned, whatever the status.
      if (r.has_plan) CHECK(core::plannedLengths(oracle, r.plan).has_value());
      // Nothing stopped was taken for a failed motion.
      CHECK(r.blocked_transfers + r.blocked_transits == static_cast<std::size_t>(r.failed_queries));
      CHECK(oracle.termination().hasDeadline() == false);  // the driver put the old condition back
    }
  }
}

TEST_CASE("a cancel flag set from another thread interrupts eager exhaustive search and the MILP", "[core][termination]") {
  const core::Problem p = instance(8);
  for (const char* name : {"exhaustive", "milp"}) {
    INFO(name);
    SlowOracle oracle(p, 0.01);
    auto method = core::makeMethod(name, 1);
    CancelFlag flag;
    std::thread canceller([&flag] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      flag.request();
    });
    const auto t0 = Clock::now();
    const core::SolveResult r = core::solveRearrangement(
        oracle, *method, {.space = core::PlanSpace::kPaired, .time_limit_s = 60.0, .termination = Termination::onCancel(&flag)});
    canceller.join();
    CHECK(secondsSince(t0) < 0.2 + 0.5);
    CHECK(r.status == core::SolveStatus::kInterrupted);
    CHECK(r.failed_queries == 0);
  }
}

TEST_CASE("a condition that is stopped already returns at once without queries", "[core][termination]") {
  const core::Problem p = instance(6);
  CancelFlag flag;
  flag.request();
  for (const char* name : {"tom", "exhaustive", "milp", "random", "single"}) {
    INFO(name);
    core::StraightLineOracle oracle(p);
    auto method = core::makeMethod(name, 1);
    const core::SolveResult r = core::solveRearrangement(oracle, *method, {.termination = Termination::onCancel(&flag)});
    CHECK(r.status == core::SolveStatus::kInterrupted);
    CHECK_FALSE(r.has_plan);
    CHECK(r.planner_queries == 0);
  }
}

TEST_CASE("without a stop the result is unchanged: solved, with a plan", "[core][termination]") {
  const core::Problem p = instance(6);
  core::StraightLineOracle oracle(p);
  auto method = core::makeMethod("exhaustive", 1);
  CancelFlag flag;
  const core::SolveResult r = core::solveRearrangement(oracle, *method, {.termination = Termination::onCancel(&flag)});
  CHECK(r.status == core::SolveStatus::kSolved);
  CHECK(r.has_plan);
  CHECK(r.planner_queries > 0);
}
