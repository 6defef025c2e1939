// duet — the data the parts of the branch-and-cut search share (internal; the
// search itself is mip_solver.cpp, its parts node_queue, branching,
// lp_relaxation, cut_pool and primal_heuristics).
//
// All objective values inside the search are in minimisation form: the
// internal objective is sense * (model objective), sense = -1 for a
// maximisation. Column indices are those of the model given to
// MipSolver::solve() (presolve removes no column).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "duet/base/termination.h"
#include "duet/milp/constraint_handler.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/lp_solution.h"
#include "duet/milp/mip_solver.h"
#include "mip/cuts.h"

namespace duet::milp::mip {

/// A candidate is polished only while the polish LPs' simplex iterations stay
/// below this fraction of the other LP work (plus kPolishStartBudget).
inline constexpr double kPolishEffort = 0.1;
/// Simplex iterations polishing may spend before kPolishEffort applies.
inline constexpr double kPolishStartBudget = 10000.0;
/// Integer rounding of bounds: l <- ceil(l - kBoundRounding), u <- floor(u + kBoundRounding).
inline constexpr double kBoundRounding = 1e-9;
/// Coefficients below this times max|a| are dropped from a cut (mip::CutSafety::tiny).
inline constexpr double kCutTinyCoefficient = 1e-9;
/// Denominator floor of the relative gap |incumbent - bound| / max(|incumbent|, this).
inline constexpr double kGapDenominatorFloor = 1e-10;

enum class RowKind : std::uint8_t { kModel, kCut, kLazy };

/// One row of the LP, mirrored on the search side.
struct LpRow {
  SparseRow row;
  double lower = -kInf;
  double upper = kInf;
  RowKind kind = RowKind::kModel;
  bool integral = false;  ///< integer coefficients on integer columns only
  int age = 0;            ///< consecutive cut rounds in which the cut was slack (basic)
};

/// A bound change of a node relative to the global bounds: lower <= x_col <= upper.
struct BoundChange {
  int col;
  double lower;
  double upper;
};

using RowList = std::vector<ConstraintRow>;

/// A node of the tree: its bound changes from the root, its local rows and the
/// basis to start from, never a model copy.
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

/// What every part of the search reads (the problem, the options, the clock)
/// and the counters they all add to (stats).
struct SearchContext {
  using Clock = std::chrono::steady_clock;

  SearchContext(const MipSolver::Options& o, const std::vector<ConstraintHandler*>& h, const LpModel& model)
      : opt(o),
        handlers(h),
        orig(model),
        start(Clock::now()),
        term(std::isnan(o.time_limit_s) ? o.termination : o.termination.within(o.time_limit_s)) {}

  const MipSolver::Options& opt;
  const std::vector<ConstraintHandler*>& handlers;
  const LpModel& orig;  ///< the user's model
  Clock::time_point start;
  /// Options::termination with Options::time_limit_s from the start: the one
  /// condition every check of the search asks.
  duet::Termination term;

  LpModel work;  ///< presolved, minimisation form
  double sense = 1.0;
  int n = 0;
  std::vector<char> is_int;
  std::vector<double> glb, gub;  ///< global bounds
  bool has_continuous = false;
  std::vector<char> row_pure_int;  ///< rows of the user's model over integer columns only
  std::vector<int> up_locks, down_locks;
  std::vector<int> col_length;  ///< model rows per column

  MipResult stats;  ///< counters (nodes, LP iterations, cuts, ...), the result at the end

  [[nodiscard]] double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  [[nodiscard]] bool stop() const { return term.stop(); }
  [[nodiscard]] double toModel(double internal) const { return sense * internal; }
  /// Violation allowed for a row or bound with value b.
  [[nodiscard]] double rowTol(double b) const { return opt.feasibility_tol * std::max(1.0, std::abs(b)); }
  void log(const std::string& s) const {
    if (opt.log) opt.log(s);
  }
  /// r's activity at x; throws ModelError naming the handler when r is malformed
  /// (`what` is "row" for lazy rows, "cut" for separated ones).
  [[nodiscard]] double handlerRowActivity(const ConstraintHandler& h, const ConstraintRow& r,
                                          const std::vector<double>& x, const char* what) const;
};

}  // namespace duet::milp::mip
