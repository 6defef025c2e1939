#pragma once
// Reach regions: the set of table points an arm can pick from or place at.
// A region is an axis-aligned rectangle [min.x, max.x] x [min.y, max.y] or a
// simple polygon (polygon.h); both are closed (boundary points are reachable,
// within `boundary_tolerance` metres). contains() is O(1) for a rectangle and
// O(n) (crossing number) for a polygon.
#include "duet/geometry/polygon.h"

namespace duet::geometry {

class ReachRegion {
 public:
  enum class Kind { kRectangle, kPolygon };

  /// Throws GeometryError unless min <= max componentwise and all values are finite.
  static ReachRegion rectangle(const Point2& min, const Point2& max);
  /// Throws GeometryError unless the polygon is simple (see normalizedPolygon).
  static ReachRegion polygon(const Polygon& polygon);

  Kind kind() const { return kind_; }
  /// The polygon (for a rectangle: its four corners, counter-clockwise).
  const Polygon& boundary() const { return boundary_; }
  bool contains(const Point2& p, double boundary_tolerance = 1e-12) const;

 private:
  ReachRegion(Kind kind, Polygon boundary) : kind_(kind), boundary_(std::move(boundary)) {}
  Kind kind_;
  Polygon boundary_;
};

}  // namespace duet::geometry
