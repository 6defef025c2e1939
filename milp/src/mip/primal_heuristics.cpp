// duet — candidate solutions and primal heuristics (see primal_heuristics.h).
#include "mip/primal_heuristics.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include <fmt/format.h>

#include "duet/milp/errors.h"

namespace duet::milp::mip {

// =====================================================================
// candidates
// =====================================================================

bool PrimalHeuristics::modelFeasible(const std::vector<double>& x, double scale) const {
  const LpModel& orig = ctx_.orig;
  for (int j = 0; j < ctx_.n; ++j) {
    if (!std::isfinite(x[j])) return false;
    if (x[j] < orig.col_lower[j] - scale * ctx_.rowTol(orig.col_lower[j])) return false;
    if (x[j] > orig.col_upper[j] + scale * ctx_.rowTol(orig.col_upper[j])) return false;
    if (ctx_.is_int[j] && x[j] != std::round(x[j])) return false;
  }
  const std::vector<double> act = orig.rowActivity(x);
  for (int i = 0; i < orig.numRows(); ++i) {
    if (act[i] < orig.row_lower[i] - scale * ctx_.rowTol(orig.row_lower[i])) return false;
    if (act[i] > orig.row_upper[i] + scale * ctx_.rowTol(orig.row_upper[i])) return false;
  }
  return true;
}

bool PrimalHeuristics::pureIntegerRowViolated(const std::vector<double>& x) const {
  const LpModel& orig = ctx_.orig;
  const std::vector<double> act = orig.rowActivity(x);
  for (int i = 0; i < orig.numRows(); ++i)
    if (ctx_.row_pure_int[i] && (act[i] < orig.row_lower[i] - ctx_.rowTol(orig.row_lower[i]) ||
                                 act[i] > orig.row_upper[i] + ctx_.rowTol(orig.row_upper[i])))
      return true;
  return false;
}

std::optional<std::vector<double>> PrimalHeuristics::polishedFeasible(const std::vector<double>& x) {
  auto y = polish(x);
  if (!y) return std::nullopt;
  for (int j = 0; j < ctx_.n; ++j)
    if (ctx_.is_int[j]) (*y)[j] = x[j];
  if (!modelFeasible(*y)) return std::nullopt;
  return y;
}

bool PrimalHeuristics::tryCandidate(std::vector<double> x, CandidateSource src, int depth, RowList* local_out,
                                    bool* rows_added) {
  if (rows_added) *rows_added = false;
  for (int j = 0; j < ctx_.n; ++j)
    if (ctx_.is_int[j]) {
      if (std::abs(x[j] - std::round(x[j])) > ctx_.opt.integrality_tol) return false;
      x[j] = std::round(x[j]);
    }
  if (!modelFeasible(x)) {
    if (!ctx_.has_continuous) return false;
    if (pureIntegerRowViolated(x)) return false;
    if (src == CandidateSource::kHeuristic) {
      // polishing heuristic points stays below a fraction of the LP work
      const std::int64_t other = ctx_.stats.lp_iterations - polish_iterations_ - sub_iterations_;
      if (static_cast<double>(polish_iterations_) >
          kPolishEffort * static_cast<double>(other) + kPolishStartBudget)
        return false;
      // heuristics at nearby nodes often round to the same assignment
      if (polished_.size() > kPolishedCacheSize) polished_.clear();
      if (!polished_.insert(integerHash(x)).second) return false;
    }
    auto y = polishedFeasible(x);
    if (!y) return false;
    x = std::move(*y);
  }
  double obj_model = ctx_.orig.objectiveValue(x);
  double obj = ctx_.sense * obj_model;
  const auto worse_than_incumbent = [&] {
    return inc_.has() && obj >= inc_.value() && src != CandidateSource::kLp;
  };
  // strictly better than the external cutoff, beyond round-off in the objective
  const double ext = inc_.externalCutoff();
  const auto beyond_cutoff = [&] {
    return obj >= ext - kExternalCutoffRelTol * std::max(1.0, std::abs(ext));
  };
  if (worse_than_incumbent() || beyond_cutoff()) return false;
  if (ctx_.has_continuous && (!inc_.has() || obj < inc_.value()) &&
      !modelFeasible(x, kStrictFeasibilityScale)) {
    // Feasible only within the tolerance (typically: integers rounded from
    // x_j = 1 - 1e-7 with large coefficients, continuous columns unchanged),
    // so the objective may be better than any exactly feasible point's. The
    // continuous columns from the LP with the integers fixed give an honest
    // point and objective (mas76: 40004.959 instead of the optimum 40005.054).
    if (auto y = polishedFeasible(x)) {
      x = std::move(*y);
      obj_model = ctx_.orig.objectiveValue(x);
      obj = ctx_.sense * obj_model;
      if (worse_than_incumbent() || beyond_cutoff()) return false;
    }
  }
  if (!handlersAccept(x, obj_model, src, depth, local_out, rows_added)) return false;
  if (!inc_.has() || obj < inc_.value()) {
    inc_.set(std::move(x), obj);
    if (on_incumbent_)
      on_incumbent_(src == CandidateSource::kLp ? 'L' : src == CandidateSource::kUser ? 'U' : 'H');
  }
  return true;
}

bool PrimalHeuristics::handlersAccept(const std::vector<double>& x, double obj_model, CandidateSource src,
                                      int depth, RowList* local_out, bool* rows_added) {
  for (ConstraintHandler* h : ctx_.handlers) {
    CheckContext cctx{x, obj_model, src, depth, ctx_.term};
    std::vector<ConstraintRow> rows = h->check(cctx);
    if (rows.empty()) continue;
    bool violated = false;
    for (ConstraintRow& r : rows) {
      const double act = ctx_.handlerRowActivity(*h, r, x, "row");
      if (act < r.lower - ctx_.rowTol(r.lower) || act > r.upper + ctx_.rowTol(r.upper)) violated = true;
      if (r.scope == RowScope::kLocal && local_out)
        local_out->push_back(r);
      else
        lp_.addGlobalRow(r);
      ++ctx_.stats.lazy_rows_added;
      if (rows_added) *rows_added = true;
    }
    if (!violated)
      throw ModelError(fmt::format(
          "constraint handler '{}' rejected a candidate but none of its {} rows is violated by it", h->name(),
          rows.size()));
    return false;  // one rejecting handler is enough
  }
  return true;
}

std::uint64_t PrimalHeuristics::integerHash(const std::vector<double>& x) const {
  std::uint64_t h = 1469598103934665603ULL;
  for (int j = 0; j < ctx_.n; ++j) {
    if (!ctx_.is_int[j]) continue;
    const auto v = static_cast<std::int64_t>(x[j]);
    h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 1099511628211ULL;
  }
  return h;
}

std::optional<std::vector<double>> PrimalHeuristics::polish(const std::vector<double>& x) {
  const int n = ctx_.n;
  const Basis b0 = lp_.basis();
  const std::vector<double> lb0 = lp_.lower(), ub0 = lp_.upper();
  std::vector<double> lb = ctx_.glb, ub = ctx_.gub;
  for (int j = 0; j < n; ++j)
    if (ctx_.is_int[j]) {
      const double v = std::clamp(std::round(x[j]), ctx_.glb[j], ctx_.gub[j]);
      lb[j] = ub[j] = v;
    }
  const int saved_local = lp_.numLocal();
  auto saved_rows = lp_.localRows();
  lp_.removeLocalRows();  // local rows of the current node do not bind a global candidate
  lp_.setBounds(lb, ub);
  LpResult r;
  {
    const LpRelaxation::IterationLimit limit(
        lp_,
        std::max<std::int64_t>(kPolishMinIterations, 2 * (n + static_cast<std::int64_t>(lp_.rows().size()))));
    r = lp_.solve();
  }
  ctx_.stats.lp_iterations += r.iterations;
  polish_iterations_ += r.iterations;
  lp_.setBounds(lb0, ub0);
  if (saved_local > 0) lp_.installLocalRows(saved_rows);
  lp_.resetBasis(b0);
  if (r.status != LpStatus::kOptimal) return std::nullopt;
  return r.solution.x;
}

// =====================================================================
// heuristics
// =====================================================================

void PrimalHeuristics::rounding(const std::vector<double>& x, int depth) {
  const double tol = ctx_.opt.integrality_tol;
  std::vector<double> y = x;
  for (int j = 0; j < ctx_.n; ++j) {
    if (!ctx_.is_int[j]) continue;
    const double f = y[j] - std::floor(y[j]);
    if (f <= tol || f >= 1 - tol) {
      y[j] = std::round(y[j]);
      continue;
    }
    if (ctx_.down_locks[j] == 0)
      y[j] = std::floor(y[j]);
    else if (ctx_.up_locks[j] == 0)
      y[j] = std::ceil(y[j]);
    else
      y[j] = std::round(y[j]);
  }
  const double obj = ctx_.sense * ctx_.orig.objectiveValue(y);
  if (inc_.has() && obj >= inc_.value()) return;
  tryCandidate(std::move(y), CandidateSource::kHeuristic, depth, nullptr, nullptr);
}

void PrimalHeuristics::dives(const LpResult& r, int depth, bool root) {
  static constexpr DiveRule kRotation[] = {DiveRule::kFractional, DiveRule::kCoefficient,
                                           DiveRule::kVectorLength, DiveRule::kGuided, DiveRule::kPseudoCost};
  if (root) {
    for (DiveRule rule : {DiveRule::kFractional, DiveRule::kCoefficient, DiveRule::kVectorLength}) {
      dive(r, depth, rule);
      if (r.objective >= inc_.cutoff()) return;
    }
    return;
  }
  DiveRule rule = kRotation[dive_count_++ % std::size(kRotation)];
  if (rule == DiveRule::kGuided && !inc_.has()) rule = kRotation[dive_count_++ % std::size(kRotation)];
  dive(r, depth, rule);
}

void PrimalHeuristics::dive(const LpResult& r0, int depth, DiveRule rule) {
  const int n = ctx_.n;
  const MipSolver::Options& opt = ctx_.opt;
  const Basis b0 = lp_.basis();
  const std::vector<double> lb0 = lp_.lower(), ub0 = lp_.upper();
  std::vector<double> lb = lb0, ub = ub0;
  std::int64_t iters = 0;
  std::vector<double> psc_down, psc_up;
  if (rule == DiveRule::kPseudoCost) {
    psc_down.resize(static_cast<std::size_t>(n));
    psc_up.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
      psc_down[j] = psc_.value(j, -1);
      psc_up[j] = psc_.value(j, +1);
    }
  }
  {
    const LpRelaxation::IterationLimit limit(lp_, opt.diving_max_lp_iterations);
    LpResult r = r0;
    for (int step = 0; step < 2 * n + kDiveStepSlack && r.status == LpStatus::kOptimal; ++step) {
      if (iters > opt.diving_max_lp_iterations || ctx_.stop()) break;
      if (r.objective >= inc_.cutoff()) break;
      const std::vector<double>& x = r.solution.x;
      const DiveInputs in{x,
                          ctx_.is_int,
                          ctx_.down_locks,
                          ctx_.up_locks,
                          ctx_.work.cost,
                          ctx_.col_length,
                          inc_.has() ? &inc_.x() : nullptr,
                          &psc_down,
                          &psc_up,
                          opt.integrality_tol};
      const DiveChoice choice = chooseDive(rule, in);
      const int best = choice.col;
      if (best < 0) {
        bool added = false;
        tryCandidate(x, CandidateSource::kHeuristic, depth, nullptr, &added);
        if (!added) break;
        // lazy rows were added: continue diving with them (solveNode counts the
        // iterations in the statistics, and so does the dive's total below)
        r = lp_.solveNode();
        iters += r.iterations;
        continue;
      }
      const double v = x[best];
      const bool down = !choice.up;
      if (down)
        ub[best] = std::floor(v);
      else
        lb[best] = std::ceil(v);
      lp_.setBounds(lb, ub);
      r = lp_.solve();
      iters += r.iterations;
      if (r.status == LpStatus::kInfeasible) {  // flip once
        if (down) {
          ub[best] = ub0[best];
          lb[best] = std::ceil(v);
        } else {
          lb[best] = lb0[best];
          ub[best] = std::floor(v);
        }
        lp_.setBounds(lb, ub);
        r = lp_.solve();
        iters += r.iterations;
      }
    }
  }
  ctx_.stats.lp_iterations += iters;
  lp_.setBounds(lb0, ub0);
  lp_.resetBasis(b0);
}

void PrimalHeuristics::subMips(const LpResult& r, int depth, bool root) {
  const MipSolver::Options& opt = ctx_.opt;
  if (root && opt.rens) runSubMip(false, r, depth);
  if (opt.rins_frequency >= 0 && inc_.has() && (root || ctx_.stats.nodes >= next_rins_node_)) {
    const double before = inc_.value();
    runSubMip(true, r, depth);
    // the interval doubles after each RINS that found nothing better (up to a cap), and resets on success
    rins_backoff_ = inc_.value() < before ? 1 : std::min(kMaxRinsBackoff, 2 * rins_backoff_);
    next_rins_node_ =
        ctx_.stats.nodes + static_cast<std::int64_t>(std::max(1, opt.rins_frequency)) * rins_backoff_;
  }
}

void PrimalHeuristics::runSubMip(bool rins, const LpResult& r, int depth) {
  const MipSolver::Options& opt = ctx_.opt;
  const int n = ctx_.n;
  const std::vector<char>& is_int = ctx_.is_int;
  const std::vector<double>& x = r.solution.x;
  const bool have_dj = r.solution.col_dual.size() == static_cast<std::size_t>(n);
  const auto num_int = std::count(is_int.begin(), is_int.end(), char{1});
  // narrow restriction first, then (when it is proven to hold nothing better) the wide one
  for (int wide = 0; wide < (have_dj ? 2 : 1); ++wide) {
    if (ctx_.stop()) return;
    const double other = static_cast<double>(ctx_.stats.lp_iterations - sub_iterations_);
    if (static_cast<double>(sub_iterations_) > opt.sub_mip_effort * other + kSubMipStartBudget) return;
    std::vector<double> lb = ctx_.glb, ub = ctx_.gub;
    const std::vector<double>* dj = wide ? &r.solution.col_dual : nullptr;
    const int fixed = rins ? rinsBounds(x, inc_.x(), is_int, lb, ub, opt.integrality_tol, dj)
                           : rensBounds(x, is_int, lb, ub, opt.integrality_tol, dj);
    if (static_cast<double>(fixed) < opt.sub_mip_min_fixed * static_cast<double>(num_int)) return;
    // continuous columns count too: a restriction that leaves most of the LP is about as slow as the problem
    int free_cols = 0;
    for (int j = 0; j < n; ++j) free_cols += lb[j] < ub[j] ? 1 : 0;
    if (static_cast<double>(free_cols) > (1.0 - opt.sub_mip_min_fixed) * static_cast<double>(n)) return;
    if (fixed == num_int && !ctx_.has_continuous) return;  // a single point: rounding already tried it
    // the same restriction (fixings and bounds of the integer columns) is solved once
    std::uint64_t h = rins ? 0x52494e53ULL : 0x52454e53ULL;
    for (int j = 0; j < n; ++j) {
      if (!is_int[j] || (lb[j] == ctx_.glb[j] && ub[j] == ctx_.gub[j])) continue;
      h ^= static_cast<std::uint64_t>(j) * 0x9e3779b97f4a7c15ULL +
           static_cast<std::uint64_t>(static_cast<std::int64_t>(lb[j])) +
           (static_cast<std::uint64_t>(static_cast<std::int64_t>(ub[j])) << 20) + (h << 6) + (h >> 2);
      h *= 1099511628211ULL;
    }
    if (!sub_mip_tried_.insert(h).second) continue;
    std::vector<RowRef> rows;
    const std::size_t g = lp_.numGlobal();
    rows.reserve(g);
    for (std::size_t i = 0; i < g; ++i)
      rows.push_back({&lp_.rows()[i].row, lp_.rows()[i].lower, lp_.rows()[i].upper});
    const SubModel sub = buildSubModel(ctx_.work.cost, ctx_.work.offset, is_int, lb, ub, rows,
                                       !ctx_.handlers.empty(), opt.feasibility_tol);
    MipResult s;
    if (sub.infeasible) {
      s.status = MipStatus::kInfeasible;
    } else {
      s = solveSubMip(sub, opt, ctx_.handlers, opt.sub_mip_node_limit, ctx_.term, inc_.cutoff(), lp_.basis());
      ctx_.stats.lp_iterations += s.lp_iterations;
      sub_iterations_ += s.lp_iterations;
    }
    if (s.has_solution || depth == 0)
      ctx_.log(fmt::format(
          "  {}{}: {} of {} integer columns fixed, sub-MIP {} columns, {} nodes, {}{}",
          rins ? "rins" : "rens", wide ? " (wide)" : "", fixed, num_int, sub.model.numCols(), s.nodes,
          duet::toString(s.status),
          s.has_solution ? fmt::format(", objective {:.9g}", ctx_.toModel(s.objective)) : std::string()));
    if (s.has_solution) tryCandidate(sub.expand(s.x), CandidateSource::kHeuristic, depth, nullptr, nullptr);
    if (s.status != MipStatus::kInfeasible) return;
  }
}

}  // namespace duet::milp::mip
