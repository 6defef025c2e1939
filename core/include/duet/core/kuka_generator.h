// duet — random monotone Kuka instances as in the paper's second benchmark (Section
// VIII-B): two 7-DOF LBR iiwa arms facing each other across a table, objects (uniform
// cuboids) in the part of the table both arms reach with a top-down grasp.
//
// Setup (table frame, metres, radians; z up, the table top at z = 0):
//   * arm 0 "left" has its base at (-d/2, 0, 0) with yaw 0, arm 1 "right" at (d/2, 0, 0)
//     with yaw pi (they face each other); d = base_distance (1.1 m in the paper);
//   * the table is [-(d/2 + 0.2), d/2 + 0.2] x [-0.6, 0.6] (the bases stand on it);
//   * top-down reachability of an iiwa is the annulus reach_inner <= |p - base| <=
//     reach_outer about each base (0.40-0.70 m in the paper); objects are placed in
//     the largest axis-aligned rectangle inside the intersection of the two annuli
//     (kukaPlacementRectangle below), which becomes both arms' `reach` box;
//   * objects: cuboids of extents object_size (default 0.05 x 0.05 x 0.10 m) standing
//     on the table (pose z = 0) at uniform positions (the footprint circle inside the
//     rectangle) with uniform yaw in [-pi, pi); footprints (circumscribed circles,
//     core::cuboidFootprintRadius) of different objects pairwise disjoint, starts and
//     goals alike (an object's own start and goal may overlap);
//   * blocks (--blocks K): K cuboid obstacles standing on the table, extents uniform in
//     [0.04, 0.12] x [0.04, 0.12] x [0.05, 0.30] m, yaw uniform, centre uniform in
//     x in [-d/2 + 0.25, d/2 - 0.25] (between the arms) and y on the table, footprint
//     circles (core::cuboidFootprintRadius) pairwise disjoint and off the placement
//     rectangle (blocks obstruct motions, not placements);
//   * homes: both arms at the joint vector home_joints (the same vector for both; the
//     base yaw mirrors it; by default a ready pose above the table, see below); Arm::home is the tool point
//     there, from the home_tool_point hook, rounded to 1e-6.
//
//   * layout kReachability (paper Fig. 10): side tables behind each arm (the
//     rectangle mirrored through the base), reachable by that arm only; object i
//     starts on the side table of arm i % 2 and ends in the rectangle; arm k's reach
//     box spans its side table and the rectangle; the table grows to hold the sides.
//
// Placement: rejection sampling (max_attempts candidates per pose), in object order,
// start then goal. When a pose cannot be placed (sequential sampling jams long before
// the rectangle is full), every object is placed again from an empty table on the
// slots of kukaFootprintLattice, shuffled by a second stream Xoshiro256(seed ^
// 0x9e3779b97f4a7c15): all starts, then the goals in free slots, and when no slot is
// free (more than half the slots needed) a goal at its own start's position with a
// new yaw. Up to 8 yaws are tried per slot with the pose_reachable hook.
//
// Rejection sampling with the RNG of random.h; every sampled coordinate and angle is
// rounded to a multiple of 1e-6 before it is tested, and only IEEE +, -, *, /, sqrt and
// rounding are used, so the same options (and deterministic hooks) give a byte-identical
// file on every machine. The file stores the yaws; no sin / cos enters it.
//
// Hooks. core knows no kinematics (DESIGN section 2); the caller passes
//   home_tool_point(problem, k): the tool point of arm k at its home joints (required);
//   pose_reachable(problem, pose, size): true when every arm whose reach contains the
//     pose has a collision-free top-down grasp of a cuboid of `size` resting at `pose`
//     (optional; `duet generate kuka` passes one built on inverse kinematics and the
//     collision world of geometry/, scene/kuka_scene.h). Called for candidate poses
//     that passed every other test, with the table, arms and blocks final; a refused
//     pose is resampled.
// Hooks must be deterministic for the file to be.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "duet/core/model.h"

namespace duet::core {

/// Where objects start and end: kShared, every start and goal in the placement
/// rectangle both arms reach (paper Section VIII-B); kReachability, the paper's
/// reachability benchmark (Section VIII-D, Fig. 10): two side tables, each reachable
/// by one arm only, and the placement rectangle as the middle target table; objects
/// start on the side tables and end on the middle table.
enum class KukaLayout { kShared, kReachability };

struct KukaGeneratorOptions {
  int objects = 4;                                      ///< number of objects, >= 0
  std::uint64_t seed = 1;                               ///< RNG seed
  std::array<double, 3> object_size{0.05, 0.05, 0.10};  ///< cuboid extents, metres, > 0
  int blocks = 0;                                       ///< number of random blocks, >= 0
  KukaLayout layout = KukaLayout::kShared;              ///< see KukaLayout
  double base_distance = 1.1;                           ///< metres between the two bases, > 0
  double reach_inner = 0.40;                            ///< top-down reach annulus about each base, metres
  double reach_outer = 0.70;
  /// The home joint vector (radians, within the joint limits) of both arms: a ready
  /// pose above the table (paper Fig. 6) rather than straight up. q2 = -0.3 leans the
  /// upper arm back, q4 = 2.05 folds the forearm forward, q6 = pi - q2 - q4 (rounded)
  /// points the tool straight down: the tool point is 0.269 m in front of the base and
  /// 0.414 m above the table, the wrist centre 0.690 m high, 0.18 m short of the
  /// placement rectangle, so an idle arm at home leaves the rectangle to the other arm.
  /// The grasps are found by inverse kinematics seeded here. (q = 0, straight up, was
  /// the earlier default: every first and last transit then cost 2-3.5 rad.)
  std::array<double, kKukaJoints> home_joints{0.0, -0.3, 0.0, 2.05, 0.0, 1.391593, 0.0};
  double per_unit = 1.0;      ///< cost per radian of joint-space path
  double pick_drop = 0.0;     ///< cost per pick-and-drop
  int max_attempts = 100000;  ///< rejection-sampling attempts per pose or block before giving up
  /// Required: the tool point of arm k at its home joints (see the header comment).
  std::function<Point3(const Problem& problem, int arm)> home_tool_point;
  /// Optional: is a cuboid of `size` resting at `pose` graspable top-down (see above)?
  std::function<bool(const Problem& problem, const Pose& pose, const std::array<double, 3>& size)>
      pose_reachable;
};

/// The largest axis-aligned rectangle centred midway between two bases at distance
/// `base_distance` on the x axis that lies inside the intersection of the annuli
/// inner <= |p - base| <= outer about both bases, with its bounds rounded inward to
/// multiples of 1e-6 (docs/problem-format.md, "Generated Kuka instances", derives it). Bases at (-d/2, 0) and
/// (d/2, 0). Throws ModelError when the intersection is empty (outer <= d/2 or
/// inner >= d/2) or the values are invalid.
Box2 kukaPlacementRectangle(double base_distance, double reach_inner, double reach_outer);

/// The densest of a family of staggered rectangular lattices of points inside
/// `region` whose discs of `radius` lie in the region and are pairwise disjoint
/// (core::footprintsOverlap false), coordinates multiples of 1e-6: rows along x or
/// along y, a row spacing of 2 radius or of the width divided evenly, rows straight or
/// shifted by half a spacing. Deterministic; the generator's fallback slots.
std::vector<Point2> kukaFootprintLattice(const Box2& region, double radius);

/// A random instance; throws ModelError for invalid options, a missing
/// home_tool_point hook, or when a pose or block cannot be placed within max_attempts.
Problem generateKuka(const KukaGeneratorOptions& options);

}  // namespace duet::core
