// Solve a problem file with TOM through the installed facade; print status, cost, verdict.
#include <cstdio>

#include <duet/duet.h>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const duet::core::Problem problem = duet::readProblem(argv[1]);
  duet::SolveRequest request;
  request.method = "tom";
  const duet::SolveReport report = duet::solve(problem, request);
  std::printf("%s %.6f %s\n", duet::toString(report.result.status).data(), report.result.cost,
              report.check.valid() ? "valid" : "invalid");
  return report.check.valid() ? 0 : 1;
}
