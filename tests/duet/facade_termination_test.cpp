// The facade's termination condition on a problem where every query is a dRRT* search:
// eager MILP and eager exhaustive search on a generated 6-object Kuka problem (what
// `duet generate kuka -n 6 -s 3` writes) with a 5 s limit return within about a second
// of it, with the status time_limit; a set cancel flag gives interrupted at once.
#include <catch2/catch.hpp>

#include <chrono>

#include "duet/duet.h"

namespace {

const duet::core::Problem& kuka6() {
  static const duet::core::Problem p = [] {
    duet::core::KukaGeneratorOptions options;  // the command's defaults
    options.objects = 6;
    options.seed = 3;
    return duet::generateKuka(options);
  }();
  return p;
}

double secondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("facade solve on a Kuka problem stops at the time limit", "[duet][termination][kuka]") {
  REQUIRE(kuka6().numObjects() == 6);
  for (const char* method : {"milp", "exhaustive"}) {
    INFO(method);
    duet::SolveRequest request;
    request.method = method;
    request.time_limit_s = 5.0;
    duet::SolveReport report;
    const double wall = secondsOf([&] { report = duet::solve(kuka6(), request); });
    INFO("wall " << wall << " s, status " << duet::toString(report.result.status) << ", queries "
                 << report.result.planner_queries);
    CHECK(wall <= 5.0 + 1.0);
    // Both need far more than 5 s of dRRT* queries on this instance.
    CHECK(report.result.status == duet::core::SolveStatus::kTimeLimit);
    CHECK(report.planner == "drrt");
    // A plan kept at the limit was checked.
    CHECK(report.checked == report.result.has_plan);
    if (report.result.has_plan) CHECK(report.check.valid());
  }
}

TEST_CASE("facade solve with a set cancel flag is interrupted at once", "[duet][termination]") {
  duet::CancelFlag cancel;
  cancel.request();
  duet::SolveRequest request;
  request.method = "exhaustive";
  request.termination = duet::Termination::after(300.0, &cancel);
  const duet::core::Problem problem = duet::readProblem(DUET_EXAMPLES_DIR "/picker-6.json");
  const duet::SolveReport report = duet::solve(problem, request);
  CHECK(report.result.status == duet::core::SolveStatus::kInterrupted);
  CHECK(report.result.planner_queries == 0);
  CHECK_FALSE(report.result.has_plan);
  CHECK_FALSE(report.checked);
}
