// The picker generator's polygonal obstacles and its reachability hook
// (core/picker_generator.h, scene/picker_reachability.h), against independent
// certificates: simplicity by CGAL's exact predicate, pairwise disjointness by exact
// segment tests and point location, clearance of every pose by the exact clearance of
// geometry/clearance.h, and reachability by an explicit path from the home whose
// clearance is measured on the original obstacles. And every generated instance passes
// the complete reader: core's parser and the geometric validation.
#include <catch2/catch.hpp>

#include <string>

#include "duet/core/io.h"
#include "duet/core/picker_generator.h"
#include "duet/geometry/clearance.h"
#include "duet/geometry/free_space.h"
#include "duet/scene/obstacles.h"
#include "duet/scene/picker_reachability.h"
#include "duet/scene/problem_validation.h"

using namespace duet;
using geometry::Point2;

namespace {

bool polygonsMeet(const geometry::Polygon& a, const geometry::Polygon& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (geometry::segmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return geometry::locatePoint(a, b[0]) != geometry::PointLocation::kOutside ||
         geometry::locatePoint(b, a[0]) != geometry::PointLocation::kOutside;
}

bool isConvex(const geometry::Polygon& p) {
  const geometry::Polygon ccw = geometry::normalizedPolygon(p, "p");
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Point2& a = ccw[i];
    const Point2& b = ccw[(i + 1) % ccw.size()];
    const Point2& c = ccw[(i + 2) % ccw.size()];
    if (geometry::cross2(b - a, c - b) < 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("generator: polygonal obstacles are simple, disjoint, inside the table, convex and not",
          "[scene][generator]") {
  int convex = 0, non_convex = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    core::PickerGeneratorOptions o;
    o.seed = seed;
    o.objects = 10;
    o.obstacles = 4;
    o.table_width = seed % 2 == 0 ? 1.0 : 1.5;
    const core::Problem p = core::generatePicker(o);
    const std::vector<geometry::Polygon> polys = scene::obstaclePolygons(p);
    REQUIRE(polys.size() == 4);
    for (std::size_t i = 0; i < polys.size(); ++i) {
      REQUIRE(geometry::isSimple(polys[i]));
      (isConvex(polys[i]) ? convex : non_convex) += 1;
      for (const Point2& v : polys[i]) {
        CHECK(v.x() >= 0.0);
        CHECK(v.y() >= 0.0);
        CHECK(v.x() <= o.table_width);
        CHECK(v.y() <= o.table_height);
      }
      for (std::size_t j = 0; j < i; ++j) CHECK_FALSE(polygonsMeet(polys[i], polys[j]));
    }
    const double clearance = std::max(o.arm_radius, o.object_radius);
    for (const core::Object& ob : p.objects) {
      for (const core::Pose& q : {ob.start, ob.goal})
        CHECK(geometry::pointClearance(polys, Point2(q.x, q.y)) >= clearance);
    }
  }
  CHECK(convex > 20);      // rectangles and convex polygons, about 2/5 of 120
  CHECK(non_convex > 20);  // L, U and star shapes, about 3/5
}

TEST_CASE("generator with the reachability hook: every pose has a free path from each arm's home",
          "[scene][generator]") {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    core::PickerGeneratorOptions o;
    o.seed = seed;
    o.objects = 12;
    o.obstacles = 4;
    o.arm_radius = seed % 2 == 0 ? 0.04 : 0.02;
    o.split_reach = seed % 3 == 0;
    o.pose_reachable = scene::pickerReachabilityHook();
    const core::Problem p = core::generatePicker(o);
    REQUIRE_NOTHROW(scene::validateProblemGeometry(core::parseProblem(core::formatProblem(p), "gen"), "gen"));
    const std::vector<geometry::Polygon> polys = scene::obstaclePolygons(p);
    geometry::DiscPathPlanner planner(polys);
    for (const core::Object& ob : p.objects) {
      for (const core::Pose& q : {ob.start, ob.goal}) {
        for (const core::Arm& arm : p.arms) {
          if (!arm.reach.contains(q.planar())) continue;
          const geometry::DiscPath path =
              planner.shortestPath(arm.radius, Point2(arm.home.x, arm.home.y), Point2(q.x, q.y));
          REQUIRE(path.status == geometry::PathStatus::kFound);
          CHECK(geometry::polylineClearance(polys, path.waypoints) >= arm.radius - 1e-9);
          CHECK(path.waypoints.back() == Point2(q.x, q.y));
        }
      }
    }
  }
}

TEST_CASE("reachability: a pose in a closed pocket is refused, one outside is accepted",
          "[scene][generator]") {
  core::Problem p;
  p.domain = core::Domain::kPicker;
  p.table = {{0, 0}, {1, 1}};
  p.arms = {core::Arm::picker("left", core::Pose{-0.1, 0.5, 0, std::nullopt}, 0.02),
            core::Arm::picker("right", core::Pose{1.1, 0.5, 0, std::nullopt}, 0.02)};
  // A square ring [0.3, 0.7]^2 around the free hole [0.4, 0.6]^2, opened by a slit 0.03 wide
  // at the top: narrower than 2r = 0.04, so the hole is free but cut off.
  p.obstacles = {core::Obstacle{{{0.3, 0.3},
                                 {0.7, 0.3},
                                 {0.7, 0.7},
                                 {0.515, 0.7},
                                 {0.515, 0.6},
                                 {0.6, 0.6},
                                 {0.6, 0.4},
                                 {0.4, 0.4},
                                 {0.4, 0.6},
                                 {0.485, 0.6},
                                 {0.485, 0.7},
                                 {0.3, 0.7}}}};
  scene::PickerReachability reach(p);
  CHECK_FALSE(reach.reachable({0.45, 0.5}));  // in the hole: clearance 0.05 >= r, but enclosed
  CHECK(reach.reachable({0.2, 0.5}));
  CHECK(reach.reachable({0.5, 0.8}));
  CHECK_FALSE(reach.reachable({0.5, 0.5}));
  CHECK_FALSE(reach.reachable({0.35, 0.5}));   // inside the obstacle
  p.arms[0].radius = p.arms[1].radius = 0.01;  // the slit (0.03) now admits the disc
  scene::PickerReachability thin(p);
  CHECK(thin.reachable({0.45, 0.5}));
}

TEST_CASE("generator: instances pass the reader (monotone, reachable, clear of obstacles)",
          "[scene][generator]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    core::PickerGeneratorOptions o;
    o.seed = seed;
    o.objects = static_cast<int>(seed % 25);
    o.obstacles = static_cast<int>(seed % 4);
    o.split_reach = seed % 3 == 0;
    o.object_radius = 0.005 * static_cast<double>(seed % 5);
    o.table_width = seed % 2 == 0 ? 1.0 : 1.5;
    const core::Problem p = core::generatePicker(o);
    REQUIRE(p.numObjects() == o.objects);
    REQUIRE(static_cast<int>(p.obstacles.size()) == o.obstacles);
    const std::string text = core::formatProblem(p);
    core::Problem back;
    REQUIRE_NOTHROW(back = core::parseProblem(text, "seed " + std::to_string(seed)));
    REQUIRE_NOTHROW(scene::validateProblemGeometry(back, "seed " + std::to_string(seed)));
    CHECK(core::formatProblem(back) == text);  // writer and reader round-trip exactly
  }
}
