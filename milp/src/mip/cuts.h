// duet — cutting-plane math of the branch-and-cut solver (internal).
//
// All cuts are returned in the form  sum_k vals[k] * x[cols[k]] >= rhs  over
// the structural columns.
//
// Gomory mixed-integer cut (Gomory 1960; Cornuejols 2008, "Valid inequalities
// for mixed integer linear programs", Section 5.1). From an optimal tableau row
//     x_b + sum_{k nonbasic} a_k t_k = beta,
// where t_k >= 0 is the distance of nonbasic variable k from its active bound
// (t_k = v_k - l_k at the lower bound, u_k - v_k at the upper bound), x_b
// integer and f0 = beta - floor(beta) in (0, 1):
//     sum_{k int, f_k <= f0} f_k / f0 t_k + sum_{k int, f_k > f0} (1 - f_k)/(1 - f0) t_k
//   + sum_{k cont, a_k > 0} a_k / f0 t_k + sum_{k cont, a_k < 0} -a_k / (1 - f0) t_k  >= 1
// with f_k = a_k - floor(a_k). Row logicals s_i = a_i^T x are substituted back
// through their rows; a logical is integer when its row has integer
// coefficients on integer columns only and the active bound is integral.
// O(n + m + nnz of the substituted rows).
//
// Lifted knapsack cover (Balas 1975; Wolsey, Integer Programming, Ch. 9.3).
// For a row sum_j a_j x_j <= b over binary columns (negative a_j complemented,
// x_j -> 1 - x_j), a cover C with sum_C a_j > b gives sum_C x_j <= |C| - 1; it
// is extended by every j with a_j >= max_C a_j. C is chosen greedily by
// (1 - x*_j) / a_j and made minimal. O(k log k) for a row of length k.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "duet/milp/lp_solution.h"

namespace duet::milp::mip {

/// Largest f = frac(beta / delta) for which a c-MIR cut is built (the
/// smallest is 0.05). f close to 1 gives large continuous coefficients
/// 1 / (delta (1 - f)), which makeCutSafe's dynamism check bounds; rows with a
/// small rhs against a big-M coefficient (demand d against x <= U y,
/// f = 1 - d / U) need it: with 0.95, fixnet6's node rows gave no cut.
inline constexpr double kMirMaxFraction = 0.999;

struct SparseRow {
  std::vector<int> cols;
  std::vector<double> vals;
};

/// sum vals x >= rhs.
struct Cut {
  std::vector<int> cols;
  std::vector<double> vals;
  double rhs = 0.0;
};

/// Everything GMI needs besides the tableau row. Arrays over n + m variables
/// (structural columns, then the row logicals s_i = a_i^T x).
struct TableauContext {
  int n = 0;
  int m = 0;
  std::span<const double> lower;      ///< n + m
  std::span<const double> upper;      ///< n + m
  std::span<const VarStatus> status;  ///< n + m
  std::span<const char> is_integer;   ///< n + m (logicals: integral rows)
  std::span<const SparseRow> rows;    ///< m: row i over the structural columns
  double min_fraction = 0.005;        ///< f0 must lie in [min_fraction, 1 - min_fraction]
  double zero_tol = 1e-11;            ///< tableau entries below this are 0
};

/// GMI cut from tableau row `row` (n + m entries) of basic variable with
/// value `beta`. Nullopt when f0 is too close to 0/1 or a free nonbasic
/// variable has a nonzero entry.
[[nodiscard]] std::optional<Cut> gomoryMixedInteger(std::span<const double> row, double beta,
                                                    const TableauContext& ctx);

/// Lifted cover cut for a row lower <= a^T x <= upper whose columns are all
/// binary (bounds [0, 1]) and integer; tries the <= side and the >= side.
/// Nullopt when the row does not qualify or no violated cover is found.
[[nodiscard]] std::optional<Cut> knapsackCover(const SparseRow& row, double lower, double upper,
                                               std::span<const double> x, std::span<const double> col_lower,
                                               std::span<const double> col_upper,
                                               std::span<const char> is_integer, double min_violation);

/// Complemented mixed-integer rounding cut (Marchand & Wolsey 2001) from one
/// row lower <= a^T x <= upper (each finite side is tried as a "<=" row).
/// Continuous columns are substituted by their distance to the nearer finite
/// bound (y >= 0; terms with positive coefficient are dropped, the others form
/// s >= 0), integer columns by their distance to the nearer finite bound
/// (z >= 0). For a divisor delta > 0 taken from the integer coefficients
/// (and delta/2, /4, /8 of the best) and f = frac(beta / delta) in
/// [0.05, 0.999], the MIR inequality
///     sum_j (floor(a_j/delta) + max(0, frac(a_j/delta) - f)/(1 - f)) z_j
///       - s / (delta (1 - f))  <=  floor(beta / delta)
/// is valid; the most violated one (by efficacy) is returned, mapped back to x.
/// O(k * #divisors) for a row of length k.
[[nodiscard]] std::optional<Cut> mixedIntegerRounding(const SparseRow& row, double lower, double upper,
                                                      std::span<const double> x,
                                                      std::span<const double> col_lower,
                                                      std::span<const double> col_upper,
                                                      std::span<const char> is_integer, double min_violation);

/// A variable bound of a continuous column x_j through a binary column:
/// x_j <= coef * x_col (upper) or x_j >= coef * x_col (lower). col < 0: none.
struct VariableBound {
  int col = -1;
  double coef = 0.0;
};

/// Finds variable bounds among two-term rows  a x_j + b x_k <= 0  (or >= 0)
/// with x_j continuous and x_k binary; the first one found per column wins.
/// vlb and vub get one entry per column.
void detectVariableBounds(std::span<const SparseRow> rows, std::span<const double> lower,
                          std::span<const double> upper, std::span<const double> col_lower,
                          std::span<const double> col_upper, std::span<const char> is_integer,
                          std::vector<VariableBound>& vlb, std::vector<VariableBound>& vub);

/// Input of aggregatedMir: the model rows (row-wise and column-wise), the LP
/// point and the global bounds.
struct AggregationContext {
  std::span<const SparseRow> rows;  ///< model rows
  std::span<const double> lower;    ///< row lower bounds
  std::span<const double> upper;    ///< row upper bounds
  std::span<const int> col_start;   ///< column-wise copy of the same rows (CSC)
  std::span<const int> col_index;
  std::span<const double> col_value;
  std::span<const double> x;
  std::span<const double> col_lower;
  std::span<const double> col_upper;
  std::span<const char> is_integer;
  std::span<const VariableBound> vlb;  ///< empty or one per column
  std::span<const VariableBound> vub;
  int max_aggregation = 5;        ///< rows in one aggregation at most
  int max_start_rows = 1000;      ///< starting row sides tried at most
  std::size_t max_length = 1000;  ///< aggregated rows longer than this are given up
  double min_violation = 1e-6;
  double min_efficacy = 1e-4;
  double max_fraction = kMirMaxFraction;  ///< largest frac(beta / delta) used
};

/// Aggregated c-MIR (Marchand & Wolsey 2001). From every row side that is
/// tight at x* and has a continuous column, rows are summed (positive
/// multipliers on "<=" sides) along a path: the continuous column farthest
/// from its bounds (simple or variable) is eliminated through another tight
/// row containing it, the shortest one, up to max_aggregation rows. After
/// each step the aggregate gets the c-MIR treatment: continuous columns are
/// written as y >= 0 from their nearest bound, variable bounds included
/// (x_j = c x_k - y moves c a_j onto the binary x_k), integer columns are
/// complemented to the nearer bound; divisors are the integer coefficients
/// of columns strictly inside their bounds and 1, then the best divided by
/// 2, 4, 8; then complementing single integer columns is tried. The first
/// violated cut of a path (efficacy at least min_efficacy) is kept.
/// O(start rows * max_aggregation * (aggregate length * divisors)).
[[nodiscard]] std::vector<Cut> aggregatedMir(const AggregationContext& ctx);

struct CutSafety {
  double tiny = 1e-9;         ///< relative: |a_j| < tiny * max|a| is dropped
  double max_dynamism = 1e6;  ///< max|a| / min|a| at most
};

/// Drops tiny coefficients with a bound-safe relaxation of rhs, rejects
/// (returns false) cuts with unbounded relaxations, too much dynamism or no
/// coefficient left; scales the cut so that max|a| = 1.
[[nodiscard]] bool makeCutSafe(Cut& cut, std::span<const double> col_lower, std::span<const double> col_upper,
                               const CutSafety& safety);

/// rhs - a^T x  (positive when x violates the cut).
[[nodiscard]] double cutViolation(const Cut& cut, std::span<const double> x);
/// Violation / ||a||_2.
[[nodiscard]] double cutEfficacy(const Cut& cut, std::span<const double> x);

}  // namespace duet::milp::mip
