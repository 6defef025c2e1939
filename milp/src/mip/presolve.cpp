// duet — light MIP presolve (see presolve.h).
#include "mip/presolve.h"

#include <algorithm>
#include <cmath>

namespace duet::milp::mip {

namespace {

struct RowWise {
  std::vector<std::vector<int>> cols;
  std::vector<std::vector<double>> vals;
};

RowWise toRows(const LpModel& m) {
  RowWise r;
  r.cols.resize(static_cast<std::size_t>(m.numRows()));
  r.vals.resize(static_cast<std::size_t>(m.numRows()));
  for (int j = 0; j < m.numCols(); ++j)
    for (int e = m.a.start[j]; e < m.a.start[j + 1]; ++e) {
      r.cols[m.a.index[e]].push_back(j);
      r.vals[m.a.index[e]].push_back(m.a.value[e]);
    }
  return r;
}

void fromRows(LpModel& m, const RowWise& r, const std::vector<char>& keep) {
  const int n = m.numCols();
  std::vector<int> newidx(r.cols.size(), -1);
  int mm = 0;
  for (std::size_t i = 0; i < r.cols.size(); ++i)
    if (keep[i]) newidx[i] = mm++;
  std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t i = 0; i < r.cols.size(); ++i)
    if (keep[i])
      for (std::size_t e = 0; e < r.cols[i].size(); ++e)
        if (r.vals[i][e] != 0.0) ++count[r.cols[i][e] + 1];
  SparseMatrix a;
  a.rows = mm;
  a.cols = n;
  a.start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) a.start[j + 1] = a.start[j] + count[j + 1];
  a.index.resize(static_cast<std::size_t>(a.start[n]));
  a.value.resize(static_cast<std::size_t>(a.start[n]));
  std::vector<int> pos(a.start.begin(), a.start.end() - 1);
  for (std::size_t i = 0; i < r.cols.size(); ++i)
    if (keep[i])
      for (std::size_t e = 0; e < r.cols[i].size(); ++e)
        if (r.vals[i][e] != 0.0) {
          const int j = r.cols[i][e];
          a.index[pos[j]] = newidx[i];
          a.value[pos[j]] = r.vals[i][e];
          ++pos[j];
        }
  std::vector<double> lo, up;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < r.cols.size(); ++i)
    if (keep[i]) {
      lo.push_back(m.row_lower[i]);
      up.push_back(m.row_upper[i]);
      if (!m.row_names.empty()) names.push_back(m.row_names[i]);
    }
  m.row_lower = std::move(lo);
  m.row_upper = std::move(up);
  m.row_names = std::move(names);
  m.a = std::move(a);
}

}  // namespace

PresolveStats presolveMip(LpModel& m, double tol) {
  PresolveStats st;
  const int n = m.numCols();
  for (int j = 0; j < n; ++j) {
    if (!m.is_integer[j]) continue;
    const double l = std::ceil(m.col_lower[j] - tol), u = std::floor(m.col_upper[j] + tol);
    if (l != m.col_lower[j] && std::isfinite(m.col_lower[j])) m.col_lower[j] = l;
    if (u != m.col_upper[j] && std::isfinite(m.col_upper[j])) m.col_upper[j] = u;
    if (m.col_lower[j] > m.col_upper[j]) {
      st.infeasible = true;
      return st;
    }
  }
  RowWise rw = toRows(m);
  const int nrows = m.numRows();
  std::vector<char> keep(static_cast<std::size_t>(nrows), 1);
  auto activity = [&](int i, double& amin, double& amax, int& ninf_min, int& ninf_max) {
    amin = amax = 0.0;
    ninf_min = ninf_max = 0;
    for (std::size_t e = 0; e < rw.cols[i].size(); ++e) {
      const int j = rw.cols[i][e];
      const double a = rw.vals[i][e];
      const double lo = a > 0 ? a * m.col_lower[j] : a * m.col_upper[j];
      const double hi = a > 0 ? a * m.col_upper[j] : a * m.col_lower[j];
      if (std::isfinite(lo)) amin += lo; else ++ninf_min;
      if (std::isfinite(hi)) amax += hi; else ++ninf_max;
    }
  };
  for (int pass = 0; pass < 5; ++pass) {
    int changes = 0;
    for (int i = 0; i < nrows; ++i) {
      if (!keep[i]) continue;
      double amin, amax;
      int nmin, nmax;
      activity(i, amin, amax, nmin, nmax);
      const double L = m.row_lower[i], U = m.row_upper[i];
      const double scale = 1.0 + std::max(std::abs(amin), std::abs(amax));
      if ((nmin == 0 && amin > U + tol * std::max(1.0, std::abs(U))) ||
          (nmax == 0 && amax < L - tol * std::max(1.0, std::abs(L)))) {
        st.infeasible = true;
        return st;
      }
      if (nmin == 0 && nmax == 0 && amin >= L - 1e-9 * scale && amax <= U + 1e-9 * scale) {
        keep[i] = 0;
        ++st.removed_rows;
        ++changes;
        continue;
      }
      // bound tightening on integer columns
      for (std::size_t e = 0; e < rw.cols[i].size(); ++e) {
        const int j = rw.cols[i][e];
        if (!m.is_integer[j]) continue;
        const double a = rw.vals[i][e];
        if (std::abs(a) < 1e-9) continue;
        const double lo_j = a > 0 ? a * m.col_lower[j] : a * m.col_upper[j];
        const double hi_j = a > 0 ? a * m.col_upper[j] : a * m.col_lower[j];
        // residual minimum / maximum activity without j
        double rmin = kInf, rmax = -kInf;
        if (std::isfinite(lo_j) ? nmin == 0 : nmin == 1) rmin = amin - (std::isfinite(lo_j) ? lo_j : 0.0);
        if (std::isfinite(hi_j) ? nmax == 0 : nmax == 1) rmax = amax - (std::isfinite(hi_j) ? hi_j : 0.0);
        double new_l = m.col_lower[j], new_u = m.col_upper[j];
        if (std::isfinite(U) && std::isfinite(rmin)) {  // a x_j <= U - rmin
          const double bnd = (U - rmin) / a;
          if (a > 0) new_u = std::min(new_u, std::floor(bnd + 1e-6));
          else new_l = std::max(new_l, std::ceil(bnd - 1e-6));
        }
        if (std::isfinite(L) && std::isfinite(rmax)) {  // a x_j >= L - rmax
          const double bnd = (L - rmax) / a;
          if (a > 0) new_l = std::max(new_l, std::ceil(bnd - 1e-6));
          else new_u = std::min(new_u, std::floor(bnd + 1e-6));
        }
        if (std::abs(new_l) > 1e12) new_l = m.col_lower[j];
        if (std::abs(new_u) > 1e12) new_u = m.col_upper[j];
        if (new_l > new_u) {
          st.infeasible = true;
          return st;
        }
        if (new_l > m.col_lower[j] || new_u < m.col_upper[j]) {
          m.col_lower[j] = new_l;
          m.col_upper[j] = new_u;
          ++st.tightened_bounds;
          ++changes;
          activity(i, amin, amax, nmin, nmax);
        }
      }
      // coefficient tightening (binary columns, one-sided rows)
      for (int side = 0; side < 2; ++side) {
        const bool le = side == 0;
        if (le ? (!std::isfinite(U) || std::isfinite(L)) : (!std::isfinite(L) || std::isfinite(U))) continue;
        for (std::size_t e = 0; e < rw.cols[i].size(); ++e) {
          activity(i, amin, amax, nmin, nmax);
          const int j = rw.cols[i][e];
          if (!m.is_integer[j] || m.col_lower[j] != 0.0 || m.col_upper[j] != 1.0) continue;
          // normalised to "sum s*a x <= s*bound"
          const double s = le ? 1.0 : -1.0;
          const double a = s * rw.vals[i][e];
          const double M = le ? amax : -amin;
          if ((le ? nmax : nmin) != 0 || a <= 0) continue;
          const double b = le ? U : -L;
          const double d = b - (M - a);
          if (d > 1e-7 * std::max(1.0, std::abs(a)) && d < a - 1e-9) {
            rw.vals[i][e] = s * (a - d);
            if (le) m.row_upper[i] = U - d;
            else m.row_lower[i] = L + d;
            ++st.tightened_coefficients;
            ++changes;
            break;  // bounds of the row changed: recompute on the next pass
          }
        }
      }
    }
    if (changes == 0) break;
  }
  fromRows(m, rw, keep);
  return st;
}

}  // namespace duet::milp::mip
