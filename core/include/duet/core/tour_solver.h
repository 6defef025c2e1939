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
//   * larger n: milp/tsp/heuristic.h's AtspHeuristic (assignment-problem cycle cover
//     patched into a tour, then iterated reversal-free 3-opt local search with kicks),
//     with a kick budget (deterministic) and a wall-time cap. Its assignment bound is
//     reported as lower_bound; a tour whose length meets it is proven optimal, an
//     infeasible assignment problem proves that no tour exists, and a heuristic that
//     finds no finite tour reports kNotFound (not a proof).
// The status says honestly whether the tour is proven optimal. When the exact ATSP
// solver on the branch-and-cut engine lands, the large case switches to it
// (exact_max_nodes then only selects the faster method).
#pragma once

#include <cstdint>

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
  double lower_bound = 0.0;                ///< a proven lower bound on the optimum (= length when optimal)
  bool hasTour() const { return status == TourStatus::kOptimal || status == TourStatus::kFeasible; }
};

class TourSolver {
 public:
  struct Options {
    int start = 0;             ///< node the tour starts at
    int exact_max_nodes = 15;  ///< Held-Karp up to this many nodes (memory 2^(n-1) n doubles)
    std::int64_t heuristic_max_kicks = 2000;  ///< heuristic: iterated-local-search kicks at most
    double heuristic_time_limit_s = 2.0;      ///< heuristic: wall-time cap, seconds (> 0)
  };
  /// Throws milp::ModelError for an empty matrix, a start out of range or NaN / -inf.
  static TourResult solve(const milp::tsp::CostMatrix& cost, const Options& options);
  static TourResult solve(const milp::tsp::CostMatrix& cost) { return solve(cost, Options{}); }
};

}  // namespace duet::core
