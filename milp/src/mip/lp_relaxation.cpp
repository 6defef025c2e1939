// duet — the LP relaxation of the branch-and-cut search (see lp_relaxation.h).
#include "mip/lp_relaxation.h"

#include <algorithm>
#include <cmath>

namespace duet::milp::mip {

void LpRelaxation::load(const Basis* start_basis) {
  const LpModel& work = ctx_.work;
  lp_ = DualSimplex(ctx_.opt.lp);
  lp_.options().termination = ctx_.term;
  lp_.load(work);
  if (start_basis) lp_.setBasis(*start_basis);
  const SparseMatrix at = work.a.transposed();
  rows_.clear();
  for (int i = 0; i < work.numRows(); ++i) {
    SparseRow r;
    for (int e = at.start[i]; e < at.start[i + 1]; ++e) {
      r.cols.push_back(at.index[e]);
      r.vals.push_back(at.value[e]);
    }
    const bool integral = rowIsIntegral(r);
    rows_.push_back(LpRow{std::move(r), work.row_lower[i], work.row_upper[i], RowKind::kModel, integral, 0});
  }
  cur_lb_ = ctx_.glb;
  cur_ub_ = ctx_.gub;
}

bool LpRelaxation::rowIsIntegral(const SparseRow& r) const {
  for (std::size_t e = 0; e < r.cols.size(); ++e)
    if (!ctx_.is_int[r.cols[e]] || r.vals[e] != std::round(r.vals[e])) return false;
  return true;
}

int LpRelaxation::addRow(const SparseRow& r, double lo, double up, RowKind kind) {
  const int i = lp_.addRow(lo, up, r.cols, r.vals);
  LpRow row{r, lo, up, kind, rowIsIntegral(r), 0};
  rows_.push_back(std::move(row));
  return i;
}

void LpRelaxation::addGlobalRow(const ConstraintRow& r, RowKind kind) {
  if (num_local_ > 0) {
    // keep local rows at the end of the LP
    auto keep = local_rows_;
    removeLocalRows();
    addRow(SparseRow{r.cols, r.values}, r.lower, r.upper, kind);
    installLocalRows(keep);
  } else {
    addRow(SparseRow{r.cols, r.values}, r.lower, r.upper, kind);
  }
}

void LpRelaxation::setBounds(const std::vector<double>& lb, const std::vector<double>& ub) {
  for (int j = 0; j < ctx_.n; ++j)
    if (lb[j] != cur_lb_[j] || ub[j] != cur_ub_[j]) {
      lp_.setColBounds(j, lb[j], ub[j]);
      cur_lb_[j] = lb[j];
      cur_ub_[j] = ub[j];
    }
}

void LpRelaxation::removeLocalRows() {
  if (num_local_ == 0) return;
  const int m = static_cast<int>(rows_.size());
  std::vector<int> del;
  for (int i = m - num_local_; i < m; ++i) del.push_back(i);
  lp_.deleteRows(del);
  rows_.resize(static_cast<std::size_t>(m - num_local_));
  num_local_ = 0;
  local_rows_.reset();
}

void LpRelaxation::installLocalRows(const std::shared_ptr<const RowList>& rows) {
  if (rows == local_rows_) return;
  removeLocalRows();
  if (!rows) return;
  for (const ConstraintRow& r : *rows) {
    addRow(SparseRow{r.cols, r.values}, r.lower, r.upper, RowKind::kLazy);
    ++num_local_;
  }
  local_rows_ = rows;
}

void LpRelaxation::deleteRows(const std::vector<int>& del) {
  lp_.deleteRows(del);
  std::vector<LpRow> kept;
  std::size_t d = 0;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (d < del.size() && del[d] == static_cast<int>(i)) {
      ++d;
      continue;
    }
    kept.push_back(std::move(rows_[i]));
  }
  rows_ = std::move(kept);
}

void LpRelaxation::restoreBasis(const Basis& stored) {
  Basis b;
  b.col_status = stored.col_status;
  const std::size_t m = rows_.size();
  b.row_status.assign(m, VarStatus::kBasic);
  for (std::size_t i = 0; i < std::min(m, stored.row_status.size()); ++i)
    b.row_status[i] = stored.row_status[i];
  if (b.col_status.size() != static_cast<std::size_t>(ctx_.n)) return;
  lp_.setBasis(b);
}

void LpRelaxation::resetBasis(const Basis& b) {
  if (b.col_status.size() == static_cast<std::size_t>(ctx_.n) && b.row_status.size() == rows_.size())
    lp_.setBasis(b);
  else
    restoreBasis(b);
}

LpResult LpRelaxation::solveNode() {
  const double remaining = ctx_.term.remainingSeconds();
  lp_.options().time_limit_s = std::max(0.0, std::min(ctx_.opt.lp.time_limit_s, remaining));
  LpResult r = lp_.solve();
  ctx_.stats.lp_iterations += r.iterations;
  if (r.status == LpStatus::kNumericalError || r.status == LpStatus::kIterationLimit) {
    // one retry from the slack basis
    const int n = ctx_.n;
    Basis slack;
    slack.col_status.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j)
      slack.col_status[j] = std::isfinite(cur_lb_[j])   ? VarStatus::kAtLower
                            : std::isfinite(cur_ub_[j]) ? VarStatus::kAtUpper
                                                        : VarStatus::kAtZero;
    slack.row_status.assign(rows_.size(), VarStatus::kBasic);
    lp_.setBasis(slack);
    r = lp_.solve();
    ctx_.stats.lp_iterations += r.iterations;
  }
  return r;
}

}  // namespace duet::milp::mip
