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
// The chain in formulas (T(v): translation by v, Rz / Ry: rotation about the local
// z / y axis; the joint axes alternate z, y, z, y, z, y, z in the zero pose):
//   F1 = base * Rz(q1)                          joint 1, at the base origin
//   F2 = F1 * T(0, 0, 0.360) * Ry(q2)           joint 2, the shoulder
//   F3 = F2 * Rz(q3)                            joint 3, at the shoulder too
//   F4 = F3 * T(0, 0, 0.420) * Ry(q4)           joint 4, the elbow
//   F5 = F4 * Rz(q5)                            joint 5, at the elbow too
//   F6 = F5 * T(0, 0, 0.400) * Ry(q6)           joint 6, the wrist centre
//   F7 = F6 * Rz(q7)                            joint 7, at the wrist centre too
//   flange = F7 * T(0, 0, 0.126),   tool = flange * T(0, 0, tool_length)
// Each joint frame lies on its joint's axis (the roll joints 3, 5, 7 are placed
// where their axis meets the preceding pitch axis, so shoulder, elbow and wrist
// are points). A positive q2 tilts the arm from base +z towards base +x, within
// the base x-z plane; at q3 = q5 = 0 joints 2, 4, 6 all turn about the same axis.
//
// Collision model. Each link is a capsule (segment plus radius, linkCapsules()):
//   0 base column  base origin -> shoulder (0.36 m)        radius link_radius
//   1 upper arm    shoulder -> elbow (0.42 m)              radius link_radius
//   2 forearm      elbow -> wrist centre (0.40 m)          radius link_radius
//   3 wrist        wrist centre -> flange (0.126 m)        radius link_radius
//   4 tool         flange -> tool point - tool_radius * z  radius tool_radius
// The tool capsule is shortened by its radius so that it ends exactly at the tool
// point (it never reaches below the top face of the object it grasps); when
// tool_length <= tool_radius it is the sphere at the flange. Radii are conservative
// for the real links (Options). Which pairs are tested: arm_collision.h.
//
// Complexity: forward kinematics O(7) per call.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "duet/geometry/polygon.h"  // GeometryError

namespace duet::geometry {

inline constexpr int kKukaDof = 7;
/// Offsets along the arm, metres (LBR iiwa 14 R820 specification).
inline constexpr double kKukaBaseToShoulder = 0.360;
inline constexpr double kKukaShoulderToElbow = 0.420;
inline constexpr double kKukaElbowToWrist = 0.400;
inline constexpr double kKukaWristToFlange = 0.126;

/// A capsule: the points within `radius` of the segment a-b (world frame, metres).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Options of KukaArm (also named KukaArm::Options). A namespace-level struct because
/// a nested struct with member initialisers cannot be the default argument `= {}` of
/// its enclosing class's constructor (the class is incomplete there).
struct KukaArmOptions {
  double tool_length = 0.15;  ///< flange to tool point along flange z, metres (> 0)
  double link_radius = 0.08;  ///< radius of the arm link capsules, metres (>= 0)
  double tool_radius = 0.04;  ///< radius of the tool capsule, metres (>= 0)
};

class KukaArm {
 public:
  using Options = KukaArmOptions;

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

  /// World frames of joints 1..7 (F1..F7 above, each after its own rotation), the
  /// flange and the tool point (9 transforms, in this order), at q. Throws
  /// GeometryError when q.size() != 7 or q has a non-finite entry.
  std::array<Eigen::Isometry3d, 9> frames(const Eigen::VectorXd& q) const;
  /// World frame of the tool point at q (z axis along the tool, pointing away from
  /// the flange).
  Eigen::Isometry3d tool(const Eigen::VectorXd& q) const;
  /// The link capsules at q, from the base column to the tool (5, in the order of
  /// the table above), world frame.
  std::vector<Capsule> linkCapsules(const Eigen::VectorXd& q) const;
  /// The same from frames(q) already computed.
  std::vector<Capsule> linkCapsules(const std::array<Eigen::Isometry3d, 9>& frames) const;

 private:
  Eigen::Isometry3d base_;
  Options options_;
};

struct IkOptions {
  double position_tolerance = 1e-4;  ///< metres, |tool point - target| (> 0)
  double angle_tolerance = 1e-3;     ///< radians, angle between tool frame and target frame (> 0)
  int restarts = 24;                 ///< random starts tried after the seed start (>= 0)
  std::uint64_t seed = 1;            ///< for the random starts (deterministic)
  /// Also start from the closed-form solutions with q3 = q5 = 0 (see topDownIk),
  /// after the seed and before the random starts.
  bool closed_form_starts = true;
  int max_evaluations = 300;  ///< objective evaluations per local solve (> 0)
};

/// A top-down grasp: joints that put the tool point at `point` (world, metres) with
/// the tool z axis pointing straight down (world -z) and the tool x axis at angle
/// `yaw` (radians) about world z. Tries `seed_q` first (clamped into the limits),
/// then (closed_form_starts) the closed-form solutions of the arm with q3 = q5 = 0,
/// nearest to the seed first, then `options.restarts` random starts within the
/// limits; returns the first solution within both tolerances and the joint limits,
/// or nullopt. Deterministic for the same inputs.
///
/// Method: each start is a local solve by NLopt's SLSQP with the joint limits as
/// box bounds on
///     f(q) = |p(q) - point|^2 + (L^2 / 2) * ||R(q) - R*||_F^2,   L = 0.1 m,
/// (p, R: tool point and tool rotation by forward kinematics, R*: the target
/// rotation; ||R - R*||_F^2 = 8 sin^2(theta / 2) for the angle theta between them,
/// so the second term is about (L theta)^2) with its analytic gradient. A start
/// succeeds when forward kinematics of the result, not the solver's residual,
/// meets both tolerances. The closed-form starts: with q3 = q5 = 0 the arm is a
/// planar 3R chain (q2, q4, q6) in the vertical plane at azimuth q1 through the
/// wrist centre point + (tool_length + 0.126) * (0, 0, 1); q4 from the law of
/// cosines (elbow either side), q6 so that the flange points down, q7 for the yaw;
/// q1 either towards the wrist centre or away from it (then the plane angles flip).
/// Throws GeometryError for non-finite input, seed_q.size() != 7 or bad options.
std::optional<Eigen::VectorXd> topDownIk(const KukaArm& arm, const Eigen::Vector3d& point, double yaw,
                                         const Eigen::VectorXd& seed_q, const IkOptions& options = {});

/// The arm's self-motion at a top-down grasp: all joint vectors, within the limits and
/// certified by forward kinematics as topDownIk's results are, that put the tool point
/// at `point` with the tool pointing straight down at `yaw` and the elbow at swivel
/// angle `swivel` (radians). Empty when the wrist centre is out of reach or every
/// branch leaves the limits. Deterministic, closed form (no solver).
///
/// Geometry. Shoulder S = base * (0, 0, 0.360) and wrist centre W = point +
/// (tool_length + 0.126) * (0, 0, 1) are fixed by the grasp; the elbow E lies on the
/// circle of points 0.420 m from S and 0.400 m from W, in the plane normal to
/// v = W - S. The swivel is E's angle on that circle from n0, the unit component of the
/// base z axis normal to v (the elbow highest above the shoulder-wrist line; base x
/// when v is vertical), towards n1 = v^ x n0. Then (base frame) q1, q2 point the upper
/// arm at E (u = (sin q2 cos q1, sin q2 sin q1, cos q2), both signs of q2), q3, q4
/// point the forearm at W (both signs of q4), and q5, q6, q7 are the Z-Y-Z angles of
/// the remaining wrist rotation (both signs of q6): up to 8 branches, sorted by their
/// joint distance from `near` (a 7-vector; its size is checked). The swivel 0 family
/// contains the closed-form q3 = q5 = 0 solutions of topDownIk. Throws GeometryError
/// for non-finite input.
std::vector<Eigen::VectorXd> topDownIkSwivel(const KukaArm& arm, const Eigen::Vector3d& point, double yaw,
                                             double swivel, const Eigen::VectorXd& near,
                                             const IkOptions& options = {});

}  // namespace duet::geometry
