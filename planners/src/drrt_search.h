#pragma once
// One dRRT* query (internal to duet_planners; the algorithm is described in
// duet/planners/drrt.h). DrrtPlanner::plan checks the arguments and runs a DrrtSearch;
// the search state (the tree, the best-first frontier, the best path so far, the
// random generator) lives here, and each step of an iteration is one member function.
//
// Limits. `budget` is the query's own limit (the outer termination condition narrowed
// by DrrtOptions::time_limit_s), polled once per iteration; `outer` is the caller's
// condition, also polled before each composite edge check inside an expansion (the
// expensive part of an iteration: for a 7-DOF arm one expansion may check hundreds
// of edges). When the search ends because `outer` says stop, the result has
// stopped = true; running out of the query's own budget is not a stop.
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "duet/base/termination.h"
#include "duet/core/random.h"
#include "duet/planners/drrt.h"

namespace duet::planners::detail {

class DrrtSearch {
 public:
  /// Costs closer than this (absolute, metres or radians) count as equal: a new best
  /// path must be cheaper by more, a node's bound must be below best - kCostTolerance to
  /// be added or expanded, and the lower-bound stop allows this much relative slack.
  static constexpr double kCostTolerance = 1e-12;

  /// The roadmaps are the planner's; start and goal are in range, options checked.
  DrrtSearch(DrrtPlanner& planner, const ArmPairSpace& space, const std::array<int, 2>& start,
             const std::array<int, 2>& goal, const DrrtOptions& options, const duet::Termination& outer);

  DrrtResult run();

 private:
  using Vec = std::array<double, 2>;
  using Composite = std::array<int, 2>;
  struct Node {
    Composite v{-1, -1};
    int parent = -1;
    Vec e{0.0, 0.0};  // arm lengths of the edge from the parent
    Vec g{0.0, 0.0};  // arm lengths from the start
    std::vector<int> children;
    int version = 0;  // bumped whenever g changes (stale frontier entries are skipped)
  };
  // One arm's move out of a vertex: to vertex `to` over roadmap edge `edge` (-1: stay).
  struct Move {
    int to = -1;
    int edge = -1;
    double length = 0.0;
  };
  // A tree node as parent (or rewiring child) of the new node, with the vectors through it.
  struct Candidate {
    std::pair<double, double> key;
    int node = -1;
    Vec g{0.0, 0.0};
    Vec e{0.0, 0.0};
    std::array<int, 2> edge{-1, -1};
  };
  // Best-first frontier entry: (bound f, node, version), lowest f first.
  struct Entry {
    double f;
    int node;
    int version;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && node > o.node); }
  };

  DrrtResult finish(DrrtStatus status);
  const State& stateOf(int k, int v) const { return rm_[static_cast<std::size_t>(k)]->state(v); }
  // Key of a composite vertex (the roadmaps may grow during the query).
  static std::int64_t idOf(const Composite& q) {
    return (static_cast<std::int64_t>(q[0]) << 32) | static_cast<std::uint32_t>(q[1]);
  }
  double hOf(int k, int v) const {
    return h_[static_cast<std::size_t>(k)]->dist[static_cast<std::size_t>(v)];
  }
  double heuristic(const Composite& q) const { return std::max(hOf(0, q[0]), hOf(1, q[1])); }
  double bound(const Composite& q, const Vec& g) const {
    return std::max(g[0] + hOf(0, q[0]), g[1] + hOf(1, q[1]));
  }
  Node& node(int n) { return nodes_[static_cast<std::size_t>(n)]; }
  /// The tree node of composite q, or -1.
  int find(const Composite& q) const;
  /// Appends q as a new tree node (no parent yet) and indexes it.
  int addNode(const Composite& q);

  bool endpointsValid() const;
  /// Moves of arm k out of v: staying first, then the roadmap edges not known invalid.
  void moves(int k, int v, std::vector<Move>& out) const;
  /// The composite edge from..to (arm edges `edge`, -1 for a staying arm) is valid.
  bool edgeValid(const Composite& from, const Composite& to, const std::array<int, 2>& edge);
  /// Re-parents node n under p (edge lengths e) and pushes the new lengths down its subtree.
  void reparent(int n, int p, const Vec& e);
  /// Best-first expansion of tree node c (see drrt.h).
  void expand(int c);
  /// The unexpanded node of lowest bound below best, or -1 (stale entries dropped).
  int nextFrontier();
  /// Keeps the best solution: the target node's current vector when it is cheaper.
  void checkTarget();
  /// Informed step from tree node `near`: each arm one vertex along its shortest path.
  Composite informedStep(int near);
  /// Random step: the tree node nearest to a random composite sample (returned) and the
  /// direction oracle's target q_new.
  int randomStep(Composite& q_new);
  /// Adds q_new (or re-parents it) with its best valid parent among its tree neighbours,
  /// then rewires those neighbours through it; sets last_ for an informed follow-up.
  /// False when no valid parent was found (the tree is unchanged).
  bool extend(const Composite& q_new, int near);
  /// The heuristic tables of the roadmaps in use (the planner's cached ones, or the
  /// query's own for a grown roadmap), recomputed when edges were found invalid.
  void refreshTables();
  /// best_ has reached the lower bound (when stop_at_lower_bound).
  bool atLowerBound() const;
  /// max_k h_k(start_k) on the roadmaps in use.
  double lowerBound() const { return std::max(hOf(0, start_[0]), hOf(1, start_[1])); }
  /// Densification round (kPaper): vertices added to each moving arm's own roadmap.
  void densify();
  /// kPaper: starts the certification sweep (every tree node enters the frontier).
  void startCertify();
  DrrtResult runSweep();
  DrrtResult runPaper();
  /// One informed or random expansion (kPaper, and kSweep's non-best-first share).
  void treeStep();
  /// Copies the edge checks of the query's own roadmaps back to the planner's.
  void syncEdgeChecks();
  /// The query's own limits or the outer condition say stop (before an iteration).
  bool limitReached();
  /// The outer condition says stop (checked inside expansions, before edge checks).
  bool outerStop();

  DrrtPlanner& planner_;
  std::array<Roadmap*, 2> rm_;
  const ArmPairSpace& space_;
  const Composite start_, goal_;
  const DrrtOptions& options_;
  const duet::Termination& outer_;
  const duet::Termination budget_;
  const duet::Termination::Clock::time_point t_begin_;
  std::array<std::unique_ptr<Roadmap>, 2> local_;  // kPaper: grown copies of the roadmaps
  std::array<ShortestPathTable, 2> local_h_;
  std::array<std::size_t, 2> local_h_invalid_{0, 0};
  std::array<bool, 2> local_h_dirty_{false, false};
  bool use_frontier_ = true;  // kSweep, and kPaper while certifying
  long last_gain_it_ = 0;     // iteration of the last improvement of best_

  DrrtResult r_;
  std::array<const ShortestPathTable*, 2> h_{nullptr, nullptr};
  std::vector<Node> nodes_;
  std::unordered_map<std::int64_t, int> index_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier_;
  core::Xoshiro256 rng_;
  double best_ = kUnreachable;
  int last_ = -1;  // node to continue the informed expansion from
  long it_ = 0;
  std::int64_t target_id_ = 0;
  std::array<std::vector<Move>, 2> mv_;  // scratch of extend
  std::vector<Candidate> cands_;
};

}  // namespace duet::planners::detail
