// duet — light LP presolve with postsolve.
//
// Presolve turns an LpModel P0 into a smaller model PN by a sequence of
// reductions P0 -> P1 -> ... -> PN, each of which keeps every optimal
// solution: an optimal primal-dual point and basis of P(t) is turned back into
// one of P(t-1) by the matching postsolve step. The reductions (all in the
// minimisation form min c'x, c' = c or -c for a maximisation):
//
//   empty row        l_i <= 0 <= u_i: drop (dual 0, logical basic), else infeasible
//   free row         drop (dual 0, logical basic)
//   redundant row    the activity bounds of the row lie within [l_i, u_i]: drop
//   forcing row      max activity == l_i (or min activity == u_i): every column
//                    of the row sits at the bound giving that activity; drop the
//                    row and the columns. Postsolve: y_i = max(0, max_j d_j / a_ij)
//                    (resp. min(0, min_j ...)), the arg-max column becomes basic.
//   singleton row    l_i <= a x_j <= u_i becomes a bound on x_j. Postsolve: when
//                    x_j sits at a bound that came from the row, the reduced
//                    cost moves to the row, y_i = d_j / a, and x_j becomes basic.
//   empty column     x_j at the bound its cost prefers (a cost pointing to an
//                    infinite bound stops presolve: unbounded or infeasible)
//   fixed column     l_j == u_j: substitute x_j, shift the row bounds and offset
//   slack column     a zero-cost column singleton in row i is a slack of the
//                    row: drop it and widen the row bounds by [min a x_j, max a x_j];
//                    postsolve places x_j so that the row activity is restored.
//   dual fixing      raising x_j helps no row (a_ij > 0 only in rows without a
//                    lower bound, a_ij < 0 only in rows without an upper
//                    bound) and c_j >= 0: x_j at its lower bound (mirror: upper).
//                    Postsolve: as an empty column; d_j >= c_j for any duals.
//   free column      x_j only in the equation a x_j + sum a_k x_k = b, and the
//   singleton        others' bounds keep (b - sum a_k x_k) / a within x_j's
//                    bounds: substitute x_j, drop the row; the costs c_k
//                    become c_k - c_j a_k / a. Postsolve: x_j from the row,
//                    basic, y_i = c_j / a.
//   doubleton        a x_j + b x_k = r with |b| >= |a|: substitute
//   equation         x_k = (r - a x_j) / b into the objective and the other rows
//                    of x_k, and turn the bounds of x_k into bounds on x_j.
//                    Postsolve: x_k from the equation; y_i makes d_k = 0 (x_k
//                    basic) or, when x_j sat at a bound coming from x_k, d_j = 0
//                    (x_j basic, x_k at its bound).
//
// The passes repeat until nothing changes (or Options::max_passes). Each pass
// costs O(nnz) plus the fill of the doubleton substitutions. Integrality is
// ignored: the reductions are those of the LP (relaxation).
//
// Postsolve takes a primal-dual solution and basis of reduced() (duals in the
// model's own sense, as DualSimplex returns them) and returns x, row
// activities, row duals, reduced costs d = c - A^T y and a basis with exactly
// numRows() basic variables for the original model. If the reduced solution
// is optimal, so is the postsolved one (up to the round-off of the steps).
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

#include "duet/base/enum_names.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/lp_solution.h"

namespace duet::milp {

enum class PresolveStatus : std::uint8_t {
  kReduced,                ///< reduced() is ready (it may be empty, or the original model)
  kInfeasible,             ///< a reduction proved the model infeasible
  kUnboundedOrInfeasible,  ///< an empty column's cost points to an infinite bound
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(PresolveStatus) {
  return duet::EnumNames<PresolveStatus, 3>{
      {{PresolveStatus::kReduced, "reduced"},
       {PresolveStatus::kInfeasible, "infeasible"},
       {PresolveStatus::kUnboundedOrInfeasible, "unbounded_or_infeasible"}}};
}

struct PresolveOptions {
  double feasibility_tol = 1e-9;  ///< bound violation (relative to 1 + |bound|) taken as infeasible
  double zero_tol = 1e-12;        ///< |entry| below zero_tol * (inputs) after a substitution is dropped
  int max_passes = 100;           ///< passes over all rows and columns
  bool forcing_rows = true;       ///< forcing and redundant rows
  bool singleton_rows = true;
  bool slack_columns = true;
  bool doubleton_equations = true;
  double min_doubleton_ratio = 1e-3;   ///< skip a doubleton when |a| / |b| is smaller
  bool dual_fixing = true;             ///< columns that no row wants moved go to their cheaper bound
  bool free_column_singletons = true;  ///< implied free column singletons of equations are substituted
};

struct PresolveStats {
  int rows_removed = 0;
  int cols_removed = 0;
  std::int64_t nonzeros_before = 0;
  std::int64_t nonzeros_after = 0;
  int empty_rows = 0, free_rows = 0, redundant_rows = 0, forcing_rows = 0, singleton_rows = 0;
  int empty_cols = 0, fixed_cols = 0, slack_cols = 0, doubletons = 0;
  int dual_fixed_cols = 0, free_col_singletons = 0;
  int passes = 0;
};

class Presolve {
 public:
  explicit Presolve(PresolveOptions options = {});
  ~Presolve();
  Presolve(Presolve&&) noexcept;
  Presolve& operator=(Presolve&&) noexcept;

  /// Reduces `model` (copied; validate()d, throws ModelError).
  PresolveStatus run(const LpModel& model);
  /// The reduced model (valid after run() returned `reduced`).
  [[nodiscard]] const LpModel& reduced() const;
  [[nodiscard]] const PresolveStats& stats() const;
  /// Original index of reduced row i / column j.
  [[nodiscard]] int originalRow(int i) const;
  [[nodiscard]] int originalCol(int j) const;

  /// A solution of the original model from one of reduced(): see the header
  /// comment. Throws ModelError when the sizes do not match reduced(). An
  /// empty basis in `solution` is allowed (the returned basis is then empty).
  [[nodiscard]] LpSolution postsolve(const LpSolution& solution) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duet::milp
