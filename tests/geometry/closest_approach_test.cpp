// Exact closest approach: cases whose answers are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "duet/geometry/closest_approach.h"

using namespace duet::geometry;

TEST_CASE("closest approach: parallel motion keeps a constant distance", "[geometry][closest-approach]") {
  const LinearMotion a{{0, 0}, {1, 0}, 0, 1};
  const LinearMotion b{{0, 0.3}, {1, 0.3}, 0, 1};
  const TimedApproach r = closestApproach(a, b);
  CHECK(r.distance == Approx(0.3).margin(1e-15));
  CHECK(r.time == 0.0);  // earliest time of the minimum
}

TEST_CASE("closest approach: head-on crossing meets at the midpoint time", "[geometry][closest-approach]") {
  // a goes (0,0) -> (2,0), b goes (2,0) -> (0,0) over [0, 2]: they meet at t = 1.
  const TimedApproach r = closestApproach({{0, 0}, {2, 0}, 0, 2}, {{2, 0}, {0, 0}, 0, 2});
  CHECK(r.distance == Approx(0.0).margin(1e-15));
  CHECK(r.time == Approx(1.0));
}

TEST_CASE("closest approach: crossing paths at different times", "[geometry][closest-approach]") {
  // a along x: (-1,0) -> (1,0); b along y: (0,-1) -> (0,1), both over [0, 2] at speed 1:
  // d(t) = (t-1, -(t-1)) + ... relative position (-1 + t, 1 - t)... both at origin at t = 1.
  const TimedApproach same = closestApproach({{-1, 0}, {1, 0}, 0, 2}, {{0, -1}, {0, 1}, 0, 2});
  CHECK(same.distance == Approx(0.0).margin(1e-15));
  CHECK(same.time == Approx(1.0));
  // b starts 0.5 s later: relative position (t-1, 1.5-t) for t in [0.5, 2], minimum at
  // t = 1.25 with distance sqrt(0.25^2 + 0.25^2).
  const TimedApproach late = closestApproach({{-1, 0}, {1, 0}, 0, 2}, {{0, -1}, {0, 0.5}, 0.5, 2});
  CHECK(late.time == Approx(1.25));
  CHECK(late.distance == Approx(std::sqrt(0.125)));
}

TEST_CASE("closest approach: touching discs reach exactly the sum of radii", "[geometry][closest-approach]") {
  // b passes above a at height 0.5 (sum of radii 0.25 + 0.25); closest at x = 0, t = 1.
  const TimedApproach r = closestApproach({{0, 0}, {0, 0}, 0, 2}, {{-1, 0.5}, {1, 0.5}, 0, 2});
  CHECK(r.distance == Approx(0.5));
  CHECK(r.time == Approx(1.0));
  CHECK_FALSE(r.distance < 0.25 + 0.25 - 1e-12);
}

TEST_CASE("closest approach: one arm waiting is the point-segment distance", "[geometry][closest-approach]") {
  const Vec2 p(0.3, 0.4);
  const LinearMotion wait{p, p, 0, 3};
  const LinearMotion move{{1, 0}, {1, 2}, 0, 3};
  const TimedApproach r = closestApproach(wait, move);
  CHECK(r.distance == Approx(0.7));
  CHECK(r.time == Approx(0.6));  // y = 0.4 reached at 0.4 / (2/3) s
  CHECK(pointSegmentDistance(p, {1, 0}, {1, 2}) == Approx(0.7));
  // The minimum may also be at the end of the interval (clamping).
  const TimedApproach end = closestApproach({{5, 0}, {5, 0}, 0, 1}, {{0, 0}, {1, 0}, 0, 1});
  CHECK(end.distance == Approx(4.0));
  CHECK(end.time == Approx(1.0));
}

TEST_CASE("closest approach: only the common time interval counts", "[geometry][closest-approach]") {
  // b's motion [1, 2] overlaps a's [0, 1.5] on [1, 1.5].
  const TimedApproach r = closestApproach({{0, 0}, {3, 0}, 0, 1.5}, {{2, 1}, {2, 1}, 1, 2});
  // a at t in [1, 1.5] is at x in [2, 3]: distance min 1 at t = 1.
  CHECK(r.distance == Approx(1.0));
  CHECK(r.time == Approx(1.0));
  CHECK_THROWS_AS(closestApproach({{0, 0}, {1, 0}, 0, 1}, {{0, 0}, {1, 0}, 2, 3}), duet::geometry::GeometryError);
  CHECK_THROWS_AS(closestApproach({{0, 0}, {1, 0}, 1, 0}, {{0, 0}, {1, 0}, 0, 1}), duet::geometry::GeometryError);
}

TEST_CASE("segment distances and polygons", "[geometry][closest-approach]") {
  CHECK(segmentDistance({0, 0}, {2, 2}, {0, 2}, {2, 0}).distance == 0.0);                 // crossing
  CHECK(segmentDistance({0, 0}, {1, 0}, {0, 1}, {1, 1}).distance == Approx(1.0));         // parallel
  CHECK(segmentDistance({0, 0}, {1, 0}, {2, 0}, {3, 0}).distance == Approx(1.0));         // collinear apart
  CHECK(segmentDistance({0, 0}, {2, 0}, {1, 0}, {3, 0}).distance == 0.0);                 // collinear overlap
  CHECK(segmentDistance({0, 0}, {1, 0}, {1, 0}, {1, 1}).distance == 0.0);                 // touching endpoints
  const SegmentApproach t = segmentDistance({0, 0}, {4, 0}, {3, 1}, {3, 5});
  CHECK(t.distance == Approx(1.0));
  CHECK(t.u == Approx(0.75));

  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK(pointInPolygon({0.5, 0.5}, square));
  CHECK(pointInPolygon({1, 0.5}, square));  // boundary counts
  CHECK_FALSE(pointInPolygon({1.5, 0.5}, square));
  // A segment passing through the square with both endpoints outside: distance 0.
  CHECK(segmentPolygonDistance({-1, 0.5}, {2, 0.5}, square).distance == 0.0);
  // A segment passing 0.25 above the square: distance 0.25 at its middle.
  const SegmentApproach above = segmentPolygonDistance({-1, 1.25}, {2, 1.25}, square);
  CHECK(above.distance == Approx(0.25));
  // Inside entirely.
  CHECK(segmentPolygonDistance({0.2, 0.2}, {0.8, 0.8}, square).distance == 0.0);
  // Non-convex polygon (an L): the notch point (1.5, 1.5) is outside, at distance 0.5.
  const std::vector<Vec2> ell{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  CHECK_FALSE(pointInPolygon({1.5, 1.5}, ell));
  CHECK(segmentPolygonDistance({1.5, 1.5}, {1.5, 1.5}, ell).distance == Approx(0.5));
}

TEST_CASE("closest approach agrees with a dense brute-force reference", "[geometry][closest-approach]") {
  // Deterministic pseudo-random motions (a small LCG, no library RNG). The exact minimum
  // can never exceed a sampled distance, and the sampled minimum exceeds it by at most
  // the relative speed times half the sampling step.
  std::uint64_t state = 12345;
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int trial = 0; trial < 200; ++trial) {
    const LinearMotion a{{next(), next()}, {next(), next()}, next(), 1.0 + next()};
    const LinearMotion b{{next(), next()}, {next(), next()}, next(), 1.0 + next()};
    const TimedApproach r = closestApproach(a, b);
    const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
    const int steps = 4000;
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= steps; ++k) {
      const double t = lo + (hi - lo) * k / steps;
      sampled = std::min(sampled, (a.at(t) - b.at(t)).norm());
    }
    const double speed = ((a.to - a.from) / (a.t1 - a.t0) - (b.to - b.from) / (b.t1 - b.t0)).norm();
    REQUIRE(r.distance <= sampled + 1e-12);
    REQUIRE(sampled - r.distance <= speed * (hi - lo) / steps + 1e-12);
    REQUIRE(r.time >= lo);
    REQUIRE(r.time <= hi);
    REQUIRE((a.at(r.time) - b.at(r.time)).norm() == Approx(r.distance).margin(1e-12));
  }
}

TEST_CASE("segment-polygon distance agrees with a brute-force reference", "[geometry][closest-approach]") {
  std::uint64_t state = 777;
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const std::vector<Vec2> ell{{0.3, 0.3}, {0.7, 0.3}, {0.7, 0.45}, {0.45, 0.45}, {0.45, 0.7}, {0.3, 0.7}};
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p0(next(), next()), p1(next(), next());
    const SegmentApproach r = segmentPolygonDistance(p0, p1, ell);
    double sampled = std::numeric_limits<double>::infinity();
    const int steps = 2000;
    for (int k = 0; k <= steps; ++k) {
      const Vec2 p = p0 + (p1 - p0) * (static_cast<double>(k) / steps);
      double d = pointInPolygon(p, ell) ? 0.0 : std::numeric_limits<double>::infinity();
      for (std::size_t i = 0, j = ell.size() - 1; i < ell.size(); j = i++) d = std::min(d, pointSegmentDistance(p, ell[j], ell[i]));
      sampled = std::min(sampled, d);
    }
    REQUIRE(r.distance <= sampled + 1e-12);
    REQUIRE(sampled - r.distance <= (p1 - p0).norm() / steps + 1e-12);
  }
}
