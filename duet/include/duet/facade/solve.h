// duet — solve and compare: one call runs what `duet solve` / `duet compare` run.
//
// solve(problem, request):
//   1. validates the request against the registry (registry.h): method, planner, a
//      time limit > 0 (+infinity: none);
//   2. builds the motion oracle of the planner (makeOracle) and the method;
//   3. runs the task-level driver core::solveRearrangement (eager or lazy evaluation,
//      Algorithm 2) until the method ends or the termination condition
//      request.termination.within(request.time_limit_s) says stop;
//   4. turns the result into the solution file content (core::toSolution) and, when the
//      result has a plan (status solved, or time_limit / interrupted with the best plan
//      so far), checks it with the independent plan checker (check::checkSolution).
// Bad input (an unknown name, a method that refuses the instance, e.g. exhaustive
// search beyond 14 objects) throws core::InputError; what the method concluded is
// SolveReport::result.status.
//
// compare(problem, request): solve() once per method, each on a fresh oracle (query
// counts are per method), and a table row per method with its cost and the ratio to
// the best cost of all rows. A method that refuses the instance gives a row "skipped";
// when the termination condition's cancel flag is set, the running method stops and
// the rest are not run (rows "interrupted").
//
// Progress: SolveRequest::progress receives a Progress at most every
// progress_interval_s while the solve runs and once at its end (final = true), on the
// calling thread.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "duet/base/termination.h"
#include "duet/check/plan_checker.h"
#include "duet/core/model.h"
#include "duet/core/rearrangement.h"
#include "duet/core/solution.h"
#include "duet/core/tour_solver.h"
#include "duet/facade/registry.h"

namespace duet {

/// A snapshot of a running solve.
struct Progress {
  std::string method;        ///< with the prefix "lazy-" for lazy evaluation
  int method_index = 0;      ///< compare: 0-based index of the running method
  int method_count = 1;      ///< compare: methods in the request (1 for solve)
  std::int64_t queries = 0;  ///< distinct planner queries so far
  /// The exact number the method asks in the end, where the paper gives it (see
  /// expectedQueries), else -1.
  std::int64_t queries_expected = -1;
  std::int64_t failed_queries = 0;
  int rounds = 0;  ///< candidates proposed (lazy evaluation: > 1 after failures)
  double incumbent = std::numeric_limits<double>::quiet_NaN();  ///< best plan's Eq. 4 cost (NaN: none)
  double bound = std::numeric_limits<double>::quiet_NaN();      ///< proven lower bound (NaN: none)
  double elapsed_s = 0.0;                                       ///< seconds since this method's solve started
  bool final = false;                                           ///< the last report of this method's solve
};

using ProgressCallback = std::function<void(const Progress&)>;

struct SolveRequest {
  std::string method = "tom";  ///< a registry method: tom | milp | exhaustive | random | single
  core::Evaluation evaluation = core::Evaluation::kEager;
  core::PlanSpace space = core::PlanSpace::kGeneral;
  double time_limit_s = 300.0;         ///< wall time, seconds, > 0 (+infinity: none)
  std::uint64_t seed = 1;              ///< the random split's generator seed
  std::string planner = "auto";        ///< a registry planner: auto | fast | fast-only | drrt | straight
  PlannerSettings planner_settings{};  ///< roadmap size, dRRT* time per query, planner seed
  core::TourMethod tour = core::TourMethod::kAuto;  ///< tour stage of tom and single (tour_solver.h)
  /// TOM as in the paper: every matched pair keeps the orientation the matching gave it.
  /// false (default): TOM chooses the orientations with the tour and keeps that plan when
  /// it is cheaper (core::TomMethod::Options::choose_orientations).
  bool paper_tom = false;
  /// The caller's termination condition (deadline and cancel flag), combined with
  /// time_limit_s: the solve stops at the earlier. Default: never.
  Termination termination{};
  ProgressCallback progress{};       ///< empty: no reports
  double progress_interval_s = 0.2;  ///< seconds between two reports at least
  /// Also certify the result: a lower bound on the optimum of the searched space
  /// (core/rearrangement_bound.h) in SolveReport::bound and gap. The exact method's own
  /// bound is used when it has one; otherwise the bound is computed after the solve,
  /// on the oracle's admissible estimates (no planner queries), within what is left of
  /// time_limit_s.
  bool bound = false;
};

struct SolveReport {
  core::SolveResult result;  ///< status, plan (has_plan), cost, queries, times
  core::Solution solution;   ///< the solution file content (what writeSolution writes)
  /// The independent checker's verdict on `solution`; run whenever result.has_plan
  /// (empty, and valid(), otherwise).
  check::CheckReport check;
  std::string planner;   ///< the planner that ran ("auto" resolved: fast or drrt)
  bool checked = false;  ///< `check` was run
  /// With SolveRequest::bound: a lower bound on the optimum of result.space (NaN: none
  /// within the time limit; +infinity: the space has no plan), and the certified gap
  /// (cost - bound) / bound of the result's plan (NaN without a plan or a bound).
  double bound = std::numeric_limits<double>::quiet_NaN();
  double gap = std::numeric_limits<double>::quiet_NaN();
};

/// Solve `problem` as `request` says (see the header comment).
SolveReport solve(const core::Problem& problem, const SolveRequest& request);

/// The rearrangement MILP (core/rearrangement_milp.h: Eqs. A-I with MTZ subtour rows)
/// with planned costs from `planner`'s oracle (every motion is planned first: the costs
/// the eager MILP solves on), written as free MPS to `path` for other solvers.
struct MpsExport {
  bool written = false;
  std::string message;  ///< why not written (no plan of the space avoids the failed motions)
  int rows = 0;
  int columns = 0;
};
MpsExport exportRearrangementMps(const core::Problem& problem, const std::string& planner,
                                 core::PlanSpace space, const std::string& path);

/// The distinct planner queries an eager run of `method` asks in the end, where the
/// paper counts them exactly: the paired space with an even number n of objects, both
/// arms reaching every object, and no failed motion:
///   tom         Eq. 12's denominator  nP2 + (n/2 + 1)P2 (the paper's TOM, `paper_tom`),
///               nP2 + n^2 (the orientations chosen with the tour, up to n = 60:
///               every transit between the 2 orientations of the n/2 pairs and home),
///   exhaustive  Eq. 6                 nP2 + nP2 (n-2)P2 + 2 nP2,
/// with kP2 = k (k - 1). -1 in every other case.
std::int64_t expectedQueries(const core::Problem& problem, std::string_view method,
                             core::Evaluation evaluation, core::PlanSpace space, bool paper_tom = false);

struct CompareRequest {
  /// Method names of the registry, each optionally prefixed "lazy-" (lazy evaluation).
  /// Empty: tom, lazy-tom, exhaustive and lazy-exhaustive (up to 10 objects), random,
  /// lazy-random, single.
  std::vector<std::string> methods{};
  core::PlanSpace space = core::PlanSpace::kGeneral;
  double time_limit_s = 60.0;  ///< per method, seconds, > 0 (`duet compare`'s default)
  std::uint64_t seed = 1;
  std::string planner = "auto";
  PlannerSettings planner_settings{};  ///< roadmap size, dRRT* time per query, planner seed
  core::TourMethod tour = core::TourMethod::kAuto;
  bool paper_tom = false;       ///< SolveRequest::paper_tom for every method
  Termination termination{};    ///< for the whole comparison (each method also has time_limit_s)
  ProgressCallback progress{};  ///< per method (Progress::method_index)
  double progress_interval_s = 0.2;
};

/// Objects up to which the default method list of compare includes exhaustive search.
inline constexpr int kCompareExhaustiveMaxObjects = 10;

struct CompareRow {
  std::string method;  ///< as requested (e.g. "lazy-tom")
  /// duet::toString(result.status), "skipped" (the method refused the instance),
  /// "interrupted" (not run: the comparison was interrupted before it), "invalid" (the
  /// method returned a plan the independent checker rejects: a bug; never a result) or
  /// "error" (the method failed with an internal error, named in `note`).
  std::string status;
  bool has_plan = false;
  double cost = std::numeric_limits<double>::quiet_NaN();   ///< when has_plan
  double ratio = std::numeric_limits<double>::quiet_NaN();  ///< cost / best cost, when has_plan
  std::int64_t queries = 0;
  double time_s = 0.0;
  double combinatorial_s = 0.0;
  double planning_s = 0.0;
  /// "ok", "INVALID [rule]" (the checker refused the plan: a bug), or "-" without a plan.
  std::string check = "-";
  /// A plan the checker accepted: the only rows that count for best_cost and get a ratio.
  [[nodiscard]] bool validPlan() const { return has_plan && check == "ok"; }
  std::string note;  ///< why there is no plan, or why the method was skipped
};

struct CompareReport {
  std::vector<CompareRow> rows;
  double best_cost = std::numeric_limits<double>::quiet_NaN();  ///< least cost of a checked plan (NaN: none)
  bool interrupted = false;                                     ///< the cancel flag stopped the comparison
  std::string planner;                                          ///< the planner that ran ("auto" resolved)
  int invalid = 0;  ///< rows with status "invalid" (a plan the checker rejected)
  int errors = 0;   ///< rows with status "error" (a method's internal error)
};

/// The row of one finished method run, as compare makes it: an unchecked or rejected
/// plan gives status "invalid" (and no cost counts for best_cost or ratios).
CompareRow compareRow(const std::string& method, const SolveReport& run);
/// best_cost (least cost of the rows with a checker-accepted plan), the ratio of those
/// rows to it, and the invalid / error counts, from report.rows.
void rankCompareRows(CompareReport& report);

/// Run every method of `request` (see the header comment). Throws core::InputError for
/// an unknown method or planner before running anything.
CompareReport compare(const core::Problem& problem, const CompareRequest& request);

/// The method list compare runs for `problem` when CompareRequest::methods is empty.
std::vector<std::string> defaultCompareMethods(const core::Problem& problem);

}  // namespace duet
