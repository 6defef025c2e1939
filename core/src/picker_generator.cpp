#include "duet/core/picker_generator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "duet/core/errors.h"
#include "duet/core/random.h"

namespace duet::core {
namespace {

double roundMicro(double v) { return std::round(v * 1e6) / 1e6; }

// Squared distance from p to the closed box (0 inside).
double boxDistance2(Point2 p, const Box2& b) {
  const double dx = std::max({b.min.x - p.x, 0.0, p.x - b.max.x});
  const double dy = std::max({b.min.y - p.y, 0.0, p.y - b.max.y});
  return dx * dx + dy * dy;
}

bool discsOverlap(Point2 a, double ra, Point2 b, double rb) {
  const double dx = a.x - b.x, dy = a.y - b.y, rr = ra + rb;
  return dx * dx + dy * dy < rr * rr;
}

bool boxesOverlap(const Box2& a, const Box2& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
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
  require(2 * o.object_radius < std::min(o.table_width, o.table_height), "object radius too large for the table");
  require(std::isfinite(o.per_unit) && o.per_unit >= 0, "per_unit must be >= 0");
  require(std::isfinite(o.pick_drop) && o.pick_drop >= 0, "pick_drop must be >= 0");
  require(o.max_attempts > 0, "max_attempts must be positive");

  const double w = o.table_width, h = o.table_height;
  Problem p;
  p.domain = Domain::kPicker;
  p.table = {{0.0, 0.0}, {w, h}};
  p.cost = {o.per_unit, o.pick_drop};
  Arm left{"left", Pose{roundMicro(-0.1 * w), roundMicro(0.5 * h), 0.0, std::nullopt}, o.arm_radius, {}};
  Arm right{"right", Pose{roundMicro(1.1 * w), roundMicro(0.5 * h), 0.0, std::nullopt}, o.arm_radius, {}};
  if (o.split_reach) {
    left.reach.box = Box2{{0.0, 0.0}, {roundMicro(0.65 * w), h}};
    right.reach.box = Box2{{roundMicro(0.35 * w), 0.0}, {w, h}};
  }
  p.arms = {left, right};

  Xoshiro256 rng(o.seed);
  std::vector<Box2> boxes;
  const double side_lo = 0.05 * std::min(w, h), side_hi = 0.15 * std::min(w, h);
  for (int k = 0; k < o.obstacles; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
      const double bw = roundMicro(rng.uniform(side_lo, side_hi));
      const double bh = roundMicro(rng.uniform(side_lo, side_hi));
      const double x = roundMicro(rng.uniform(0.0, w - bw));
      const double y = roundMicro(rng.uniform(0.0, h - bh));
      const Box2 b{{x, y}, {roundMicro(x + bw), roundMicro(y + bh)}};
      if (b.max.x > w || b.max.y > h) continue;
      placed = std::none_of(boxes.begin(), boxes.end(), [&](const Box2& c) { return boxesOverlap(b, c); });
      if (placed) boxes.push_back(b);
    }
    require(placed, "could not place obstacle " + std::to_string(k) + " after " + std::to_string(o.max_attempts) +
                        " attempts (table too crowded)");
  }
  for (const Box2& b : boxes) {
    p.obstacles.push_back(Obstacle{{b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}}});
  }

  const double r = o.object_radius;
  const double clearance = std::max(o.arm_radius, o.object_radius);
  auto poseOk = [&](Point2 q) {
    if (!p.table.containsDisc(q, r)) return false;
    for (const Box2& b : boxes) {
      if (boxDistance2(q, b) < clearance * clearance) return false;
    }
    for (const Object& other : p.objects) {
      if (discsOverlap(q, r, other.start.planar(), other.radius) || discsOverlap(q, r, other.goal.planar(), other.radius)) {
        return false;
      }
    }
    return true;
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
    require(placed, "could not place object " + std::to_string(i) + " after " + std::to_string(o.max_attempts) +
                        " attempts (table too crowded)");
    p.objects.push_back(std::move(obj));
  }
  return p;
}

}  // namespace duet::core
