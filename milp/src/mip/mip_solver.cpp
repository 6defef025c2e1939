// duet — branch-and-cut search (see duet/milp/mip_solver.h and docs/milp-engine.md).
//
// The search orchestrates its parts: the LP relaxation (lp_relaxation.h), the
// cutting planes (cut_pool.h), branching and pseudo-costs (branching.h), the
// incumbent and the primal heuristics (incumbent.h, primal_heuristics.h) and
// the open nodes with node selection and plunging (node_queue.h).
#include "duet/milp/mip_solver.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "duet/milp/errors.h"
#include "mip/branching.h"
#include "mip/cut_pool.h"
#include "mip/incumbent.h"
#include "mip/lp_relaxation.h"
#include "mip/node_queue.h"
#include "mip/presolve.h"
#include "mip/primal_heuristics.h"
#include "mip/probing.h"
#include "mip/search_types.h"

namespace duet::milp {

namespace mip {

double SearchContext::handlerRowActivity(const ConstraintHandler& h, const ConstraintRow& r,
                                         const std::vector<double>& x, const char* what) const {
  if (r.cols.size() != r.values.size())
    throw ModelError(fmt::format("constraint handler '{}': {} with {} columns and {} values", h.name(), what,
                                 r.cols.size(), r.values.size()));
  double act = 0.0;
  for (std::size_t e = 0; e < r.cols.size(); ++e) {
    if (r.cols[e] < 0 || r.cols[e] >= n)
      throw ModelError(
          fmt::format("constraint handler '{}': column {} out of range [0, {})", h.name(), r.cols[e], n));
    act += r.values[e] * x[r.cols[e]];
  }
  return act;
}

}  // namespace mip

namespace {

using mip::BoundChange;
using mip::Node;
using mip::RowList;

/// An integral node-LP point is re-checked at most this many times after the
/// handlers added rows for it (then the node is given up: numerical_error).
constexpr int kMaxCheckLoops = 10000;
/// Cut rounds at a node stop after this many rounds in a row without a
/// relative bound gain of Options::root_stall_improvement.
constexpr int kCutStallRounds = 3;
/// Reduced-cost fixing: reduced costs of at most this magnitude fix nothing.
constexpr double kMinFixingReducedCost = 1e-7;
/// Reduced-cost fixing: floor((cutoff - z) / d + this) for round-off in the division.
constexpr double kFixingRoundOff = 1e-6;

class Search {
 public:
  Search(const MipSolver::Options& opt, const std::vector<ConstraintHandler*>& handlers, const LpModel& model)
      : ctx_(opt, handlers, model),
        lp_(ctx_),
        cuts_(ctx_, lp_),
        brancher_(ctx_, lp_),
        inc_(opt),
        heur_(ctx_, lp_, inc_, brancher_.pseudoCosts(), [this](char tag) { logLine(tag, true); }),
        queue_(opt) {}

  MipResult run();

 private:
  enum class NodeOutcome { kPruned, kBranched, kStopped, kUnbounded };
  /// Per-node state of processNode's solve / cut / heuristic loop.
  struct NodeLoop {
    int rounds = 0;
    int max_rounds = 0;
    int check_loops = 0;
    int stall = 0;
    double last_obj = -kInf;
    bool pc_updated = false;
    bool counted = false;
    bool heuristics_done = false;
    bool root_cuts_pending = false;  ///< root cuts added since the last cleanup
  };

  // ---------- set-up ----------
  void validateOptions() const;
  void buildWork();
  /// Presolve and integer bound rounding; false when the model is infeasible.
  bool presolveAndRoundBounds();
  /// Probing on the binaries: fixings into the global bounds, implied bounds
  /// for the cut pool; false when the model is infeasible.
  bool probe();
  /// Objective integrality, rows over integer columns, locks, column lengths.
  void analyseColumns();
  void loadLp();

  // ---------- nodes ----------
  NodeOutcome processNode(Node& node, bool warm_continue, std::vector<Node>& children);
  /// Node bounds, local rows and start basis into the LP; false when the bounds cross.
  bool loadNode(const Node& node, bool warm_continue);
  /// The node LP could not be solved: split the widest integer domain, or give up on the node.
  NodeOutcome splitUnsolved(const Node& node, std::vector<Node>& children);
  /// The node LP point is integral: the candidate check; true when rows were
  /// added and the node must be re-solved.
  bool integralPoint(Node& node, const LpResult& r, NodeLoop& loop);
  /// A cut round when the node still has rounds; true when rows were added.
  bool cutRound(Node& node, const LpResult& r, NodeLoop& loop);
  /// The node's heuristics (once); false when the node is pruned afterwards,
  /// *resolve true when rows were added.
  bool nodeHeuristics(const Node& node, const LpResult& r, bool* resolve);
  void reducedCostFixing(const LpResult& r, bool global, Node* node);
  /// Reduced-cost fixing at the node and its bounds into the LP.
  void applyReducedCostFixing(Node& node, const LpResult& r);
  void makeChildren(const Node& node, const LpResult& r, const mip::Brancher::Decision& d,
                    std::vector<Node>& children);
  /// Parent changes plus one, each column at most once with its tightest
  /// bounds, columns at their global bounds left out.
  std::vector<BoundChange> childChanges(const std::vector<BoundChange>& parent, const BoundChange& extra);

  // ---------- search ----------
  /// The tree after the root; returns the final status.
  MipStatus treeSearch(NodeOutcome root_outcome, std::vector<Node>& children);
  /// time_limit or interrupted, after the termination (or an LP) said stop.
  MipStatus stopStatus() const {
    return ctx_.term.reason() == StopReason::kInterrupted ? MipStatus::kInterrupted : MipStatus::kTimeLimit;
  }
  double bestBound(double current) const;
  MipResult finish(MipStatus st);
  void logHeader();
  void logLine(char tag, bool force);

  mip::SearchContext ctx_;
  mip::LpRelaxation lp_;
  mip::CutPool cuts_;
  mip::Brancher brancher_;
  mip::Incumbent inc_;
  mip::PrimalHeuristics heur_;
  mip::NodeQueue queue_;

  std::vector<double> implied_lb_, implied_ub_;   ///< presolve's implied bounds (for the cut pool)
  std::vector<mip::ImpliedBound> probed_bounds_;  ///< probing's implied bounds (for the cut pool)
  std::vector<int> change_pos_;                   ///< scratch of childChanges, -1 everywhere between calls
  double unresolved_bound_ = kInf;  ///< smallest LP bound of a node given up for numerical reasons
  double last_log_ = -1e30;
  double current_bound_ = -kInf;
  bool incomplete_ = false;
};

// =====================================================================
// set-up
// =====================================================================

void Search::validateOptions() const {
  const MipSolver::Options& opt = ctx_.opt;
  ctx_.orig.validate();
  if (!opt.start_solution.empty() && static_cast<int>(opt.start_solution.size()) != ctx_.orig.numCols())
    throw ModelError(fmt::format("MipSolver::Options::start_solution has {} values, the model has {} columns",
                                 opt.start_solution.size(), ctx_.orig.numCols()));
  if (opt.time_limit_s < 0 || opt.node_limit < 0 || opt.relative_gap < 0 || opt.absolute_gap < 0)
    throw ModelError(
        "MipSolver::Options: time_limit_s, node_limit, relative_gap and absolute_gap must be >= 0");
}

void Search::buildWork() {
  LpModel& work = ctx_.work;
  work = ctx_.orig;
  ctx_.sense = ctx_.orig.sense == ObjSense::kMaximize ? -1.0 : 1.0;
  if (ctx_.sense < 0) {
    for (double& c : work.cost) c = -c;
    work.offset = -work.offset;
    work.sense = ObjSense::kMinimize;
  }
  const int n = work.numCols();
  ctx_.n = n;
  if (work.is_integer.size() != static_cast<std::size_t>(n))
    work.is_integer.assign(static_cast<std::size_t>(n), 0);
  ctx_.is_int = work.is_integer;
  ctx_.has_continuous = std::find(ctx_.is_int.begin(), ctx_.is_int.end(), char{0}) != ctx_.is_int.end();
}

bool Search::presolveAndRoundBounds() {
  LpModel& work = ctx_.work;
  if (ctx_.opt.presolve) {
    const mip::PresolveStats ps =
        mip::presolveMip(work, ctx_.opt.feasibility_tol, &implied_lb_, &implied_ub_);
    ctx_.stats.presolve_removed_rows = ps.removed_rows;
    ctx_.stats.presolve_tightened_bounds = ps.tightened_bounds;
    if (ps.infeasible && ctx_.handlers.empty()) ctx_.log("presolve: infeasible");
    if (ps.infeasible) return false;
    ctx_.log(fmt::format(
        "presolve: {} rows removed, {} bounds and {} coefficients tightened, {} implied continuous "
        "bounds kept",
        ps.removed_rows, ps.tightened_bounds, ps.tightened_coefficients, ps.applied_continuous_bounds));
  }
  std::vector<double>& glb = ctx_.glb;
  std::vector<double>& gub = ctx_.gub;
  glb = work.col_lower;
  gub = work.col_upper;
  for (int j = 0; j < ctx_.n; ++j)
    if (ctx_.is_int[j]) {
      if (std::isfinite(glb[j])) glb[j] = std::ceil(glb[j] - mip::kBoundRounding);
      if (std::isfinite(gub[j])) gub[j] = std::floor(gub[j] + mip::kBoundRounding);
      if (glb[j] > gub[j]) return false;
    }
  work.col_lower = glb;
  work.col_upper = gub;
  if (implied_lb_.size() != glb.size()) implied_lb_ = glb;
  if (implied_ub_.size() != gub.size()) implied_ub_ = gub;
  return true;
}

bool Search::probe() {
  if (!ctx_.opt.probing) return true;
  mip::ProbingOptions po;
  po.feasibility_tol = ctx_.opt.feasibility_tol;
  const double t0 = ctx_.elapsed();
  mip::ProbingResult pr = mip::probeBinaries(ctx_.work, ctx_.glb, ctx_.gub, ctx_.is_int, po, ctx_.term);
  ctx_.log(fmt::format("probing: {} binaries, {} fixed, {} implied bounds, {:.2f} s{}", pr.probed,
                       pr.fixed_to_zero.size() + pr.fixed_to_one.size(), pr.implied.size(),
                       ctx_.elapsed() - t0, pr.infeasible ? ", infeasible" : ""));
  if (pr.infeasible) return false;
  for (int j : pr.fixed_to_zero) ctx_.glb[j] = ctx_.gub[j] = 0.0;
  for (int j : pr.fixed_to_one) ctx_.glb[j] = ctx_.gub[j] = 1.0;
  ctx_.work.col_lower = ctx_.glb;
  ctx_.work.col_upper = ctx_.gub;
  for (int j : pr.fixed_to_zero) implied_lb_[j] = implied_ub_[j] = 0.0;
  for (int j : pr.fixed_to_one) implied_lb_[j] = implied_ub_[j] = 1.0;
  probed_bounds_ = std::move(pr.implied);
  return true;
}

void Search::analyseColumns() {
  const LpModel& work = ctx_.work;
  const LpModel& orig = ctx_.orig;
  const int n = ctx_.n;
  bool integral = true;
  for (int j = 0; j < n; ++j) {
    const double c = work.cost[j];
    if (c == 0.0) continue;
    if (!ctx_.is_int[j] || c != std::round(c)) {
      integral = false;
      break;
    }
  }
  if (work.offset != std::round(work.offset)) integral = false;
  inc_.setObjectiveIntegral(integral);
  ctx_.row_pure_int.assign(static_cast<std::size_t>(orig.numRows()), 1);
  for (int j = 0; j < n; ++j)
    if (!ctx_.is_int[j])
      for (int e = orig.a.start[j]; e < orig.a.start[j + 1]; ++e) ctx_.row_pure_int[orig.a.index[e]] = 0;
  // locks
  ctx_.up_locks.assign(static_cast<std::size_t>(n), 0);
  ctx_.down_locks.assign(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j)
    for (int e = orig.a.start[j]; e < orig.a.start[j + 1]; ++e) {
      const int i = orig.a.index[e];
      const double a = orig.a.value[e];
      const bool has_up = std::isfinite(orig.row_upper[i]), has_lo = std::isfinite(orig.row_lower[i]);
      if ((a > 0 && has_up) || (a < 0 && has_lo)) ++ctx_.up_locks[j];
      if ((a > 0 && has_lo) || (a < 0 && has_up)) ++ctx_.down_locks[j];
    }
  ctx_.col_length.assign(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) ctx_.col_length[j] = work.a.start[j + 1] - work.a.start[j];
  brancher_.init(n);
}

void Search::loadLp() {
  const Basis& sb = ctx_.opt.start_basis;
  const bool use_start = sb.col_status.size() == static_cast<std::size_t>(ctx_.n) &&
                         sb.row_status.size() == static_cast<std::size_t>(ctx_.work.numRows()) &&
                         ctx_.stats.presolve_removed_rows == 0;
  lp_.load(use_start ? &sb : nullptr);
  cuts_.init(implied_lb_, implied_ub_, std::move(probed_bounds_));
}

// =====================================================================
// node processing
// =====================================================================

bool Search::loadNode(const Node& node, bool warm_continue) {
  std::vector<double> lb = ctx_.glb, ub = ctx_.gub;
  for (const BoundChange& c : node.changes) {
    lb[c.col] = std::max(lb[c.col], c.lower);
    ub[c.col] = std::min(ub[c.col], c.upper);
  }
  for (int j = 0; j < ctx_.n; ++j)
    if (lb[j] > ub[j]) return false;
  lp_.installLocalRows(node.local_rows);
  lp_.setBounds(lb, ub);
  if (!warm_continue && node.basis) lp_.restoreBasis(*node.basis);
  return true;
}

Search::NodeOutcome Search::splitUnsolved(const Node& node, std::vector<Node>& children) {
  const std::vector<double>& lb = lp_.lower();
  const std::vector<double>& ub = lp_.upper();
  int best = -1;
  double width = 0.0;
  for (int j = 0; j < ctx_.n; ++j)
    if (ctx_.is_int[j] && ub[j] - lb[j] > width) {
      width = ub[j] - lb[j];
      best = j;
    }
  if (best < 0 || !std::isfinite(width)) {
    incomplete_ = true;
    return NodeOutcome::kPruned;
  }
  const double mid = std::floor(lb[best] + width / 2.0);
  for (int k = 0; k < 2; ++k) {
    Node c;
    c.id = queue_.newId();
    c.depth = node.depth + 1;
    c.bound = node.bound;
    c.changes = node.changes;
    c.changes.push_back(k == 0 ? BoundChange{best, lb[best], mid} : BoundChange{best, mid + 1, ub[best]});
    c.local_rows = node.local_rows;
    c.basis = node.basis;
    children.push_back(std::move(c));
  }
  return NodeOutcome::kBranched;
}

bool Search::integralPoint(Node& node, const LpResult& r, NodeLoop& loop) {
  RowList local_new;
  bool added = false;
  // integer columns just outside their bounds (LP tolerance) are taken at the bound
  std::vector<double> x = r.solution.x;
  for (int j = 0; j < ctx_.n; ++j)
    if (ctx_.is_int[j]) x[j] = std::clamp(x[j], lp_.lower()[j], lp_.upper()[j]);
  heur_.tryCandidate(x, CandidateSource::kLp, node.depth, &local_new, &added);
  if (!local_new.empty()) {
    auto rows_copy = std::make_shared<RowList>(node.local_rows ? *node.local_rows : RowList{});
    rows_copy->insert(rows_copy->end(), local_new.begin(), local_new.end());
    node.local_rows = rows_copy;
    lp_.installLocalRows(node.local_rows);
    added = true;
  }
  if (added) {
    if (++loop.check_loops <= kMaxCheckLoops) return true;  // re-solve the node with the lazy rows
    incomplete_ = true;
    return false;
  }
  // integral and accepted (or numerically unusable): nothing left below this node
  const double ext = inc_.externalCutoff();
  if ((!inc_.has() || r.objective < inc_.value() - inc_.gapTol(inc_.value())) &&
      (!std::isfinite(ext) || r.objective < ext - inc_.gapTol(ext))) {
    // the integral LP point failed the model check at tolerance (and its
    // polished version too): the node's bound stays in the result
    unresolved_bound_ = std::min(unresolved_bound_, r.objective);
  }
  return false;
}

bool Search::cutRound(Node& node, const LpResult& r, NodeLoop& loop) {
  if (loop.rounds >= loop.max_rounds) return false;
  const bool improving =
      r.objective > loop.last_obj + ctx_.opt.root_stall_improvement * std::max(1.0, std::abs(r.objective));
  loop.stall = improving ? 0 : loop.stall + 1;
  if (loop.stall >= kCutStallRounds) return false;
  loop.last_obj = r.objective;
  const mip::CutPool::RoundResult round = cuts_.round(r, node, loop.rounds);
  if (round.root_cuts) loop.root_cuts_pending = true;
  ++loop.rounds;
  return round.added > 0;
}

bool Search::nodeHeuristics(const Node& node, const LpResult& r, bool* resolve) {
  const MipSolver::Options& opt = ctx_.opt;
  const bool root = node.depth == 0;
  const std::size_t rows_before = lp_.rows().size();
  if (opt.rounding_heuristic) heur_.rounding(r.solution.x, node.depth);
  if (opt.diving_frequency >= 0 &&
      (root || (opt.diving_frequency > 0 && ctx_.stats.nodes % opt.diving_frequency == 0)))
    heur_.dives(r, node.depth, root);
  heur_.subMips(r, node.depth, root);
  if (r.objective >= inc_.cutoff()) return false;
  // rows added by the handlers during the heuristics: re-solve with them
  *resolve = lp_.rows().size() != rows_before;
  return true;
}

void Search::reducedCostFixing(const LpResult& r, bool global, Node* node) {
  const double cutoff = inc_.cutoff();
  if (!std::isfinite(cutoff)) return;
  const double gap = cutoff - r.objective;
  if (!(gap >= 0) || !std::isfinite(gap)) return;
  const int n = ctx_.n;
  const auto& d = r.solution.col_dual;
  const auto& st = r.solution.basis.col_status;
  if (d.size() != static_cast<std::size_t>(n) || st.size() != static_cast<std::size_t>(n)) return;
  const std::vector<double>& lb = lp_.lower();
  const std::vector<double>& ub = lp_.upper();
  for (int j = 0; j < n; ++j) {
    if (!ctx_.is_int[j] || lb[j] == ub[j]) continue;
    double nl = lb[j], nu = ub[j];
    if (st[j] == VarStatus::kAtLower && d[j] > kMinFixingReducedCost && std::isfinite(lb[j])) {
      const double u = lb[j] + std::floor(gap / d[j] + kFixingRoundOff);
      if (u < nu) nu = u;
    } else if (st[j] == VarStatus::kAtUpper && d[j] < -kMinFixingReducedCost && std::isfinite(ub[j])) {
      const double l = ub[j] - std::floor(gap / -d[j] + kFixingRoundOff);
      if (l > nl) nl = l;
    } else {
      continue;
    }
    if (nl == lb[j] && nu == ub[j]) continue;
    if (global) {
      ctx_.glb[j] = std::max(ctx_.glb[j], nl);
      ctx_.gub[j] = std::min(ctx_.gub[j], nu);
      ++ctx_.stats.presolve_tightened_bounds;
    } else if (node) {
      node->changes.push_back({j, nl, nu});
    }
  }
}

void Search::applyReducedCostFixing(Node& node, const LpResult& r) {
  if (!std::isfinite(inc_.cutoff())) return;
  const bool root = node.depth == 0;
  const std::size_t before = node.changes.size();
  reducedCostFixing(r, root, &node);
  if (root) {
    std::vector<double> nlb = ctx_.glb, nub = ctx_.gub;
    for (const BoundChange& c : node.changes) {
      nlb[c.col] = std::max(nlb[c.col], c.lower);
      nub[c.col] = std::min(nub[c.col], c.upper);
    }
    lp_.setBounds(nlb, nub);
  } else if (node.changes.size() != before) {
    std::vector<double> nlb = lp_.lower(), nub = lp_.upper();
    for (std::size_t k = before; k < node.changes.size(); ++k) {
      const auto& c = node.changes[k];
      nlb[c.col] = std::max(nlb[c.col], c.lower);
      nub[c.col] = std::min(nub[c.col], c.upper);
    }
    lp_.setBounds(nlb, nub);
  }
}

std::vector<BoundChange> Search::childChanges(const std::vector<BoundChange>& parent,
                                              const BoundChange& extra) {
  if (change_pos_.size() != static_cast<std::size_t>(ctx_.n))
    change_pos_.assign(static_cast<std::size_t>(ctx_.n), -1);
  std::vector<BoundChange> out;
  out.reserve(parent.size() + 1);
  auto add = [&](const BoundChange& c) {
    int& p = change_pos_[c.col];
    if (p < 0) {
      p = static_cast<int>(out.size());
      out.push_back(c);
    } else {
      out[p].lower = std::max(out[p].lower, c.lower);
      out[p].upper = std::min(out[p].upper, c.upper);
    }
  };
  for (const BoundChange& c : parent) add(c);
  add(extra);
  std::size_t w = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    change_pos_[out[k].col] = -1;
    if (out[k].lower <= ctx_.glb[out[k].col] && out[k].upper >= ctx_.gub[out[k].col]) continue;
    out[w++] = out[k];
  }
  out.resize(w);
  return out;
}

void Search::makeChildren(const Node& node, const LpResult& r, const mip::Brancher::Decision& d,
                          std::vector<Node>& children) {
  const int j = d.col;
  // children start from this node's optimal basis (global rows only)
  Basis nb = r.solution.basis;
  const std::size_t g = lp_.numGlobal();
  if (nb.row_status.size() > g) nb.row_status.resize(g);
  auto basis = std::make_shared<const Basis>(std::move(nb));
  const double xv = r.solution.x[j];
  const double lb = lp_.lower()[j], ub = lp_.upper()[j];
  for (int k = 0; k < 2; ++k) {
    Node c;
    c.id = queue_.newId();
    c.depth = node.depth + 1;
    c.bound = std::max(node.bound, k == 0 ? d.down_bound : d.up_bound);
    c.changes = childChanges(node.changes,
                             k == 0 ? BoundChange{j, lb, std::floor(xv)} : BoundChange{j, std::ceil(xv), ub});
    c.local_rows = node.local_rows;
    c.basis = basis;
    c.branch_col = j;
    c.branch_dir = k == 0 ? -1 : 1;
    c.branch_frac = xv - std::floor(xv);
    c.parent_obj = r.objective;
    children.push_back(std::move(c));
  }
  // preferred child first: the direction with the smaller pseudo-cost increase
  if (!brancher_.downFirst(j, xv)) std::swap(children[0], children[1]);
}

// One node: its LP, re-solved after each change (lazy rows, cuts, fixings)
// until it is pruned or branched: solve -> [integral: check] -> cut rounds ->
// heuristics -> reduced-cost fixing -> branching.
Search::NodeOutcome Search::processNode(Node& node, bool warm_continue, std::vector<Node>& children) {
  children.clear();
  const bool root = node.depth == 0;
  if (!loadNode(node, warm_continue)) return NodeOutcome::kPruned;
  const MipSolver::Options& opt = ctx_.opt;
  NodeLoop loop;
  loop.max_rounds = root ? opt.root_cut_rounds
                         : ((opt.separation_frequency > 0 && node.depth % opt.separation_frequency == 0)
                                ? opt.node_cut_rounds
                                : 0);
  for (;;) {
    if (ctx_.stop()) return NodeOutcome::kStopped;
    const LpResult r = lp_.solveNode();
    if (r.status == LpStatus::kTimeLimit || r.status == LpStatus::kInterrupted) return NodeOutcome::kStopped;
    if (!loop.counted) {
      ++ctx_.stats.nodes;
      loop.counted = true;
    }
    if (r.status == LpStatus::kInfeasible) return NodeOutcome::kPruned;
    if (r.status == LpStatus::kUnbounded) return NodeOutcome::kUnbounded;
    if (r.status != LpStatus::kOptimal) return splitUnsolved(node, children);
    if (!loop.pc_updated) {
      brancher_.pseudoCosts().update(node, r.objective);
      loop.pc_updated = true;
    }
    node.bound = std::max(node.bound, r.objective);
    current_bound_ = node.bound;
    if (root)
      ctx_.stats.root_bound =
          ctx_.toModel(node.bound);  // best root LP bound (the cut cleanup may lower the LP)
    if (r.objective >= inc_.cutoff()) return NodeOutcome::kPruned;
    // an integer column a little outside its (node) bounds, within the LP's
    // tolerance, is not fractional: no branch would exclude its value
    std::vector<int> frac;
    for (int j = 0; j < ctx_.n; ++j) {
      if (!ctx_.is_int[j]) continue;
      const double v = std::clamp(r.solution.x[j], lp_.lower()[j], lp_.upper()[j]);
      if (std::abs(v - std::round(v)) > opt.integrality_tol) frac.push_back(j);
    }
    if (frac.empty()) {
      if (integralPoint(node, r, loop)) continue;
      return NodeOutcome::kPruned;
    }
    if (cutRound(node, r, loop)) continue;
    // the root's cut rounds are over (for now): the slack cuts leave the LP
    if (root && loop.root_cuts_pending) {
      loop.root_cuts_pending = false;
      if (cuts_.cleanupRootCuts(r) > 0) {
        loop.stall = kCutStallRounds;  // no new round at the same point (it would find the same cuts)
        continue;
      }
    }
    if (!loop.heuristics_done) {
      loop.heuristics_done = true;
      bool resolve = false;
      if (!nodeHeuristics(node, r, &resolve)) return NodeOutcome::kPruned;
      if (resolve) continue;
    }
    applyReducedCostFixing(node, r);
    const mip::Brancher::Decision d =
        brancher_.choose(node, r, frac, inc_.cutoff(), heur_.subMipIterations());
    if (d.infeasible) return NodeOutcome::kPruned;
    if (d.tightened) {
      std::vector<double> nlb = lp_.lower(), nub = lp_.upper();
      const auto& c = node.changes.back();
      nlb[c.col] = std::max(nlb[c.col], c.lower);
      nub[c.col] = std::min(nub[c.col], c.upper);
      lp_.setBounds(nlb, nub);
      continue;
    }
    makeChildren(node, r, d, children);
    return NodeOutcome::kBranched;
  }
}

// =====================================================================
// search
// =====================================================================

double Search::bestBound(double current) const {
  double b = std::min(current, unresolved_bound_);
  b = std::min(b, queue_.bestOpenBound());
  if (inc_.has()) b = std::min(b, inc_.value());
  return b;
}

MipResult Search::finish(MipStatus st) {
  MipResult& res = ctx_.stats;
  res.status = st;
  res.has_solution = inc_.has();
  if (inc_.has()) {
    res.x = inc_.x();
    res.objective = ctx_.toModel(inc_.value());
  } else {
    res.objective = ctx_.sense > 0 ? kInf : -kInf;
  }
  double bound;
  if (st == MipStatus::kOptimal)
    bound = inc_.has() ? std::min(inc_.value(), bestBound(current_bound_)) : kInf;
  else if (st == MipStatus::kInfeasible)
    bound = kInf;
  else if (st == MipStatus::kUnbounded)
    bound = -kInf;
  else
    bound = bestBound(current_bound_);
  if (st == MipStatus::kOptimal && queue_.empty()) bound = inc_.has() ? inc_.value() : kInf;
  res.bound = ctx_.toModel(bound);
  if (inc_.has() && std::isfinite(bound))
    res.gap = std::abs(inc_.value() - bound) / std::max(std::abs(inc_.value()), mip::kGapDenominatorFloor);
  else
    res.gap = kInf;
  if (inc_.has() && inc_.value() == bound) res.gap = 0.0;
  res.open_nodes = static_cast<std::int64_t>(queue_.size());
  res.time_s = ctx_.elapsed();
  if (ctx_.opt.log) {
    ctx_.log(fmt::format(
        "status {}: objective {}, bound {}, gap {:.4g}%, {} nodes, {} LP iterations, {} cuts, {} lazy rows, "
        "{:.2f} s",
        duet::toString(st), res.has_solution ? fmt::format("{:.12g}", res.objective) : std::string("-"),
        res.bound, 100.0 * res.gap, res.nodes, res.lp_iterations, res.cuts_added, res.lazy_rows_added,
        res.time_s));
  }
  return res;
}

MipStatus Search::treeSearch(NodeOutcome out, std::vector<Node>& children) {
  if (out == NodeOutcome::kBranched) queue_.startPlunge(children);
  while (queue_.hasWork()) {
    const bool stop = ctx_.stop();
    if (stop || ctx_.stats.nodes >= ctx_.opt.node_limit) {
      const MipStatus st = stop ? stopStatus() : MipStatus::kNodeLimit;
      queue_.parkPlungeChild();
      current_bound_ = kInf;
      return st;
    }
    // gap reached?
    if (inc_.has() && inc_.value() - bestBound(queue_.plungeChildBound()) <= inc_.gapTol(inc_.value())) {
      queue_.parkPlungeChild();
      break;
    }
    bool warm = false;
    Node node = queue_.take(inc_.has(), &warm);
    current_bound_ = node.bound;
    if (node.bound >= inc_.cutoff()) continue;
    out = processNode(node, warm, children);
    if (out == NodeOutcome::kUnbounded) return MipStatus::kUnbounded;
    if (out == NodeOutcome::kStopped) {
      queue_.push(std::move(node));
      return stopStatus();
    }
    logLine(' ', false);
    if (out == NodeOutcome::kBranched) queue_.addChildren(children, inc_.cutoff(), inc_.has());
    if (!queue_.hasPlungeChild()) current_bound_ = kInf;
  }
  current_bound_ = kInf;
  if (!inc_.has())
    return incomplete_ || std::isfinite(unresolved_bound_) ? MipStatus::kNumericalError
                                                           : MipStatus::kInfeasible;
  if (incomplete_ || inc_.value() - std::min(inc_.value(), unresolved_bound_) > inc_.gapTol(inc_.value()))
    return MipStatus::kNumericalError;
  return MipStatus::kOptimal;
}

MipResult Search::run() {
  validateOptions();
  buildWork();
  if (std::isfinite(ctx_.opt.objective_cutoff))
    inc_.setExternalCutoff(ctx_.sense * ctx_.opt.objective_cutoff);
  logHeader();
  if (!presolveAndRoundBounds()) return finish(MipStatus::kInfeasible);
  if (!probe()) return finish(MipStatus::kInfeasible);
  analyseColumns();
  loadLp();
  if (!ctx_.opt.start_solution.empty())
    heur_.tryCandidate(ctx_.opt.start_solution, CandidateSource::kUser, 0, nullptr, nullptr);

  Node root;
  root.id = queue_.newId();
  root.depth = 0;
  std::vector<Node> children;
  const NodeOutcome out = processNode(root, true, children);
  if (out == NodeOutcome::kUnbounded) return finish(MipStatus::kUnbounded);
  if (out == NodeOutcome::kStopped) return finish(stopStatus());
  logLine('R', true);
  return finish(treeSearch(out, children));
}

// =====================================================================
// log
// =====================================================================

void Search::logHeader() {
  const LpModel& orig = ctx_.orig;
  ctx_.log(fmt::format("duet milp: {} rows, {} columns ({} integer), {} nonzeros", orig.numRows(),
                       orig.numCols(), std::count(ctx_.is_int.begin(), ctx_.is_int.end(), char{1}),
                       orig.a.nonzeros()));
  ctx_.log(fmt::format("  {:1} {:>9} {:>9} {:>11} {:>16} {:>16} {:>9} {:>7} {:>7} {:>8}", "", "Nodes", "Open",
                       "LP iter", "Dual bound", "Incumbent", "Gap", "Cuts", "Lazy", "Time"));
}

void Search::logLine(char tag, bool force) {
  if (!ctx_.opt.log) return;
  const double t = ctx_.elapsed();
  if (!force && t - last_log_ < ctx_.opt.log_interval_s) return;
  last_log_ = t;
  const double bound = bestBound(current_bound_);
  const std::string inc =
      inc_.has() ? fmt::format("{:16.9g}", ctx_.toModel(inc_.value())) : fmt::format("{:>16}", "-");
  std::string gap = "-";
  if (inc_.has() && std::isfinite(bound)) {
    const double g =
        std::abs(inc_.value() - bound) / std::max(std::abs(inc_.value()), mip::kGapDenominatorFloor);
    gap = fmt::format("{:.2f}%", 100.0 * g);
  }
  const MipResult& res = ctx_.stats;
  ctx_.log(fmt::format("  {:1} {:>9} {:>9} {:>11} {:16.9g} {} {:>9} {:>7} {:>7} {:>7.1f}s", tag, res.nodes,
                       queue_.size(), res.lp_iterations, ctx_.toModel(bound), inc, gap, res.cuts_added,
                       res.lazy_rows_added, t));
}

}  // namespace

MipSolver::MipSolver() = default;
MipSolver::MipSolver(Options options) : options_(std::move(options)) {}

void MipSolver::addHandler(ConstraintHandler& handler) { handlers_.push_back(&handler); }

MipResult MipSolver::solve(const LpModel& model) {
  Search search(options_, handlers_, model);
  return search.run();
}

}  // namespace duet::milp
