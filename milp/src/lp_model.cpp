#include "duet/milp/lp_model.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "duet/milp/errors.h"

namespace duet::milp {

SparseMatrix SparseMatrix::transposed() const {
  SparseMatrix t;
  t.rows = cols;
  t.cols = rows;
  t.start.assign(static_cast<std::size_t>(rows) + 1, 0);
  for (int r : index) ++t.start[static_cast<std::size_t>(r) + 1];
  for (int i = 0; i < rows; ++i) t.start[i + 1] += t.start[i];
  t.index.resize(index.size());
  t.value.resize(value.size());
  std::vector<int> next(t.start.begin(), t.start.end() - 1);
  for (int j = 0; j < cols; ++j) {
    for (int k = start[j]; k < start[j + 1]; ++k) {
      const int p = next[index[k]]++;
      t.index[p] = j;
      t.value[p] = value[k];
    }
  }
  return t;
}

bool LpModel::hasIntegers() const {
  return std::any_of(is_integer.begin(), is_integer.end(), [](char c) { return c != 0; });
}

int LpModel::addColumn(double c, double lower, double upper, std::span<const int> rows,
                       std::span<const double> values, std::string col_name, bool integer) {
  if (rows.size() != values.size()) throw ModelError("addColumn: rows and values differ in size");
  for (int r : rows) {
    if (r < 0 || r >= numRows()) throw ModelError(fmt::format("addColumn: row index {} out of range", r));
  }
  if (!col_names.empty() || !col_name.empty()) {
    if (col_names.size() < cost.size()) {
      for (int j = static_cast<int>(col_names.size()); j < numCols(); ++j) col_names.push_back(colName(j));
    }
  }
  const int j = numCols();
  if (!col_names.empty() || !col_name.empty())
    col_names.push_back(col_name.empty() ? fmt::format("C{}", j) : std::move(col_name));
  cost.push_back(c);
  col_lower.push_back(lower);
  col_upper.push_back(upper);
  is_integer.push_back(integer ? 1 : 0);
  a.index.insert(a.index.end(), rows.begin(), rows.end());
  a.value.insert(a.value.end(), values.begin(), values.end());
  a.start.push_back(static_cast<int>(a.index.size()));
  a.cols = numCols();
  a.rows = numRows();
  return j;
}

int LpModel::addRow(double lower, double upper, std::span<const int> cols, std::span<const double> values,
                    std::string row_name) {
  if (cols.size() != values.size()) throw ModelError("addRow: cols and values differ in size");
  const int i = numRows();
  for (int c : cols) {
    if (c < 0 || c >= numCols()) throw ModelError(fmt::format("addRow: column index {} out of range", c));
  }
  // The new entries go to the end of their columns, in place: the entries behind each
  // touched column move right by the number of new entries before them (one pass from
  // the back, no reallocation while the vectors' capacity lasts; a copy of the whole
  // matrix per row made cut-heavy searches spend most of their time here).
  std::vector<int> order(cols.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return cols[x] < cols[y]; });
  const std::size_t old_nnz = a.index.size();
  a.index.resize(old_nnz + cols.size());
  a.value.resize(old_nnz + cols.size());
  std::size_t end = old_nnz;  // old end of the block behind the current touched column
  for (std::size_t q = order.size(); q > 0;) {
    // entries of the touched column cols[order[first..q)]
    const int j = cols[order[q - 1]];
    std::size_t first = q - 1;
    while (first > 0 && cols[order[first - 1]] == j) --first;
    const auto tail = static_cast<std::size_t>(a.start[j + 1]);  // old end of column j
    std::copy_backward(a.index.begin() + static_cast<std::ptrdiff_t>(tail),
                       a.index.begin() + static_cast<std::ptrdiff_t>(end),
                       a.index.begin() + static_cast<std::ptrdiff_t>(end + q));
    std::copy_backward(a.value.begin() + static_cast<std::ptrdiff_t>(tail),
                       a.value.begin() + static_cast<std::ptrdiff_t>(end),
                       a.value.begin() + static_cast<std::ptrdiff_t>(end + q));
    for (std::size_t k = first; k < q; ++k) {
      a.index[tail + k] = i;
      a.value[tail + k] = values[static_cast<std::size_t>(order[k])];
    }
    end = tail;
    q = first;
  }
  for (std::size_t k = 0, shift = 0; k <= static_cast<std::size_t>(numCols()); ++k) {
    // start[k] grows by the number of new entries in columns < k
    if (k > 0) {
      while (shift < order.size() && cols[order[shift]] == static_cast<int>(k) - 1) ++shift;
    }
    a.start[k] += static_cast<int>(shift);
  }
  if (!row_names.empty() || !row_name.empty()) {
    for (int r = static_cast<int>(row_names.size()); r < i; ++r) row_names.push_back(rowName(r));
    row_names.push_back(row_name.empty() ? fmt::format("R{}", i) : std::move(row_name));
  }
  row_lower.push_back(lower);
  row_upper.push_back(upper);
  a.rows = numRows();
  return i;
}

std::string LpModel::colName(int j) const {
  if (j >= 0 && j < static_cast<int>(col_names.size()) && !col_names[j].empty()) return col_names[j];
  return fmt::format("C{}", j);
}

std::string LpModel::rowName(int i) const {
  if (i >= 0 && i < static_cast<int>(row_names.size()) && !row_names[i].empty()) return row_names[i];
  return fmt::format("R{}", i);
}

double LpModel::objectiveValue(std::span<const double> x) const {
  double v = offset;
  for (int j = 0; j < numCols(); ++j) v += cost[j] * x[j];
  return v;
}

std::vector<double> LpModel::rowActivity(std::span<const double> x) const {
  std::vector<double> ax(static_cast<std::size_t>(numRows()), 0.0);
  for (int j = 0; j < numCols(); ++j) {
    if (x[j] == 0.0) continue;
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) ax[a.index[k]] += a.value[k] * x[j];
  }
  return ax;
}

void LpModel::validate() const {
  const auto n = static_cast<std::size_t>(numCols());
  const auto m = static_cast<std::size_t>(numRows());
  if (col_lower.size() != n || col_upper.size() != n || is_integer.size() != n)
    throw ModelError("LpModel: column arrays differ in size");
  if (!col_names.empty() && col_names.size() != n) throw ModelError("LpModel: col_names has the wrong size");
  if (row_upper.size() != m) throw ModelError("LpModel: row arrays differ in size");
  if (!row_names.empty() && row_names.size() != m) throw ModelError("LpModel: row_names has the wrong size");
  if (a.rows != numRows() || a.cols != numCols() || a.start.size() != n + 1 ||
      a.index.size() != a.value.size() || a.start.front() != 0 ||
      a.start.back() != static_cast<int>(a.index.size()))
    throw ModelError("LpModel: matrix shape does not match the row and column counts");
  std::vector<int> seen(m, -1);
  for (int j = 0; j < numCols(); ++j) {
    if (std::isnan(cost[j])) throw ModelError(fmt::format("LpModel: column {} has a NaN cost", colName(j)));
    if (std::isnan(col_lower[j]) || std::isnan(col_upper[j]) || col_lower[j] > col_upper[j] ||
        col_lower[j] == kInf || col_upper[j] == -kInf)
      throw ModelError(fmt::format("LpModel: column {} has invalid bounds [{}, {}]", colName(j), col_lower[j],
                                   col_upper[j]));
    if (a.start[j] > a.start[j + 1]) throw ModelError("LpModel: matrix column starts decrease");
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) {
      const int r = a.index[k];
      if (r < 0 || r >= numRows())
        throw ModelError(fmt::format("LpModel: column {} has row index {} out of range", colName(j), r));
      if (seen[r] == j)
        throw ModelError(fmt::format("LpModel: column {} has row {} twice", colName(j), rowName(r)));
      seen[r] = j;
      if (!std::isfinite(a.value[k]))
        throw ModelError(fmt::format("LpModel: entry ({}, {}) is not finite", rowName(r), colName(j)));
    }
  }
  for (int i = 0; i < numRows(); ++i) {
    if (std::isnan(row_lower[i]) || std::isnan(row_upper[i]) || row_lower[i] > row_upper[i] ||
        row_lower[i] == kInf || row_upper[i] == -kInf)
      throw ModelError(
          fmt::format("LpModel: row {} has invalid bounds [{}, {}]", rowName(i), row_lower[i], row_upper[i]));
  }
}

}  // namespace duet::milp
