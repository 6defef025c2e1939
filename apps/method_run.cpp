#include "method_run.h"

#include "collision_checked_oracle.h"
#include "duet/core/errors.h"

namespace duet::app {

MethodRun runMethod(const core::Problem& problem, const MethodRequest& request, const std::string& what) {
  std::unique_ptr<core::RearrangementMethod> method = core::makeMethod(request.method, request.seed, core::TourSolver::Options{.method = request.tour});
  if (!method) {
    throw core::InputError(what, "", "unknown method (expected tom, milp, exhaustive, random or single)",
                           request.method);
  }
  const std::unique_ptr<core::MotionOracle> oracle_owner = makeCommandOracle(problem, request.planner, what);
  core::MotionOracle& oracle = *oracle_owner;
  MethodRun run;
  try {
    run.result = core::solveRearrangement(
        oracle, *method, {.space = request.space, .evaluation = request.evaluation, .time_limit_s = request.time_limit_s});
  } catch (const core::ModelError& e) {
    throw core::InputError(what, "", e.what(), request.method);
  }
  run.solution = core::toSolution(oracle, run.result);
  if (run.result.status == core::SolveStatus::kSolved) run.check = check::checkSolution(problem, run.solution);
  return run;
}

}  // namespace duet::app
