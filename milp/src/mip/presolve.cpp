// duet — light MIP presolve (see presolve.h).
#include "mip/presolve.h"

#include <algorithm>
#include <cmath>

namespace duet::milp::mip {

namespace {

// Relative margin by which an implied bound must tighten a continuous column.
constexpr double kContinuousMargin = 1e-3;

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

PresolveStats presolveMip(LpModel& m, double tol, std::vector<double>* implied_lower,
                          std::vector<double>* implied_upper) {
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
  // Bounds in use: the model's, tightened. Integer columns get their
  // tightened bounds in the model at once; implied bounds of continuous
  // columns stay here (written to the model they would make the LP more
  // degenerate) except for the columns of rows whose coefficients were
  // tightened with them (those rows are equivalent only within the bounds).
  std::vector<double> cl = m.col_lower, cu = m.col_upper;
  std::vector<char> coef_row(static_cast<std::size_t>(nrows), 0);
  auto activityWith = [&](int i, const std::vector<double>& lb, const std::vector<double>& ub, double& amin,
                          double& amax, int& ninf_min, int& ninf_max) {
    amin = amax = 0.0;
    ninf_min = ninf_max = 0;
    for (std::size_t e = 0; e < rw.cols[i].size(); ++e) {
      const int j = rw.cols[i][e];
      const double a = rw.vals[i][e];
      const double lo = a > 0 ? a * lb[j] : a * ub[j];
      const double hi = a > 0 ? a * ub[j] : a * lb[j];
      if (std::isfinite(lo))
        amin += lo;
      else
        ++ninf_min;
      if (std::isfinite(hi))
        amax += hi;
      else
        ++ninf_max;
    }
  };
  auto activity = [&](int i, double& amin, double& amax, int& ninf_min, int& ninf_max) {
    activityWith(i, cl, cu, amin, amax, ninf_min, ninf_max);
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
        // redundant within the bounds in use; removed only when it is within
        // the model's bounds (an implied bound may come from this very row)
        double mmin, mmax;
        int kmin, kmax;
        activityWith(i, m.col_lower, m.col_upper, mmin, mmax, kmin, kmax);
        const double mscale = 1.0 + std::max(std::abs(mmin), std::abs(mmax));
        if (kmin == 0 && kmax == 0 && mmin >= L - 1e-9 * mscale && mmax <= U + 1e-9 * mscale) {
          keep[i] = 0;
          ++st.removed_rows;
          ++changes;
          continue;
        }
      }
      // bound tightening: integer columns rounded; continuous columns only by
      // a clear margin (an implied bound that merely repeats the rows would
      // add degeneracy and round-off, nothing else)
      for (std::size_t e = 0; e < rw.cols[i].size(); ++e) {
        const int j = rw.cols[i][e];
        const bool integer = m.is_integer[j] != 0;
        const double a = rw.vals[i][e];
        if (std::abs(a) < 1e-9) continue;
        const double lo_j = a > 0 ? a * cl[j] : a * cu[j];
        const double hi_j = a > 0 ? a * cu[j] : a * cl[j];
        // residual minimum / maximum activity without j
        double rmin = kInf, rmax = -kInf;
        if (std::isfinite(lo_j) ? nmin == 0 : nmin == 1) rmin = amin - (std::isfinite(lo_j) ? lo_j : 0.0);
        if (std::isfinite(hi_j) ? nmax == 0 : nmax == 1) rmax = amax - (std::isfinite(hi_j) ? hi_j : 0.0);
        double new_l = cl[j], new_u = cu[j];
        auto upTo = [&](double bnd) {
          if (integer)
            new_u = std::min(new_u, std::floor(bnd + 1e-6));
          else if (bnd < new_u - kContinuousMargin * std::max(1.0, std::abs(bnd)))
            new_u = bnd;
        };
        auto downTo = [&](double bnd) {
          if (integer)
            new_l = std::max(new_l, std::ceil(bnd - 1e-6));
          else if (bnd > new_l + kContinuousMargin * std::max(1.0, std::abs(bnd)))
            new_l = bnd;
        };
        if (std::isfinite(U) && std::isfinite(rmin)) {  // a x_j <= U - rmin
          const double bnd = (U - rmin) / a;
          if (a > 0)
            upTo(bnd);
          else
            downTo(bnd);
        }
        if (std::isfinite(L) && std::isfinite(rmax)) {  // a x_j >= L - rmax
          const double bnd = (L - rmax) / a;
          if (a > 0)
            downTo(bnd);
          else
            upTo(bnd);
        }
        if (std::abs(new_l) > 1e12) new_l = cl[j];
        if (std::abs(new_u) > 1e12) new_u = cu[j];
        if (!integer && new_l > new_u) {
          // crossing only by round-off: meet in the middle, else infeasible
          if (new_l - new_u > tol * std::max(1.0, std::abs(new_u))) {
            st.infeasible = true;
            return st;
          }
          new_l = new_u = 0.5 * (new_l + new_u);
        }
        if (new_l > new_u) {
          st.infeasible = true;
          return st;
        }
        if (new_l > cl[j] || new_u < cu[j]) {
          cl[j] = new_l;
          cu[j] = new_u;
          if (integer) {
            m.col_lower[j] = new_l;
            m.col_upper[j] = new_u;
          }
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
          if (!m.is_integer[j] || cl[j] != 0.0 || cu[j] != 1.0) continue;
          // normalised to "sum s*a x <= s*bound"
          const double s = le ? 1.0 : -1.0;
          const double a = s * rw.vals[i][e];
          const double M = le ? amax : -amin;
          const double b = le ? U : -L;
          if ((le ? nmax : nmin) != 0) continue;
          if (a > 0) {
            // x_j = 0 leaves the row slack: a_j and the bound drop by d
            const double d = b - (M - a);
            if (d > 1e-7 * std::max(1.0, std::abs(a)) && d < a - 1e-9) {
              rw.vals[i][e] = s * (a - d);
              if (le)
                m.row_upper[i] = U - d;
              else
                m.row_lower[i] = L + d;
              coef_row[i] = 1;
              ++st.tightened_coefficients;
              ++changes;
              break;  // bounds of the row changed: recompute on the next pass
            }
          } else if (a < 0) {
            // x_j = 1 leaves the row slack (M is the maximum with x_j = 0):
            // a_j rises by d, e.g. x <= U y with x <= u < U becomes x <= u y
            const double d = b - (M + a);
            if (d > 1e-7 * std::max(1.0, std::abs(a)) && d < -a - 1e-9) {
              rw.vals[i][e] = s * (a + d);
              coef_row[i] = 1;
              ++st.tightened_coefficients;
              ++changes;
              break;
            }
          }
        }
      }
    }
    if (changes == 0) break;
  }
  // the rows tightened with implied continuous bounds keep those bounds
  for (int i = 0; i < nrows; ++i)
    if (coef_row[i])  // removed later or not: it was equivalent only within them
      for (int j : rw.cols[i])
        if (!m.is_integer[j] && (cl[j] > m.col_lower[j] || cu[j] < m.col_upper[j])) {
          m.col_lower[j] = cl[j];
          m.col_upper[j] = cu[j];
          ++st.applied_continuous_bounds;
        }
  fromRows(m, rw, keep);
  if (implied_lower) *implied_lower = std::move(cl);
  if (implied_upper) *implied_upper = std::move(cu);
  return st;
}

}  // namespace duet::milp::mip
