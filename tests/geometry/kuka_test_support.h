#pragma once
// Helpers shared by the Kuka geometry tests: a seeded generator (splitmix64, whose
// output is fixed by its definition, unlike std:: distributions), random joint
// vectors within the limits and rigid transforms.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "duet/geometry/kuka_arm.h"

namespace duet::geometry::test {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
  }

 private:
  std::uint64_t state_;
};

inline constexpr double kPi = std::numbers::pi;
inline double deg(double d) { return d * kPi / 180.0; }

/// The LBR iiwa 14 limits written out again (degrees), independent of the library.
inline Eigen::VectorXd limitsRadians() {
  Eigen::VectorXd l(7);
  l << deg(170), deg(120), deg(170), deg(120), deg(170), deg(120), deg(175);
  return l;
}

inline Eigen::VectorXd randomJoints(Rng& rng, double fraction = 1.0) {
  const Eigen::VectorXd l = limitsRadians();
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i) q[i] = rng.uniform(-fraction * l[i], fraction * l[i]);
  return q;
}

inline Eigen::Isometry3d randomRigid(Rng& rng) {
  Eigen::Quaterniond r(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  r.normalize();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r.toRotationMatrix();
  t.translation() = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return t;
}

/// World <- base of an arm at (x, y) on the floor plane z = 0, turned by `yaw` about z.
inline Eigen::Isometry3d planarBase(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, 0.0));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

}  // namespace duet::geometry::test
