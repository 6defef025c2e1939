#pragma once
// dRRT*: anytime, informed search over the implicit tensor product of two arms'
// roadmaps (Shome, Solovey, Dobson, Halperin, Bekris, Autonomous
// Robots 2019). Generic over the configuration space (config_space.h).
//
// The tensor roadmap. Its vertices are pairs (v0, v1) of roadmap vertices; (u0, u1)
// and (v0, v1) are adjacent when, for each arm, u_k == v_k (the arm stays) or u_k - v_k
// is a roadmap edge, and not both arms stay. The composite edge moves both arms
// synchronously along their roadmap edges (ArmPairSpace::pairEdgeValid). It is valid
// when every moving arm's roadmap edge is valid (checked lazily, roadmap.h) and the
// arms do not collide on it. The product is never built: neighbours are enumerated.
//
// Cost (paper Eq. 4). A tree node carries the vector g = (L0, L1) of the two arms'
// arc lengths from the start; the cost of a path is max(L0, L1), the Eq. 4 cost of the
// operation, and an arm that waits adds nothing. Max-of-sums is not additive over
// edges, so the tree uses two rules that keep every node's cost from ever increasing:
//   * best parent: a new node takes, among its tensor neighbours already in the tree,
//     the one minimising key(g_parent + edge) = (max(L0, L1), L0 + L1) lexicographic,
//     whose composite edge is valid (candidates tried in key order);
//   * rewiring: a tree neighbour w is re-parented through the new node only when the
//     new vector is componentwise <= g_w with a smaller sum (Pareto improvement); the
//     improvement is propagated to w's subtree, so all costs there decrease too (an
//     ancestor can never satisfy this, so no cycles arise).
// The returned cost is exactly max(L0, L1) of the returned path (a dominated-rewiring
// search is a heuristic for the non-additive objective, not a label-setting optimum).
//
// Heuristic. Per arm a Dijkstra table from the arm's goal vertex (roadmap.h):
// h_k(v) = roadmap distance to the goal (a lower bound on any roadmap walk; edges
// found invalid are excluded when the table is recomputed). The lower bound of a
// node is f = max(g0 + h0, g1 + h1); nodes with f >= best cost are not added
// (pruning), and the search stops early when the best cost reaches
// max(h0(start0), h1(start1)) (optimal over the roadmaps).
//
// Two modes (DrrtOptions::mode).
//
// kPaper (the default; Shome et al. 2019, Algorithms 1-2). One iteration:
//   * Informed: if the last iteration added or improved a node whose heuristic
//     max(h0, h1) is below its parent's (and at the first iteration, from the start),
//     expand from it toward the goal: each arm steps to the next vertex of its shortest
//     path to its goal (an arm at its goal stays) -- the tensor neighbour that best
//     follows the per-arm heuristics.
//   * Otherwise random: draw a random composite sample (each arm from its space's
//     sampler), take the tree node nearest to it (composite Euclidean metric over the
//     arms' distances; linear scan) and apply the direction oracle: each arm steps to the
//     roadmap neighbour whose direction is closest in angle to its sample, or stays
//     with probability stay_probability.
//   * The step's target q_new gets its best parent (as above), is added (or
//     re-parented when already in the tree and the new vector dominates), and its tree
//     neighbours are rewired through it.
//   * Densification: every densify_every iterations each moving arm's roadmap gains
//     densify_batch valid uniform samples (a copy of the planner's roadmap owned by the
//     query, so queries stay independent), each joined to its k nearest vertices with
//     k = ceil(e (1 + 1/d) ln n) for the grown vertex count n (PRM*: the ball holding the
//     k nearest shrinks like (log n / n)^(1/d)); new edges are checked lazily. A sample x
//     with d(s_k, x) + d(x, g_k) >= best cannot lie on a cheaper path of arm k and is
//     not added (informed sampling, Gammell et al. 2014). The heuristic tables are then
//     recomputed on the grown roadmaps. Shome et al. prove asymptotic optimality for
//     per-arm PRM* roadmaps whose size grows without bound; this is what lets the cost
//     tend to the continuous optimum rather than the fixed roadmaps' (kSweep's) one.
//   * Stops: the iteration or time limit; the best cost reaching the lower bound
//     max_k h_k(start_k) of the current roadmaps (optimal over them: their tensor
//     product has no cheaper path); and, after `patience` iterations without a cheaper
//     solution, the certification: densification stops and a fresh best-first sweep
//     (as kSweep, pruned by the best cost so far) runs until its certificate holds --
//     then no path over the current roadmaps is cheaper (or none exists, when nothing
//     was found), so the query ends.
//
// kSweep (best-first sweep over the fixed roadmaps). Every node whose vector is set or
// changed enters a frontier ordered by its bound f. With probability
// best_first_probability (when no informed step is pending) an iteration
// pops the frontier's lowest-f node c and relaxes all its tensor neighbours q: q is
// added with parent c when its bound through c is below the best cost, or re-parented
// to c on a Pareto improvement (valid edges only) -- an A*-like sweep that finds the
// waiting manoeuvres (one arm into a side pocket) that random expansion rarely
// proposes; otherwise the iteration is an informed or random step as above. Since the
// Dijkstra heuristics are consistent, a neighbour's bound is never below its parent's;
// so when no frontier node with f < best is left, no iteration could add a node that
// improves the best cost: the search stops with converged = true (with a solution: the
// best path is final for these roadmaps; without one: no path exists in the tensor
// roadmap). No densification.
//
// The best solution is kept as an explicit path; it only changes when a strictly
// cheaper one is found, so the reported cost never increases with more iterations.
//
// Limits: the time limit (default 3 s, as in the paper) and an iteration limit
// (deterministic runs: with a time limit the iteration count depends on the machine);
// the caller's termination condition (duet/base/termination.h) bounds both: the time
// limit is term.within(time_limit_s), and a search that `term` cuts short reports
// stopped (undecided, not a failure).
// The same roadmaps, query and seed with an iteration limit and no time limit give the
// same path. Fixed arms (fixed[k]) never leave their start (start must equal goal):
// an idle arm stays. Complexity per iteration: O(T) for the nearest tree node (T tree
// nodes) plus O(deg0 * deg1 log) for the tensor neighbourhood; a densification round
// O(batch * n d) (brute-force neighbours) plus two Dijkstra runs.
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "duet/base/enum_names.h"
#include "duet/core/solution.h"
#include "duet/planners/config_space.h"
#include "duet/planners/roadmap.h"

namespace duet {
class Termination;  // duet/base/termination.h
}  // namespace duet

namespace duet::planners {

/// Which dRRT* runs (see the header comment and docs/drrt.md).
enum class DrrtMode {
  kPaper,  ///< Shome et al. 2019: informed and random expansions, rewiring, densifying roadmaps
  kSweep,  ///< best-first sweep over the fixed roadmaps with its convergence certificate
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(DrrtMode) {
  return duet::EnumNames<DrrtMode, 2>{{{DrrtMode::kPaper, "paper"}, {DrrtMode::kSweep, "sweep"}}};
}

struct DrrtOptions {
  DrrtMode mode = DrrtMode::kPaper;
  /// Wall-clock budget per query; <= 0: none (then max_iterations > 0). The search
  /// polls term.within(time_limit_s), `term` the caller's termination condition.
  double time_limit_s = 3.0;
  long max_iterations = 0;          ///< 0: unlimited
  std::uint64_t seed = 1;           ///< random expansion and densification samples
  bool stop_at_lower_bound = true;  ///< stop once best cost == max_k h_k(start)
  /// kSweep: share of iterations that expand the tree node of lowest bound.
  double best_first_probability = 1.0;
  /// Stop when the convergence certificate holds (kSweep; kPaper after `patience`).
  bool certify = true;
  double stay_probability = 0.1;            ///< random expansion: chance that an arm stays
  std::array<bool, 2> fixed{false, false};  ///< an arm that must stay at its start
  /// kPaper: after this many iterations without a cheaper solution (counted from the
  /// later of the first solution and the last improvement; from the start while there
  /// is none) the densification stops and a best-first sweep of the current roadmaps
  /// certifies the result (when `certify`); 0: never.
  long patience = 400;
  /// kPaper: every densify_every iterations each moving arm's roadmap (a copy owned by
  /// the query) gains densify_batch vertices, joined PRM*-style; 0: fixed roadmaps.
  long densify_every = 50;
  int densify_batch = 8;
  /// The defaults without densification: for callers whose length estimates are the
  /// fixed roadmaps' shortest-path distances (a grown roadmap can be shorter).
  static DrrtOptions withFixedRoadmaps() {
    DrrtOptions o;
    o.densify_every = 0;
    return o;
  }
};

/// Outcome (append only).
enum class DrrtStatus {
  kFound,            ///< a path was found (the best within the limits)
  kNotFound,         ///< no path within the limits
  kInvalidEndpoint,  ///< a start or goal vertex is invalid, or the arms collide there
  kUnreachable,      ///< some arm's goal is not connected to its start in its roadmap
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(DrrtStatus) {
  return duet::EnumNames<DrrtStatus, 4>{{{DrrtStatus::kFound, "found"},
                                         {DrrtStatus::kNotFound, "not_found"},
                                         {DrrtStatus::kInvalidEndpoint, "invalid_endpoint"},
                                         {DrrtStatus::kUnreachable, "unreachable"}}};
}

struct DrrtResult {
  DrrtStatus status = DrrtStatus::kNotFound;
  /// Composite vertices from start to goal (roadmap vertex of arm 0, of arm 1).
  std::vector<std::array<int, 2>> path;
  std::array<double, 2> lengths{0.0, 0.0};  ///< arc length of each arm along path
  double cost = 0.0;                        ///< max(lengths): the Eq. 4 length of the operation
  double lower_bound = 0.0;                 ///< max_k h_k(start_k)
  long iterations = 0;
  long first_solution_iteration = -1;
  bool converged = false;  ///< stopped by the convergence certificate
  /// The caller's termination condition cut the search short (not the query's own
  /// time or iteration limit). The search is undecided: `status` and `path` are what it
  /// had found so far (a kFound path is valid but may not be the one the full budget
  /// gives). Callers treat a stopped query as neither planned nor failed.
  bool stopped = false;
  double time_s = 0.0;
  std::size_t tree_size = 0;
  /// (iteration, cost) at every improvement of the best solution.
  std::vector<std::pair<long, double>> improvements;
  /// Wall seconds since the query began at each improvement (parallel to improvements).
  std::vector<double> improvement_times_s;
  /// States of `path`, per arm (with densification, `path` names vertices of the query's
  /// own grown roadmaps, which the planner's roadmaps do not have).
  std::array<std::vector<State>, 2> states;
  /// Expansions by kind: informed steps toward the goal, random steps (direction
  /// oracle), best-first expansions (kSweep, and kPaper's certification sweep).
  long informed_expansions = 0;
  long random_expansions = 0;
  long best_first_expansions = 0;
  long rewires = 0;                         ///< tree nodes re-parented through a new node
  std::array<int, 2> added_vertices{0, 0};  ///< densification: vertices added per arm
  long certify_iteration = -1;              ///< kPaper: iteration the certification sweep began (-1: never)
};

class DrrtPlanner {
 public:
  /// Roadmaps and space must outlive the planner; the roadmaps' lazy edge states are
  /// updated by the search (so later queries reuse the checks).
  DrrtPlanner(Roadmap& arm0, Roadmap& arm1, const ArmPairSpace& space);

  /// Plans from composite vertex `start` to `goal`. Throws duet::InputError on
  /// vertex indices out of range, bad options or a fixed arm with start != goal.
  DrrtResult plan(const std::array<int, 2>& start, const std::array<int, 2>& goal,
                  const DrrtOptions& options);
  /// The same, stopping early (result.stopped) when `term` says stop: polled before every
  /// iteration and before each composite edge check. The query's own limit is then
  /// term.within(options.time_limit_s). The three-argument form never stops early.
  DrrtResult plan(const std::array<int, 2>& start, const std::array<int, 2>& goal, const DrrtOptions& options,
                  const duet::Termination& term);

  /// Dijkstra table of arm `arm` from vertex `v` (computed on first use, cached;
  /// recomputed when edges were found invalid since).
  const ShortestPathTable& table(int arm, int v);

  Roadmap& roadmap(int arm) { return *roadmaps_[static_cast<std::size_t>(arm)]; }

  /// Timed waypoints of a result's path (its `states`), as timedPaths below.
  std::array<std::vector<core::Waypoint>, 2> timedPaths(const DrrtResult& result, double speed) const;

 private:
  std::array<Roadmap*, 2> roadmaps_;
  const ArmPairSpace& space_;
  std::array<std::map<int, ShortestPathTable>, 2> tables_;
  std::array<std::map<int, std::size_t>, 2> table_checks_;  // invalid-edge count when built
};

/// Timed waypoints of a composite path: arm k moves along its roadmap states; both arms
/// share the time stamps, each composite edge lasting max(l0, l1) / speed (the longer
/// motion at full speed). Interior waypoints where an arm does not move are dropped.
std::array<std::vector<core::Waypoint>, 2> timedPaths(const Roadmap& arm0, const Roadmap& arm1,
                                                      const std::vector<std::array<int, 2>>& path,
                                                      double speed);

}  // namespace duet::planners
