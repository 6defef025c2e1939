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

#include "duet/base/enum_names.h"

namespace duet::milp {

/// What the LP algorithm concluded. Only appended to (DESIGN §4.2).
enum class LpStatus : std::uint8_t {
  kNotSolved,
  kOptimal,
  kInfeasible,
  kUnbounded,
  kTimeLimit,
  kIterationLimit,
  kNumericalError,
  kInterrupted,  ///< stopped by the cancel flag of the Termination (Ctrl-C, a user cancel)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(LpStatus) {
  return duet::EnumNames<LpStatus, 8>{{{LpStatus::kNotSolved, "not_solved"}, {LpStatus::kOptimal, "optimal"}, {LpStatus::kInfeasible, "infeasible"}, {LpStatus::kUnbounded, "unbounded"}, {LpStatus::kTimeLimit, "time_limit"}, {LpStatus::kIterationLimit, "iteration_limit"}, {LpStatus::kNumericalError, "numerical_error"}, {LpStatus::kInterrupted, "interrupted"}}};
}

/// Status of one variable (column, or the logical of a row) in a basis.
enum class VarStatus : std::uint8_t {
  kBasic,
  kAtLower,
  kAtUpper,
  kAtZero,   ///< nonbasic free variable, value 0
  kFixed,     ///< nonbasic with lower == upper
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(VarStatus) {
  return duet::EnumNames<VarStatus, 5>{{{VarStatus::kBasic, "basic"}, {VarStatus::kAtLower, "at_lower"}, {VarStatus::kAtUpper, "at_upper"}, {VarStatus::kAtZero, "at_zero"}, {VarStatus::kFixed, "fixed"}}};
}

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
