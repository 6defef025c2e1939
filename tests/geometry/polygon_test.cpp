#include "duet/geometry/polygon.h"
#include "duet/geometry/clearance.h"
#include "duet/geometry/reach_region.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace duet::geometry;

namespace {
Polygon box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
}  // namespace

TEST_CASE("signed area and orientation normalisation", "[geometry]") {
  Polygon ccw = box(0, 0, 2, 1);
  CHECK(signedArea(ccw) == Approx(2.0));
  Polygon cw(ccw.rbegin(), ccw.rend());
  CHECK(signedArea(cw) == Approx(-2.0));
  const Polygon n = normalizedPolygon(cw, "obstacles[0]");
  CHECK(signedArea(n) == Approx(2.0));
  // Non-convex (L-shape) is fine.
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  CHECK(isSimple(l));
  CHECK(signedArea(normalizedPolygon(l, "L")) == Approx(3.0));
}

TEST_CASE("invalid polygons throw GeometryError naming the object", "[geometry]") {
  const Polygon bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  CHECK_FALSE(isSimple(bowtie));
  CHECK_THROWS_AS(normalizedPolygon(bowtie, "obstacles[3]"), GeometryError);
  try {
    normalizedPolygon(bowtie, "obstacles[3]");
  } catch (const GeometryError& e) {
    CHECK(std::string(e.what()).find("obstacles[3]") != std::string::npos);
  }
  CHECK_THROWS_AS(normalizedPolygon({{0, 0}, {1, 0}}, "p"), GeometryError);
  CHECK_THROWS_AS(normalizedPolygon({{0, 0}, {1, 0}, {2, 0}}, "collinear"), GeometryError);
  CHECK_THROWS_AS(normalizedPolygon({{0, 0}, {1, 0}, {std::nan(""), 1}}, "nan"), GeometryError);
  // Repeated vertex.
  CHECK_FALSE(isSimple({{0, 0}, {1, 0}, {1, 0}, {1, 1}}));
}

TEST_CASE("point location in a non-convex polygon", "[geometry]") {
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  CHECK(locatePoint(l, {0.5, 0.5}) == PointLocation::kInside);
  CHECK(locatePoint(l, {1.5, 1.5}) == PointLocation::kOutside);
  CHECK(locatePoint(l, {1.0, 1.5}) == PointLocation::kBoundary);
  CHECK(locatePoint(l, {2.0, 0.0}) == PointLocation::kBoundary);
  CHECK(locatePoint(l, {-0.1, 1.0}) == PointLocation::kOutside);
}

TEST_CASE("point and segment clearance, hand-computed", "[geometry]") {
  const std::vector<Polygon> obstacles = {box(0, 0, 1, 1)};
  CHECK(pointClearance(obstacles, {1.5, 0.5}) == Approx(0.5));
  CHECK(pointClearance(obstacles, {2.0, 2.0}) == Approx(std::sqrt(2.0)));
  CHECK(pointClearance(obstacles, {0.5, 0.5}) == 0.0);
  CHECK(pointClearance(obstacles, {1.0, 0.5}) == 0.0);
  CHECK(pointClearance({}, {0, 0}) == std::numeric_limits<double>::infinity());
  // Horizontal segment passing 0.25 above the top side.
  CHECK(segmentClearance(obstacles, {-1, 1.25}, {2, 1.25}) == Approx(0.25));
  // Segment crossing the square.
  CHECK(segmentClearance(obstacles, {-1, 0.5}, {2, 0.5}) == 0.0);
  // Segment wholly inside.
  CHECK(segmentClearance(obstacles, {0.2, 0.2}, {0.8, 0.8}) == 0.0);
  // Diagonal segment passing the corner (1,1) at distance sqrt(2)/2 * 0.5.
  CHECK(segmentClearance(obstacles, {1.5, 1.0}, {1.0, 1.5}) == Approx(0.5 / std::sqrt(2.0)));
}

TEST_CASE("segment clearance matches dense sampling of point clearance", "[geometry]") {
  const std::vector<Polygon> obstacles = {
      box(0, 0, 1, 1), {{2, 0}, {3, 0}, {2.5, 1.5}}, {{0, 2}, {2, 2}, {2, 3}, {1, 2.5}, {0, 3}}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Point2 a(u(rng), u(rng));
    const Point2 b(u(rng), u(rng));
    const double exact = segmentClearance(obstacles, a, b);
    double sampled = std::numeric_limits<double>::infinity();
    const int n = 4000;
    for (int i = 0; i <= n; ++i)
      sampled = std::min(sampled, pointClearance(obstacles, a + (b - a) * (double(i) / n)));
    // The true minimum is below every sample and within one sample spacing of the best one.
    CHECK(exact <= sampled + 1e-12);
    CHECK(exact >= sampled - (b - a).norm() / n - 1e-12);
  }
}

TEST_CASE("reach regions", "[geometry]") {
  const ReachRegion rect = ReachRegion::rectangle({0, 0}, {0.6, 1});
  CHECK(rect.contains({0.3, 0.5}));
  CHECK(rect.contains({0.6, 1.0}));
  CHECK_FALSE(rect.contains({0.61, 0.5}));
  CHECK_THROWS_AS(ReachRegion::rectangle({1, 0}, {0, 1}), GeometryError);
  const ReachRegion tri = ReachRegion::polygon({{0, 0}, {0, 1}, {1, 0}});  // clockwise input
  CHECK(tri.kind() == ReachRegion::Kind::kPolygon);
  CHECK(signedArea(tri.boundary()) > 0.0);
  CHECK(tri.contains({0.2, 0.2}));
  CHECK(tri.contains({0.5, 0.5}));
  CHECK_FALSE(tri.contains({0.6, 0.6}));
}
