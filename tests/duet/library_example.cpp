// The example of docs/library.md, verbatim (keep the two identical): built and run by
// ctest in a folder where examples/ links to the bundled examples.
#include <cstdio>

#include "duet/duet.h"

int main() {
  duet::installInterruptHandler();  // Ctrl-C stops the solve (status interrupted)
  const duet::core::Problem problem = duet::readProblem("examples/picker-6.json");
  duet::SolveRequest request;  // eager tom, general space, auto planner, 300 s
  request.method = "exhaustive";
  request.termination = duet::Termination::onCancel(&duet::interruptFlag());
  const duet::SolveReport report = duet::solve(problem, request);
  std::printf("%s, cost %.6f, %lld queries\n", duet::toString(report.result.status).data(),
              report.result.cost, static_cast<long long>(report.result.planner_queries));
  if (report.result.has_plan && report.check.valid())
    duet::writeSolution("plan.json", report.solution, problem);
  return report.result.has_plan ? 0 : 1;
}
