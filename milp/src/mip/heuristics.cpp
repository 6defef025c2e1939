// duet — RENS and RINS: sub-MIP heuristics on a restricted copy of the problem (see heuristics.h).
#include "mip/heuristics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace duet::milp::mip {

std::vector<double> SubModel::expand(const std::vector<double>& sub_x) const {
  std::vector<double> x = fixed;
  for (std::size_t k = 0; k < cols.size(); ++k) x[cols[k]] = sub_x[k];
  return x;
}

SubModel buildSubModel(const std::vector<double>& cost, double offset, const std::vector<char>& is_int,
                       const std::vector<double>& lb, const std::vector<double>& ub,
                       const std::vector<RowRef>& rows, bool keep_all_columns, double tol) {
  const int n = static_cast<int>(cost.size());
  SubModel s;
  s.fixed.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
  std::vector<int> pos(static_cast<std::size_t>(n), -1);  // problem column -> sub column
  LpModel& m = s.model;
  m.sense = ObjSense::kMinimize;
  m.offset = offset;
  for (int j = 0; j < n; ++j) {
    if (lb[j] == ub[j] && !keep_all_columns) {
      s.fixed[j] = lb[j];
      m.offset += cost[j] * lb[j];
      continue;
    }
    if (lb[j] == ub[j]) s.fixed[j] = lb[j];
    pos[j] = static_cast<int>(s.cols.size());
    s.cols.push_back(j);
    m.cost.push_back(cost[j]);
    m.col_lower.push_back(lb[j]);
    m.col_upper.push_back(ub[j]);
    m.is_integer.push_back(is_int[j]);
  }
  const int ns = static_cast<int>(s.cols.size());
  // rows: fixed columns into the bounds; rows left empty are checked and dropped
  std::vector<std::vector<std::pair<int, double>>> by_col(static_cast<std::size_t>(ns));
  for (const RowRef& r : rows) {
    double shift = 0.0;
    int kept = 0;
    for (std::size_t e = 0; e < r.row->cols.size(); ++e) {
      const int j = r.row->cols[e];
      if (pos[j] < 0)
        shift += r.row->vals[e] * s.fixed[j];
      else if (r.row->vals[e] != 0.0)
        ++kept;
    }
    if (kept == 0) {
      if (shift < r.lower - tol * std::max(1.0, std::abs(r.lower)) ||
          shift > r.upper + tol * std::max(1.0, std::abs(r.upper)))
        s.infeasible = true;
      continue;
    }
    const int i = static_cast<int>(m.row_lower.size());
    s.rows.push_back(static_cast<int>(&r - rows.data()));
    m.row_lower.push_back(std::isfinite(r.lower) ? r.lower - shift : r.lower);
    m.row_upper.push_back(std::isfinite(r.upper) ? r.upper - shift : r.upper);
    for (std::size_t e = 0; e < r.row->cols.size(); ++e) {
      const int j = r.row->cols[e];
      if (pos[j] >= 0 && r.row->vals[e] != 0.0) by_col[pos[j]].emplace_back(i, r.row->vals[e]);
    }
  }
  m.a.rows = m.numRows();
  m.a.cols = ns;
  m.a.start.assign(1, 0);
  for (int k = 0; k < ns; ++k) {
    for (const auto& [i, v] : by_col[k]) {
      m.a.index.push_back(i);
      m.a.value.push_back(v);
    }
    m.a.start.push_back(static_cast<int>(m.a.index.size()));
  }
  return s;
}

namespace {
/// Free to move at no LP cost: a zero reduced cost (basic or dual degenerate).
bool freeAtLp(const std::vector<double>* dj, std::size_t j) { return dj && std::abs((*dj)[j]) <= 1e-9; }
}  // namespace

int rinsBounds(const std::vector<double>& lp_x, const std::vector<double>& incumbent,
               const std::vector<char>& is_int, std::vector<double>& lb, std::vector<double>& ub, double tol,
               const std::vector<double>* reduced_cost) {
  int fixed = 0;
  for (std::size_t j = 0; j < lp_x.size(); ++j) {
    if (!is_int[j]) continue;
    if (lb[j] < ub[j] && std::abs(lp_x[j] - incumbent[j]) <= tol && !freeAtLp(reduced_cost, j)) {
      const double v = std::clamp(incumbent[j], lb[j], ub[j]);
      lb[j] = ub[j] = v;
    }
    if (lb[j] == ub[j]) ++fixed;
  }
  return fixed;
}

int rensBounds(const std::vector<double>& lp_x, const std::vector<char>& is_int, std::vector<double>& lb,
               std::vector<double>& ub, double tol, const std::vector<double>* reduced_cost) {
  int fixed = 0;
  for (std::size_t j = 0; j < lp_x.size(); ++j) {
    if (!is_int[j]) continue;
    if (lb[j] < ub[j]) {
      const double r = std::round(lp_x[j]);
      if (std::abs(lp_x[j] - r) <= tol) {
        if (!freeAtLp(reduced_cost, j)) lb[j] = ub[j] = std::clamp(r, lb[j], ub[j]);
      } else {
        lb[j] = std::max(lb[j], std::floor(lp_x[j]));
        ub[j] = std::min(ub[j], std::ceil(lp_x[j]));
      }
    }
    if (lb[j] == ub[j]) ++fixed;
  }
  return fixed;
}

DiveChoice chooseDive(DiveRule rule, const DiveInputs& in) {
  DiveChoice best;
  double best_score = std::numeric_limits<double>::infinity();
  const std::size_t n = in.x.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!in.is_int[j]) continue;
    const double v = in.x[j];
    const double f = v - std::floor(v);
    if (std::min(f, 1 - f) <= in.integrality_tol) continue;
    bool up = f >= 0.5;
    double score = 0.0;
    // a column that some direction rounds without making a model row worse
    const bool roundable = in.down_locks[j] == 0 || in.up_locks[j] == 0;
    switch (rule) {
      case DiveRule::kFractional:
        // the roundable ones first, then the least fractional
        score = std::min(f, 1 - f) + (roundable ? 0.0 : 0.5);
        break;
      case DiveRule::kCoefficient: {
        const int dl = in.down_locks[j], ul = in.up_locks[j];
        up = ul < dl || (ul == dl && f >= 0.5);
        score = static_cast<double>(up ? ul : dl) + (up ? 1 - f : f);
        break;
      }
      case DiveRule::kVectorLength: {
        // round in the direction that costs objective; the loss per touched row
        up = in.cost[j] >= 0.0;
        const double loss = up ? (1 - f) * in.cost[j] : -f * in.cost[j];
        score = (std::max(loss, 0.0) + 1e-6) / (static_cast<double>(in.col_length[j]) + 1.0);
        break;
      }
      case DiveRule::kGuided: {
        const double t = (*in.incumbent)[j];
        up = t > v;
        score = std::abs(v - t);
        break;
      }
      case DiveRule::kPseudoCost: {
        const double gd = f * (*in.psc_down)[j] + 1e-9, gu = (1 - f) * (*in.psc_up)[j] + 1e-9;
        up = gu < gd;
        if (f > 0.7)
          up = true;
        else if (f < 0.3)
          up = false;
        // the cheap direction, the column whose other direction is much dearer
        score = up ? -gd / gu : -gu / gd;
        break;
      }
    }
    // except in fractional and guided diving, decisions on columns that are
    // not roundable come first: simple rounding takes care of the others
    if (roundable && rule != DiveRule::kFractional && rule != DiveRule::kGuided) score += 1e9;
    if (score < best_score) {
      best_score = score;
      best.col = static_cast<int>(j);
      best.up = up;
    }
  }
  return best;
}

MipResult solveSubMip(const SubModel& sub, const MipSolver::Options& parent,
                      const std::vector<ConstraintHandler*>& handlers, std::int64_t node_limit,
                      const duet::Termination& termination, double cutoff, const Basis& parent_basis) {
  MipSolver::Options o = parent;
  o.node_limit = node_limit;
  o.termination = termination;
  o.time_limit_s = std::max(0.0, std::min(parent.time_limit_s, termination.remainingSeconds()));
  o.log = {};
  o.start_solution.clear();
  o.rens = false;
  o.rins_frequency = -1;
  o.objective_cutoff = cutoff;
  o.start_basis = {};
  if (parent_basis.col_status.size() == sub.fixed.size()) {
    // the parent's basis on the kept columns and rows; fixed columns leave it
    // (a basis with too few basic variables is repaired by the LP)
    Basis& b = o.start_basis;
    for (int j : sub.cols)
      b.col_status.push_back(std::isnan(sub.fixed[j]) || parent_basis.col_status[j] != VarStatus::kBasic
                                 ? parent_basis.col_status[j]
                                 : VarStatus::kAtLower);
    for (int i : sub.rows)
      b.row_status.push_back(static_cast<std::size_t>(i) < parent_basis.row_status.size() ? parent_basis.row_status[i]
                                                                                          : VarStatus::kBasic);
    o.presolve = false;
  }
  MipSolver solver(o);
  const bool same_space = sub.cols.size() == sub.fixed.size();
  if (same_space)
    for (ConstraintHandler* h : handlers) solver.addHandler(*h);
  return solver.solve(sub.model);
}

}  // namespace duet::milp::mip
