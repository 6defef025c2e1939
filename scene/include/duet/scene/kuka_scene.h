// duet — the Kuka domain of a core::Problem as geometry sees it: the two arms
// (geometry/kuka_arm.h) at their bases, the collision world (geometry/arm_collision.h:
// the table, the blocks), the box an arm holds, the top-down grasp frame, and the
// reachability of a pose (a collision-free top-down grasp exists).
//
// Used by the plan checker (kuka plans), the Kuka motion oracle (planners/kuka_oracle.h),
// the problem validation (homes) and the generator's hooks (`duet generate kuka`). It
// lives in duet_scene (core + geometry), below both the checker and the planners, so that
// the two build the same collision world from a problem without depending on each other.
// The arms use the default KukaArm::Options (tool length 0.15 m, link radii); problem
// files carry no arm options.
//
// Frames: the table frame of core::Problem is the world frame of geometry (z up, the
// table top at z = 0). A grasp of an object resting at `pose` puts the tool point at
// core::kukaGraspPoint (the top face's centre) with the tool z axis straight down and
// the tool x axis at the pose's yaw; the held object is then the box whose centre lies
// size_z / 2 along the tool z axis, its axes along the tool's.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "duet/core/model.h"
#include "duet/geometry/arm_collision.h"
#include "duet/geometry/kuka_arm.h"

namespace duet::scene {

/// The rigid transform of a pose: translation (x, y, z), rotation yaw about z.
Eigen::Isometry3d poseTransform(const core::Pose& pose);

/// Arm k of a Kuka problem (base from Arm::base, default options).
geometry::KukaArm kukaArm(const core::Arm& arm);

/// A block as a geometry box (world frame).
geometry::Box3 blockBox(const core::Block& block);

/// The collision world of a Kuka problem: both arms, the table rectangle, the blocks.
geometry::ArmCollisionWorld kukaCollisionWorld(const core::Problem& problem,
                                               const geometry::ArmCollisionWorld::Options& options = {});

/// The target tool frame of the top-down grasp of a cuboid of `size` resting at `pose`.
Eigen::Isometry3d graspFrame(const core::Pose& pose, const std::array<double, 3>& size);

/// The held box of an object, in the tool frame of a grasping arm.
geometry::Box3 heldBox(const std::array<double, 3>& size);

/// A configuration as an Eigen vector.
Eigen::VectorXd jointVector(const std::vector<double>& q);

/// The tool point of arm k at its home joints (the value of Arm::home), world frame.
core::Point3 homeToolPoint(const core::Problem& problem, int arm);

/// Reachability of object poses: can arm k grasp a cuboid of `size` resting at `pose`
/// top-down without a collision (with the table, a block, itself; holding the object)?
/// Inverse kinematics (geometry::topDownIk) seeded at the arm's home joints, then
/// ArmCollisionWorld::armFree with the held box. Deterministic. Keeps copies of the
/// arms and blocks of `problem`; not thread-safe.
class KukaReachability {
 public:
  explicit KukaReachability(const core::Problem& problem, const geometry::IkOptions& ik = {});
  /// A collision-free grasp configuration of arm k, or nullopt.
  std::optional<Eigen::VectorXd> grasp(int arm, const core::Pose& pose,
                                       const std::array<double, 3>& size) const;
  /// True when every arm whose reach contains the pose has a grasp (grasp), and at
  /// least one arm's reach contains it.
  bool reachable(const core::Pose& pose, const std::array<double, 3>& size) const;

 private:
  std::vector<core::Arm> arms_;
  geometry::ArmCollisionWorld world_;
  geometry::IkOptions ik_;
};

/// A pose_reachable hook for core::generateKuka: builds a KukaReachability from the
/// problem it is first called with (the generator's arms and blocks are final by then)
/// and answers reachable(). Keeps its state: use one per generated problem.
std::function<bool(const core::Problem&, const core::Pose&, const std::array<double, 3>&)>
kukaReachabilityHook(const geometry::IkOptions& ik = {});

}  // namespace duet::scene
