// duet — plans and their cost (DESIGN §1; paper Eqs. 2-4).
//
// A plan is an ordered list of m transfers w_1..w_m. Transfer w_i gives each arm an
// object or kIdle (NO_ACT: the arm waits at its home during that transfer). Transits
// are implied: the full operation sequence has 2m+1 operations
//
//     op 0        op 1   op 2        op 3          op 2m-1  op 2m
//     transit_0, w_1,   transit_1,  w_2,   ...,    w_m,     transit_m
//
// Operation 2i (i = 0..m) is the transit that brings each arm from where operation
// 2i-1 left it (home for i = 0) to where transfer i+1 needs it (home after the last
// transfer). Operation 2i+1 is transfer w_{i+1}. An arm is "at" the start of its
// object before its transfer and at its goal after it; an idle arm is at its home
// during its idle transfer, so it transits home before it and away from home after.
// A plan with no transfers has no operations at all (zero objects: empty plan).
//
// Cost (paper Eq. 4 with pick/drop and the home moves made explicit):
//
//     cost(op)   = max_{k in {0,1}} ( per_unit * L_k(op) + pick_drop * p_k(op) )
//     cost(plan) = sum over all 2m+1 operations of cost(op)
//
// where L_k(op) is the configuration-space arc length of arm k's path in op and
// p_k(op) is 1 when arm k transfers an object in op (a transfer with an object)
// and 0 otherwise. The lengths come from a motion planner (or straightLineLengths
// below); core does not plan motions.
//
// Plan spaces. kPaired is the space of the paper: every transfer moves two objects,
// except one transfer with one idle arm when n is odd. kGeneral also allows
// transfers with one idle arm anywhere (needed when objects are reachable by one
// arm only, paper Fig. 10). A transfer with both arms idle belongs to no space.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "duet/base/enum_names.h"
#include "duet/core/model.h"

namespace duet::core {

/// The "object" of an arm that does not transfer anything (NO_ACT).
inline constexpr int kIdle = -1;

/// One synchronous transfer: object index per arm (kIdle for NO_ACT).
struct Transfer {
  std::array<int, kNumArms> object{kIdle, kIdle};
  bool idle(int arm) const { return object[static_cast<std::size_t>(arm)] == kIdle; }
  friend bool operator==(const Transfer&, const Transfer&) = default;
};

/// An ordered list of transfers; the transits between them are implied.
struct Plan {
  std::vector<Transfer> transfers;
  /// 2m+1 for m > 0 transfers, 0 for the empty plan.
  int numOperations() const { return transfers.empty() ? 0 : 2 * static_cast<int>(transfers.size()) + 1; }
};

/// Which set of plans a method searched. Only appended to.
enum class PlanSpace {
  kPaired,   ///< paired transfers only, one half-idle transfer when n is odd
  kGeneral,  ///< transfers with one idle arm allowed anywhere
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(PlanSpace) {
  return duet::EnumNames<PlanSpace, 2>{{{PlanSpace::kPaired, "paired"}, {PlanSpace::kGeneral, "general"}}};
}

enum class OperationKind { kTransit, kTransfer };
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(OperationKind) {
  return duet::EnumNames<OperationKind, 2>{{{OperationKind::kTransit, "transit"}, {OperationKind::kTransfer, "transfer"}}};
}
/// Kind of operation `op` of a plan: even indices are transits, odd ones transfers.
inline OperationKind operationKindAt(int op) { return op % 2 == 0 ? OperationKind::kTransit : OperationKind::kTransfer; }

/// Where arm `arm` is at the start (`from`) and at the end (`to`) of operation `op`
/// of `plan` (0 <= op < plan.numOperations()), following the rules in the header
/// comment. Throws ModelError for an index out of range.
struct ArmEndpoints {
  Pose from;
  Pose to;
};
ArmEndpoints armEndpoints(const Problem& problem, const Plan& plan, int op, int arm);

/// The first reason why `plan` is not a complete plan of `space` for `problem`, or
/// nullopt when it is one: object indices in range, every object transferred exactly
/// once, each by an arm that reaches it, no transfer with both arms idle, and the
/// idle-transfer restriction of kPaired.
std::optional<std::string> planDefect(const Problem& problem, const Plan& plan, PlanSpace space);

/// Per-operation arc lengths of both arms: lengths[op][arm], metres.
using OperationLengths = std::array<double, kNumArms>;

/// per_unit * arc_length + pick_drop * picks: one arm's cost in one operation.
double armOperationCost(const Costs& costs, double arc_length, int picks);

/// Cost of each operation and their sum (the plan's cost).
struct PlanCost {
  std::vector<double> operation;  ///< cost(op) for op = 0..2m
  double total = 0.0;             ///< sum of `operation`
};

/// Cost of `plan` (paper Eq. 4, see the header comment) given the arc lengths of
/// both arms in every operation; lengths.size() must be plan.numOperations()
/// (ModelError otherwise). O(m).
PlanCost planCost(const Costs& costs, const Plan& plan, const std::vector<OperationLengths>& lengths);

/// The straight-line arc lengths of every operation: |to - from| in the pose plane
/// for each arm (armEndpoints). Exact for the picker domain when the straight
/// segments are feasible (no obstacles in the way, no arm interaction); an
/// admissible (never larger) estimate of any planner's lengths otherwise.
std::vector<OperationLengths> straightLineLengths(const Problem& problem, const Plan& plan);

}  // namespace duet::core
