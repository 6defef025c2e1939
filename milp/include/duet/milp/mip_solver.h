// duet — branch-and-cut solver for mixed-integer linear programmes.
//
// Problem (an LpModel, lp_model.h):
//
//     minimise (or maximise)  c^T x + offset
//     s.t.   row_lower <= A x <= row_upper,   col_lower <= x <= col_upper,
//            x_j integer for every j with is_integer[j],
//            and every row family of the constraint handlers (constraint_handler.h).
//
// Method (docs/milp-engine.md has the details and the reasons):
//  * light presolve: integer bounds rounded, activity-based bound tightening
//    (continuous columns too, by a clear margin) and coefficient tightening on
//    binary columns (x <= U y with an implied x <= u < U becomes x <= u y),
//    redundant rows removed (postsolve is the identity on x: no column is
//    removed);
//  * LP relaxations by the dual simplex (dual_simplex.h) on one LP object that
//    keeps the cuts; a node LP is warm-started from its parent's basis (kept
//    without copying when the child is processed right after its parent);
//  * root cutting-plane rounds: Gomory mixed-integer cuts from the optimal
//    tableau, lifted knapsack covers, c-MIR on single and on aggregated rows,
//    the handlers' separate(); cut selection
//    by efficacy  (violation / ||a||)  and parallelism  (|cos| < max_parallelism);
//    numerical safety: coefficients below kTiny * max|a| dropped with a
//    bound-safe rhs relaxation, cuts with dynamism max|a|/min|a| above
//    max_cut_dynamism rejected; cuts in the LP that stay slack for
//    cut_age_limit rounds leave the LP (aging); when the root rounds end, the
//    cuts slack at the root's LP optimum leave the LP too;
//  * tree search: best-bound node selection with plunging (the next node is a
//    child of the last one while its bound is within plunge_gap_fraction of the
//    gap) and depth-first until the first incumbent; a node stores its bound
//    changes from the root, its local rows and a shared pointer to its parent's
//    final basis, never a model copy;
//  * branching: reliability branching (pseudo-costs; a candidate whose
//    pseudo-costs have fewer than reliability observations in a direction is
//    strong-branched with an iteration limit), or most fractional;
//  * reduced-cost fixing at the root (global) and at nodes (local): for a
//    nonbasic integer x_j at its lower bound with reduced cost d_j > 0,
//    x_j <= l_j + floor((cutoff - z_LP) / d_j), symmetrically at the upper bound;
//  * primal heuristics: simple rounding at every node, fractional diving at the
//    root and every diving_frequency nodes, RENS at the root and RINS in the
//    tree (sub-MIPs solved by this engine with a node limit), the user's start
//    solution;
//  * every candidate incumbent passes the model rows, bounds, integrality and
//    every handler's check() before it is accepted.
// The search is deterministic: the same model, handlers and options give the
// same tree; time is only used to stop and to pace the log.
//
// Bound and gap: gap = |incumbent - bound| / max(|incumbent|, 1e-10) (0 when
// both are equal, +inf without an incumbent). The search stops with status
// optimal when incumbent - bound <= max(absolute_gap, relative_gap * |incumbent|).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "duet/base/enum_names.h"
#include "duet/base/termination.h"
#include "duet/milp/constraint_handler.h"
#include "duet/milp/dual_simplex.h"
#include "duet/milp/lp_model.h"

namespace duet::milp {

/// What the search concluded. Only appended to (DESIGN §4.2).
enum class MipStatus : std::uint8_t {
  kNotSolved,
  kOptimal,     ///< incumbent proven optimal within the gap tolerances
  kInfeasible,  ///< no integer point satisfies the model and the handlers
  kUnbounded,   ///< the LP relaxation is unbounded (the MILP is unbounded or infeasible)
  /// stopped by Options::time_limit_s or the deadline of Options::termination
  /// (incumbent, bound and gap are valid)
  kTimeLimit,
  kNodeLimit,       ///< stopped by Options::node_limit
  kNumericalError,  ///< an LP could not be solved and the search could not go on safely
  kInterrupted,  ///< stopped by the cancel flag of Options::termination (incumbent, bound and gap are valid)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(MipStatus) {
  return duet::EnumNames<MipStatus, 8>{{{MipStatus::kNotSolved, "not_solved"},
                                        {MipStatus::kOptimal, "optimal"},
                                        {MipStatus::kInfeasible, "infeasible"},
                                        {MipStatus::kUnbounded, "unbounded"},
                                        {MipStatus::kTimeLimit, "time_limit"},
                                        {MipStatus::kNodeLimit, "node_limit"},
                                        {MipStatus::kNumericalError, "numerical_error"},
                                        {MipStatus::kInterrupted, "interrupted"}}};
}

enum class BranchingRule : std::uint8_t {
  kReliability,     ///< pseudo-costs initialised by strong branching
  kMostFractional,  ///< the integer column whose fraction is nearest 1/2
};

struct MipResult {
  MipStatus status = MipStatus::kNotSolved;
  bool has_solution = false;
  std::vector<double> x;             ///< the incumbent (model space), when has_solution
  double objective = kInf;           ///< incumbent objective, model sense (+/-inf without one)
  double bound = -kInf;              ///< proven dual bound, model sense
  double gap = kInf;                 ///< relative gap, see the header comment
  std::int64_t nodes = 0;            ///< nodes whose LP was solved
  std::int64_t open_nodes = 0;       ///< nodes left when the search stopped
  std::int64_t lp_iterations = 0;    ///< simplex iterations, all LPs
  std::int64_t cuts_added = 0;       ///< cutting planes added to the LP (Gomory, cover, handler cuts)
  std::int64_t lazy_rows_added = 0;  ///< rows added by the handlers' check()
  std::int64_t strong_branch_lps = 0;
  int presolve_removed_rows = 0;
  int presolve_tightened_bounds = 0;
  double root_bound = -kInf;  ///< root LP bound after cuts, model sense
  double time_s = 0.0;
};

class MipSolver {
 public:
  struct Options {
    // ---- limits ----
    double time_limit_s = 1e30;  ///< wall clock, seconds
    /// The caller's termination condition (duet/base/termination.h), honoured together
    /// with time_limit_s (whichever comes first) before each node, in cut rounds, strong
    /// branching, dives and sub-MIPs, and down to every node LP (as its
    /// DualSimplex::Options::termination, replacing lp.termination): the deadline ends the
    /// search with time_limit, the cancel flag with interrupted. Handlers see it in
    /// CheckContext / SeparateContext. Default: never.
    duet::Termination termination{};
    std::int64_t node_limit = INT64_MAX;  ///< nodes whose LP was solved
    double relative_gap = 1e-6;           ///< stop when gap <= this
    double absolute_gap = 1e-6;           ///< stop when incumbent - bound <= this (objective units)
    // ---- tolerances ----
    double feasibility_tol = 1e-6;  ///< row and bound violation allowed, times max(1, |bound|)
    double integrality_tol = 1e-6;  ///< |x_j - round(x_j)| allowed for integer columns
    // ---- presolve ----
    bool presolve = true;
    // ---- branching and node selection ----
    BranchingRule branching = BranchingRule::kReliability;
    int reliability = 4;                 ///< pseudo-cost observations per direction before trusting it
    int strong_branch_candidates = 8;    ///< candidates strong-branched per node at most
    int strong_branch_iterations = 80;   ///< dual simplex iterations per strong-branching LP
    int strong_branch_max_depth = 1000;  ///< no strong branching below this depth
    /// Strong branching pauses while its iterations exceed this fraction of all
    /// other simplex iterations (plus a start budget of ten nodes' worth).
    double strong_branch_effort = 0.5;
    double plunge_gap_fraction = 0.3;       ///< plunge while child bound <= best + f * (cutoff - best)
    int max_plunge_depth = 1000000;         ///< consecutive plunge steps at most
    std::int64_t max_open_nodes = 2000000;  ///< beyond this, depth-first only (memory bound)
    // ---- cutting planes ----
    int root_cut_rounds = 30;  ///< cut rounds at the root at most
    bool gomory_cuts = true;
    bool knapsack_cover_cuts = true;
    bool mir_cuts = true;             ///< c-MIR on single model rows
    bool aggregated_mir_cuts = true;  ///< c-MIR on aggregated rows with variable-bound substitution
    int mir_max_aggregation = 5;      ///< rows per aggregation at most (aggregated c-MIR)
    /// Probing on the binary columns at the root (fixings, implied bound cuts
    /// and variable bounds for c-MIR; see milp/src/mip/probing.h). Off by
    /// default: it solves MIPLIB's mod011 (206 s, unsolved without) but bell5,
    /// solved in 0.4 s without it, no longer finishes (docs/benchmarks.md,
    /// "Issue #22, part 2"); `duet milp --probing` turns it on.
    bool probing = false;
    int max_gomory_per_round = 100;
    int max_cuts_per_round = 50;      ///< generic cuts added per round at most
    double max_cut_density = 0.3;     ///< generic cuts with more than this * n + 10 entries are dropped
    double min_cut_efficacy = 1e-4;   ///< violation / ||a|| at least this
    double min_cut_violation = 1e-6;  ///< absolute violation at least this
    double max_parallelism = 0.98;    ///< |cos| between two selected cuts at most
    double max_cut_dynamism = 1e6;    ///< max|a| / min|a| at most
    int cut_age_limit = 3;            ///< rounds a slack cut survives in the LP
    double root_stall_improvement =
        1e-4;  ///< stop cut rounds when the bound gains less (relative) over 3 rounds
    /// Handlers' separate() at nodes whose depth is a multiple of this (0: root only).
    int separation_frequency = 1;
    int node_cut_rounds = 2;  ///< separation rounds at a tree node at most
    // ---- heuristics ----
    bool rounding_heuristic = true;
    int diving_frequency = 100;  ///< fractional diving every this many nodes (0: root only, <0: never)
    int diving_max_lp_iterations = 5000;  ///< per dive
    /// RENS at the root: integer columns integral in the root LP point fixed,
    /// the others bounded by floor/ceil, the restriction solved as a sub-MIP.
    bool rens = true;
    /// RINS at the root and every this many nodes while there is an incumbent
    /// (the interval doubles after each RINS that finds nothing better, up to
    /// 64 times, and resets when one does); < 0: never. Integer columns on
    /// which the incumbent and the node LP point agree are fixed; the rest is
    /// a sub-MIP.
    int rins_frequency = 100;
    std::int64_t sub_mip_node_limit = 500;  ///< nodes per RENS / RINS sub-MIP
    /// A RENS / RINS restriction is solved only when it fixes at least this
    /// fraction of the integer columns and of all columns.
    double sub_mip_min_fixed = 0.3;
    /// Sub-MIPs pause while their simplex iterations exceed this fraction of
    /// all other simplex iterations (plus a start budget of 10000; the first
    /// sub-MIP always runs).
    double sub_mip_effort = 0.3;
    /// Only solutions with an objective strictly better than this (model
    /// sense: below it when minimising, above when maximising) are accepted,
    /// and nodes whose bound is not better are pruned. Without such a
    /// solution the status is infeasible. An infinite value: no cutoff.
    double objective_cutoff = kInf;
    /// A start solution (model space, size numCols()); it is checked like any
    /// candidate (rows, bounds, integrality, handlers) and used when feasible.
    std::vector<double> start_solution;
    /// A basis (columns, then rows of the model) for the root LP; used only
    /// when its sizes match and presolve removes no row.
    Basis start_basis;
    // ---- LP ----
    DualSimplex::Options lp{};
    // ---- log ----
    /// Receives the progress table, one line per call (header, a line about
    /// every log_interval_s, a summary). Empty: silent.
    std::function<void(std::string_view)> log;
    double log_interval_s = 1.0;
  };

  MipSolver();
  explicit MipSolver(Options options);

  [[nodiscard]] Options& options() { return options_; }
  [[nodiscard]] const Options& options() const { return options_; }

  /// Adds a constraint handler; it is not owned and must outlive solve().
  void addHandler(ConstraintHandler& handler);

  /// Solves the model. Throws ModelError for an invalid model or options (a
  /// start solution of the wrong size, negative limits) and when a handler
  /// breaks its contract. Outcomes are MipResult::status.
  [[nodiscard]] MipResult solve(const LpModel& model);

 private:
  Options options_;
  std::vector<ConstraintHandler*> handlers_;
};

}  // namespace duet::milp
