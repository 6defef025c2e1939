#include "duet/core/kuka_generator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "duet/core/errors.h"
#include "duet/core/random.h"

namespace duet::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

double roundMicro(double v) { return std::round(v * 1e6) / 1e6; }

void require(bool ok, const std::string& what) {
  if (!ok) throw ModelError("generateKuka: " + what);
}

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Box2 kukaPlacementRectangle(double base_distance, double reach_inner, double reach_outer) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw ModelError("kukaPlacementRectangle: " + what);
  };
  need(finitePositive(base_distance), "base distance must be positive");
  need(std::isfinite(reach_inner) && reach_inner >= 0.0, "inner reach radius must be >= 0");
  need(std::isfinite(reach_outer) && reach_outer > reach_inner,
       "outer reach radius must exceed the inner one");
  const double h = 0.5 * base_distance;
  need(reach_outer > h && reach_inner < h,
       "the reach annuli do not overlap between the bases (need inner < d/2 < outer)");
  // Centred rectangle [-a, a] x [-b, b]: its corners (-a, +-b) are the points farthest
  // from the base (h, 0), (h + a)^2 + b^2 <= R^2, and (a, 0) the nearest, h - a >= r.
  // Area 4 a b with b = sqrt(R^2 - (a + h)^2) is largest where d/da [a^2 (R^2 - (a + h)^2)]
  // vanishes: 2 a^2 + 3 h a + h^2 - R^2 = 0; the inner circle caps a at h - r.
  const double big_r = reach_outer;
  const double a_star = (-3.0 * h + std::sqrt(h * h + 8.0 * big_r * big_r)) / 4.0;
  const double a = std::min(a_star, h - reach_inner);
  const double b = std::sqrt(big_r * big_r - (a + h) * (a + h));
  const double ax = std::floor(a * 1e6) / 1e6, by = std::floor(b * 1e6) / 1e6;
  need(ax > 0.0 && by > 0.0, "the placement rectangle is empty");
  return Box2{{-ax, -by}, {ax, by}};
}

Problem generateKuka(const KukaGeneratorOptions& o) {
  require(o.objects >= 0, "objects must be >= 0, got " + std::to_string(o.objects));
  require(o.blocks >= 0, "blocks must be >= 0, got " + std::to_string(o.blocks));
  for (double s : o.object_size) require(finitePositive(s), "object extents must be positive");
  require(std::isfinite(o.per_unit) && o.per_unit >= 0, "per_unit must be >= 0");
  require(std::isfinite(o.pick_drop) && o.pick_drop >= 0, "pick_drop must be >= 0");
  require(o.max_attempts > 0, "max_attempts must be positive");
  require(static_cast<bool>(o.home_tool_point),
          "a home_tool_point hook is required (the tool point at the home joints)");
  for (int j = 0; j < kKukaJoints; ++j) {
    const double q = o.home_joints[static_cast<std::size_t>(j)];
    require(std::isfinite(q) && std::abs(q) <= kukaJointLimit(j),
            "home joint " + std::to_string(j + 1) + " is outside the joint limits");
  }
  Box2 rect;
  try {
    rect = kukaPlacementRectangle(o.base_distance, o.reach_inner, o.reach_outer);
  } catch (const ModelError& e) {
    require(false, e.what());
  }
  const double r = cuboidFootprintRadius(o.object_size);
  require(2.0 * r < rect.max.x - rect.min.x && 2.0 * r < rect.max.y - rect.min.y,
          "objects too large for the placement rectangle");

  const double h = 0.5 * o.base_distance;
  Problem p;
  p.domain = Domain::kKuka;
  p.table = {{roundMicro(-(h + 0.2)), -0.6}, {roundMicro(h + 0.2), 0.6}};
  p.cost = {o.per_unit, o.pick_drop};
  const char* names[kNumArms] = {"left", "right"};
  for (int k = 0; k < kNumArms; ++k) {
    Arm arm;
    arm.name = names[k];
    arm.base = Pose{roundMicro(k == 0 ? -h : h), 0.0, 0.0, k == 0 ? 0.0 : kPi};
    arm.home_joints.assign(o.home_joints.begin(), o.home_joints.end());
    arm.reach.box = rect;
    p.arms.push_back(std::move(arm));
  }
  for (int k = 0; k < kNumArms; ++k) {
    const Point3 t = o.home_tool_point(p, k);
    p.arms[static_cast<std::size_t>(k)].home =
        Pose{roundMicro(t.x), roundMicro(t.y), roundMicro(t.z), std::nullopt};
  }

  Xoshiro256 rng(o.seed);
  // Blocks: between the arms, on the table, off the placement rectangle, footprint
  // circles pairwise disjoint.
  const double bx_lo = -h + 0.25, bx_hi = h - 0.25;
  require(o.blocks == 0 || bx_lo < bx_hi, "the bases are too close for blocks between them");
  for (int k = 0; k < o.blocks; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
      Block b;
      b.size = {roundMicro(rng.uniform(0.04, 0.12)), roundMicro(rng.uniform(0.04, 0.12)),
                roundMicro(rng.uniform(0.05, 0.30))};
      b.centre =
          Pose{roundMicro(rng.uniform(bx_lo, bx_hi)), roundMicro(rng.uniform(p.table.min.y, p.table.max.y)),
               0.5 * b.size[2], roundMicro(rng.uniform(-kPi, kPi))};
      const double rb = cuboidFootprintRadius(b.size);
      if (!p.table.containsDisc(b.centre.planar(), rb)) continue;
      // Keep the footprint circle off the placement rectangle (blocks obstruct motions, not placements).
      const double dx = std::max({rect.min.x - b.centre.x, 0.0, b.centre.x - rect.max.x});
      const double dy = std::max({rect.min.y - b.centre.y, 0.0, b.centre.y - rect.max.y});
      if (dx * dx + dy * dy < rb * rb) continue;
      placed = std::none_of(p.blocks.begin(), p.blocks.end(), [&](const Block& other) {
        return footprintsOverlap(b.centre.planar(), rb, other.centre.planar(),
                                 cuboidFootprintRadius(other.size));
      });
      if (placed) p.blocks.push_back(b);
    }
    require(placed, "could not place block " + std::to_string(k) + " after " +
                        std::to_string(o.max_attempts) + " attempts (table too crowded)");
  }

  auto poseOk = [&](const Pose& q) {
    const Point2 c = q.planar();
    if (!rect.containsDisc(c, r)) return false;
    for (const Block& b : p.blocks) {
      if (footprintsOverlap(c, r, b.centre.planar(), cuboidFootprintRadius(b.size))) return false;
    }
    for (const Object& other : p.objects) {
      if (footprintsOverlap(c, r, other.start.planar(), other.radius) ||
          footprintsOverlap(c, r, other.goal.planar(), other.radius)) {
        return false;
      }
    }
    return !o.pose_reachable || o.pose_reachable(p, q, o.object_size);
  };
  auto sample = [&]() {
    const double x = roundMicro(rng.uniform(rect.min.x + r, rect.max.x - r));
    const double y = roundMicro(rng.uniform(rect.min.y + r, rect.max.y - r));
    return Pose{x, y, 0.0, roundMicro(rng.uniform(-kPi, kPi))};
  };
  for (int i = 0; i < o.objects; ++i) {
    Object obj;
    obj.name = "o" + std::to_string(i);
    obj.size = o.object_size;
    obj.radius = r;
    bool placed = false;
    for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
      obj.start = sample();
      placed = poseOk(obj.start);
    }
    if (placed) {
      placed = false;
      for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
        obj.goal = sample();
        placed = poseOk(obj.goal);
      }
    }
    require(placed, "could not place object " + std::to_string(i) + " after " +
                        std::to_string(o.max_attempts) + " attempts (placement rectangle too crowded)");
    p.objects.push_back(std::move(obj));
  }
  return p;
}

}  // namespace duet::core
