#include "duet/geometry/free_space.h"
#include "duet/geometry/clearance.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace duet::geometry;

namespace {

Polygon box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

double pathLength(const std::vector<Point2>& p) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) length += (p[i + 1] - p[i]).norm();
  return length;
}

// Exact shortest length for a disc of radius r from (-x0, 0) to (x0, 0) around the
// square [-a, a]^2 (over the top): tangent to the corner circle at (-a, a), arc to
// the top side, along it, and symmetric. Requires x0 > a + r.
double aroundSquareLength(double a, double x0, double r) {
  const Point2 s(-x0, 0.0);
  const Point2 c(-a, a);
  const double dist = (s - c).norm();
  const double tangent = std::sqrt(dist * dist - r * r);
  const double phi = std::atan2(s.y() - c.y(), s.x() - c.x());
  const double contact = phi - std::acos(r / dist) + 2.0 * std::numbers::pi;  // upper-left contact angle
  const double arc = contact - std::numbers::pi / 2.0;
  return 2.0 * (tangent + r * arc) + 2.0 * a;
}

void checkValidPath(const FreeSpace& space, const DiscPath& path, const Point2& s, const Point2& g) {
  REQUIRE(path.status == PathStatus::kFound);
  REQUIRE(path.waypoints.size() >= 1);
  CHECK(path.waypoints.front() == s);
  CHECK(path.waypoints.back() == g);
  CHECK(path.length == Approx(pathLength(path.waypoints)).epsilon(1e-12));
  CHECK(path.length >= (g - s).norm() - 1e-12);
  CHECK(polylineClearance(space.obstacles(), path.waypoints) >= space.radius() - 1e-9);
}

}  // namespace

TEST_CASE("hand-computed length of the around-square formula", "[geometry]") {
  // s = (-1, 0), corner (-0.5, 0.5), r = 0.1: tangent 0.7, arc 0.1 * atan(4/3), top 1.0.
  CHECK(aroundSquareLength(0.5, 1.0, 0.1) ==
        Approx(2.0 * (0.7 + 0.1 * std::atan(4.0 / 3.0)) + 1.0).epsilon(1e-12));
}

TEST_CASE("no obstacles: the shortest path is the straight segment", "[geometry]") {
  const FreeSpace space({}, 0.05);
  CHECK(space.grownRegions().empty());
  const DiscPath path = space.shortestPath({0, 0}, {3, 4});
  checkValidPath(space, path, {0, 0}, {3, 4});
  CHECK(path.waypoints.size() == 2);
  CHECK(path.length == Approx(5.0));
  const DiscPath same = space.shortestPath({1, 1}, {1, 1});
  REQUIRE(same.status == PathStatus::kFound);
  CHECK(same.waypoints.size() == 1);
  CHECK(same.length == 0.0);
}

TEST_CASE("around a square: length between the exact optima for r and R", "[geometry]") {
  const double r = 0.1;
  for (int k : {8, 16, 32, 64}) {
    const FreeSpace space({box(-0.5, -0.5, 0.5, 0.5)}, r, FreeSpaceOptions{.circle_sides = k});
    const DiscPath path = space.shortestPath({-1, 0}, {1, 0});
    checkValidPath(space, path, {-1, 0}, {1, 0});
    const double lower = aroundSquareLength(0.5, 1.0, r);
    const double upper = aroundSquareLength(0.5, 1.0, space.circumradius());
    INFO("k = " << k << " length " << path.length << " in [" << lower << ", " << upper << "]");
    CHECK(path.length >= lower - 1e-9);
    CHECK(path.length <= upper + 1e-9);
  }
  // k = 64 is within 1e-3 of the exact optimum 2.585...
  const FreeSpace fine({box(-0.5, -0.5, 0.5, 0.5)}, r, FreeSpaceOptions{.circle_sides = 64});
  CHECK(fine.shortestPath({-1, 0}, {1, 0}).length == Approx(aroundSquareLength(0.5, 1.0, r)).margin(1e-3));
}

TEST_CASE("grown square: the approximation lies between the exact grown sets for r and R", "[geometry]") {
  const double r = 0.1;
  const FreeSpace space({box(0, 0, 1, 1)}, r, FreeSpaceOptions{.circle_sides = 16});
  REQUIRE(space.grownRegions().size() == 1);
  CHECK(space.grownRegions()[0].holes.empty());
  const double area = signedArea(space.grownRegions()[0].outer);
  const double big_r = space.circumradius();
  CHECK(area > 1.0 + 4.0 * r + std::numbers::pi * r * r);
  CHECK(area < 1.0 + 4.0 * big_r + std::numbers::pi * big_r * big_r);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Point2 p(u(rng), u(rng));
    const double c = pointClearance(space.obstacles(), p);
    if (c < r) CHECK(space.insideApproximation(p));
    if (c > big_r + 1e-12) CHECK_FALSE(space.insideApproximation(p));
  }
}

TEST_CASE("start or goal exactly on the grown boundary", "[geometry]") {
  const double r = 0.1;
  const FreeSpace space({box(-0.5, -0.5, 0.5, 0.5)}, r, FreeSpaceOptions{.circle_sides = 64});
  // Clearance exactly r: up the left side, over the top (two quarter arcs), down.
  const Point2 s(-0.6, 0.0);
  const Point2 g(0.6, 0.0);
  const double exact = 2.0 * 0.5 + 2.0 * (std::numbers::pi / 2.0) * r + 1.0;
  const DiscPath path = space.shortestPath(s, g);
  checkValidPath(space, path, s, g);
  CHECK(path.length >= exact - 1e-9);
  CHECK(path.length <= exact + 1e-3);
  // Start on the boundary at a corner arc (diagonal, clearance exactly r).
  const Point2 corner = Point2(0.5, 0.5) + r * Point2(1.0, 1.0).normalized();
  const DiscPath from_corner = space.shortestPath(corner, {1.5, 0.5});
  checkValidPath(space, from_corner, corner, {1.5, 0.5});
}

TEST_CASE("start or goal inside an obstacle or too close: collision status", "[geometry]") {
  const FreeSpace space({box(0, 0, 1, 1)}, 0.1);
  CHECK(space.shortestPath({0.5, 0.5}, {2, 2}).status == PathStatus::kStartInCollision);
  CHECK(space.shortestPath({2, 2}, {1.05, 0.5}).status == PathStatus::kGoalInCollision);
  CHECK(space.shortestPath({-0.05, 0.5}, {2, 2}).status == PathStatus::kStartInCollision);
  CHECK_THROWS_AS(space.shortestPath({std::nan(""), 0}, {2, 2}), GeometryError);
  CHECK_THROWS_AS(FreeSpace({box(0, 0, 1, 1)}, -0.1), GeometryError);
  CHECK_THROWS_AS(FreeSpace({box(0, 0, 1, 1)}, 0.1, FreeSpaceOptions{.circle_sides = 2}), GeometryError);
}

namespace {
// A room [-1, 1]^2 with walls 0.1 thick and an opening of width w in the right wall at y = 0.
std::vector<Polygon> room(double w) {
  return {box(-1.1, -1.1, -1.0, 1.1), box(-1.1, 1.0, 1.1, 1.1), box(-1.1, -1.1, 1.1, -1.0),
          box(1.0, w / 2.0, 1.1, 1.1), box(1.0, -1.1, 1.1, -w / 2.0)};
}
}  // namespace

TEST_CASE("a gap narrower than 2r is refused", "[geometry]") {
  const double r = 0.1;
  const FreeSpace space(room(0.15), r);
  // The grown walls unite into one ring: one region with one hole (the room).
  REQUIRE(space.grownRegions().size() == 1);
  CHECK(space.grownRegions()[0].holes.size() == 1);
  CHECK(space.shortestPath({0, 0}, {2, 0}).status == PathStatus::kNoPath);
  CHECK(space.shortestPath({2, 0}, {0, 0.5}).status == PathStatus::kNoPath);
  // Inside the room everything is reachable.
  const DiscPath inside = space.shortestPath({-0.5, -0.5}, {0.5, 0.5});
  checkValidPath(space, inside, {-0.5, -0.5}, {0.5, 0.5});
}

TEST_CASE("a gap wider than 2r is taken", "[geometry]") {
  const double r = 0.1;
  const FreeSpace space(room(0.3), r);
  REQUIRE(space.grownRegions().size() == 1);
  CHECK(space.grownRegions()[0].holes.empty());
  // Straight through the opening.
  const DiscPath straight = space.shortestPath({0, 0}, {2, 0});
  checkValidPath(space, straight, {0, 0}, {2, 0});
  CHECK(straight.length == Approx(2.0));
  // With bends: from a corner of the room out and up; going around is impossible.
  const Point2 s(-0.5, 0.8);
  const Point2 g(2.0, 1.5);
  const DiscPath bent = space.shortestPath(s, g);
  checkValidPath(space, bent, s, g);
  CHECK(bent.waypoints.size() >= 3);
  // Lower bound: via the opening's centre line x = 1.05 with |y| <= 0.05 reachable only.
  CHECK(bent.length >= (Point2(1.05, 0.05) - s).norm() + (g - Point2(1.05, 0.05)).norm() - 0.06);
  CHECK(bent.length <= 4.0);
}

TEST_CASE("non-convex obstacle: leave a U-shaped pocket through its mouth", "[geometry]") {
  // U open upwards: pocket [0.3, 0.7] x [0.3, 1.0].
  const Polygon u = {{0, 0}, {1, 0}, {1, 1}, {0.7, 1}, {0.7, 0.3}, {0.3, 0.3}, {0.3, 1}, {0, 1}};
  const double r = 0.1;
  const FreeSpace space({u}, r);
  const Point2 s(0.5, 0.45);
  const Point2 g(0.5, -0.5);
  const DiscPath path = space.shortestPath(s, g);
  checkValidPath(space, path, s, g);
  // Up out of the pocket to y >= 1, over a side wall and down: at least 0.55 + 1.5.
  CHECK(path.length >= 0.55 + 1.5);
  double top = -1.0;
  for (const Point2& p : path.waypoints) top = std::max(top, p.y());
  CHECK(top >= 1.0);
}

TEST_CASE("random scenes: every path is free and no shorter than the straight line", "[geometry]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0;
  for (int scene = 0; scene < 10; ++scene) {
    std::vector<Polygon> obstacles;
    for (int i = 0; i < 4; ++i) {
      const double x = u(rng) * 0.8, y = u(rng) * 0.8, w = 0.05 + 0.15 * u(rng), h = 0.05 + 0.15 * u(rng);
      obstacles.push_back(box(x, y, x + w, y + h));
    }
    obstacles.push_back({{0.1, 0.9}, {0.3, 0.95}, {0.2, 1.0}});
    DiscPathPlanner planner(obstacles);
    for (double r : {0.02, 0.04}) {
      const FreeSpace& space = planner.freeSpace(r);
      CHECK(&space == &planner.freeSpace(r));  // cached
      for (int q = 0; q < 20; ++q) {
        const Point2 s(u(rng) * 1.2 - 0.1, u(rng) * 1.2 - 0.1);
        const Point2 g(u(rng) * 1.2 - 0.1, u(rng) * 1.2 - 0.1);
        const DiscPath path = planner.shortestPath(r, s, g);
        if (!space.isFree(s)) {
          CHECK(path.status == PathStatus::kStartInCollision);
        } else if (!space.isFree(g)) {
          CHECK(path.status == PathStatus::kGoalInCollision);
        } else if (path.status == PathStatus::kFound) {
          ++found;
          checkValidPath(space, path, s, g);
          // Symmetric query gives the same length (up to rounding).
          CHECK(space.shortestPath(g, s).length == Approx(path.length).epsilon(1e-9));
        }
      }
    }
  }
  CHECK(found > 100);
}

TEST_CASE("inside an enclosed pocket: paths bend around an inner obstacle", "[geometry]") {
  const double r = 0.1;
  std::vector<Polygon> obstacles = room(0.15);
  obstacles.push_back(box(-0.2, -0.6, 0.2, 0.6));  // pillar in the middle of the room
  const FreeSpace space(obstacles, r);
  REQUIRE(space.grownRegions().size() == 2);
  const Point2 s(-0.6, 0.0);
  const Point2 g(0.6, 0.0);
  const DiscPath path = space.shortestPath(s, g);
  checkValidPath(space, path, s, g);
  // Exact optimum around the pillar (half-width 0.2, half-height 0.6): tangents to the
  // corner circles, two arcs, the top side. Between the optima for r and R.
  auto around = [&](double rr) {
    const Point2 c(-0.2, 0.6);
    const double dist = (s - c).norm();
    const double tangent = std::sqrt(dist * dist - rr * rr);
    const double phi = std::atan2(s.y() - c.y(), s.x() - c.x());
    const double arc = phi - std::acos(rr / dist) + 2.0 * std::numbers::pi - std::numbers::pi / 2.0;
    return 2.0 * (tangent + rr * arc) + 0.4;
  };
  CHECK(path.length >= around(r) - 1e-9);
  CHECK(path.length <= around(space.circumradius()) + 1e-9);
  CHECK(space.shortestPath(s, {2.0, 0.0}).status == PathStatus::kNoPath);
}

TEST_CASE("radius zero: paths go around obstacles, never through or along them", "[geometry]") {
  const FreeSpace space({box(-0.5, -0.5, 0.5, 0.5)}, 0.0);
  const DiscPath path = space.shortestPath({-1, 0}, {1, 0});
  REQUIRE(path.status == PathStatus::kFound);
  CHECK(polylineClearance(space.obstacles(), path.waypoints) > 0.0);
  // Exact optimum for r = 0: (-1, 0) -> (-0.5, 0.5) -> (0.5, 0.5) -> (1, 0).
  CHECK(path.length == Approx(2.0 * std::sqrt(0.5) + 1.0).margin(1e-6));
  CHECK(path.length > 2.0 * std::sqrt(0.5) + 1.0);
  CHECK(space.shortestPath({-0.5, 0.0}, {1, 0}).status == PathStatus::kStartInCollision);  // on the boundary
}

TEST_CASE("keep-out discs: the path goes round them, between the exact optima", "[geometry]") {
  // Round a disc of radius R about the origin from (-1, 0) to (1, 0): two tangents and an arc.
  const auto around = [](double R) {
    return 2.0 * std::sqrt(1.0 - R * R) + R * (std::numbers::pi - 2.0 * std::acos(R));
  };
  const double R = 0.2;
  const FreeSpace open({}, 0.0);
  const DiscPath p = open.shortestPathAvoiding({-1, 0}, {1, 0}, {{0, 0}}, R);
  checkValidPath(open, p, {-1, 0}, {1, 0});
  for (std::size_t i = 0; i + 1 < p.waypoints.size(); ++i)
    CHECK(pointSegmentDistance({0, 0}, p.waypoints[i], p.waypoints[i + 1]) >= R);
  CHECK(p.length >= around(R) - 1e-9);
  CHECK(p.length <= around(R / std::cos(std::numbers::pi / 16)) + 1e-9);
  // Without keep-out discs (or when they are out of the way) it is the plain shortest path.
  CHECK(open.shortestPathAvoiding({-1, 0}, {1, 0}, {{0, 5}}, R).waypoints.size() == 2);
  // A start or goal inside a keep-out disc: no path.
  CHECK(open.shortestPathAvoiding({-1, 0}, {1, 0}, {{0.9, 0}}, R).status == PathStatus::kNoPath);

  // With an obstacle: a square below the line and a keep-out disc on it; every segment
  // keeps the disc's clearance from the square and R from the centre.
  const double r = 0.05;
  const FreeSpace space({box(-0.3, -0.6, 0.3, -0.1)}, r);
  const DiscPath q = space.shortestPathAvoiding({-1, 0}, {1, 0}, {{0, 0.05}}, R);
  checkValidPath(space, q, {-1, 0}, {1, 0});
  for (std::size_t i = 0; i + 1 < q.waypoints.size(); ++i)
    CHECK(pointSegmentDistance({0, 0.05}, q.waypoints[i], q.waypoints[i + 1]) >= R);
  CHECK(q.length > space.shortestPath({-1, 0}, {1, 0}).length);
}
