// One Kuka problem, one method: the two-arm ratio diagnosis of docs/kuka.md. Prints one
// CSV row: status, Eq. 4 cost, checker verdict, planner queries, failed queries by cause
// (KukaOracle::FailureCounts), paired and one-arm transfers of the plan, the cost of the
// first and last transits (from and back to home), wall time.
//
// Usage: duet_bench_kuka_ratio PROBLEM METHOD eager|lazy TIME_LIMIT [no-straight-first]
//   [vertices=N] [drrt-time=S] [seed=N] [swivel=N] [iterations=N]
// iterations=N: dRRT* stops after N iterations per query, with no wall-clock limit, so
// the result does not depend on the machine's load. no-shortcut, no-staggered: KukaOracle's shortcut
// or staggered straight motions off. no-lift: no lifted motions. The last two columns count
// the staggered and the lifted motions. swivel=N: KukaOracle's
// swivel_grasps. With the environment variable DUET_BENCH_PLAN set, the plan's transfers go to stderr.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "duet/check/plan_checker.h"
#include "duet/core/rearrangement.h"
#include "duet/planners/kuka_oracle.h"
#include "duet/scene/problem_validation.h"

using namespace duet;

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s PROBLEM METHOD eager|lazy TIME_LIMIT [options]\n", argv[0]);
    return 2;
  }
  const core::Problem problem = scene::readProblemFile(argv[1]);
  const std::string method_name = argv[2];
  const bool lazy = std::string(argv[3]) == "lazy";
  const double limit = std::atof(argv[4]);
  planners::KukaOracle::Options o;
  for (int i = 5; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "no-straight-first") o.straight_first = false;
    if (a == "no-shortcut") o.shortcut = false;
    if (a == "no-staggered") o.staggered = false;
    if (a == "no-lift") o.lift_heights.clear();
    if (a.rfind("vertices=", 0) == 0) o.prm.vertices = std::atoi(a.c_str() + 9);
    if (a.rfind("drrt-time=", 0) == 0) o.drrt.time_limit_s = std::atof(a.c_str() + 10);
    if (a.rfind("seed=", 0) == 0) o.prm.seed = std::strtoull(a.c_str() + 5, nullptr, 10);
    if (a.rfind("swivel=", 0) == 0) o.swivel_grasps = std::atoi(a.c_str() + 7);
    if (a.rfind("iterations=", 0) == 0) {  // an iteration budget, no wall-clock limit
      o.drrt.max_iterations = std::atol(a.c_str() + 11);
      o.drrt.time_limit_s = 0.0;
    }
  }
  planners::KukaOracle oracle(problem, o);
  auto method = core::makeMethod(method_name, 1);
  core::SolveOptions so;
  so.evaluation = lazy ? core::Evaluation::kLazy : core::Evaluation::kEager;
  so.time_limit_s = limit;
  const core::SolveResult r = core::solveRearrangement(oracle, *method, so);
  int paired = 0, one_arm = 0;
  double first = 0.0, last = 0.0;
  std::string valid = "NA";
  if (r.has_plan) {
    for (const core::Transfer& t : r.plan.transfers) {
      (t.object[0] != core::kIdle && t.object[1] != core::kIdle ? paired : one_arm) += 1;
      if (std::getenv("DUET_BENCH_PLAN")) std::fprintf(stderr, "(%d, %d) ", t.object[0], t.object[1]);
    }
    if (std::getenv("DUET_BENCH_PLAN")) std::fprintf(stderr, "\n");
    const core::Solution s = core::toSolution(oracle, r);
    if (!s.operations.empty()) {
      first = s.operations.front().cost;
      last = s.operations.back().cost;
    }
    valid = check::checkSolution(problem, s).valid() ? "OK" : "FAIL";
  }
  const auto& f = oracle.failureCounts();
  std::printf("%s,%s,%s,%.6f,%s,%lld,%lld,%d,%d,%d,%d,%d,%d,%d,%.4f,%.4f,%.3f,%d,%d,%d\n",
              method_name.c_str(), lazy ? "lazy" : "eager", std::string(duet::toString(r.status)).c_str(),
              r.has_plan ? r.cost : -1.0, valid.c_str(), static_cast<long long>(r.planner_queries),
              static_cast<long long>(r.failed_queries), f.ik, f.endpoint, f.disconnected, f.timeout,
              f.straight, paired, one_arm, first, last, r.time_s, oracle.straightSuccesses(),
              oracle.staggeredSuccesses(), oracle.liftedSuccesses());
  return 0;
}
