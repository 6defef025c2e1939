#pragma once
// duet — kinematics of a 7-DOF KUKA LBR iiwa 14 R820 arm (paper Section VIII-B: two
// Kuka arms across a table). Plain Eigen; the inverse kinematics uses NLopt inside
// src/kuka_ik.cpp only.
//
// Frames and units. The world frame is the table frame of core::Problem: x, y in the
// table plane, z up, the table top at z = 0, metres and radians. An arm is mounted
// with its base frame `base` (a rigid transform world <- base); joint 1 turns about
// the base z axis. Joint angles q = (q1..q7), radians; an Eigen::VectorXd of size 7
// (any other size throws GeometryError).
//
// The kinematic chain (manufacturer data of the LBR iiwa 14 R820, as published in
// its specification sheet): seven revolute joints with parallel/perpendicular axes,
// offsets along the arm of 0.360 m (base to joint 2), 0.420 m (joint 2 to joint 4),
// 0.400 m (joint 4 to joint 6) and 0.126 m (joint 6 to the flange); joint limits
// +-170, +-120, +-170, +-120, +-170, +-120, +-175 degrees. At q = 0 the arm stands
// straight up: the flange is at base * (0, 0, 1.306) with its z axis along base z.
// A tool of length `tool_length` (metres, along the flange z axis) ends at the tool
// point, the point that touches the top face of a grasped object.
//
// Collision model. Each link is a capsule (segment plus radius, linkCapsules()):
// the base column, the upper arm, the forearm, the wrist and the tool. Radii are
// conservative for the real links (Options). Capsules k and k+1 share a joint and
// are never tested against each other (arm_collision.h).
//
// Complexity: forward kinematics O(7) per call.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace duet::geometry {

inline constexpr int kKukaDof = 7;

/// A capsule: the points within `radius` of the segment a-b (world frame, metres).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

class KukaArm {
 public:
  struct Options {
    double tool_length = 0.15;    ///< flange to tool point along flange z, metres (> 0)
    double link_radius = 0.08;    ///< radius of the arm link capsules, metres
    double tool_radius = 0.04;    ///< radius of the tool capsule, metres
  };

  /// `base`: world <- base transform. Throws GeometryError for a non-finite transform
  /// or invalid options.
  explicit KukaArm(const Eigen::Isometry3d& base, const Options& options = {});

  const Eigen::Isometry3d& base() const { return base_; }
  const Options& options() const { return options_; }

  /// Joint limits (radians), lower and upper, size 7.
  static Eigen::VectorXd lowerLimits();
  static Eigen::VectorXd upperLimits();
  /// q has size 7 and lies within the limits (inclusive).
  static bool withinLimits(const Eigen::VectorXd& q);

  /// World frames of joints 1..7, the flange and the tool point (9 transforms, in
  /// this order), at q. Throws GeometryError when q.size() != 7.
  std::array<Eigen::Isometry3d, 9> frames(const Eigen::VectorXd& q) const;
  /// World frame of the tool point at q (z axis along the tool, pointing away from
  /// the flange).
  Eigen::Isometry3d tool(const Eigen::VectorXd& q) const;
  /// The link capsules at q, from the base column to the tool, world frame.
  std::vector<Capsule> linkCapsules(const Eigen::VectorXd& q) const;

 private:
  Eigen::Isometry3d base_;
  Options options_;
};

struct IkOptions {
  double position_tolerance = 1e-4;  ///< metres, |tool point - target|
  double angle_tolerance = 1e-3;     ///< radians, angle between tool frame and target frame
  int restarts = 24;                 ///< random starts tried after the seed start
  std::uint64_t seed = 1;            ///< for the random starts (deterministic)
};

/// A top-down grasp: joints that put the tool point at `point` (world, metres) with
/// the tool z axis pointing straight down (world -z) and the tool x axis at angle
/// `yaw` (radians) about world z. Tries `seed_q` first, then `options.restarts`
/// random starts within the limits; returns the first solution within both
/// tolerances and the joint limits, or nullopt. Deterministic for the same inputs.
std::optional<Eigen::VectorXd> topDownIk(const KukaArm& arm, const Eigen::Vector3d& point, double yaw,
                                         const Eigen::VectorXd& seed_q, const IkOptions& options = {});

}  // namespace duet::geometry
