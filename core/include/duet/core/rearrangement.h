// duet — the task-level rearrangement methods (paper Sections IV-VI, VIII) and the
// driver that runs them eagerly or with lazy evaluation (Algorithm 2).
//
// Every method is a RearrangementMethod: given a MotionCosts view (motion_costs.h:
// planned or estimated costs, +infinity for impossible / blocked / failed motions) it
// proposes one candidate plan. The driver solveRearrangement
//   * eager (paper's "single shot"): runs the method once on planned costs (every
//     cost the method reads is a counted planner query) and returns its plan;
//   * lazy (Algorithm 2): runs the method on estimated costs, then plans the candidate
//     with the oracle in execution order  M(S -> w_1), T(w_1), M(w_1 -> w_2), ...,
//     T(w_m), M(w_m -> S);  the first motion that fails is added to the blocked set E_b
//     and the method runs again, until a candidate plans completely, the method has no
//     candidate left, or the time limit ends. Motions planned once are reused (the
//     oracle caches them) and, in later rounds, enter the costs with their real value.
//
// Methods (docs/methods.md):
//   tom         Tour Over Matching (Algorithm 1): minimum-cost transfer set by perfect
//               matching (transfer_graph.h), then an optimal tour over the transit
//               graph of the matched transfers plus S (Eq. 10) by TourSolver. Eager
//               TOM with even n in the paired space asks exactly nP2 + (n/2 + 1)P2
//               queries (Eq. 12's denominator). When no tour avoids the forbidden
//               transits, the iterative TOM (Section VI) temporarily blocks, within the
//               matching, the matched pair whose transits failed most, and matches
//               again, so that other assignments are explored.
//   exhaustive  exact over the plan space: a memoised dynamic programme over (set of
//               moved objects, last transfer), equivalent to the search tree of Fig. 3
//               with every distinct motion evaluated once. Eager, even n, paired space:
//               exactly Eq. 6 queries, nP2 + nP2 (n-2)P2 + 2 nP2. O(2^n T^2) time,
//               O(2^n T) memory for T possible transfers.
//   random      random split (Section VIII): each object to a random arm that reaches
//               it (a balanced split in the paired space), pairs and order at random,
//               drawn once per proposal as in the paper (max_draws = 1): eagerly the
//               one draw is the answer or a failure. Under lazy evaluation a draw that
//               uses a motion already known to fail is drawn again (lazy_max_draws),
//               since planning it would only repeat the cached failure.
//   random-redraw  the same split, redrawn up to max_draws = 100 times in either
//               evaluation until a candidate avoids every impossible / failed motion.
//   exhaustive-tree  the paper's search tree of Fig. 3 expanded branch by branch with
//               plan reuse (exhaustive_tree.h): exact, O(n!) combinatorial work.
//   single      the single-arm optimum (paper's [1]): one arm does everything, an ATSP
//               over S and the objects with c(u, v) = cost(M(u -> v)) + cost(T(v)); the
//               better of the arms that reach every object, else kInfeasible. Its plans
//               are in the general space whatever space was asked for.
//
// Exactness: exhaustive is exact over its space (under the costs it saw); TOM's tour is
// optimal over its matching when the TourSolver proves it (reported in
// SolveResult::tour_optimal). With lazy evaluation no method is exact any more (paper
// Section VI): the result is the first candidate that plans.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duet/base/enum_names.h"
#include "duet/base/termination.h"
#include "duet/core/motion_costs.h"
#include "duet/core/plan.h"
#include "duet/core/solution.h"
#include "duet/core/tour_solver.h"
#include "duet/core/transfer_graph.h"

namespace duet::core {

/// One candidate of a method.
struct Candidate {
  SolveStatus status = SolveStatus::kNoPlan;  ///< kSolved when `plan` holds a candidate
  Plan plan;
  double cost = kNoMotion;    ///< Eq. 4 cost under the costs the method saw
  bool tour_optimal = false;  ///< the ordering stage was solved to proven optimality
  std::string tour_method;    ///< TourResult::method of the tour stage (tom, single), else empty
  std::string message;        ///< why there is no candidate, when there is none
  /// The termination condition cut the method's search short and `plan` is the best it
  /// had (e.g. the MILP's incumbent at the time limit): the driver reports the plan
  /// with the status kTimeLimit / kInterrupted instead of kSolved.
  bool stopped = false;
  /// A proven lower bound on the optimum of the searched space under the costs the
  /// method saw (NaN: the method proves none; rearrangement_bound.h).
  double bound = std::numeric_limits<double>::quiet_NaN();
};

class RearrangementMethod {
 public:
  virtual ~RearrangementMethod() = default;
  /// Short name used in files and tables ("tom", "exhaustive", ...).
  virtual std::string name() const = 0;
  /// The space the method's plans belong to when `requested` was asked for.
  virtual PlanSpace searchedSpace(PlanSpace requested) const { return requested; }
  /// The next candidate under `costs`. Called once eagerly, or repeatedly by lazy
  /// evaluation with more motions blocked each time; a method may keep state between
  /// calls (the iterative TOM's temporary blocks, the random generator).
  virtual Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) = 0;
};

// --------------------------------------------------------------------------------------
// The methods.

class TomMethod : public RearrangementMethod {
 public:
  struct Options {
    TourSolver::Options tour;         ///< tour stage (start is set by TOM)
    int max_matching_retries = 1000;  ///< iterative TOM: temporary pair blocks at most
    /// Choose each matched transfer's orientation together with the tour: the pair's
    /// objects swapped between the arms (a lone object carried by the other arm) where
    /// that transfer is possible. Exactly (a generalised TSP over both orientations of
    /// every matched transfer, by the Noon-Bean transformation to an ATSP) while that
    /// tour has at most orientation_exact_max_nodes vertices (home + 2 per transfer:
    /// up to 30 matched transfers); above, the paper's. The plan is kept only when cheaper than the
    /// paper's (the matching's orientations, then the tour), so TOM's cost never rises.
    /// false: the paper's TOM.
    bool choose_orientations = true;
    int orientation_exact_max_nodes = 61;
  };
  TomMethod() : TomMethod(Options{}) {}
  explicit TomMethod(const Options& options) : options_(options) {}
  std::string name() const override { return "tom"; }
  /// Lazily (costs in CostMode::kEstimated) TOM does not give up while the driver's
  /// failed motions grow: when no matching or no tour is left, the temporary pair
  /// blocks are dropped once per new planner answer (they were guesses made under
  /// fewer known failures) and the iteration starts again; when that gives nothing,
  /// the candidate is the cheapest on the estimates of 50 random splits (other
  /// pairings, one-arm transfers) and, in the general space, the single-arm tour, all
  /// avoiding every failed motion. The driver plans it and blocks what fails, so the search goes
  /// on until a plan is found, the termination condition, or max_lazy_rounds.
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;

 private:
  Candidate proposeTom(MotionCosts& costs, PlanSpace space, const duet::Termination& term);
  Options options_;
  std::vector<PairBlock> temporary_;
  /// Matched pairs taken in their other orientation (objects swapped between the arms)
  /// after a failed tour: a pair is tried that way once before it is blocked, since the
  /// failed transits of one orientation say nothing about the other's.
  std::vector<PairBlock> flipped_;
  std::int64_t cleared_at_queries_ = -1;  ///< planner queries when temporary_ was last dropped
  std::unique_ptr<class RandomSplitMethod> fallback_;
};

class ExhaustiveMethod : public RearrangementMethod {
 public:
  struct Options {
    int max_objects = 14;  ///< refuse larger n (memory 2^n T doubles); ModelError beyond
  };
  ExhaustiveMethod() : ExhaustiveMethod(Options{}) {}
  explicit ExhaustiveMethod(const Options& options) : options_(options) {}
  std::string name() const override { return "exhaustive"; }
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;

 private:
  Options options_;
};

class RandomSplitMethod : public RearrangementMethod {
 public:
  struct Options {
    std::uint64_t seed = 1;  ///< generator seed (random.h, identical on every machine)
    int max_draws = 1;       ///< candidates drawn per proposal before giving up
    /// Under estimated costs (lazy evaluation): draws per proposal at least, so that a
    /// draw over a motion known to fail is replaced by another (no planner query spent).
    int lazy_max_draws = 1000;
    std::string name = "random";  ///< name() (random-redraw for the redrawing variant)
  };
  RandomSplitMethod() : RandomSplitMethod(Options{}) {}
  explicit RandomSplitMethod(const Options& options);
  std::string name() const override { return options_.name; }
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;

 private:
  Options options_;
  std::uint64_t state_;
};

class SingleArmMethod : public RearrangementMethod {
 public:
  struct Options {
    TourSolver::Options tour;  ///< ATSP over S and the objects (start is set here)
  };
  SingleArmMethod() : SingleArmMethod(Options{}) {}
  explicit SingleArmMethod(const Options& options) : options_(options) {}
  std::string name() const override { return "single"; }
  PlanSpace searchedSpace(PlanSpace) const override { return PlanSpace::kGeneral; }
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;

 private:
  Options options_;
};

/// The method named `name` ("tom", "milp", "exhaustive", "exhaustive-tree", "random",
/// "random-redraw", "single"), or nullptr. "milp" is MilpMethod (rearrangement_milp.h).
/// `seed` feeds the random split; `tour` configures the tour stage of TOM and of the
/// single-arm baseline (its start node is set by the method); `tom_orientations` is
/// TomMethod::Options::choose_orientations.
std::unique_ptr<RearrangementMethod> makeMethod(const std::string& name, std::uint64_t seed,
                                                const TourSolver::Options& tour = {},
                                                bool tom_orientations = true);

// --------------------------------------------------------------------------------------
// The driver.

enum class Evaluation {
  kEager,  ///< plan every motion the method looks at (paper: single shot)
  kLazy,   ///< Algorithm 2: search on estimates, plan the candidate, block failures
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(Evaluation) {
  return duet::EnumNames<Evaluation, 2>{{{Evaluation::kEager, "eager"}, {Evaluation::kLazy, "lazy"}}};
}

/// A snapshot of a running solve, for SolveOptions::progress.
struct SolveProgress {
  std::string method;  ///< RearrangementMethod::name()
  Evaluation evaluation = Evaluation::kEager;
  int rounds = 0;                    ///< candidates proposed so far
  std::int64_t planner_queries = 0;  ///< distinct planner queries of this solve so far
  std::int64_t failed_queries = 0;
  /// Eq. 4 cost of the best complete planned plan so far (NaN: none yet). The methods do
  /// not expose their incumbents while they run, so before the end this is NaN.
  double incumbent = std::numeric_limits<double>::quiet_NaN();
  /// A proven lower bound on the optimum of the searched space (NaN: none known).
  double bound = std::numeric_limits<double>::quiet_NaN();
  double elapsed_s = 0.0;  ///< wall time since the solve started, seconds
  bool final = false;      ///< the last report, made just before the driver returns
};

struct SolveOptions {
  PlanSpace space = PlanSpace::kGeneral;
  Evaluation evaluation = Evaluation::kEager;
  double time_limit_s = 300.0;  ///< seconds of wall time, > 0 (+infinity: none)
  /// The caller's termination condition (deadline + cancel flag); the solve stops at the
  /// earlier of it and time_limit_s. It reaches the method, the oracle's queries (see
  /// MotionOracle::setTermination), the tour solver and the MIP. Default: never.
  duet::Termination termination{};
  int max_lazy_rounds = 1000000;  ///< lazy evaluation: candidates tried at most
  /// Called on the solving thread while the solve runs: when a cost read or a planner
  /// query happens at least progress_interval_s after the previous report, after each
  /// lazy round at that pace, and once at the end (final = true). Cheap when empty; a
  /// report that throws aborts the solve with that exception.
  std::function<void(const SolveProgress&)> progress{};
  double progress_interval_s = 0.2;  ///< seconds between two reports at least
};

struct SolveResult {
  /// kSolved: the method ran to its end and `plan` is its answer. kTimeLimit /
  /// kInterrupted: the termination condition stopped it; `plan` is the best complete
  /// plan found before (has_plan) or there is none.
  SolveStatus status = SolveStatus::kNoPlan;
  std::string method;
  PlanSpace space = PlanSpace::kGeneral;  ///< the space searched
  Evaluation evaluation = Evaluation::kEager;
  bool has_plan = false;      ///< `plan` holds a complete, planned plan (always when kSolved)
  Plan plan;                  ///< valid when has_plan: planDefect(problem, plan, space) is nullopt
  double cost = kNoMotion;    ///< Eq. 4 cost of the planned motions (planCost), when has_plan
  bool tour_optimal = false;  ///< see Candidate::tour_optimal (last candidate)
  std::string tour_method;    ///< see Candidate::tour_method (last candidate)
  std::string message;        ///< why there is no plan
  int rounds = 0;             ///< candidates proposed (1 eagerly)
  std::size_t blocked_transfers = 0;
  std::size_t blocked_transits = 0;
  std::int64_t planner_queries = 0;  ///< distinct planner queries during this solve
  std::int64_t failed_queries = 0;
  double time_s = 0.0;           ///< wall time of the whole solve
  double planning_time_s = 0.0;  ///< of which inside the planner
  /// Candidate::bound of the last candidate: a proven lower bound on the optimum of the
  /// space (NaN: the method proves none).
  double bound = std::numeric_limits<double>::quiet_NaN();
  double combinatorialTime() const { return time_s - planning_time_s; }
};

/// Run `method` on `oracle`'s problem (see the header comment). Throws ModelError for
/// invalid options. A space with no plan on reach grounds gives kInfeasible. Returns
/// within about one motion query (or one MIP node) of the termination condition.
/// Reports to options.progress as it goes (see SolveOptions::progress).
SolveResult solveRearrangement(MotionOracle& oracle, RearrangementMethod& method,
                               const SolveOptions& options);

/// The solution file content of a result: for a result with a plan every operation with the
/// oracle's paths (all of them planned already, no new queries) and Eq. 4 costs, and
/// statistics time_s, combinatorial_time_s, planning_time_s, planner_queries, rounds.
Solution toSolution(MotionOracle& oracle, const SolveResult& result);

/// Eq. 4 lengths of every operation of `plan` from the oracle's answers (each motion
/// is queried, cached ones are reused). nullopt when one of them fails.
std::optional<std::vector<OperationLengths>> plannedLengths(MotionOracle& oracle, const Plan& plan);

}  // namespace duet::core
