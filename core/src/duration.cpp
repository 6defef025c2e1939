#include "duet/core/duration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "duet/core/errors.h"

namespace duet::core {
namespace {

// Configuration of a path at time t (held before its first and after its last
// waypoint; linear in between; the later waypoint at equal times).
std::vector<double> configAt(const std::vector<Waypoint>& p, double t) {
  if (t <= p.front().t) return p.front().q;
  if (t >= p.back().t) return p.back().q;
  const auto it =
      std::upper_bound(p.begin(), p.end(), t, [](double v, const Waypoint& w) { return v < w.t; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  std::vector<double> q(a.q.size());
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  for (std::size_t d = 0; d < q.size() && d < b.q.size(); ++d) q[d] = a.q[d] + u * (b.q[d] - a.q[d]);
  return q;
}

}  // namespace

double armMotionTime(const Problem& problem, int arm, const std::vector<double>& a,
                     const std::vector<double>& b) {
  if (arm < 0 || arm >= static_cast<int>(problem.arms.size()))
    throw ModelError("armMotionTime: arm out of range");
  const Arm& am = problem.arms[static_cast<std::size_t>(arm)];
  const std::size_t dim = problem.domain == Domain::kKuka ? static_cast<std::size_t>(kKukaJoints) : 2;
  if (a.size() != dim || b.size() != dim) {
    throw ModelError("armMotionTime: configurations of " + std::to_string(a.size()) + " and " +
                     std::to_string(b.size()) + " values, expected " + std::to_string(dim));
  }
  if (problem.domain == Domain::kPicker) return std::hypot(b[0] - a[0], b[1] - a[1]) / am.max_speed;
  double t = 0.0;
  for (std::size_t j = 0; j < dim; ++j) t = std::max(t, std::abs(b[j] - a[j]) / am.joint_speed[j]);
  return t;
}

double armPathTime(const Problem& problem, int arm, const std::vector<Waypoint>& path) {
  double t = 0.0;
  for (std::size_t j = 1; j < path.size(); ++j) t += armMotionTime(problem, arm, path[j - 1].q, path[j].q);
  return t;
}

double operationDuration(const Problem& problem, const Operation& op) {
  std::vector<double> times;
  for (const ArmMotion& m : op.arms) {
    for (const Waypoint& w : m.path) times.push_back(w.t);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  double total = 0.0;
  for (std::size_t s = 0; s + 1 < times.size(); ++s) {
    double piece = 0.0;
    for (int k = 0; k < kNumArms; ++k) {
      const auto& path = op.arms[static_cast<std::size_t>(k)].path;
      if (path.empty()) continue;
      piece =
          std::max(piece, armMotionTime(problem, k, configAt(path, times[s]), configAt(path, times[s + 1])));
    }
    total += piece;
  }
  return total;
}

double synchronousDuration(const Problem& problem, const Solution& solution) {
  double total = 0.0;
  for (const Operation& op : solution.operations) {
    total += operationDuration(problem, op);
    if (op.kind == OperationKind::kTransfer) total += 2.0 * problem.timing.dwell;
  }
  return total;
}

}  // namespace duet::core
