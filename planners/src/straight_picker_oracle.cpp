#include "duet/planners/straight_picker_oracle.h"

#include <algorithm>
#include <vector>

#include "duet/geometry/closest_approach.h"
#include "duet/scene/obstacles.h"

namespace duet::planners {
namespace {

using geometry::Vec2;

Vec2 at(const core::Waypoint& w) { return Vec2(w.q[0], w.q[1]); }

// The straight timed path of one arm as a linear motion over [0, end] (waiting at its
// last point after it arrives).
geometry::LinearMotion piece(const std::vector<core::Waypoint>& path, double t0, double t1) {
  const Vec2 a = at(path.front());
  if (path.size() == 1 || path.back().t <= 0.0) return {a, a, t0, t1};
  const Vec2 b = at(path.back());
  const double T = path.back().t;
  const auto pos = [&](double t) -> Vec2 { return t >= T ? b : Vec2(a + (b - a) * (t / T)); };
  return {pos(t0), pos(t1), t0, t1};
}

}  // namespace

StraightPickerOracle::StraightPickerOracle(const core::Problem& problem)
    : core::StraightLineOracle(problem) {}

core::MotionResult StraightPickerOracle::checked(core::MotionResult straight,
                                                 const core::OperationPaths& paths) const {
  const core::Problem& p = problem();
  const double reach = p.arms[0].radius + p.arms[1].radius;
  if (reach > 0.0) {
    const double ends[2] = {paths[0].back().t, paths[1].back().t};
    std::vector<double> cuts{0.0, std::min(ends[0], ends[1]), std::max(ends[0], ends[1])};
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (k > 0 && cuts[k + 1] <= cuts[k]) continue;
      const geometry::TimedApproach a = geometry::closestApproach(piece(paths[0], cuts[k], cuts[k + 1]),
                                                                  piece(paths[1], cuts[k], cuts[k + 1]));
      if (a.distance < reach) return {core::MotionStatus::kFailed, {0.0, 0.0}};
    }
  }
  for (const core::Obstacle& obstacle : p.obstacles) {
    const std::vector<Vec2> polygon = scene::obstaclePolygon(obstacle);
    for (int arm = 0; arm < core::kNumArms; ++arm) {
      const auto& path = paths[static_cast<std::size_t>(arm)];
      const geometry::SegmentApproach a =
          geometry::segmentPolygonDistance(at(path.front()), at(path.back()), polygon);
      if (a.distance < p.arms[static_cast<std::size_t>(arm)].radius || (a.distance == 0.0)) {
        return {core::MotionStatus::kFailed, {0.0, 0.0}};
      }
    }
  }
  return straight;
}

core::MotionResult StraightPickerOracle::computeTransfer(const core::Transfer& t) {
  return checked(core::StraightLineOracle::computeTransfer(t), computeTransferPaths(t));
}

core::MotionResult StraightPickerOracle::computeTransit(const core::Transfer& from,
                                                        const core::Transfer& to) {
  return checked(core::StraightLineOracle::computeTransit(from, to), computeTransitPaths(from, to));
}

}  // namespace duet::planners
