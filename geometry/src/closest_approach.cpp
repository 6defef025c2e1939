#include "duet/geometry/closest_approach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "duet/geometry/polygon.h"

namespace duet::geometry {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

void validate(const LinearMotion& m, const char* which) {
  if (!finite(m.from) || !finite(m.to) || !std::isfinite(m.t0) || !std::isfinite(m.t1) || m.t1 < m.t0) {
    throw GeometryError(std::string("closestApproach: motion ") + which +
                                " needs finite values and t0 <= t1 (t0 = " + std::to_string(m.t0) +
                                ", t1 = " + std::to_string(m.t1) + ")");
  }
}

Vec2 velocity(const LinearMotion& m) { return m.t1 > m.t0 ? Vec2((m.to - m.from) / (m.t1 - m.t0)) : Vec2::Zero(); }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Sign of the orientation of (a, b, c): +1 left turn, -1 right turn, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = cross(b - a, c - a);
  return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

bool onSegment(const Vec2& p, const Vec2& s0, const Vec2& s1) {
  return std::min(s0.x(), s1.x()) <= p.x() && p.x() <= std::max(s0.x(), s1.x()) &&
         std::min(s0.y(), s1.y()) <= p.y() && p.y() <= std::max(s0.y(), s1.y());
}

// Parameter of the closest point of segment [s0, s1] to p, in [0, 1].
double closestParam(const Vec2& p, const Vec2& s0, const Vec2& s1) {
  const Vec2 d = s1 - s0;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((p - s0).dot(d) / len2, 0.0, 1.0);
}

}  // namespace

Vec2 LinearMotion::at(double t) const {
  if (t1 <= t0) return from;
  const double s = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  return from + s * (to - from);
}

TimedApproach closestApproach(const LinearMotion& a, const LinearMotion& b) {
  validate(a, "a");
  validate(b, "b");
  const double lo = std::max(a.t0, b.t0);
  const double hi = std::min(a.t1, b.t1);
  if (lo > hi) {
    throw GeometryError("closestApproach: the time intervals [" + std::to_string(a.t0) + ", " +
                                std::to_string(a.t1) + "] and [" + std::to_string(b.t0) + ", " +
                                std::to_string(b.t1) + "] do not overlap");
  }
  const Vec2 d0 = a.at(lo) - b.at(lo);
  const Vec2 w = velocity(a) - velocity(b);
  const double ww = w.squaredNorm();
  double s = 0.0;  // time offset from lo
  if (ww > 0.0) s = std::clamp(-d0.dot(w) / ww, 0.0, hi - lo);
  return {(d0 + s * w).norm(), lo + s};
}

SegmentApproach segmentDistance(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const int o1 = orientation(p0, p1, q0);
  const int o2 = orientation(p0, p1, q1);
  const int o3 = orientation(q0, q1, p0);
  const int o4 = orientation(q0, q1, p1);
  if (o1 * o2 < 0 && o3 * o4 < 0) {  // proper crossing
    const Vec2 r = p1 - p0;
    const Vec2 s = q1 - q0;
    const double u = std::clamp(cross(q0 - p0, s) / cross(r, s), 0.0, 1.0);
    return {0.0, u};
  }
  // Touching or collinear overlaps are found by the endpoint tests (distance 0).
  SegmentApproach best{pointSegmentDistance(p0, q0, q1), 0.0};
  const double d1 = pointSegmentDistance(p1, q0, q1);
  if (d1 < best.distance) best = {d1, 1.0};
  for (const Vec2* q : {&q0, &q1}) {
    const double u = closestParam(*q, p0, p1);
    const double d = (*q - (p0 + u * (p1 - p0))).norm();
    if (d < best.distance) best = {d, u};
  }
  if (o1 == 0 && onSegment(q0, p0, p1)) best = {0.0, closestParam(q0, p0, p1)};
  return best;
}

bool pointInPolygon(const Vec2& p, const std::vector<Vec2>& polygon) {
  return !polygon.empty() && locatePoint(polygon, p, 0.0) != PointLocation::kOutside;
}

SegmentApproach segmentPolygonDistance(const Vec2& p0, const Vec2& p1, const std::vector<Vec2>& polygon) {
  if (polygon.empty()) throw GeometryError("segmentPolygonDistance: empty polygon");
  if (pointInPolygon(p0, polygon)) return {0.0, 0.0};
  if (pointInPolygon(p1, polygon)) return {0.0, 1.0};
  SegmentApproach best{std::numeric_limits<double>::infinity(), 0.0};
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const SegmentApproach s = segmentDistance(p0, p1, polygon[j], polygon[i]);
    if (s.distance < best.distance) best = s;
  }
  return best;
}

}  // namespace duet::geometry
