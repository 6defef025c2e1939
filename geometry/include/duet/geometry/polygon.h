#pragma once
// Planar polygons for the disc-picker domain: obstacles on the table plane.
//
// Frame and units: the table plane, metres. A polygon is the closed region
// bounded by the closed polyline v_0 v_1 ... v_{n-1} v_0 (the closing edge is
// implicit: do not repeat v_0 at the end). Obstacles are *simple* polygons
// (no two non-adjacent edges meet, adjacent edges meet only at their common
// vertex), convex or not, with non-zero area. normalizedPolygon() checks this
// and returns the vertices in counter-clockwise order (positive signed area),
// the orientation every other function of this module expects.
//
// The signed area is the shoelace sum  A = 1/2 * sum_i cross(v_i, v_{i+1}).
// Simplicity is decided by CGAL's exact predicates (Polygon_2::is_simple,
// O(n log n) sweep), so it is exact for the given double coordinates.
#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "duet/base/error.h"

namespace duet::geometry {

using Point2 = Eigen::Vector2d;
/// Vertices of a simple polygon, closing edge implicit.
using Polygon = std::vector<Point2>;

/// A region with holes: `outer` counter-clockwise, every hole clockwise, so the
/// region always lies to the left of its boundary when walked in vertex order.
struct PolygonWithHoles {
  Polygon outer;
  std::vector<Polygon> holes;
};

/// Misuse or bad input of the geometry module (non-simple polygon, negative
/// radius, NaN coordinate, ...). The message names the object, field and value.
class GeometryError : public duet::InputError {
 public:
  using duet::InputError::InputError;
};

/// 2-D cross product a.x*b.y - a.y*b.x (twice the signed area of (0, a, b)).
inline double cross2(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Shoelace signed area; > 0 for counter-clockwise order. O(n).
double signedArea(const Polygon& polygon);

/// True iff the polygon has >= 3 vertices, finite coordinates and is simple
/// (exact CGAL predicate). Zero-area (degenerate) polygons are not simple.
bool isSimple(const Polygon& polygon);

/// Validates `polygon` (>= 3 vertices, finite, simple, non-zero area) and returns it
/// counter-clockwise. Throws GeometryError naming `what` (e.g. "obstacles[2]") and
/// the offending value. O(n log n).
Polygon normalizedPolygon(const Polygon& polygon, std::string_view what);

/// Where a point lies relative to a closed polygon.
enum class PointLocation { kOutside, kBoundary, kInside };

/// Crossing-number point location; points within `boundary_tolerance` (metres) of an
/// edge count as kBoundary. Works for either orientation. O(n).
PointLocation locatePoint(const Polygon& polygon, const Point2& p, double boundary_tolerance = 1e-12);

/// Euclidean distance from p to the segment [a, b]. O(1).
double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b);

/// True iff the closed segments [a, b] and [c, d] share a point (touching counts). O(1).
bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Euclidean distance between the closed segments [a, b] and [c, d] (0 if they meet). O(1).
double segmentSegmentDistance(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace duet::geometry
