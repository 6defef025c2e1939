// duet — LP solution, basis and status types shared by the simplex, presolve
// and branch-and-cut.
//
// Sign conventions (minimisation form; a maximisation model is solved as the
// minimisation of -c and reported in the model's own sense):
//   row_dual[i]  y_i   the multiplier of row i,  col_dual[j] d_j = c_j - a_j^T y
//   At an optimum:  d_j >= 0 when x_j is at its lower bound, <= 0 at its upper
//   bound, 0 when basic or free; y_i >= 0 when row i is at its lower bound,
//   <= 0 at its upper bound, 0 when the row is basic (inactive).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace duet::milp {

/// What the LP algorithm concluded. Only appended to (DESIGN §4.2).
enum class LpStatus : std::uint8_t {
  not_solved,
  optimal,
  infeasible,
  unbounded,
  time_limit,
  iteration_limit,
  numerical_error,
  interrupted,  ///< stopped by the cancel flag of the Termination (Ctrl-C, a user cancel)
};
inline std::string_view toString(LpStatus s) {
  switch (s) {
    case LpStatus::not_solved: return "not_solved";
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::unbounded: return "unbounded";
    case LpStatus::time_limit: return "time_limit";
    case LpStatus::iteration_limit: return "iteration_limit";
    case LpStatus::numerical_error: return "numerical_error";
    case LpStatus::interrupted: return "interrupted";
  }
  return "unknown";
}

/// Status of one variable (column, or the logical of a row) in a basis.
enum class VarStatus : std::uint8_t {
  basic,
  at_lower,
  at_upper,
  at_zero,   ///< nonbasic free variable, value 0
  fixed,     ///< nonbasic with lower == upper
};

/// A simplex basis: one status per column and per row (the row's logical /
/// slack variable). Exactly numRows() entries are `basic` in a valid basis.
struct Basis {
  std::vector<VarStatus> col_status;
  std::vector<VarStatus> row_status;
  [[nodiscard]] bool empty() const { return col_status.empty() && row_status.empty(); }
};

/// A primal-dual point of an LpModel in the model's own space.
struct LpSolution {
  std::vector<double> x;             ///< column values
  std::vector<double> row_activity;  ///< A x
  std::vector<double> row_dual;      ///< y
  std::vector<double> col_dual;      ///< reduced costs d = c - A^T y
  Basis basis;
};

}  // namespace duet::milp
