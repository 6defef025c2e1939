#include "duet/core/plan.h"

#include <algorithm>
#include <cmath>

#include "duet/core/errors.h"

namespace duet::core {

namespace {

void checkIndices(const Problem& problem, const Plan& plan) {
  if (problem.arms.size() != static_cast<std::size_t>(kNumArms)) {
    throw ModelError("plan: the problem must have exactly 2 arms, it has " + std::to_string(problem.arms.size()));
  }
  for (std::size_t i = 0; i < plan.transfers.size(); ++i) {
    for (int o : plan.transfers[i].object) {
      if (o != kIdle && (o < 0 || o >= problem.numObjects())) {
        throw ModelError("plan: transfer " + std::to_string(i) + " names object index " + std::to_string(o) +
                         " of " + std::to_string(problem.numObjects()));
      }
    }
  }
}

// Where arm `arm` stands after transfer `i` (and before it for `before`).
Pose standAt(const Problem& problem, const Transfer& t, int arm, bool before) {
  const int o = t.object[static_cast<std::size_t>(arm)];
  if (o == kIdle) return problem.arms[static_cast<std::size_t>(arm)].home;
  const Object& obj = problem.objects[static_cast<std::size_t>(o)];
  return before ? obj.start : obj.goal;
}

}  // namespace

ArmEndpoints armEndpoints(const Problem& problem, const Plan& plan, int op, int arm) {
  checkIndices(problem, plan);
  if (op < 0 || op >= plan.numOperations() || arm < 0 || arm >= kNumArms) {
    throw ModelError("armEndpoints: operation " + std::to_string(op) + " / arm " + std::to_string(arm) +
                     " out of range (plan has " + std::to_string(plan.numOperations()) + " operations)");
  }
  const Pose& home = problem.arms[static_cast<std::size_t>(arm)].home;
  const auto m = static_cast<int>(plan.transfers.size());
  if (op % 2 == 1) {
    const Transfer& t = plan.transfers[static_cast<std::size_t>(op / 2)];
    return {standAt(problem, t, arm, true), standAt(problem, t, arm, false)};
  }
  const int i = op / 2;  // transit i joins transfer i-1 (0-based) and transfer i
  const Pose from = i == 0 ? home : standAt(problem, plan.transfers[static_cast<std::size_t>(i - 1)], arm, false);
  const Pose to = i == m ? home : standAt(problem, plan.transfers[static_cast<std::size_t>(i)], arm, true);
  return {from, to};
}

std::optional<std::string> planDefect(const Problem& problem, const Plan& plan, PlanSpace space) {
  checkIndices(problem, plan);
  const int n = problem.numObjects();
  std::vector<int> moved(static_cast<std::size_t>(n), -1);
  int half_idle = 0;
  for (std::size_t i = 0; i < plan.transfers.size(); ++i) {
    const Transfer& t = plan.transfers[i];
    if (t.idle(0) && t.idle(1)) return "transfer " + std::to_string(i) + " has both arms idle";
    if (t.idle(0) || t.idle(1)) ++half_idle;
    for (int arm = 0; arm < kNumArms; ++arm) {
      const int o = t.object[static_cast<std::size_t>(arm)];
      if (o == kIdle) continue;
      const std::string& name = problem.objects[static_cast<std::size_t>(o)].name;
      if (moved[static_cast<std::size_t>(o)] >= 0) {
        return "object '" + name + "' is transferred twice (transfers " +
               std::to_string(moved[static_cast<std::size_t>(o)]) + " and " + std::to_string(i) + ")";
      }
      moved[static_cast<std::size_t>(o)] = static_cast<int>(i);
      if (!problem.reaches(arm, o)) {
        return "object '" + name + "' is transferred by arm '" + problem.arms[static_cast<std::size_t>(arm)].name +
               "', which does not reach it";
      }
    }
  }
  for (int o = 0; o < n; ++o) {
    if (moved[static_cast<std::size_t>(o)] < 0) {
      return "object '" + problem.objects[static_cast<std::size_t>(o)].name + "' is never transferred";
    }
  }
  if (space == PlanSpace::kPaired && half_idle > n % 2) {
    return "the paired space allows " + std::to_string(n % 2) + " transfer(s) with an idle arm for " +
           std::to_string(n) + " objects, the plan has " + std::to_string(half_idle);
  }
  return std::nullopt;
}

double armOperationCost(const Costs& costs, double arc_length, int picks) {
  return costs.per_unit * arc_length + costs.pick_drop * picks;
}

PlanCost planCost(const Costs& costs, const Plan& plan, const std::vector<OperationLengths>& lengths) {
  if (static_cast<int>(lengths.size()) != plan.numOperations()) {
    throw ModelError("planCost: " + std::to_string(lengths.size()) + " operation lengths for a plan of " +
                     std::to_string(plan.numOperations()) + " operations");
  }
  PlanCost result;
  result.operation.reserve(lengths.size());
  for (std::size_t op = 0; op < lengths.size(); ++op) {
    double worst = 0.0;
    for (int arm = 0; arm < kNumArms; ++arm) {
      const bool carries = op % 2 == 1 && !plan.transfers[op / 2].idle(arm);
      worst = std::max(worst, armOperationCost(costs, lengths[op][static_cast<std::size_t>(arm)], carries ? 1 : 0));
    }
    result.operation.push_back(worst);
    result.total += worst;
  }
  return result;
}

std::vector<OperationLengths> straightLineLengths(const Problem& problem, const Plan& plan) {
  std::vector<OperationLengths> lengths(static_cast<std::size_t>(plan.numOperations()));
  for (int op = 0; op < plan.numOperations(); ++op) {
    for (int arm = 0; arm < kNumArms; ++arm) {
      const ArmEndpoints e = armEndpoints(problem, plan, op, arm);
      lengths[static_cast<std::size_t>(op)][static_cast<std::size_t>(arm)] =
          distance(e.from.planar(), e.to.planar());
    }
  }
  return lengths;
}

}  // namespace duet::core
