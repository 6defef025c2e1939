// duet — a certified lower bound on the optimum of a rearrangement plan space, and an
// exact best-first search that uses it (paper Eq. 4; Sections IV and V).
//
// The problem. A plan of a space (plan.h) is a sequence of transfers w_1..w_m, each
// object carried exactly once, with cost (Eq. 4, home moves explicit)
//     cost(P) = sum_i t(w_i) + sum_{i=0..m} d(w_i, w_{i+1}),   w_0 = w_{m+1} = S,
// where t(w) = cost(T(w)) and d(u, v) = cost(M(u -> v)) are read from a MotionCosts
// (+infinity: impossible, blocked or failed). Because an idle arm waits at its home,
// d(u, v) depends on u and v only, so the plans are the paths S -> ... -> S in the
// graph whose vertices are the usable transfers and whose arcs join transfers with no
// object in common.
//
// The relaxation (a q-path / Lagrangian bound). Let s(w) in {1, 2} be the number of
// objects w carries. A "q-path" is a walk S -> v_1 -> ... -> v_k -> S along the arcs
// above (consecutive transfers disjoint) with sum_j s(v_j) = n, obeying the idle rule
// of the space: in the paired space an idle transfer may follow only when the number
// of objects still to carry is odd (this forces exactly n mod 2 idle transfers, as in
// the exhaustive search); in the general space idle transfers are always allowed. A
// q-path need not carry every object once: it may repeat an object (not in two
// consecutive transfers) and skip another. Every plan of the space is a q-path. For any
// multipliers lambda in R^n define the penalised transfer cost t_lambda(w) = t(w) -
// sum_{o in w} lambda_o. For a plan P each object appears exactly once, so
//     cost(P) = sum_o lambda_o + [ sum_i t_lambda(w_i) + sum_i d(w_i, w_{i+1}) ]
//             >= sum_o lambda_o + min over q-paths Q of cost_lambda(Q)  =:  L(lambda).
// L(lambda) is therefore a lower bound on the optimum of the space, for every lambda
// (Lagrangian relaxation of the constraints "object o is carried once"). The inner
// minimum is a shortest path by dynamic programming over (objects still to carry r,
// last transfer u):
//     B_lambda(0, u) = d(u, S),
//     B_lambda(r, u) = min over allowed v disjoint from u with s(v) <= r of
//                      d(u, v) + t_lambda(v) + B_lambda(r - s(v), v),
// L(lambda) = sum_o lambda_o + B_lambda(n, S); O(n T^2) time for T usable transfers.
// lambda is improved by subgradient ascent (Polyak steps towards an upper bound, the
// subgradient being 1 - (times o appears in the minimising q-path)); when the
// minimising q-path carries every object once it is a plan, and it is optimal.
// The bound reported is max(L(lambda*), M), where M is the minimum-cost transfer set of
// the space (the transfer matching of transfer_graph.h, Lemma 3): every plan's
// transfers form such a set, and transits cost >= 0. For instances with more usable
// transfers than BoundOptions::max_transfers (the O(T^2) arc table would not fit) the
// bound is M alone. The bound holds for reach limits and blocked motions (those
// transfers and arcs are absent from both relaxations) and for both spaces. On
// estimated costs (CostMode::kEstimated: admissible estimates, real values where
// known, +infinity only for real failures) it is a lower bound on the optimum under
// planned costs too, since every cost it reads is at most the planned one.
//
// The exact method ("exact"). Best-first search (A*) over the states of the exhaustive
// search's dynamic programme, (set D of objects carried, last transfer u), from (empty,
// S), with arc cost d(u, v) + t(v) and heuristic
//     h(D, u) = sum_{o not in D} lambda*_o + B_lambda*(n - |D|, u).
// h is admissible: a completion from (D, u) carries the objects outside D once each,
// so its cost is sum_{o not in D} lambda_o plus its penalised cost, and it is a q-path
// of n - |D| objects from u. h is consistent: by the recursion of B,
// h(D, u) <= d(u, v) + t(v) + h(D + v, v) for every allowed v (the lambda of v's objects
// moves from the sum into t_lambda(v)); and h(all, u) = d(u, S) is exact. So a state
// is final when popped, the smallest f = g + h on the open list is a lower bound on
// the optimum at every moment, and the search ends with a proof when that minimum
// reaches the incumbent. The incumbent starts as TOM's plan; states with f >= the
// incumbent are never stored. At the termination condition (or the state cap) the
// method returns the incumbent, with bound = max(root bound, smallest open f): the
// certified gap. n <= 32 (a state's set is a 32-bit mask).
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "duet/base/termination.h"
#include "duet/core/motion_costs.h"
#include "duet/core/plan.h"
#include "duet/core/rearrangement.h"

namespace duet::core {

struct BoundOptions {
  int max_iterations = 400;          ///< subgradient iterations at most
  std::size_t max_transfers = 2500;  ///< above this many usable transfers: matching bound only
  /// An upper bound on the optimum (a plan's cost) that steers the subgradient steps;
  /// NaN: none known (the steps then aim a few percent above the current bound).
  double upper = std::numeric_limits<double>::quiet_NaN();
};

struct PlanBound {
  /// A lower bound on the cost of every plan of the space under the costs read
  /// (+infinity when the space has no plan under them; -infinity when the termination
  /// condition stopped the computation before any bound was known).
  double value = -std::numeric_limits<double>::infinity();
  double matching = std::numeric_limits<double>::quiet_NaN();    ///< M (see the header)
  double lagrangian = std::numeric_limits<double>::quiet_NaN();  ///< best L(lambda) found
  int iterations = 0;                                            ///< subgradient iterations run
  bool plan_found = false;     ///< the minimising q-path was a plan: value is the optimum
  bool stopped = false;        ///< the termination condition cut the computation short
  std::vector<double> lambda;  ///< the multipliers of `lagrangian`
  std::string method;          ///< "lagrangian" or "matching"
};

/// The lower bound of the header comment on the plans of `space` under `costs`. Reads
/// every usable transfer's cost and, unless the instance exceeds max_transfers, the
/// transit between every two disjoint usable transfers (and from / to S). Returns
/// within about one DP pass of `term`.
PlanBound planLowerBound(MotionCosts& costs, PlanSpace space, const duet::Termination& term,
                         const BoundOptions& options = {});

/// The gap certified by a lower bound: (cost - bound) / bound, an upper bound on how far
/// (relatively) a plan of cost `cost` is above the optimum. 0 when cost <= bound, NaN
/// when either is unknown, +infinity when bound <= 0 < cost.
double certifiedGap(double cost, double bound);

class ExactMethod : public RearrangementMethod {
 public:
  struct Options {
    BoundOptions bound;                 ///< the root bound (its upper is set from TOM)
    TourSolver::Options tour;           ///< TOM's tour stage for the starting incumbent
    std::size_t max_states = 40000000;  ///< stored states at most (about 24 bytes each)
    int max_objects = 32;               ///< refuse larger n (ModelError)
  };
  ExactMethod() : ExactMethod(Options{}) {}
  explicit ExactMethod(const Options& options) : options_(options) {}
  std::string name() const override { return "exact"; }
  /// The optimum of the space with bound = cost and tour_optimal, or, when the
  /// termination condition or the state cap stops the search, the best plan found
  /// (TOM's at least) with stopped = true and its certified bound.
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;

 private:
  Options options_;
};

}  // namespace duet::core
