// duet — the tour stage of TOM and of the single-arm baseline (paper Eq. 10-11,
// Algorithm 1 line 4): an asymmetric TSP over a small dense digraph, started at a
// given node (the home vertex S).
//
//     min_{tour} sum_k c(tour[k], tour[k+1 mod n]),  tour[0] = start,
//
// over Hamiltonian cycles whose arcs all have finite cost (+infinity = forbidden arc:
// a blocked or failed transit).
//
// Method, by size (TourSolver::Options):
//   * n <= exact_max_nodes (default 15): the Held-Karp dynamic programme of
//     milp/tsp/exact_reference.h, O(2^n n^2) — optimal, or proven infeasible;
//   * larger n: first milp/tsp/heuristic.h's AtspHeuristic (assignment-problem cycle
//     cover patched into a tour, then iterated reversal-free 3-opt with kicks; a kick
//     budget, deterministic, and a wall-time cap). A tour whose length meets the
//     assignment bound is proven optimal, an infeasible assignment problem proves that
//     no tour exists. Otherwise, when method = kExact, or kAuto and
//     n <= branch_and_cut_max_nodes, the exact ATSP solver milp/tsp/atsp_solver.h
//     (TspSolver: branch-and-cut with lazy subtour constraints) is started from the
//     heuristic tour with the time that is left of time_limit_s. It ends kOptimal
//     (proven), kInfeasible (proven), or at the time limit with the best tour
//     (kFeasible) and its proven bound.
//   * method = kHeuristic never runs the branch-and-cut: the heuristic tour is kFeasible
//     unless the assignment bound proves it optimal; a heuristic that finds no finite
//     tour reports kNotFound (not a proof).
// The status says honestly whether the tour is proven optimal.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "duet/base/enum_names.h"
#include "duet/base/termination.h"
#include "duet/milp/tsp/cost_matrix.h"

namespace duet::core {

enum class TourStatus {
  kOptimal,     ///< proven minimum-length tour
  kFeasible,    ///< a tour, not proven optimal (heuristic)
  kInfeasible,  ///< proven: every Hamiltonian cycle uses a forbidden arc
  kNotFound,    ///< the heuristic found no tour avoiding forbidden arcs (none proven)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(TourStatus) {
  return duet::EnumNames<TourStatus, 4>{{{TourStatus::kOptimal, "optimal"}, {TourStatus::kFeasible, "feasible"}, {TourStatus::kInfeasible, "infeasible"}, {TourStatus::kNotFound, "not_found"}}};
}

struct TourResult {
  TourStatus status = TourStatus::kNotFound;
  milp::tsp::Tour tour;                    ///< starts at `start`; empty unless optimal / feasible
  double length = milp::tsp::kForbidden;  ///< closed tour length; +inf without a tour
  double lower_bound = 0.0;                ///< a proven lower bound on the optimum (= length when optimal)
  /// How the result was obtained: "held-karp", "heuristic", "heuristic+ap-bound",
  /// "branch-and-cut".
  std::string method;
  std::int64_t nodes = 0;  ///< branch-and-cut nodes (0 without the branch-and-cut)
  bool hasTour() const { return status == TourStatus::kOptimal || status == TourStatus::kFeasible; }
};

/// Which tours above exact_max_nodes are proven by the branch-and-cut.
enum class TourMethod {
  kAuto,       ///< exact up to branch_and_cut_max_nodes nodes, heuristic above
  kExact,      ///< always the branch-and-cut (within time_limit_s)
  kHeuristic,  ///< never the branch-and-cut
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(TourMethod) {
  return duet::EnumNames<TourMethod, 3>{{{TourMethod::kAuto, "auto"}, {TourMethod::kExact, "exact"}, {TourMethod::kHeuristic, "heuristic"}}};
}
/// Parses "auto", "exact", "heuristic"; nullopt otherwise.

class TourSolver {
 public:
  struct Options {
    int start = 0;             ///< node the tour starts at
    TourMethod method = TourMethod::kAuto;
    int exact_max_nodes = 15;  ///< Held-Karp up to this many nodes (memory 2^(n-1) n doubles)
    /// kAuto: branch-and-cut up to this many nodes (TOM: 2 x this many objects);
    /// see docs/methods.md for the measurements behind the default.
    int branch_and_cut_max_nodes = 600;
    double time_limit_s = 1e30;  ///< wall time of the whole tour solve, seconds (> 0)
    /// The caller's termination condition, passed to the branch-and-cut (and honoured
    /// between the stages). Default: never.
    duet::Termination termination{};
    std::int64_t heuristic_max_kicks = 2000;  ///< heuristic: iterated-local-search kicks at most
    double heuristic_time_limit_s = 2.0;      ///< heuristic: wall-time cap, seconds (> 0)
  };
  /// Throws milp::ModelError for an empty matrix, a start out of range, NaN / -inf or
  /// a non-positive time limit.
  static TourResult solve(const milp::tsp::CostMatrix& cost, const Options& options);
  static TourResult solve(const milp::tsp::CostMatrix& cost) { return solve(cost, Options{}); }
};

}  // namespace duet::core
