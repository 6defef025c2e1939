#include "duet/planners/box_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "duet/base/error.h"

namespace duet::planners {

State ArmSpace::sample(core::Xoshiro256& rng) const {
  const auto [lo, hi] = bounds();
  State q(lo.size());
  for (Eigen::Index i = 0; i < lo.size(); ++i) q[i] = rng.uniform(lo[i], hi[i]);
  return q;
}

bool checkedEdge(const ArmSpace& space, const State& a, const State& b, double resolution) {
  if (!(resolution > 0.0)) throw duet::InputError("checkedEdge: resolution must be > 0");
  const double len = space.distance(a, b);
  const auto steps = static_cast<long>(std::ceil(len / resolution));
  for (long i = 0; i <= steps; ++i) {
    const double u = steps == 0 ? 0.0 : static_cast<double>(i) / static_cast<double>(steps);
    if (!space.stateValid(space.interpolate(a, b, u))) return false;
  }
  return true;
}

BoxArmSpace::BoxArmSpace(State lower, State upper, std::vector<AxisBox> obstacles)
    : lower_(std::move(lower)), upper_(std::move(upper)), obstacles_(std::move(obstacles)) {
  if (lower_.size() == 0 || lower_.size() != upper_.size()) throw duet::InputError("BoxArmSpace: bad bounds");
  for (const AxisBox& b : obstacles_) {
    if (b.lower.size() != lower_.size() || b.upper.size() != lower_.size())
      throw duet::InputError("BoxArmSpace: obstacle dimension differs from the space");
    if ((b.upper.array() < b.lower.array()).any()) throw duet::InputError("BoxArmSpace: empty obstacle box");
  }
}

bool BoxArmSpace::stateValid(const State& q) const {
  if ((q.array() < lower_.array()).any() || (q.array() > upper_.array()).any()) return false;
  for (const AxisBox& b : obstacles_) {
    if ((q.array() >= b.lower.array()).all() && (q.array() <= b.upper.array()).all()) return false;
  }
  return true;
}

bool BoxArmSpace::edgeValid(const State& a, const State& b) const {
  if (!stateValid(a) || !stateValid(b)) return false;
  const State d = b - a;
  for (const AxisBox& box : obstacles_) {
    // Clip u in [0, 1] to the slabs lower_i <= a_i + u d_i <= upper_i.
    double u0 = 0.0, u1 = 1.0;
    bool miss = false;
    for (Eigen::Index i = 0; i < a.size() && !miss; ++i) {
      if (d[i] == 0.0) {
        miss = a[i] < box.lower[i] || a[i] > box.upper[i];
        continue;
      }
      double t0 = (box.lower[i] - a[i]) / d[i];
      double t1 = (box.upper[i] - a[i]) / d[i];
      if (t0 > t1) std::swap(t0, t1);
      u0 = std::max(u0, t0);
      u1 = std::min(u1, t1);
      miss = u0 > u1;
    }
    if (!miss) return false;
  }
  return true;
}

double linearClosestApproach(const State& a0, const State& b0, const State& a1, const State& b1) {
  const State d0 = a0 - a1;
  const State w = (b0 - a0) - (b1 - a1);
  const double ww = w.squaredNorm();
  double u = 0.0;
  if (ww > 0.0) u = std::clamp(-d0.dot(w) / ww, 0.0, 1.0);
  return (d0 + u * w).norm();
}

BoxPairSpace::BoxPairSpace(const ArmSpace& arm0, const ArmSpace& arm1, double separation)
    : arm0_(arm0), arm1_(arm1), separation_(separation) {
  if (!(separation >= 0.0)) throw duet::InputError("BoxPairSpace: separation must be >= 0");
}

bool BoxPairSpace::pairStateValid(const State& q0, const State& q1) const { return (q0 - q1).norm() >= separation_; }

bool BoxPairSpace::pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const {
  return linearClosestApproach(a0, b0, a1, b1) >= separation_;
}

}  // namespace duet::planners
