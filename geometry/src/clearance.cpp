#include "duet/geometry/clearance.h"

#include "duet/geometry/closest_approach.h"

#include <algorithm>
#include <limits>

namespace duet::geometry {

// Both reduce to the exact segment-polygon distance of closest_approach.h (a point
// is a degenerate segment), so `duet check` and the planners agree on clearance.
double pointClearance(const std::vector<Polygon>& obstacles, const Point2& p) {
  return segmentClearance(obstacles, p, p);
}

double segmentClearance(const std::vector<Polygon>& obstacles, const Point2& a, const Point2& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& obstacle : obstacles) {
    best = std::min(best, segmentPolygonDistance(a, b, obstacle).distance);
    if (best == 0.0) break;
  }
  return best;
}

double polylineClearance(const std::vector<Polygon>& obstacles, const std::vector<Point2>& polyline) {
  if (polyline.empty()) throw GeometryError("geometry: polylineClearance: polyline is empty");
  if (polyline.size() == 1) return pointClearance(obstacles, polyline.front());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    best = std::min(best, segmentClearance(obstacles, polyline[i], polyline[i + 1]));
  }
  return best;
}

}  // namespace duet::geometry
