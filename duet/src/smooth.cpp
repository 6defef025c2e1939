#include "duet/facade/smooth.h"

#include <cmath>

#include "duet/base/error.h"
#include "duet/core/duration.h"
#include "duet/planners/smoothing.h"

namespace duet {

SmoothReport smooth(const core::Problem& problem, const core::Solution& solution,
                    const SmoothRequest& request) {
  if (std::isnan(request.time_limit_s) || !(request.time_limit_s > 0.0)) {
    throw InputError("duet::smooth: the time limit must be a positive number of seconds");
  }
  if (solution.operations.empty()) {
    throw InputError("duet::smooth: the solution has no plan to smooth (status " +
                     std::string(duet::toString(solution.status)) + ")");
  }
  planners::SmoothingOptions options;
  options.refine = request.refine;
  const planners::SmoothingResult r =
      planners::smoothSolution(problem, solution, options, request.termination.within(request.time_limit_s));
  SmoothReport report;
  report.status = planners::smoothingStatusName(r.status);
  report.solution = r.solution;
  report.synchronous_duration = r.synchronous_duration;
  report.diagram_duration = r.diagram_duration;
  report.refined_duration = r.refined_duration;
  report.duration = r.duration();
  report.lower_bound = r.lower_bound;
  report.diagram_time_s = r.diagram_time_s;
  report.refine_time_s = r.refine_time_s;
  report.time_s = r.total_time_s;
  report.refined_accepted = r.refined_accepted;
  report.check = check::checkSolution(problem, report.solution);
  return report;
}

double solutionDuration(const core::Problem& problem, const core::Solution& solution) {
  if (solution.schedule) return solution.schedule->duration();
  return core::synchronousDuration(problem, solution);
}

}  // namespace duet
