// duet — probing on binary columns (see probing.h).
#include "mip/probing.h"

#include <algorithm>
#include <cmath>

namespace duet::milp::mip {

namespace {

/// A continuous bound counts as changed when it moves by this fraction of
/// max(1, the column's range).
constexpr double kContinuousProgress = 1e-3;
/// Integer bounds: u <- floor(u + this), l <- ceil(l - this).
constexpr double kIntegerRounding = 1e-6;
/// An implied bound is kept when it is tighter than the global one by this
/// fraction of max(1, |global bound|, range) (or the global bound is infinite).
constexpr double kKeepMargin = 1e-3;
/// Relative relaxation of the bounds in an implied bound cut.
constexpr double kCutRelaxation = 1e-7;
/// A bound of at most this magnitude is 0 for addImpliedVariableBounds.
constexpr double kZeroBound = 1e-9;

class Propagator {
 public:
  Propagator(const LpModel& model, std::span<const double> lb, std::span<const double> ub,
             std::span<const char> is_int, double tol)
      : model_(model), is_int_(is_int), lo_(lb.begin(), lb.end()), up_(ub.begin(), ub.end()), tol_(tol) {
    const int n = model.numCols(), m = model.numRows();
    rstart_.assign(static_cast<std::size_t>(m) + 1, 0);
    for (int e = 0; e < model.a.start[n]; ++e) ++rstart_[model.a.index[e] + 1];
    for (int i = 0; i < m; ++i) rstart_[i + 1] += rstart_[i];
    rcol_.resize(static_cast<std::size_t>(model.a.start[n]));
    rval_.resize(rcol_.size());
    std::vector<int> pos(rstart_.begin(), rstart_.end() - 1);
    for (int j = 0; j < n; ++j)
      for (int e = model.a.start[j]; e < model.a.start[j + 1]; ++e) {
        const int p = pos[model.a.index[e]]++;
        rcol_[p] = j;
        rval_[p] = model.a.value[e];
      }
    queued_.assign(static_cast<std::size_t>(m), 0);
    touched_.assign(static_cast<std::size_t>(n), 0);
  }

  double lo(int j) const { return lo_[j]; }
  double up(int j) const { return up_[j]; }
  const std::vector<int>& changed() const { return changed_; }
  std::int64_t work() const { return work_; }

  /// Sets [l, u] on column j and propagates; false when infeasible. With
  /// record, changes are undone by undo().
  bool fixAndPropagate(int j, double l, double u, std::int64_t budget) {
    setBound(j, l, u);
    return propagate(budget);
  }

  /// Restores the bounds from before the last fixAndPropagate.
  void undo() {
    for (auto it = log_.rbegin(); it != log_.rend(); ++it) {
      lo_[it->col] = it->lo;
      up_[it->col] = it->up;
    }
    log_.clear();
    for (int j : changed_) touched_[j] = 0;
    changed_.clear();
    for (int i : queue_) queued_[i] = 0;
    queue_.clear();
  }

  /// Keeps the bounds from the last fixAndPropagate (no undo).
  void commit() {
    log_.clear();
    for (int j : changed_) touched_[j] = 0;
    changed_.clear();
  }

 private:
  struct Saved {
    int col;
    double lo, up;
  };

  void setBound(int j, double l, double u) {
    log_.push_back({j, lo_[j], up_[j]});
    lo_[j] = l;
    up_[j] = u;
    if (!touched_[j]) {
      touched_[j] = 1;
      changed_.push_back(j);
    }
    for (int e = model_.a.start[j]; e < model_.a.start[j + 1]; ++e) {
      const int i = model_.a.index[e];
      if (!queued_[i]) {
        queued_[i] = 1;
        queue_.push_back(i);
      }
    }
  }

  // A tighter bound for column j from one row side, rounded and filtered;
  // false when the domain becomes empty.
  bool tighten(int j, double new_lo, double new_up) {
    double l = lo_[j], u = up_[j];
    const double range = std::isfinite(l) && std::isfinite(u) ? u - l : kInf;
    const double step = kContinuousProgress * std::max(1.0, std::isfinite(range) ? range : 0.0);
    bool change = false;
    if (new_up < u) {
      if (is_int_[j]) {
        const double r = std::floor(new_up + kIntegerRounding);
        if (r < u - 0.5) {
          u = r;
          change = true;
        }
      } else if (!std::isfinite(u) || u - new_up > std::max(step, kContinuousProgress * std::abs(u))) {
        u = new_up;
        change = true;
      }
    }
    if (new_lo > l) {
      if (is_int_[j]) {
        const double r = std::ceil(new_lo - kIntegerRounding);
        if (r > l + 0.5) {
          l = r;
          change = true;
        }
      } else if (!std::isfinite(l) || new_lo - l > std::max(step, kContinuousProgress * std::abs(l))) {
        l = new_lo;
        change = true;
      }
    }
    if (!change) return true;
    if (l > u) {
      if (l > u + tol_ * std::max(1.0, std::abs(u))) return false;
      if (is_int_[j]) return false;
      // within the tolerance: an empty interval from round-off, keep it a point
      const double mid = 0.5 * (l + u);
      l = u = mid;
    }
    setBound(j, l, u);
    return true;
  }

  bool propagate(std::int64_t budget) {
    std::size_t head = 0;
    while (head < queue_.size()) {
      if (work_ >= budget) {
        for (std::size_t q = head; q < queue_.size(); ++q) queued_[queue_[q]] = 0;
        queue_.clear();
        return true;  // what was derived so far is valid
      }
      const int i = queue_[head++];
      queued_[i] = 0;
      if (!propagateRow(i)) {
        for (std::size_t q = head; q < queue_.size(); ++q) queued_[queue_[q]] = 0;
        queue_.clear();
        return false;
      }
      if (head > 4096 && head * 2 > queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head));
        head = 0;
      }
    }
    queue_.clear();
    return true;
  }

  bool propagateRow(int i) {
    const int s = rstart_[i], t = rstart_[i + 1];
    work_ += t - s;
    const double rl = model_.row_lower[i], ru = model_.row_upper[i];
    double min_fin = 0.0, max_fin = 0.0, mag = 0.0;
    int min_inf = 0, max_inf = 0;
    for (int p = s; p < t; ++p) {
      const int j = rcol_[p];
      const double a = rval_[p];
      const double bmin = a > 0 ? lo_[j] : up_[j];
      const double bmax = a > 0 ? up_[j] : lo_[j];
      if (std::isfinite(bmin)) {
        min_fin += a * bmin;
        mag += std::abs(a * bmin);
      } else {
        ++min_inf;
      }
      if (std::isfinite(bmax)) {
        max_fin += a * bmax;
        mag += std::abs(a * bmax);
      } else {
        ++max_inf;
      }
    }
    // infeasibility, with a tolerance for the round-off of the sums
    const double slack_tol = 10.0 * tol_ + 1e-9 * mag;
    if (std::isfinite(ru) && min_inf == 0 && min_fin > ru + slack_tol * std::max(1.0, std::abs(ru)))
      return false;
    if (std::isfinite(rl) && max_inf == 0 && max_fin < rl - slack_tol * std::max(1.0, std::abs(rl)))
      return false;
    const bool use_up = std::isfinite(ru) && min_inf <= 1;
    const bool use_lo = std::isfinite(rl) && max_inf <= 1;
    if (!use_up && !use_lo) return true;
    for (int p = s; p < t; ++p) {
      const int j = rcol_[p];
      const double a = rval_[p];
      double nl = -kInf, nu = kInf;
      if (use_up) {
        const double bmin = a > 0 ? lo_[j] : up_[j];
        double resid;
        if (std::isfinite(bmin))
          resid = min_inf == 0 ? min_fin - a * bmin : kInf;  // another column is unbounded
        else
          resid = min_fin;  // j is the one unbounded contribution
        if (std::isfinite(resid)) {
          const double v = (ru - resid) / a;
          if (a > 0)
            nu = v;
          else
            nl = v;
        }
      }
      if (use_lo) {
        const double bmax = a > 0 ? up_[j] : lo_[j];
        double resid;
        if (std::isfinite(bmax))
          resid = max_inf == 0 ? max_fin - a * bmax : kInf;
        else
          resid = max_fin;
        if (std::isfinite(resid)) {
          const double v = (rl - resid) / a;
          if (a > 0)
            nl = std::max(nl, v);
          else
            nu = std::min(nu, v);
        }
      }
      if (!tighten(j, nl, nu)) return false;
    }
    return true;
  }

  const LpModel& model_;
  std::span<const char> is_int_;
  std::vector<double> lo_, up_;
  double tol_;
  std::vector<int> rstart_, rcol_;
  std::vector<double> rval_;
  std::vector<int> queue_;
  std::vector<char> queued_;
  std::vector<Saved> log_;
  std::vector<int> changed_;
  std::vector<char> touched_;
  std::int64_t work_ = 0;
};

struct Snapshot {
  int col;
  double lo, up;
};

}  // namespace

ProbingResult probeBinaries(const LpModel& model, std::span<const double> lb, std::span<const double> ub,
                            std::span<const char> is_integer, const ProbingOptions& opt,
                            const duet::Termination& term) {
  ProbingResult res;
  const int n = model.numCols();
  Propagator prop(model, lb, ub, is_integer, opt.feasibility_tol);
  std::vector<Snapshot> snap[2];
  bool feasible[2];
  std::vector<int> where0(static_cast<std::size_t>(n), -1);
  for (int y = 0; y < n; ++y) {
    if (prop.work() >= opt.work_limit || term.stop()) break;
    if (!is_integer[y] || prop.lo(y) != 0.0 || prop.up(y) != 1.0) continue;
    for (int v = 0; v < 2; ++v) {
      snap[v].clear();
      feasible[v] = prop.fixAndPropagate(y, v, v, opt.work_limit);
      if (feasible[v])
        for (int j : prop.changed())
          if (j != y) snap[v].push_back({j, prop.lo(j), prop.up(j)});
      prop.undo();
    }
    ++res.probed;
    if (!feasible[0] && !feasible[1]) {
      res.infeasible = true;
      return res;
    }
    if (!feasible[0] || !feasible[1]) {
      const double val = feasible[0] ? 0.0 : 1.0;
      (val == 0.0 ? res.fixed_to_zero : res.fixed_to_one).push_back(y);
      if (!prop.fixAndPropagate(y, val, val, opt.work_limit)) {
        res.infeasible = true;
        return res;
      }
      prop.commit();
      continue;
    }
    // implied bounds: columns tightened under either value
    for (std::size_t k = 0; k < snap[0].size(); ++k) where0[snap[0][k].col] = static_cast<int>(k);
    int kept = 0;
    auto consider = [&](int j, double lo0, double up0, double lo1, double up1) {
      if (kept >= opt.max_implied_per_probe) return;
      const double gl = prop.lo(j), gu = prop.up(j);
      const double range = std::isfinite(gl) && std::isfinite(gu) ? gu - gl : 0.0;
      auto tighter = [&](double b, double g, bool upper) {
        if (!std::isfinite(b)) return false;
        if (!std::isfinite(g)) return true;
        const double margin = kKeepMargin * std::max({1.0, std::abs(g), range});
        return upper ? b < g - margin : b > g + margin;
      };
      if (std::isfinite(up0) && std::isfinite(up1) && (tighter(up0, gu, true) || tighter(up1, gu, true))) {
        res.implied.push_back({y, j, true, up0, up1});
        ++kept;
      }
      if (std::isfinite(lo0) && std::isfinite(lo1) && (tighter(lo0, gl, false) || tighter(lo1, gl, false))) {
        res.implied.push_back({y, j, false, lo0, lo1});
        ++kept;
      }
    };
    for (const Snapshot& s1 : snap[1]) {
      const int k0 = where0[s1.col];
      if (k0 >= 0) {
        const Snapshot& s0 = snap[0][k0];
        consider(s1.col, s0.lo, s0.up, s1.lo, s1.up);
        where0[s1.col] = -2;  // handled
      } else {
        consider(s1.col, prop.lo(s1.col), prop.up(s1.col), s1.lo, s1.up);
      }
    }
    for (const Snapshot& s0 : snap[0]) {
      if (where0[s0.col] >= 0) consider(s0.col, s0.lo, s0.up, prop.lo(s0.col), prop.up(s0.col));
      where0[s0.col] = -1;
    }
  }
  res.work = prop.work();
  return res;
}

void addImpliedVariableBounds(std::span<const ImpliedBound> implied, std::span<const char> is_integer,
                              std::vector<VariableBound>& vlb, std::vector<VariableBound>& vub) {
  for (const ImpliedBound& ib : implied) {
    if (is_integer[ib.col]) continue;
    // b0 within kZeroBound of 0 counts as 0: an error below the feasibility tolerance
    if (ib.upper && ib.b0 <= kZeroBound && vub[ib.col].col < 0)
      vub[ib.col] = {ib.bin, ib.b1 + kCutRelaxation * std::max(1.0, std::abs(ib.b1))};
    if (!ib.upper && ib.b0 >= -kZeroBound && vlb[ib.col].col < 0)
      vlb[ib.col] = {ib.bin, ib.b1 - kCutRelaxation * std::max(1.0, std::abs(ib.b1))};
  }
}

Cut impliedBoundCut(const ImpliedBound& ib) {
  auto relax = [](double b, bool upper) {
    const double eps = kCutRelaxation * std::max(1.0, std::abs(b));
    return upper ? b + eps : b - eps;
  };
  const double b0 = relax(ib.b0, ib.upper), b1 = relax(ib.b1, ib.upper);
  Cut c;
  if (ib.upper) {  // x <= b0 + (b1 - b0) y  ->  (b1 - b0) y - x >= -b0
    c.cols = {ib.bin, ib.col};
    c.vals = {b1 - b0, -1.0};
    c.rhs = -b0;
  } else {  // x >= b0 + (b1 - b0) y  ->  x - (b1 - b0) y >= b0
    c.cols = {ib.bin, ib.col};
    c.vals = {-(b1 - b0), 1.0};
    c.rhs = b0;
  }
  if (c.vals[0] == 0.0) {
    c.cols.erase(c.cols.begin());
    c.vals.erase(c.vals.begin());
  }
  return c;
}

}  // namespace duet::milp::mip
