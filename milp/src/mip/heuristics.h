// duet — large-neighbourhood primal heuristics of the branch-and-cut solver
// (internal; docs/milp-engine.md, section "Heuristics").
//
// Both heuristics here restrict the problem around a point and solve the
// restriction with the engine itself: a second MipSolver on a reduced model,
// with a node limit, without these heuristics inside (no recursion), the
// parent's cutoff as an objective cutoff and the parent's handlers when the
// problem has any. Every solution found is handed back to the parent, which
// checks it like any other candidate (rows, bounds, integrality, every
// handler's check()) before accepting it.
//
//  * RENS (Berthold 2014, "RENS: the optimal rounding"): at the root LP point
//    x*, integer columns with integral x*_j are fixed there and the others
//    restricted to [floor x*_j, ceil x*_j]. Needs no incumbent.
//  * RINS (Danna, Rothberg and Le Pape 2005): integer columns on which the
//    incumbent and the node LP point agree are fixed at that value.
//
// A restriction is solved only when it fixes at least a given fraction of the
// integer columns (otherwise it is about as hard as the problem itself). When
// the restriction has no solution better than the cutoff (proven), a wider
// one is tried once: only the columns with a nonzero LP reduced cost are
// fixed. On degenerate LPs (10teams: most columns at 0 with reduced cost 0)
// the narrow restriction is often infeasible and the wider one is not.
// Everything is deterministic: node limits, no time-dependent decisions
// other than the parent's termination (deadline, cancel flag).
#pragma once

#include <cstdint>
#include <vector>

#include "duet/base/termination.h"
#include "duet/milp/constraint_handler.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/mip_solver.h"
#include "mip/cuts.h"

namespace duet::milp::mip {

/// Which column a dive rounds next (SCIP's diving heuristics, Achterberg 2007,
/// Section 9.1, in our own formulation). Fractional diving takes roundable
/// columns (no locks in one direction) first, as it always did; coefficient,
/// vector-length and pseudo-cost diving take the others first (simple
/// rounding handles roundable columns); guided diving ignores locks.
enum class DiveRule : std::uint8_t {
  kFractional,     ///< smallest fractionality, rounded to the nearer integer
  kCoefficient,    ///< fewest locks in the rounding direction, then fractionality
  kVectorLength,  ///< smallest objective loss per row touched, rounded the costly way (set partitioning)
  kGuided,         ///< towards the incumbent, smallest distance from it
  kPseudoCost,    ///< largest ratio of the pseudo-cost gains of the two directions
};

struct DiveInputs {
  const std::vector<double>& x;  ///< current dive LP point
  const std::vector<char>& is_int;
  const std::vector<int>& down_locks;
  const std::vector<int>& up_locks;
  const std::vector<double>& cost;                 ///< minimisation form
  const std::vector<int>& col_length;              ///< model rows per column
  const std::vector<double>* incumbent = nullptr;  ///< guided diving only
  const std::vector<double>* psc_down = nullptr;   ///< pseudo-cost per unit, pseudo_cost rule only
  const std::vector<double>* psc_up = nullptr;
  double integrality_tol = 1e-6;
};

struct DiveChoice {
  int col = -1;     ///< -1: the point is integral
  bool up = false;  ///< round up (x_j >= ceil) or down (x_j <= floor)
};

/// The next column and direction of a dive. O(n).
[[nodiscard]] DiveChoice chooseDive(DiveRule rule, const DiveInputs& in);

/// One row lower <= row . x <= upper of the problem (model row, cut or lazy row).
struct RowRef {
  const SparseRow* row = nullptr;
  double lower = -kInf;
  double upper = kInf;
};

/// A restriction of the problem (minimisation form) to the columns whose
/// bounds are not fixed; the fixed columns are moved into the row bounds and
/// the objective offset. With keep_all_columns the column space is unchanged
/// (needed when constraint handlers must see the full x).
struct SubModel {
  LpModel model;
  std::vector<int> cols;      ///< sub-model column -> problem column
  std::vector<double> fixed;  ///< per problem column: its value when fixed, else NaN
  std::vector<int> rows;      ///< sub-model row -> index into the rows given to buildSubModel
  bool infeasible = false;    ///< a row with only fixed columns is violated
  /// The problem's x from a point of the sub-model.
  [[nodiscard]] std::vector<double> expand(const std::vector<double>& sub_x) const;
};

/// Builds the restriction. `cost`/`offset` are the problem's objective
/// (minimisation), `lb`/`ub` the restricted bounds; a column is fixed when
/// lb == ub. `tol` is the row tolerance for rows left without columns.
[[nodiscard]] SubModel buildSubModel(const std::vector<double>& cost, double offset,
                                     const std::vector<char>& is_int, const std::vector<double>& lb,
                                     const std::vector<double>& ub, const std::vector<RowRef>& rows,
                                     bool keep_all_columns, double tol);

/// RINS bounds: fixes (in lb/ub, which hold the bounds to restrict) every
/// integer column with |lp_x_j - incumbent_j| <= tol at the incumbent's value.
/// With reduced_cost, columns whose LP reduced cost is zero stay free (the
/// wider neighbourhood, for when the narrow one has no better solution).
/// Returns the number of integer columns fixed afterwards (including those
/// fixed before).
int rinsBounds(const std::vector<double>& lp_x, const std::vector<double>& incumbent,
               const std::vector<char>& is_int, std::vector<double>& lb, std::vector<double>& ub, double tol,
               const std::vector<double>* reduced_cost = nullptr);

/// RENS bounds: integer columns with integral lp_x_j (within tol) fixed there
/// (with reduced_cost: only those with a nonzero reduced cost), the
/// fractional ones restricted to [floor, ceil]. Returns the number of integer
/// columns fixed afterwards.
int rensBounds(const std::vector<double>& lp_x, const std::vector<char>& is_int, std::vector<double>& lb,
               std::vector<double>& ub, double tol, const std::vector<double>* reduced_cost = nullptr);

/// Solves a sub-model with the engine: the parent's options with the given
/// node limit and the parent's termination `termination` (the time limit is
/// the parent's, capped by the time the termination leaves), silent, no start solution, no sub-MIP heuristics,
/// objective cutoff `cutoff` (minimisation form, as the sub-model). The
/// handlers are passed on only when the sub-model keeps all columns.
/// `parent_basis` (over the problem's columns and the rows given to
/// buildSubModel, or empty) starts the root LP: the sub-MIP skips its
/// presolve then, so that its rows stay those of the basis.
[[nodiscard]] MipResult solveSubMip(const SubModel& sub, const MipSolver::Options& parent,
                                    const std::vector<ConstraintHandler*>& handlers, std::int64_t node_limit,
                                    const duet::Termination& termination, double cutoff,
                                    const Basis& parent_basis);

}  // namespace duet::milp::mip
