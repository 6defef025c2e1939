#include "duet/planners/disc_pair_motion.h"
#include "duet/geometry/clearance.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace duet::planners;
namespace geo = duet::geometry;

namespace {
geo::Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}
}  // namespace

TEST_CASE("disc pair motion: shortest paths coordinated in time", "[planners]") {
  geo::DiscPathPlanner planner({box(-0.3, 0.3, 0.1, 0.5)});
  const TwoDiscCoordinator coordinator;
  const std::array<double, 2> radii{0.1, 0.1};
  const DiscPairMotion m = planDiscPairMotion(planner, {Point2(-1, 0), Point2(0, -1)},
                                              {Point2(1, 0), Point2(0, 1)}, radii, coordinator);
  REQUIRE(m.status == DiscPairStatus::kFound);
  const CoordinationResult& c = m.coordination;
  for (int a = 0; a < 2; ++a) {
    // The arc length (Eq. 4 cost basis) is the shortest path's.
    CHECK(c.lengths[a] == Approx(m.paths[a].length).margin(1e-12));
    // Every waypoint of the timed path is collision-free against the obstacles.
    std::vector<Point2> pts;
    for (const TimedPoint& w : c.paths[a]) pts.push_back(w.p);
    CHECK(geo::polylineClearance(planner.obstacles(), pts) >= radii[a] - 1e-9);
  }
  CHECK(m.paths[1].waypoints.size() >= 3);  // arm 1 bends around the box's right side
  CHECK(c.duration >= std::max(m.paths[0].length, m.paths[1].length) - 1e-9);
  CHECK(minSeparation(c.paths[0], c.paths[1]) >= radii[0] + radii[1]);
}

TEST_CASE("disc pair motion: failures are statuses", "[planners]") {
  geo::DiscPathPlanner planner({box(0.4, 0.4, 0.6, 0.6)});
  const TwoDiscCoordinator coordinator;
  const std::array<double, 2> radii{0.1, 0.1};
  // Goal of arm 0 inside the obstacle.
  const DiscPairMotion bad = planDiscPairMotion(planner, {Point2(0, 0), Point2(1, 1)},
                                                {Point2(0.5, 0.5), Point2(1, 0)}, radii, coordinator);
  CHECK(bad.status == DiscPairStatus::kNoPath);
  CHECK(bad.paths[0].status == geo::PathStatus::kGoalInCollision);
  // Arm 1 stays where arm 0 must pass.
  const DiscPairMotion blocked = planDiscPairMotion(planner, {Point2(-1, 0), Point2(0, 0.05)},
                                                    {Point2(1, 0), Point2(0, 0.05)}, radii, coordinator);
  CHECK(blocked.status == DiscPairStatus::kNoSchedule);
  CHECK(blocked.coordination.reason == NoScheduleReason::kBlocked);
}
