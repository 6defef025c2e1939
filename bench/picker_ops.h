// The picker operations of the planner benchmarks (bench/drrt_bench.cpp,
// bench/picker_planner_bench.cpp): corridor swaps, generated instances and the first
// feasible transfer of each, and the exact checks of `duet check` on one operation.
// Header-only, shared by the two programs so that both measure the same operations.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "duet/core/picker_generator.h"
#include "duet/core/random.h"
#include "duet/geometry/clearance.h"
#include "duet/planners/two_disc_coordination.h"
#include "duet/scene/obstacles.h"

namespace duet::bench_ops {

inline core::Pose at(double x, double y) { return core::Pose::onTable(x, y); }

inline core::Obstacle rect(double x0, double y0, double x1, double y1) {
  return core::Obstacle{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

inline core::Problem corridor(std::uint64_t seed) {
  core::Xoshiro256 rng(seed);
  const double r = 0.02;
  const double c = rng.uniform(0.35, 0.65);
  const double x0 = rng.uniform(0.25, 0.35), x1 = rng.uniform(0.65, 0.75);
  const double w = r + rng.uniform(0.004, 0.012);  // half width: one disc only
  const double pw = r + rng.uniform(0.01, 0.02);   // pocket half width
  const double depth = 2.0 * r + rng.uniform(0.03, 0.06);
  const double xp = rng.uniform(x0 + pw + 0.05, x1 - pw - 0.05);
  const bool up = rng.uniform01() < 0.5;
  core::Problem p;
  p.arms = {core::Arm{}, core::Arm{}};
  p.arms[0].name = "a0";
  p.arms[0].home = at(-0.1, 0.5);
  p.arms[0].radius = r;
  p.arms[1].name = "a1";
  p.arms[1].home = at(1.1, 0.5);
  p.arms[1].radius = r;
  p.objects = {core::Object::picker("o0", at(x0 - 0.1, c), at(x1 + 0.1, c), 0.01),
               core::Object::picker("o1", at(x1 + 0.05, c), at(x0 - 0.05, c), 0.01)};
  const double lo = c - w, hi = c + w, top = c + 0.3, bottom = c - 0.3;
  if (up) {
    p.obstacles = {rect(x0, bottom, x1, lo), rect(x0, hi, xp - pw, top), rect(xp + pw, hi, x1, top),
                   rect(xp - pw, hi + depth, xp + pw, top)};
  } else {
    p.obstacles = {rect(x0, hi, x1, top), rect(x0, bottom, xp - pw, lo), rect(xp + pw, bottom, x1, lo),
                   rect(xp - pw, bottom, xp + pw, lo - depth)};
  }
  return p;
}

inline core::Problem randomInstance(int i) {
  core::PickerGeneratorOptions gen;
  gen.objects = 6;
  gen.obstacles = 1 + i % 4;
  gen.arm_radius = i % 2 == 0 ? 0.02 : 0.04;
  gen.seed = 100 + static_cast<std::uint64_t>(i);
  return core::generatePicker(gen);
}

inline double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline planners::TimedPath timed(const std::vector<core::Waypoint>& w) {
  planners::TimedPath out;
  for (const core::Waypoint& p : w) out.push_back({p.t, planners::Point2(p.q[0], p.q[1])});
  return out;
}

// The exact checks of `duet check` on one operation.
inline bool exactValid(const core::Problem& p, const core::OperationPaths& paths) {
  if (planners::minSeparation(timed(paths[0]), timed(paths[1])) < p.arms[0].radius + p.arms[1].radius - 1e-9)
    return false;
  const auto obstacles = scene::obstaclePolygons(p);
  for (std::size_t k = 0; k < 2; ++k) {
    std::vector<geometry::Point2> poly;
    for (const core::Waypoint& w : paths[k]) poly.emplace_back(w.q[0], w.q[1]);
    if (geometry::polylineClearance(obstacles, poly) < p.arms[k].radius - 1e-9) return false;
  }
  return true;
}

// The first transfer (i, j) whose start and goal configurations are collision-free
// (discs apart, each clear of the obstacles), so that a motion can exist.
inline core::Transfer feasibleTransfer(const core::Problem& p) {
  const auto obstacles = scene::obstaclePolygons(p);
  const double d = p.arms[0].radius + p.arms[1].radius;
  const auto clear = [&](const core::Pose& q, int k) {
    return geometry::pointClearance(obstacles, {q.x, q.y}) >= p.arms[static_cast<std::size_t>(k)].radius;
  };
  const int n = static_cast<int>(p.objects.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const core::Object& a = p.objects[static_cast<std::size_t>(i)];
      const core::Object& b = p.objects[static_cast<std::size_t>(j)];
      if (i == j || core::distance(a.start.planar(), b.start.planar()) < d ||
          core::distance(a.goal.planar(), b.goal.planar()) < d)
        continue;
      if (clear(a.start, 0) && clear(a.goal, 0) && clear(b.start, 1) && clear(b.goal, 1))
        return core::Transfer{{i, j}};
    }
  }
  return core::Transfer{{0, 1}};
}

}  // namespace duet::bench_ops
