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
// With a pre-grasp height H (second argument), a pair also counts as possible when the
// arms take turns: each waits with its tool H above its grasp point (top-down IK seeded at
// its grasp) while the other is at its grasp, so that the pair must be free in the states
// (grasp, pre-grasp) and (pre-grasp, grasp) instead of (grasp, grasp); how the arms get
// from one to the other is not checked, so this over-counts what turn-taking allows.
// Both objects count as held in every state. Prints to stderr how many colliding grasp
// pairs each lifted state frees.
//
// To stderr also: per bin of the objects' distance in the table plane, the end states
// tried, free with the primary grasps and free with some pair of the oracle's grasps.
//
// With swivel=N the oracle keeps swivel grasps (KukaOracle::Options::swivel_grasps, N
// angles; 0: the primary grasp only) and a pair counts when the grasps the oracle picks
// for the paired transfer are free at both ends.
//
// Usage: duet_bench_kuka_pair_bound PROBLEM [PREGRASP_HEIGHT] [swivel=N]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "duet/geometry/kuka_arm.h"
#include "duet/planners/kuka_oracle.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/problem_validation.h"

using namespace duet;

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: %s PROBLEM [PREGRASP_HEIGHT] [swivel=N]\n", argv[0]);
    return 2;
  }
  const core::Problem p = scene::readProblemFile(argv[1]);
  planners::KukaOracle::Options o;
  o.planner = planners::KukaOracle::Options::Planner::kStraight;  // grasps only, no roadmap
  double lift = 0.0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("swivel=", 0) == 0) {
      o.swivel_grasps = std::atoi(a.c_str() + 7);
    } else {
      lift = std::atof(a.c_str());
    }
  }
  planners::KukaOracle oracle(p, o);
  const geometry::ArmCollisionWorld world = scene::kukaCollisionWorld(p, o.world);
  const int n = p.numObjects();
  // Pre-grasp configurations: the tool `lift` above the grasp point, checked free.
  std::array<std::vector<std::array<std::optional<planners::State>, 2>>, 2> pre;
  for (int k = 0; k < 2 && lift > 0; ++k) {
    const geometry::KukaArm arm = scene::kukaArm(p.arms[static_cast<std::size_t>(k)]);
    pre[static_cast<std::size_t>(k)].resize(static_cast<std::size_t>(n));
    for (int o = 0; o < n; ++o)
      for (bool goal : {false, true}) {
        const planners::State* g = oracle.grasp(k, o, goal);
        if (g == nullptr) continue;
        const core::Object& ob = p.objects[static_cast<std::size_t>(o)];
        const core::Pose& pose = goal ? ob.goal : ob.start;
        const core::Point3 gp = core::kukaGraspPoint(pose, ob.size);
        auto q =
            geometry::topDownIk(arm, Eigen::Vector3d(gp.x, gp.y, gp.z + lift), pose.yaw.value_or(0.0), *g);
        if (q && world.armFree(k, *q, scene::heldBox(ob.size)))
          pre[static_cast<std::size_t>(k)][static_cast<std::size_t>(o)][goal ? 1 : 0] = q;
      }
  }
  std::array<int, 4> stagger{0, 0, 0, 0};  // free (grasp, pre), (pre, grasp), both; tried
  auto feasible = [&](int i, int j) {      // arm 0 carries i, arm 1 carries j
    // The oracle's grasps for the paired transfer (the primary grasps, or swivel grasps
    // where the primary ones collide).
    if (oracle.transferEndsFree(core::Transfer{{i, j}})) return true;
    for (bool goal : {false, true}) {
      const planners::State* a = oracle.grasp(0, i, goal);
      const planners::State* b = oracle.grasp(1, j, goal);
      if (a == nullptr || b == nullptr) return false;
      const auto hi = scene::heldBox(p.objects[static_cast<std::size_t>(i)].size);
      const auto hj = scene::heldBox(p.objects[static_cast<std::size_t>(j)].size);
      if (world.pairFree(*a, *b, hi, hj)) continue;
      if (lift <= 0) return false;
      const auto& pa = pre[0][static_cast<std::size_t>(i)][goal ? 1 : 0];
      const auto& pb = pre[1][static_cast<std::size_t>(j)][goal ? 1 : 0];
      if (!pa || !pb) return false;
      const bool gp = world.pairFree(*a, *pb, hi, hj), pg = world.pairFree(*pa, *b, hi, hj);
      stagger[0] += gp;
      stagger[1] += pg;
      stagger[2] += gp && pg;
      ++stagger[3];
      if (!gp || !pg) return false;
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
  int pre_found = 0;
  for (const auto& per_arm : pre)
    for (const auto& per_object : per_arm)
      for (const auto& q : per_object) pre_found += q.has_value();
  std::fprintf(stderr,
               "pre-grasp configurations found: %d of %d; colliding grasp pairs %d: free with arm 1 "
               "lifted %d, arm 0 lifted %d, taking turns %d\n",
               pre_found, lift > 0 ? 4 * n : 0, stagger[3], stagger[0], stagger[1], stagger[2]);
  // By the distance d of the two objects' centres in the table plane (bins of 0.04 m):
  // the end states (start or goal pairs, both arm assignments) tried, free with the
  // primary grasps, free with some pair of the oracle's grasps (primary or swivel).
  std::array<std::array<int, 3>, 10> by_distance{};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const core::Object& oi = p.objects[static_cast<std::size_t>(i)];
      const core::Object& oj = p.objects[static_cast<std::size_t>(j)];
      for (bool goal : {false, true}) {
        const std::vector<planners::State>& a = oracle.grasps(0, i, goal);
        const std::vector<planners::State>& b = oracle.grasps(1, j, goal);
        if (a.empty() || b.empty()) continue;
        const core::Pose& pi = goal ? oi.goal : oi.start;
        const core::Pose& pj = goal ? oj.goal : oj.start;
        const auto bin = static_cast<std::size_t>(std::min(9.0, std::hypot(pi.x - pj.x, pi.y - pj.y) / 0.04));
        const auto hi = scene::heldBox(oi.size), hj = scene::heldBox(oj.size);
        bool any = false;
        for (const auto& qa : a)
          for (const auto& qb : b) any = any || world.pairFree(qa, qb, hi, hj);
        by_distance[bin][0] += 1;
        by_distance[bin][1] += world.pairFree(a[0], b[0], hi, hj);
        by_distance[bin][2] += any;
      }
    }
  for (std::size_t b = 0; b < by_distance.size(); ++b)
    std::fprintf(stderr, "distance,%.2f,%d,%d,%d\n", 0.04 * static_cast<double>(b), by_distance[b][0],
                 by_distance[b][1], by_distance[b][2]);
  std::printf("%d,%d,%d,%d,%d,%d,%d\n", n, ordered_ok, ordered, pairs_ok, n * (n - 1) / 2, m, n - m);
  return 0;
}
