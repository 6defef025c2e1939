// duet — cutting planes of the branch-and-cut search (see cut_pool.h).
#include "mip/cut_pool.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include <fmt/format.h>

namespace duet::milp::mip {

void CutPool::init(std::vector<double> implied_lb, std::vector<double> implied_ub,
                   std::vector<ImpliedBound> probed) {
  implied_lb_ = std::move(implied_lb);
  implied_ub_ = std::move(implied_ub);
  model_rows_.clear();
  for (const LpRow& row : lp_.rows()) model_rows_.push_back(row.row);
  model_lower_ = ctx_.work.row_lower;
  model_upper_ = ctx_.work.row_upper;
  detectVariableBounds(model_rows_, model_lower_, model_upper_, ctx_.glb, ctx_.gub, ctx_.is_int, vlb_, vub_);
  probed_ = std::move(probed);
  addImpliedVariableBounds(probed_, ctx_.is_int, vlb_, vub_);
}

void CutPool::impliedBoundCuts(const std::vector<double>& x, std::vector<Cut>& out) const {
  const double tol = ctx_.opt.min_cut_violation;
  const CutSafety safety{kCutTinyCoefficient, ctx_.opt.max_cut_dynamism};
  for (const ImpliedBound& ib : probed_) {
    const double y = x[ib.bin], v = x[ib.col];
    const double lim = ib.b0 + (ib.b1 - ib.b0) * y;
    if (ib.upper ? v <= lim + tol : v >= lim - tol) continue;
    Cut c = impliedBoundCut(ib);
    if (makeCutSafe(c, ctx_.glb, ctx_.gub, safety)) out.push_back(std::move(c));
  }
}

CutPool::RoundResult CutPool::round(const LpResult& r, Node& node, int round) {
  const MipSolver::Options& opt = ctx_.opt;
  const bool root = node.depth == 0;
  const std::vector<double>& x = r.solution.x;
  RoundResult out;
  std::vector<Cut> cand, implied;
  std::size_t n_gmi = 0;  // candidates [0, n_gmi) GMI, then cover / c-MIR
  if (root) {
    // tableau access needs the factorised basis of r: before any row changes
    if (opt.gomory_cuts && lp_.rows().size() == r.solution.basis.row_status.size()) gomoryCuts(r, cand);
    n_gmi = cand.size();
    if (opt.knapsack_cover_cuts || opt.mir_cuts) coverAndMirCuts(x, cand);
    impliedBoundCuts(x, implied);
  } else if (tree_implied_added_ < kMaxTreeImpliedBoundCuts) {
    // tree nodes: violated implied bound cuts join the LP as global cuts
    impliedBoundCuts(x, implied);
    const int room = std::min(kMaxImpliedBoundCutsPerNode, kMaxTreeImpliedBoundCuts - tree_implied_added_);
    for (std::size_t k : select(implied, x, false, room)) {
      ConstraintRow row;
      row.cols = implied[k].cols;
      row.values = implied[k].vals;
      row.lower = implied[k].rhs;
      lp_.addGlobalRow(row, RowKind::kCut);
      ++out.added;
      ++tree_implied_added_;
      ++ctx_.stats.cuts_added;
    }
  }
  out.added += separateHandlers(x, r.objective, node.depth, round, root, &node);
  if (root) {
    ageCuts(r);
    const std::vector<std::size_t> chosen = select(cand, x, true, opt.max_cuts_per_round);
    // implied bound cuts: two terms each, no parallelism test (cuts on the same
    // binary with large coefficients are nearly parallel, yet each bounds another column)
    const std::vector<std::size_t> chosen_implied = select(implied, x, false, kMaxImpliedBoundCutsPerRound);
    for (std::size_t k : chosen)
      lp_.addRow(SparseRow{cand[k].cols, cand[k].vals}, cand[k].rhs, kInf, RowKind::kCut);
    for (std::size_t k : chosen_implied)
      lp_.addRow(SparseRow{implied[k].cols, implied[k].vals}, implied[k].rhs, kInf, RowKind::kCut);
    const std::size_t added = chosen.size() + chosen_implied.size();
    out.added += static_cast<int>(added);
    out.root_cuts = added > 0;
    ctx_.stats.cuts_added += static_cast<std::int64_t>(added);
    std::size_t chosen_gmi = 0;
    for (std::size_t k : chosen) chosen_gmi += k < n_gmi ? 1 : 0;
    ctx_.log(fmt::format(
        "root cut round {}: bound {:.10g}; candidates / added: gmi {} / {}, cover and c-MIR {} / {}, implied "
        "bound {} / {}",
        round, ctx_.toModel(r.objective), n_gmi, chosen_gmi, cand.size() - n_gmi, chosen.size() - chosen_gmi,
        implied.size(), chosen_implied.size()));
  }
  return out;
}

std::vector<std::size_t> CutPool::select(const std::vector<Cut>& cand, const std::vector<double>& x,
                                         bool check_parallelism, int max_cuts) const {
  const MipSolver::Options& opt = ctx_.opt;
  std::vector<std::pair<double, std::size_t>> eff;
  for (std::size_t k = 0; k < cand.size(); ++k) {
    const double e = cutEfficacy(cand[k], x);
    if (e >= opt.min_cut_efficacy && cutViolation(cand[k], x) > opt.min_cut_violation)
      eff.emplace_back(-e, k);
  }
  std::sort(eff.begin(), eff.end());
  std::vector<std::size_t> chosen;
  std::vector<double> dense(static_cast<std::size_t>(ctx_.n), 0.0);
  for (const auto& [nege, k] : eff) {
    const Cut& c = cand[k];
    double nc = 0.0;
    for (double v : c.vals) nc += v * v;
    nc = std::sqrt(nc);
    bool parallel = false;
    for (std::size_t q : chosen) {
      if (!check_parallelism) break;
      const Cut& o = cand[q];
      for (std::size_t e = 0; e < o.cols.size(); ++e) dense[o.cols[e]] = o.vals[e];
      double dot = 0.0, no = 0.0;
      for (double v : o.vals) no += v * v;
      for (std::size_t e = 0; e < c.cols.size(); ++e) dot += c.vals[e] * dense[c.cols[e]];
      for (std::size_t e = 0; e < o.cols.size(); ++e) dense[o.cols[e]] = 0.0;
      if (std::abs(dot) > opt.max_parallelism * nc * std::sqrt(no)) {
        parallel = true;
        break;
      }
    }
    if (!parallel) chosen.push_back(k);
    if (static_cast<int>(chosen.size()) >= max_cuts) break;
  }
  return chosen;
}

int CutPool::gomoryCuts(const LpResult& r, std::vector<Cut>& out) {
  const int n = ctx_.n;
  const std::vector<LpRow>& lp_rows = lp_.rows();
  const int m = static_cast<int>(lp_rows.size());
  const std::vector<int> head = lp_.lp().basicVariables();
  const Basis basis = lp_.basis();
  std::vector<double> lower(static_cast<std::size_t>(n + m)), upper(static_cast<std::size_t>(n + m));
  std::vector<VarStatus> status(static_cast<std::size_t>(n + m));
  std::vector<char> integer(static_cast<std::size_t>(n + m));
  std::vector<SparseRow> rows(static_cast<std::size_t>(m));
  for (int j = 0; j < n; ++j) {
    lower[j] = lp_.lower()[j];
    upper[j] = lp_.upper()[j];
    status[j] = basis.col_status[j];
    integer[j] = ctx_.is_int[j];
  }
  for (int i = 0; i < m; ++i) {
    lower[n + i] = lp_rows[i].lower;
    upper[n + i] = lp_rows[i].upper;
    status[n + i] = basis.row_status[i];
    integer[n + i] = lp_rows[i].integral;
    rows[i] = lp_rows[i].row;
  }
  TableauContext tableau{n, m, lower, upper, status, integer, rows};
  // candidates: basic integer columns with fractional values, most fractional first
  std::vector<std::pair<double, int>> cand;
  for (int p = 0; p < static_cast<int>(head.size()); ++p) {
    const int v = head[p];
    if (v >= n || !ctx_.is_int[v]) continue;
    const double x = r.solution.x[v];
    const double f = x - std::floor(x);
    const double d = std::min(f, 1 - f);
    if (d < kGomoryMinFractionality) continue;
    cand.emplace_back(-d, p);
  }
  std::sort(cand.begin(), cand.end());
  int made = 0;
  for (const auto& [negd, p] : cand) {
    if (made >= ctx_.opt.max_gomory_per_round) break;
    const std::vector<double> row = lp_.lp().tableauRow(p);
    auto cut = gomoryMixedInteger(row, r.solution.x[head[p]], tableau);
    if (!cut) continue;
    if (!makeCutSafe(*cut, ctx_.glb, ctx_.gub, {kCutTinyCoefficient, ctx_.opt.max_cut_dynamism})) continue;
    if (static_cast<int>(cut->cols.size()) > maxCutLength()) continue;
    out.push_back(std::move(*cut));
    ++made;
  }
  return made;
}

void CutPool::coverAndMirCuts(const std::vector<double>& x, std::vector<Cut>& out) {
  const MipSolver::Options& opt = ctx_.opt;
  // bounds for c-MIR's bound substitution: global bounds and implied ones
  std::vector<double> lb(ctx_.glb), ub(ctx_.gub);
  for (int j = 0; j < ctx_.n; ++j) {
    lb[j] = std::max(lb[j], implied_lb_[j]);
    ub[j] = std::min(ub[j], implied_ub_[j]);
  }
  const CutSafety safety{kCutTinyCoefficient, opt.max_cut_dynamism};
  for (const LpRow& row : lp_.rows()) {
    if (row.kind != RowKind::kModel) continue;
    if (opt.knapsack_cover_cuts) {
      auto cut = knapsackCover(row.row, row.lower, row.upper, x, ctx_.glb, ctx_.gub, ctx_.is_int,
                               opt.min_cut_violation);
      if (cut) {
        out.push_back(std::move(*cut));
        continue;
      }
    }
    if (opt.mir_cuts) {
      auto cut =
          mixedIntegerRounding(row.row, row.lower, row.upper, x, lb, ub, ctx_.is_int, opt.min_cut_violation);
      if (cut && makeCutSafe(*cut, lb, ub, safety)) out.push_back(std::move(*cut));
    }
  }
  if (opt.aggregated_mir_cuts && ctx_.has_continuous && opt.mir_max_aggregation > 0) {
    AggregationContext agg;
    agg.rows = model_rows_;
    agg.lower = model_lower_;
    agg.upper = model_upper_;
    agg.col_start = ctx_.work.a.start;
    agg.col_index = ctx_.work.a.index;
    agg.col_value = ctx_.work.a.value;
    agg.x = x;
    agg.col_lower = lb;
    agg.col_upper = ub;
    agg.is_integer = ctx_.is_int;
    agg.vlb = vlb_;
    agg.vub = vub_;
    agg.max_aggregation = opt.mir_max_aggregation;
    agg.max_length = static_cast<std::size_t>(maxCutLength());
    agg.min_violation = opt.min_cut_violation;
    agg.min_efficacy = opt.min_cut_efficacy;
    for (Cut& c : aggregatedMir(agg))
      if (makeCutSafe(c, lb, ub, safety) && static_cast<int>(c.cols.size()) <= maxCutLength())
        out.push_back(std::move(c));
  }
}

void CutPool::ageCuts(const LpResult& r) {
  std::vector<int> del;
  std::vector<LpRow>& rows = lp_.rows();
  const int g = static_cast<int>(lp_.numGlobal());
  for (int i = 0; i < g; ++i) {
    LpRow& row = rows[i];
    if (row.kind != RowKind::kCut) continue;
    if (r.solution.basis.row_status.size() > static_cast<std::size_t>(i) &&
        r.solution.basis.row_status[i] == VarStatus::kBasic)
      ++row.age;
    else
      row.age = 0;
    if (row.age > ctx_.opt.cut_age_limit) del.push_back(i);
  }
  if (del.empty() || lp_.numLocal() > 0) return;
  lp_.deleteRows(del);
}

int CutPool::cleanupRootCuts(const LpResult& r) {
  if (lp_.numLocal() > 0) return 0;
  const std::vector<LpRow>& rows = lp_.rows();
  std::vector<int> del;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    if (rows[i].kind != RowKind::kCut) continue;
    if (static_cast<std::size_t>(i) < r.solution.basis.row_status.size() &&
        r.solution.basis.row_status[i] == VarStatus::kBasic)
      del.push_back(i);
  }
  if (del.empty()) return 0;
  lp_.deleteRows(del);
  return static_cast<int>(del.size());
}

int CutPool::separateHandlers(const std::vector<double>& x, double obj, int depth, int round, bool root,
                              Node* node) {
  int added = 0;
  // handler cuts: no selection, only a violation threshold
  for (ConstraintHandler* h : ctx_.handlers) {
    SeparateContext sctx{x, ctx_.toModel(obj), depth, round, ctx_.term};
    std::vector<ConstraintRow> rows = h->separate(sctx);
    for (ConstraintRow& r : rows) {
      const double act = ctx_.handlerRowActivity(*h, r, x, "cut");
      const double viol = std::max(r.lower - act, act - r.upper);
      if (!(viol > ctx_.opt.min_cut_violation)) continue;
      if (r.scope == RowScope::kLocal && !root && node) {
        auto rows_copy = std::make_shared<RowList>(node->local_rows ? *node->local_rows : RowList{});
        rows_copy->push_back(r);
        node->local_rows = rows_copy;
        lp_.installLocalRows(node->local_rows);
      } else {
        lp_.addGlobalRow(r);
      }
      ++added;
    }
  }
  ctx_.stats.cuts_added += added;
  return added;
}

}  // namespace duet::milp::mip
