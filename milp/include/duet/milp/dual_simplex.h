// duet — bounded revised dual simplex on a SuiteSparse (KLU) LU of the basis.
//
// Problem solved (an LpModel, see lp_model.h):
//
//     minimise  c^T x  (maximisation: minimise -c^T x, reported in the model's sense)
//     s.t.      row_lower <= A x <= row_upper,   col_lower <= x <= col_upper.
//
// Internal standard form (one logical s_i per row, "A x - s = 0"):
//
//     min c^T x   s.t.   [A  -I] (x; s) = 0,   l <= (x; s) <= u,
//
// so every row, including ranged, free and equality rows, becomes a bounded
// logical variable and every variable has (possibly infinite) bounds. A basis
// is a set of m columns of [A -I]; nonbasic variables sit at a bound (or at
// zero when free). Both the matrix and the bounds are scaled (geometric mean
// passes, then equilibration, see docs/lp-engine.md) and everything below is
// unscaled again before it is returned.
//
// Algorithm (docs/lp-engine.md has the details and the reasons):
//   * dual phase 1 by the auxiliary-bound ("artificial box") subproblem,
//     dual phase 2 with dual steepest-edge pricing (Forrest–Goldfarb update)
//     and a bound-flipping (long-step) ratio test with Harris tolerances;
//   * cost perturbation against dual degeneracy, removed at the end;
//   * a primal simplex (phase 2) that finishes when the basis is primal
//     feasible but not dual feasible (after cost changes, added columns,
//     removed perturbations) and that produces the unbounded ray;
//   * basis LU by KLU with product-form eta updates; refactorisation by count
//     (Options::refactor_interval) and when an accuracy check fails.
// Cost per iteration: one BTRAN, two or three FTRANs, one pivot row
// (row-wise, O(sum of the row lengths touched)) and O(n + m) vector work.
//
// Certificates (scaled back to the model):
//   * infeasible: row multipliers y such that, with z = A^T y,
//         max { z^T x : col_lower <= x <= col_upper }
//           <  min { y^T r : row_lower <= r <= row_upper },
//     both sides finite (y_i > 0 only on rows with a finite lower bound,
//     y_i < 0 only with a finite upper bound; the same for z_j and the column
//     bounds, up to round-off in z). No x can then satisfy the rows.
//   * unbounded: a primal ray r (one entry per column) with r_j > 0 only where
//     col_upper_j = +inf, r_j < 0 only where col_lower_j = -inf, (A r)_i > 0
//     only where row_upper_i = +inf, (A r)_i < 0 only where row_lower_i = -inf,
//     and c^T r < 0 (minimise) or > 0 (maximise). The solution x returned with
//     it is primal feasible.
//
// Dual sign convention: the duals satisfy d = c - A^T y with the model's own
// c; for a minimisation the signs follow lp_solution.h, for a maximisation
// they are mirrored (d_j <= 0 at a lower bound, and so on).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "duet/base/termination.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/lp_solution.h"

namespace duet::milp {

/// Pricing rule of the dual simplex (choice of the leaving row).
enum class DualPricing : std::uint8_t {
  kSteepestEdge,  ///< exact dual steepest edge weights ||e_r^T B^-1||^2, updated per iteration
  kDevex,          ///< Devex reference weights (cheaper, approximate)
  kDantzig,        ///< largest primal infeasibility
};

/// A progress report handed to Options::log (about every Options::log_interval_s).
struct LpProgress {
  std::int64_t iterations = 0;
  double objective = 0.0;            ///< current (scaled back) objective in the model's sense
  double primal_infeasibility = 0.0; ///< sum of primal bound violations of the basic variables (scaled space)
  double dual_infeasibility = 0.0;   ///< sum of dual infeasibilities (scaled space)
  double time_s = 0.0;               ///< seconds since solve() started
  std::string_view phase;            ///< "dual1", "dual2", "primal", "feasibility"
};

/// The result of DualSimplex::solve().
struct LpResult {
  LpStatus status = LpStatus::kNotSolved;
  double objective = 0.0;   ///< c^T x + offset in the model's sense (valid when optimal)
  LpSolution solution;      ///< x, row activities, duals, reduced costs, basis
  std::int64_t iterations = 0;  ///< simplex iterations of this solve (all phases)
  double time_s = 0.0;          ///< wall time of this solve, seconds
  /// Farkas multipliers (size numRows()) when status == infeasible, see the header comment.
  std::vector<double> farkas_y;
  /// Primal ray (size numCols()) when status == unbounded, see the header comment.
  std::vector<double> primal_ray;
  double max_primal_infeasibility = 0.0;  ///< of the unscaled returned point, absolute
  double max_dual_infeasibility = 0.0;    ///< of the unscaled returned duals, absolute
};

/// A bounded revised dual simplex that keeps its model, scaling, basis and
/// factorisation between solves (for branch-and-cut). Not thread-safe; one
/// object per thread.
class DualSimplex {
 public:
  struct Options {
    double primal_feasibility_tol = 1e-7;  ///< bound violation allowed on the scaled problem
    double dual_feasibility_tol = 1e-7;    ///< reduced cost sign violation allowed (scaled)
    double pivot_tol = 1e-7;               ///< smallest |pivot| accepted in a ratio test
    double harris_tol_factor = 1.0;        ///< Harris relaxation = factor * feasibility tolerance
    double time_limit_s = 1e30;            ///< wall-clock limit of one solve(), seconds
    /// The caller's termination condition (deadline + cancel flag, duet/base/termination.h),
    /// honoured together with time_limit_s: whichever comes first ends the solve with
    /// LpStatus::kTimeLimit or LpStatus::kInterrupted (it is read every 8 iterations of
    /// each simplex loop, with the clock). Default: never.
    duet::Termination termination{};
    std::int64_t iteration_limit = INT64_MAX;  ///< simplex iterations of one solve()
    int refactor_interval = 100;           ///< LU refactorisation after this many updates
    /// Keep a factorisation that has etas across solves (warm start after bound or
    /// cost changes, and in the final accuracy pass) while it passes the residual
    /// check (docs/lp-engine.md, "Residual check"); false: only an eta-free one is
    /// kept, any other is refactorised. Off by default: it saves refactorisations
    /// but changes round-off, and with it the branch-and-cut path (docs/benchmarks.md:
    /// bell5 much slower, 10teams faster); not yet measured on the regression set.
    bool keep_factor_updates = false;
    bool scaling = true;                   ///< geometric + equilibration scaling of A
    bool perturbation = true;              ///< random cost perturbation in dual phase 2
    DualPricing pricing = DualPricing::kSteepestEdge;
    std::uint64_t seed = 1;                ///< seed of the perturbation
    /// Progress sink; called about every log_interval_s seconds during long
    /// solves (never when empty). Tests leave it empty.
    std::function<void(const LpProgress&)> log;
    double log_interval_s = 1.0;           ///< seconds between progress reports
  };

  DualSimplex();
  explicit DualSimplex(Options options);
  ~DualSimplex();
  DualSimplex(DualSimplex&&) noexcept;
  DualSimplex& operator=(DualSimplex&&) noexcept;
  DualSimplex(const DualSimplex&) = delete;
  DualSimplex& operator=(const DualSimplex&) = delete;

  [[nodiscard]] Options& options();
  [[nodiscard]] const Options& options() const;

  /// Loads (copies) a model; validates it (throws ModelError) and forgets the basis.
  void load(const LpModel& model);
  /// The current model, with every modification applied.
  [[nodiscard]] const LpModel& model() const;

  /// Solves from the current basis (the slack basis after load()).
  LpResult solve();

  // ---- incremental modification (the basis is kept and repaired) ----
  /// Appends a row lower <= sum values[k] x_{cols[k]} <= upper; its logical becomes basic.
  int addRow(double lower, double upper, std::span<const int> cols, std::span<const double> values);
  /// Appends a column; it becomes nonbasic at the bound nearest to zero.
  int addColumn(double cost, double lower, double upper, std::span<const int> rows,
                std::span<const double> values);
  /// Deletes rows (indices into the current model; later rows shift down).
  /// Rows whose logical is basic keep the basis valid; for the others the
  /// basis is repaired at the next solve.
  void deleteRows(std::span<const int> rows);
  void setColBounds(int col, double lower, double upper);
  void setRowBounds(int row, double lower, double upper);
  void setCost(int col, double cost);

  /// The basis of the last solve (or the one set). Empty before any solve.
  [[nodiscard]] Basis basis() const;
  /// Sets a starting basis (throws ModelError on wrong sizes). A basis with
  /// the wrong number of basic variables or a singular one is repaired.
  void setBasis(const Basis& basis);

  // ---- tableau access for cutting planes (valid after an optimal solve) ----
  /// Variables basic in each position of the basis: k < numCols() is column k,
  /// numCols() + i is the logical of row i (s_i = a_i^T x).
  [[nodiscard]] std::vector<int> basicVariables() const;
  /// Row `position` of the tableau B^-1 [A -I] in the model's units, over
  /// all variables v = (x; s) with s = A x (entry k < numCols() is column k,
  /// entry numCols() + i the row activity of row i). The returned coef
  /// satisfies  sum_k coef_k v_k = 0  for every v with A x = s; coef is 1 on
  /// the basic variable of `position` and 0 on the other basic variables.
  /// O(m + nnz touched). Throws ModelError before a solve or after a change of
  /// the rows, columns or basis (setBasis) since the last solve.
  [[nodiscard]] std::vector<double> tableauRow(int position) const;
  /// Solves B w = rhs (rhs dense, size numRows(), in the model's row units);
  /// w is indexed by basis position, in the units of the basic variables.
  /// For the column a_j of a nonbasic structural, w is the tableau column.
  /// Throws ModelError when tableauRow would.
  [[nodiscard]] std::vector<double> solveBasis(std::span<const double> rhs) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duet::milp
