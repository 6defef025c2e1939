// duet — exact closest approach of linearly moving points (disc centres) and of a
// moving point and a polygon. Plain double-precision vector algebra, no sampling.
//
// Discs. Two discs of radii r_a, r_b collide during a time interval iff the minimum
// over that interval of the distance between their centres is below r_a + r_b. With
// both centres moving linearly, a(t) = a0 + v_a (t - t0) and b(t) = b0 + v_b (t - t0)
// on the common interval [t0, t1], the relative position d(t) = d0 + w (t - t0),
// d0 = a0 - b0, w = v_a - v_b, has |d(t)|^2 = |d0|^2 + 2 (d0.w)(t - t0) + |w|^2 (t - t0)^2,
// a convex quadratic; its minimiser is t* = t0 - (d0.w)/|w|^2 clamped to [t0, t1]
// (t0 when w = 0, the parallel case of constant distance). O(1).
//
// Disc and polygon. A disc of radius r whose centre moves along the segment p0 -> p1
// overlaps a closed polygon P (interior and boundary) at some time iff
// dist(segment, P) < r. dist(segment, P) is 0 when an endpoint lies in P or the
// segment meets an edge; otherwise the segment lies outside P and the distance is the
// minimum over the edges of the segment-segment distance, which for disjoint segments
// is attained at an endpoint of one of them (minimum of four point-segment
// distances). O(number of vertices).
//
// Polygons are simple (non-self-intersecting), given as vertex lists in either
// orientation without repeating the first vertex.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "duet/geometry/polygon.h"

namespace duet::geometry {

using Vec2 = Point2;  ///< Eigen::Vector2d (polygon.h)

/// A point moving linearly from `from` at time t0 to `to` at time t1 (t0 <= t1,
/// seconds). When t0 == t1 the motion is the single instant t0 at `from`.
struct LinearMotion {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double t0 = 0.0;
  double t1 = 0.0;
  /// Position at time t, clamped to [t0, t1].
  Vec2 at(double t) const;
};

/// The least distance and the (earliest) time at which it is attained.
struct TimedApproach {
  double distance = 0.0;
  double time = 0.0;
};

/// Closest approach of two linearly moving points over their common time interval
/// [max(a.t0, b.t0), min(a.t1, b.t1)]. Throws GeometryError when the
/// intervals do not overlap or a motion has t1 < t0 or a non-finite value.
TimedApproach closestApproach(const LinearMotion& a, const LinearMotion& b);

// pointSegmentDistance(p, a, b) comes from polygon.h.

/// Distance between the closed segments [p0, p1] and [q0, q1] (0 when they meet),
/// and the parameter u in [0, 1] along [p0, p1] of a closest point.
struct SegmentApproach {
  double distance = 0.0;
  double u = 0.0;
};
SegmentApproach segmentDistance(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1);

/// True when p lies in the closed polygon (interior or boundary, exact: no tolerance).
bool pointInPolygon(const Vec2& p, const std::vector<Vec2>& polygon);

/// Distance from the segment [p0, p1] to the closed polygon (0 when they meet), and
/// the parameter u in [0, 1] along the segment of a closest point. For a moving
/// point (LinearMotion m), u maps to the time m.t0 + u (m.t1 - m.t0).
SegmentApproach segmentPolygonDistance(const Vec2& p0, const Vec2& p1, const std::vector<Vec2>& polygon);

}  // namespace duet::geometry
