#include "duet/planners/kuka_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "duet/base/error.h"
#include "segment_distance.h"

namespace duet::planners {

KukaArmSpace::KukaArmSpace(const geometry::ArmCollisionWorld& world, int arm,
                           std::optional<geometry::Box3> held, double resolution)
    : world_(world),
      arm_(arm),
      held_(std::move(held)),
      resolution_(resolution),
      lower_(geometry::KukaArm::lowerLimits()),
      upper_(geometry::KukaArm::upperLimits()) {
  if (arm != 0 && arm != 1)
    throw duet::InputError("KukaArmSpace: arm must be 0 or 1, got " + std::to_string(arm));
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw duet::InputError("KukaArmSpace: resolution must be > 0 (radians)");
}

bool KukaArmSpace::stateValid(const State& q) const {
  // Limits with a round-off allowance: a + u (b - a) at u = 1 may miss b by an ulp, and
  // grasps found by the IK may lie exactly on a limit.
  constexpr double kLimitSlack = 1e-12;
  if (q.size() != geometry::kKukaDof) return false;
  if ((q.array() < lower_.array() - kLimitSlack).any() || (q.array() > upper_.array() + kLimitSlack).any())
    return false;
  return world_.armFree(arm_, q, held_);
}

bool KukaArmSpace::edgeValid(const State& a, const State& b) const {
  return checkedEdge(*this, a, b, resolution_);
}

namespace {

// The arm's capsules at q, the held box as its circumscribed sphere (a capsule of zero length).
std::vector<geometry::Capsule> boundingShapes(const geometry::KukaArm& arm, const State& q,
                                              const std::optional<geometry::Box3>& held) {
  std::vector<geometry::Capsule> caps = arm.linkCapsules(q);
  if (held) {
    const Eigen::Vector3d c = arm.tool(q) * held->pose.translation();
    caps.push_back({c, c, held->half_extents.norm()});
  }
  return caps;
}

// Bound on the distance of any point of the arm (and held box) from any of its joint
// axes (kuka_space.h): chain length at q = 0 plus the widest radius, with a margin.
double displacementBound(const geometry::KukaArm& arm, const std::optional<geometry::Box3>& held) {
  const State zero = State::Zero(geometry::kKukaDof);
  const Eigen::Vector3d origin = arm.base().translation();
  double reach = (arm.tool(zero).translation() - origin).norm();
  double widest = 0.0;
  for (const geometry::Capsule& c : arm.linkCapsules(zero)) {
    reach = std::max({reach, (c.a - origin).norm(), (c.b - origin).norm()});
    widest = std::max(widest, c.radius);
  }
  if (held) widest = std::max(widest, held->pose.translation().norm() + held->half_extents.norm());
  return 1.1 * (reach + widest) + 0.05;
}

constexpr double kBoundSlack = 1e-6;  // metres: round-off allowance of the distance bound

}  // namespace

KukaPairSpace::KukaPairSpace(const KukaArmSpace& arm0, const KukaArmSpace& arm1)
    : arm0_(arm0),
      arm1_(arm1),
      resolution_(std::min(arm0.resolution(), arm1.resolution())),
      clearance_(arm0.world().options().clearance) {
  if (arm0.armIndex() != 0 || arm1.armIndex() != 1)
    throw duet::InputError("KukaPairSpace: expects the spaces of arm 0 and arm 1, in this order");
  if (&arm0.world() != &arm1.world())
    throw duet::InputError("KukaPairSpace: the arm spaces use different worlds");
  rho_[0] = displacementBound(arm0.world().arm(0), arm0.held());
  rho_[1] = displacementBound(arm1.world().arm(1), arm1.held());
}

const ArmSpace& KukaPairSpace::arm(int k) const {
  if (k == 0) return arm0_;
  return arm1_;
}

double KukaPairSpace::distanceBound(const State& q0, const State& q1) const {
  const geometry::ArmCollisionWorld& world = arm0_.world();
  const std::vector<geometry::Capsule> s0 = boundingShapes(world.arm(0), q0, arm0_.held());
  const std::vector<geometry::Capsule> s1 = boundingShapes(world.arm(1), q1, arm1_.held());
  double d = std::numeric_limits<double>::infinity();
  for (const geometry::Capsule& a : s0)
    for (const geometry::Capsule& b : s1)
      d = std::min(d, detail::segmentDistance3(a.a, a.b, b.a, b.b) - a.radius - b.radius);
  return d - kBoundSlack;
}

bool KukaPairSpace::pairStateValid(const State& q0, const State& q1) const {
  if (distanceBound(q0, q1) > clearance_) return true;
  return arm0_.world().pairFree(q0, q1, arm0_.held(), arm1_.held());
}

bool KukaPairSpace::pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const {
  const State d0 = b0 - a0, d1 = b1 - a1;
  const double longest = std::max(d0.norm(), d1.norm());
  const auto steps = static_cast<long>(std::ceil(longest / resolution_));
  // Largest displacement of any point of either arm per unit of u.
  const double sweep = rho_[0] * d0.lpNorm<1>() + rho_[1] * d1.lpNorm<1>();
  const geometry::ArmCollisionWorld& world = arm0_.world();
  for (long i = 0; i <= steps;) {
    const double u = steps == 0 ? 0.0 : static_cast<double>(i) / static_cast<double>(steps);
    const State q0 = a0 + u * d0, q1 = a1 + u * d1;
    const double gap = distanceBound(q0, q1) - clearance_;
    if (gap > 0.0) {
      // Free on [u, u + gap / sweep]: continue with the first sample beyond.
      if (sweep <= 0.0) return true;
      const double until = u + gap / sweep;
      if (until >= 1.0) return true;
      i = std::max(i + 1, static_cast<long>(std::floor(until * static_cast<double>(steps))) + 1);
      continue;
    }
    if (!world.pairFree(q0, q1, arm0_.held(), arm1_.held())) return false;
    ++i;
  }
  return true;
}

}  // namespace duet::planners
