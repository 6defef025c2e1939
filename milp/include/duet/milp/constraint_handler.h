// duet — constraint-handler plugins of the branch-and-cut solver (DESIGN §4.4).
//
// A constraint handler stands for a family of linear constraints that is too
// large to write down in the model (subtour elimination, the ordering
// constraints of the rearrangement MILP, ...). The solver asks it two things:
//
//   check(candidate)   -> {}                   the candidate satisfies the family
//                       | rows r_1..r_k        lazy constraints, each valid for every
//                                              solution the user accepts, at least one
//                                              violated by the candidate
//   separate(lp point) -> rows (possibly none) cutting planes (user cuts) for a
//                                              fractional LP point
//
// Contract (what the solver guarantees and what it expects):
//  * check() is called on EVERY candidate incumbent before it is accepted:
//    integral node-LP solutions, solutions of the primal heuristics
//    (rounding, diving) and the user's start solution. A candidate is accepted
//    only when every handler returns no row. So no solution that a handler
//    rejects is ever accepted or returned.
//  * The candidate already satisfies the model rows, the column bounds and
//    integrality (within MipSolver::Options::feasibility_tol and
//    integrality_tol); integer columns hold exact integers. x is in the space
//    of the model given to MipSolver::solve() (presolve is undone first).
//  * A rejecting check() must return at least one row that x violates by more
//    than feasibility_tol * max(1, |bound|); otherwise the solver throws
//    ModelError naming the handler (a rejection it could not act on).
//  * Rows returned by check() of a node-LP solution are added to the LP and
//    the node is re-solved warm (the node is not pruned). Rows returned for a
//    heuristic or start solution are added to the LP as well.
//  * separate() is called on fractional LP points: in rounds at the root and
//    at tree nodes every Options::separation_frequency depths. Rows that the
//    point violates by less than Options::min_cut_violation are ignored.
//  * RowScope::kGlobal rows are valid for the whole problem and stay in the LP
//    for the rest of the search; RowScope::kLocal rows are valid only in the
//    subtree of the node where they were added (children inherit them).
//  * Column indices refer to the model given to solve(); rows may be given in
//    any order of columns, without duplicates. Infinite bounds are +/-kInf.
//  * Handlers are called from the solver's thread only, in the order they
//    were added; a handler that keeps state across calls must be deterministic
//    to keep the search deterministic.
//
// Example (subtour elimination on an undirected TSP with edge variables; the
// full version is tests/milp/mip_tsp_test.cpp and docs/milp-engine.md):
//
//   class Subtours final : public ConstraintHandler {
//    public:
//     std::string name() const override { return "subtour"; }
//     std::vector<ConstraintRow> check(const CheckContext& c) override {
//       std::vector<ConstraintRow> rows;
//       for (auto& comp : componentsOfSupport(c.x))      // support x_e = 1
//         if (comp.size() < n) rows.push_back(cutRow(comp));   // x(delta(S)) >= 2
//       return rows;
//     }
//   };
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "duet/base/termination.h"
#include "duet/milp/lp_model.h"

namespace duet::milp {

/// Where an added row is valid.
enum class RowScope : std::uint8_t {
  kGlobal,  ///< for the whole problem (kept for the rest of the search)
  kLocal,   ///< in the subtree of the node it was added at
};

/// A linear row  lower <= sum_k values[k] * x[cols[k]] <= upper.
struct ConstraintRow {
  std::vector<int> cols;
  std::vector<double> values;
  double lower = -kInf;
  double upper = kInf;
  RowScope scope = RowScope::kGlobal;
};

/// Where a candidate incumbent comes from.
enum class CandidateSource : std::uint8_t {
  kLp,         ///< an integral node-LP solution
  kHeuristic,  ///< a primal heuristic (rounding, diving)
  kUser,       ///< Options::start_solution
};

struct CheckContext {
  std::span<const double> x;  ///< the candidate (model space, integers exact)
  double objective = 0.0;     ///< its objective in the model's sense
  CandidateSource source = CandidateSource::kLp;
  int depth = 0;              ///< depth of the node it came from (0: root or no node)
  /// The search's termination (MipSolver::Options::termination with its time
  /// limit): a handler with expensive work may ask stop() and return early
  /// (it must still reject an infeasible candidate with a violated row).
  duet::Termination termination{};
};

struct SeparateContext {
  std::span<const double> x;  ///< the fractional LP point (model space)
  double lp_objective = 0.0;  ///< its LP value in the model's sense
  int depth = 0;              ///< node depth, 0 at the root
  int round = 0;              ///< separation round at this node, from 0
  /// The search's termination: a handler may ask stop() and return fewer cuts.
  duet::Termination termination{};
};

/// The plugin interface. The solver keeps a reference to each handler: the
/// handler must outlive MipSolver::solve().
class ConstraintHandler {
 public:
  virtual ~ConstraintHandler() = default;
  /// Name used in logs and error messages.
  [[nodiscard]] virtual std::string name() const = 0;
  /// Empty: the candidate is feasible for this handler. Otherwise rows that
  /// are valid (see scope) and at least one of which the candidate violates.
  [[nodiscard]] virtual std::vector<ConstraintRow> check(const CheckContext& context) = 0;
  /// Cuts for a fractional LP point (optional; default none).
  [[nodiscard]] virtual std::vector<ConstraintRow> separate(const SeparateContext& context) {
    (void)context;
    return {};
  }
};

}  // namespace duet::milp
