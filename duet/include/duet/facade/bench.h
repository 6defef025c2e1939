// duet — the benchmark harness behind `duet bench`: the paper's evaluation (Section
// VIII, Figs. 5, 7-10) as a grid of runs, one CSV row per run (docs/results.md).
//
// Grid. A figure names a domain and a list of object counts n; each (n, instance seed s
// = 1..K) is one generated instance:
//   5   "unit-square": n transfers with start and goal uniform on the unit square,
//       c_pd = 0, r = 0 (generatePicker with zero radii). Two rows per instance:
//       "random-pairing" (objects paired in index order, i.e. at random) and
//       "tom-pairing" (TOM's transfer stage: a minimum-cost perfect matching on
//       max(l_i, l_j)). cost = the synchronous transfer cost sum over pairs of
//       max(l_i, l_j), ratio = cost / sum l_i (the single arm's transfer cost); the
//       paper's Theorem 2 gives 0.636 for random pairing as n grows.
//   7   "picker": generatePicker(objects n, seed s), defaults otherwise (Section VIII-A).
//   8   "kuka": generateKuka(objects n, seed s), the shared placement rectangle (VIII-B).
//   9   both domains (picker first), every returned plan smoothed by duet::smooth
//       (Section VIII-C): smoothing columns filled.
//   10  "kuka-reachability": generateKuka with KukaLayout::kReachability (VIII-D).
// For every instance of Figs. 7-10, every method in BenchOptions::methods runs once per
// evaluation (single-shot = eager, then lazy), each solve on a fresh oracle, with
// duet::solve (the plan checker runs on every returned plan).
// The runs are ordered n, then s, then method, then evaluation (Fig. 9: domain first).
//
// Shards. The runs of one (domain, n, seed, method) form a group (its evaluations); group
// g (0-based, in grid order) belongs to shard (g mod k) + 1 of k: the same options give
// the same partition on every machine.
//
// Rows. A row is appended to the CSV and flushed when its run ends, so a killed run loses
// at most the run in progress. On start the file is read back: a last line without its
// newline (a write cut short) is dropped, and every run whose key (figure, domain, n,
// seed, method, evaluation, space, planner) has a row is skipped.
// success = 1 exactly when the solve ended "solved" and the checker accepted the plan;
// a plan the checker rejects gives success = 0 and check = "invalid: ...".
// best_cost is the least cost of a success row of the same instance in the same file so
// far; mergeBench recomputes it over the merged rows.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "duet/base/termination.h"
#include "duet/core/rearrangement.h"
#include "duet/core/solution.h"

namespace duet::bench {

/// The paper's protocol (Section VIII) unless changed.
struct BenchOptions {
  int figure = 7;               ///< 5, 7, 8, 9 or 10
  bool quick = false;           ///< the reduced grid of the figure (quickDefaults)
  int instances = 50;           ///< instance seeds 1..instances per n
  std::vector<int> n{};         ///< empty: the figure's list
  double time_limit_s = 300.0;  ///< per run, wall seconds
  /// dRRT*'s budget per motion query. The paper gives each query 3 s of wall time; the
  /// harness gives it a number of iterations instead (queryIterations), so that every
  /// method of an instance sees the same motion costs whatever the machine's load.
  /// query_time_s > 0 adds a wall-clock limit (the paper's form with query_iterations 0).
  double query_time_s = 0.0;  ///< seconds; 0: no wall-clock limit
  /// Iterations per query; -1: the domain's calibrated count (kPickerQueryIterations,
  /// kKukaQueryIterations) when query_time_s is 0, else none; 0: none.
  long query_iterations = -1;
  std::vector<std::string> methods{};  ///< registry names; empty: the paper's five
  std::vector<core::Evaluation> evaluations{core::Evaluation::kEager, core::Evaluation::kLazy};
  /// A registry planner; the paper: dRRT* on every operation (`drrt-only`; `drrt` adds
  /// the shortcuts that are provably no costlier).
  std::string planner = "drrt-only";
  core::PlanSpace space = core::PlanSpace::kPaired;
  int shard_index = 1;  ///< 1-based
  int shard_count = 1;
  double smooth_time_limit_s = 60.0;  ///< Fig. 9: duet::smooth per plan
};

/// dRRT* iterations per query that stand for the paper's 3 s (docs/results.md, "Query
/// budget"): in the default (paper) mode, the slowest picker queries measured converged
/// within about 14,000 iterations and 3 s of a loaded core gave Kuka queries up to about
/// 1,150 (each Kuka iteration checks roadmap edges with Bullet).
inline constexpr long kPickerQueryIterations = 30000;
inline constexpr long kKukaQueryIterations = 2000;
/// The iteration budget per query that `o` gives a run of `domain` ("picker", "kuka").
long queryIterations(const BenchOptions& o, const std::string& domain);

/// The figure's defaults with quick = true applied: few instances, short limits, small n
/// (docs/results.md lists them). Fields the caller set explicitly are applied after.
BenchOptions quickDefaults(int figure);

/// The default n list of a figure (full protocol, or quick).
std::vector<int> figureObjectCounts(int figure, bool quick);
/// The default method list: exhaustive, milp, tom, random, single (Fig. 5: the two pairings).
std::vector<std::string> defaultMethods(int figure);

/// One run of the grid.
struct BenchRun {
  int figure = 7;
  std::string domain;  ///< unit-square, picker, kuka, kuka-reachability
  int n = 0;
  std::uint64_t seed = 1;
  std::string method;
  std::string evaluation;  ///< "single-shot", "lazy" ("-" for Fig. 5)
  std::string space;       ///< paired | general
  std::string planner;     ///< "-" for Fig. 5
  /// The identity of a row in a CSV (resume, merge).
  std::string key() const;
};

/// Every run of the grid in order (before sharding). Throws duet::InputError for an
/// unknown figure, method, planner, or bad option values.
std::vector<BenchRun> benchGrid(const BenchOptions& options);
/// The runs of shard options.shard_index of options.shard_count (see the header comment).
std::vector<BenchRun> benchShard(const BenchOptions& options);

/// The CSV columns, in order.
const std::vector<std::string>& benchColumns();
/// Columns that measure time or place (wall times, host, date): the rest is deterministic
/// for a deterministic planner.
bool isTimingColumn(const std::string& column);

/// One row: column name -> value (as written).
using BenchRow = std::map<std::string, std::string>;

/// Run one run of the grid (generate, solve, check; Fig. 9 also smooth) and return its
/// row (best_cost still empty). Never throws for what a method concludes; a method that
/// refuses the instance gives status "skipped", an unexpected error status "error".
BenchRow runBench(const BenchOptions& options, const BenchRun& run, const Termination& termination);

/// An appendable CSV of rows (see the header comment: partial last line, resume keys).
class BenchCsv {
 public:
  /// Open (create with its header, or read back and repair) `path`. Throws
  /// duet::InputError when an existing file has other columns.
  explicit BenchCsv(std::string path);
  bool has(const std::string& key) const;
  /// Fill best_cost, append, flush.
  void append(BenchRow row);
  const std::vector<BenchRow>& rows() const { return rows_; }
  const std::string& path() const { return path_; }
  /// Lines dropped on opening (a partial last line).
  int dropped() const { return dropped_; }

 private:
  std::string path_;
  std::vector<BenchRow> rows_;
  std::map<std::string, int> keys_;
  int dropped_ = 0;
};

/// The key of a row (BenchRun::key of its columns).
std::string rowKey(const BenchRow& row);

/// Read a bench CSV (complete lines only). Throws duet::InputError for another header.
std::vector<BenchRow> readBenchCsv(const std::string& path);
/// Write rows as CSV (header first) atomically.
void writeBenchCsv(const std::string& path, const std::vector<BenchRow>& rows);
/// Join rows: one row per key (the first seen), sorted by figure, domain, n, seed,
/// method, evaluation, space, planner; best_cost recomputed per instance.
std::vector<BenchRow> mergeBench(const std::vector<BenchRow>& rows);

/// The CSV file of a run's output directory: DIR/figF.csv, or DIR/figF.shard-I-of-K.csv.
std::string benchCsvPath(const std::string& dir, const BenchOptions& options);

/// What runBenchmark reports after each run.
struct BenchProgress {
  int done = 0;      ///< runs finished by this call (skipped ones excluded)
  int total = 0;     ///< runs this call has to do (shard minus rows present)
  int failures = 0;  ///< of done, rows with success = 0
  int present = 0;   ///< runs skipped because their row was present
  double elapsed_s = 0.0;
  const BenchRow* row = nullptr;  ///< the row just written (nullptr: the initial report)
};

struct BenchSummary {
  std::string csv;  ///< the file written
  int runs = 0;     ///< runs done now
  int present = 0;  ///< skipped (already present)
  int failures = 0;
  bool interrupted = false;
};

/// Run the shard of the grid into benchCsvPath(out_dir, options), skipping rows present.
/// Stops between runs (and inside one, through the solve) when `termination` says so.
BenchSummary runBenchmark(const BenchOptions& options, const std::string& out_dir,
                          const Termination& termination,
                          const std::function<void(const BenchProgress&)>& progress = {});

}  // namespace duet::bench
