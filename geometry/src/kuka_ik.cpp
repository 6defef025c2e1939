// Top-down inverse kinematics of the Kuka arm (kuka_arm.h, topDownIk): local solves
// by NLopt's SLSQP from the seed, from closed-form starts and from random starts.
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "duet/geometry/kuka_arm.h"
#include "duet/geometry/polygon.h"  // GeometryError

namespace duet::geometry {

namespace {

constexpr double kPi = std::numbers::pi;
// Length that turns the orientation error into metres (kuka_arm.h: L).
constexpr double kOrientationLength = 0.1;
constexpr double kOrientationWeight = 0.5 * kOrientationLength * kOrientationLength;

struct Target {
  Eigen::Vector3d point;
  Eigen::Matrix3d rotation;  // columns: tool x, y, z in the world frame
};

struct ObjectiveData {
  const KukaArm* arm;
  const Target* target;
};

// f(q) = |p - p*|^2 + w ||R - R*||_F^2 and its gradient. For a revolute joint i with
// world axis a_i through o_i: dp/dq_i = a_i x (p - o_i) and dR/dq_i = [a_i]x R, so
// d/dq_i ||R - R*||^2 = -2 sum_j (a_i x r_j) . r*_j = -2 a_i . sum_j (r_j x r*_j).
double objective(const std::vector<double>& x, std::vector<double>& grad, void* raw) {
  const auto& data = *static_cast<const ObjectiveData*>(raw);
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x.data(), kKukaDof);
  const std::array<Eigen::Isometry3d, 9> f = data.arm->frames(q);
  const Eigen::Vector3d p = f[8].translation();
  const Eigen::Matrix3d r = f[8].linear();
  const Eigen::Vector3d e = p - data.target->point;
  const double value = e.squaredNorm() + kOrientationWeight * (r - data.target->rotation).squaredNorm();
  if (!grad.empty()) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j) m += r.col(j).cross(data.target->rotation.col(j));
    for (int i = 0; i < kKukaDof; ++i) {
      const Eigen::Vector3d axis = f[i].linear().col(i % 2 == 0 ? 2 : 1);
      grad[i] = 2.0 * e.dot(axis.cross(p - f[i].translation())) - 2.0 * kOrientationWeight * axis.dot(m);
    }
  }
  return value;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  return a;
}

// The certificate: forward kinematics of q meets both tolerances and q is within
// the joint limits.
bool meetsTarget(const KukaArm& arm, const Eigen::VectorXd& q, const Target& target,
                 const IkOptions& options) {
  if (!KukaArm::withinLimits(q)) return false;
  const Eigen::Isometry3d tool = arm.tool(q);
  if ((tool.translation() - target.point).norm() > options.position_tolerance) return false;
  const Eigen::Matrix3d relative = target.rotation.transpose() * tool.linear();
  return Eigen::AngleAxisd(relative).angle() <= options.angle_tolerance;
}

// Closed-form solutions with q3 = q5 = 0 (kuka_arm.h, topDownIk): the arm is then a
// planar 3R chain in the vertical plane of azimuth q1. Angles in the plane are
// measured from base +z towards the plane's horizontal direction u = (cos q1, sin q1, 0).
std::vector<Eigen::VectorXd> closedFormStarts(const KukaArm& arm, const Target& target) {
  std::vector<Eigen::VectorXd> starts;
  const Eigen::Vector3d tool_z = target.rotation.col(2);
  const Eigen::Vector3d wrist_world =
      target.point - (arm.options().tool_length + kKukaWristToFlange) * tool_z;
  const Eigen::Isometry3d to_base = arm.base().inverse();
  const Eigen::Vector3d wrist = to_base * wrist_world;
  const Eigen::Vector3d tool_z_base = to_base.linear() * tool_z;
  const double a = kKukaShoulderToElbow;
  const double b = kKukaElbowToWrist;
  const double azimuth = std::atan2(wrist.y(), wrist.x());
  for (int flip = 0; flip < 2; ++flip) {
    const double q1 = flip == 0 ? azimuth : wrapAngle(azimuth + kPi);
    const Eigen::Vector3d u(std::cos(q1), std::sin(q1), 0.0);
    const double rho = wrist.dot(u);  // horizontal, signed along u
    const double h = wrist.z() - kKukaBaseToShoulder;
    const double c4 = (rho * rho + h * h - a * a - b * b) / (2.0 * a * b);
    if (!(std::abs(c4) <= 1.0 + 1e-12)) continue;  // out of reach (also NaN)
    const double phi = std::atan2(rho, h);
    const double psi = std::atan2(tool_z_base.dot(u), tool_z_base.z());  // flange direction in the plane
    for (const double elbow : {1.0, -1.0}) {
      const double q4 = elbow * std::acos(std::clamp(c4, -1.0, 1.0));
      const double q2 = phi - std::atan2(b * std::sin(q4), a + b * std::cos(q4));
      const double q6 = wrapAngle(psi - q2 - q4);
      Eigen::VectorXd q(kKukaDof);
      q << q1, wrapAngle(q2), 0.0, q4, 0.0, q6, 0.0;
      // Joint 7 turns the tool about its own axis: R = R0 * Rz(q7) with R0 the tool
      // rotation at q7 = 0, so Rz(q7) = R0^T R*.
      const Eigen::Matrix3d m = arm.tool(q).linear().transpose() * target.rotation;
      q[6] = std::atan2(m(1, 0), m(0, 0));
      starts.push_back(std::move(q));
    }
  }
  return starts;
}

// Deterministic random starts: xoshiro256** seeded through splitmix64.
class StartGenerator {
 public:
  explicit StartGenerator(std::uint64_t seed) {
    for (auto& word : state_) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  std::array<std::uint64_t, 4> state_{};
};

void validate(const Eigen::Vector3d& point, double yaw, const Eigen::VectorXd& seed_q,
              const IkOptions& options) {
  auto fail = [](const std::string& message) { throw GeometryError("geometry: topDownIk: " + message); };
  if (!point.allFinite()) fail("the target point is not finite");
  if (!std::isfinite(yaw)) fail("the yaw is not finite");
  if (seed_q.size() != kKukaDof) fail("need 7 seed joint angles, got " + std::to_string(seed_q.size()));
  if (!seed_q.allFinite()) fail("the seed has a non-finite joint angle");
  std::ostringstream os;
  if (!(options.position_tolerance > 0.0 && std::isfinite(options.position_tolerance))) {
    os << "options.position_tolerance must be finite and > 0 (value " << options.position_tolerance << ")";
  } else if (!(options.angle_tolerance > 0.0 && std::isfinite(options.angle_tolerance))) {
    os << "options.angle_tolerance must be finite and > 0 (value " << options.angle_tolerance << ")";
  } else if (options.restarts < 0) {
    os << "options.restarts must be >= 0 (value " << options.restarts << ")";
  } else if (options.max_evaluations <= 0) {
    os << "options.max_evaluations must be > 0 (value " << options.max_evaluations << ")";
  }
  if (!os.str().empty()) fail(os.str());
}

}  // namespace

std::optional<Eigen::VectorXd> topDownIk(const KukaArm& arm, const Eigen::Vector3d& point, double yaw,
                                         const Eigen::VectorXd& seed_q, const IkOptions& options) {
  validate(point, yaw, seed_q, options);
  Target target;
  target.point = point;
  // Tool z straight down, tool x at `yaw` about world z, y = z x x.
  const Eigen::Vector3d x_axis(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d z_axis(0.0, 0.0, -1.0);
  target.rotation.col(0) = x_axis;
  target.rotation.col(1) = z_axis.cross(x_axis);
  target.rotation.col(2) = z_axis;

  const Eigen::VectorXd lo = KukaArm::lowerLimits();
  const Eigen::VectorXd hi = KukaArm::upperLimits();
  ObjectiveData data{&arm, &target};
  nlopt::opt solver(nlopt::LD_SLSQP, kKukaDof);
  solver.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + kKukaDof));
  solver.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + kKukaDof));
  solver.set_min_objective(objective, &data);
  // Stop once both errors are below a tenth of their tolerances: f <= s implies
  // |p - p*| <= sqrt(s) and theta <= about sqrt(s) / L.
  const double stop =
      0.1 * std::min(options.position_tolerance, kOrientationLength * options.angle_tolerance);
  solver.set_stopval(stop * stop);
  solver.set_ftol_rel(1e-12);
  solver.set_xtol_rel(1e-12);
  solver.set_maxeval(options.max_evaluations);

  auto attempt = [&](const Eigen::VectorXd& start) -> std::optional<Eigen::VectorXd> {
    Eigen::VectorXd q = start.cwiseMax(lo).cwiseMin(hi);
    if (meetsTarget(arm, q, target, options)) return q;
    std::vector<double> x(q.data(), q.data() + kKukaDof);
    double value = 0.0;
    try {
      solver.optimize(x, value);
    } catch (const std::runtime_error&) {
      // Round-off limited, or a failed solve: x holds the last point; the
      // certificate below decides.
    }
    q = Eigen::Map<const Eigen::VectorXd>(x.data(), kKukaDof);
    if (meetsTarget(arm, q, target, options)) return q;
    return std::nullopt;
  };

  if (auto q = attempt(seed_q)) return q;
  if (options.closed_form_starts) {
    std::vector<Eigen::VectorXd> starts = closedFormStarts(arm, target);
    std::stable_sort(starts.begin(), starts.end(), [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
      return (u - seed_q).squaredNorm() < (v - seed_q).squaredNorm();
    });
    for (const Eigen::VectorXd& start : starts) {
      if (auto q = attempt(start)) return q;
    }
  }
  StartGenerator random(options.seed);
  Eigen::VectorXd start(kKukaDof);
  for (int r = 0; r < options.restarts; ++r) {
    for (int i = 0; i < kKukaDof; ++i) start[i] = lo[i] + (hi[i] - lo[i]) * random.uniform();
    if (auto q = attempt(start)) return q;
  }
  return std::nullopt;
}

std::vector<Eigen::VectorXd> topDownIkSwivel(const KukaArm& arm, const Eigen::Vector3d& point, double yaw,
                                             double swivel, const Eigen::VectorXd& near,
                                             const IkOptions& options) {
  validate(point, yaw, near, options);
  if (!std::isfinite(swivel)) throw GeometryError("geometry: topDownIkSwivel: the swivel is not finite");
  const Eigen::Vector3d x_axis(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d z_axis(0.0, 0.0, -1.0);
  Target target;
  target.point = point;
  target.rotation.col(0) = x_axis;
  target.rotation.col(1) = z_axis.cross(x_axis);
  target.rotation.col(2) = z_axis;
  const Eigen::Isometry3d to_base = arm.base().inverse();
  const Eigen::Matrix3d r_target = to_base.linear() * target.rotation;  // base frame
  const Eigen::Vector3d wrist =
      to_base * (point - (arm.options().tool_length + kKukaWristToFlange) * target.rotation.col(2));
  const Eigen::Vector3d shoulder(0.0, 0.0, kKukaBaseToShoulder);
  const double a = kKukaShoulderToElbow;
  const double b = kKukaElbowToWrist;
  const Eigen::Vector3d v = wrist - shoulder;
  const double len = v.norm();
  std::vector<Eigen::VectorXd> out;
  if (!(len > 1e-9) || len > a + b || len < std::abs(a - b)) return out;
  const Eigen::Vector3d vh = v / len;
  const double along = (a * a - b * b + len * len) / (2.0 * len);  // S to the circle's centre
  const double radius = std::sqrt(std::max(0.0, a * a - along * along));
  Eigen::Vector3d n0 = Eigen::Vector3d::UnitZ() - vh.z() * vh;
  if (n0.norm() < 1e-9) n0 = Eigen::Vector3d::UnitX() - vh.x() * vh;
  n0.normalize();
  const Eigen::Vector3d n1 = vh.cross(n0);
  const Eigen::Vector3d elbow =
      shoulder + along * vh + radius * (std::cos(swivel) * n0 + std::sin(swivel) * n1);
  const Eigen::Vector3d u = (elbow - shoulder) / a;
  const Eigen::Vector3d f = (wrist - elbow) / b;
  auto rz = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix(); };
  auto ry = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()).toRotationMatrix(); };
  for (const double s2 : {1.0, -1.0}) {
    const double q2 = s2 * std::acos(std::clamp(u.z(), -1.0, 1.0));
    const double q1 = std::abs(std::sin(q2)) < 1e-12 ? 0.0 : std::atan2(s2 * u.y(), s2 * u.x());
    const Eigen::Matrix3d r2 = rz(q1) * ry(q2);
    const Eigen::Vector3d fl = r2.transpose() * f;  // = Rz(q3) Ry(q4) e_z
    for (const double s4 : {1.0, -1.0}) {
      const double q4 = s4 * std::acos(std::clamp(fl.z(), -1.0, 1.0));
      const double q3 = std::abs(std::sin(q4)) < 1e-12 ? 0.0 : std::atan2(s4 * fl.y(), s4 * fl.x());
      const Eigen::Matrix3d m = (r2 * rz(q3) * ry(q4)).transpose() * r_target;  // = Rz(q5) Ry(q6) Rz(q7)
      for (const double s6 : {1.0, -1.0}) {
        const double q6 = s6 * std::acos(std::clamp(m(2, 2), -1.0, 1.0));
        double q5 = 0.0, q7 = 0.0;
        if (std::abs(std::sin(q6)) < 1e-12) {
          q7 = std::atan2(m(1, 0), m(0, 0));  // q5 + q7 (or q5 - q7) only: put it in q7
        } else {
          q5 = std::atan2(s6 * m(1, 2), s6 * m(0, 2));
          q7 = std::atan2(s6 * m(2, 1), -s6 * m(2, 0));
        }
        Eigen::VectorXd q(kKukaDof);
        q << q1, q2, q3, q4, q5, q6, q7;
        if (!meetsTarget(arm, q, target, options)) continue;
        bool duplicate = false;
        for (const Eigen::VectorXd& p : out) duplicate = duplicate || (p - q).norm() < 1e-9;
        if (!duplicate) out.push_back(std::move(q));
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [&](const Eigen::VectorXd& p, const Eigen::VectorXd& q) {
    return (p - near).squaredNorm() < (q - near).squaredNorm();
  });
  return out;
}

}  // namespace duet::geometry
