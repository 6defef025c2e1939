// duet — exact reference solvers for small (A)TSP instances, used by tests as
// independent references for the branch-and-cut solver and the heuristics.
//
// Both solve   min_{tour} sum_k c(tour[k], tour[k+1 mod n])   over all Hamiltonian
// cycles of the complete digraph on n nodes whose arcs have finite cost
// (+infinity = forbidden arc), with tour[0] = start. The diagonal is ignored.
// When every Hamiltonian cycle uses a forbidden arc the status is `infeasible`.
// n = 1 gives the tour {start} of length 0; n = 2 the cycle start -> other -> start.
//
//  * Held-Karp dynamic programme (Held & Karp 1962; Bellman 1962):
//      D(S, j) = min_{k in S \ {j}} D(S \ {j}, k) + c(k, j),  D({j}, j) = c(start, j),
//      opt = min_j D(V \ {start}, j) + c(j, start).
//    O(2^(n-1) n^2) time, O(2^(n-1) n) memory (8 bytes per entry; n = 20 needs 80 MB).
//  * Brute force over all (n-1)! orders of the non-start nodes, O(n!) time.
//
// Among equal-length optimal tours, which one is returned is unspecified; the
// length is exact for integer costs (all sums are exact in double below 2^53).
#pragma once

#include "duet/milp/tsp/cost_matrix.h"

namespace duet::milp::tsp {

enum class ReferenceStatus {
  kOptimal,     ///< tour is a minimum-length Hamiltonian cycle
  kInfeasible,  ///< no Hamiltonian cycle avoids the forbidden arcs
};

struct ReferenceResult {
  ReferenceStatus status = ReferenceStatus::kInfeasible;
  Tour tour;                    ///< starts at the start node; empty when infeasible
  double length = kForbidden;   ///< +inf when infeasible
};

class HeldKarp {
 public:
  struct Options {
    int start = 0;        ///< node the tour starts at, 0 <= start < n
    int max_nodes = 20;   ///< refuse larger instances (memory grows as 2^n n)
  };
  /// Throws ModelError when n > max_nodes, n == 0, start is out of range or an
  /// entry is NaN / -inf.
  [[nodiscard]] static ReferenceResult solve(const CostMatrix& cost, const Options& options);
  [[nodiscard]] static ReferenceResult solve(const CostMatrix& cost) { return solve(cost, Options{}); }
};

class BruteForceTsp {
 public:
  struct Options {
    int start = 0;        ///< node the tour starts at
    int max_nodes = 10;   ///< refuse larger instances ((n-1)! orders)
  };
  [[nodiscard]] static ReferenceResult solve(const CostMatrix& cost, const Options& options);
  [[nodiscard]] static ReferenceResult solve(const CostMatrix& cost) { return solve(cost, Options{}); }
};

}  // namespace duet::milp::tsp
