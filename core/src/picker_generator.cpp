#include "duet/core/picker_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "duet/core/errors.h"
#include "duet/core/random.h"

namespace duet::core {
namespace {

double roundMicro(double v) { return std::round(v * 1e6) / 1e6; }

bool discsOverlap(Point2 a, double ra, Point2 b, double rb) { return footprintsOverlap(a, ra, b, rb); }

// Squared distance from p to the segment [a, b].
double segmentDistance2(Point2 p, Point2 a, Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  double u = len2 > 0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  const double dx = p.x - (a.x + u * ex), dy = p.y - (a.y + u * ey);
  return dx * dx + dy * dy;
}

// Squared distance from p to the closed polygon (0 inside; crossing-number test).
double polygonDistance2(Point2 p, const std::vector<Point2>& poly) {
  bool inside = false;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2 a = poly[j], b = poly[i];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    best = std::min(best, segmentDistance2(p, a, b));
  }
  return inside ? 0.0 : best;
}

// The unit direction at fraction u in [0, 1) of the full turn, monotone in u: quadrant
// q = floor(4u), within it angle 2 atan(f) for f = 4u - q, by the rational
// parametrisation (1 - f^2, 2 f) / (1 + f^2) (no libm call; see the header).
Point2 direction(double u) {
  const double v = 4.0 * u;
  const int q = std::min(3, static_cast<int>(std::floor(v)));
  const double f = v - q;
  const double c = (1.0 - f * f) / (1.0 + f * f), s = 2.0 * f / (1.0 + f * f);
  switch (q) {
    case 0:
      return {c, s};
    case 1:
      return {-s, c};
    case 2:
      return {-c, -s};
    default:
      return {s, -c};
  }
}

// One obstacle in local coordinates, every vertex within distance 1 of the origin,
// counter-clockwise (see the header for the families).
std::vector<Point2> localShape(Xoshiro256& rng) {
  const int family = std::min(4, static_cast<int>(rng.uniform(0.0, 5.0)));
  std::vector<Point2> v;
  // Square [0, 1]^2 mapped onto [-s, s]^2 with s = 0.7071 < 1/sqrt(2).
  auto square = [](double x, double y) { return Point2{0.7071 * (2.0 * x - 1.0), 0.7071 * (2.0 * y - 1.0)}; };
  switch (family) {
    case 0: {  // rectangle
      const double a = rng.uniform(0.35, 0.95);
      const double b = std::sqrt(1.0 - a * a);
      v = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
      break;
    }
    case 1: {  // convex polygon on an ellipse
      const int k = 3 + std::min(5, static_cast<int>(rng.uniform(0.0, 6.0)));
      const double e = rng.uniform(0.5, 1.0);
      for (int i = 0; i < k; ++i) {
        const Point2 d = direction((i + rng.uniform(0.15, 0.85)) / k);
        v.push_back({d.x, e * d.y});
      }
      break;
    }
    case 2: {  // L shape
      const double t = rng.uniform(0.3, 0.55);
      v = {square(0, 0), square(1, 0), square(1, t), square(t, t), square(t, 1), square(0, 1)};
      break;
    }
    case 3: {  // U shape: a pocket open at the top
      const double t = rng.uniform(0.25, 0.4);
      v = {square(0, 0),     square(1, 0), square(1, 1), square(1 - t, 1),
           square(1 - t, t), square(t, t), square(t, 1), square(0, 1)};
      break;
    }
    default: {  // star: alternating outer and inner vertices
      const int spikes = 4 + std::min(2, static_cast<int>(rng.uniform(0.0, 3.0)));
      const double phase = rng.uniform(0.0, 1.0);
      for (int i = 0; i < 2 * spikes; ++i) {
        const double radius = i % 2 == 0 ? rng.uniform(0.75, 1.0) : rng.uniform(0.3, 0.6);
        const Point2 d = direction((i + phase) / (2 * spikes));  // in [0, 1): increasing angles
        v.push_back({radius * d.x, radius * d.y});
      }
      break;
    }
  }
  return v;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw ModelError("generatePicker: " + what);
}

}  // namespace

Problem generatePicker(const PickerGeneratorOptions& o) {
  require(o.objects >= 0, "objects must be >= 0, got " + std::to_string(o.objects));
  require(o.obstacles >= 0, "obstacles must be >= 0, got " + std::to_string(o.obstacles));
  require(std::isfinite(o.table_width) && o.table_width > 0, "table width must be positive");
  require(std::isfinite(o.table_height) && o.table_height > 0, "table height must be positive");
  require(std::isfinite(o.arm_radius) && o.arm_radius >= 0, "arm radius must be >= 0");
  require(std::isfinite(o.object_radius) && o.object_radius >= 0, "object radius must be >= 0");
  require(2 * o.object_radius < std::min(o.table_width, o.table_height),
          "object radius too large for the table");
  require(std::isfinite(o.per_unit) && o.per_unit >= 0, "per_unit must be >= 0");
  require(std::isfinite(o.pick_drop) && o.pick_drop >= 0, "pick_drop must be >= 0");
  require(o.max_attempts > 0, "max_attempts must be positive");

  const double w = o.table_width, h = o.table_height;
  Problem p;
  p.domain = Domain::kPicker;
  p.table = {{0.0, 0.0}, {w, h}};
  p.cost = {o.per_unit, o.pick_drop};
  Arm left =
      Arm::picker("left", Pose{roundMicro(-0.1 * w), roundMicro(0.5 * h), 0.0, std::nullopt}, o.arm_radius);
  Arm right =
      Arm::picker("right", Pose{roundMicro(1.1 * w), roundMicro(0.5 * h), 0.0, std::nullopt}, o.arm_radius);
  if (o.split_reach) {
    left.reach.box = Box2{{0.0, 0.0}, {roundMicro(0.65 * w), h}};
    right.reach.box = Box2{{roundMicro(0.35 * w), 0.0}, {w, h}};
  }
  p.arms = {left, right};

  Xoshiro256 rng(o.seed);
  struct Placed {
    Point2 centre;
    double radius;
  };
  std::vector<Placed> discs;
  const double size_lo = 0.04 * std::min(w, h), size_hi = 0.1 * std::min(w, h);
  const double slack = 2e-6;  // rounding of the vertices moves them by at most 0.71e-6
  for (int k = 0; k < o.obstacles; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
      const std::vector<Point2> shape = localShape(rng);
      const double size = rng.uniform(size_lo, size_hi);
      const Point2 rot = direction(rng.uniform01());
      const Point2 c{rng.uniform(size + slack, w - size - slack),
                     rng.uniform(size + slack, h - size - slack)};
      placed = std::none_of(discs.begin(), discs.end(), [&](const Placed& d) {
        return discsOverlap(c, size + slack, d.centre, d.radius + slack);
      });
      if (!placed) continue;
      Obstacle ob;
      for (const Point2& q : shape) {
        ob.polygon.push_back({roundMicro(c.x + size * (rot.x * q.x - rot.y * q.y)),
                              roundMicro(c.y + size * (rot.y * q.x + rot.x * q.y))});
      }
      discs.push_back({c, size});
      p.obstacles.push_back(std::move(ob));
    }
    require(placed, "could not place obstacle " + std::to_string(k) + " after " +
                        std::to_string(o.max_attempts) + " attempts (table too crowded)");
  }

  const double r = o.object_radius;
  const double clearance = std::max(o.arm_radius, o.object_radius);
  auto poseOk = [&](Point2 q) {
    if (!p.table.containsDisc(q, r)) return false;
    for (const Obstacle& b : p.obstacles) {
      if (polygonDistance2(q, b.polygon) < clearance * clearance) return false;
    }
    for (const Object& other : p.objects) {
      if (discsOverlap(q, r, other.start.planar(), other.radius) ||
          discsOverlap(q, r, other.goal.planar(), other.radius)) {
        return false;
      }
    }
    return !o.pose_reachable || o.pose_reachable(p, q);
  };
  auto sample = [&]() {
    return Point2{roundMicro(rng.uniform(r, w - r)), roundMicro(rng.uniform(r, h - r))};
  };
  for (int i = 0; i < o.objects; ++i) {
    Object obj;
    obj.name = "o" + std::to_string(i);
    obj.radius = r;
    bool placed = false;
    for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
      const Point2 s = sample();
      if (!poseOk(s)) continue;
      for (int attempt_goal = 0; attempt_goal < o.max_attempts && !placed; ++attempt_goal) {
        const Point2 g = sample();
        if (!poseOk(g)) continue;
        const bool reachable = std::any_of(p.arms.begin(), p.arms.end(), [&](const Arm& a) {
          return a.reach.contains(s) && a.reach.contains(g);
        });
        if (!reachable) break;  // resample the start as well: this start may admit few goals
        obj.start = Pose{s.x, s.y, 0.0, std::nullopt};
        obj.goal = Pose{g.x, g.y, 0.0, std::nullopt};
        placed = true;
      }
    }
    require(placed, "could not place object " + std::to_string(i) + " after " +
                        std::to_string(o.max_attempts) + " attempts (table too crowded)");
    p.objects.push_back(std::move(obj));
  }
  return p;
}

}  // namespace duet::core
