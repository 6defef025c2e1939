#include "duet/core/solution.h"

#include <algorithm>

#include <cmath>

#include "duet/core/errors.h"

namespace duet::core {

double arcLength(const std::vector<Waypoint>& path) {
  double total = 0.0;
  for (std::size_t j = 1; j < path.size(); ++j) {
    const auto& a = path[j - 1].q;
    const auto& b = path[j].q;
    double s = 0.0;
    for (std::size_t d = 0; d < a.size() && d < b.size(); ++d) s += (b[d] - a[d]) * (b[d] - a[d]);
    total += std::sqrt(s);
  }
  return total;
}

Plan planOf(const Solution& solution) {
  Plan plan;
  for (const Operation& op : solution.operations) {
    if (op.kind != OperationKind::kTransfer) continue;
    Transfer t;
    for (int arm = 0; arm < kNumArms; ++arm) {
      t.object[static_cast<std::size_t>(arm)] = op.arms[static_cast<std::size_t>(arm)].object;
    }
    plan.transfers.push_back(t);
  }
  return plan;
}

Solution straightLineSolution(const Problem& problem, const Plan& plan, PlanSpace space, std::string method,
                              const StraightLineOptions& options) {
  if (!(options.speed > 0.0) || !std::isfinite(options.speed)) {
    throw ModelError("straightLineSolution: speed must be positive and finite, got " + std::to_string(options.speed));
  }
  if (auto defect = planDefect(problem, plan, space)) throw ModelError("straightLineSolution: " + *defect);
  const std::vector<OperationLengths> lengths = straightLineLengths(problem, plan);
  const PlanCost cost = planCost(problem.cost, plan, lengths);
  Solution s;
  s.method = std::move(method);
  s.space = space;
  s.status = SolveStatus::kSolved;
  s.cost = cost.total;
  for (int op = 0; op < plan.numOperations(); ++op) {
    Operation o;
    o.kind = operationKindAt(op);
    o.cost = cost.operation[static_cast<std::size_t>(op)];
    for (int arm = 0; arm < kNumArms; ++arm) {
      const ArmEndpoints e = armEndpoints(problem, plan, op, arm);
      ArmMotion& m = o.arms[static_cast<std::size_t>(arm)];
      if (o.kind == OperationKind::kTransfer) m.object = plan.transfers[static_cast<std::size_t>(op / 2)].object[static_cast<std::size_t>(arm)];
      m.path.push_back({0.0, {e.from.x, e.from.y}});
      const double len = lengths[static_cast<std::size_t>(op)][static_cast<std::size_t>(arm)];
      if (len > 0.0) m.path.push_back({len / options.speed, {e.to.x, e.to.y}});
    }
    s.operations.push_back(std::move(o));
  }
  return s;
}

double Schedule::duration() const {
  double d = 0.0;
  for (const auto& arm : arms) {
    for (const auto& path : arm) {
      if (!path.empty()) d = std::max(d, path.back().t);
    }
  }
  return d;
}

}  // namespace duet::core
