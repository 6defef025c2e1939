// Light LP presolve and postsolve: see duet/milp/presolve.h.
//
// Notation in this file: everything is in minimisation form (cost_ = sign *
// model cost, y = sign * model dual). A "stage" t is the model after t
// reductions; each Step records what its postsolve needs, including snapshots
// of the columns whose reduced costs it must evaluate in its own stage.
#include "duet/milp/presolve.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "duet/milp/errors.h"

namespace duet::milp {
namespace {

using Entries = std::vector<std::pair<int, double>>;

enum class StepKind : std::uint8_t {
  kEmptyRow,
  kDropRow,  // free or redundant row
  kEmptyCol,
  kFixedCol,
  kSingletonRow,
  kForcingRow,
  kSlackCol,
  kDoubleton,
  kDualFixedCol,   // postsolved like kEmptyCol
  kFreeSingleton,  // implied free column singleton of an equation
};

struct Step {
  StepKind kind;
  int row = -1;
  int col = -1;
  int col2 = -1;     // doubleton: eliminated column k
  double a = 0.0;    // coefficient of col in row
  double b = 0.0;    // doubleton: coefficient of col2
  double rhs = 0.0;  // doubleton, free singleton: equation right-hand side
  double value = 0.0;
  double cost = 0.0;            // stage cost of col
  double cost2 = 0.0;           // stage cost of col2
  double bl = 0.0, bu = 0.0;    // bounds of col before the step
  double al = 0.0, au = 0.0;    // bounds of col after the step
  double lk = 0.0, uk = 0.0;    // doubleton: bounds of col2
  double rlo = 0.0, rup = 0.0;  // row bounds before the step
  int side = 0;                 // forcing row: +1 activity at lower bound, -1 at upper
  Entries snap{};               // entries of col (stage), or of row for slack_col and free singleton
  Entries snap2{};              // doubleton: entries of col2
  std::vector<int> cols{};      // forcing row: its columns
  std::vector<double> coefs{}, values{}, costs{}, lows{}, ups{};
  std::vector<Entries> snaps{};
};

bool isFinite(double v) { return std::isfinite(v); }

}  // namespace

struct Presolve::Impl {
  PresolveOptions opt;
  LpModel original;
  LpModel reduced;
  PresolveStats stats;
  double sign = 1.0;

  // Working model (lazy deletion: an entry is live if its row and column are
  // alive and its value is nonzero).
  int m = 0, n = 0;
  std::vector<Entries> rows, cols;
  std::vector<double> rlo, rup, clo, cup, cost;
  double offset = 0.0;
  std::vector<char> row_alive, col_alive;
  std::vector<int> row_len, col_len;
  std::vector<Step> steps;
  std::vector<int> row_map, col_map;  // reduced -> original

  double tol(double bound) const { return opt.feasibility_tol * (1.0 + std::fabs(bound)); }

  Entries liveCol(int j, int except_row = -1) const {
    Entries e;
    for (auto [i, v] : cols[j])
      if (v != 0.0 && row_alive[i] && i != except_row) e.emplace_back(i, v);
    return e;
  }
  Entries liveRow(int i, int except_col = -1) const {
    Entries e;
    for (auto [j, v] : rows[i])
      if (v != 0.0 && col_alive[j] && j != except_col) e.emplace_back(j, v);
    return e;
  }

  void killRow(int i) {
    row_alive[i] = 0;
    for (auto [j, v] : rows[i])
      if (v != 0.0 && col_alive[j]) --col_len[j];
    ++stats.rows_removed;
  }
  // Removes column j at value x: row bounds and offset absorb it.
  void killColAt(int j, double x) {
    col_alive[j] = 0;
    for (auto [i, v] : cols[j]) {
      if (v == 0.0 || !row_alive[i]) continue;
      --row_len[i];
      if (x != 0.0) {
        if (isFinite(rlo[i])) rlo[i] -= v * x;
        if (isFinite(rup[i])) rup[i] -= v * x;
      }
    }
    offset += cost[j] * x;
    ++stats.cols_removed;
  }
  // Removes column j without shifting anything (slack and doubleton columns).
  void killColPlain(int j) {
    col_alive[j] = 0;
    for (auto [i, v] : cols[j])
      if (v != 0.0 && row_alive[i]) --row_len[i];
    ++stats.cols_removed;
  }

  // Records a step that removes column j at x (empty or dual fixed column:
  // postsolved by putting x_j back at x, at the bound it is on).
  void fixColumn(StepKind kind, int j, double x) {
    Step s{.kind = kind, .col = j, .value = x, .cost = cost[j]};
    s.bl = clo[j];
    s.bu = cup[j];
    steps.push_back(std::move(s));
    killColAt(j, x);
  }

  // Adds delta to the entry (i, j), creating it if needed.
  void addToEntry(int i, int j, double delta) {
    for (auto& [jj, v] : rows[i]) {
      if (jj != j) continue;
      const double old = v;
      double nv = old + delta;
      if (std::fabs(nv) <= opt.zero_tol * std::max(std::fabs(old), std::fabs(delta))) nv = 0.0;
      v = nv;
      for (auto& [ii, w] : cols[j])
        if (ii == i) w = nv;
      if (old != 0.0 && nv == 0.0) --row_len[i], --col_len[j];
      if (old == 0.0 && nv != 0.0) ++row_len[i], ++col_len[j];
      return;
    }
    rows[i].emplace_back(j, delta);
    cols[j].emplace_back(i, delta);
    ++row_len[i];
    ++col_len[j];
  }

  PresolveStatus run(const LpModel& model);
  bool rowPass(int i, PresolveStatus& status);
  bool colPass(int j, PresolveStatus& status);
  bool doubleton(int i, PresolveStatus& status);
  bool dualFix(int j, PresolveStatus& status);
  bool freeSingleton(int j);
  void buildReduced();
  LpSolution postsolve(const LpSolution& s) const;
};

PresolveStatus Presolve::Impl::run(const LpModel& model) {
  model.validate();
  original = model;
  stats = {};
  steps.clear();
  sign = model.sense == ObjSense::kMaximize ? -1.0 : 1.0;
  m = model.numRows();
  n = model.numCols();
  rows.assign(static_cast<std::size_t>(m), {});
  cols.assign(static_cast<std::size_t>(n), {});
  for (int j = 0; j < n; ++j)
    for (int k = model.a.start[j]; k < model.a.start[j + 1]; ++k) {
      if (model.a.value[k] == 0.0) continue;
      cols[j].emplace_back(model.a.index[k], model.a.value[k]);
      rows[model.a.index[k]].emplace_back(j, model.a.value[k]);
    }
  rlo = model.row_lower;
  rup = model.row_upper;
  clo = model.col_lower;
  cup = model.col_upper;
  cost.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) cost[j] = sign * model.cost[j];
  offset = sign * model.offset;
  row_alive.assign(static_cast<std::size_t>(m), 1);
  col_alive.assign(static_cast<std::size_t>(n), 1);
  row_len.resize(static_cast<std::size_t>(m));
  col_len.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < m; ++i) row_len[i] = static_cast<int>(rows[i].size());
  for (int j = 0; j < n; ++j) col_len[j] = static_cast<int>(cols[j].size());
  stats.nonzeros_before = model.a.nonzeros();

  PresolveStatus status = PresolveStatus::kReduced;
  for (int pass = 0; pass < opt.max_passes; ++pass) {
    bool changed = false;
    ++stats.passes;
    for (int i = 0; i < m; ++i) {
      if (!row_alive[i]) continue;
      changed |= rowPass(i, status);
      if (status != PresolveStatus::kReduced) return status;
    }
    for (int j = 0; j < n; ++j) {
      if (!col_alive[j]) continue;
      changed |= colPass(j, status);
      if (status != PresolveStatus::kReduced) return status;
    }
    if (opt.doubleton_equations) {
      for (int i = 0; i < m; ++i) {
        if (!row_alive[i] || row_len[i] != 2 || rlo[i] != rup[i]) continue;
        changed |= doubleton(i, status);
        if (status != PresolveStatus::kReduced) return status;
      }
    }
    if (!changed) break;
  }
  buildReduced();
  return status;
}

bool Presolve::Impl::rowPass(int i, PresolveStatus& status) {
  if (row_len[i] == 0) {
    if (rlo[i] > tol(rlo[i]) || rup[i] < -tol(rup[i])) {
      status = PresolveStatus::kInfeasible;
      return false;
    }
    steps.push_back(Step{.kind = StepKind::kEmptyRow, .row = i});
    killRow(i);
    ++stats.empty_rows;
    return true;
  }
  if (rlo[i] == -kInf && rup[i] == kInf) {
    steps.push_back(Step{.kind = StepKind::kDropRow, .row = i});
    killRow(i);
    ++stats.free_rows;
    return true;
  }
  if (row_len[i] == 1 && opt.singleton_rows) {
    const Entries e = liveRow(i);
    const auto [j, a] = e.front();
    double ilo = (a > 0 ? rlo[i] : rup[i]) / a;
    double iup = (a > 0 ? rup[i] : rlo[i]) / a;
    if (std::isnan(ilo)) ilo = -kInf;
    if (std::isnan(iup)) iup = kInf;
    double nl = std::max(clo[j], ilo);
    double nu = std::min(cup[j], iup);
    if (nl > nu + tol(nu)) {
      status = PresolveStatus::kInfeasible;
      return false;
    }
    if (nl > nu) {
      // Within tolerance: keep the original bound where there is one.
      if (nl == clo[j])
        nu = nl;
      else
        nl = nu;
    }
    Step s{.kind = StepKind::kSingletonRow, .row = i, .col = j, .a = a, .cost = cost[j]};
    s.bl = clo[j];
    s.bu = cup[j];
    s.al = nl;
    s.au = nu;
    s.rlo = rlo[i];
    s.rup = rup[i];
    killRow(i);
    s.snap = liveCol(j);
    steps.push_back(std::move(s));
    clo[j] = nl;
    cup[j] = nu;
    ++stats.singleton_rows;
    return true;
  }
  if (!opt.forcing_rows) return false;
  // Activity bounds.
  double minact = 0.0, maxact = 0.0;
  int mininf = 0, maxinf = 0;
  const Entries e = liveRow(i);
  for (auto [j, a] : e) {
    const double lo = a > 0 ? clo[j] : cup[j];
    const double up = a > 0 ? cup[j] : clo[j];
    if (isFinite(lo))
      minact += a * lo;
    else
      ++mininf;
    if (isFinite(up))
      maxact += a * up;
    else
      ++maxinf;
  }
  const double minA = mininf ? -kInf : minact;
  const double maxA = maxinf ? kInf : maxact;
  if (minA >= rlo[i] - tol(rlo[i]) && maxA <= rup[i] + tol(rup[i])) {
    steps.push_back(Step{.kind = StepKind::kDropRow, .row = i});
    killRow(i);
    ++stats.redundant_rows;
    return true;
  }
  if (maxA < rlo[i] - tol(rlo[i]) || minA > rup[i] + tol(rup[i])) {
    status = PresolveStatus::kInfeasible;
    return false;
  }
  int side = 0;
  if (isFinite(maxA) && maxA <= rlo[i] + tol(rlo[i]))
    side = +1;
  else if (isFinite(minA) && minA >= rup[i] - tol(rup[i]))
    side = -1;
  if (side == 0) return false;
  Step s{.kind = StepKind::kForcingRow, .row = i};
  s.rlo = rlo[i];
  s.rup = rup[i];
  s.side = side;
  killRow(i);
  for (auto [j, a] : e) {
    // side +1: the activity is at its maximum; -1: at its minimum.
    const bool upper = (side > 0) == (a > 0);
    const double x = upper ? cup[j] : clo[j];
    s.cols.push_back(j);
    s.coefs.push_back(a);
    s.values.push_back(x);
    s.costs.push_back(cost[j]);
    s.lows.push_back(clo[j]);
    s.ups.push_back(cup[j]);
    s.snaps.push_back(liveCol(j));
  }
  steps.push_back(std::move(s));
  const Step& st = steps.back();
  for (std::size_t k = 0; k < st.cols.size(); ++k) killColAt(st.cols[k], st.values[k]);
  ++stats.forcing_rows;
  return true;
}

bool Presolve::Impl::colPass(int j, PresolveStatus& status) {
  if (col_len[j] == 0) {
    double x;
    const double c = cost[j];
    if (c > 0) {
      if (!isFinite(clo[j])) {
        status = PresolveStatus::kUnboundedOrInfeasible;
        return false;
      }
      x = clo[j];
    } else if (c < 0) {
      if (!isFinite(cup[j])) {
        status = PresolveStatus::kUnboundedOrInfeasible;
        return false;
      }
      x = cup[j];
    } else {
      x = isFinite(clo[j]) ? clo[j] : isFinite(cup[j]) ? cup[j] : 0.0;
    }
    fixColumn(StepKind::kEmptyCol, j, x);
    ++stats.empty_cols;
    return true;
  }
  if (clo[j] == cup[j]) {
    Step s{.kind = StepKind::kFixedCol, .col = j, .value = clo[j], .cost = cost[j]};
    s.bl = s.bu = clo[j];
    steps.push_back(std::move(s));
    killColAt(j, clo[j]);
    ++stats.fixed_cols;
    return true;
  }
  if (col_len[j] == 1 && cost[j] == 0.0 && opt.slack_columns) {
    const Entries e = liveCol(j);
    const auto [i, a] = e.front();
    const double t1 = a * clo[j], t2 = a * cup[j];
    const double amin = std::min(t1, t2), amax = std::max(t1, t2);
    Step s{.kind = StepKind::kSlackCol, .row = i, .col = j, .a = a};
    s.bl = clo[j];
    s.bu = cup[j];
    s.rlo = rlo[i];
    s.rup = rup[i];
    s.snap = liveRow(i, j);
    steps.push_back(std::move(s));
    killColPlain(j);
    rlo[i] = isFinite(rlo[i]) && isFinite(amax) ? rlo[i] - amax : -kInf;
    rup[i] = isFinite(rup[i]) && isFinite(amin) ? rup[i] - amin : kInf;
    ++stats.slack_cols;
    return true;
  }
  if (opt.dual_fixing && dualFix(j, status)) return true;
  if (status != PresolveStatus::kReduced) return false;
  if (col_len[j] == 1 && opt.free_column_singletons) return freeSingleton(j);
  return false;
}

// Dual fixing: if raising x_j never helps any row (every row where a_ij > 0
// has no lower bound, every row where a_ij < 0 no upper bound) and c_j >= 0,
// some optimum has x_j at its lower bound; the mirror case fixes it at its
// upper bound. Its reduced cost then has the right sign whatever the duals of
// those rows: y_i <= 0 on a row with only an upper bound, >= 0 with only a
// lower one, so d_j = c_j - sum a_ij y_i >= c_j. A preferred bound that is
// infinite stops presolve, as for an empty column.
bool Presolve::Impl::dualFix(int j, PresolveStatus& status) {
  bool up_helps = false, down_helps = false;  // raising / lowering x_j can help a row
  for (auto [i, a] : cols[j]) {
    if (a == 0.0 || !row_alive[i]) continue;
    const bool has_lo = isFinite(rlo[i]), has_up = isFinite(rup[i]);
    if ((a > 0 && has_lo) || (a < 0 && has_up)) up_helps = true;
    if ((a > 0 && has_up) || (a < 0 && has_lo)) down_helps = true;
    if (up_helps && down_helps) return false;
  }
  const double c = cost[j];
  double x;
  if (!up_helps && c >= 0.0 && !(c == 0.0 && !isFinite(clo[j]))) {
    if (!isFinite(clo[j])) {
      status = PresolveStatus::kUnboundedOrInfeasible;
      return false;
    }
    x = clo[j];
  } else if (!down_helps && c <= 0.0 && !(c == 0.0 && !isFinite(cup[j]))) {
    if (!isFinite(cup[j])) {
      status = PresolveStatus::kUnboundedOrInfeasible;
      return false;
    }
    x = cup[j];
  } else {
    return false;
  }
  fixColumn(StepKind::kDualFixedCol, j, x);
  ++stats.dual_fixed_cols;
  return true;
}

// Implied free column singleton: x_j appears only in the equation
// a x_j + sum_k a_k x_k = b, and the bounds of the other x_k imply
// l_j <= (b - sum_k a_k x_k) / a <= u_j. Then the bounds of x_j never bind, and
// x_j = (b - sum_k a_k x_k) / a is substituted: the row and x_j go, the cost
// of every x_k of the row becomes c_k - c_j a_k / a, the offset gains
// c_j b / a. Postsolve: x_j from the equation, basic; y_i = c_j / a makes
// d_j = 0, and the reduced costs of the other columns are those of the
// reduced model.
bool Presolve::Impl::freeSingleton(int j) {
  const Entries ce = liveCol(j);
  const auto [i, a] = ce.front();
  if (rlo[i] != rup[i] || !isFinite(rlo[i])) return false;
  const double b = rlo[i];
  const Entries others = liveRow(i, j);
  double minO = 0.0, maxO = 0.0;  // activity bounds of sum_k a_k x_k
  for (auto [k, v] : others) {
    const double lo = v > 0 ? clo[k] : cup[k];
    const double up = v > 0 ? cup[k] : clo[k];
    minO += isFinite(lo) ? v * lo : -kInf;
    maxO += isFinite(up) ? v * up : kInf;
  }
  // The range of x_j = (b - O) / a over the box of the others.
  double ilo = a > 0 ? (b - maxO) / a : (b - minO) / a;
  double iup = a > 0 ? (b - minO) / a : (b - maxO) / a;
  if (std::isnan(ilo)) ilo = -kInf;
  if (std::isnan(iup)) iup = kInf;
  if (isFinite(clo[j]) && !(ilo >= clo[j] + tol(clo[j]))) return false;
  if (isFinite(cup[j]) && !(iup <= cup[j] - tol(cup[j]))) return false;
  Step s{.kind = StepKind::kFreeSingleton, .row = i, .col = j, .a = a, .rhs = b, .cost = cost[j]};
  s.bl = clo[j];
  s.bu = cup[j];
  s.snap = others;
  const double c = cost[j];
  if (c != 0.0) {
    for (auto [k, v] : others) cost[k] -= c * v / a;
    offset += c * b / a;
  }
  killRow(i);
  killColPlain(j);
  steps.push_back(std::move(s));
  ++stats.free_col_singletons;
  return true;
}

bool Presolve::Impl::doubleton(int i, PresolveStatus& status) {
  const Entries e = liveRow(i);
  if (e.size() != 2) return false;
  auto [j, a] = e[0];
  auto [k, b] = e[1];
  if (std::fabs(a) > std::fabs(b)) {
    std::swap(j, k);
    std::swap(a, b);
  }
  if (std::fabs(a) < opt.min_doubleton_ratio * std::fabs(b)) return false;
  const double r = rlo[i];
  // x_j = (r - b x_k) / a over x_k in [clo_k, cup_k].
  // (a and b by value: clang before 16 cannot capture structured bindings.)
  auto through = [&, a = a, b = b](double xk) {
    if (!isFinite(xk)) {
      const double s = -(b / a) * (xk > 0 ? 1.0 : -1.0);
      return s > 0 ? kInf : -kInf;
    }
    return (r - b * xk) / a;
  };
  const double t1 = through(clo[k]), t2 = through(cup[k]);
  const double ilo = std::min(t1, t2), iup = std::max(t1, t2);
  double nl = std::max(clo[j], ilo), nu = std::min(cup[j], iup);
  if (nl > nu + tol(nu)) {
    status = PresolveStatus::kInfeasible;
    return false;
  }
  if (nl > nu) {
    if (nl == clo[j])
      nu = nl;
    else
      nl = nu;
  }
  Step s{.kind = StepKind::kDoubleton, .row = i, .col = j, .col2 = k, .a = a, .b = b, .rhs = r};
  s.cost = cost[j];
  s.cost2 = cost[k];
  s.bl = clo[j];
  s.bu = cup[j];
  s.al = nl;
  s.au = nu;
  s.lk = clo[k];
  s.uk = cup[k];
  s.snap = liveCol(j, i);
  s.snap2 = liveCol(k, i);
  killRow(i);
  // Substitute x_k = r/b - (a/b) x_j.
  const double q = a / b, p = r / b;
  offset += cost[k] * p;
  cost[j] -= cost[k] * q;
  killColPlain(k);
  for (auto [row, ev] : s.snap2) {
    if (isFinite(rlo[row])) rlo[row] -= ev * p;
    if (isFinite(rup[row])) rup[row] -= ev * p;
    addToEntry(row, j, -ev * q);
  }
  clo[j] = nl;
  cup[j] = nu;
  steps.push_back(std::move(s));
  ++stats.doubletons;
  return true;
}

void Presolve::Impl::buildReduced() {
  reduced = LpModel{};
  reduced.name = original.name;
  reduced.sense = original.sense;
  reduced.objective_name = original.objective_name;
  reduced.offset = sign * offset;
  row_map.clear();
  col_map.clear();
  std::vector<int> new_row(static_cast<std::size_t>(m), -1);
  for (int i = 0; i < m; ++i) {
    if (!row_alive[i]) continue;
    new_row[i] = static_cast<int>(row_map.size());
    row_map.push_back(i);
    reduced.row_lower.push_back(rlo[i]);
    reduced.row_upper.push_back(rup[i]);
    if (!original.row_names.empty()) reduced.row_names.push_back(original.row_names[i]);
  }
  reduced.a.rows = reduced.numRows();
  for (int j = 0; j < n; ++j) {
    if (!col_alive[j]) continue;
    col_map.push_back(j);
    reduced.cost.push_back(sign * cost[j]);
    reduced.col_lower.push_back(clo[j]);
    reduced.col_upper.push_back(cup[j]);
    reduced.is_integer.push_back(original.is_integer[j]);
    if (!original.col_names.empty()) reduced.col_names.push_back(original.col_names[j]);
    for (auto [i, v] : cols[j]) {
      if (v == 0.0 || !row_alive[i]) continue;
      reduced.a.index.push_back(new_row[i]);
      reduced.a.value.push_back(v);
    }
    reduced.a.start.push_back(static_cast<int>(reduced.a.index.size()));
  }
  reduced.a.cols = reduced.numCols();
  stats.nonzeros_after = reduced.a.nonzeros();
}

LpSolution Presolve::Impl::postsolve(const LpSolution& s) const {
  const int rm = reduced.numRows(), rn = reduced.numCols();
  if (static_cast<int>(s.x.size()) != rn || static_cast<int>(s.row_dual.size()) != rm)
    throw ModelError(
        fmt::format("postsolve: solution has {} values and {} duals, the reduced model {} columns "
                    "and {} rows",
                    s.x.size(), s.row_dual.size(), rn, rm));
  const bool with_basis = !s.basis.empty() || rn + rm == 0;
  if (with_basis && (static_cast<int>(s.basis.col_status.size()) != rn ||
                     static_cast<int>(s.basis.row_status.size()) != rm))
    throw ModelError("postsolve: basis sizes do not match the reduced model");
  std::vector<double> x(static_cast<std::size_t>(n), 0.0), y(static_cast<std::size_t>(m), 0.0);
  std::vector<VarStatus> cs(static_cast<std::size_t>(n), VarStatus::kAtLower),
      rs(static_cast<std::size_t>(m), VarStatus::kBasic);
  for (int j = 0; j < rn; ++j) {
    x[col_map[j]] = s.x[j];
    if (with_basis) cs[col_map[j]] = s.basis.col_status[j];
  }
  for (int i = 0; i < rm; ++i) {
    y[row_map[i]] = sign * s.row_dual[i];
    if (with_basis) rs[row_map[i]] = s.basis.row_status[i];
  }
  auto dual = [&](double c, const Entries& col) {
    double d = c;
    for (auto [i, v] : col) d -= v * y[i];
    return d;
  };
  auto rowStatus = [&](double lo, double up, bool at_lower) {
    if (lo == up) return VarStatus::kFixed;
    return at_lower ? VarStatus::kAtLower : VarStatus::kAtUpper;
  };
  // Side of a nonbasic column: -1 lower, +1 upper, 0 none (basic or free at zero).
  auto sideOf = [&](VarStatus st, double d) {
    switch (st) {
      case VarStatus::kAtLower:
        return -1;
      case VarStatus::kAtUpper:
        return +1;
      case VarStatus::kFixed:
        return d >= 0 ? -1 : +1;
      default:
        return 0;
    }
  };

  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    const Step& st = *it;
    switch (st.kind) {
      case StepKind::kEmptyRow:
      case StepKind::kDropRow:
        y[st.row] = 0.0;
        rs[st.row] = VarStatus::kBasic;
        break;
      case StepKind::kEmptyCol:
      case StepKind::kDualFixedCol: {
        x[st.col] = st.value;
        if (st.bl == st.bu)
          cs[st.col] = VarStatus::kFixed;
        else if (st.value == st.bl)
          cs[st.col] = VarStatus::kAtLower;
        else if (st.value == st.bu)
          cs[st.col] = VarStatus::kAtUpper;
        else
          cs[st.col] = VarStatus::kAtZero;
        break;
      }
      case StepKind::kFixedCol:
        x[st.col] = st.value;
        cs[st.col] = VarStatus::kFixed;
        break;
      case StepKind::kSingletonRow: {
        const int j = st.col, i = st.row;
        y[i] = 0.0;
        rs[i] = VarStatus::kBasic;
        const double d = dual(st.cost, st.snap);
        const int side = cs[j] == VarStatus::kBasic ? 0 : sideOf(cs[j], d);
        const bool from_row = (side < 0 && st.al != st.bl) || (side > 0 && st.au != st.bu);
        if (from_row) {
          y[i] = d / st.a;
          cs[j] = VarStatus::kBasic;
          // x_j at its lower bound means a x_j at the row's lower bound when a > 0.
          rs[i] = rowStatus(st.rlo, st.rup, (side < 0) == (st.a > 0));
        } else if (side != 0) {
          cs[j] = side < 0 ? (st.bl == st.bu ? VarStatus::kFixed : VarStatus::kAtLower)
                           : (st.bl == st.bu ? VarStatus::kFixed : VarStatus::kAtUpper);
        }
        break;
      }
      case StepKind::kForcingRow: {
        const int i = st.row;
        double best = 0.0;
        int arg = -1;
        for (std::size_t k = 0; k < st.cols.size(); ++k) {
          const int j = st.cols[k];
          x[j] = st.values[k];
          cs[j] = st.lows[k] == st.ups[k]      ? VarStatus::kFixed
                  : st.values[k] == st.lows[k] ? VarStatus::kAtLower
                                               : VarStatus::kAtUpper;
          if (st.lows[k] == st.ups[k]) continue;
          const double ratio = dual(st.costs[k], st.snaps[k]) / st.coefs[k];
          if ((st.side > 0 && ratio > best) || (st.side < 0 && ratio < best)) {
            best = ratio;
            arg = static_cast<int>(k);
          }
        }
        y[i] = best;
        if (arg >= 0) {
          cs[st.cols[arg]] = VarStatus::kBasic;
          rs[i] = rowStatus(st.rlo, st.rup, st.side > 0);
        } else {
          rs[i] = VarStatus::kBasic;
        }
        break;
      }
      case StepKind::kSlackCol: {
        const int i = st.row, j = st.col;
        const double a = st.a;
        double r = 0.0;
        for (auto [jj, v] : st.snap) r += v * x[jj];
        const double lo_x = st.bl, up_x = st.bu;
        // Bound of x_j giving the max / min of a x_j.
        const double x_for_max = a > 0 ? up_x : lo_x;
        const double x_for_min = a > 0 ? lo_x : up_x;
        VarStatus row_st = rs[i];
        if (row_st == VarStatus::kFixed) row_st = y[i] >= 0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
        auto colStatusAt = [&](double v) {
          if (lo_x == up_x) return VarStatus::kFixed;
          return v == lo_x ? VarStatus::kAtLower : VarStatus::kAtUpper;
        };
        if (row_st == VarStatus::kAtLower && isFinite(x_for_max)) {
          x[j] = x_for_max;
          cs[j] = colStatusAt(x[j]);
          rs[i] = rowStatus(st.rlo, st.rup, true);
        } else if (row_st == VarStatus::kAtUpper && isFinite(x_for_min)) {
          x[j] = x_for_min;
          cs[j] = colStatusAt(x[j]);
          rs[i] = rowStatus(st.rlo, st.rup, false);
        } else {
          // Row basic: keep it basic if x_j can sit at a bound, else x_j is basic.
          bool placed = false;
          const bool free_col = !isFinite(lo_x) && !isFinite(up_x);
          const double candidates[] = {free_col ? 0.0 : lo_x, free_col ? kInf : up_x};
          for (double v : candidates) {
            if (!isFinite(v)) continue;
            const double act = r + a * v;
            if (act >= st.rlo - tol(st.rlo) && act <= st.rup + tol(st.rup)) {
              x[j] = v;
              cs[j] = free_col ? VarStatus::kAtZero : colStatusAt(v);
              placed = true;
              break;
            }
          }
          if (!placed) {
            const double target =
                (isFinite(st.rlo) && r + a * x_for_max >= st.rlo) || !isFinite(st.rup) ? st.rlo : st.rup;
            x[j] = (target - r) / a;
            cs[j] = VarStatus::kBasic;
            rs[i] = rowStatus(st.rlo, st.rup, target == st.rlo);
          }
        }
        break;
      }
      case StepKind::kFreeSingleton: {
        const int i = st.row, j = st.col;
        double r = 0.0;
        for (auto [k, v] : st.snap) r += v * x[k];
        x[j] = (st.rhs - r) / st.a;
        cs[j] = VarStatus::kBasic;
        y[i] = st.cost / st.a;
        rs[i] = VarStatus::kFixed;
        break;
      }
      case StepKind::kDoubleton: {
        const int i = st.row, j = st.col, k = st.col2;
        x[k] = (st.rhs - st.a * x[j]) / st.b;
        double yk = st.cost2;
        for (auto [p, v] : st.snap2) yk -= v * y[p];
        const double y_a = yk / st.b;  // makes d_k = 0
        double dj = st.cost;
        for (auto [p, v] : st.snap) dj -= v * y[p];
        const double dj_stage = dj - st.a * y_a;  // d_j in the reduced stage
        const int side = cs[j] == VarStatus::kBasic ? 0 : sideOf(cs[j], dj_stage);
        const bool from_k = (side < 0 && st.al != st.bl) || (side > 0 && st.au != st.bu);
        rs[i] = VarStatus::kFixed;
        if (!from_k) {
          y[i] = y_a;
          cs[k] = VarStatus::kBasic;
          if (side != 0)
            cs[j] = st.bl == st.bu ? VarStatus::kFixed : side < 0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
        } else {
          y[i] = dj / st.a;  // makes d_j = 0
          cs[j] = VarStatus::kBasic;
          const double dl = isFinite(st.lk) ? std::fabs(x[k] - st.lk) : kInf;
          const double du = isFinite(st.uk) ? std::fabs(x[k] - st.uk) : kInf;
          if (st.lk == st.uk) {
            x[k] = st.lk;
            cs[k] = VarStatus::kFixed;
          } else if (dl <= du) {
            x[k] = st.lk;
            cs[k] = VarStatus::kAtLower;
          } else {
            x[k] = st.uk;
            cs[k] = VarStatus::kAtUpper;
          }
        }
        break;
      }
    }
  }

  LpSolution out;
  out.x = std::move(x);
  out.row_activity = original.rowActivity(out.x);
  out.row_dual.resize(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) out.row_dual[i] = sign * y[i];
  out.col_dual.assign(original.cost.begin(), original.cost.end());
  for (int j = 0; j < n; ++j)
    for (int p = original.a.start[j]; p < original.a.start[j + 1]; ++p)
      out.col_dual[j] -= original.a.value[p] * out.row_dual[original.a.index[p]];
  if (with_basis) {
    // Statuses relative to the original bounds.
    for (int j = 0; j < n; ++j) {
      if (cs[j] == VarStatus::kBasic) continue;
      const double lo = original.col_lower[j], up = original.col_upper[j];
      if (lo == up)
        cs[j] = VarStatus::kFixed;
      else if (!isFinite(lo) && !isFinite(up))
        cs[j] = VarStatus::kAtZero;
      else if (cs[j] == VarStatus::kFixed)
        cs[j] =
            std::fabs(out.x[j] - lo) <= std::fabs(out.x[j] - up) ? VarStatus::kAtLower : VarStatus::kAtUpper;
    }
    for (int i = 0; i < m; ++i) {
      if (rs[i] == VarStatus::kBasic) continue;
      const double lo = original.row_lower[i], up = original.row_upper[i];
      if (lo == up)
        rs[i] = VarStatus::kFixed;
      else if (rs[i] == VarStatus::kFixed)
        rs[i] = std::fabs(out.row_activity[i] - lo) <= std::fabs(out.row_activity[i] - up)
                    ? VarStatus::kAtLower
                    : VarStatus::kAtUpper;
    }
    out.basis.col_status = std::move(cs);
    out.basis.row_status = std::move(rs);
  }
  return out;
}

Presolve::Presolve(PresolveOptions options) : impl_(std::make_unique<Impl>()) { impl_->opt = options; }
Presolve::~Presolve() = default;
Presolve::Presolve(Presolve&&) noexcept = default;
Presolve& Presolve::operator=(Presolve&&) noexcept = default;

PresolveStatus Presolve::run(const LpModel& model) { return impl_->run(model); }
const LpModel& Presolve::reduced() const { return impl_->reduced; }
const PresolveStats& Presolve::stats() const { return impl_->stats; }
int Presolve::originalRow(int i) const { return impl_->row_map.at(static_cast<std::size_t>(i)); }
int Presolve::originalCol(int j) const { return impl_->col_map.at(static_cast<std::size_t>(j)); }
LpSolution Presolve::postsolve(const LpSolution& solution) const { return impl_->postsolve(solution); }

}  // namespace duet::milp
