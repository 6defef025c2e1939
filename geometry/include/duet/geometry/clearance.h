#pragma once
// Clearance: the Euclidean distance from a point or a segment to the nearest
// obstacle, the obstacles being closed simple polygons (see polygon.h).
//
//   clearance(p)      = min_i  dist(p, O_i),            dist = 0 if p in O_i
//   clearance([a, b]) = min_{q in [a, b]} clearance(q)
//
// A disc of radius r centred at p is collision-free iff clearance(p) >= r; a disc
// translating along [a, b] stays collision-free iff clearance([a, b]) >= r.
// Computed in doubles from the original obstacle edges (no approximation):
// the segment case is 0 if the segment meets an edge or lies inside an obstacle,
// otherwise the minimum over edges of the segment-segment distance (attained at an
// endpoint of one of the two segments). Complexity O(E), E = total edges.
#include "duet/geometry/polygon.h"

#include <vector>

namespace duet::geometry {

/// Distance from p to the nearest obstacle; 0 if p lies inside or on an obstacle.
/// +infinity when there are no obstacles.
double pointClearance(const std::vector<Polygon>& obstacles, const Point2& p);

/// Minimum clearance over the closed segment [a, b]; 0 if it meets an obstacle.
/// +infinity when there are no obstacles.
double segmentClearance(const std::vector<Polygon>& obstacles, const Point2& a, const Point2& b);

/// Minimum clearance over a polyline (its segments; a single point is allowed).
double polylineClearance(const std::vector<Polygon>& obstacles, const std::vector<Point2>& polyline);

}  // namespace duet::geometry
