// duet — branch-and-cut search (see duet/milp/mip_solver.h and docs/milp-engine.md).
#include "duet/milp/mip_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "duet/milp/errors.h"
#include "mip/cuts.h"
#include "mip/heuristics.h"
#include "mip/presolve.h"

namespace duet::milp {

std::string_view toString(MipStatus s) {
  switch (s) {
    case MipStatus::not_solved: return "not_solved";
    case MipStatus::optimal: return "optimal";
    case MipStatus::infeasible: return "infeasible";
    case MipStatus::unbounded: return "unbounded";
    case MipStatus::time_limit: return "time_limit";
    case MipStatus::node_limit: return "node_limit";
    case MipStatus::numerical_error: return "numerical_error";
    case MipStatus::interrupted: return "interrupted";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
using mip::Cut;
using mip::SparseRow;

enum class RowKind : std::uint8_t { model, cut, lazy };

struct LpRow {
  SparseRow row;
  double lower = -kInf;
  double upper = kInf;
  RowKind kind = RowKind::model;
  bool integral = false;  ///< integer coefficients on integer columns only
  int age = 0;
};

struct BoundChange {
  int col;
  double lower;
  double upper;
};

using RowList = std::vector<ConstraintRow>;

struct Node {
  std::int64_t id = 0;
  int depth = 0;
  double bound = -kInf;  ///< lower bound on the subtree (internal, minimisation)
  std::vector<BoundChange> changes;
  std::shared_ptr<const RowList> local_rows;
  std::shared_ptr<const Basis> basis;  ///< parent's final basis (global rows only)
  int branch_col = -1;
  int branch_dir = 0;  ///< -1 down, +1 up
  double branch_frac = 0.0;
  double parent_obj = 0.0;
};

struct NodeKey {
  double bound;
  std::int64_t id;
  bool operator<(const NodeKey& o) const { return bound < o.bound || (bound == o.bound && id < o.id); }
};

class Search {
 public:
  Search(const MipSolver::Options& opt, const std::vector<ConstraintHandler*>& handlers, const LpModel& model)
      : opt_(opt), handlers_(handlers), orig_(model), start_(Clock::now()) {}

  MipResult run();

 private:
  // ---------- helpers ----------
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool timeUp() const { return elapsed() >= opt_.time_limit_s; }
  double gapTol(double inc) const { return std::max(opt_.absolute_gap, opt_.relative_gap * std::abs(inc)); }
  double cutoff() const {
    if (!has_incumbent_) return ext_cutoff_;
    double d = gapTol(incumbent_obj_);
    if (objective_integral_) d = std::max(d, 1.0 - std::min(0.1, 1e-6 * std::max(1.0, std::abs(incumbent_obj_))));
    return std::min(ext_cutoff_, incumbent_obj_ - d);
  }
  double toModel(double internal) const { return sense_ * internal; }
  double rowTol(double b) const { return opt_.feasibility_tol * std::max(1.0, std::abs(b)); }

  void log(const std::string& s) const {
    if (opt_.log) opt_.log(s);
  }
  void logHeader();
  void logLine(char tag, bool force);

  // ---------- LP ----------
  void buildWork();
  int addLpRow(const SparseRow& r, double lo, double up, RowKind kind);
  bool rowIsIntegral(const SparseRow& r, double lo, double up) const;
  LpResult solveLp();
  void setLpBounds(const std::vector<double>& lb, const std::vector<double>& ub);
  void removeLocalRows();
  void installLocalRows(const std::shared_ptr<const RowList>& rows);
  void restoreBasis(const Basis& b);

  // ---------- candidates ----------
  /// Full check (model rows, bounds, integrality, handlers). Adds handler rows
  /// to the LP (global; local ones to `local_out` when given). Returns true
  /// when the candidate became the incumbent or was feasible.
  bool tryCandidate(std::vector<double> x, CandidateSource src, int depth, RowList* local_out, bool* rows_added);
  /// Rows and bounds within `scale` times the feasibility tolerance, integers exact.
  bool modelFeasible(const std::vector<double>& x, double scale = 1.0) const;
  /// The LP optimum over the continuous columns with the integer columns
  /// fixed at x's rounded values (the LP is restored afterwards).
  std::optional<std::vector<double>> polish(const std::vector<double>& x);
  /// r's activity at x; throws ModelError naming the handler when r is malformed
  /// (`what` is "row" for lazy rows, "cut" for separated ones).
  double handlerRowActivity(const ConstraintHandler& h, const ConstraintRow& r, const std::vector<double>& x,
                            const char* what) const;
  /// Hash of the integer part of x (x's integer entries are exact integers).
  std::uint64_t integerHash(const std::vector<double>& x) const;
  /// Parent changes plus one, each column at most once with its tightest
  /// bounds, columns at their global bounds left out.
  std::vector<BoundChange> childChanges(const std::vector<BoundChange>& parent, const BoundChange& extra);

  // ---------- nodes ----------
  enum class NodeOutcome { pruned, branched, stopped, unbounded };
  NodeOutcome processNode(Node& node, bool warm_continue, std::vector<Node>& children);
  int separate(const std::vector<double>& x, double obj, int depth, int round, bool root, Node* node);
  int gomoryCuts(const LpResult& r, std::vector<Cut>& out);
  void coverCuts(const std::vector<double>& x, std::vector<Cut>& out);
  void ageCuts(const LpResult& r);
  int cleanupRootCuts(const LpResult& r);
  /// Deletes rows (ascending indices, no local rows in the LP) from the LP and rows_.
  void deleteLpRows(const std::vector<int>& del);
  void reducedCostFixing(const LpResult& r, bool global, Node* node);
  void roundingHeuristic(const std::vector<double>& x, int depth);
  void divingHeuristic(const LpResult& r0, int depth, mip::DiveRule rule);
  /// The dives of a node: at the root one of each rule, in the tree the next
  /// rule of the rotation.
  void dives(const LpResult& r, int depth, bool root);
  /// RENS (root) and RINS (tree) on the LP point x of a node (heuristics.h).
  void subMipHeuristics(const LpResult& r, int depth, bool root);
  void runSubMip(bool rins, const LpResult& r, int depth);
  int chooseBranch(Node& node, const LpResult& r, const std::vector<int>& frac, bool& node_infeasible,
                   bool& tightened, double& down_bound, double& up_bound);
  void updatePseudoCost(const Node& node, double obj);
  double pseudoCost(int j, int dir) const;

  double bestBound(double current) const;
  int maxCutLength() const { return static_cast<int>(opt_.max_cut_density * n_) + 10; }

  const MipSolver::Options& opt_;
  const std::vector<ConstraintHandler*>& handlers_;
  const LpModel& orig_;
  Clock::time_point start_;

  LpModel work_;  ///< presolved, minimisation form
  double sense_ = 1.0;
  int n_ = 0;
  std::vector<char> is_int_;
  std::vector<double> glb_, gub_;  ///< global bounds
  /// Bounds implied by the rows (presolve), for bound substitution in c-MIR
  /// only: the LP keeps glb_ / gub_ (implied bounds make it more degenerate).
  std::vector<double> implied_lb_, implied_ub_;
  std::vector<double> cur_lb_, cur_ub_;  ///< bounds in the LP
  DualSimplex lp_;
  std::vector<LpRow> rows_;  ///< mirror of the LP rows
  int num_local_in_lp_ = 0;
  std::shared_ptr<const RowList> lp_local_rows_;
  bool objective_integral_ = false;
  bool has_continuous_ = false;
  std::vector<char> row_pure_int_;  ///< rows of the user's model over integer columns only
  std::int64_t sb_iterations_ = 0;  ///< simplex iterations spent in strong branching
  double unresolved_bound_ = kInf;  ///< smallest LP bound of a node given up for numerical reasons
  std::vector<int> up_locks_, down_locks_;
  std::vector<int> col_length_;  ///< model rows per column
  std::uint64_t dive_count_ = 0;  ///< dives in the tree (rotation of the rules)
  /// Integer assignments of heuristic candidates already polished (the
  /// polish LP is not repeated for them; bounded, cleared when full).
  std::unordered_set<std::uint64_t> polished_;
  // aggregated c-MIR: the model rows (row- and column-wise) and variable bounds
  std::vector<SparseRow> model_rows_;
  std::vector<double> model_lower_, model_upper_;
  std::vector<mip::VariableBound> vlb_, vub_;
  std::int64_t polish_iterations_ = 0;  ///< simplex iterations spent polishing heuristic points
  std::vector<int> change_pos_;  ///< scratch of childChanges, -1 everywhere between calls

  double ext_cutoff_ = kInf;  ///< Options::objective_cutoff, internal
  std::int64_t sub_iterations_ = 0;  ///< simplex iterations of the RENS / RINS sub-MIPs
  std::int64_t next_rins_node_ = 0;
  int rins_backoff_ = 1;
  std::unordered_set<std::uint64_t> sub_mip_tried_;  ///< restrictions already solved (hash of the fixings)

  bool has_incumbent_ = false;
  double incumbent_obj_ = kInf;  ///< internal
  std::vector<double> incumbent_;

  std::set<NodeKey> open_;
  std::unordered_map<std::int64_t, Node> nodes_;
  std::int64_t next_id_ = 0;

  std::vector<double> psc_sum_[2];
  std::vector<int> psc_cnt_[2];
  double psc_avg_sum_[2] = {0, 0};
  int psc_avg_cnt_[2] = {0, 0};

  MipResult res_;
  double last_log_ = -1e30;
  double current_bound_ = -kInf;
  bool incomplete_ = false;
  bool lp_state_changed_ = false;  ///< LP basis no longer the last node's final one
};

// =====================================================================
// LP management
// =====================================================================

bool Search::rowIsIntegral(const SparseRow& r, double lo, double up) const {
  for (std::size_t e = 0; e < r.cols.size(); ++e)
    if (!is_int_[r.cols[e]] || r.vals[e] != std::round(r.vals[e])) return false;
  (void)lo;
  (void)up;
  return true;
}

int Search::addLpRow(const SparseRow& r, double lo, double up, RowKind kind) {
  const int i = lp_.addRow(lo, up, r.cols, r.vals);
  LpRow row{r, lo, up, kind, rowIsIntegral(r, lo, up), 0};
  rows_.push_back(std::move(row));
  return i;
}

void Search::setLpBounds(const std::vector<double>& lb, const std::vector<double>& ub) {
  for (int j = 0; j < n_; ++j)
    if (lb[j] != cur_lb_[j] || ub[j] != cur_ub_[j]) {
      lp_.setColBounds(j, lb[j], ub[j]);
      cur_lb_[j] = lb[j];
      cur_ub_[j] = ub[j];
    }
}

void Search::removeLocalRows() {
  if (num_local_in_lp_ == 0) return;
  const int m = static_cast<int>(rows_.size());
  std::vector<int> del;
  for (int i = m - num_local_in_lp_; i < m; ++i) del.push_back(i);
  lp_.deleteRows(del);
  rows_.resize(static_cast<std::size_t>(m - num_local_in_lp_));
  num_local_in_lp_ = 0;
  lp_local_rows_.reset();
}

void Search::installLocalRows(const std::shared_ptr<const RowList>& rows) {
  if (rows == lp_local_rows_) return;
  removeLocalRows();
  if (!rows) return;
  for (const ConstraintRow& r : *rows) {
    addLpRow(SparseRow{r.cols, r.values}, r.lower, r.upper, RowKind::lazy);
    ++num_local_in_lp_;
  }
  lp_local_rows_ = rows;
}

void Search::restoreBasis(const Basis& stored) {
  Basis b;
  b.col_status = stored.col_status;
  const std::size_t m = rows_.size();
  b.row_status.assign(m, VarStatus::basic);
  for (std::size_t i = 0; i < std::min(m, stored.row_status.size()); ++i) b.row_status[i] = stored.row_status[i];
  if (b.col_status.size() != static_cast<std::size_t>(n_)) return;
  lp_.setBasis(b);
}

LpResult Search::solveLp() {
  const double remaining = opt_.time_limit_s - elapsed();
  lp_.options().time_limit_s = std::max(0.0, std::min(opt_.lp.time_limit_s, remaining));
  LpResult r = lp_.solve();
  res_.lp_iterations += r.iterations;
  if (r.status == LpStatus::numerical_error || r.status == LpStatus::iteration_limit) {
    // one retry from the slack basis
    Basis slack;
    slack.col_status.resize(static_cast<std::size_t>(n_));
    for (int j = 0; j < n_; ++j)
      slack.col_status[j] = std::isfinite(cur_lb_[j]) ? VarStatus::at_lower
                            : std::isfinite(cur_ub_[j]) ? VarStatus::at_upper
                                                        : VarStatus::at_zero;
    slack.row_status.assign(rows_.size(), VarStatus::basic);
    lp_.setBasis(slack);
    r = lp_.solve();
    res_.lp_iterations += r.iterations;
  }
  return r;
}

void Search::buildWork() {
  work_ = orig_;
  sense_ = orig_.sense == ObjSense::maximize ? -1.0 : 1.0;
  if (sense_ < 0) {
    for (double& c : work_.cost) c = -c;
    work_.offset = -work_.offset;
    work_.sense = ObjSense::minimize;
  }
  n_ = work_.numCols();
  if (work_.is_integer.size() != static_cast<std::size_t>(n_)) work_.is_integer.assign(static_cast<std::size_t>(n_), 0);
  is_int_ = work_.is_integer;
  has_continuous_ = std::find(is_int_.begin(), is_int_.end(), char{0}) != is_int_.end();
}

// =====================================================================
// candidates
// =====================================================================

bool Search::modelFeasible(const std::vector<double>& x, double scale) const {
  for (int j = 0; j < n_; ++j) {
    if (!std::isfinite(x[j])) return false;
    if (x[j] < orig_.col_lower[j] - scale * rowTol(orig_.col_lower[j])) return false;
    if (x[j] > orig_.col_upper[j] + scale * rowTol(orig_.col_upper[j])) return false;
    if (is_int_[j] && x[j] != std::round(x[j])) return false;
  }
  const std::vector<double> act = orig_.rowActivity(x);
  for (int i = 0; i < orig_.numRows(); ++i) {
    if (act[i] < orig_.row_lower[i] - scale * rowTol(orig_.row_lower[i])) return false;
    if (act[i] > orig_.row_upper[i] + scale * rowTol(orig_.row_upper[i])) return false;
  }
  return true;
}

bool Search::tryCandidate(std::vector<double> x, CandidateSource src, int depth, RowList* local_out,
                          bool* rows_added) {
  if (rows_added) *rows_added = false;
  for (int j = 0; j < n_; ++j)
    if (is_int_[j]) {
      if (std::abs(x[j] - std::round(x[j])) > opt_.integrality_tol) return false;
      x[j] = std::round(x[j]);
    }
  if (!modelFeasible(x)) {
    if (!has_continuous_) return false;
    // polishing cannot repair a row over integer columns only
    const std::vector<double> act = orig_.rowActivity(x);
    for (int i = 0; i < orig_.numRows(); ++i)
      if (row_pure_int_[i] && (act[i] < orig_.row_lower[i] - rowTol(orig_.row_lower[i]) ||
                               act[i] > orig_.row_upper[i] + rowTol(orig_.row_upper[i])))
        return false;
    if (src == CandidateSource::heuristic) {
      // polishing heuristic points stays below a tenth of the LP work
      if (static_cast<double>(polish_iterations_) >
          0.1 * static_cast<double>(res_.lp_iterations - polish_iterations_ - sub_iterations_) + 10000.0)
        return false;
      // heuristics at nearby nodes often round to the same assignment
      if (polished_.size() > 200000) polished_.clear();
      if (!polished_.insert(integerHash(x)).second) return false;
    }
    auto y = polish(x);
    if (!y) return false;
    for (int j = 0; j < n_; ++j)
      if (is_int_[j]) (*y)[j] = x[j];
    if (!modelFeasible(*y)) return false;
    x = std::move(*y);
  }
  double obj_model = orig_.objectiveValue(x);
  double obj = sense_ * obj_model;
  if (has_incumbent_ && obj >= incumbent_obj_ && src != CandidateSource::lp) return false;
  // strictly better than the external cutoff, beyond round-off in the objective
  const auto beyond_cutoff = [&] { return obj >= ext_cutoff_ - 1e-9 * std::max(1.0, std::abs(ext_cutoff_)); };
  if (beyond_cutoff()) return false;
  if (has_continuous_ && (!has_incumbent_ || obj < incumbent_obj_) && !modelFeasible(x, 1e-3)) {
    // Feasible only within the tolerance (typically: integers rounded from
    // x_j = 1 - 1e-7 with large coefficients, continuous columns unchanged),
    // so the objective may be better than any exactly feasible point's. The
    // continuous columns from the LP with the integers fixed give an honest
    // point and objective (mas76: 40004.959 instead of the optimum 40005.054).
    if (auto y = polish(x)) {
      for (int j = 0; j < n_; ++j)
        if (is_int_[j]) (*y)[j] = x[j];
      if (modelFeasible(*y)) {
        x = std::move(*y);
        obj_model = orig_.objectiveValue(x);
        obj = sense_ * obj_model;
        if (has_incumbent_ && obj >= incumbent_obj_ && src != CandidateSource::lp) return false;
        if (beyond_cutoff()) return false;
      }
    }
  }
  bool feasible = true;
  for (ConstraintHandler* h : handlers_) {
    CheckContext ctx{x, obj_model, src, depth};
    std::vector<ConstraintRow> rows = h->check(ctx);
    if (rows.empty()) continue;
    feasible = false;
    bool violated = false;
    for (ConstraintRow& r : rows) {
      const double act = handlerRowActivity(*h, r, x, "row");
      if (act < r.lower - rowTol(r.lower) || act > r.upper + rowTol(r.upper)) violated = true;
      if (r.scope == RowScope::local && local_out) {
        local_out->push_back(r);
      } else {
        if (num_local_in_lp_ > 0) {
          // keep local rows at the end of the LP
          auto keep = lp_local_rows_;
          removeLocalRows();
          addLpRow(SparseRow{r.cols, r.values}, r.lower, r.upper, RowKind::lazy);
          installLocalRows(keep);
        } else {
          addLpRow(SparseRow{r.cols, r.values}, r.lower, r.upper, RowKind::lazy);
        }
      }
      ++res_.lazy_rows_added;
      if (rows_added) *rows_added = true;
    }
    if (!violated)
      throw ModelError(fmt::format(
          "constraint handler '{}' rejected a candidate but none of its {} rows is violated by it", h->name(),
          rows.size()));
    break;  // one rejecting handler is enough
  }
  if (!feasible) return false;
  if (!has_incumbent_ || obj < incumbent_obj_) {
    has_incumbent_ = true;
    incumbent_obj_ = obj;
    incumbent_ = x;
    logLine(src == CandidateSource::lp ? 'L' : src == CandidateSource::user ? 'U' : 'H', true);
  }
  return true;
}

double Search::handlerRowActivity(const ConstraintHandler& h, const ConstraintRow& r, const std::vector<double>& x,
                                  const char* what) const {
  if (r.cols.size() != r.values.size())
    throw ModelError(fmt::format("constraint handler '{}': {} with {} columns and {} values", h.name(), what,
                                 r.cols.size(), r.values.size()));
  double act = 0.0;
  for (std::size_t e = 0; e < r.cols.size(); ++e) {
    if (r.cols[e] < 0 || r.cols[e] >= n_)
      throw ModelError(fmt::format("constraint handler '{}': column {} out of range [0, {})", h.name(), r.cols[e], n_));
    act += r.values[e] * x[r.cols[e]];
  }
  return act;
}

std::uint64_t Search::integerHash(const std::vector<double>& x) const {
  std::uint64_t h = 1469598103934665603ULL;
  for (int j = 0; j < n_; ++j) {
    if (!is_int_[j]) continue;
    const auto v = static_cast<std::int64_t>(x[j]);
    h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 1099511628211ULL;
  }
  return h;
}

std::vector<BoundChange> Search::childChanges(const std::vector<BoundChange>& parent, const BoundChange& extra) {
  if (change_pos_.size() != static_cast<std::size_t>(n_)) change_pos_.assign(static_cast<std::size_t>(n_), -1);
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
    if (out[k].lower <= glb_[out[k].col] && out[k].upper >= gub_[out[k].col]) continue;
    out[w++] = out[k];
  }
  out.resize(w);
  return out;
}

std::optional<std::vector<double>> Search::polish(const std::vector<double>& x) {
  const Basis b0 = lp_.basis();
  const std::vector<double> lb0 = cur_lb_, ub0 = cur_ub_;
  std::vector<double> lb = glb_, ub = gub_;
  for (int j = 0; j < n_; ++j)
    if (is_int_[j]) {
      const double v = std::clamp(std::round(x[j]), glb_[j], gub_[j]);
      lb[j] = ub[j] = v;
    }
  const int saved_local = num_local_in_lp_;
  auto saved_rows = lp_local_rows_;
  removeLocalRows();  // local rows of the current node do not bind a global candidate
  setLpBounds(lb, ub);
  const std::int64_t saved_limit = lp_.options().iteration_limit;
  lp_.options().iteration_limit = std::max<std::int64_t>(1000, 2 * (n_ + static_cast<std::int64_t>(rows_.size())));
  LpResult r = lp_.solve();
  res_.lp_iterations += r.iterations;
  polish_iterations_ += r.iterations;
  lp_.options().iteration_limit = saved_limit;
  setLpBounds(lb0, ub0);
  if (saved_local > 0) installLocalRows(saved_rows);
  if (b0.col_status.size() == static_cast<std::size_t>(n_) && b0.row_status.size() == rows_.size()) lp_.setBasis(b0);
  else restoreBasis(b0);
  lp_state_changed_ = true;
  if (r.status != LpStatus::optimal) return std::nullopt;
  return r.solution.x;
}

// =====================================================================
// heuristics
// =====================================================================

void Search::roundingHeuristic(const std::vector<double>& x, int depth) {
  std::vector<double> y = x;
  for (int j = 0; j < n_; ++j) {
    if (!is_int_[j]) continue;
    const double f = y[j] - std::floor(y[j]);
    if (f <= opt_.integrality_tol || f >= 1 - opt_.integrality_tol) {
      y[j] = std::round(y[j]);
      continue;
    }
    if (down_locks_[j] == 0) y[j] = std::floor(y[j]);
    else if (up_locks_[j] == 0) y[j] = std::ceil(y[j]);
    else y[j] = std::round(y[j]);
  }
  const double obj = sense_ * orig_.objectiveValue(y);
  if (has_incumbent_ && obj >= incumbent_obj_) return;
  tryCandidate(std::move(y), CandidateSource::heuristic, depth, nullptr, nullptr);
}

void Search::dives(const LpResult& r, int depth, bool root) {
  using mip::DiveRule;
  static constexpr DiveRule kRotation[] = {DiveRule::fractional, DiveRule::coefficient, DiveRule::vector_length,
                                           DiveRule::guided, DiveRule::pseudo_cost};
  if (root) {
    for (DiveRule rule : {DiveRule::fractional, DiveRule::coefficient, DiveRule::vector_length}) {
      divingHeuristic(r, depth, rule);
      if (r.objective >= cutoff()) return;
    }
    return;
  }
  DiveRule rule = kRotation[dive_count_++ % std::size(kRotation)];
  if (rule == DiveRule::guided && !has_incumbent_) rule = kRotation[dive_count_++ % std::size(kRotation)];
  divingHeuristic(r, depth, rule);
}

void Search::divingHeuristic(const LpResult& r0, int depth, mip::DiveRule rule) {
  const Basis b0 = lp_.basis();
  const std::vector<double> lb0 = cur_lb_, ub0 = cur_ub_;
  std::vector<double> lb = cur_lb_, ub = cur_ub_;
  std::int64_t iters = 0;
  const std::int64_t saved_limit = lp_.options().iteration_limit;
  lp_.options().iteration_limit = opt_.diving_max_lp_iterations;
  LpResult r = r0;
  std::vector<double> psc_down, psc_up;
  if (rule == mip::DiveRule::pseudo_cost) {
    psc_down.resize(static_cast<std::size_t>(n_));
    psc_up.resize(static_cast<std::size_t>(n_));
    for (int j = 0; j < n_; ++j) {
      psc_down[j] = pseudoCost(j, -1);
      psc_up[j] = pseudoCost(j, +1);
    }
  }
  for (int step = 0; step < 2 * n_ + 10 && r.status == LpStatus::optimal; ++step) {
    if (iters > opt_.diving_max_lp_iterations || timeUp()) break;
    if (r.objective >= cutoff()) break;
    const std::vector<double>& x = r.solution.x;
    const mip::DiveInputs in{x,           is_int_,   down_locks_,
                             up_locks_,   work_.cost, col_length_,
                             has_incumbent_ ? &incumbent_ : nullptr,
                             &psc_down,   &psc_up,   opt_.integrality_tol};
    const mip::DiveChoice choice = mip::chooseDive(rule, in);
    const int best = choice.col;
    if (best < 0) {
      bool added = false;
      tryCandidate(x, CandidateSource::heuristic, depth, nullptr, &added);
      if (!added) break;
      r = solveLp();  // lazy rows were added: continue diving with them
      iters += r.iterations;
      continue;
    }
    const double v = x[best];
    const bool down = !choice.up;
    if (down) ub[best] = std::floor(v);
    else lb[best] = std::ceil(v);
    setLpBounds(lb, ub);
    r = lp_.solve();
    iters += r.iterations;
    if (r.status == LpStatus::infeasible) {  // flip once
      if (down) {
        ub[best] = ub0[best];
        lb[best] = std::ceil(v);
      } else {
        lb[best] = lb0[best];
        ub[best] = std::floor(v);
      }
      setLpBounds(lb, ub);
      r = lp_.solve();
      iters += r.iterations;
    }
  }
  res_.lp_iterations += iters;
  lp_.options().iteration_limit = saved_limit;
  setLpBounds(lb0, ub0);
  if (b0.col_status.size() == static_cast<std::size_t>(n_) && b0.row_status.size() == rows_.size())
    lp_.setBasis(b0);
  else
    restoreBasis(b0);
  lp_state_changed_ = true;
}

void Search::subMipHeuristics(const LpResult& r, int depth, bool root) {
  if (root && opt_.rens) runSubMip(false, r, depth);
  if (opt_.rins_frequency >= 0 && has_incumbent_ && (root || res_.nodes >= next_rins_node_)) {
    const double before = incumbent_obj_;
    runSubMip(true, r, depth);
    // the interval doubles after each RINS that found nothing better (at most 64x), and resets on success
    rins_backoff_ = incumbent_obj_ < before ? 1 : std::min(64, 2 * rins_backoff_);
    next_rins_node_ = res_.nodes + static_cast<std::int64_t>(std::max(1, opt_.rins_frequency)) * rins_backoff_;
  }
}

void Search::runSubMip(bool rins, const LpResult& r, int depth) {
  const std::vector<double>& x = r.solution.x;
  const bool have_dj = r.solution.col_dual.size() == static_cast<std::size_t>(n_);
  const auto num_int = std::count(is_int_.begin(), is_int_.end(), char{1});
  // narrow restriction first, then (when it is proven to hold nothing better) the wide one
  for (int wide = 0; wide < (have_dj ? 2 : 1); ++wide) {
    if (timeUp()) return;
    const double other = static_cast<double>(res_.lp_iterations - sub_iterations_);
    if (static_cast<double>(sub_iterations_) > opt_.sub_mip_effort * other + 10000.0) return;
    std::vector<double> lb = glb_, ub = gub_;
    const std::vector<double>* dj = wide ? &r.solution.col_dual : nullptr;
    const int fixed = rins ? mip::rinsBounds(x, incumbent_, is_int_, lb, ub, opt_.integrality_tol, dj)
                           : mip::rensBounds(x, is_int_, lb, ub, opt_.integrality_tol, dj);
    if (static_cast<double>(fixed) < opt_.sub_mip_min_fixed * static_cast<double>(num_int)) return;
    // continuous columns count too: a restriction that leaves most of the LP is about as slow as the problem
    int free_cols = 0;
    for (int j = 0; j < n_; ++j) free_cols += lb[j] < ub[j] ? 1 : 0;
    if (static_cast<double>(free_cols) > (1.0 - opt_.sub_mip_min_fixed) * static_cast<double>(n_)) return;
    if (fixed == num_int && !has_continuous_) return;  // a single point: rounding already tried it
    // the same restriction (fixings and bounds of the integer columns) is solved once
    std::uint64_t h = rins ? 0x52494e53ULL : 0x52454e53ULL;
    for (int j = 0; j < n_; ++j) {
      if (!is_int_[j] || (lb[j] == glb_[j] && ub[j] == gub_[j])) continue;
      h ^= static_cast<std::uint64_t>(j) * 0x9e3779b97f4a7c15ULL +
           static_cast<std::uint64_t>(static_cast<std::int64_t>(lb[j])) +
           (static_cast<std::uint64_t>(static_cast<std::int64_t>(ub[j])) << 20) + (h << 6) + (h >> 2);
      h *= 1099511628211ULL;
    }
    if (!sub_mip_tried_.insert(h).second) continue;
    std::vector<mip::RowRef> rows;
    const std::size_t g = rows_.size() - static_cast<std::size_t>(num_local_in_lp_);
    rows.reserve(g);
    for (std::size_t i = 0; i < g; ++i) rows.push_back({&rows_[i].row, rows_[i].lower, rows_[i].upper});
    const mip::SubModel sub =
        mip::buildSubModel(work_.cost, work_.offset, is_int_, lb, ub, rows, !handlers_.empty(), opt_.feasibility_tol);
    MipResult s;
    if (sub.infeasible) {
      s.status = MipStatus::infeasible;
    } else {
      s = mip::solveSubMip(sub, opt_, handlers_, opt_.sub_mip_node_limit, opt_.time_limit_s - elapsed(), cutoff(),
                           lp_.basis());
      res_.lp_iterations += s.lp_iterations;
      sub_iterations_ += s.lp_iterations;
    }
    if (s.has_solution || depth == 0)
      log(fmt::format("  {}{}: {} of {} integer columns fixed, sub-MIP {} columns, {} nodes, {}{}",
                      rins ? "rins" : "rens", wide ? " (wide)" : "", fixed, num_int, sub.model.numCols(), s.nodes,
                      toString(s.status),
                      s.has_solution ? fmt::format(", objective {:.9g}", toModel(s.objective)) : std::string()));
    if (s.has_solution) tryCandidate(sub.expand(s.x), CandidateSource::heuristic, depth, nullptr, nullptr);
    if (s.status != MipStatus::infeasible) return;
  }
}

// =====================================================================
// cuts
// =====================================================================

int Search::gomoryCuts(const LpResult& r, std::vector<Cut>& out) {
  const int m = static_cast<int>(rows_.size());
  const std::vector<int> head = lp_.basicVariables();
  const Basis basis = lp_.basis();
  std::vector<double> lower(static_cast<std::size_t>(n_ + m)), upper(static_cast<std::size_t>(n_ + m));
  std::vector<VarStatus> status(static_cast<std::size_t>(n_ + m));
  std::vector<char> integer(static_cast<std::size_t>(n_ + m));
  std::vector<SparseRow> rows(static_cast<std::size_t>(m));
  for (int j = 0; j < n_; ++j) {
    lower[j] = cur_lb_[j];
    upper[j] = cur_ub_[j];
    status[j] = basis.col_status[j];
    integer[j] = is_int_[j];
  }
  for (int i = 0; i < m; ++i) {
    lower[n_ + i] = rows_[i].lower;
    upper[n_ + i] = rows_[i].upper;
    status[n_ + i] = basis.row_status[i];
    integer[n_ + i] = rows_[i].integral;
    rows[i] = rows_[i].row;
  }
  mip::TableauContext ctx{n_, m, lower, upper, status, integer, rows};
  // candidates: basic integer columns with fractional values, most fractional first
  std::vector<std::pair<double, int>> cand;
  for (int p = 0; p < static_cast<int>(head.size()); ++p) {
    const int v = head[p];
    if (v >= n_ || !is_int_[v]) continue;
    const double x = r.solution.x[v];
    const double f = x - std::floor(x);
    const double d = std::min(f, 1 - f);
    if (d < 0.01) continue;
    cand.emplace_back(-d, p);
  }
  std::sort(cand.begin(), cand.end());
  int made = 0;
  for (const auto& [negd, p] : cand) {
    if (made >= opt_.max_gomory_per_round) break;
    const std::vector<double> row = lp_.tableauRow(p);
    auto cut = mip::gomoryMixedInteger(row, r.solution.x[head[p]], ctx);
    if (!cut) continue;
    if (!mip::makeCutSafe(*cut, glb_, gub_, {1e-9, opt_.max_cut_dynamism})) continue;
    if (static_cast<int>(cut->cols.size()) > maxCutLength()) continue;
    out.push_back(std::move(*cut));
    ++made;
  }
  return made;
}

void Search::coverCuts(const std::vector<double>& x, std::vector<Cut>& out) {
  // bounds for c-MIR's bound substitution: global bounds and implied ones
  std::vector<double> lb(glb_), ub(gub_);
  for (int j = 0; j < n_; ++j) {
    lb[j] = std::max(lb[j], implied_lb_[j]);
    ub[j] = std::min(ub[j], implied_ub_[j]);
  }
  for (const LpRow& row : rows_) {
    if (row.kind != RowKind::model) continue;
    if (opt_.knapsack_cover_cuts) {
      auto cut = mip::knapsackCover(row.row, row.lower, row.upper, x, glb_, gub_, is_int_, opt_.min_cut_violation);
      if (cut) {
        out.push_back(std::move(*cut));
        continue;
      }
    }
    if (opt_.mir_cuts) {
      auto cut = mip::mixedIntegerRounding(row.row, row.lower, row.upper, x, lb, ub, is_int_, opt_.min_cut_violation);
      if (cut && mip::makeCutSafe(*cut, lb, ub, {1e-9, opt_.max_cut_dynamism})) out.push_back(std::move(*cut));
    }
  }
  if (opt_.aggregated_mir_cuts && has_continuous_ && opt_.mir_max_aggregation > 0) {
    mip::AggregationContext ctx;
    ctx.rows = model_rows_;
    ctx.lower = model_lower_;
    ctx.upper = model_upper_;
    ctx.col_start = work_.a.start;
    ctx.col_index = work_.a.index;
    ctx.col_value = work_.a.value;
    ctx.x = x;
    ctx.col_lower = lb;
    ctx.col_upper = ub;
    ctx.is_integer = is_int_;
    ctx.vlb = vlb_;
    ctx.vub = vub_;
    ctx.max_aggregation = opt_.mir_max_aggregation;
    ctx.max_length = static_cast<std::size_t>(maxCutLength());
    ctx.min_violation = opt_.min_cut_violation;
    ctx.min_efficacy = opt_.min_cut_efficacy;
    for (Cut& c : mip::aggregatedMir(ctx))
      if (mip::makeCutSafe(c, lb, ub, {1e-9, opt_.max_cut_dynamism}) &&
          static_cast<int>(c.cols.size()) <= maxCutLength())
        out.push_back(std::move(c));
  }
}

void Search::ageCuts(const LpResult& r) {
  std::vector<int> del;
  const int g = static_cast<int>(rows_.size()) - num_local_in_lp_;
  for (int i = 0; i < g; ++i) {
    LpRow& row = rows_[i];
    if (row.kind != RowKind::cut) continue;
    if (r.solution.basis.row_status.size() > static_cast<std::size_t>(i) &&
        r.solution.basis.row_status[i] == VarStatus::basic)
      ++row.age;
    else
      row.age = 0;
    if (row.age > opt_.cut_age_limit) del.push_back(i);
  }
  if (del.empty() || num_local_in_lp_ > 0) return;
  deleteLpRows(del);
}

void Search::deleteLpRows(const std::vector<int>& del) {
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

// At the end of the root cut rounds the cuts that are slack (basic) at the
// root's LP optimum leave the LP: they do not support the root bound and
// would slow every node LP down. Returns the number of rows deleted.
int Search::cleanupRootCuts(const LpResult& r) {
  if (num_local_in_lp_ > 0) return 0;
  std::vector<int> del;
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    if (rows_[i].kind != RowKind::cut) continue;
    if (static_cast<std::size_t>(i) < r.solution.basis.row_status.size() &&
        r.solution.basis.row_status[i] == VarStatus::basic)
      del.push_back(i);
  }
  if (del.empty()) return 0;
  deleteLpRows(del);
  return static_cast<int>(del.size());
}

int Search::separate(const std::vector<double>& x, double obj, int depth, int round, bool root, Node* node) {
  int added = 0;
  // handler cuts: no selection, only a violation threshold
  for (ConstraintHandler* h : handlers_) {
    SeparateContext ctx{x, toModel(obj), depth, round};
    std::vector<ConstraintRow> rows = h->separate(ctx);
    for (ConstraintRow& r : rows) {
      const double act = handlerRowActivity(*h, r, x, "cut");
      const double viol = std::max(r.lower - act, act - r.upper);
      if (!(viol > opt_.min_cut_violation)) continue;
      if (r.scope == RowScope::local && !root && node) {
        auto rows_copy = std::make_shared<RowList>(node->local_rows ? *node->local_rows : RowList{});
        rows_copy->push_back(r);
        node->local_rows = rows_copy;
        installLocalRows(node->local_rows);
      } else if (num_local_in_lp_ > 0) {
        auto keep = lp_local_rows_;
        removeLocalRows();
        addLpRow(SparseRow{r.cols, r.values}, r.lower, r.upper, RowKind::lazy);
        installLocalRows(keep);
      } else {
        addLpRow(SparseRow{r.cols, r.values}, r.lower, r.upper, RowKind::lazy);
      }
      ++added;
    }
  }
  res_.cuts_added += added;
  return added;
}

// =====================================================================
// reduced-cost fixing, pseudo-costs, branching
// =====================================================================

void Search::reducedCostFixing(const LpResult& r, bool global, Node* node) {
  if (!std::isfinite(cutoff())) return;
  const double gap = cutoff() - r.objective;
  if (!(gap >= 0) || !std::isfinite(gap)) return;
  const auto& d = r.solution.col_dual;
  const auto& st = r.solution.basis.col_status;
  if (d.size() != static_cast<std::size_t>(n_) || st.size() != static_cast<std::size_t>(n_)) return;
  for (int j = 0; j < n_; ++j) {
    if (!is_int_[j] || cur_lb_[j] == cur_ub_[j]) continue;
    double nl = cur_lb_[j], nu = cur_ub_[j];
    if (st[j] == VarStatus::at_lower && d[j] > 1e-7 && std::isfinite(cur_lb_[j])) {
      const double u = cur_lb_[j] + std::floor(gap / d[j] + 1e-6);
      if (u < nu) nu = u;
    } else if (st[j] == VarStatus::at_upper && d[j] < -1e-7 && std::isfinite(cur_ub_[j])) {
      const double l = cur_ub_[j] - std::floor(gap / -d[j] + 1e-6);
      if (l > nl) nl = l;
    } else {
      continue;
    }
    if (nl == cur_lb_[j] && nu == cur_ub_[j]) continue;
    if (global) {
      glb_[j] = std::max(glb_[j], nl);
      gub_[j] = std::min(gub_[j], nu);
      ++res_.presolve_tightened_bounds;
    } else if (node) {
      node->changes.push_back({j, nl, nu});
    }
  }
}

double Search::pseudoCost(int j, int dir) const {
  const int k = dir < 0 ? 0 : 1;
  if (psc_cnt_[k][j] > 0) return psc_sum_[k][j] / psc_cnt_[k][j];
  if (psc_avg_cnt_[k] > 0) return psc_avg_sum_[k] / psc_avg_cnt_[k];
  return 1.0;
}

void Search::updatePseudoCost(const Node& node, double obj) {
  if (node.branch_col < 0) return;
  const int k = node.branch_dir < 0 ? 0 : 1;
  const double unit = node.branch_dir < 0 ? node.branch_frac : 1.0 - node.branch_frac;
  if (unit <= 1e-9) return;
  const double g = std::max(0.0, obj - node.parent_obj) / unit;
  psc_sum_[k][node.branch_col] += g;
  psc_cnt_[k][node.branch_col] += 1;
  psc_avg_sum_[k] += g;
  psc_avg_cnt_[k] += 1;
}

int Search::chooseBranch(Node& node, const LpResult& r, const std::vector<int>& frac, bool& node_infeasible,
                         bool& tightened, double& down_bound, double& up_bound) {
  node_infeasible = false;
  tightened = false;
  down_bound = up_bound = r.objective;
  const auto& x = r.solution.x;
  auto fracOf = [&](int j) { return x[j] - std::floor(x[j]); };
  if (opt_.branching == BranchingRule::most_fractional) {
    int best = frac.front();
    double bd = -1.0;
    for (int j : frac) {
      const double f = fracOf(j);
      const double d = std::min(f, 1 - f);
      if (d > bd + 1e-12) {
        bd = d;
        best = j;
      }
    }
    return best;
  }
  auto score = [](double dn, double up) { return std::max(dn, 1e-6) * std::max(up, 1e-6); };
  std::vector<std::pair<double, int>> ranked;
  for (int j : frac) {
    const double f = fracOf(j);
    ranked.emplace_back(-score(f * pseudoCost(j, -1), (1 - f) * pseudoCost(j, +1)), j);
  }
  std::sort(ranked.begin(), ranked.end());
  int best = ranked.front().second;
  double best_score = -ranked.front().first;
  if (node.depth > opt_.strong_branch_max_depth) return best;
  // strong-branching effort stays below a fraction of the other LP work
  const double other = static_cast<double>(res_.lp_iterations - sb_iterations_ - sub_iterations_);
  if (static_cast<double>(sb_iterations_) > opt_.strong_branch_effort * other + 10.0 * opt_.strong_branch_iterations *
                                                                                    opt_.strong_branch_candidates)
    return best;
  // strong branching on unreliable candidates among the best ranked
  const std::int64_t saved_limit = lp_.options().iteration_limit;
  lp_.options().iteration_limit = opt_.strong_branch_iterations;
  int done = 0;
  bool sb_used = false;
  double best_sb = -1.0;
  int best_sb_col = -1;
  double best_sb_dn = r.objective, best_sb_up = r.objective;
  const double co = cutoff();
  for (const auto& [negs, j] : ranked) {
    if (done >= opt_.strong_branch_candidates) break;
    if (std::min(psc_cnt_[0][j], psc_cnt_[1][j]) >= opt_.reliability) continue;
    if (timeUp()) break;
    ++done;
    sb_used = true;
    const double f = fracOf(j);
    double obj[2];
    bool infeas[2];
    bool exact[2];
    for (int k = 0; k < 2; ++k) {
      if (k == 0) lp_.setColBounds(j, cur_lb_[j], std::floor(x[j]));
      else lp_.setColBounds(j, std::ceil(x[j]), cur_ub_[j]);
      LpResult s = lp_.solve();  // warm from the last basis: dual feasible for every bound choice
      res_.lp_iterations += s.iterations;
      sb_iterations_ += s.iterations;
      ++res_.strong_branch_lps;
      lp_.setColBounds(j, cur_lb_[j], cur_ub_[j]);
      infeas[k] = s.status == LpStatus::infeasible || (s.status == LpStatus::optimal && s.objective >= co);
      exact[k] = s.status == LpStatus::optimal;
      obj[k] = (s.status == LpStatus::optimal || s.status == LpStatus::iteration_limit) ? std::max(s.objective, r.objective)
                                                                                       : r.objective;
      if (!infeas[k] && (s.status == LpStatus::optimal || s.status == LpStatus::iteration_limit)) {
        const double unit = k == 0 ? f : 1 - f;
        const double g = (obj[k] - r.objective) / unit;
        psc_sum_[k][j] += g;
        psc_cnt_[k][j] += 1;
        psc_avg_sum_[k] += g;
        psc_avg_cnt_[k] += 1;
      }
    }
    if (infeas[0] && infeas[1]) {
      node_infeasible = true;
      break;
    }
    if (infeas[0] || infeas[1]) {
      // the other direction only
      if (infeas[0]) node.changes.push_back({j, std::ceil(x[j]), cur_ub_[j]});
      else node.changes.push_back({j, cur_lb_[j], std::floor(x[j])});
      tightened = true;
      break;
    }
    const double sc = score(obj[0] - r.objective, obj[1] - r.objective);
    if (sc > best_sb) {
      best_sb = sc;
      best_sb_col = j;
      best_sb_dn = exact[0] ? obj[0] : r.objective;
      best_sb_up = exact[1] ? obj[1] : r.objective;
    }
  }
  lp_.options().iteration_limit = saved_limit;
  if (sb_used) {
    // back to the node's optimal basis: the child processed next starts from it
    if (r.solution.basis.row_status.size() == rows_.size()) lp_.setBasis(r.solution.basis);
    lp_state_changed_ = true;
  }
  if (node_infeasible || tightened) return -1;
  // re-rank with the updated pseudo-costs; a strong-branched winner keeps its exact bounds
  best_score = -1.0;
  for (int j : frac) {
    const double f = fracOf(j);
    const double s = score(f * pseudoCost(j, -1), (1 - f) * pseudoCost(j, +1));
    if (s > best_score + 1e-12) {
      best_score = s;
      best = j;
    }
  }
  if (best_sb_col >= 0 && best_sb >= best_score * 0.999) {
    best = best_sb_col;
    down_bound = best_sb_dn;
    up_bound = best_sb_up;
  }
  return best;
}

double Search::bestBound(double current) const {
  double b = std::min(current, unresolved_bound_);
  if (!open_.empty()) b = std::min(b, open_.begin()->bound);
  if (has_incumbent_) b = std::min(b, incumbent_obj_);
  return b;
}

// =====================================================================
// log
// =====================================================================

void Search::logHeader() {
  log(fmt::format("duet milp: {} rows, {} columns ({} integer), {} nonzeros", orig_.numRows(), orig_.numCols(),
                  std::count(is_int_.begin(), is_int_.end(), char{1}), orig_.a.nonzeros()));
  log(fmt::format("  {:1} {:>9} {:>9} {:>11} {:>16} {:>16} {:>9} {:>7} {:>7} {:>8}", "", "Nodes", "Open",
                  "LP iter", "Dual bound", "Incumbent", "Gap", "Cuts", "Lazy", "Time"));
}

void Search::logLine(char tag, bool force) {
  if (!opt_.log) return;
  const double t = elapsed();
  if (!force && t - last_log_ < opt_.log_interval_s) return;
  last_log_ = t;
  const double bound = bestBound(current_bound_);
  const std::string inc = has_incumbent_ ? fmt::format("{:16.9g}", toModel(incumbent_obj_)) : fmt::format("{:>16}", "-");
  std::string gap = "-";
  if (has_incumbent_ && std::isfinite(bound)) {
    const double g = std::abs(incumbent_obj_ - bound) / std::max(std::abs(incumbent_obj_), 1e-10);
    gap = fmt::format("{:.2f}%", 100.0 * g);
  }
  log(fmt::format("  {:1} {:>9} {:>9} {:>11} {:16.9g} {} {:>9} {:>7} {:>7} {:>7.1f}s", tag, res_.nodes, open_.size(),
                  res_.lp_iterations, toModel(bound), inc, gap, res_.cuts_added, res_.lazy_rows_added, t));
}

// =====================================================================
// node processing
// =====================================================================

Search::NodeOutcome Search::processNode(Node& node, bool warm_continue, std::vector<Node>& children) {
  children.clear();
  const bool root = node.depth == 0;
  // bounds
  std::vector<double> lb = glb_, ub = gub_;
  for (const BoundChange& c : node.changes) {
    lb[c.col] = std::max(lb[c.col], c.lower);
    ub[c.col] = std::min(ub[c.col], c.upper);
  }
  for (int j = 0; j < n_; ++j)
    if (lb[j] > ub[j]) return NodeOutcome::pruned;
  installLocalRows(node.local_rows);
  setLpBounds(lb, ub);
  if (!warm_continue && node.basis) restoreBasis(*node.basis);
  lp_state_changed_ = false;

  int rounds = 0;
  int check_loops = 0;
  double last_obj = -kInf;
  int stall = 0;
  bool pc_updated = false;
  const int max_rounds = root ? opt_.root_cut_rounds
                              : ((opt_.separation_frequency > 0 && node.depth % opt_.separation_frequency == 0)
                                     ? opt_.node_cut_rounds
                                     : 0);
  bool heuristics_done = false;
  bool counted = false;
  bool root_cuts_pending = false;  // root cuts added since the last cleanup
  for (;;) {
    if (timeUp()) return NodeOutcome::stopped;
    LpResult r = solveLp();
    if (r.status == LpStatus::time_limit) return NodeOutcome::stopped;
    if (!counted) {
      ++res_.nodes;
      counted = true;
    }
    if (r.status == LpStatus::infeasible) return NodeOutcome::pruned;
    if (r.status == LpStatus::unbounded) return NodeOutcome::unbounded;
    if (r.status != LpStatus::optimal) {
      // cannot bound this node: split the widest integer domain, or give up on it
      int best = -1;
      double width = 0.0;
      for (int j = 0; j < n_; ++j)
        if (is_int_[j] && cur_ub_[j] - cur_lb_[j] > width) {
          width = cur_ub_[j] - cur_lb_[j];
          best = j;
        }
      if (best < 0 || !std::isfinite(width)) {
        incomplete_ = true;
        return NodeOutcome::pruned;
      }
      const double mid = std::floor(cur_lb_[best] + width / 2.0);
      for (int k = 0; k < 2; ++k) {
        Node c;
        c.id = next_id_++;
        c.depth = node.depth + 1;
        c.bound = node.bound;
        c.changes = node.changes;
        c.changes.push_back(k == 0 ? BoundChange{best, cur_lb_[best], mid} : BoundChange{best, mid + 1, cur_ub_[best]});
        c.local_rows = node.local_rows;
        c.basis = node.basis;
        children.push_back(std::move(c));
      }
      return NodeOutcome::branched;
    }
    if (!pc_updated) {
      updatePseudoCost(node, r.objective);
      pc_updated = true;
    }
    node.bound = std::max(node.bound, r.objective);
    current_bound_ = node.bound;
    if (root) res_.root_bound = toModel(node.bound);  // best root LP bound (the cut cleanup may lower the LP)
    if (r.objective >= cutoff()) return NodeOutcome::pruned;
    const std::vector<double>& x = r.solution.x;
    std::vector<int> frac;
    for (int j = 0; j < n_; ++j)
      if (is_int_[j] && std::abs(x[j] - std::round(x[j])) > opt_.integrality_tol) frac.push_back(j);
    if (frac.empty()) {
      RowList local_new;
      bool added = false;
      tryCandidate(x, CandidateSource::lp, node.depth, &local_new, &added);
      if (!local_new.empty()) {
        auto rows_copy = std::make_shared<RowList>(node.local_rows ? *node.local_rows : RowList{});
        rows_copy->insert(rows_copy->end(), local_new.begin(), local_new.end());
        node.local_rows = rows_copy;
        installLocalRows(node.local_rows);
        added = true;
      }
      if (added) {
        if (++check_loops > 10000) {
          incomplete_ = true;
          return NodeOutcome::pruned;
        }
        continue;  // re-solve the node with the lazy rows
      }
      // integral and accepted (or numerically unusable): nothing left below this node
      if ((!has_incumbent_ || r.objective < incumbent_obj_ - gapTol(incumbent_obj_)) &&
          (!std::isfinite(ext_cutoff_) || r.objective < ext_cutoff_ - gapTol(ext_cutoff_))) {
        // the integral LP point failed the model check at tolerance (and its
        // polished version too): the node's bound stays in the result
        unresolved_bound_ = std::min(unresolved_bound_, r.objective);
      }
      return NodeOutcome::pruned;
    }
    // cutting planes
    if (rounds < max_rounds) {
      const bool improving = r.objective > last_obj + opt_.root_stall_improvement * std::max(1.0, std::abs(r.objective));
      stall = improving ? 0 : stall + 1;
      if (stall < 3) {
        last_obj = r.objective;
        int added = 0;
        std::vector<Cut> cand;
        if (root) {
          // tableau access needs the factorised basis of r: before any row changes
          if (opt_.gomory_cuts && rows_.size() == r.solution.basis.row_status.size()) gomoryCuts(r, cand);
          if (opt_.knapsack_cover_cuts || opt_.mir_cuts) coverCuts(x, cand);
        }
        added += separate(x, r.objective, node.depth, rounds, root, &node);
        if (root) {
          ageCuts(r);
          // selection by efficacy and parallelism
          std::vector<std::pair<double, std::size_t>> eff;
          for (std::size_t k = 0; k < cand.size(); ++k) {
            const double e = mip::cutEfficacy(cand[k], x);
            if (e >= opt_.min_cut_efficacy && mip::cutViolation(cand[k], x) > opt_.min_cut_violation)
              eff.emplace_back(-e, k);
          }
          std::sort(eff.begin(), eff.end());
          std::vector<std::size_t> chosen;
          std::vector<double> dense(static_cast<std::size_t>(n_), 0.0);
          for (const auto& [nege, k] : eff) {
            const Cut& c = cand[k];
            double nc = 0.0;
            for (double v : c.vals) nc += v * v;
            nc = std::sqrt(nc);
            bool parallel = false;
            for (std::size_t q : chosen) {
              const Cut& o = cand[q];
              for (std::size_t e = 0; e < o.cols.size(); ++e) dense[o.cols[e]] = o.vals[e];
              double dot = 0.0, no = 0.0;
              for (double v : o.vals) no += v * v;
              for (std::size_t e = 0; e < c.cols.size(); ++e) dot += c.vals[e] * dense[c.cols[e]];
              for (std::size_t e = 0; e < o.cols.size(); ++e) dense[o.cols[e]] = 0.0;
              if (std::abs(dot) > opt_.max_parallelism * nc * std::sqrt(no)) {
                parallel = true;
                break;
              }
            }
            if (!parallel) chosen.push_back(k);
            if (static_cast<int>(chosen.size()) >= opt_.max_cuts_per_round) break;
          }
          for (std::size_t k : chosen) {
            addLpRow(SparseRow{cand[k].cols, cand[k].vals}, cand[k].rhs, kInf, RowKind::cut);
            ++added;
          }
          if (!chosen.empty()) root_cuts_pending = true;
          res_.cuts_added += static_cast<std::int64_t>(chosen.size());
        }
        ++rounds;
        if (added > 0) continue;
      }
    }
    // the root's cut rounds are over (for now): the slack cuts leave the LP
    if (root && root_cuts_pending) {
      root_cuts_pending = false;
      if (cleanupRootCuts(r) > 0) {
        stall = 3;  // no new round at the same point (it would find the same cuts)
        continue;
      }
    }
    // heuristics
    if (!heuristics_done) {
      heuristics_done = true;
      const std::size_t rows_before_heuristics = rows_.size();
      if (opt_.rounding_heuristic) roundingHeuristic(x, node.depth);
      if (opt_.diving_frequency >= 0 &&
          (root || (opt_.diving_frequency > 0 && res_.nodes % opt_.diving_frequency == 0))) {
        dives(r, node.depth, root);
      }
      subMipHeuristics(r, node.depth, root);
      if (r.objective >= cutoff()) return NodeOutcome::pruned;
      // rows added by the handlers during the heuristics: re-solve with them
      if (rows_.size() != rows_before_heuristics) continue;
    }
    // reduced-cost fixing
    if (std::isfinite(cutoff())) {
      const std::size_t before = node.changes.size();
      reducedCostFixing(r, root, &node);
      if (root) {
        std::vector<double> nlb = glb_, nub = gub_;
        for (const BoundChange& c : node.changes) {
          nlb[c.col] = std::max(nlb[c.col], c.lower);
          nub[c.col] = std::min(nub[c.col], c.upper);
        }
        setLpBounds(nlb, nub);
      } else if (node.changes.size() != before) {
        std::vector<double> nlb = cur_lb_, nub = cur_ub_;
        for (std::size_t k = before; k < node.changes.size(); ++k) {
          const auto& c = node.changes[k];
          nlb[c.col] = std::max(nlb[c.col], c.lower);
          nub[c.col] = std::min(nub[c.col], c.upper);
        }
        setLpBounds(nlb, nub);
      }
    }
    // branching
    bool infeasible = false, tightened = false;
    double dn_bound = r.objective, up_bound = r.objective;
    const int j = chooseBranch(node, r, frac, infeasible, tightened, dn_bound, up_bound);
    if (infeasible) return NodeOutcome::pruned;
    if (tightened) {
      std::vector<double> nlb = cur_lb_, nub = cur_ub_;
      const auto& c = node.changes.back();
      nlb[c.col] = std::max(nlb[c.col], c.lower);
      nub[c.col] = std::min(nub[c.col], c.upper);
      setLpBounds(nlb, nub);
      continue;
    }
    // children start from this node's optimal basis (global rows only)
    Basis nb = r.solution.basis;
    const std::size_t g = rows_.size() - static_cast<std::size_t>(num_local_in_lp_);
    if (nb.row_status.size() > g) nb.row_status.resize(g);
    auto basis = std::make_shared<const Basis>(std::move(nb));
    const double xv = x[j];
    for (int k = 0; k < 2; ++k) {
      Node c;
      c.id = next_id_++;
      c.depth = node.depth + 1;
      c.bound = std::max(node.bound, k == 0 ? dn_bound : up_bound);
      c.changes = childChanges(node.changes, k == 0 ? BoundChange{j, cur_lb_[j], std::floor(xv)}
                                                    : BoundChange{j, std::ceil(xv), cur_ub_[j]});
      c.local_rows = node.local_rows;
      c.basis = basis;
      c.branch_col = j;
      c.branch_dir = k == 0 ? -1 : 1;
      c.branch_frac = xv - std::floor(xv);
      c.parent_obj = r.objective;
      children.push_back(std::move(c));
    }
    // preferred child first: the direction with the smaller pseudo-cost increase
    const double f = xv - std::floor(xv);
    if (f * pseudoCost(j, -1) > (1 - f) * pseudoCost(j, +1)) std::swap(children[0], children[1]);
    return NodeOutcome::branched;
  }
}

// =====================================================================
// main loop
// =====================================================================

MipResult Search::run() {
  orig_.validate();
  if (!opt_.start_solution.empty() && static_cast<int>(opt_.start_solution.size()) != orig_.numCols())
    throw ModelError(fmt::format("MipSolver::Options::start_solution has {} values, the model has {} columns",
                                 opt_.start_solution.size(), orig_.numCols()));
  if (opt_.time_limit_s < 0 || opt_.node_limit < 0 || opt_.relative_gap < 0 || opt_.absolute_gap < 0)
    throw ModelError("MipSolver::Options: time_limit_s, node_limit, relative_gap and absolute_gap must be >= 0");
  buildWork();
  if (std::isfinite(opt_.objective_cutoff)) ext_cutoff_ = sense_ * opt_.objective_cutoff;
  logHeader();
  auto finish = [&](MipStatus st) {
    res_.status = st;
    res_.has_solution = has_incumbent_;
    if (has_incumbent_) {
      res_.x = incumbent_;
      res_.objective = toModel(incumbent_obj_);
    } else {
      res_.objective = sense_ > 0 ? kInf : -kInf;
    }
    double bound;
    if (st == MipStatus::optimal) bound = has_incumbent_ ? std::min(incumbent_obj_, bestBound(current_bound_)) : kInf;
    else if (st == MipStatus::infeasible) bound = kInf;
    else if (st == MipStatus::unbounded) bound = -kInf;
    else bound = bestBound(current_bound_);
    if (st == MipStatus::optimal && open_.empty()) bound = has_incumbent_ ? incumbent_obj_ : kInf;
    res_.bound = toModel(bound);
    if (has_incumbent_ && std::isfinite(bound))
      res_.gap = std::abs(incumbent_obj_ - bound) / std::max(std::abs(incumbent_obj_), 1e-10);
    else
      res_.gap = kInf;
    if (has_incumbent_ && incumbent_obj_ == bound) res_.gap = 0.0;
    res_.open_nodes = static_cast<std::int64_t>(open_.size());
    res_.time_s = elapsed();
    if (opt_.log) {
      log(fmt::format("status {}: objective {}, bound {}, gap {:.4g}%, {} nodes, {} LP iterations, {} cuts, {} lazy rows, {:.2f} s",
                      toString(st), res_.has_solution ? fmt::format("{:.12g}", res_.objective) : std::string("-"),
                      res_.bound, 100.0 * res_.gap, res_.nodes, res_.lp_iterations, res_.cuts_added,
                      res_.lazy_rows_added, res_.time_s));
    }
    return res_;
  };

  if (opt_.presolve) {
    const mip::PresolveStats ps = mip::presolveMip(work_, opt_.feasibility_tol, &implied_lb_, &implied_ub_);
    res_.presolve_removed_rows = ps.removed_rows;
    res_.presolve_tightened_bounds = ps.tightened_bounds;
    if (ps.infeasible && handlers_.empty()) {
      log("presolve: infeasible");
      return finish(MipStatus::infeasible);
    }
    if (ps.infeasible) return finish(MipStatus::infeasible);
    log(fmt::format("presolve: {} rows removed, {} bounds and {} coefficients tightened, {} implied continuous "
                    "bounds kept",
                    ps.removed_rows, ps.tightened_bounds, ps.tightened_coefficients, ps.applied_continuous_bounds));
  }
  glb_ = work_.col_lower;
  gub_ = work_.col_upper;
  for (int j = 0; j < n_; ++j)
    if (is_int_[j]) {
      if (std::isfinite(glb_[j])) glb_[j] = std::ceil(glb_[j] - 1e-9);
      if (std::isfinite(gub_[j])) gub_[j] = std::floor(gub_[j] + 1e-9);
      if (glb_[j] > gub_[j]) return finish(MipStatus::infeasible);
    }
  work_.col_lower = glb_;
  work_.col_upper = gub_;
  if (implied_lb_.size() != glb_.size()) implied_lb_ = glb_;
  if (implied_ub_.size() != gub_.size()) implied_ub_ = gub_;
  // objective integrality
  objective_integral_ = true;
  for (int j = 0; j < n_; ++j) {
    const double c = work_.cost[j];
    if (c == 0.0) continue;
    if (!is_int_[j] || c != std::round(c)) {
      objective_integral_ = false;
      break;
    }
  }
  if (work_.offset != std::round(work_.offset)) objective_integral_ = false;
  row_pure_int_.assign(static_cast<std::size_t>(orig_.numRows()), 1);
  for (int j = 0; j < n_; ++j)
    if (!is_int_[j])
      for (int e = orig_.a.start[j]; e < orig_.a.start[j + 1]; ++e) row_pure_int_[orig_.a.index[e]] = 0;
  // locks
  up_locks_.assign(static_cast<std::size_t>(n_), 0);
  down_locks_.assign(static_cast<std::size_t>(n_), 0);
  for (int j = 0; j < n_; ++j)
    for (int e = orig_.a.start[j]; e < orig_.a.start[j + 1]; ++e) {
      const int i = orig_.a.index[e];
      const double a = orig_.a.value[e];
      const bool has_up = std::isfinite(orig_.row_upper[i]), has_lo = std::isfinite(orig_.row_lower[i]);
      if ((a > 0 && has_up) || (a < 0 && has_lo)) ++up_locks_[j];
      if ((a > 0 && has_lo) || (a < 0 && has_up)) ++down_locks_[j];
    }
  col_length_.assign(static_cast<std::size_t>(n_), 0);
  for (int j = 0; j < n_; ++j) col_length_[j] = work_.a.start[j + 1] - work_.a.start[j];
  for (int k = 0; k < 2; ++k) {
    psc_sum_[k].assign(static_cast<std::size_t>(n_), 0.0);
    psc_cnt_[k].assign(static_cast<std::size_t>(n_), 0);
  }
  // LP
  lp_ = DualSimplex(opt_.lp);
  {
    LpModel cols_only = work_;
    cols_only.row_lower.clear();
    cols_only.row_upper.clear();
    cols_only.row_names.clear();
    cols_only.a = SparseMatrix{};
    cols_only.a.rows = 0;
    cols_only.a.cols = n_;
    cols_only.a.start.assign(static_cast<std::size_t>(n_) + 1, 0);
    // load the model with its rows and mirror them
    lp_.load(work_);
    if (opt_.start_basis.col_status.size() == static_cast<std::size_t>(n_) &&
        opt_.start_basis.row_status.size() == static_cast<std::size_t>(work_.numRows()) &&
        res_.presolve_removed_rows == 0)
      lp_.setBasis(opt_.start_basis);
    const SparseMatrix at = work_.a.transposed();
    rows_.clear();
    for (int i = 0; i < work_.numRows(); ++i) {
      SparseRow r;
      for (int e = at.start[i]; e < at.start[i + 1]; ++e) {
        r.cols.push_back(at.index[e]);
        r.vals.push_back(at.value[e]);
      }
      model_rows_.push_back(r);
      LpRow row{r, work_.row_lower[i], work_.row_upper[i], RowKind::model, rowIsIntegral(r, 0, 0), 0};
      rows_.push_back(std::move(row));
    }
    model_lower_ = work_.row_lower;
    model_upper_ = work_.row_upper;
    mip::detectVariableBounds(model_rows_, model_lower_, model_upper_, glb_, gub_, is_int_, vlb_, vub_);
  }
  cur_lb_ = glb_;
  cur_ub_ = gub_;
  if (!opt_.start_solution.empty()) tryCandidate(opt_.start_solution, CandidateSource::user, 0, nullptr, nullptr);

  Node root;
  root.id = next_id_++;
  root.depth = 0;
  std::vector<Node> children;
  NodeOutcome out = processNode(root, true, children);
  if (out == NodeOutcome::unbounded) return finish(MipStatus::unbounded);
  if (out == NodeOutcome::stopped) return finish(MipStatus::time_limit);
  logLine('R', true);
  // root cut pool cleanup is done by aging; the tree keeps the cuts
  auto push = [&](Node&& c) {
    const NodeKey key{c.bound, c.id};
    nodes_.emplace(c.id, std::move(c));
    open_.insert(key);
  };
  std::optional<Node> next;
  int plunge_depth = 0;
  if (out == NodeOutcome::branched) {
    next = std::move(children[0]);
    push(std::move(children[1]));
  }
  bool warm = true;
  while (next || !open_.empty()) {
    if (timeUp()) {
      if (next) push(std::move(*next));
      current_bound_ = kInf;
      return finish(MipStatus::time_limit);
    }
    if (res_.nodes >= opt_.node_limit) {
      if (next) push(std::move(*next));
      current_bound_ = kInf;
      return finish(MipStatus::node_limit);
    }
    // gap reached?
    if (has_incumbent_) {
      const double b = bestBound(next ? next->bound : kInf);
      if (incumbent_obj_ - b <= gapTol(incumbent_obj_)) {
        if (next) push(std::move(*next));
        next.reset();
        break;
      }
    }
    Node node;
    if (next) {
      node = std::move(*next);
      next.reset();
    } else {
      // best bound, or depth-first (most recent) before the first incumbent / beyond the memory bound
      std::set<NodeKey>::iterator it;
      if (!has_incumbent_ || static_cast<std::int64_t>(open_.size()) > opt_.max_open_nodes) {
        it = open_.begin();
        std::int64_t best_id = -1;
        int best_depth = -1;
        // the most recently created node (largest id) of maximum depth among a few best
        for (auto jt = open_.begin(); jt != open_.end(); ++jt) {
          const Node& nd = nodes_.at(jt->id);
          if (nd.depth > best_depth || (nd.depth == best_depth && jt->id > best_id)) {
            best_depth = nd.depth;
            best_id = jt->id;
            it = jt;
          }
          if (open_.size() > 4096 && std::distance(open_.begin(), jt) > 4096) break;
        }
      } else {
        it = open_.begin();
      }
      node = std::move(nodes_.at(it->id));
      nodes_.erase(it->id);
      open_.erase(it);
      warm = false;
      plunge_depth = 0;
    }
    current_bound_ = node.bound;
    if (node.bound >= cutoff()) {
      continue;
    }
    out = processNode(node, warm, children);
    if (out == NodeOutcome::unbounded) return finish(MipStatus::unbounded);
    if (out == NodeOutcome::stopped) {
      push(std::move(node));
      return finish(MipStatus::time_limit);
    }
    logLine(' ', false);
    warm = true;
    if (out == NodeOutcome::branched) {
      const double best_open = open_.empty() ? kInf : open_.begin()->bound;
      const double co = cutoff();
      const double limit =
          std::isfinite(co) ? best_open + opt_.plunge_gap_fraction * (co - std::min(best_open, co)) : kInf;
      Node& first = children[0];
      if (plunge_depth < opt_.max_plunge_depth && (first.bound <= limit || !has_incumbent_)) {
        ++plunge_depth;
        next = std::move(children[0]);
        push(std::move(children[1]));
      } else {
        push(std::move(children[0]));
        push(std::move(children[1]));
      }
    }
    if (!next) current_bound_ = kInf;
  }
  current_bound_ = kInf;
  if (!has_incumbent_) {
    return finish(incomplete_ || std::isfinite(unresolved_bound_) ? MipStatus::numerical_error : MipStatus::infeasible);
  }
  if (incomplete_ || incumbent_obj_ - std::min(incumbent_obj_, unresolved_bound_) > gapTol(incumbent_obj_))
    return finish(MipStatus::numerical_error);
  return finish(MipStatus::optimal);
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
