// Independent checks of LP answers: KKT conditions for optimal points, Farkas
// certificates for infeasible LPs, primal rays for unbounded ones. Used by the
// simplex tests; independent of the solver's internals.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "duet/milp/dual_simplex.h"
#include "duet/milp/lp_model.h"

namespace duet::milp::testing {

struct Check {
  bool ok = true;
  std::string why;
  void fail(std::string w) {
    if (ok) why = std::move(w);
    ok = false;
  }
};

/// Optimality certificate: primal feasibility, d = c - A^T y, sign conditions
/// implied by complementary slackness (a multiplier may only be nonzero with
/// the right sign on an active bound), and primal = dual objective.
inline Check checkOptimal(const LpModel& m, const LpResult& r, double tol = 1e-6) {
  Check c;
  const auto& s = r.solution;
  const int n = m.numCols(), rows = m.numRows();
  if (static_cast<int>(s.x.size()) != n || static_cast<int>(s.row_dual.size()) != rows) {
    c.fail("sizes");
    return c;
  }
  const double sg = m.sense == ObjSense::kMaximize ? -1.0 : 1.0;
  auto act = m.rowActivity(s.x);
  auto feas = [&](double v, double lo, double up) {
    return v >= lo - tol * (1 + std::abs(lo)) && v <= up + tol * (1 + std::abs(up));
  };
  for (int j = 0; j < n; ++j)
    if (!feas(s.x[j], m.col_lower[j], m.col_upper[j])) c.fail("column bound " + std::to_string(j));
  for (int i = 0; i < rows; ++i)
    if (!feas(act[i], m.row_lower[i], m.row_upper[i])) c.fail("row bound " + std::to_string(i));
  // reduced costs recomputed here
  std::vector<double> d(m.cost.begin(), m.cost.end());
  for (int j = 0; j < n; ++j)
    for (int k = m.a.start[j]; k < m.a.start[j + 1]; ++k) d[j] -= m.a.value[k] * s.row_dual[m.a.index[k]];
  double dual_obj = m.offset;
  auto signOk = [&](double mult, double v, double lo, double up, double& dobj) {
    // minimisation-sense multiplier mult: > 0 needs v at lo, < 0 needs v at up
    const double atol = 1e-5 * (1 + std::abs(v));
    if (mult > tol) {
      if (!std::isfinite(lo) || v > lo + atol) return false;
      dobj += mult * lo;
    } else if (mult < -tol) {
      if (!std::isfinite(up) || v < up - atol) return false;
      dobj += mult * up;
    } else {
      dobj += mult * v;  // tiny multiplier: its term is round-off
    }
    return true;
  };
  double dmin = 0.0;  // dual objective in minimisation sense (without offset)
  for (int j = 0; j < n; ++j)
    if (!signOk(sg * d[j], s.x[j], m.col_lower[j], m.col_upper[j], dmin)) c.fail("reduced cost sign " + std::to_string(j));
  for (int i = 0; i < rows; ++i)
    if (!signOk(sg * s.row_dual[i], act[i], m.row_lower[i], m.row_upper[i], dmin)) c.fail("row dual sign " + std::to_string(i));
  dual_obj += sg * dmin;
  const double pobj = m.objectiveValue(s.x);
  if (std::abs(pobj - dual_obj) > 1e-6 * (1 + std::abs(pobj))) c.fail("duality gap " + std::to_string(pobj - dual_obj));
  if (std::abs(pobj - r.objective) > 1e-7 * (1 + std::abs(pobj))) c.fail("reported objective");
  return c;
}

/// Farkas: max { (A^T y)^T x : x in col box } < min { y^T r : r in row box }.
inline Check checkInfeasible(const LpModel& m, const LpResult& r) {
  Check c;
  const auto& y = r.farkas_y;
  const int n = m.numCols(), rows = m.numRows();
  if (static_cast<int>(y.size()) != rows) {
    c.fail("no Farkas vector");
    return c;
  }
  double ymax = 0.0;
  for (double v : y) ymax = std::max(ymax, std::abs(v));
  if (ymax == 0.0) {
    c.fail("zero Farkas vector");
    return c;
  }
  const double eps = 1e-9 * ymax;
  double rowmin = 0.0, colmax = 0.0, mag = 0.0;
  for (int i = 0; i < rows; ++i) {
    if (std::abs(y[i]) <= eps) continue;
    const double b = y[i] > 0 ? m.row_lower[i] : m.row_upper[i];
    if (!std::isfinite(b)) {
      c.fail("Farkas uses an infinite row bound " + std::to_string(i));
      return c;
    }
    rowmin += y[i] * b;
    mag += std::abs(y[i] * b);
  }
  for (int j = 0; j < n; ++j) {
    double z = 0.0, zabs = 0.0;
    for (int k = m.a.start[j]; k < m.a.start[j + 1]; ++k) {
      z += m.a.value[k] * y[m.a.index[k]];
      zabs += std::abs(m.a.value[k] * y[m.a.index[k]]);
    }
    if (std::abs(z) <= 1e-9 * (1 + zabs)) continue;
    const double b = z > 0 ? m.col_upper[j] : m.col_lower[j];
    if (!std::isfinite(b)) {
      c.fail("Farkas uses an infinite column bound " + std::to_string(j));
      return c;
    }
    colmax += z * b;
    mag += std::abs(z * b);
  }
  if (!(rowmin - colmax > 1e-9 * (1 + mag))) c.fail("Farkas inequality fails: " + std::to_string(rowmin - colmax));
  return c;
}

/// Unbounded: x primal feasible and r a ray of the recession cone with improving cost.
inline Check checkUnbounded(const LpModel& m, const LpResult& r, double tol = 1e-6) {
  Check c;
  const int n = m.numCols(), rows = m.numRows();
  const auto& ray = r.primal_ray;
  if (static_cast<int>(ray.size()) != n) {
    c.fail("no ray");
    return c;
  }
  double rmax = 0.0;
  for (double v : ray) rmax = std::max(rmax, std::abs(v));
  if (rmax == 0.0) {
    c.fail("zero ray");
    return c;
  }
  const double eps = 1e-9 * rmax;
  for (int j = 0; j < n; ++j) {
    if (ray[j] > eps && std::isfinite(m.col_upper[j])) c.fail("ray leaves column upper bound");
    if (ray[j] < -eps && std::isfinite(m.col_lower[j])) c.fail("ray leaves column lower bound");
  }
  auto ar = m.rowActivity(ray);
  for (int i = 0; i < rows; ++i) {
    if (ar[i] > eps * 10 && std::isfinite(m.row_upper[i])) c.fail("ray leaves row upper bound");
    if (ar[i] < -eps * 10 && std::isfinite(m.row_lower[i])) c.fail("ray leaves row lower bound");
  }
  double cr = 0.0;
  for (int j = 0; j < n; ++j) cr += m.cost[j] * ray[j];
  if (m.sense == ObjSense::kMaximize) cr = -cr;
  if (!(cr < -1e-9 * rmax)) c.fail("ray does not improve the objective");
  // and the point is feasible
  const auto& x = r.solution.x;
  auto act = m.rowActivity(x);
  for (int j = 0; j < n; ++j)
    if (x[j] < m.col_lower[j] - tol * (1 + std::abs(m.col_lower[j])) ||
        x[j] > m.col_upper[j] + tol * (1 + std::abs(m.col_upper[j])))
      c.fail("unbounded: x violates a column bound");
  for (int i = 0; i < rows; ++i)
    if (act[i] < m.row_lower[i] - tol * (1 + std::abs(m.row_lower[i])) ||
        act[i] > m.row_upper[i] + tol * (1 + std::abs(m.row_upper[i])))
      c.fail("unbounded: x violates a row bound");
  return c;
}

}  // namespace duet::milp::testing
