#pragma once
// duet — collision tests for two 7-DOF arms (kuka_arm.h) over a table with box
// obstacles. Bullet (double precision, bullet-float64) inside src/arm_collision.cpp
// only; this header exposes Eigen types.
//
// The scene (world frame of kuka_arm.h, metres):
//   * the table: the slab below z = 0 (its top face is the plane z = 0) over the
//     table rectangle, grown by `table_margin`;
//   * static obstacles: boxes (Box3) in the world frame;
//   * each arm: its link capsules at q (KukaArm::linkCapsules), and optionally the
//     object it holds, a box given in the arm's tool frame (Box3::pose is tool <- box).
// Objects resting on the table are not obstacles (the arms reach them from above,
// top-down grasps; DESIGN §1: starts and goals do not overlap).
//
// What counts as a collision (all tests report "free" = no collision):
//   armFree(k, q, held)   arm k alone: a link capsule or the held box overlaps the
//                         table or an obstacle, or two links of arm k that are not
//                         neighbours in the chain overlap (self-collision). The base
//                         column stands on the table and is not tested against it;
//                         the held box may touch the table top (it rests on it at a
//                         pick or a place): it collides with the table only when it
//                         reaches below z = -contact_slack (no clearance applies
//                         between the held box and the table).
//   pairFree(q0, q1, h0, h1)  the two arms against each other: any link or held box
//                         of arm 0 overlaps any link or held box of arm 1. (Each arm
//                         against the scene is armFree's business.)
// Overlap means a distance below `clearance` (metres, >= 0; 0: touching is allowed).
//
// Self-collision pairs (capsule numbers of kuka_arm.h: 0 base column, 1 upper arm,
// 2 forearm, 3 wrist, 4 tool): base-forearm, base-wrist, base-tool, upper arm-wrist,
// upper arm-tool, and the held box against the base, the upper arm and the forearm.
// Not tested: neighbours (k, k+1), which share a joint; forearm-tool, which are
// joined by the 0.126 m wrist, shorter than the two radii plus any useful clearance
// (at q = 0 their gap is 0.126 - link_radius - tool_radius, 6 mm with the default
// radii; since |q6| <= 120 deg the tool points away from the forearm, so the
// capsules could only meet at that joint); the held box against the wrist and the
// tool, which are rigidly attached to it (joint 7 only spins it about the tool axis).
//
// Tests are exact for the shapes: Bullet's GJK (btGjkPairDetector, EPA when the
// cores overlap) on capsules (btCapsuleShapeZ: a segment whose margin is the radius)
// and boxes (btBoxShape with margin 0), preceded by an exact axis-aligned bounding
// box rejection. Motions are checked by the callers at a resolution
// (planners/config_space.h, checkedEdge).
//
// Not thread-safe (the Bullet objects are reused between queries); deterministic.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "duet/geometry/kuka_arm.h"

namespace duet::geometry {

/// A box: half extents along its own axes, placed by `pose` (parent <- box).
struct Box3 {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< metres, >= 0
};

class ArmCollisionWorld {
 public:
  struct Options {
    double clearance = 0.0;         ///< required distance between shapes, metres (>= 0)
    double contact_slack = 1e-3;    ///< how far a held box may sink below z = 0, metres
    double table_thickness = 0.05;  ///< metres (the slab is [-thickness, 0] in z)
    double table_margin = 0.0;      ///< the slab extends this far beyond the rectangle, metres
  };

  /// `table_min` / `table_max`: the table rectangle (x, y corners, metres). Throws
  /// GeometryError for non-finite values, a negative half extent or a bad option.
  ArmCollisionWorld(std::array<KukaArm, 2> arms, Eigen::Vector2d table_min, Eigen::Vector2d table_max,
                    std::vector<Box3> obstacles, const Options& options);
  ~ArmCollisionWorld();
  ArmCollisionWorld(ArmCollisionWorld&&) noexcept;
  ArmCollisionWorld& operator=(ArmCollisionWorld&&) noexcept;
  ArmCollisionWorld(const ArmCollisionWorld&) = delete;
  ArmCollisionWorld& operator=(const ArmCollisionWorld&) = delete;

  const KukaArm& arm(int k) const;
  /// The options the world was built with (clearance, contact slack, table).
  const Options& options() const;

  /// Arm k (0 or 1) alone at q against the table, the obstacles and itself.
  /// Throws GeometryError for k outside {0, 1}, q.size() != 7, a non-finite q or a
  /// bad held box (non-rigid pose, negative or non-finite half extent).
  bool armFree(int k, const Eigen::VectorXd& q, const std::optional<Box3>& held = std::nullopt) const;
  /// Arm 0 at q0 against arm 1 at q1 (links and held boxes).
  bool pairFree(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                const std::optional<Box3>& held0 = std::nullopt,
                const std::optional<Box3>& held1 = std::nullopt) const;

  /// Shape-pair tests performed so far (narrow-phase GJK calls; pairs rejected by
  /// their bounding boxes are not counted), for statistics.
  std::int64_t shapeTests() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duet::geometry
