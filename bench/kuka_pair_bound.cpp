// How many paired transfers can a Kuka instance have at all? For every pair of objects
// (i, j), i != j, and both arm assignments (arm 0 carries i and arm 1 carries j, or the
// reverse), the paired transfer is possible only if both arms can grasp their objects at
// the same time at the starts and again at the goals: the oracle's top-down grasps
// (planners::KukaOracle, the grasps every planner uses) exist for the assigned arms and
// ArmCollisionWorld::pairFree holds with both objects in hand, at the planner's clearance
// (5 mm). An endpoint that fails this makes every motion of that transfer fail
// (dRRT*'s "invalid endpoint"), whatever the path between.
//
// The pairs that pass form a graph on the objects; a plan's paired transfers are a
// matching in it (each object is carried once), so the maximum matching M bounds the
// number of paired transfers of any plan, and a plan has at least n - M transfers.
// Prints one CSV row: n, ordered arm-object pairs feasible / tried, object pairs with a
// feasible assignment / all, the maximum matching M, n - M.
//
// Usage: duet_bench_kuka_pair_bound PROBLEM
#include <algorithm>
#include <cstdio>
#include <vector>

#include "duet/planners/kuka_oracle.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/problem_validation.h"

using namespace duet;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PROBLEM\n", argv[0]);
    return 2;
  }
  const core::Problem p = scene::readProblemFile(argv[1]);
  planners::KukaOracle::Options o;
  o.planner = planners::KukaOracle::Options::Planner::kStraight;  // grasps only, no roadmap
  const planners::KukaOracle oracle(p, o);
  const geometry::ArmCollisionWorld world = scene::kukaCollisionWorld(p, o.world);
  const int n = p.numObjects();
  auto feasible = [&](int i, int j) {  // arm 0 carries i, arm 1 carries j
    for (bool goal : {false, true}) {
      const planners::State* a = oracle.grasp(0, i, goal);
      const planners::State* b = oracle.grasp(1, j, goal);
      if (a == nullptr || b == nullptr) return false;
      const auto& oi = p.objects[static_cast<std::size_t>(i)];
      const auto& oj = p.objects[static_cast<std::size_t>(j)];
      if (!world.pairFree(*a, *b, scene::heldBox(oi.size), scene::heldBox(oj.size))) return false;
    }
    return true;
  };
  std::vector<std::vector<bool>> edge(static_cast<std::size_t>(n),
                                      std::vector<bool>(static_cast<std::size_t>(n)));
  int ordered = 0, ordered_ok = 0, pairs_ok = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      ++ordered;
      if (feasible(i, j)) {
        ++ordered_ok;
        edge[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = true;
        edge[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = true;
      }
    }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      pairs_ok += edge[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  // Maximum matching by dynamic programming over subsets (n <= 20): best[S] is the
  // largest matching within the objects of S; the lowest object of S is unmatched or
  // matched to a neighbour in S.
  std::vector<int> best(std::size_t{1} << n, 0);
  for (unsigned s = 1; s < best.size(); ++s) {
    const int i = __builtin_ctz(s);
    const unsigned rest = s & ~(1u << i);
    int b = best[rest];
    for (int j = i + 1; j < n; ++j)
      if ((rest >> j & 1u) && edge[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)])
        b = std::max(b, 1 + best[rest & ~(1u << j)]);
    best[s] = b;
  }
  const int m = best.back();
  std::printf("%d,%d,%d,%d,%d,%d,%d\n", n, ordered_ok, ordered, pairs_ok, n * (n - 1) / 2, m, n - m);
  return 0;
}
