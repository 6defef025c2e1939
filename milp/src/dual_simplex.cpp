// duet — bounded revised dual simplex (see duet/milp/dual_simplex.h and docs/lp-engine.md).
#include "duet/milp/dual_simplex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "detail/basis_factor.h"
#include "duet/milp/errors.h"

namespace duet::milp {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kAuxFreeBound = 1000.0;  // dual phase 1 box of a free variable
constexpr double kMinWeight = 1e-6;       // floor of the steepest-edge weights
constexpr double kFactorResidualTol = 1e-9;  // relative residual a kept factorisation must meet

bool finite(double v) { return std::isfinite(v); }

// Power of two nearest to v (scale factors as powers of two scale exactly).
double pow2(double v) {
  if (!(v > 0.0) || !finite(v)) return 1.0;
  return std::exp2(std::round(std::log2(v)));
}

enum class Outcome { optimal, infeasible, unbounded, time_limit, iteration_limit, numerical_error };

}  // namespace

struct DualSimplex::Impl {
  Options opt;
  LpModel model;
  bool loaded = false;

  // ---- scaled internal problem: variables 0..n-1 structural, n..n+m-1 logicals ----
  int m = 0, n = 0;
  std::vector<double> col_scale, row_scale;  // x = col_scale * x~,  s~ = row_scale * s
  bool scale_valid = false;
  bool dirty = true;  // scaled copy must be rebuilt from model
  std::vector<int> a_start, a_index;
  std::vector<double> a_value;
  std::vector<int> r_start, r_index;
  std::vector<double> r_value;
  std::vector<double> cost;        // scaled, minimisation sense, size n+m
  std::vector<double> lo0, up0;    // scaled true bounds
  std::vector<double> lo, up;      // working bounds (differ in dual phase 1)
  std::vector<double> wcost;       // working cost (perturbed / shifted)
  double sense = 1.0;              // +1 minimise, -1 maximise

  // ---- basis ----
  std::vector<int> head;           // variable basic at each position
  std::vector<VarStatus> state;    // per variable
  std::vector<double> x, d, dse;
  bool have_basis = false;
  detail::BasisFactor lu;
  // lu (with its etas) factorises the basis in `head` of the current scaled
  // matrix. Bound and cost changes keep it; basis, row and column changes and
  // rebuilds of the scaled copy end it.
  bool lu_current = false;

  // ---- strict (unscaled) tolerances for the final polish: the scaled
  // violation times pmul / dmul is the violation in the model's units.
  bool strict = false;
  std::vector<double> pmul, dmul;
  void setupStrict() {
    pmul.assign(static_cast<std::size_t>(n + m), 1.0);
    dmul.assign(static_cast<std::size_t>(n + m), 1.0);
    for (int v = 0; v < n + m; ++v) {
      const double sc = v < n ? col_scale[v] : 1.0 / row_scale[v - n];
      pmul[v] = sc;
      dmul[v] = 1.0 / sc;
    }
  }
  [[nodiscard]] double maxPrimalInfeasibilityUnscaled() const {
    double mx = 0.0;
    for (int p = 0; p < m; ++p) mx = std::max(mx, primalInfeasibility(head[p]) * pmul[head[p]]);
    return mx;
  }
  [[nodiscard]] double maxDualInfeasibilityUnscaled() const {
    double mx = 0.0;
    for (int j = 0; j < n + m; ++j) mx = std::max(mx, dualInfeasibility(j) * dmul[j]);
    return mx;
  }

  // ---- per solve ----
  std::int64_t iter = 0;
  Clock::time_point t0;
  Clock::time_point last_log;
  std::string_view phase = "dual2";
  std::mt19937_64 rng{1};
  std::vector<double> work_m, work_m2, row_alpha;
  std::vector<int> row_nz;
  std::vector<double> farkas, ray;

  explicit Impl(Options o) : opt(std::move(o)) {}

  [[nodiscard]] double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  // ------------------------------------------------------------------ setup
  void computeScaling() {
    const int mm = model.numRows(), nn = model.numCols();
    col_scale.assign(static_cast<std::size_t>(nn), 1.0);
    row_scale.assign(static_cast<std::size_t>(mm), 1.0);
    if (!opt.scaling || model.a.nonzeros() == 0) return;
    const auto& A = model.a;
    std::vector<double> rmin(mm), rmax(mm);
    for (int pass = 0; pass < 6; ++pass) {
      // rows: 1 / sqrt(min * max) of |a_ij| * cs_j
      std::fill(rmin.begin(), rmin.end(), kInf);
      std::fill(rmax.begin(), rmax.end(), 0.0);
      for (int j = 0; j < nn; ++j)
        for (int k = A.start[j]; k < A.start[j + 1]; ++k) {
          const double v = std::abs(A.value[k]) * col_scale[j];
          if (v == 0.0) continue;
          rmin[A.index[k]] = std::min(rmin[A.index[k]], v);
          rmax[A.index[k]] = std::max(rmax[A.index[k]], v);
        }
      for (int i = 0; i < mm; ++i)
        if (rmax[i] > 0.0) row_scale[i] = 1.0 / std::sqrt(rmin[i] * rmax[i]);
      for (int j = 0; j < nn; ++j) {
        double cmin = kInf, cmax = 0.0;
        for (int k = A.start[j]; k < A.start[j + 1]; ++k) {
          const double v = std::abs(A.value[k]) * row_scale[A.index[k]];
          if (v == 0.0) continue;
          cmin = std::min(cmin, v);
          cmax = std::max(cmax, v);
        }
        if (cmax > 0.0) col_scale[j] = 1.0 / std::sqrt(cmin * cmax);
      }
    }
    for (int i = 0; i < mm; ++i) row_scale[i] = pow2(row_scale[i]);
    // equilibration: largest entry of every column about 1
    for (int j = 0; j < nn; ++j) {
      double cmax = 0.0;
      for (int k = A.start[j]; k < A.start[j + 1]; ++k)
        cmax = std::max(cmax, std::abs(A.value[k]) * row_scale[A.index[k]]);
      col_scale[j] = cmax > 0.0 ? pow2(1.0 / cmax) : 1.0;
    }
  }

  // Scale factor of a new row given the existing column scales.
  double newRowScale(std::span<const int> cols, std::span<const double> vals) const {
    if (!opt.scaling) return 1.0;
    double vmin = kInf, vmax = 0.0;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double v = std::abs(vals[k]) * col_scale[cols[k]];
      if (v == 0.0) continue;
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
    return vmax > 0.0 ? pow2(1.0 / std::sqrt(vmin * vmax)) : 1.0;
  }
  double newColScale(std::span<const int> rows, std::span<const double> vals) const {
    if (!opt.scaling) return 1.0;
    double vmax = 0.0;
    for (std::size_t k = 0; k < rows.size(); ++k) vmax = std::max(vmax, std::abs(vals[k]) * row_scale[rows[k]]);
    return vmax > 0.0 ? pow2(1.0 / vmax) : 1.0;
  }

  void rebuild() {
    m = model.numRows();
    n = model.numCols();
    if (!scale_valid) {
      computeScaling();
      scale_valid = true;
    }
    sense = model.sense == ObjSense::maximize ? -1.0 : 1.0;
    const auto& A = model.a;
    a_start = A.start;
    a_index = A.index;
    a_value.resize(A.value.size());
    for (int j = 0; j < n; ++j)
      for (int k = A.start[j]; k < A.start[j + 1]; ++k) a_value[k] = A.value[k] * col_scale[j] * row_scale[A.index[k]];
    // row-wise copy
    r_start.assign(static_cast<std::size_t>(m) + 1, 0);
    for (int r : a_index) ++r_start[r + 1];
    for (int i = 0; i < m; ++i) r_start[i + 1] += r_start[i];
    r_index.resize(a_index.size());
    r_value.resize(a_index.size());
    std::vector<int> next(r_start.begin(), r_start.end() - 1);
    for (int j = 0; j < n; ++j)
      for (int k = a_start[j]; k < a_start[j + 1]; ++k) {
        const int p = next[a_index[k]]++;
        r_index[p] = j;
        r_value[p] = a_value[k];
      }
    const auto nm = static_cast<std::size_t>(n + m);
    cost.assign(nm, 0.0);
    lo0.resize(nm);
    up0.resize(nm);
    for (int j = 0; j < n; ++j) {
      cost[j] = sense * model.cost[j] * col_scale[j];
      lo0[j] = model.col_lower[j] / col_scale[j];
      up0[j] = model.col_upper[j] / col_scale[j];
    }
    for (int i = 0; i < m; ++i) {
      lo0[n + i] = model.row_lower[i] * row_scale[i];
      up0[n + i] = model.row_upper[i] * row_scale[i];
    }
    dirty = false;
    lu_current = false;
  }

  void slackBasis() {
    head.resize(static_cast<std::size_t>(m));
    state.assign(static_cast<std::size_t>(n + m), VarStatus::at_lower);
    for (int i = 0; i < m; ++i) {
      head[i] = n + i;
      state[n + i] = VarStatus::basic;
    }
    for (int j = 0; j < n; ++j) state[j] = VarStatus::at_lower;
    dse.assign(static_cast<std::size_t>(m), 1.0);
    have_basis = true;
    lu_current = false;
  }

  // Nonbasic status consistent with the working bounds, keeping the side when possible.
  void fixNonbasicStatus(int j) {
    const bool fl = finite(lo[j]), fu = finite(up[j]);
    VarStatus& s = state[j];
    if (s == VarStatus::basic) return;
    if (fl && fu && lo[j] == up[j]) s = VarStatus::fixed;
    else if (fl && fu) { if (s != VarStatus::at_upper) s = VarStatus::at_lower; }
    else if (fl) s = VarStatus::at_lower;
    else if (fu) s = VarStatus::at_upper;
    else s = VarStatus::at_zero;
  }
  [[nodiscard]] double nonbasicValue(int j) const {
    switch (state[j]) {
      case VarStatus::at_upper: return up[j];
      case VarStatus::at_zero: return 0.0;
      default: return lo[j];
    }
  }
  [[nodiscard]] bool boxed(int j) const { return finite(lo[j]) && finite(up[j]); }

  detail::ColumnSource columns() const { return {m, n, &a_start, &a_index, &a_value}; }

  // column of variable j times factor added into dense v
  void addColumn(int j, double f, std::vector<double>& v) const {
    if (j < n) {
      for (int k = a_start[j]; k < a_start[j + 1]; ++k) v[a_index[k]] += f * a_value[k];
    } else {
      v[j - n] -= f;
    }
  }
  [[nodiscard]] double dotColumn(int j, const std::vector<double>& v) const {
    if (j >= n) return -v[j - n];
    double s = 0.0;
    for (int k = a_start[j]; k < a_start[j + 1]; ++k) s += a_value[k] * v[a_index[k]];
    return s;
  }

  // ------------------------------------------------------------------ factorisation
  // Factorises, replacing dependent columns by logicals. Returns false if hopeless.
  bool refactor() {
    lu_current = false;
    for (int attempt = 0; attempt < 20; ++attempt) {
      auto bad = lu.factorize(columns(), head);
      if (bad.empty()) {
        lu_current = true;
        return true;
      }
      std::vector<char> row_used(static_cast<std::size_t>(m), 0);
      for (int p = 0; p < m; ++p)
        if (head[p] >= n) row_used[head[p] - n] = 1;
      for (const auto& b : bad) {
        int row = b.row;
        if (row_used[row]) {  // pick any uncovered logical
          row = -1;
          for (int i = 0; i < m; ++i)
            if (!row_used[i]) { row = i; break; }
          if (row < 0) break;
        }
        const int leaving = head[b.position];
        state[leaving] = VarStatus::at_lower;
        fixNonbasicStatus(leaving);
        head[b.position] = n + row;
        state[n + row] = VarStatus::basic;
        row_used[row] = 1;
        dse[b.position] = 1.0;
      }
    }
    return false;
  }

  void computePrimal() {
    auto& rhs = work_m;
    rhs.assign(static_cast<std::size_t>(m), 0.0);
    for (int j = 0; j < n + m; ++j) {
      if (state[j] == VarStatus::basic) continue;
      x[j] = nonbasicValue(j);
      if (x[j] != 0.0) addColumn(j, -x[j], rhs);
    }
    lu.ftran(rhs);
    for (int p = 0; p < m; ++p) x[head[p]] = rhs[p];
  }

  // One step of iterative refinement of x_B: r = -[A -I] x, x_B += B^-1 r.
  void refinePrimal() {
    auto& res = work_m;
    res.assign(static_cast<std::size_t>(m), 0.0);
    for (int j = 0; j < n + m; ++j)
      if (x[j] != 0.0) addColumn(j, -x[j], res);
    lu.ftran(res);
    for (int p = 0; p < m; ++p) x[head[p]] += res[p];
  }

  void computeDual() {
    auto& y = work_m2;
    y.assign(static_cast<std::size_t>(m), 0.0);
    for (int p = 0; p < m; ++p) y[p] = wcost[head[p]];
    lu.btran(y);
    for (int j = 0; j < n + m; ++j) d[j] = state[j] == VarStatus::basic ? 0.0 : wcost[j] - dotColumn(j, y);
  }

  // Residual check of the factorisation, right after computePrimal() and
  // computeDual(): the primal residual max_i |([A -I] x)_i| and the dual one
  // max_p |a_{head[p]}^T y - wcost_{head[p]}| (y = work_m2), each relative to
  // 1 + the largest term of its sum. A kept factorisation with etas is used only
  // while both stay below kFactorResidualTol; that is independent of where the
  // etas came from (this solve or an earlier one).
  [[nodiscard]] bool factorAccurate() {
    auto& res = work_m;
    res.assign(static_cast<std::size_t>(m), 0.0);
    double big = 0.0;
    for (int j = 0; j < n + m; ++j) {
      const double xj = x[j];
      if (xj == 0.0) continue;
      if (j < n) {
        for (int k = a_start[j]; k < a_start[j + 1]; ++k) {
          const double t = a_value[k] * xj;
          res[a_index[k]] += t;
          big = std::max(big, std::abs(t));
        }
      } else {
        res[j - n] -= xj;
        big = std::max(big, std::abs(xj));
      }
    }
    double worst = 0.0;
    for (double r : res) worst = std::max(worst, std::abs(r));
    if (!(worst <= kFactorResidualTol * (1.0 + big))) return false;
    const auto& y = work_m2;
    for (int p = 0; p < m; ++p) {
      const int v = head[p];
      double s = -wcost[v], t = std::abs(wcost[v]);
      if (v < n) {
        for (int k = a_start[v]; k < a_start[v + 1]; ++k) {
          s += a_value[k] * y[a_index[k]];
          t = std::max(t, std::abs(a_value[k] * y[a_index[k]]));
        }
      } else {
        s -= y[v - n];
        t = std::max(t, std::abs(y[v - n]));
      }
      if (!(std::abs(s) <= kFactorResidualTol * (1.0 + t))) return false;
    }
    return true;
  }

  std::vector<double> duals() {
    std::vector<double> y(static_cast<std::size_t>(m), 0.0);
    for (int p = 0; p < m; ++p) y[p] = wcost[head[p]];
    lu.btran(y);
    return y;
  }

  // pivot row alpha_j = rho^T a_j for all j (dense result in row_alpha, size n+m)
  // Nonzeros of row_alpha are listed in row_nz; row_alpha is zero elsewhere.
  void pivotRow(const std::vector<double>& rho) {
    if (row_alpha.size() != static_cast<std::size_t>(n + m)) {
      row_alpha.assign(static_cast<std::size_t>(n + m), 0.0);
      row_nz.clear();
    }
    for (int j : row_nz) row_alpha[j] = 0.0;
    row_nz.clear();
    int nz = 0;
    for (int i = 0; i < m; ++i) nz += rho[i] != 0.0;
    if (nz * 3 < m) {
      for (int i = 0; i < m; ++i) {
        const double ri = rho[i];
        if (ri == 0.0) continue;
        for (int k = r_start[i]; k < r_start[i + 1]; ++k) {
          const int j = r_index[k];
          if (row_alpha[j] == 0.0) row_nz.push_back(j);
          row_alpha[j] += ri * r_value[k];
          if (row_alpha[j] == 0.0) row_alpha[j] = 1e-300;  // keep the list consistent on cancellation
        }
        row_alpha[n + i] = -ri;
        row_nz.push_back(n + i);
      }
    } else {
      for (int j = 0; j < n; ++j) {
        if (state[j] == VarStatus::basic) continue;  // only nonbasic entries are used
        const double v = dotColumn(j, rho);
        if (v != 0.0) {
          row_alpha[j] = v;
          row_nz.push_back(j);
        }
      }
      for (int i = 0; i < m; ++i)
        if (rho[i] != 0.0) {
          row_alpha[n + i] = -rho[i];
          row_nz.push_back(n + i);
        }
    }
  }

  [[nodiscard]] double dualInfeasibility(int j) const {
    switch (state[j]) {
      case VarStatus::basic:
      case VarStatus::fixed: return 0.0;
      case VarStatus::at_lower: return std::max(0.0, -d[j]);
      case VarStatus::at_upper: return std::max(0.0, d[j]);
      case VarStatus::at_zero: return std::abs(d[j]);
    }
    return 0.0;
  }
  [[nodiscard]] double primalInfeasibility(int v) const {
    if (x[v] < lo[v]) return lo[v] - x[v];
    if (x[v] > up[v]) return x[v] - up[v];
    return 0.0;
  }

  void maybeLog() {
    if (!opt.log) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_log).count() < opt.log_interval_s) return;
    last_log = now;
    LpProgress p;
    p.iterations = iter;
    double obj = 0.0;
    for (int j = 0; j < n; ++j) obj += cost[j] * x[j];
    p.objective = sense * obj + model.offset;
    for (int q = 0; q < m; ++q) p.primal_infeasibility += primalInfeasibility(head[q]);
    for (int j = 0; j < n + m; ++j) p.dual_infeasibility += dualInfeasibility(j);
    p.time_s = elapsed();
    p.phase = phase;
    opt.log(p);
  }

  // returns a limit outcome or optimal(=continue)
  bool limitHit(Outcome& out) {
    if (iter >= opt.iteration_limit) { out = Outcome::iteration_limit; return true; }
    if ((iter & 7) == 0 && elapsed() > opt.time_limit_s) { out = Outcome::time_limit; return true; }
    maybeLog();
    return false;
  }

  // After a fresh refactorisation in the dual: flip boxed variables, shift costs of others.
  void restoreDualFeasibility() {
    const double tol = opt.dual_feasibility_tol;
    bool flipped = false;
    for (int j = 0; j < n + m; ++j) {
      if (dualInfeasibility(j) <= tol) continue;
      if (boxed(j)) {
        state[j] = d[j] >= 0.0 ? VarStatus::at_lower : VarStatus::at_upper;
        flipped = true;
      } else {
        wcost[j] -= d[j];
        d[j] = 0.0;
      }
    }
    if (flipped) computePrimal();
  }

  void perturbCosts() {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double cmax = 0.0;
    for (int j = 0; j < n; ++j) cmax = std::max(cmax, std::abs(cost[j]));
    const double base = 5e-7 * std::max(1.0, std::min(cmax, 1e3));
    for (int j = 0; j < n; ++j) {
      if (lo[j] == up[j]) continue;
      const double xi = (base + 1e-7 * std::abs(cost[j])) * (1.0 + u(rng));
      // Only nonbasic costs move, so y = B^-T c_B and the other d_j stay
      // unchanged; the perturbation widens the dual feasible margin.
      const VarStatus s = state[j];
      if (s == VarStatus::at_lower) { wcost[j] += xi; d[j] += xi; }
      else if (s == VarStatus::at_upper) { wcost[j] -= xi; d[j] -= xi; }
    }
  }

  // Does row `pv` of the tableau (in row_alpha) prove that basic variable pv
  // cannot reach its violated bound over the box of the nonbasic variables?
  // x_pv = -sum_{j nonbasic} alpha_j x_j.
  [[nodiscard]] bool rowProvesInfeasible(int pv, double s) const {
    double reach = 0.0;  // s=+1: max of x_pv; s=-1: -(min of x_pv)
    for (int j = 0; j < n + m; ++j) {
      if (state[j] == VarStatus::basic) continue;
      const double a = -s * row_alpha[j];
      if (std::abs(a) < 1e-13) continue;
      const double b = a > 0 ? up[j] : lo[j];
      if (!finite(b)) return false;
      reach += a * b;
    }
    return s > 0 ? reach < lo[pv] - opt.primal_feasibility_tol : reach < -up[pv] - opt.primal_feasibility_tol;
  }

  // ------------------------------------------------------------------ dual simplex
  // Runs the dual simplex on the working bounds and costs from a dual feasible
  // basis (up to tolerances). Requires a valid factorisation, x and d.
  Outcome dualLoop() {
    const double tol_p = opt.primal_feasibility_tol;
    const double tol_d = opt.dual_feasibility_tol * opt.harris_tol_factor;
    std::vector<double> rho(static_cast<std::size_t>(m)), alpha(static_cast<std::size_t>(m)),
        tau(static_cast<std::size_t>(m)), flipcol(static_cast<std::size_t>(m));
    struct Cand {
      int j;
      double ratio, absa;
    };
    std::vector<Cand> cand, group;
    std::vector<int> flips;
    std::vector<char> rejected(static_cast<std::size_t>(m), 0);
    int num_rejected = 0;
    bool rejected_refactor = false;
    int retries = 0;
    while (true) {
      Outcome lim;
      if (limitHit(lim)) return lim;
      // ---- pricing
      int r = -1;
      double best = 0.0;
      for (int p = 0; p < m; ++p) {
        const int v = head[p];
        double inf = 0.0;
        if (x[v] < lo[v] - tol_p) inf = lo[v] - x[v];
        else if (x[v] > up[v] + tol_p) inf = x[v] - up[v];
        else continue;
        if (strict && inf * pmul[v] <= tol_p) continue;
        if (num_rejected > 0 && rejected[p]) continue;
        const double w = opt.pricing == DualPricing::dantzig ? 1.0 : dse[p];
        const double score = inf * inf / w;
        if (score > best) { best = score; r = p; }
      }
      if (r < 0) {
        if (num_rejected == 0) return Outcome::optimal;
        if (rejected_refactor) return Outcome::numerical_error;
        rejected_refactor = true;  // refactorise once and try the rejected rows again
        std::fill(rejected.begin(), rejected.end(), 0);
        num_rejected = 0;
        if (!refactor()) return Outcome::numerical_error;
        computePrimal();
        computeDual();
        restoreDualFeasibility();
        continue;
      }
      const int pv = head[r];
      const double s = x[pv] < lo[pv] ? 1.0 : -1.0;
      const double bound = s > 0 ? lo[pv] : up[pv];
      const double delta = std::abs(x[pv] - bound);
      // ---- BTRAN and pivot row
      std::fill(rho.begin(), rho.end(), 0.0);
      rho[r] = 1.0;
      lu.btran(rho);
      pivotRow(rho);
      // ---- candidates
      cand.clear();
      for (int j : row_nz) {
        const VarStatus st = state[j];
        if (st == VarStatus::basic || st == VarStatus::fixed) continue;
        const double aj = row_alpha[j];
        if (std::abs(aj) < opt.pivot_tol) continue;
        const double a = s * aj;
        double dj;
        if (st == VarStatus::at_lower) {
          if (a >= 0.0) continue;
          dj = std::max(d[j], 0.0);
        } else if (st == VarStatus::at_upper) {
          if (a <= 0.0) continue;
          dj = std::max(-d[j], 0.0);
        } else {
          dj = std::abs(d[j]);
        }
        cand.push_back({j, dj / std::abs(aj), std::abs(aj)});
      }
      // ---- bound-flipping ratio test with Harris passes
      flips.clear();
      double slope = delta;
      int q = -1;
      while (!cand.empty()) {
        double tmax = kInf;
        for (const auto& c : cand) tmax = std::min(tmax, c.ratio + tol_d / c.absa);
        group.clear();
        bool all_boxed = true;
        double drop = 0.0;
        for (const auto& c : cand)
          if (c.ratio <= tmax) {
            group.push_back(c);
            if (!boxed(c.j)) all_boxed = false;
            else drop += c.absa * (up[c.j] - lo[c.j]);
          }
        if (all_boxed && slope - drop > opt.primal_feasibility_tol) {
          slope -= drop;
          for (const auto& c : group) flips.push_back(c.j);
          std::erase_if(cand, [&](const Cand& c) { return c.ratio <= tmax; });
          continue;
        }
        double amax = -1.0;
        for (const auto& c : group)
          if (c.absa > amax) { amax = c.absa; q = c.j; }
        break;
      }
      if (q < 0) {
        if (lu.numUpdates() > 0 && retries < 2) {
          ++retries;
          if (!refactor()) return Outcome::numerical_error;
          computePrimal();
          computeDual();
          restoreDualFeasibility();
          continue;
        }
        if (!rowProvesInfeasible(pv, s)) {
          // round-off, not a proof: leave this row out of the pricing for now
          rejected[r] = 1;
          ++num_rejected;
          continue;
        }
        // Dual unbounded: primal infeasible. Farkas multipliers y = -s * rho.
        farkas.assign(static_cast<std::size_t>(m), 0.0);
        for (int i = 0; i < m; ++i) farkas[i] = -s * rho[i];
        return Outcome::infeasible;
      }
      retries = 0;
      if (num_rejected > 0) {
        std::fill(rejected.begin(), rejected.end(), 0);
        num_rejected = 0;
      }
      // ---- FTRAN entering column
      // (with the DSE vector tau = B^-1 rho and the bound-flip column in the same sweep)
      std::fill(alpha.begin(), alpha.end(), 0.0);
      addColumn(q, 1.0, alpha);
      {
        std::vector<double>* many[3];
        int count = 0;
        many[count++] = &alpha;
        const bool want_tau = opt.pricing == DualPricing::steepest_edge;
        if (want_tau) {
          tau = rho;
          many[count++] = &tau;
        }
        if (!flips.empty()) {
          std::fill(flipcol.begin(), flipcol.end(), 0.0);
          for (int j : flips) addColumn(j, state[j] == VarStatus::at_lower ? up[j] - lo[j] : lo[j] - up[j], flipcol);
          many[count++] = &flipcol;
        }
        lu.ftranMany(many, count);
      }
      const double arq = alpha[r];
      const double aq_row = row_alpha[q];
      if (std::abs(arq - aq_row) > 1e-7 * (1.0 + std::abs(arq)) || std::abs(arq) < 1e-12) {
        // inaccurate factors: refactorise and retry this iteration
        if (lu.numUpdates() == 0) {
          if (std::abs(arq) < 1e-12) return Outcome::numerical_error;
        } else {
          if (!refactor()) return Outcome::numerical_error;
          computePrimal();
          computeDual();
          restoreDualFeasibility();
          continue;
        }
      }
      // ---- dual update
      if (dualInfeasibility(q) > 0.0) {  // Harris may pick a slightly infeasible d_q: shift it to zero
        wcost[q] -= d[q];
        d[q] = 0.0;
      }
      const double theta_d = d[q] / aq_row;
      if (theta_d != 0.0)
        for (int j : row_nz)
          if (state[j] != VarStatus::basic) d[j] -= theta_d * row_alpha[j];
      d[q] = 0.0;
      d[pv] = -theta_d;
      // ---- bound flips
      if (!flips.empty()) {
        for (int j : flips) {
          state[j] = state[j] == VarStatus::at_lower ? VarStatus::at_upper : VarStatus::at_lower;
          x[j] = nonbasicValue(j);
        }
        for (int p = 0; p < m; ++p) x[head[p]] -= flipcol[p];
      }
      // ---- primal update
      const double theta_p = (x[pv] - bound) / arq;
      for (int p = 0; p < m; ++p)
        if (alpha[p] != 0.0) x[head[p]] -= theta_p * alpha[p];
      x[q] += theta_p;
      x[pv] = bound;
      // ---- steepest-edge weights
      if (opt.pricing == DualPricing::steepest_edge) {
        double wr = 0.0;
        for (double v : rho) wr += v * v;
        for (int p = 0; p < m; ++p) {
          if (p == r || alpha[p] == 0.0) continue;
          const double ratio = alpha[p] / arq;
          dse[p] = std::max(dse[p] + ratio * (ratio * wr - 2.0 * tau[p]), kMinWeight);
        }
        dse[r] = std::max(wr / (arq * arq), kMinWeight);
      } else if (opt.pricing == DualPricing::devex) {
        const double wr = dse[r];
        for (int p = 0; p < m; ++p) {
          if (p == r || alpha[p] == 0.0) continue;
          const double ratio = alpha[p] / arq;
          dse[p] = std::max(dse[p], ratio * ratio * wr);
        }
        dse[r] = std::max(wr / (arq * arq), 1.0);
      }
      // ---- basis change
      head[r] = q;
      state[q] = VarStatus::basic;
      state[pv] = s > 0 ? VarStatus::at_lower : VarStatus::at_upper;
      if (lo[pv] == up[pv]) state[pv] = VarStatus::fixed;
      lu.update(r, alpha);
      ++iter;
      if (lu.numUpdates() >= opt.refactor_interval) {
        if (!refactor()) return Outcome::numerical_error;
        computePrimal();
        computeDual();
        restoreDualFeasibility();
      }
    }
  }

  // ------------------------------------------------------------------ primal simplex
  // Phase 2 from a primal feasible basis (working bounds, working costs).
  Outcome primalLoop() {
    const double tol_p = opt.primal_feasibility_tol * opt.harris_tol_factor;
    const double tol_d = opt.dual_feasibility_tol;
    std::vector<double> alpha(static_cast<std::size_t>(m)), rho(static_cast<std::size_t>(m));
    int retries = 0;
    while (true) {
      Outcome lim;
      if (limitHit(lim)) return lim;
      // ---- pricing (Dantzig on the scaled problem)
      int q = -1;
      double best = tol_d;
      double dir = 0.0;
      for (int j = 0; j < n + m; ++j) {
        const double inf = strict ? dualInfeasibility(j) * dmul[j] : dualInfeasibility(j);
        if (inf > best) { best = inf; q = j; }
      }
      if (q < 0) return Outcome::optimal;
      dir = d[q] < 0.0 ? 1.0 : -1.0;
      std::fill(alpha.begin(), alpha.end(), 0.0);
      addColumn(q, 1.0, alpha);
      lu.ftran(alpha);
      // ---- Harris two-pass ratio test; x_B changes by -dir * t * alpha
      double tmax = kInf;
      for (int p = 0; p < m; ++p) {
        const double ch = -dir * alpha[p];
        if (std::abs(ch) < opt.pivot_tol) continue;
        const int v = head[p];
        if (ch < 0.0 && finite(lo[v])) tmax = std::min(tmax, (x[v] - lo[v] + tol_p) / -ch);
        else if (ch > 0.0 && finite(up[v])) tmax = std::min(tmax, (up[v] - x[v] + tol_p) / ch);
      }
      const double own = up[q] - lo[q];  // inf unless boxed
      if (!finite(tmax) && !finite(own)) {
        if (lu.numUpdates() > 0 && retries < 1) {
          ++retries;
          if (!refactor()) return Outcome::numerical_error;
          computePrimal();
          computeDual();
          continue;
        }
        ray.assign(static_cast<std::size_t>(n + m), 0.0);
        ray[q] = dir;
        for (int p = 0; p < m; ++p) ray[head[p]] = -dir * alpha[p];
        return Outcome::unbounded;
      }
      retries = 0;
      int r = -1;
      double amax = 0.0, t = kInf;
      for (int p = 0; p < m; ++p) {
        const double ch = -dir * alpha[p];
        if (std::abs(ch) < opt.pivot_tol) continue;
        const int v = head[p];
        double ratio;
        if (ch < 0.0 && finite(lo[v])) ratio = (x[v] - lo[v]) / -ch;
        else if (ch > 0.0 && finite(up[v])) ratio = (up[v] - x[v]) / ch;
        else continue;
        if (ratio <= tmax && std::abs(ch) > amax) {
          amax = std::abs(ch);
          r = p;
          t = std::max(ratio, 0.0);
        }
      }
      if (finite(own) && (r < 0 || own <= t)) {
        // bound flip of the entering variable, no basis change
        for (int p = 0; p < m; ++p) x[head[p]] -= dir * own * alpha[p];
        state[q] = state[q] == VarStatus::at_lower ? VarStatus::at_upper : VarStatus::at_lower;
        x[q] = nonbasicValue(q);
        ++iter;
        continue;
      }
      const int pv = head[r];
      const bool to_lower = -dir * alpha[r] < 0.0;
      for (int p = 0; p < m; ++p)
        if (alpha[p] != 0.0) x[head[p]] -= dir * t * alpha[p];
      x[q] += dir * t;
      x[pv] = to_lower ? lo[pv] : up[pv];
      // ---- dual update through the pivot row
      std::fill(rho.begin(), rho.end(), 0.0);
      rho[r] = 1.0;
      lu.btran(rho);
      pivotRow(rho);
      const double theta_d = d[q] / alpha[r];
      for (int j : row_nz)
        if (state[j] != VarStatus::basic) d[j] -= theta_d * row_alpha[j];
      d[q] = 0.0;
      d[pv] = -theta_d;
      head[r] = q;
      state[q] = VarStatus::basic;
      state[pv] = to_lower ? VarStatus::at_lower : VarStatus::at_upper;
      if (lo[pv] == up[pv]) state[pv] = VarStatus::fixed;
      dse[r] = 1.0;
      lu.update(r, alpha);
      ++iter;
      if (lu.numUpdates() >= opt.refactor_interval) {
        if (!refactor()) return Outcome::numerical_error;
        computePrimal();
        computeDual();
      }
    }
  }

  [[nodiscard]] double maxPrimalInfeasibility() const {
    double mx = 0.0;
    for (int p = 0; p < m; ++p) mx = std::max(mx, primalInfeasibility(head[p]));
    return mx;
  }
  [[nodiscard]] double maxDualInfeasibility() const {
    double mx = 0.0;
    for (int j = 0; j < n + m; ++j) mx = std::max(mx, dualInfeasibility(j));
    return mx;
  }

  void useTrueBounds() {
    lo = lo0;
    up = up0;
    for (int j = 0; j < n + m; ++j) fixNonbasicStatus(j);
  }

  // Sets the boxed nonbasic variables to the bound matching the sign of d.
  void flipToDualFeasible() {
    for (int j = 0; j < n + m; ++j)
      if (state[j] == VarStatus::at_lower || state[j] == VarStatus::at_upper) {
        if (boxed(j) && dualInfeasibility(j) > opt.dual_feasibility_tol)
          state[j] = d[j] >= 0.0 ? VarStatus::at_lower : VarStatus::at_upper;
      }
  }

  // Dual phase 1 on the auxiliary box problem. Returns true if the final basis
  // is dual feasible for the true bounds.
  Outcome dualPhase1(bool& dual_feasible) {
    phase = "dual1";
    for (int j = 0; j < n + m; ++j) {
      const bool fl = finite(lo0[j]), fu = finite(up0[j]);
      if (fl && fu) { lo[j] = 0.0; up[j] = 0.0; }
      else if (fl) { lo[j] = 0.0; up[j] = 1.0; }
      else if (fu) { lo[j] = -1.0; up[j] = 0.0; }
      else { lo[j] = -kAuxFreeBound; up[j] = kAuxFreeBound; }
      if (state[j] != VarStatus::basic) state[j] = d[j] >= 0.0 ? VarStatus::at_lower : VarStatus::at_upper;
    }
    computePrimal();
    Outcome out = dualLoop();
    if (out != Outcome::optimal && out != Outcome::infeasible) return out;
    useTrueBounds();
    flipToDualFeasible();
    computePrimal();
    dual_feasible = maxDualInfeasibility() <= opt.dual_feasibility_tol;
    phase = "dual2";
    return Outcome::optimal;
  }

  // Full solve on the current basis. Fills farkas / ray on infeasible / unbounded.
  Outcome run(bool warm) {
    wcost = cost;
    lo = lo0;
    up = up0;
    x.assign(static_cast<std::size_t>(n + m), 0.0);
    d.assign(static_cast<std::size_t>(n + m), 0.0);
    for (int j = 0; j < n + m; ++j) fixNonbasicStatus(j);
    // A warm start after bound or cost changes keeps the factorisation (the matrix
    // and the basis are those it factorises: every row, column or basis change
    // clears lu_current): a fresh one always, one with etas if
    // keep_factor_updates and it passes the residual check, else it is
    // refactorised. (docs/lp-engine.md: the search for a factorisation defect
    // behind the n = 8 seed 49 rearrangement stall found none; that stall is a
    // search effect.)
    const bool keep_lu = warm && lu_current && lu.valid() && (opt.keep_factor_updates || lu.numUpdates() == 0);
    if (!keep_lu && !refactor()) return Outcome::numerical_error;
    computePrimal();
    computeDual();
    if (keep_lu && lu.numUpdates() > 0 && !factorAccurate()) {
      if (!refactor()) return Outcome::numerical_error;
      computePrimal();
      computeDual();
    }
    const double ptol = opt.primal_feasibility_tol;
    // Primal feasible but not dual feasible (cost change, new columns): primal simplex.
    // (Only for warm starts: from the slack basis the dual simplex is the better engine.)
    if (warm && maxPrimalInfeasibility() <= ptol && maxDualInfeasibility() > opt.dual_feasibility_tol) {
      phase = "primal";
      Outcome out = primalLoop();
      if (out != Outcome::optimal) return out;
      return Outcome::optimal;
    }
    flipToDualFeasible();
    computePrimal();
    if (maxDualInfeasibility() > opt.dual_feasibility_tol) {
      bool dual_feasible = false;
      Outcome out = dualPhase1(dual_feasible);
      if (out != Outcome::optimal) return out;
      if (!dual_feasible) return feasibilityThenPrimal();
    }
    phase = "dual2";
    if (opt.perturbation) perturbCosts();
    Outcome out = dualLoop();
    if (out != Outcome::optimal) return out;
    // remove perturbation and shifts; finish with the primal simplex
    wcost = cost;
    computeDual();
    if (maxDualInfeasibility() > opt.dual_feasibility_tol) {
      phase = "primal";
      out = primalLoop();
      if (out != Outcome::optimal) return out;
      // primal may end slightly dual infeasible after accumulated error: final recompute
    }
    return Outcome::optimal;
  }

  // The problem is dual infeasible: find a primal feasible point with zero
  // costs (dual simplex), then run the primal simplex on the true costs.
  Outcome feasibilityThenPrimal() {
    phase = "feasibility";
    std::fill(wcost.begin(), wcost.end(), 0.0);
    useTrueBounds();
    computePrimal();
    computeDual();
    if (opt.perturbation) perturbCosts();
    Outcome out = dualLoop();
    if (out != Outcome::optimal) return out;
    wcost = cost;
    computeDual();
    phase = "primal";
    return primalLoop();
  }
};

// ====================================================================== public API

DualSimplex::DualSimplex() : DualSimplex(Options{}) {}
DualSimplex::DualSimplex(Options options) : impl_(std::make_unique<Impl>(std::move(options))) {}
DualSimplex::~DualSimplex() = default;
DualSimplex::DualSimplex(DualSimplex&&) noexcept = default;
DualSimplex& DualSimplex::operator=(DualSimplex&&) noexcept = default;

DualSimplex::Options& DualSimplex::options() { return impl_->opt; }
const DualSimplex::Options& DualSimplex::options() const { return impl_->opt; }
const LpModel& DualSimplex::model() const { return impl_->model; }

void DualSimplex::load(const LpModel& model) {
  model.validate();
  auto& s = *impl_;
  s.model = model;
  s.loaded = true;
  s.scale_valid = false;
  s.dirty = true;
  s.have_basis = false;
  s.lu_current = false;
  s.lu.invalidate();
}

LpResult DualSimplex::solve() {
  auto& s = *impl_;
  if (!s.loaded) throw ModelError("DualSimplex::solve: no model loaded");
  if (!(s.opt.primal_feasibility_tol > 0.0) || !(s.opt.dual_feasibility_tol > 0.0) || !(s.opt.pivot_tol > 0.0))
    throw ModelError("DualSimplex::Options: tolerances must be positive");
  if (s.opt.refactor_interval < 1)
    throw ModelError(fmt::format("DualSimplex::Options: refactor_interval = {} must be >= 1", s.opt.refactor_interval));
  s.t0 = Clock::now();
  s.last_log = s.t0;
  s.iter = 0;
  s.rng.seed(s.opt.seed);
  s.farkas.clear();
  s.ray.clear();
  if (s.dirty) s.rebuild();
  const bool warm =
      s.have_basis && static_cast<int>(s.head.size()) == s.m && static_cast<int>(s.state.size()) == s.n + s.m;
  if (!warm) s.slackBasis();
  if (static_cast<int>(s.dse.size()) != s.m) s.dse.assign(static_cast<std::size_t>(s.m), 1.0);

  s.setupStrict();
  s.strict = false;
  Outcome out = s.run(warm);
  // Accuracy check on a fresh factorisation; one more pass if it drifted.
  if (out == Outcome::optimal) {
    for (int pass = 0; pass < 3; ++pass) {
      s.wcost = s.cost;
      // x and d are recomputed from the factorisation, which is refactorised only
      // when it is not current or when one with etas fails the residual check
      const bool keep = s.lu_current && s.lu.valid() && (s.opt.keep_factor_updates || s.lu.numUpdates() == 0);
      if (!keep && !s.refactor()) {
        out = Outcome::numerical_error;
        break;
      }
      s.computePrimal();
      s.computeDual();
      if (keep && s.lu.numUpdates() > 0 && !s.factorAccurate()) {
        if (!s.refactor()) {
          out = Outcome::numerical_error;
          break;
        }
        s.computePrimal();
        s.computeDual();
      }
      s.refinePrimal();
      // judged in the model's units (strict), not only on the scaled problem
      const bool pf = s.maxPrimalInfeasibilityUnscaled() <= s.opt.primal_feasibility_tol &&
                      s.maxPrimalInfeasibility() <= s.opt.primal_feasibility_tol;
      const bool df = s.maxDualInfeasibilityUnscaled() <= s.opt.dual_feasibility_tol &&
                      s.maxDualInfeasibility() <= s.opt.dual_feasibility_tol;
      if (pf && df) break;
      s.strict = true;
      if (pf) { s.phase = "primal"; out = s.primalLoop(); }
      else { s.phase = "dual2"; s.restoreDualFeasibility(); out = s.dualLoop(); s.wcost = s.cost; }
      s.strict = false;
      if (out != Outcome::optimal) break;
    }
  }

  LpResult res;
  res.iterations = s.iter;
  switch (out) {
    case Outcome::optimal: res.status = LpStatus::optimal; break;
    case Outcome::infeasible: res.status = LpStatus::infeasible; break;
    case Outcome::unbounded: res.status = LpStatus::unbounded; break;
    case Outcome::time_limit: res.status = LpStatus::time_limit; break;
    case Outcome::iteration_limit: res.status = LpStatus::iteration_limit; break;
    case Outcome::numerical_error: res.status = LpStatus::numerical_error; break;
  }
  const int n = s.n, m = s.m;
  const auto& M = s.model;
  auto& sol = res.solution;
  sol.x.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) sol.x[j] = s.x[j] * s.col_scale[j];
  // snap nonbasic columns exactly onto their bounds
  for (int j = 0; j < n; ++j) {
    if (s.state[j] == VarStatus::at_lower || s.state[j] == VarStatus::fixed) sol.x[j] = M.col_lower[j];
    else if (s.state[j] == VarStatus::at_upper) sol.x[j] = M.col_upper[j];
    else if (s.state[j] == VarStatus::at_zero) sol.x[j] = 0.0;
  }
  sol.row_activity = M.rowActivity(sol.x);
  if (s.lu.valid()) {
    std::vector<double> y(static_cast<std::size_t>(m), 0.0);
    for (int p = 0; p < m; ++p) y[p] = s.cost[s.head[p]];
    s.lu.btran(y);
    sol.row_dual.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) sol.row_dual[i] = s.sense * y[i] * s.row_scale[i];
  } else {
    sol.row_dual.assign(static_cast<std::size_t>(m), 0.0);
  }
  sol.col_dual.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    double dj = M.cost[j];
    for (int k = M.a.start[j]; k < M.a.start[j + 1]; ++k) dj -= M.a.value[k] * sol.row_dual[M.a.index[k]];
    sol.col_dual[j] = dj;
  }
  sol.basis = basis();
  res.objective = M.objectiveValue(sol.x);
  // unscaled infeasibilities
  double pinf = 0.0, dinf = 0.0;
  for (int j = 0; j < n; ++j)
    pinf = std::max({pinf, M.col_lower[j] - sol.x[j], sol.x[j] - M.col_upper[j]});
  for (int i = 0; i < m; ++i)
    pinf = std::max({pinf, M.row_lower[i] - sol.row_activity[i], sol.row_activity[i] - M.row_upper[i]});
  auto dualInf = [&](VarStatus st, double dv) {
    dv *= s.sense;
    switch (st) {
      case VarStatus::basic:
      case VarStatus::at_zero: return std::abs(dv);
      case VarStatus::at_lower: return std::max(0.0, -dv);
      case VarStatus::at_upper: return std::max(0.0, dv);
      case VarStatus::fixed: return 0.0;
    }
    return 0.0;
  };
  for (int j = 0; j < n; ++j) dinf = std::max(dinf, dualInf(s.state[j], sol.col_dual[j]));
  for (int i = 0; i < m; ++i) dinf = std::max(dinf, dualInf(s.state[n + i], sol.row_dual[i]));
  res.max_primal_infeasibility = pinf;
  res.max_dual_infeasibility = dinf;
  if (out == Outcome::infeasible) {
    res.farkas_y.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) res.farkas_y[i] = s.farkas[i] * s.row_scale[i];
  }
  if (out == Outcome::unbounded) {
    res.primal_ray.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) res.primal_ray[j] = s.ray[j] * s.col_scale[j];
  }
  res.time_s = s.elapsed();
  return res;
}

// ---------------------------------------------------------------- modification

int DualSimplex::addRow(double lower, double upper, std::span<const int> cols, std::span<const double> values) {
  auto& s = *impl_;
  if (!s.loaded) throw ModelError("DualSimplex::addRow: no model loaded");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
    throw ModelError(fmt::format("DualSimplex::addRow: invalid bounds [{}, {}]", lower, upper));
  const int i = s.model.addRow(lower, upper, cols, values);
  if (s.scale_valid) s.row_scale.push_back(s.newRowScale(cols, values));
  if (s.have_basis) {
    s.state.push_back(VarStatus::basic);
    s.head.push_back(s.model.numCols() + i);
    s.dse.push_back(1.0);
  }
  s.dirty = true;
  return i;
}

int DualSimplex::addColumn(double cost, double lower, double upper, std::span<const int> rows,
                           std::span<const double> values) {
  auto& s = *impl_;
  if (!s.loaded) throw ModelError("DualSimplex::addColumn: no model loaded");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper || std::isnan(cost))
    throw ModelError(fmt::format("DualSimplex::addColumn: invalid bounds [{}, {}] or cost {}", lower, upper, cost));
  const int nold = s.model.numCols();
  const int j = s.model.addColumn(cost, lower, upper, rows, values);
  if (s.scale_valid) s.col_scale.push_back(s.newColScale(rows, values));
  if (s.have_basis) {
    s.state.insert(s.state.begin() + nold, VarStatus::at_lower);
    for (int& v : s.head)
      if (v >= nold) ++v;
  }
  s.dirty = true;
  return j;
}

void DualSimplex::deleteRows(std::span<const int> rows) {
  auto& s = *impl_;
  if (!s.loaded) throw ModelError("DualSimplex::deleteRows: no model loaded");
  LpModel& M = s.model;
  const int m = M.numRows(), n = M.numCols();
  std::vector<char> del(static_cast<std::size_t>(m), 0);
  for (int r : rows) {
    if (r < 0 || r >= m) throw ModelError(fmt::format("DualSimplex::deleteRows: row {} out of range", r));
    del[r] = 1;
  }
  std::vector<int> newidx(static_cast<std::size_t>(m), -1);
  int mm = 0;
  for (int i = 0; i < m; ++i)
    if (!del[i]) newidx[i] = mm++;
  // basis bookkeeping first (uses the old matrix)
  if (s.have_basis && static_cast<int>(s.state.size()) == n + m) {
    int surplus = 0;
    for (int i = 0; i < m; ++i)
      if (del[i] && s.state[n + i] != VarStatus::basic) ++surplus;
    std::vector<int> newhead;
    std::vector<double> newdse;
    for (int p = 0; p < m; ++p) {
      const int v = s.head[p];
      if (v >= n && del[v - n]) continue;
      newhead.push_back(v);
      newdse.push_back(p < static_cast<int>(s.dse.size()) ? s.dse[p] : 1.0);
    }
    // drop `surplus` basic structurals, preferring those with entries in deleted rows
    for (int k = 0; k < surplus && !newhead.empty(); ++k) {
      int best = -1;
      double bestv = -1.0;
      for (std::size_t p = 0; p < newhead.size(); ++p) {
        const int v = newhead[p];
        if (v >= n) continue;
        double w = 0.0;
        for (int e = M.a.start[v]; e < M.a.start[v + 1]; ++e)
          if (del[M.a.index[e]]) w = std::max(w, std::abs(M.a.value[e]));
        if (w > bestv) { bestv = w; best = static_cast<int>(p); }
      }
      if (best < 0) best = static_cast<int>(newhead.size()) - 1;
      const int v = newhead[best];
      s.state[v] = VarStatus::at_lower;  // fixed up to the true bounds at the next solve
      newhead.erase(newhead.begin() + best);
      newdse.erase(newdse.begin() + best);
    }
    std::vector<VarStatus> newstate(s.state.begin(), s.state.begin() + n);
    for (int i = 0; i < m; ++i)
      if (!del[i]) newstate.push_back(s.state[n + i]);
    for (int& v : newhead)
      if (v >= n) v = n + newidx[v - n];
    s.state = std::move(newstate);
    s.head = std::move(newhead);
    s.dse = std::move(newdse);
    // more positions than rows cannot happen; fewer is repaired by setBasis-like fill below
    while (static_cast<int>(s.head.size()) < mm) {
      for (int i = 0; i < mm; ++i)
        if (s.state[n + i] != VarStatus::basic) {
          s.state[n + i] = VarStatus::basic;
          s.head.push_back(n + i);
          s.dse.push_back(1.0);
          break;
        }
    }
  }
  // rebuild the model without the rows
  SparseMatrix A;
  A.rows = mm;
  A.cols = n;
  A.start.assign(1, 0);
  for (int j = 0; j < n; ++j) {
    for (int k = M.a.start[j]; k < M.a.start[j + 1]; ++k)
      if (!del[M.a.index[k]]) {
        A.index.push_back(newidx[M.a.index[k]]);
        A.value.push_back(M.a.value[k]);
      }
    A.start.push_back(static_cast<int>(A.index.size()));
  }
  M.a = std::move(A);
  auto compact = [&](auto& v) {
    if (v.empty()) return;
    std::size_t w = 0;
    for (int i = 0; i < m; ++i)
      if (!del[i]) v[w++] = std::move(v[i]);
    v.resize(w);
  };
  compact(M.row_lower);
  compact(M.row_upper);
  compact(M.row_names);
  if (s.scale_valid) compact(s.row_scale);
  s.dirty = true;
}

void DualSimplex::setColBounds(int col, double lower, double upper) {
  auto& s = *impl_;
  if (col < 0 || col >= s.model.numCols())
    throw ModelError(fmt::format("DualSimplex::setColBounds: column {} out of range", col));
  if (std::isnan(lower) || std::isnan(upper) || lower > upper || lower == kInf || upper == -kInf)
    throw ModelError(fmt::format("DualSimplex::setColBounds: invalid bounds [{}, {}] for column {}", lower, upper, col));
  s.model.col_lower[col] = lower;
  s.model.col_upper[col] = upper;
  if (!s.dirty) {
    s.lo0[col] = lower / s.col_scale[col];
    s.up0[col] = upper / s.col_scale[col];
  }
}

void DualSimplex::setRowBounds(int row, double lower, double upper) {
  auto& s = *impl_;
  if (row < 0 || row >= s.model.numRows())
    throw ModelError(fmt::format("DualSimplex::setRowBounds: row {} out of range", row));
  if (std::isnan(lower) || std::isnan(upper) || lower > upper || lower == kInf || upper == -kInf)
    throw ModelError(fmt::format("DualSimplex::setRowBounds: invalid bounds [{}, {}] for row {}", lower, upper, row));
  s.model.row_lower[row] = lower;
  s.model.row_upper[row] = upper;
  if (!s.dirty) {
    s.lo0[s.n + row] = lower * s.row_scale[row];
    s.up0[s.n + row] = upper * s.row_scale[row];
  }
}

void DualSimplex::setCost(int col, double c) {
  auto& s = *impl_;
  if (col < 0 || col >= s.model.numCols())
    throw ModelError(fmt::format("DualSimplex::setCost: column {} out of range", col));
  if (!std::isfinite(c)) throw ModelError(fmt::format("DualSimplex::setCost: cost {} of column {} is not finite", c, col));
  s.model.cost[col] = c;
  if (!s.dirty) s.cost[col] = s.sense * c * s.col_scale[col];
}

Basis DualSimplex::basis() const {
  const auto& s = *impl_;
  Basis b;
  if (!s.have_basis) return b;
  const int n = s.model.numCols(), m = s.model.numRows();
  if (static_cast<int>(s.state.size()) != n + m) return b;
  b.col_status.assign(s.state.begin(), s.state.begin() + n);
  b.row_status.assign(s.state.begin() + n, s.state.end());
  return b;
}

void DualSimplex::setBasis(const Basis& b) {
  auto& s = *impl_;
  const int n = s.model.numCols(), m = s.model.numRows();
  if (static_cast<int>(b.col_status.size()) != n || static_cast<int>(b.row_status.size()) != m)
    throw ModelError(fmt::format("DualSimplex::setBasis: basis has {} column and {} row statuses, model has {} and {}",
                                 b.col_status.size(), b.row_status.size(), n, m));
  s.state.assign(b.col_status.begin(), b.col_status.end());
  s.state.insert(s.state.end(), b.row_status.begin(), b.row_status.end());
  s.head.clear();
  for (int v = 0; v < n + m; ++v)
    if (s.state[v] == VarStatus::basic) {
      if (static_cast<int>(s.head.size()) < m) s.head.push_back(v);
      else s.state[v] = VarStatus::at_lower;
    }
  for (int i = 0; i < m && static_cast<int>(s.head.size()) < m; ++i)
    if (s.state[n + i] != VarStatus::basic) {
      s.state[n + i] = VarStatus::basic;
      s.head.push_back(n + i);
    }
  s.dse.assign(static_cast<std::size_t>(m), 1.0);
  s.have_basis = true;
  s.lu_current = false;
}

std::vector<int> DualSimplex::basicVariables() const { return impl_->head; }

std::vector<double> DualSimplex::tableauRow(int position) const {
  auto& s = *impl_;
  if (!s.lu.valid() || !s.lu_current || s.dirty)
    throw ModelError("DualSimplex::tableauRow: no factorised basis (solve first)");
  if (position < 0 || position >= s.m)
    throw ModelError(fmt::format("DualSimplex::tableauRow: position {} out of range", position));
  std::vector<double> rho(static_cast<std::size_t>(s.m), 0.0);
  rho[position] = 1.0;
  s.lu.btran(rho);
  s.pivotRow(rho);
  auto scaleOf = [&](int v) { return v < s.n ? s.col_scale[v] : 1.0 / s.row_scale[v - s.n]; };
  const int bv = s.head[position];
  std::vector<double> row(static_cast<std::size_t>(s.n + s.m), 0.0);
  for (int v = 0; v < s.n + s.m; ++v) {
    if (s.state[v] == VarStatus::basic) continue;
    row[v] = s.row_alpha[v] * scaleOf(bv) / scaleOf(v);
  }
  row[bv] = 1.0;
  return row;
}

std::vector<double> DualSimplex::solveBasis(std::span<const double> rhs) const {
  auto& s = *impl_;
  if (!s.lu.valid() || !s.lu_current || s.dirty)
    throw ModelError("DualSimplex::solveBasis: no factorised basis (solve first)");
  if (static_cast<int>(rhs.size()) != s.m)
    throw ModelError(fmt::format("DualSimplex::solveBasis: rhs has size {}, expected {}", rhs.size(), s.m));
  std::vector<double> w(static_cast<std::size_t>(s.m));
  for (int i = 0; i < s.m; ++i) w[i] = rhs[i] * s.row_scale[i];
  s.lu.ftran(w);
  for (int p = 0; p < s.m; ++p) {
    const int v = s.head[p];
    w[p] *= v < s.n ? s.col_scale[v] : 1.0 / s.row_scale[v - s.n];
  }
  return w;
}

}  // namespace duet::milp
