#pragma once
// The Kuka domain's configuration spaces (config_space.h) and the scene a Kuka
// problem describes (paper Section VIII-B: two 7-DOF LBR iiwa arms across a table).
//
// One arm (KukaArmSpace). A state is the joint vector q (7 radians). The sampling box
// is the joint-limit box of kuka_arm.h; the metric is Euclidean in joint space and the
// interpolation linear, so the length of a motion is its configuration-space arc
// length in radians (DESIGN §1).
//   state valid  within the joint limits and ArmCollisionWorld::armFree(k, q, held):
//                the arm (and the box it holds, if any) clear of the table, the
//                blocks and itself;
//   edge valid   checkedEdge (config_space.h): states at spacing <= `resolution`
//                (radians, joint-space norm; default 0.02) along the segment, both
//                endpoints included, are valid. Between those states nothing is
//                tested: the result is as fine as the resolution.
// A space is bound to one holding state: `held` is the box the arm carries (tool frame,
// scene/kuka_scene.h, heldBox) or none. The oracle keeps one space per holding state, so that edge
// checks cached in a roadmap are never reused for another holding state.
//
// Two arms (KukaPairSpace): pairStateValid is pairFree(q0, q1, held0, held1); on a
// composite edge both arms move synchronously (arm k at a_k + u (b_k - a_k), the same u
// in [0, 1] for both), and pairFree holds at u = i / m, i = 0..m, where m is the least
// count with both arms' steps <= resolution (the finer of the two arm spaces').
//
// Both tests first compute a lower bound D on the distance between the two arms from
// the link capsules (KukaArm::linkCapsules; segment-to-segment distances minus the
// radii, exact for capsules) with each held box replaced by its circumscribed sphere.
// D > clearance proves pairFree without asking Bullet. On an edge it proves more: a
// point of arm k moves at most rho_k * |dq_k|_1 when the joints move by dq_k, where
// rho_k bounds the distance of any point of the arm (and its held box) from any joint
// axis (the chain length from the base to the tool point at q = 0, where the iiwa
// chain is straight, plus the largest radius or box reach; 10 % and 5 cm added). So the
// arms stay apart for a fraction (D - clearance) / (rho_0 |b0 - a0|_1 + rho_1 |b1 - a1|_1)
// of the edge past the sample, and the samples in that stretch are skipped: the answer
// is the one of testing every sample, at a fraction of the cost when the arms are far
// apart (the usual case, bases 1.1 m apart).
//
// The scene of a Kuka problem (arms at their bases, table, blocks, the box an arm
// holds) comes from scene/kuka_scene.h, the definitions `duet check` uses too.
//
// Not thread-safe (ArmCollisionWorld is not); deterministic.
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "duet/geometry/arm_collision.h"
#include "duet/geometry/kuka_arm.h"
#include "duet/planners/config_space.h"

namespace duet::planners {

inline constexpr double kDefaultKukaResolution = 0.02;  ///< radians, joint-space norm

class KukaArmSpace : public ArmSpace {
 public:
  /// Arm `arm` (0 or 1) of `world` (which must outlive the space), holding `held`
  /// (tool frame) or nothing. Throws duet::InputError for an arm index outside
  /// {0, 1} or a resolution that is not > 0.
  KukaArmSpace(const geometry::ArmCollisionWorld& world, int arm, std::optional<geometry::Box3> held = std::nullopt,
               double resolution = kDefaultKukaResolution);
  int dimension() const override { return geometry::kKukaDof; }
  std::pair<State, State> bounds() const override { return {lower_, upper_}; }
  bool stateValid(const State& q) const override;
  bool edgeValid(const State& a, const State& b) const override;

  const geometry::ArmCollisionWorld& world() const { return world_; }
  int armIndex() const { return arm_; }
  const std::optional<geometry::Box3>& held() const { return held_; }
  double resolution() const { return resolution_; }

 private:
  const geometry::ArmCollisionWorld& world_;
  int arm_;
  std::optional<geometry::Box3> held_;
  double resolution_;
  State lower_, upper_;
};

class KukaPairSpace : public ArmPairSpace {
 public:
  /// arm0 must be arm 0 and arm1 arm 1 of the same world; both must outlive this
  /// object. The distance bound is compared with the world's clearance
  /// (ArmCollisionWorld::options()). Throws duet::InputError for the wrong arms.
  KukaPairSpace(const KukaArmSpace& arm0, const KukaArmSpace& arm1);
  const ArmSpace& arm(int k) const override;
  bool pairStateValid(const State& q0, const State& q1) const override;
  bool pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const override;

 private:
  /// Lower bound on the distance between the arms at (q0, q1) (header comment).
  double distanceBound(const State& q0, const State& q1) const;

  const KukaArmSpace& arm0_;
  const KukaArmSpace& arm1_;
  double resolution_;
  double clearance_;  ///< the world's clearance, metres
  std::array<double, 2> rho_{0.0, 0.0};  ///< metres per radian of |dq|_1
};

}  // namespace duet::planners
