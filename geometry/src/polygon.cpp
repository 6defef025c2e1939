#include "duet/geometry/polygon.h"

#include "detail/cgal_ops.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace duet::geometry {

double signedArea(const Polygon& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) twice += cross2(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

bool isSimple(const Polygon& polygon) {
  if (polygon.size() < 3) return false;
  for (const Point2& v : polygon) {
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return false;
  }
  if (signedArea(polygon) == 0.0) return false;
  return detail::cgalIsSimple(polygon);
}

Polygon normalizedPolygon(const Polygon& polygon, std::string_view what) {
  auto fail = [&](const std::string& why) {
    std::ostringstream os;
    os << "geometry: " << what << ": " << why;
    throw GeometryError(os.str());
  };
  if (polygon.size() < 3) fail("a polygon needs at least 3 vertices, got " + std::to_string(polygon.size()));
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (!std::isfinite(polygon[i].x()) || !std::isfinite(polygon[i].y())) {
      std::ostringstream os;
      os << "vertex " << i << " is not finite (" << polygon[i].x() << ", " << polygon[i].y() << ")";
      fail(os.str());
    }
  }
  const double area = signedArea(polygon);
  if (area == 0.0) fail("polygon has zero area");
  if (!detail::cgalIsSimple(polygon))
    fail("polygon is not simple (edges cross or touch, or vertices repeat)");
  Polygon out = polygon;
  if (area < 0.0) std::reverse(out.begin(), out.end());
  return out;
}

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

namespace {
// Sign of the orientation of (a, b, c) in doubles: > 0 left turn.
double orient(const Point2& a, const Point2& b, const Point2& c) { return cross2(b - a, c - a); }

bool onSegment(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = orient(c, d, a);
  const double d2 = orient(c, d, b);
  const double d3 = orient(a, b, c);
  const double d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  if (d1 == 0 && onSegment(c, d, a)) return true;
  if (d2 == 0 && onSegment(c, d, b)) return true;
  if (d3 == 0 && onSegment(a, b, c)) return true;
  if (d4 == 0 && onSegment(a, b, d)) return true;
  return false;
}

double segmentSegmentDistance(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                   pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
}

PointLocation locatePoint(const Polygon& polygon, const Point2& p, double boundary_tolerance) {
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[j];
    const Point2& b = polygon[i];
    if (pointSegmentDistance(p, a, b) <= boundary_tolerance) return PointLocation::kBoundary;
    // Half-open rule on y so that vertices are counted once.
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_at = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_at) inside = !inside;
    }
  }
  return inside ? PointLocation::kInside : PointLocation::kOutside;
}

}  // namespace duet::geometry
