// Does the planner find the paired transfers whose grasps coexist? For one Kuka problem,
// every ordered pair (i, j) (arm 0 carries i, arm 1 carries j) whose end states are free
// (KukaOracle::transferEndsFree, with the grasps the oracle picks) is planned as a
// transfer, and then the transits from home into it and from it back home. One CSV row
// per pair to stdout: i, j, the transfer's status (planned by a fast path:
// straight, staggered or lifted, found by dRRT*, or the dRRT* status), its Eq. 4 length, dRRT* iterations,
// and the same status for the two transits. Summary to stderr.
//
// Usage: duet_bench_kuka_pair_motions PROBLEM [swivel=N] [iterations=N] [drrt-time=S]
//   [no-straight-first] [no-shortcut] [no-staggered] [no-lift] [vertices=N] [seed=N]
// iterations=N sets DrrtOptions::max_iterations with no time limit (results independent
// of the machine's load); drrt-time=S a wall-clock budget instead.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "duet/planners/kuka_oracle.h"
#include "duet/scene/problem_validation.h"

using namespace duet;

namespace {

// Motions answered without dRRT*: straight, staggered or lifted.
int fastPaths(const planners::KukaOracle& o) {
  return o.straightSuccesses() + o.staggeredSuccesses() + o.liftedSuccesses();
}

std::string statusOf(const planners::KukaOracle& oracle, const core::MotionResult& r, int fast_before) {
  if (r.planned()) return fastPaths(oracle) > fast_before ? "fast" : "found";
  if (oracle.lastFailure().find("drrt ") == std::string::npos) return "grasp";
  return std::string(duet::toString(oracle.lastDrrt().status));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s PROBLEM [options]\n", argv[0]);
    return 2;
  }
  const core::Problem problem = scene::readProblemFile(argv[1]);
  planners::KukaOracle::Options o;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "no-straight-first") o.straight_first = false;
    if (a == "no-shortcut") o.shortcut = false;
    if (a == "no-staggered") o.staggered = false;
    if (a == "no-lift") o.lift_heights.clear();
    if (a.rfind("swivel=", 0) == 0) o.swivel_grasps = std::atoi(a.c_str() + 7);
    if (a.rfind("vertices=", 0) == 0) o.prm.vertices = std::atoi(a.c_str() + 9);
    if (a.rfind("seed=", 0) == 0) o.prm.seed = std::strtoull(a.c_str() + 5, nullptr, 10);
    if (a.rfind("drrt-time=", 0) == 0) o.drrt.time_limit_s = std::atof(a.c_str() + 10);
    if (a.rfind("iterations=", 0) == 0) {
      o.drrt.max_iterations = std::atol(a.c_str() + 11);
      o.drrt.time_limit_s = 0.0;
    }
  }
  planners::KukaOracle oracle(problem, o);
  const int n = problem.numObjects();
  int pairs = 0, planned = 0, all_three = 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("i,j,transfer,length,iterations,transit_in,transit_out\n");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const core::Transfer t{{i, j}};
      if (i == j || !oracle.transferEndsFree(t)) continue;
      ++pairs;
      int s = fastPaths(oracle);
      const core::MotionResult r = oracle.transfer(t);
      const std::string st = statusOf(oracle, r, s);
      const long iterations = st == "fast" ? 0 : oracle.lastDrrt().iterations;
      s = fastPaths(oracle);
      const core::MotionResult in = oracle.transit(core::kHome, t);
      const std::string si = statusOf(oracle, in, s);
      s = fastPaths(oracle);
      const core::MotionResult out = oracle.transit(t, core::kHome);
      const std::string so = statusOf(oracle, out, s);
      planned += r.planned();
      all_three += r.planned() && in.planned() && out.planned();
      std::printf("%d,%d,%s,%.4f,%ld,%s,%s\n", i, j, st.c_str(),
                  r.planned() ? std::max(r.length[0], r.length[1]) : -1.0, iterations, si.c_str(),
                  so.c_str());
    }
  // The one-arm transfers, for comparison: object, arm, status, length.
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k) {
      const core::Transfer t = k == 0 ? core::Transfer{{i, core::kIdle}} : core::Transfer{{core::kIdle, i}};
      const int s = fastPaths(oracle);
      const core::MotionResult r = oracle.transfer(t);
      // The endpoint distance with the primary grasps, and the least over all pairs of
      // the arm's grasps (primary or swivel) at the start and the goal.
      const std::vector<planners::State>& a = oracle.grasps(k, i, false);
      const std::vector<planners::State>& b = oracle.grasps(k, i, true);
      double least = -1.0;
      for (const auto& qa : a)
        for (const auto& qb : b)
          if (least < 0 || (qb - qa).norm() < least) least = (qb - qa).norm();
      std::fprintf(stderr, "one-arm,%d,%d,%s,%.4f,%.4f,%.4f\n", i, k, statusOf(oracle, r, s).c_str(),
                   r.planned() ? r.length[static_cast<std::size_t>(k)] : -1.0,
                   a.empty() ? -1.0 : (b.front() - a.front()).norm(), least);
    }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(
      stderr,
      "%d ordered pairs with free end states: transfer planned %d, with both home transits %d; %.1f s\n",
      pairs, planned, all_three, secs);
  return 0;
}
