// duet — the tour stage of TOM and of the single-arm baseline (paper Eq. 10-11,
// Algorithm 1 line 4): an asymmetric TSP over a small dense digraph, started at a
// given node (the home vertex S).
//
//     min_{tour} sum_k c(tour[k], tour[k+1 mod n]),  tour[0] = start,
//
// over Hamiltonian cycles whose arcs all have finite cost (+infinity = forbidden arc:
// a blocked or failed transit).
//
// This is a seam: today it dispatches
//   * n <= exact_max_nodes (default 15): the Held-Karp dynamic programme of
//     milp/tsp/exact_reference.h, O(2^n n^2) — optimal, or proven infeasible;
//   * larger n: a local-search heuristic (nearest-neighbour construction, then
//     asymmetric 2-opt with O(1) segment-reversal deltas from prefix sums of the
//     forward and backward arc costs, and Or-opt moves of segments of 1-3 nodes,
//     first improvement, until a local optimum or max_passes), O(n^2) per pass.
//     Forbidden arcs get the cost M = 1 + n * (largest finite cost) during the search;
//     a final tour still using one is reported kNotFound (not proven infeasible).
// The status says honestly whether the tour is proven optimal. When the exact ATSP
// solver on the branch-and-cut engine lands, the large case switches to it
// (exact_max_nodes then only selects the faster method).
#pragma once

#include "duet/milp/tsp/cost_matrix.h"

namespace duet::core {

enum class TourStatus {
  kOptimal,     ///< proven minimum-length tour
  kFeasible,    ///< a tour, not proven optimal (heuristic)
  kInfeasible,  ///< proven: every Hamiltonian cycle uses a forbidden arc
  kNotFound,    ///< the heuristic found no tour avoiding forbidden arcs (none proven)
};
const char* tourStatusName(TourStatus status);  ///< "optimal", "feasible", "infeasible", "not_found"

struct TourResult {
  TourStatus status = TourStatus::kNotFound;
  milp::tsp::Tour tour;                    ///< starts at `start`; empty unless optimal / feasible
  double length = milp::tsp::kForbidden;  ///< closed tour length; +inf without a tour
  bool hasTour() const { return status == TourStatus::kOptimal || status == TourStatus::kFeasible; }
};

class TourSolver {
 public:
  struct Options {
    int start = 0;             ///< node the tour starts at
    int exact_max_nodes = 15;  ///< Held-Karp up to this many nodes (memory 2^(n-1) n doubles)
    int max_passes = 1000;     ///< heuristic: improvement passes at most
  };
  /// Throws milp::ModelError for an empty matrix, a start out of range or NaN / -inf.
  static TourResult solve(const milp::tsp::CostMatrix& cost, const Options& options);
  static TourResult solve(const milp::tsp::CostMatrix& cost) { return solve(cost, Options{}); }
};

}  // namespace duet::core
