// duet — LP / MILP model.
//
// An LpModel describes
//
//     minimise (or maximise)   c^T x + offset
//     subject to               row_lower <= A x <= row_upper
//                              col_lower <=  x  <= col_upper
//                              x_j integer for j with is_integer[j]
//
// A is stored column-major (CSC). Infinite bounds are +/-kInf. A row with
// row_lower == row_upper is an equality, with both infinite it is free.
// The model is a plain value type: solvers copy what they need.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace duet::milp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class ObjSense { kMinimize, kMaximize };

/// Compressed sparse column matrix. Column j holds the entries
/// index[start[j] .. start[j+1]) (row ids) with the matching value[].
/// Row indices inside a column are not required to be sorted, but must be
/// unique.
struct SparseMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<int> start{0};   ///< size cols + 1
  std::vector<int> index;      ///< row of each entry
  std::vector<double> value;   ///< value of each entry

  [[nodiscard]] std::int64_t nonzeros() const { return static_cast<std::int64_t>(index.size()); }
  /// The transpose (CSR view of this matrix as a CSC of A^T).
  [[nodiscard]] SparseMatrix transposed() const;
};

class LpModel {
 public:
  std::string name;
  ObjSense sense = ObjSense::kMinimize;
  double offset = 0.0;              ///< constant added to the objective
  std::string objective_name = "obj";

  // Columns (size numCols()).
  std::vector<double> cost;
  std::vector<double> col_lower;
  std::vector<double> col_upper;
  std::vector<char> is_integer;     ///< 0 / 1
  std::vector<std::string> col_names;  ///< empty, or one per column

  // Rows (size numRows()).
  std::vector<double> row_lower;
  std::vector<double> row_upper;
  std::vector<std::string> row_names;  ///< empty, or one per row

  SparseMatrix a;                   ///< numRows() x numCols(), CSC

  [[nodiscard]] int numRows() const { return static_cast<int>(row_lower.size()); }
  [[nodiscard]] int numCols() const { return static_cast<int>(cost.size()); }
  [[nodiscard]] bool hasIntegers() const;

  /// Appends a column with the given entries (row ids must exist and be unique).
  int addColumn(double c, double lower, double upper, std::span<const int> rows,
                std::span<const double> values, std::string col_name = {}, bool integer = false);
  /// Appends a row. Costs O(nnz(A)) since A is column-major; solvers that add
  /// many rows (cutting planes) keep their own row store.
  int addRow(double lower, double upper, std::span<const int> cols, std::span<const double> values,
             std::string row_name = {});

  /// Name of column j / row i ("C<j>" / "R<i>" when the model has no names).
  [[nodiscard]] std::string colName(int j) const;
  [[nodiscard]] std::string rowName(int i) const;

  /// Objective value c^T x + offset for a primal point x.
  [[nodiscard]] double objectiveValue(std::span<const double> x) const;
  /// Row activities A x.
  [[nodiscard]] std::vector<double> rowActivity(std::span<const double> x) const;

  /// Throws duet::milp::ModelError when sizes disagree, indices are out of
  /// range or duplicated in a column, values are NaN, or a lower bound exceeds
  /// its upper bound. Message names the row / column and the value.
  void validate() const;
};

}  // namespace duet::milp
