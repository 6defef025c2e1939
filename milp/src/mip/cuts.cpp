// duet — cutting-plane math (see cuts.h).
#include "mip/cuts.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "duet/milp/lp_model.h"

namespace duet::milp::mip {

namespace {
double frac(double v) { return v - std::floor(v); }
bool isIntegral(double v) { return std::isfinite(v) && std::abs(v - std::round(v)) <= 1e-9; }
}  // namespace

std::optional<Cut> gomoryMixedInteger(std::span<const double> row, double beta, const TableauContext& ctx) {
  const int nv = ctx.n + ctx.m;
  if (static_cast<int>(row.size()) != nv) return std::nullopt;
  const double f0 = frac(beta);
  if (f0 < ctx.min_fraction || f0 > 1.0 - ctx.min_fraction) return std::nullopt;
  std::vector<double> coef(static_cast<std::size_t>(ctx.n), 0.0);
  double rhs = 1.0;
  // Adds g * t_k with t_k expressed in x.
  auto addTerm = [&](int k, double g) -> bool {
    const bool at_upper = ctx.status[k] == VarStatus::at_upper;
    const double bound = at_upper ? ctx.upper[k] : ctx.lower[k];
    if (!std::isfinite(bound)) return false;
    const double sign = at_upper ? -1.0 : 1.0;  // t = sign * (v - bound)
    // g * sign * v  -  g * sign * bound
    rhs += g * sign * bound;
    if (k < ctx.n) {
      coef[k] += g * sign;
    } else {
      const SparseRow& r = ctx.rows[k - ctx.n];
      for (std::size_t e = 0; e < r.cols.size(); ++e) coef[r.cols[e]] += g * sign * r.vals[e];
    }
    return true;
  };
  for (int k = 0; k < nv; ++k) {
    const VarStatus st = ctx.status[k];
    if (st == VarStatus::basic || st == VarStatus::fixed) continue;
    const double alpha = row[k];
    if (std::abs(alpha) <= ctx.zero_tol) continue;
    if (st == VarStatus::at_zero) return std::nullopt;
    const bool at_upper = st == VarStatus::at_upper;
    if (ctx.lower[k] == ctx.upper[k]) continue;  // fixed in value: t_k = 0
    const double a = at_upper ? -alpha : alpha;  // coefficient of t_k in x_b + sum a_k t_k = beta
    const double bound = at_upper ? ctx.upper[k] : ctx.lower[k];
    double g;
    if (ctx.is_integer[k] && isIntegral(bound)) {
      const double fk = frac(a);
      g = fk <= f0 ? fk / f0 : (1.0 - fk) / (1.0 - f0);
    } else {
      g = a > 0 ? a / f0 : -a / (1.0 - f0);
    }
    if (g == 0.0) continue;
    if (!addTerm(k, g)) return std::nullopt;
  }
  Cut cut;
  for (int j = 0; j < ctx.n; ++j)
    if (coef[j] != 0.0) {
      cut.cols.push_back(j);
      cut.vals.push_back(coef[j]);
    }
  cut.rhs = rhs;
  if (cut.cols.empty()) return std::nullopt;
  return cut;
}

std::optional<Cut> knapsackCover(const SparseRow& row, double lower, double upper, std::span<const double> x,
                                 std::span<const double> col_lower, std::span<const double> col_upper,
                                 std::span<const char> is_integer, double min_violation) {
  const std::size_t k = row.cols.size();
  if (k < 2) return std::nullopt;
  for (std::size_t e = 0; e < k; ++e) {
    const int j = row.cols[e];
    if (!is_integer[j] || col_lower[j] != 0.0 || col_upper[j] != 1.0) return std::nullopt;
  }
  for (int side = 0; side < 2; ++side) {
    // side 0: a^T x <= upper; side 1: -a^T x <= -lower.
    const double b0 = side == 0 ? upper : -lower;
    if (!std::isfinite(b0)) continue;
    const double s = side == 0 ? 1.0 : -1.0;
    std::vector<double> w(k), y(k);
    std::vector<char> comp(k, 0);
    double b = b0;
    for (std::size_t e = 0; e < k; ++e) {
      double a = s * row.vals[e];
      double v = x[row.cols[e]];
      if (a < 0) {  // x = 1 - xbar
        comp[e] = 1;
        b -= a;
        a = -a;
        v = 1.0 - v;
      }
      w[e] = a;
      y[e] = std::clamp(v, 0.0, 1.0);
    }
    if (b < 0) continue;  // infeasible row; presolve / LP sees it
    const double total = std::accumulate(w.begin(), w.end(), 0.0);
    if (total <= b + 1e-9) continue;  // no cover exists
    std::vector<std::size_t> order(k);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
      return (1.0 - y[p]) * w[q] < (1.0 - y[q]) * w[p];
    });
    std::vector<char> in_cover(k, 0);
    double sum = 0.0;
    for (std::size_t e : order) {
      if (sum > b + 1e-9) break;
      in_cover[e] = 1;
      sum += w[e];
    }
    if (sum <= b + 1e-9) continue;
    // Make minimal: drop items with the largest y... try removing those with smallest y first.
    std::vector<std::size_t> members;
    for (std::size_t e : order)
      if (in_cover[e]) members.push_back(e);
    std::stable_sort(members.begin(), members.end(), [&](std::size_t p, std::size_t q) { return y[p] < y[q]; });
    for (std::size_t e : members)
      if (sum - w[e] > b + 1e-9) {
        in_cover[e] = 0;
        sum -= w[e];
      }
    double cover_size = 0.0, lhs = 0.0, wmax = 0.0;
    for (std::size_t e = 0; e < k; ++e)
      if (in_cover[e]) {
        cover_size += 1.0;
        lhs += y[e];
        wmax = std::max(wmax, w[e]);
      }
    // extension
    std::vector<char> in_cut = in_cover;
    for (std::size_t e = 0; e < k; ++e)
      if (!in_cut[e] && w[e] >= wmax) {
        in_cut[e] = 1;
        lhs += y[e];
      }
    const double rhs_y = cover_size - 1.0;
    if (lhs - rhs_y <= min_violation) continue;
    // sum_{cut} y_e <= rhs_y, y_e = x or 1 - x  ->  as ">=":  -sum ... >= -rhs
    Cut cut;
    double r = rhs_y;
    for (std::size_t e = 0; e < k; ++e) {
      if (!in_cut[e]) continue;
      cut.cols.push_back(row.cols[e]);
      if (comp[e]) {  // y = 1 - x: contributes 1 - x
        r -= 1.0;
        cut.vals.push_back(1.0);  // -(-x)
      } else {
        cut.vals.push_back(-1.0);
      }
    }
    cut.rhs = -r;
    return cut;
  }
  return std::nullopt;
}

bool makeCutSafe(Cut& cut, std::span<const double> col_lower, std::span<const double> col_upper,
                 const CutSafety& safety) {
  if (!std::isfinite(cut.rhs)) return false;
  double maxabs = 0.0;
  for (double v : cut.vals) {
    if (!std::isfinite(v)) return false;
    maxabs = std::max(maxabs, std::abs(v));
  }
  if (maxabs < 1e-12) return false;
  Cut out;
  out.rhs = cut.rhs;
  double minabs = kInf;
  for (std::size_t e = 0; e < cut.cols.size(); ++e) {
    const int j = cut.cols[e];
    const double a = cut.vals[e];
    if (std::abs(a) < safety.tiny * maxabs) {
      // a x_j <= max over [l, u] of a x_j: subtract it from rhs.
      const double worst = a > 0 ? a * col_upper[j] : a * col_lower[j];
      if (!std::isfinite(worst)) return false;
      out.rhs -= worst;
      continue;
    }
    out.cols.push_back(j);
    out.vals.push_back(a);
    minabs = std::min(minabs, std::abs(a));
  }
  if (out.cols.empty()) return false;
  if (maxabs / minabs > safety.max_dynamism) return false;
  for (double& v : out.vals) v /= maxabs;
  out.rhs /= maxabs;
  if (!std::isfinite(out.rhs)) return false;
  cut = std::move(out);
  return true;
}

double cutViolation(const Cut& cut, std::span<const double> x) {
  double act = 0.0;
  for (std::size_t e = 0; e < cut.cols.size(); ++e) act += cut.vals[e] * x[cut.cols[e]];
  return cut.rhs - act;
}

double cutEfficacy(const Cut& cut, std::span<const double> x) {
  double nrm = 0.0;
  for (double v : cut.vals) nrm += v * v;
  if (nrm <= 0.0) return 0.0;
  return cutViolation(cut, x) / std::sqrt(nrm);
}

}  // namespace duet::milp::mip
