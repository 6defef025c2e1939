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

std::optional<Cut> mixedIntegerRounding(const SparseRow& row, double lower, double upper, std::span<const double> x,
                                        std::span<const double> col_lower, std::span<const double> col_upper,
                                        std::span<const char> is_integer, double min_violation) {
  const std::size_t k = row.cols.size();
  if (k < 2) return std::nullopt;
  bool has_int = false;
  for (int j : row.cols) has_int = has_int || is_integer[j];
  if (!has_int) return std::nullopt;
  std::optional<Cut> best;
  double best_eff = 0.0;
  for (int side = 0; side < 2; ++side) {
    const double b0 = side == 0 ? upper : -lower;
    if (!std::isfinite(b0)) continue;
    const double sg = side == 0 ? 1.0 : -1.0;
    // substituted row: sum_int at_j z_j - s <= beta, s = sum_{cont, c<0} |c| y
    double beta = b0;
    std::vector<double> at(k, 0.0);      // integer coefficient on z (0 for continuous)
    std::vector<double> zval(k, 0.0);    // z* value
    std::vector<double> sc(k, 0.0);      // |c| for continuous terms kept in s
    std::vector<char> comp(k, 0);        // 1: complemented at the upper bound
    double s_val = 0.0;
    bool ok = true;
    for (std::size_t e = 0; e < k && ok; ++e) {
      const int j = row.cols[e];
      const double a = sg * row.vals[e];
      const double l = col_lower[j], u = col_upper[j];
      const bool use_upper = std::isfinite(u) && (!std::isfinite(l) || x[j] > 0.5 * (l + u));
      if (!std::isfinite(l) && !std::isfinite(u)) {
        ok = false;
        break;
      }
      comp[e] = use_upper ? 1 : 0;
      if (is_integer[j]) {
        // x = l + z  or  x = u - z
        if (use_upper) {
          beta -= a * u;
          at[e] = -a;
          zval[e] = u - x[j];
        } else {
          beta -= a * l;
          at[e] = a;
          zval[e] = x[j] - l;
        }
      } else {
        // x = l + y (coef a on y)  or  x = u - y (coef -a on y)
        const double c = use_upper ? -a : a;
        beta -= a * (use_upper ? u : l);
        const double y = use_upper ? u - x[j] : x[j] - l;
        if (c < 0) {
          sc[e] = -c;
          s_val += -c * y;
        }
      }
    }
    if (!ok) continue;
    // divisors
    std::vector<double> deltas;
    for (std::size_t e = 0; e < k; ++e) {
      const int j = row.cols[e];
      if (at[e] == 0.0 || !is_integer[j]) continue;
      if (zval[e] <= 1e-6 || zval[e] >= col_upper[j] - col_lower[j] - 1e-6) continue;
      const double d = std::abs(at[e]);
      if (d > 1e-6 && std::find(deltas.begin(), deltas.end(), d) == deltas.end()) deltas.push_back(d);
      if (deltas.size() >= 8) break;
    }
    deltas.push_back(1.0);
    auto tryDelta = [&](double delta, double& eff_out) -> std::optional<Cut> {
      const double bd = beta / delta;
      const double f = bd - std::floor(bd);
      if (f < 0.05 || f > 0.95) return std::nullopt;
      // cut (in z, s):  sum g_e z_e - s / (delta (1 - f)) <= floor(bd); map back to x
      std::vector<double> coef_x(k, 0.0);
      double rhs = std::floor(bd);
      double act = 0.0;
      for (std::size_t e = 0; e < k; ++e) {
        const int j = row.cols[e];
        if (is_integer[j]) {
          const double q = at[e] / delta;
          const double fq = q - std::floor(q);
          const double g = std::floor(q) + std::max(0.0, fq - f) / (1.0 - f);
          act += g * zval[e];
          // z = x - l  or  z = u - x
          if (comp[e]) {
            rhs -= g * col_upper[j];
            coef_x[e] = -g;
          } else {
            rhs += g * col_lower[j];
            coef_x[e] = g;
          }
        } else if (sc[e] > 0) {
          const double g = -sc[e] / (delta * (1.0 - f));  // coefficient on y
          // y = x - l  or  y = u - x
          if (comp[e]) {
            rhs -= g * col_upper[j];
            coef_x[e] = -g;
          } else {
            rhs += g * col_lower[j];
            coef_x[e] = g;
          }
        }
      }
      act -= s_val / (delta * (1.0 - f));
      const double viol = act - std::floor(bd);
      if (viol <= min_violation) return std::nullopt;
      Cut cut;  // sum coef_x x <= rhs  ->  -sum coef_x x >= -rhs
      double nrm = 0.0;
      for (std::size_t e = 0; e < k; ++e)
        if (coef_x[e] != 0.0) {
          cut.cols.push_back(row.cols[e]);
          cut.vals.push_back(-coef_x[e]);
          nrm += coef_x[e] * coef_x[e];
        }
      if (cut.cols.empty() || nrm <= 0.0) return std::nullopt;
      cut.rhs = -rhs;
      eff_out = viol / std::sqrt(nrm);
      return cut;
    };
    double best_delta = 0.0, side_best = 0.0;
    std::optional<Cut> side_cut;
    for (double d : deltas) {
      double eff = 0.0;
      auto c = tryDelta(d, eff);
      if (c && eff > side_best) {
        side_best = eff;
        side_cut = std::move(c);
        best_delta = d;
      }
    }
    if (side_cut) {
      for (double div : {2.0, 4.0, 8.0}) {
        double eff = 0.0;
        auto c = tryDelta(best_delta / div, eff);
        if (c && eff > side_best) {
          side_best = eff;
          side_cut = std::move(c);
        }
      }
    }
    if (side_cut && side_best > best_eff) {
      best_eff = side_best;
      best = std::move(side_cut);
    }
  }
  return best;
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
