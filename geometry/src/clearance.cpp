#include "duet/geometry/clearance.h"

#include <algorithm>
#include <limits>

namespace duet::geometry {

double pointClearance(const std::vector<Polygon>& obstacles, const Point2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& obstacle : obstacles) {
    if (locatePoint(obstacle, p, 0.0) != PointLocation::kOutside) return 0.0;
    const std::size_t n = obstacle.size();
    for (std::size_t i = 0; i < n; ++i) best = std::min(best, pointSegmentDistance(p, obstacle[i], obstacle[(i + 1) % n]));
  }
  return best;
}

double segmentClearance(const std::vector<Polygon>& obstacles, const Point2& a, const Point2& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& obstacle : obstacles) {
    // A segment that crosses no edge is either wholly inside or wholly outside.
    if (locatePoint(obstacle, a, 0.0) != PointLocation::kOutside) return 0.0;
    const std::size_t n = obstacle.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = segmentSegmentDistance(a, b, obstacle[i], obstacle[(i + 1) % n]);
      if (d == 0.0) return 0.0;
      best = std::min(best, d);
    }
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
