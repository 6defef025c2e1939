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

std::vector<Point2> kukaFootprintLattice(const Box2& region, double radius) {
  // Centres lie in the region shrunk by the radius (plus a margin for the rounding to
  // 1e-6); any two at least 2 radius + margin apart.
  constexpr double kMargin = 1e-5;
  const double dmin = 2.0 * radius + kMargin;
  std::vector<Point2> best;
  for (int orient = 0; orient < 2; ++orient) {
    // Rows run along u (x for orient 0, y for orient 1); v is across the rows.
    const double ulo = (orient == 0 ? region.min.x : region.min.y) + radius + kMargin;
    const double uhi = (orient == 0 ? region.max.x : region.max.y) - radius - kMargin;
    const double vlo = (orient == 0 ? region.min.y : region.min.x) + radius + kMargin;
    const double vhi = (orient == 0 ? region.max.y : region.max.x) - radius - kMargin;
    if (uhi < ulo || vhi < vlo) continue;
    const double w = uhi - ulo, hgt = vhi - vlo;
    // Candidate spacings along a row: dmin itself and the spacings that put j + 1
    // points exactly across the width.
    std::vector<double> spacings{dmin};
    for (int j = 1; j <= 64; ++j) {
      if (w / j >= dmin) spacings.push_back(w / j);
    }
    for (double du : spacings) {
      for (int stagger = 0; stagger < 2; ++stagger) {
        // Staggered rows are shifted by du / 2; the row pitch keeps points of adjacent
        // rows dmin apart, and rows two apart too.
        const double dv =
            stagger ? std::max(0.5 * dmin, std::sqrt(std::max(0.0, dmin * dmin - 0.25 * du * du))) : dmin;
        std::vector<Point2> pts;
        const int rows = static_cast<int>(std::floor(hgt / dv + 1e-12)) + 1;
        const double vspan = (rows - 1) * dv;
        for (int row = 0; row < rows; ++row) {
          const double shift = (stagger && row % 2 == 1) ? 0.5 * du : 0.0;
          if (shift > w) continue;
          const int cols = static_cast<int>(std::floor((w - shift) / du + 1e-12)) + 1;
          // Centre each row's span and the rows' span in the region.
          const double uspan = (cols - 1) * du;
          const double u0 = ulo + 0.5 * (w - uspan), v = vlo + 0.5 * (hgt - vspan) + row * dv;
          for (int c = 0; c < cols; ++c) {
            const double u = u0 + c * du;
            pts.push_back(orient == 0 ? Point2{roundMicro(u), roundMicro(v)}
                                      : Point2{roundMicro(v), roundMicro(u)});
          }
        }
        // Keep it only if it really is a packing (centring a staggered row can bring it
        // closer to its neighbours than the pitch assumed).
        bool ok = true;
        for (std::size_t a = 0; a < pts.size() && ok; ++a) {
          for (std::size_t b = a + 1; b < pts.size() && ok; ++b) {
            ok = !footprintsOverlap(pts[a], radius, pts[b], radius);
          }
          ok = ok && region.containsDisc(pts[a], radius);
        }
        if (ok && pts.size() > best.size()) best = std::move(pts);
      }
    }
  }
  return best;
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
  // Reachability layout: the side table of arm k is the middle rectangle mirrored
  // through arm k's base (x -> 2 base_x - x): inside arm k's annulus by symmetry, and
  // at least d + (h - a) > reach_outer from the other base, so only arm k reaches it.
  const std::array<Box2, kNumArms> sides{
      Box2{{roundMicro(-2.0 * h - rect.max.x), rect.min.y}, {roundMicro(-2.0 * h - rect.min.x), rect.max.y}},
      Box2{{roundMicro(2.0 * h - rect.max.x), rect.min.y}, {roundMicro(2.0 * h - rect.min.x), rect.max.y}}};
  const bool reach_layout = o.layout == KukaLayout::kReachability;
  if (reach_layout) {
    require(o.reach_outer < o.base_distance + (h - rect.max.x),
            "reachability layout: the outer reach radius lets both arms reach a side table");
    require(o.objects >= 2, "reachability layout: needs at least 2 objects (one per side table)");
  }
  Problem p;
  p.domain = Domain::kKuka;
  const double half_x = reach_layout ? roundMicro(sides[1].max.x + 0.1) : roundMicro(h + 0.2);
  p.table = {{-half_x, -0.6}, {half_x, 0.6}};
  p.cost = {o.per_unit, o.pick_drop};
  const char* names[kNumArms] = {"left", "right"};
  for (int k = 0; k < kNumArms; ++k) {
    Arm arm;
    arm.name = names[k];
    arm.base = Pose{roundMicro(k == 0 ? -h : h), 0.0, 0.0, k == 0 ? 0.0 : kPi};
    arm.home_joints.assign(o.home_joints.begin(), o.home_joints.end());
    if (reach_layout) {
      // The arm's side table, the middle rectangle and the gap between them; the other
      // side table lies outside.
      arm.reach.box = k == 0 ? Box2{sides[0].min, rect.max} : Box2{rect.min, sides[1].max};
    } else {
      arm.reach.box = rect;
    }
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

  // Placement regions: every start and goal in `rect` (shared layout); or, with the
  // reachability layout, object i starts on side table i % 2 (behind arm i % 2, the
  // middle rectangle mirrored through that arm's base) and ends in `rect`.
  std::vector<Box2> start_region(static_cast<std::size_t>(o.objects), rect);
  if (o.layout == KukaLayout::kReachability) {
    for (int i = 0; i < o.objects; ++i)
      start_region[static_cast<std::size_t>(i)] = sides[static_cast<std::size_t>(i % 2)];
  }
  const Box2& goal_region = rect;

  // `skip`: an object whose own footprints are not tested (its start and goal may overlap).
  auto poseOk = [&](const Pose& q, const Box2& region, int skip = -1) {
    const Point2 c = q.planar();
    if (!region.containsDisc(c, r)) return false;
    for (const Block& b : p.blocks) {
      if (footprintsOverlap(c, r, b.centre.planar(), cuboidFootprintRadius(b.size))) return false;
    }
    for (std::size_t j = 0; j < p.objects.size(); ++j) {
      if (static_cast<int>(j) == skip) continue;
      const Object& other = p.objects[j];
      if (footprintsOverlap(c, r, other.start.planar(), other.radius) ||
          footprintsOverlap(c, r, other.goal.planar(), other.radius)) {
        return false;
      }
    }
    return !o.pose_reachable || o.pose_reachable(p, q, o.object_size);
  };
  auto sample = [&](const Box2& region) {
    const double x = roundMicro(rng.uniform(region.min.x + r, region.max.x - r));
    const double y = roundMicro(rng.uniform(region.min.y + r, region.max.y - r));
    return Pose{x, y, 0.0, roundMicro(rng.uniform(-kPi, kPi))};
  };

  // Stage 1: rejection sampling, max_attempts candidates per pose.
  bool stage1 = true;
  for (int i = 0; i < o.objects && stage1; ++i) {
    Object obj;
    obj.name = "o" + std::to_string(i);
    obj.size = o.object_size;
    obj.radius = r;
    const Box2& sr = start_region[static_cast<std::size_t>(i)];
    bool placed = false;
    for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
      obj.start = sample(sr);
      placed = poseOk(obj.start, sr);
    }
    if (placed) {
      placed = false;
      for (int attempt = 0; attempt < o.max_attempts && !placed; ++attempt) {
        obj.goal = sample(goal_region);
        placed = poseOk(obj.goal, goal_region);
      }
    }
    if (placed) {
      p.objects.push_back(std::move(obj));
    } else {
      stage1 = false;
    }
  }
  if (stage1) return p;

  // Stage 2 (sequential sampling jammed): start again from an empty table, on the
  // densest staggered lattice of footprint slots in each region, slots in random order.
  p.objects.clear();
  Xoshiro256 lrng(o.seed ^ 0x9e3779b97f4a7c15ULL);
  auto randomYaw = [&]() { return roundMicro(lrng.uniform(-kPi, kPi)); };
  struct SlotSet {
    Box2 region;
    std::vector<Point2> slots;
    std::vector<char> used;
  };
  std::vector<SlotSet> sets;
  sets.reserve(3);  // at most three regions: references into `sets` stay valid
  auto setOf = [&](const Box2& region) -> SlotSet& {
    for (SlotSet& s : sets) {
      if (s.region.min.x == region.min.x && s.region.min.y == region.min.y &&
          s.region.max.x == region.max.x && s.region.max.y == region.max.y) {
        return s;
      }
    }
    SlotSet s{region, kukaFootprintLattice(region, r), {}};
    // Fisher-Yates shuffle with the lattice stream.
    for (std::size_t k = s.slots.size(); k > 1; --k) {
      const auto j = static_cast<std::size_t>(lrng.next() % k);
      std::swap(s.slots[k - 1], s.slots[j]);
    }
    s.used.assign(s.slots.size(), 0);
    sets.push_back(std::move(s));
    return sets.back();
  };
  constexpr int kYawTries = 8;
  // A free slot of `set` with a yaw the hook accepts; marks the slot used. Slots
  // refused at every tried yaw are marked used too (they stay empty).
  auto takeSlot = [&](SlotSet& set, Pose& out, int skip) {
    for (std::size_t k = 0; k < set.slots.size(); ++k) {
      if (set.used[k]) continue;
      for (int t = 0; t < kYawTries; ++t) {
        const Pose q{set.slots[k].x, set.slots[k].y, 0.0, randomYaw()};
        if (poseOk(q, set.region, skip)) {
          set.used[k] = 1;
          out = q;
          return true;
        }
      }
      set.used[k] = 1;
    }
    return false;
  };
  // All starts first (an object's goal is its start until it is placed), then the goals.
  for (int i = 0; i < o.objects; ++i) {
    Object obj;
    obj.name = "o" + std::to_string(i);
    obj.size = o.object_size;
    obj.radius = r;
    require(takeSlot(setOf(start_region[static_cast<std::size_t>(i)]), obj.start, -1),
            "could not place the start of object " + std::to_string(i) + " (" +
                std::to_string(o.max_attempts) +
                " rejection-sampling attempts per pose, then every free slot of the densest lattice; "
                "placement region too crowded)");
    obj.goal = obj.start;
    p.objects.push_back(std::move(obj));
  }
  for (int i = 0; i < o.objects; ++i) {
    Object& obj = p.objects[static_cast<std::size_t>(i)];
    SlotSet& gs = setOf(goal_region);
    bool placed = takeSlot(gs, obj.goal, i);
    if (!placed && &setOf(start_region[static_cast<std::size_t>(i)]) == &gs) {
      // No free slot left: the goal turns the object in place (its own start's slot;
      // an object's start and goal may overlap).
      for (int t = 0; t < kYawTries && !placed; ++t) {
        obj.goal = Pose{obj.start.x, obj.start.y, 0.0, randomYaw()};
        placed = poseOk(obj.goal, gs.region, i);
      }
    }
    require(placed, "could not place the goal of object " + std::to_string(i) + " (" +
                        std::to_string(o.max_attempts) +
                        " rejection-sampling attempts per pose, then every free slot of the densest lattice; "
                        "placement region too crowded)");
  }
  return p;
}

}  // namespace duet::core
