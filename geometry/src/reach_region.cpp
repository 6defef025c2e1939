#include "duet/geometry/reach_region.h"

#include <cmath>
#include <sstream>

namespace duet::geometry {

ReachRegion ReachRegion::rectangle(const Point2& min, const Point2& max) {
  if (!min.allFinite() || !max.allFinite() || min.x() > max.x() || min.y() > max.y()) {
    std::ostringstream os;
    os << "geometry: ReachRegion::rectangle: need finite min <= max, got min = (" << min.x() << ", "
       << min.y() << "), max = (" << max.x() << ", " << max.y() << ")";
    throw GeometryError(os.str());
  }
  return ReachRegion(Kind::kRectangle, Polygon{min, Point2(max.x(), min.y()), max, Point2(min.x(), max.y())});
}

ReachRegion ReachRegion::polygon(const Polygon& polygon) {
  return ReachRegion(Kind::kPolygon, normalizedPolygon(polygon, "reach region"));
}

bool ReachRegion::contains(const Point2& p, double boundary_tolerance) const {
  if (kind_ == Kind::kRectangle) {
    const Point2& lo = boundary_[0];
    const Point2& hi = boundary_[2];
    return p.x() >= lo.x() - boundary_tolerance && p.x() <= hi.x() + boundary_tolerance &&
           p.y() >= lo.y() - boundary_tolerance && p.y() <= hi.y() + boundary_tolerance;
  }
  return locatePoint(boundary_, p, boundary_tolerance) != PointLocation::kOutside;
}

}  // namespace duet::geometry
