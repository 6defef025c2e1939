// duet — cutting-plane math (see cuts.h).
#include "mip/cuts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "duet/milp/lp_model.h"

namespace duet::milp::mip {

namespace {
double frac(double v) { return v - std::floor(v); }
// Smallest f = frac(beta / delta) for which a c-MIR cut is built (small f:
// weak cuts); the largest is kMirMaxFraction (cuts.h).
constexpr double kMirMinFraction = 0.05;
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
    const bool at_upper = ctx.status[k] == VarStatus::kAtUpper;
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
    if (st == VarStatus::kBasic || st == VarStatus::kFixed) continue;
    const double alpha = row[k];
    if (std::abs(alpha) <= ctx.zero_tol) continue;
    if (st == VarStatus::kAtZero) return std::nullopt;
    const bool at_upper = st == VarStatus::kAtUpper;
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

namespace {

// How a continuous column is written as a nonnegative variable y.
enum class ContBound : std::uint8_t { kLower, kUpper, kVlb, kVub };

// c-MIR on one aggregated "<=" row  sum_k vals[k] x_{cols[k]} <= beta
// (cols distinct). See cuts.h (mixedIntegerRounding, aggregatedMir).
class CmirBuilder {
 public:
  CmirBuilder(std::span<const double> x, std::span<const double> lo, std::span<const double> up,
              std::span<const char> is_int, std::span<const VariableBound> vlb, std::span<const VariableBound> vub,
              double max_fraction)
      : x_(x), lo_(lo), up_(up), int_(is_int), vlb_(vlb), vub_(vub), max_fraction_(max_fraction) {}

  // Best cut (by efficacy) with violation above min_violation, or nullopt.
  std::optional<Cut> run(std::span<const int> cols, std::span<const double> vals, double beta, double min_violation,
                         double& efficacy) {
    efficacy = 0.0;
    if (!substitute(cols, vals, beta)) return std::nullopt;
    if (zcol_.empty()) return std::nullopt;
    // divisors: integer coefficients of columns strictly inside their bounds
    std::vector<double> deltas;
    for (std::size_t e = 0; e < zcol_.size() && deltas.size() < 8; ++e) {
      const int j = zcol_[e];
      const double d = std::abs(zcoef_[e]);
      if (zval_[e] <= 1e-6 || zval_[e] >= up_[j] - lo_[j] - 1e-6 || d <= 1e-6) continue;
      if (std::find(deltas.begin(), deltas.end(), d) == deltas.end()) deltas.push_back(d);
    }
    if (std::find(deltas.begin(), deltas.end(), 1.0) == deltas.end()) deltas.push_back(1.0);
    double best_eff = 0.0, best_delta = 0.0;
    for (double d : deltas) {
      const double e = evaluate(d, min_violation);
      if (e > best_eff) {
        best_eff = e;
        best_delta = d;
      }
    }
    if (best_delta <= 0.0) return std::nullopt;
    for (double div : {2.0, 4.0, 8.0}) {
      const double e = evaluate(best_delta / div, min_violation);
      if (e > best_eff) {
        best_eff = e;
        best_delta /= div;
      }
    }
    // complementation of integer columns that are not at a bound, one at a time
    int tried = 0;
    for (std::size_t e = 0; e < zcol_.size() && tried < 20; ++e) {
      const int j = zcol_[e];
      if (!std::isfinite(lo_[j]) || !std::isfinite(up_[j])) continue;
      if (zval_[e] <= 1e-6 || zval_[e] >= up_[j] - lo_[j] - 1e-6) continue;
      ++tried;
      flip(e);
      const double v = evaluate(best_delta, min_violation);
      if (v > best_eff * (1.0 + 1e-9)) best_eff = v;
      else flip(e);
    }
    if (best_eff <= 0.0) return std::nullopt;
    efficacy = best_eff;
    return build(best_delta);
  }

 private:
  std::span<const double> x_, lo_, up_;
  std::span<const char> int_;
  std::span<const VariableBound> vlb_, vub_;
  double max_fraction_;
  // substituted row: sum zcoef z - sum scoef y_s (+ dropped y >= 0 terms) <= beta_
  double beta_ = 0.0;
  std::vector<int> zcol_;
  std::vector<double> zcoef_, zval_;
  std::vector<char> zcomp_;  // 1: z = u - x, 0: z = x - l
  std::vector<int> scol_;
  std::vector<double> scoef_;  // |coefficient| > 0 of y in the row (its coefficient is -scoef)
  std::vector<ContBound> skind_;
  double s_val_ = 0.0;
  std::vector<double> dense_;
  std::vector<int> dense_nz_;

  double ensureDense(int j) {
    if (dense_.size() < x_.size()) dense_.assign(x_.size(), 0.0);
    return dense_[j];
  }
  void addDense(int j, double v) {
    ensureDense(j);
    if (dense_[j] == 0.0) dense_nz_.push_back(j);
    dense_[j] += v;
    if (dense_[j] == 0.0) dense_[j] = 1e-300;  // keep it listed
  }

  bool substitute(std::span<const int> cols, std::span<const double> vals, double beta) {
    zcol_.clear();
    zcoef_.clear();
    zval_.clear();
    zcomp_.clear();
    scol_.clear();
    scoef_.clear();
    skind_.clear();
    s_val_ = 0.0;
    beta_ = beta;
    for (int j : dense_nz_) dense_[j] = 0.0;
    dense_nz_.clear();
    // continuous columns first: their variable bounds move weight onto integer columns
    for (std::size_t e = 0; e < cols.size(); ++e) {
      const int j = cols[e];
      const double a = vals[e];
      if (int_[j]) {
        addDense(j, a);
        continue;
      }
      if (a == 0.0) continue;
      // candidate bounds and their distances at x*
      double best = kInf;
      ContBound kind = ContBound::kLower;
      auto consider = [&](ContBound k, double dist) {
        if (dist < best - 1e-9) {
          best = dist;
          kind = k;
        }
      };
      if (!vlb_.empty() && vlb_[j].col >= 0) consider(ContBound::kVlb, x_[j] - vlb_[j].coef * x_[vlb_[j].col]);
      if (!vub_.empty() && vub_[j].col >= 0) consider(ContBound::kVub, vub_[j].coef * x_[vub_[j].col] - x_[j]);
      if (std::isfinite(lo_[j])) consider(ContBound::kLower, x_[j] - lo_[j]);
      if (std::isfinite(up_[j])) consider(ContBound::kUpper, up_[j] - x_[j]);
      if (!std::isfinite(best)) return false;  // free column
      double ycoef = 0.0;
      switch (kind) {
        case ContBound::kLower:  // x = l + y
          beta_ -= a * lo_[j];
          ycoef = a;
          break;
        case ContBound::kUpper:  // x = u - y
          beta_ -= a * up_[j];
          ycoef = -a;
          break;
        case ContBound::kVlb:  // x = c x_k + y
          addDense(vlb_[j].col, a * vlb_[j].coef);
          ycoef = a;
          break;
        case ContBound::kVub:  // x = c x_k - y
          addDense(vub_[j].col, a * vub_[j].coef);
          ycoef = -a;
          break;
      }
      if (ycoef < 0.0) {  // y >= 0 terms with a positive coefficient are dropped (relaxation)
        scol_.push_back(j);
        scoef_.push_back(-ycoef);
        skind_.push_back(kind);
        s_val_ += -ycoef * std::max(0.0, best);
      }
    }
    for (int j : dense_nz_) {
      const double a = dense_[j];
      if (std::abs(a) < 1e-12) {
        // negligible: relax it away with the bounds
        const double worst = std::min(a * lo_[j], a * up_[j]);
        if (!std::isfinite(worst)) return false;
        beta_ -= worst;
        continue;
      }
      const double l = lo_[j], u = up_[j];
      if (!std::isfinite(l) && !std::isfinite(u)) return false;
      const bool comp = std::isfinite(u) && (!std::isfinite(l) || x_[j] > 0.5 * (l + u));
      zcol_.push_back(j);
      zcoef_.push_back(comp ? -a : a);
      zval_.push_back(comp ? u - x_[j] : x_[j] - l);
      zcomp_.push_back(comp ? 1 : 0);
      beta_ -= a * (comp ? u : l);
    }
    return std::isfinite(beta_);
  }

  void flip(std::size_t e) {
    const int j = zcol_[e];
    // a x = a l + a z (z = x - l)  <->  a u - a z' (z' = u - x)
    const double a = zcomp_[e] ? -zcoef_[e] : zcoef_[e];
    beta_ += a * (zcomp_[e] ? up_[j] : lo_[j]);
    zcomp_[e] ^= 1;
    zcoef_[e] = -zcoef_[e];
    zval_[e] = zcomp_[e] ? up_[j] - x_[j] : x_[j] - lo_[j];
    beta_ -= a * (zcomp_[e] ? up_[j] : lo_[j]);
  }

  // F_f(q) of the MIR function
  static double mirCoef(double q, double f) {
    const double fq = q - std::floor(q);
    return std::floor(q) + std::max(0.0, fq - f) / (1.0 - f);
  }

  // Efficacy of the cut for divisor delta (0 when invalid or not violated).
  double evaluate(double delta, double min_violation) {
    const double bd = beta_ / delta;
    if (!std::isfinite(bd) || std::abs(bd) > 1e9) return 0.0;
    const double f = bd - std::floor(bd);
    if (f < kMirMinFraction || f > max_fraction_) return 0.0;
    double act = 0.0;
    for (std::size_t e = 0; e < zcol_.size(); ++e) act += mirCoef(zcoef_[e] / delta, f) * zval_[e];
    act -= s_val_ / (delta * (1.0 - f));
    const double viol = act - std::floor(bd);
    if (viol <= min_violation) return 0.0;
    // norm in x space
    const Cut c = build(delta);
    double nrm = 0.0;
    for (double v : c.vals) nrm += v * v;
    if (nrm <= 0.0) return 0.0;
    // the violation in x space equals the one in (z, y) space up to round-off
    return viol / std::sqrt(nrm);
  }

  // The cut for divisor delta in x space, as sum vals x >= rhs.
  Cut build(double delta) {
    const double bd = beta_ / delta;
    const double f = bd - std::floor(bd);
    std::vector<int> nz;
    ensureDense(0);
    std::vector<double>& acc = dense_;
    for (int j : dense_nz_) acc[j] = 0.0;
    dense_nz_.clear();
    double rhs = std::floor(bd);  // sum coef x <= rhs
    auto add = [&](int j, double v) {
      if (v == 0.0) return;
      addDense(j, v);
    };
    for (std::size_t e = 0; e < zcol_.size(); ++e) {
      const int j = zcol_[e];
      const double g = mirCoef(zcoef_[e] / delta, f);
      if (g == 0.0) continue;
      if (zcomp_[e]) {  // z = u - x
        rhs -= g * up_[j];
        add(j, -g);
      } else {  // z = x - l
        rhs += g * lo_[j];
        add(j, g);
      }
    }
    for (std::size_t e = 0; e < scol_.size(); ++e) {
      const int j = scol_[e];
      const double h = -scoef_[e] / (delta * (1.0 - f));  // coefficient of y
      switch (skind_[e]) {
        case ContBound::kLower:  // y = x - l
          add(j, h);
          rhs += h * lo_[j];
          break;
        case ContBound::kUpper:  // y = u - x
          add(j, -h);
          rhs -= h * up_[j];
          break;
        case ContBound::kVlb:  // y = x - c x_k
          add(j, h);
          add(vlb_[j].col, -h * vlb_[j].coef);
          break;
        case ContBound::kVub:  // y = c x_k - x
          add(j, -h);
          add(vub_[j].col, h * vub_[j].coef);
          break;
      }
    }
    Cut cut;  // -sum coef x >= -rhs
    for (int j : dense_nz_) {
      const double v = acc[j];
      acc[j] = 0.0;
      if (std::abs(v) < 1e-200) continue;
      cut.cols.push_back(j);
      cut.vals.push_back(-v);
    }
    dense_nz_.clear();
    cut.rhs = -rhs;
    return cut;
  }
};

}  // namespace

std::optional<Cut> mixedIntegerRounding(const SparseRow& row, double lower, double upper, std::span<const double> x,
                                        std::span<const double> col_lower, std::span<const double> col_upper,
                                        std::span<const char> is_integer, double min_violation) {
  const std::size_t k = row.cols.size();
  if (k < 2) return std::nullopt;
  bool has_int = false;
  for (int j : row.cols) has_int = has_int || is_integer[j];
  if (!has_int) return std::nullopt;
  CmirBuilder b(x, col_lower, col_upper, is_integer, {}, {}, kMirMaxFraction);
  std::optional<Cut> best;
  double best_eff = 0.0;
  std::vector<double> vals(k);
  for (int side = 0; side < 2; ++side) {
    const double b0 = side == 0 ? upper : -lower;
    if (!std::isfinite(b0)) continue;
    const double sg = side == 0 ? 1.0 : -1.0;
    for (std::size_t e = 0; e < k; ++e) vals[e] = sg * row.vals[e];
    double eff = 0.0;
    auto cut = b.run(row.cols, vals, b0, min_violation, eff);
    if (cut && eff > best_eff) {
      best_eff = eff;
      best = std::move(cut);
    }
  }
  return best;
}

void detectVariableBounds(std::span<const SparseRow> rows, std::span<const double> lower,
                          std::span<const double> upper, std::span<const double> col_lower,
                          std::span<const double> col_upper, std::span<const char> is_integer,
                          std::vector<VariableBound>& vlb, std::vector<VariableBound>& vub) {
  const std::size_t n = col_lower.size();
  vlb.assign(n, VariableBound{});
  vub.assign(n, VariableBound{});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const SparseRow& r = rows[i];
    if (r.cols.size() != 2) continue;
    for (int t = 0; t < 2; ++t) {
      const int j = r.cols[t], k = r.cols[1 - t];
      const double a = r.vals[t], b = r.vals[1 - t];
      if (is_integer[j] || !is_integer[k] || col_lower[k] != 0.0 || col_upper[k] != 1.0 || a == 0.0) continue;
      // a x_j + b x_k <= 0  ->  x_j <= (-b/a) x_k (a > 0) or x_j >= (-b/a) x_k (a < 0)
      const double c = -b / a;
      if (!std::isfinite(c)) continue;
      if (upper[i] == 0.0) {
        if (a > 0 && vub[j].col < 0) vub[j] = {k, c};
        if (a < 0 && vlb[j].col < 0) vlb[j] = {k, c};
      }
      if (lower[i] == 0.0) {  // a x_j + b x_k >= 0
        if (a > 0 && vlb[j].col < 0) vlb[j] = {k, c};
        if (a < 0 && vub[j].col < 0) vub[j] = {k, c};
      }
    }
  }
}

std::vector<Cut> aggregatedMir(const AggregationContext& ctx) {
  std::vector<Cut> out;
  const std::size_t n = ctx.x.size();
  const int m = static_cast<int>(ctx.rows.size());
  CmirBuilder builder(ctx.x, ctx.col_lower, ctx.col_upper, ctx.is_integer, ctx.vlb, ctx.vub, ctx.max_fraction);
  // distance of a continuous column to its nearest (variable) bound at x*
  auto boundDistance = [&](int j) {
    double d = kInf;
    if (std::isfinite(ctx.col_lower[j])) d = std::min(d, ctx.x[j] - ctx.col_lower[j]);
    if (std::isfinite(ctx.col_upper[j])) d = std::min(d, ctx.col_upper[j] - ctx.x[j]);
    if (!ctx.vlb.empty() && ctx.vlb[j].col >= 0) d = std::min(d, ctx.x[j] - ctx.vlb[j].coef * ctx.x[ctx.vlb[j].col]);
    if (!ctx.vub.empty() && ctx.vub[j].col >= 0) d = std::min(d, ctx.vub[j].coef * ctx.x[ctx.vub[j].col] - ctx.x[j]);
    return std::max(0.0, d);
  };
  std::vector<double> act(static_cast<std::size_t>(m), 0.0);
  std::vector<char> has_cont(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < m; ++i) {
    const SparseRow& r = ctx.rows[i];
    for (std::size_t e = 0; e < r.cols.size(); ++e) {
      act[i] += r.vals[e] * ctx.x[r.cols[e]];
      if (!ctx.is_integer[r.cols[e]]) has_cont[i] = 1;
    }
  }
  auto slack = [&](int i, int sign) {  // of the "<=" side: sign +1 upper, -1 lower
    return sign > 0 ? ctx.upper[i] - act[i] : act[i] - ctx.lower[i];
  };
  auto tight = [&](int i, int sign) {
    const double b = sign > 0 ? ctx.upper[i] : ctx.lower[i];
    return std::isfinite(b) && slack(i, sign) <= 1e-6 * std::max(1.0, std::abs(b));
  };
  std::vector<double> agg(n, 0.0);
  std::vector<int> agg_nz;
  std::vector<char> in_nz(n, 0);
  std::vector<int> used;
  std::vector<int> cols;
  std::vector<double> vals;
  int starts = 0;
  for (int i0 = 0; i0 < m && starts < ctx.max_start_rows; ++i0) {
    if (!has_cont[i0]) continue;  // rows over integer columns only: single-row c-MIR
    for (int sign : {1, -1}) {
      if (!tight(i0, sign)) continue;
      ++starts;
      // agg := sign * row i0
      for (int j : agg_nz) {
        agg[j] = 0.0;
        in_nz[j] = 0;
      }
      agg_nz.clear();
      used.clear();
      double beta = 0.0;
      auto addRow = [&](int i, double lambda) {
        const SparseRow& r = ctx.rows[i];
        for (std::size_t e = 0; e < r.cols.size(); ++e) {
          const int j = r.cols[e];
          if (!in_nz[j]) {
            in_nz[j] = 1;
            agg_nz.push_back(j);
          }
          agg[j] += lambda * r.vals[e];
        }
        beta += lambda * (lambda > 0 ? ctx.upper[i] : ctx.lower[i]);
        used.push_back(i);
      };
      addRow(i0, sign);
      for (int stage = 0; stage < ctx.max_aggregation; ++stage) {
        cols.clear();
        vals.clear();
        for (int j : agg_nz)
          if (agg[j] != 0.0) {
            cols.push_back(j);
            vals.push_back(agg[j]);
          }
        if (cols.size() > ctx.max_length) break;
        double eff = 0.0;
        auto cut = builder.run(cols, vals, beta, ctx.min_violation, eff);
        if (cut && eff >= ctx.min_efficacy) {
          // guard against round-off in the aggregation: relax the rhs slightly
          cut->rhs -= 1e-9 * std::max(1.0, std::abs(cut->rhs));
          out.push_back(std::move(*cut));
          break;
        }
        if (stage + 1 >= ctx.max_aggregation) break;
        // eliminate the continuous column farthest from its bounds through a tight row
        int best_j = -1;
        double best_d = 1e-6;
        for (int j : cols) {
          if (ctx.is_integer[j]) continue;
          const double d = boundDistance(j);
          if (d > best_d) {
            best_d = d;
            best_j = j;
          }
        }
        if (best_j < 0) break;
        int best_row = -1;
        double best_lambda = 0.0;
        std::size_t best_len = SIZE_MAX;
        for (int e = ctx.col_start[best_j]; e < ctx.col_start[best_j + 1]; ++e) {
          const int i = ctx.col_index[e];
          const double a = ctx.col_value[e];
          if (a == 0.0 || std::find(used.begin(), used.end(), i) != used.end()) continue;
          const double lambda = -agg[best_j] / a;
          if (!tight(i, lambda > 0 ? 1 : -1)) continue;
          if (ctx.rows[i].cols.size() < best_len) {
            best_len = ctx.rows[i].cols.size();
            best_row = i;
            best_lambda = lambda;
          }
        }
        if (best_row < 0) break;
        addRow(best_row, best_lambda);
        agg[best_j] = 0.0;  // eliminated exactly
      }
    }
  }
  return out;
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
