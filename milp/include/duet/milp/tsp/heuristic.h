// duet — assignment lower bound and a strong heuristic tour for the (asymmetric)
// TSP: the first incumbent of the exact branch-and-cut solver (atsp_solver.h).
//
// Assignment problem (AP). The ATSP with the subtour constraints dropped:
//     min sum_ij c_ij x_ij   s.t.  sum_j x_ij = 1 (all i),  sum_i x_ij = 1 (all j),
//     x_ii = 0, x_ij in {0, 1},
// i.e. a minimum-cost cycle cover (successor permutation without fixed points).
// Every Hamiltonian cycle is a cycle cover, so the AP optimum is a lower bound
// on the ATSP optimum (the "AP bound"), and a cover with no finite-cost solution
// proves that no Hamiltonian cycle exists. Solved by the shortest augmenting
// path Hungarian method with node potentials (Kuhn 1955; Jonker & Volgenant
// 1987), O(n^3). Forbidden arcs (+inf) become a big finite M larger than any
// finite assignment; an optimum that still uses one means "infeasible".
// The potentials (u, v) are an optimal dual: c_ij - u_i - v_j >= 0 with equality
// on the assignment; sum u + sum v = AP bound.
//
// Heuristic tour (AtspHeuristic):
//   1. AP cycle cover patched into one tour (Karp 1979): repeatedly merge the
//      smallest cycle C into another one by exchanging arcs (a, a') in C and
//      (b, b') outside C for (a, b') and (b, a'), at minimum added cost;
//      O(|C| n) per merge, O(n^2) in total.
//   2. Iterated local search until the time / kick budget is spent:
//      - local search with the reversal-free 3-opt "segment exchange" move
//        (cut arcs (u1,v1), (u2,v2), (u3,v3) in tour order, add (u1,v2),
//        (u2,v3), (u3,v1); Or-opt is the special case of short segments), valid
//        for asymmetric costs; the arc (u1, v2) is taken from candidate lists of
//        the `candidates` cheapest out-arcs of u1 with positive partial gain,
//        don't-look bits; O(k n) per node examined. When the matrix is
//        symmetric, 2-opt (segment reversal) moves are also used.
//      - kicks: random reversal-free 4-change A B C D E -> A D C B E on three
//        short consecutive segments (lengths 1..kick_segment), accepted when the
//        locally optimal result is not longer than the current tour;
//      - restarts: after restart_after_kicks kicks without a new best tour,
//        restart_kicks kicks in a row are applied and kept whatever they cost
//        (the best tour is kept aside).
// Instances of at most Options::exact_max_nodes nodes are solved exactly by
// Held-Karp instead (the tour is then optimal). Works for symmetric matrices
// through the same API. The result is a
// Hamiltonian cycle, not a proof of optimality; the gap to the AP bound is an
// upper bound on its relative error.
#pragma once

#include <cstdint>
#include <vector>

#include "duet/base/termination.h"
#include "duet/milp/tsp/cost_matrix.h"

namespace duet::milp::tsp {

enum class AssignmentStatus {
  kOptimal,     ///< succ is a minimum-cost cycle cover
  kInfeasible,  ///< every cycle cover uses a forbidden arc: no Hamiltonian cycle exists
};

struct AssignmentResult {
  AssignmentStatus status = AssignmentStatus::kInfeasible;
  std::vector<int> succ;     ///< succ[i] = j with x_ij = 1 (succ[i] != i)
  double cost = kForbidden;  ///< AP bound: cost of the cover (+inf when infeasible)
  std::vector<double> u;     ///< row potentials (dual), meaningful when optimal
  std::vector<double> v;     ///< column potentials (dual)
};

class AssignmentSolver {
 public:
  /// The diagonal is treated as forbidden. n = 1 has no cycle cover except the
  /// loop; it is reported optimal with succ = {0} and cost 0 (the 1-node tour).
  /// Throws ModelError on NaN / -inf entries or n = 0.
  [[nodiscard]] static AssignmentResult solve(const CostMatrix& cost);
};

enum class HeuristicStatus {
  kTourFound,    ///< tour is a Hamiltonian cycle of finite length
  kInfeasible,   ///< proven: the AP has no finite solution, so no Hamiltonian cycle exists
  kNoTourFound,  ///< every tour tried uses a forbidden arc (not a proof)
};

class AtspHeuristic {
 public:
  struct Options {
    int start = 0;              ///< node the returned tour starts at
    double time_limit_s = 1.0;  ///< wall-clock budget of the local search, seconds
    /// The caller's termination condition (duet/base/termination.h): the kicks stop
    /// at its deadline or cancel flag as at time_limit_s, and the best tour so far is
    /// returned (the status stays tour_found). Default: never.
    duet::Termination termination{};
    std::int64_t max_kicks = 100000;          ///< budget of ILS kicks (0 = local search only)
    int candidates = 10;                      ///< out-arcs per node in the candidate lists
    int kick_segment = 30;                    ///< maximum length of a kicked segment, nodes
    std::uint64_t seed = 1;                   ///< random seed of the kicks
    std::int64_t restart_after_kicks = 2000;  ///< kicks without a new best before a restart perturbation
    int restart_kicks = 4;                    ///< kicks applied (unconditionally) by a restart perturbation
    /// Instances with at most this many nodes are solved exactly by Held-Karp
    /// (O(2^n n^2): about 0.25 M steps at 12 nodes); 0 = always the heuristic.
    int exact_max_nodes = 12;
  };

  struct Result {
    HeuristicStatus status = HeuristicStatus::kNoTourFound;
    Tour tour;                     ///< starts at Options::start
    double length = kForbidden;    ///< tour length (+inf unless tour_found)
    double ap_bound = kForbidden;  ///< assignment lower bound on the optimum
    /// Optimal dual potentials of the assignment problem (AssignmentResult::u, v):
    /// c_ij - ap_u[i] - ap_v[j] >= 0 is arc (i, j)'s reduced cost. Empty when the
    /// assignment problem was not solved or is infeasible.
    std::vector<double> ap_u, ap_v;
    double patched_length = kForbidden;  ///< length after patching, before local search
    std::int64_t kicks = 0;              ///< ILS kicks performed
    double time_s = 0.0;                 ///< total wall-clock time, seconds
    double best_time_s = 0.0;            ///< wall-clock time at which the returned tour was found, seconds
  };

  /// Throws ModelError on bad options or matrix entries.
  [[nodiscard]] static Result solve(const CostMatrix& cost, const Options& options);
  [[nodiscard]] static Result solve(const CostMatrix& cost) { return solve(cost, Options{}); }

  /// Local search (the same moves, no kicks) started from a given tour; returns a
  /// tour not longer than `tour`. For callers that already have a tour.
  [[nodiscard]] static Result improve(const CostMatrix& cost, const Tour& tour, const Options& options);
};

}  // namespace duet::milp::tsp
