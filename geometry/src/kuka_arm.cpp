// Forward kinematics and link capsules of the KUKA LBR iiwa 14 R820 (kuka_arm.h).
#include "duet/geometry/kuka_arm.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "detail/rigid_transform.h"
#include "duet/geometry/polygon.h"  // GeometryError

namespace duet::geometry {

namespace {

// Joint limits, degrees.
constexpr std::array<double, kKukaDof> kLimitDegrees = {170, 120, 170, 120, 170, 120, 175};

constexpr double degrees(double d) { return d * std::numbers::pi / 180.0; }

void checkJoints(const Eigen::VectorXd& q, const char* what) {
  if (q.size() != kKukaDof) {
    throw GeometryError(std::string("geometry: ") + what + ": need 7 joint angles, got " +
                        std::to_string(q.size()));
  }
  for (int i = 0; i < kKukaDof; ++i) {
    if (!std::isfinite(q[i])) {
      std::ostringstream os;
      os << "geometry: " << what << ": joint " << (i + 1) << " is not finite (value " << q[i] << ")";
      throw GeometryError(os.str());
    }
  }
}

}  // namespace

KukaArm::KukaArm(const Eigen::Isometry3d& base, const Options& options) : base_(base), options_(options) {
  if (!detail::isRigidTransform(base)) {
    throw GeometryError(
        "geometry: KukaArm: the base transform must be finite and rigid (orthonormal rotation)");
  }
  auto bad = [](const char* field, double value, const char* need) {
    std::ostringstream os;
    os << "geometry: KukaArm: options." << field << " must be " << need << " (value " << value << ")";
    throw GeometryError(os.str());
  };
  if (!(std::isfinite(options.tool_length) && options.tool_length > 0.0)) {
    bad("tool_length", options.tool_length, "finite and > 0");
  }
  if (!(std::isfinite(options.link_radius) && options.link_radius >= 0.0)) {
    bad("link_radius", options.link_radius, "finite and >= 0");
  }
  if (!(std::isfinite(options.tool_radius) && options.tool_radius >= 0.0)) {
    bad("tool_radius", options.tool_radius, "finite and >= 0");
  }
}

Eigen::VectorXd KukaArm::lowerLimits() {
  Eigen::VectorXd lo(kKukaDof);
  for (int i = 0; i < kKukaDof; ++i) lo[i] = -degrees(kLimitDegrees[i]);
  return lo;
}

Eigen::VectorXd KukaArm::upperLimits() {
  Eigen::VectorXd hi(kKukaDof);
  for (int i = 0; i < kKukaDof; ++i) hi[i] = degrees(kLimitDegrees[i]);
  return hi;
}

bool KukaArm::withinLimits(const Eigen::VectorXd& q) {
  if (q.size() != kKukaDof) return false;
  for (int i = 0; i < kKukaDof; ++i) {
    const double limit = degrees(kLimitDegrees[i]);
    if (!(q[i] >= -limit && q[i] <= limit)) return false;  // also false for NaN
  }
  return true;
}

std::array<Eigen::Isometry3d, 9> KukaArm::frames(const Eigen::VectorXd& q) const {
  checkJoints(q, "KukaArm::frames");
  // Joints 1, 3, 5, 7 turn about their local z axis, joints 2, 4, 6 about local y;
  // the translation before each pitch joint is the link below it.
  static constexpr std::array<double, kKukaDof> kOffsetBefore = {
      0.0, kKukaBaseToShoulder, 0.0, kKukaShoulderToElbow, 0.0, kKukaElbowToWrist, 0.0};
  std::array<Eigen::Isometry3d, 9> f;
  Eigen::Isometry3d t = base_;
  for (int i = 0; i < kKukaDof; ++i) {
    if (kOffsetBefore[i] != 0.0) t.translate(Eigen::Vector3d(0.0, 0.0, kOffsetBefore[i]));
    const Eigen::Vector3d axis = (i % 2 == 0) ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    t.rotate(Eigen::AngleAxisd(q[i], axis));
    f[i] = t;
  }
  t.translate(Eigen::Vector3d(0.0, 0.0, kKukaWristToFlange));
  f[7] = t;
  t.translate(Eigen::Vector3d(0.0, 0.0, options_.tool_length));
  f[8] = t;
  return f;
}

Eigen::Isometry3d KukaArm::tool(const Eigen::VectorXd& q) const { return frames(q)[8]; }

std::vector<Capsule> KukaArm::linkCapsules(const Eigen::VectorXd& q) const { return linkCapsules(frames(q)); }

std::vector<Capsule> KukaArm::linkCapsules(const std::array<Eigen::Isometry3d, 9>& f) const {
  const double r = options_.link_radius;
  const Eigen::Vector3d flange = f[7].translation();
  const Eigen::Vector3d tool_axis = f[7].linear().col(2);
  const double tool_segment = std::max(0.0, options_.tool_length - options_.tool_radius);
  return {
      Capsule{f[0].translation(), f[1].translation(), r},  // base column: base origin -> shoulder
      Capsule{f[1].translation(), f[3].translation(), r},  // upper arm: shoulder -> elbow
      Capsule{f[3].translation(), f[5].translation(), r},  // forearm: elbow -> wrist centre
      Capsule{f[5].translation(), flange, r},              // wrist: wrist centre -> flange
      Capsule{flange, flange + tool_segment * tool_axis, options_.tool_radius},  // tool
  };
}

}  // namespace duet::geometry
