// duet — bounded revised dual simplex (see duet/milp/dual_simplex.h and docs/lp-engine.md).
#include "duet/milp/dual_simplex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "detail/basis_factor.h"
#include "duet/milp/errors.h"

namespace duet::milp {

namespace {

using Clock = std::chrono::steady_clock;

// Fixed numerical constants of the simplex (the tolerances a caller may change
// are in DualSimplex::Options). All act on the scaled problem.
constexpr double kAuxFreeBound = 1000.0;  // dual phase 1 box [-1000, 1000] of a free variable
// Artificial bounds of a cold start: a nonbasic variable whose reduced cost
// points to an infinite bound gets a bound this far from its finite one (or
// [-kArtificialBound, kArtificialBound] when free), which makes the start dual
// feasible by a flip. Measured on Netlib (2026-12-18): 1e5 to 1e10 give about
// the same iteration counts; the smaller end keeps the primal values moderate.
constexpr double kArtificialBound = 1e6;
constexpr double kMinWeight = 1e-6;            // floor of the dual steepest-edge weights
constexpr double kDevexReferenceWeight = 1.0;  // floor of the leaving row's Devex weight
constexpr double kFactorResidualTol = 1e-9;    // relative residual a kept factorisation must meet
// The pivot from the FTRAN column and from the BTRAN row must agree to this,
// relative to 1 + |pivot|, else the factors are deemed inaccurate.
constexpr double kPivotAgreementTol = 1e-7;
constexpr double kTinyPivot = 1e-12;  // a pivot below this (absolute) is never accepted
// Tableau entries below this (absolute) are ignored when a row is checked as a
// proof of primal infeasibility.
constexpr double kProofZeroEntry = 1e-13;
// A pivot-row entry that cancels to exactly 0 is stored as this, so that the list
// of its nonzeros stays consistent (it is far below every tolerance).
constexpr double kCancelledEntry = 1e-300;
// The pivot row is formed row-wise (from rho's nonzeros) when fewer than
// m / kRowWiseDensityDivisor entries of rho are nonzero, else column by column.
constexpr int kRowWiseDensityDivisor = 3;
// Cost perturbation: xi_j = (base + kPerturbRelative |c_j|) (1 + U[0,1)) with
// base = kPerturbBase * clamp(max_j |c_j|, 1, kPerturbCostCap), or
// kPerturbBaseCold instead of kPerturbBase in a solve from a cold start. The
// larger cold value was chosen on Netlib's iteration counts (1e-5 against 5e-7:
// sum over the 88 LPs of log(iterations) -2.5) and checked on the held-out
// root LPs of MIPLIB 3 (-0.5); warm starts in branch-and-cut keep the small one.
constexpr double kPerturbBase = 5e-7;
constexpr double kPerturbBaseCold = 1e-5;
constexpr double kPerturbCostCap = 1e3;
constexpr double kPerturbRelative = 1e-7;
constexpr int kScalingPasses = 6;         // geometric-mean scaling passes before equilibration
constexpr int kMaxRefactorAttempts = 20;  // refactorisations that replace singular columns
// Refactorisations in a row after a ratio test found no pivot (dual, primal).
constexpr int kMaxDualRatioRetries = 2;
constexpr int kMaxPrimalRatioRetries = 1;
// The clock and the Termination are read every this many iterations.
constexpr std::int64_t kTimeCheckPeriod = 8;
// Accuracy passes at the end of an optimal solve (DualSimplex::solve).
constexpr int kFinalPasses = 3;

bool finite(double v) { return std::isfinite(v); }

// Power of two nearest to v (scale factors as powers of two scale exactly).
double pow2(double v) {
  if (!(v > 0.0) || !finite(v)) return 1.0;
  return std::exp2(std::round(std::log2(v)));
}

enum class Outcome {
  kOptimal,
  kInfeasible,
  kUnbounded,
  kTimeLimit,
  kIterationLimit,
  kNumericalError,
  kInterrupted
};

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
  std::vector<double> cost;      // scaled, minimisation sense, size n+m
  std::vector<double> lo0, up0;  // scaled true bounds
  std::vector<double> lo, up;    // working bounds (differ in dual phase 1)
  std::vector<double> wcost;     // working cost (perturbed / shifted)
  double sense = 1.0;            // +1 minimise, -1 maximise

  // ---- basis ----
  std::vector<int> head;         // variable basic at each position
  std::vector<VarStatus> state;  // per variable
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
    for (int pass = 0; pass < kScalingPasses; ++pass) {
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
    for (std::size_t k = 0; k < rows.size(); ++k)
      vmax = std::max(vmax, std::abs(vals[k]) * row_scale[rows[k]]);
    return vmax > 0.0 ? pow2(1.0 / vmax) : 1.0;
  }

  void rebuild() {
    m = model.numRows();
    n = model.numCols();
    if (!scale_valid) {
      computeScaling();
      scale_valid = true;
    }
    sense = model.sense == ObjSense::kMaximize ? -1.0 : 1.0;
    const auto& A = model.a;
    a_start = A.start;
    a_index = A.index;
    a_value.resize(A.value.size());
    for (int j = 0; j < n; ++j)
      for (int k = A.start[j]; k < A.start[j + 1]; ++k)
        a_value[k] = A.value[k] * col_scale[j] * row_scale[A.index[k]];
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
    state.assign(static_cast<std::size_t>(n + m), VarStatus::kAtLower);
    for (int i = 0; i < m; ++i) {
      head[i] = n + i;
      state[n + i] = VarStatus::kBasic;
    }
    for (int j = 0; j < n; ++j) state[j] = VarStatus::kAtLower;
    dse.assign(static_cast<std::size_t>(m), 1.0);
    have_basis = true;
    lu_current = false;
  }

  // Nonbasic status consistent with the working bounds, keeping the side when possible.
  void fixNonbasicStatus(int j) {
    const bool fl = finite(lo[j]), fu = finite(up[j]);
    VarStatus& s = state[j];
    if (s == VarStatus::kBasic) return;
    if (fl && fu && lo[j] == up[j])
      s = VarStatus::kFixed;
    else if (fl && fu) {
      if (s != VarStatus::kAtUpper) s = VarStatus::kAtLower;
    } else if (fl)
      s = VarStatus::kAtLower;
    else if (fu)
      s = VarStatus::kAtUpper;
    else
      s = VarStatus::kAtZero;
  }
  [[nodiscard]] double nonbasicValue(int j) const {
    switch (state[j]) {
      case VarStatus::kAtUpper:
        return up[j];
      case VarStatus::kAtZero:
        return 0.0;
      default:
        return lo[j];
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
    for (int attempt = 0; attempt < kMaxRefactorAttempts; ++attempt) {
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
            if (!row_used[i]) {
              row = i;
              break;
            }
          if (row < 0) break;
        }
        const int leaving = head[b.position];
        state[leaving] = VarStatus::kAtLower;
        fixNonbasicStatus(leaving);
        head[b.position] = n + row;
        state[n + row] = VarStatus::kBasic;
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
      if (state[j] == VarStatus::kBasic) continue;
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
    for (int j = 0; j < n + m; ++j) d[j] = state[j] == VarStatus::kBasic ? 0.0 : wcost[j] - dotColumn(j, y);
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
    if (nz * kRowWiseDensityDivisor < m) {
      for (int i = 0; i < m; ++i) {
        const double ri = rho[i];
        if (ri == 0.0) continue;
        for (int k = r_start[i]; k < r_start[i + 1]; ++k) {
          const int j = r_index[k];
          if (row_alpha[j] == 0.0) row_nz.push_back(j);
          row_alpha[j] += ri * r_value[k];
          if (row_alpha[j] == 0.0) row_alpha[j] = kCancelledEntry;
        }
        row_alpha[n + i] = -ri;
        row_nz.push_back(n + i);
      }
    } else {
      for (int j = 0; j < n; ++j) {
        if (state[j] == VarStatus::kBasic) continue;  // only nonbasic entries are used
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
      case VarStatus::kBasic:
      case VarStatus::kFixed:
        return 0.0;
      case VarStatus::kAtLower:
        return std::max(0.0, -d[j]);
      case VarStatus::kAtUpper:
        return std::max(0.0, d[j]);
      case VarStatus::kAtZero:
        return std::abs(d[j]);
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

  // Checked at the top of every simplex loop pass: the iteration limit always,
  // the clock and the Termination every kTimeCheckPeriod iterations (a default
  // Termination reads neither clock nor flag). Sets `out` and returns true when
  // the solve must stop.
  bool limitHit(Outcome& out) {
    if (iter >= opt.iteration_limit) {
      out = Outcome::kIterationLimit;
      return true;
    }
    if (iter % kTimeCheckPeriod == 0) {
      // the cancel flag first: an interrupt is reported as such even past the deadline
      const StopReason why = opt.termination.reason();
      if (why == StopReason::kInterrupted) {
        out = Outcome::kInterrupted;
        return true;
      }
      if (why == StopReason::kTimeLimit || elapsed() > opt.time_limit_s) {
        out = Outcome::kTimeLimit;
        return true;
      }
    }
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
        state[j] = d[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
        flipped = true;
      } else {
        wcost[j] -= d[j];
        d[j] = 0.0;
      }
    }
    if (flipped) computePrimal();
  }

  // Refactorises and recomputes x and d, then restores dual feasibility (the
  // dual simplex's recovery and periodic refactorisation). False if the basis
  // cannot be factorised.
  [[nodiscard]] bool refactorForDual() {
    if (!refactor()) return false;
    computePrimal();
    computeDual();
    restoreDualFeasibility();
    return true;
  }
  // The same for the primal simplex (no dual repair).
  [[nodiscard]] bool refactorForPrimal() {
    if (!refactor()) return false;
    computePrimal();
    computeDual();
    return true;
  }

  // cold: the solve started from no usable basis (run(warm = false)).
  void perturbCosts(bool cold) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double cmax = 0.0;
    for (int j = 0; j < n; ++j) cmax = std::max(cmax, std::abs(cost[j]));
    const double base =
        (cold ? kPerturbBaseCold : kPerturbBase) * std::max(1.0, std::min(cmax, kPerturbCostCap));
    for (int j = 0; j < n; ++j) {
      if (lo[j] == up[j]) continue;
      const double xi = (base + kPerturbRelative * std::abs(cost[j])) * (1.0 + u(rng));
      // Only nonbasic costs move, so y = B^-T c_B and the other d_j stay
      // unchanged; the perturbation widens the dual feasible margin.
      const VarStatus s = state[j];
      if (s == VarStatus::kAtLower) {
        wcost[j] += xi;
        d[j] += xi;
      } else if (s == VarStatus::kAtUpper) {
        wcost[j] -= xi;
        d[j] -= xi;
      }
    }
  }

  // Does row `pv` of the tableau (in row_alpha) prove that basic variable pv
  // cannot reach its violated bound over the box of the nonbasic variables?
  // x_pv = -sum_{j nonbasic} alpha_j x_j.
  [[nodiscard]] bool rowProvesInfeasible(int pv, double s) const {
    double reach = 0.0;  // s=+1: max of x_pv; s=-1: -(min of x_pv)
    for (int j = 0; j < n + m; ++j) {
      if (state[j] == VarStatus::kBasic) continue;
      const double a = -s * row_alpha[j];
      if (std::abs(a) < kProofZeroEntry) continue;
      const double b = a > 0 ? up[j] : lo[j];
      if (!finite(b)) return false;
      reach += a * b;
    }
    return s > 0 ? reach < lo[pv] - opt.primal_feasibility_tol : reach < -up[pv] - opt.primal_feasibility_tol;
  }

  // ------------------------------------------------------------------ dual simplex
  //
  // One iteration of dualLoop():
  //   1. pricing (dualPricing): the leaving row r, the basic variable with the
  //      largest infeasibility^2 / weight;
  //   2. BTRAN rho = B^-T e_r and the pivot row alpha_r = rho^T [A -I];
  //   3. ratio test (dualRatioTest): the entering column q by the bound-flipping
  //      (long-step) test with Harris passes, and the boxed columns to flip;
  //   4. FTRAN of a_q, of rho (steepest-edge update) and of the flip column
  //      (ftranEntering), and the check that both pivots agree (checkPivot);
  //   5. update: duals (dualUpdateDuals), bound flips (applyBoundFlips), primal
  //      values (dualUpdatePrimal), pricing weights (dualUpdateWeights), the
  //      basis and its LU (dualChangeBasis, refactorising every refactor_interval).

  // Working storage of one dualLoop() run, reused across its iterations.
  struct DualLoopWork {
    struct Candidate {
      int j;         // nonbasic variable
      double ratio;  // |d_j| / |alpha_rj|: the dual step at which d_j reaches zero
      double absa;   // |alpha_rj|
    };
    std::vector<double> rho, alpha, tau, flipcol;  // B^-T e_r, B^-1 a_q, B^-1 rho, B^-1 (flip column)
    std::vector<Candidate> cand, group;
    std::vector<int> flips;      // boxed nonbasics that move to their other bound this iteration
    std::vector<char> rejected;  // rows left out of the pricing (their ratio test failed on round-off)
    int num_rejected = 0;
    bool rejected_refactor = false;  // the refactorisation for the rejected rows was done
    int retries = 0;                 // refactorisations after a failed ratio test in a row

    explicit DualLoopWork(int m)
        : rho(static_cast<std::size_t>(m)),
          alpha(static_cast<std::size_t>(m)),
          tau(static_cast<std::size_t>(m)),
          flipcol(static_cast<std::size_t>(m)),
          rejected(static_cast<std::size_t>(m), 0) {}
    void clearRejected() {
      std::fill(rejected.begin(), rejected.end(), 0);
      num_rejected = 0;
    }
  };

  // The leaving variable of a dual iteration.
  struct LeavingRow {
    int r;         // basis position
    int pv;        // the variable basic there
    double s;      // +1: x_pv is below its lower bound (moves up to it), -1: above its upper bound
    double bound;  // the bound x_pv moves to and leaves the basis at
    double delta;  // |x_pv - bound|, the primal infeasibility removed
  };

  // Pricing: the basis position of the primal infeasible basic variable with the
  // largest infeasibility^2 / weight (weight 1 under Dantzig pricing), skipping
  // rejected rows; -1 when no basic variable is infeasible beyond the tolerance
  // (in the model's units too while `strict`).
  [[nodiscard]] int dualPricing(const DualLoopWork& w) const {
    const double tol_p = opt.primal_feasibility_tol;
    int r = -1;
    double best = 0.0;
    for (int p = 0; p < m; ++p) {
      const int v = head[p];
      double inf = 0.0;
      if (x[v] < lo[v] - tol_p)
        inf = lo[v] - x[v];
      else if (x[v] > up[v] + tol_p)
        inf = x[v] - up[v];
      else
        continue;
      if (strict && inf * pmul[v] <= tol_p) continue;
      if (w.num_rejected > 0 && w.rejected[p]) continue;
      const double wt = opt.pricing == DualPricing::kDantzig ? 1.0 : dse[p];
      const double score = inf * inf / wt;
      if (score > best) {
        best = score;
        r = p;
      }
    }
    return r;
  }

  [[nodiscard]] LeavingRow leavingRow(int r) const {
    const int pv = head[r];
    const double s = x[pv] < lo[pv] ? 1.0 : -1.0;
    const double bound = s > 0 ? lo[pv] : up[pv];
    return {r, pv, s, bound, std::abs(x[pv] - bound)};
  }

  // BTRAN rho = B^-T e_r and the pivot row into row_alpha / row_nz.
  void computePivotRow(DualLoopWork& w, int r) {
    std::fill(w.rho.begin(), w.rho.end(), 0.0);
    w.rho[r] = 1.0;
    lu.btran(w.rho);
    pivotRow(w.rho);
  }

  // The nonbasic, non-fixed j whose reduced cost moves towards zero as the dual
  // step grows (alpha_rj of the right sign, |alpha_rj| >= pivot_tol), with the
  // step at which d_j reaches zero (dual infeasibilities within Harris count as 0).
  void collectRatioCandidates(DualLoopWork& w, double s) const {
    w.cand.clear();
    for (int j : row_nz) {
      const VarStatus st = state[j];
      if (st == VarStatus::kBasic || st == VarStatus::kFixed) continue;
      const double aj = row_alpha[j];
      if (std::abs(aj) < opt.pivot_tol) continue;
      const double a = s * aj;
      double dj;
      if (st == VarStatus::kAtLower) {
        if (a >= 0.0) continue;
        dj = std::max(d[j], 0.0);
      } else if (st == VarStatus::kAtUpper) {
        if (a <= 0.0) continue;
        dj = std::max(-d[j], 0.0);
      } else {
        dj = std::abs(d[j]);
      }
      w.cand.push_back({j, dj / std::abs(aj), std::abs(aj)});
    }
  }

  // Ratio test: the bound-flipping (long-step) test with Harris passes. Each pass
  // takes the candidates whose ratio is within the Harris bound (tolerance
  // dual_feasibility_tol * harris_tol_factor) of the smallest; if they are all
  // boxed and flipping them keeps the slope of the dual objective positive
  // (slope = delta - sum |alpha_rj| (u_j - l_j) > primal_feasibility_tol), they
  // go to w.flips and the next pass continues past them; otherwise the entering
  // column is the one of the group with the largest |alpha_rj|. -1: no entering
  // column (the dual ray does not end).
  [[nodiscard]] int dualRatioTest(DualLoopWork& w, const LeavingRow& row) const {
    const double tol_d = opt.dual_feasibility_tol * opt.harris_tol_factor;
    collectRatioCandidates(w, row.s);
    w.flips.clear();
    double slope = row.delta;
    while (!w.cand.empty()) {
      double tmax = kInf;
      for (const auto& c : w.cand) tmax = std::min(tmax, c.ratio + tol_d / c.absa);
      w.group.clear();
      bool all_boxed = true;
      double drop = 0.0;
      for (const auto& c : w.cand)
        if (c.ratio <= tmax) {
          w.group.push_back(c);
          if (!boxed(c.j))
            all_boxed = false;
          else
            drop += c.absa * (up[c.j] - lo[c.j]);
        }
      if (all_boxed && slope - drop > opt.primal_feasibility_tol) {
        slope -= drop;
        for (const auto& c : w.group) w.flips.push_back(c.j);
        std::erase_if(w.cand, [&](const DualLoopWork::Candidate& c) { return c.ratio <= tmax; });
        continue;
      }
      int q = -1;
      double amax = -1.0;
      for (const auto& c : w.group)
        if (c.absa > amax) {
          amax = c.absa;
          q = c.j;
        }
      return q;
    }
    return -1;
  }

  // No entering column for `row`. Refactorises (at most kMaxDualRatioRetries times
  // in a row) when the LU has updates; otherwise the row either proves primal
  // infeasibility (farkas is set, Outcome::kInfeasible) or is rejected from the
  // pricing as round-off. nullopt: go on with the next iteration.
  [[nodiscard]] std::optional<Outcome> noEnteringColumn(DualLoopWork& w, const LeavingRow& row) {
    if (lu.numUpdates() > 0 && w.retries < kMaxDualRatioRetries) {
      ++w.retries;
      if (!refactorForDual()) return Outcome::kNumericalError;
      return std::nullopt;
    }
    if (!rowProvesInfeasible(row.pv, row.s)) {
      // round-off, not a proof: leave this row out of the pricing for now
      w.rejected[row.r] = 1;
      ++w.num_rejected;
      return std::nullopt;
    }
    // Dual unbounded: primal infeasible. Farkas multipliers y = -s * rho.
    farkas.assign(static_cast<std::size_t>(m), 0.0);
    for (int i = 0; i < m; ++i) farkas[i] = -row.s * w.rho[i];
    return Outcome::kInfeasible;
  }

  // FTRAN of the entering column a_q, with (in the same sweep) the steepest-edge
  // vector tau = B^-1 rho and the column of the bound flips sum_j (change of x_j) a_j.
  void ftranEntering(DualLoopWork& w, int q) {
    std::fill(w.alpha.begin(), w.alpha.end(), 0.0);
    addColumn(q, 1.0, w.alpha);
    std::vector<double>* many[3];
    int count = 0;
    many[count++] = &w.alpha;
    if (opt.pricing == DualPricing::kSteepestEdge) {
      w.tau = w.rho;
      many[count++] = &w.tau;
    }
    if (!w.flips.empty()) {
      std::fill(w.flipcol.begin(), w.flipcol.end(), 0.0);
      for (int j : w.flips)
        addColumn(j, state[j] == VarStatus::kAtLower ? up[j] - lo[j] : lo[j] - up[j], w.flipcol);
      many[count++] = &w.flipcol;
    }
    lu.ftranMany(many, count);
  }

  // The pivot element from the column (arq = alpha_q[r]) and from the row
  // (aq_row = alpha_r[q]) must agree to kPivotAgreementTol relative and be at
  // least kTinyPivot. On disagreement a factorisation with updates is
  // refactorised and the iteration retried; an eta-free one is trusted unless
  // the pivot is tiny.
  enum class PivotCheck { kAccept, kRetry, kFail };
  [[nodiscard]] PivotCheck checkPivot(double arq, double aq_row) {
    if (!(std::abs(arq - aq_row) > kPivotAgreementTol * (1.0 + std::abs(arq)) || std::abs(arq) < kTinyPivot))
      return PivotCheck::kAccept;
    if (lu.numUpdates() == 0) return std::abs(arq) < kTinyPivot ? PivotCheck::kFail : PivotCheck::kAccept;
    return refactorForDual() ? PivotCheck::kRetry : PivotCheck::kFail;
  }

  // Update: the reduced costs along the pivot row (d_q becomes 0, the leaving
  // variable gets -theta_d). A d_q the Harris pass accepted slightly on the
  // wrong side is first shifted to zero through its working cost.
  void dualUpdateDuals(int q, int pv) {
    if (dualInfeasibility(q) > 0.0) {
      wcost[q] -= d[q];
      d[q] = 0.0;
    }
    const double theta_d = d[q] / row_alpha[q];
    if (theta_d != 0.0)
      for (int j : row_nz)
        if (state[j] != VarStatus::kBasic) d[j] -= theta_d * row_alpha[j];
    d[q] = 0.0;
    d[pv] = -theta_d;
  }

  // Update: the flipped variables move to their other bound, x_B by -B^-1 (flip column).
  void applyBoundFlips(const DualLoopWork& w) {
    if (w.flips.empty()) return;
    for (int j : w.flips) {
      state[j] = state[j] == VarStatus::kAtLower ? VarStatus::kAtUpper : VarStatus::kAtLower;
      x[j] = nonbasicValue(j);
    }
    for (int p = 0; p < m; ++p) x[head[p]] -= w.flipcol[p];
  }

  // Update: the primal step theta_p that takes x_pv to its bound.
  void dualUpdatePrimal(const DualLoopWork& w, const LeavingRow& row, int q, double arq) {
    const double theta_p = (x[row.pv] - row.bound) / arq;
    for (int p = 0; p < m; ++p)
      if (w.alpha[p] != 0.0) x[head[p]] -= theta_p * w.alpha[p];
    x[q] += theta_p;
    x[row.pv] = row.bound;
  }

  // Update: the pricing weights. Dual steepest edge (Forrest-Goldfarb):
  //   w_p += (alpha_p/arq)^2 ||rho||^2 - 2 (alpha_p/arq) tau_p,   w_r = ||rho||^2 / arq^2;
  // Devex: w_p = max(w_p, (alpha_p/arq)^2 w_r), w_r = max(w_r / arq^2, 1).
  // Both are floored (kMinWeight, the Devex reference weight 1).
  void dualUpdateWeights(const DualLoopWork& w, int r, double arq) {
    if (opt.pricing == DualPricing::kSteepestEdge) {
      double wr = 0.0;
      for (double v : w.rho) wr += v * v;
      for (int p = 0; p < m; ++p) {
        if (p == r || w.alpha[p] == 0.0) continue;
        const double ratio = w.alpha[p] / arq;
        dse[p] = std::max(dse[p] + ratio * (ratio * wr - 2.0 * w.tau[p]), kMinWeight);
      }
      dse[r] = std::max(wr / (arq * arq), kMinWeight);
    } else if (opt.pricing == DualPricing::kDevex) {
      const double wr = dse[r];
      for (int p = 0; p < m; ++p) {
        if (p == r || w.alpha[p] == 0.0) continue;
        const double ratio = w.alpha[p] / arq;
        dse[p] = std::max(dse[p], ratio * ratio * wr);
      }
      dse[r] = std::max(wr / (arq * arq), kDevexReferenceWeight);
    }
  }

  // Update: q enters at position r, pv leaves at its bound; the LU takes the
  // column update. False if the periodic refactorisation fails.
  [[nodiscard]] bool dualChangeBasis(const DualLoopWork& w, const LeavingRow& row, int q) {
    head[row.r] = q;
    state[q] = VarStatus::kBasic;
    state[row.pv] = row.s > 0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
    if (lo[row.pv] == up[row.pv]) state[row.pv] = VarStatus::kFixed;
    lu.update(row.r, w.alpha);
    ++iter;
    if (lu.numUpdates() >= opt.refactor_interval) return refactorForDual();
    return true;
  }

  // All primal infeasible rows left are rejected: refactorise once and price
  // them again. nullopt: go on; otherwise how the loop ends.
  [[nodiscard]] std::optional<Outcome> noLeavingRow(DualLoopWork& w) {
    if (w.num_rejected == 0) return Outcome::kOptimal;
    if (w.rejected_refactor) return Outcome::kNumericalError;
    w.rejected_refactor = true;
    w.clearRejected();
    if (!refactorForDual()) return Outcome::kNumericalError;
    return std::nullopt;
  }

  // Runs the dual simplex on the working bounds and costs from a dual feasible
  // basis (up to tolerances). Requires a valid factorisation, x and d.
  Outcome dualLoop() {
    DualLoopWork w(m);
    while (true) {
      Outcome lim;
      if (limitHit(lim)) return lim;
      const int r = dualPricing(w);
      if (r < 0) {
        if (const auto end = noLeavingRow(w)) return *end;
        continue;
      }
      const LeavingRow row = leavingRow(r);
      computePivotRow(w, r);
      const int q = dualRatioTest(w, row);
      if (q < 0) {
        if (const auto end = noEnteringColumn(w, row)) return *end;
        continue;
      }
      w.retries = 0;
      if (w.num_rejected > 0) w.clearRejected();
      ftranEntering(w, q);
      const double arq = w.alpha[r];
      const PivotCheck check = checkPivot(arq, row_alpha[q]);
      if (check == PivotCheck::kFail) return Outcome::kNumericalError;
      if (check == PivotCheck::kRetry) continue;
      dualUpdateDuals(q, row.pv);
      applyBoundFlips(w);
      dualUpdatePrimal(w, row, q, arq);
      dualUpdateWeights(w, r, arq);
      if (!dualChangeBasis(w, row, q)) return Outcome::kNumericalError;
    }
  }

  // ------------------------------------------------------------------ primal simplex
  //
  // One iteration of primalLoop(): pricing (Dantzig on the scaled problem), FTRAN
  // of the entering column, a two-pass Harris ratio test, then either a bound
  // flip of the entering variable or a basis change with the dual update
  // through the pivot row.

  // Pricing (Devex, Forrest-Goldfarb's approximation of primal steepest edge):
  // among the variables with a dual infeasibility above dual_feasibility_tol (in
  // the model's units while `strict`), the one with the largest
  // infeasibility^2 / weight (devex, per variable); -1 if none.
  [[nodiscard]] int primalPricing(const std::vector<double>& devex) const {
    int q = -1;
    double best = 0.0;
    for (int j = 0; j < n + m; ++j) {
      const double inf = dualInfeasibility(j);
      if ((strict ? inf * dmul[j] : inf) <= opt.dual_feasibility_tol) continue;
      const double score = inf * inf / devex[j];
      if (score > best) {
        best = score;
        q = j;
      }
    }
    return q;
  }

  // Harris pass 1: the largest step t such that x_B - dir t alpha stays within its
  // bounds relaxed by primal_feasibility_tol * harris_tol_factor (+inf: unbounded).
  [[nodiscard]] double primalHarrisBound(const std::vector<double>& alpha, double dir) const {
    const double tol_p = opt.primal_feasibility_tol * opt.harris_tol_factor;
    double tmax = kInf;
    for (int p = 0; p < m; ++p) {
      const double ch = -dir * alpha[p];
      if (std::abs(ch) < opt.pivot_tol) continue;
      const int v = head[p];
      if (ch < 0.0 && finite(lo[v]))
        tmax = std::min(tmax, (x[v] - lo[v] + tol_p) / -ch);
      else if (ch > 0.0 && finite(up[v]))
        tmax = std::min(tmax, (up[v] - x[v] + tol_p) / ch);
    }
    return tmax;
  }

  // Harris pass 2: among the basic variables whose exact ratio is <= tmax, the
  // position with the largest |change|; t is its (non-negative) step. -1: none.
  [[nodiscard]] int primalChooseLeaving(const std::vector<double>& alpha, double dir, double tmax,
                                        double& t) const {
    int r = -1;
    double amax = 0.0;
    t = kInf;
    for (int p = 0; p < m; ++p) {
      const double ch = -dir * alpha[p];
      if (std::abs(ch) < opt.pivot_tol) continue;
      const int v = head[p];
      double ratio;
      if (ch < 0.0 && finite(lo[v]))
        ratio = (x[v] - lo[v]) / -ch;
      else if (ch > 0.0 && finite(up[v]))
        ratio = (up[v] - x[v]) / ch;
      else
        continue;
      if (ratio <= tmax && std::abs(ch) > amax) {
        amax = std::abs(ch);
        r = p;
        t = std::max(ratio, 0.0);
      }
    }
    return r;
  }

  // Update: the entering variable q moves by dir * t and enters at position r;
  // the leaving one goes to the bound it reached; the reduced costs follow the
  // pivot row (BTRAN of e_r). False if the periodic refactorisation fails.
  [[nodiscard]] bool primalPivot(const std::vector<double>& alpha, std::vector<double>& rho,
                                 std::vector<double>& devex, int r, int q, double dir, double t) {
    const int pv = head[r];
    const bool to_lower = -dir * alpha[r] < 0.0;
    for (int p = 0; p < m; ++p)
      if (alpha[p] != 0.0) x[head[p]] -= dir * t * alpha[p];
    x[q] += dir * t;
    x[pv] = to_lower ? lo[pv] : up[pv];
    std::fill(rho.begin(), rho.end(), 0.0);
    rho[r] = 1.0;
    lu.btran(rho);
    pivotRow(rho);
    const double theta_d = d[q] / alpha[r];
    for (int j : row_nz)
      if (state[j] != VarStatus::kBasic) d[j] -= theta_d * row_alpha[j];
    d[q] = 0.0;
    d[pv] = -theta_d;
    // Devex: w_j = max(w_j, (alpha_rj / alpha_rq)^2 w_q) along the pivot row,
    // and the leaving variable max(w_q / alpha_rq^2, 1).
    const double wq = devex[q];
    for (int j : row_nz) {
      if (state[j] == VarStatus::kBasic || j == q) continue;
      const double ratio = row_alpha[j] / alpha[r];
      devex[j] = std::max(devex[j], ratio * ratio * wq);
    }
    devex[pv] = std::max(wq / (alpha[r] * alpha[r]), kDevexReferenceWeight);
    head[r] = q;
    state[q] = VarStatus::kBasic;
    state[pv] = to_lower ? VarStatus::kAtLower : VarStatus::kAtUpper;
    if (lo[pv] == up[pv]) state[pv] = VarStatus::kFixed;
    dse[r] = 1.0;
    lu.update(r, alpha);
    ++iter;
    if (lu.numUpdates() >= opt.refactor_interval) return refactorForPrimal();
    return true;
  }

  // Phase 2 from a primal feasible basis (working bounds, working costs).
  Outcome primalLoop() {
    std::vector<double> alpha(static_cast<std::size_t>(m)), rho(static_cast<std::size_t>(m));
    // Devex weights, reference framework: the nonbasic variables at this start
    std::vector<double> devex(static_cast<std::size_t>(n + m), kDevexReferenceWeight);
    int retries = 0;
    while (true) {
      Outcome lim;
      if (limitHit(lim)) return lim;
      const int q = primalPricing(devex);
      if (q < 0) return Outcome::kOptimal;
      const double dir = d[q] < 0.0 ? 1.0 : -1.0;  // x_q increases (+1) or decreases (-1)
      std::fill(alpha.begin(), alpha.end(), 0.0);
      addColumn(q, 1.0, alpha);
      lu.ftran(alpha);
      const double tmax = primalHarrisBound(alpha, dir);
      const double own = up[q] - lo[q];  // inf unless boxed
      if (!finite(tmax) && !finite(own)) {
        if (lu.numUpdates() > 0 && retries < kMaxPrimalRatioRetries) {
          ++retries;
          if (!refactorForPrimal()) return Outcome::kNumericalError;
          continue;
        }
        ray.assign(static_cast<std::size_t>(n + m), 0.0);
        ray[q] = dir;
        for (int p = 0; p < m; ++p) ray[head[p]] = -dir * alpha[p];
        return Outcome::kUnbounded;
      }
      retries = 0;
      double t = kInf;
      const int r = primalChooseLeaving(alpha, dir, tmax, t);
      if (finite(own) && (r < 0 || own <= t)) {
        // bound flip of the entering variable, no basis change
        for (int p = 0; p < m; ++p) x[head[p]] -= dir * own * alpha[p];
        state[q] = state[q] == VarStatus::kAtLower ? VarStatus::kAtUpper : VarStatus::kAtLower;
        x[q] = nonbasicValue(q);
        ++iter;
        continue;
      }
      if (!primalPivot(alpha, rho, devex, r, q, dir, t)) return Outcome::kNumericalError;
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

  // Artificial bounds (the artificial bounding method of the dual simplex
  // literature; Koberstein's 2005 thesis on the dual simplex compares it with
  // the other phase 1 methods): every nonbasic variable whose reduced cost has
  // the wrong sign and that is not boxed gets a bound kArtificialBound from its
  // finite one (+-kArtificialBound when free) on the side d points to, and sits
  // there. The working bounds lo / up hold them; lo0 / up0 keep the true ones.
  // Returns how many were set.
  int setArtificialBounds() {
    int count = 0;
    for (int j = 0; j < n + m; ++j) {
      if (state[j] == VarStatus::kBasic || boxed(j) || dualInfeasibility(j) <= opt.dual_feasibility_tol)
        continue;
      ++count;
      if (finite(lo[j])) {
        up[j] = lo[j] + kArtificialBound;
        state[j] = VarStatus::kAtUpper;
      } else if (finite(up[j])) {
        lo[j] = up[j] - kArtificialBound;
        state[j] = VarStatus::kAtLower;
      } else {
        lo[j] = -kArtificialBound;
        up[j] = kArtificialBound;
        state[j] = d[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
      }
    }
    return count;
  }
  // Is a nonbasic variable at a bound that is not a true one?
  [[nodiscard]] bool atArtificialBound() const {
    for (int j = 0; j < n + m; ++j) {
      if (state[j] == VarStatus::kAtLower && lo[j] != lo0[j]) return true;
      if (state[j] == VarStatus::kAtUpper && up[j] != up0[j]) return true;
    }
    return false;
  }

  // Sets the boxed nonbasic variables to the bound matching the sign of d.
  void flipToDualFeasible() {
    for (int j = 0; j < n + m; ++j)
      if (state[j] == VarStatus::kAtLower || state[j] == VarStatus::kAtUpper) {
        if (boxed(j) && dualInfeasibility(j) > opt.dual_feasibility_tol)
          state[j] = d[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
      }
  }

  // Dual phase 1 on the auxiliary box problem. Returns true if the final basis
  // is dual feasible for the true bounds.
  Outcome dualPhase1(bool& dual_feasible) {
    phase = "dual1";
    for (int j = 0; j < n + m; ++j) {
      const bool fl = finite(lo0[j]), fu = finite(up0[j]);
      if (fl && fu) {
        lo[j] = 0.0;
        up[j] = 0.0;
      } else if (fl) {
        lo[j] = 0.0;
        up[j] = 1.0;
      } else if (fu) {
        lo[j] = -1.0;
        up[j] = 0.0;
      } else {
        lo[j] = -kAuxFreeBound;
        up[j] = kAuxFreeBound;
      }
      if (state[j] != VarStatus::kBasic) state[j] = d[j] >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
    }
    computePrimal();
    Outcome out = dualLoop();
    if (out != Outcome::kOptimal && out != Outcome::kInfeasible) return out;
    useTrueBounds();
    flipToDualFeasible();
    computePrimal();
    dual_feasible = maxDualInfeasibility() <= opt.dual_feasibility_tol;
    if (!dual_feasible && out == Outcome::kOptimal) {
      // The auxiliary problem ended optimal, yet some reduced costs keep a wrong
      // sign (on Netlib's cycle: 15 of them, all below 7e-7, after round-off).
      // Their costs are shifted to make d_j = 0, and phase 2 goes on; the shifts
      // are removed after it, and the primal simplex repairs what they changed.
      // This is valid for any size of shift: if the LP is in fact unbounded,
      // that primal simplex finds the ray.
      restoreDualFeasibility();
      dual_feasible = true;
    }
    phase = "dual2";
    return Outcome::kOptimal;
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
    const bool keep_lu =
        warm && lu_current && lu.valid() && (opt.keep_factor_updates || lu.numUpdates() == 0);
    if (!keep_lu && !refactor()) return Outcome::kNumericalError;
    computePrimal();
    computeDual();
    if (keep_lu && lu.numUpdates() > 0 && !factorAccurate()) {
      if (!refactor()) return Outcome::kNumericalError;
      computePrimal();
      computeDual();
    }
    const double ptol = opt.primal_feasibility_tol;
    // Primal feasible but not dual feasible (cost change, new columns): primal simplex.
    // (Only for warm starts: from the slack basis the dual simplex is the better engine.)
    if (warm && maxPrimalInfeasibility() <= ptol && maxDualInfeasibility() > opt.dual_feasibility_tol) {
      phase = "primal";
      Outcome out = primalLoop();
      if (out != Outcome::kOptimal) return out;
      return Outcome::kOptimal;
    }
    // A start that is not dual feasible first gets artificial bounds (once);
    // if one of them binds at the end, or the bounded problem is infeasible,
    // the true bounds return and the same basis starts again, with dual phase 1.
    bool artificial_tried = false;
    Outcome out = Outcome::kOptimal;
    while (true) {
      flipToDualFeasible();
      computePrimal();
      bool artificial = false;
      if (!artificial_tried && maxDualInfeasibility() > opt.dual_feasibility_tol) {
        artificial_tried = true;
        artificial = setArtificialBounds() > 0;
        computePrimal();
      }
      if (maxDualInfeasibility() > opt.dual_feasibility_tol) {
        bool dual_feasible = false;
        out = dualPhase1(dual_feasible);
        if (out != Outcome::kOptimal) return out;
        if (!dual_feasible) return feasibilityThenPrimal(!warm);
      }
      phase = "dual2";
      if (opt.perturbation) perturbCosts(!warm);
      out = dualLoop();
      if (!artificial) break;
      const bool binding = atArtificialBound();
      useTrueBounds();
      if ((binding && out == Outcome::kOptimal) || out == Outcome::kInfeasible) {
        wcost = cost;
        computePrimal();
        computeDual();
        continue;
      }
      computePrimal();
      break;
    }
    if (out != Outcome::kOptimal) return out;
    // remove perturbation and shifts; finish with the primal simplex
    wcost = cost;
    computeDual();
    if (maxDualInfeasibility() > opt.dual_feasibility_tol) {
      phase = "primal";
      out = primalLoop();
      if (out != Outcome::kOptimal) return out;
      // primal may end slightly dual infeasible after accumulated error: final recompute
    }
    return Outcome::kOptimal;
  }

  // The problem is dual infeasible: find a primal feasible point with zero
  // costs (dual simplex), then run the primal simplex on the true costs.
  Outcome feasibilityThenPrimal(bool cold) {
    phase = "feasibility";
    std::fill(wcost.begin(), wcost.end(), 0.0);
    useTrueBounds();
    computePrimal();
    computeDual();
    if (opt.perturbation) perturbCosts(cold);
    Outcome out = dualLoop();
    if (out != Outcome::kOptimal) return out;
    wcost = cost;
    computeDual();
    phase = "primal";
    return primalLoop();
  }

  // The final accuracy passes after run() ended optimal: x and d from a clean
  // factorisation (an eta-free one, or one with etas that passes the residual
  // check), one step of iterative refinement of x_B, and the optimality test in
  // the model's units as well as on the scaled problem; while it fails, up to
  // kFinalPasses times, the primal (dual infeasible) or dual (primal infeasible)
  // simplex continues on the strict tolerances. Returns the final outcome.
  Outcome finalPasses(Outcome out) {
    if (out != Outcome::kOptimal) return out;
    for (int pass = 0; pass < kFinalPasses; ++pass) {
      wcost = cost;
      // x and d are recomputed from the factorisation, which is refactorised only
      // when it is not current or when one with etas fails the residual check
      const bool keep = lu_current && lu.valid() && (opt.keep_factor_updates || lu.numUpdates() == 0);
      if (!keep && !refactor()) {
        out = Outcome::kNumericalError;
        break;
      }
      computePrimal();
      computeDual();
      if (keep && lu.numUpdates() > 0 && !factorAccurate()) {
        if (!refactor()) {
          out = Outcome::kNumericalError;
          break;
        }
        computePrimal();
        computeDual();
      }
      refinePrimal();
      // judged in the model's units (strict), not only on the scaled problem
      const bool pf = maxPrimalInfeasibilityUnscaled() <= opt.primal_feasibility_tol &&
                      maxPrimalInfeasibility() <= opt.primal_feasibility_tol;
      const bool df = maxDualInfeasibilityUnscaled() <= opt.dual_feasibility_tol &&
                      maxDualInfeasibility() <= opt.dual_feasibility_tol;
      if (pf && df) break;
      strict = true;
      if (pf) {
        phase = "primal";
        out = primalLoop();
      } else {
        phase = "dual2";
        restoreDualFeasibility();
        out = dualLoop();
        wcost = cost;
      }
      strict = false;
      if (out != Outcome::kOptimal) break;
    }
    return out;
  }

  // The LpResult of the current point in the model's units (see the header
  // comment for the certificates), with `final_basis` (DualSimplex::basis()).
  LpResult makeResult(Outcome out, Basis final_basis) {
    LpResult res;
    res.iterations = iter;
    switch (out) {
      case Outcome::kOptimal:
        res.status = LpStatus::kOptimal;
        break;
      case Outcome::kInfeasible:
        res.status = LpStatus::kInfeasible;
        break;
      case Outcome::kUnbounded:
        res.status = LpStatus::kUnbounded;
        break;
      case Outcome::kTimeLimit:
        res.status = LpStatus::kTimeLimit;
        break;
      case Outcome::kIterationLimit:
        res.status = LpStatus::kIterationLimit;
        break;
      case Outcome::kNumericalError:
        res.status = LpStatus::kNumericalError;
        break;
      case Outcome::kInterrupted:
        res.status = LpStatus::kInterrupted;
        break;
    }
    const auto& M = model;
    auto& sol = res.solution;
    sol.x.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) sol.x[j] = x[j] * col_scale[j];
    // snap nonbasic columns exactly onto their bounds
    for (int j = 0; j < n; ++j) {
      if (state[j] == VarStatus::kAtLower || state[j] == VarStatus::kFixed)
        sol.x[j] = M.col_lower[j];
      else if (state[j] == VarStatus::kAtUpper)
        sol.x[j] = M.col_upper[j];
      else if (state[j] == VarStatus::kAtZero)
        sol.x[j] = 0.0;
    }
    sol.row_activity = M.rowActivity(sol.x);
    if (lu.valid()) {
      std::vector<double> y(static_cast<std::size_t>(m), 0.0);
      for (int p = 0; p < m; ++p) y[p] = cost[head[p]];
      lu.btran(y);
      sol.row_dual.resize(static_cast<std::size_t>(m));
      for (int i = 0; i < m; ++i) sol.row_dual[i] = sense * y[i] * row_scale[i];
    } else {
      sol.row_dual.assign(static_cast<std::size_t>(m), 0.0);
    }
    sol.col_dual.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
      double dj = M.cost[j];
      for (int k = M.a.start[j]; k < M.a.start[j + 1]; ++k) dj -= M.a.value[k] * sol.row_dual[M.a.index[k]];
      sol.col_dual[j] = dj;
    }
    sol.basis = std::move(final_basis);
    res.objective = M.objectiveValue(sol.x);
    // unscaled infeasibilities
    double pinf = 0.0, dinf = 0.0;
    for (int j = 0; j < n; ++j) pinf = std::max({pinf, M.col_lower[j] - sol.x[j], sol.x[j] - M.col_upper[j]});
    for (int i = 0; i < m; ++i)
      pinf = std::max({pinf, M.row_lower[i] - sol.row_activity[i], sol.row_activity[i] - M.row_upper[i]});
    auto dualInf = [&](VarStatus st, double dv) {
      dv *= sense;
      switch (st) {
        case VarStatus::kBasic:
        case VarStatus::kAtZero:
          return std::abs(dv);
        case VarStatus::kAtLower:
          return std::max(0.0, -dv);
        case VarStatus::kAtUpper:
          return std::max(0.0, dv);
        case VarStatus::kFixed:
          return 0.0;
      }
      return 0.0;
    };
    for (int j = 0; j < n; ++j) dinf = std::max(dinf, dualInf(state[j], sol.col_dual[j]));
    for (int i = 0; i < m; ++i) dinf = std::max(dinf, dualInf(state[n + i], sol.row_dual[i]));
    res.max_primal_infeasibility = pinf;
    res.max_dual_infeasibility = dinf;
    if (out == Outcome::kInfeasible) {
      res.farkas_y.resize(static_cast<std::size_t>(m));
      for (int i = 0; i < m; ++i) res.farkas_y[i] = farkas[i] * row_scale[i];
    }
    if (out == Outcome::kUnbounded) {
      res.primal_ray.resize(static_cast<std::size_t>(n));
      for (int j = 0; j < n; ++j) res.primal_ray[j] = ray[j] * col_scale[j];
    }
    res.time_s = elapsed();
    return res;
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
  if (!(s.opt.primal_feasibility_tol > 0.0) || !(s.opt.dual_feasibility_tol > 0.0) ||
      !(s.opt.pivot_tol > 0.0))
    throw ModelError("DualSimplex::Options: tolerances must be positive");
  if (s.opt.refactor_interval < 1)
    throw ModelError(
        fmt::format("DualSimplex::Options: refactor_interval = {} must be >= 1", s.opt.refactor_interval));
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
  const Outcome out = s.finalPasses(s.run(warm));
  return s.makeResult(out, basis());
}

// ---------------------------------------------------------------- modification

int DualSimplex::addRow(double lower, double upper, std::span<const int> cols,
                        std::span<const double> values) {
  auto& s = *impl_;
  if (!s.loaded) throw ModelError("DualSimplex::addRow: no model loaded");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
    throw ModelError(fmt::format("DualSimplex::addRow: invalid bounds [{}, {}]", lower, upper));
  const int i = s.model.addRow(lower, upper, cols, values);
  if (s.scale_valid) s.row_scale.push_back(s.newRowScale(cols, values));
  if (s.have_basis) {
    s.state.push_back(VarStatus::kBasic);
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
    throw ModelError(
        fmt::format("DualSimplex::addColumn: invalid bounds [{}, {}] or cost {}", lower, upper, cost));
  const int nold = s.model.numCols();
  const int j = s.model.addColumn(cost, lower, upper, rows, values);
  if (s.scale_valid) s.col_scale.push_back(s.newColScale(rows, values));
  if (s.have_basis) {
    s.state.insert(s.state.begin() + nold, VarStatus::kAtLower);
    for (int& v : s.head)
      if (v >= nold) ++v;
  }
  s.dirty = true;
  return j;
}

namespace {

// The basis after deleting the rows marked in `del` from M (the old matrix):
// the deleted rows' logicals leave the basis; for each of them that was
// nonbasic one basic structural leaves too (preferring those with large entries
// in the deleted rows), so that the basis keeps one variable per remaining row.
// newidx maps old row indices to new ones, mm is the new number of rows.
void dropDeletedRowsFromBasis(const LpModel& M, const std::vector<char>& del, const std::vector<int>& newidx,
                              int mm, std::vector<VarStatus>& state, std::vector<int>& head,
                              std::vector<double>& dse) {
  const int m = M.numRows(), n = M.numCols();
  int surplus = 0;
  for (int i = 0; i < m; ++i)
    if (del[i] && state[n + i] != VarStatus::kBasic) ++surplus;
  std::vector<int> newhead;
  std::vector<double> newdse;
  for (int p = 0; p < m; ++p) {
    const int v = head[p];
    if (v >= n && del[v - n]) continue;
    newhead.push_back(v);
    newdse.push_back(p < static_cast<int>(dse.size()) ? dse[p] : 1.0);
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
      if (w > bestv) {
        bestv = w;
        best = static_cast<int>(p);
      }
    }
    if (best < 0) best = static_cast<int>(newhead.size()) - 1;
    const int v = newhead[best];
    state[v] = VarStatus::kAtLower;  // fixed up to the true bounds at the next solve
    newhead.erase(newhead.begin() + best);
    newdse.erase(newdse.begin() + best);
  }
  std::vector<VarStatus> newstate(state.begin(), state.begin() + n);
  for (int i = 0; i < m; ++i)
    if (!del[i]) newstate.push_back(state[n + i]);
  for (int& v : newhead)
    if (v >= n) v = n + newidx[v - n];
  state = std::move(newstate);
  head = std::move(newhead);
  dse = std::move(newdse);
  // more positions than rows cannot happen; fewer is repaired by setBasis-like fill below
  while (static_cast<int>(head.size()) < mm) {
    for (int i = 0; i < mm; ++i)
      if (state[n + i] != VarStatus::kBasic) {
        state[n + i] = VarStatus::kBasic;
        head.push_back(n + i);
        dse.push_back(1.0);
        break;
      }
  }
}

}  // namespace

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
  if (s.have_basis && static_cast<int>(s.state.size()) == n + m)
    dropDeletedRowsFromBasis(M, del, newidx, mm, s.state, s.head, s.dse);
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
    throw ModelError(
        fmt::format("DualSimplex::setColBounds: invalid bounds [{}, {}] for column {}", lower, upper, col));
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
    throw ModelError(
        fmt::format("DualSimplex::setRowBounds: invalid bounds [{}, {}] for row {}", lower, upper, row));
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
  if (!std::isfinite(c))
    throw ModelError(fmt::format("DualSimplex::setCost: cost {} of column {} is not finite", c, col));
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
    throw ModelError(
        fmt::format("DualSimplex::setBasis: basis has {} column and {} row statuses, model has {} and {}",
                    b.col_status.size(), b.row_status.size(), n, m));
  s.state.assign(b.col_status.begin(), b.col_status.end());
  s.state.insert(s.state.end(), b.row_status.begin(), b.row_status.end());
  s.head.clear();
  for (int v = 0; v < n + m; ++v)
    if (s.state[v] == VarStatus::kBasic) {
      if (static_cast<int>(s.head.size()) < m)
        s.head.push_back(v);
      else
        s.state[v] = VarStatus::kAtLower;
    }
  for (int i = 0; i < m && static_cast<int>(s.head.size()) < m; ++i)
    if (s.state[n + i] != VarStatus::kBasic) {
      s.state[n + i] = VarStatus::kBasic;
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
    if (s.state[v] == VarStatus::kBasic) continue;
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
