// duet — the open nodes of the branch-and-cut search and the choice of the
// next node (internal).
//
// Node selection: best bound (smallest node bound, ties by creation order),
// except depth-first before the first incumbent and while more than
// Options::max_open_nodes are open (then the deepest node, latest created,
// among the first few thousand by bound). Plunging: after a branching the
// preferred child is processed next, without going through the open set,
// while its bound is within plunge_gap_fraction of the gap,
//     child bound <= best open bound + plunge_gap_fraction * (cutoff - best open bound)
// (always before the first incumbent), at most max_plunge_depth times in a row.
// A plunge child is processed warm: the LP still holds its parent's final state.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include "mip/search_types.h"

namespace duet::milp::mip {

/// Depth-first selection looks at the first this many open nodes (by bound) at most.
inline constexpr std::size_t kDepthFirstScanLimit = 4096;

class NodeQueue {
 public:
  explicit NodeQueue(const MipSolver::Options& opt) : opt_(opt) {}

  /// A fresh node id (creation order).
  std::int64_t newId() { return next_id_++; }

  /// Whether there is a node to process (a plunge child or an open node).
  [[nodiscard]] bool hasWork() const { return next_.has_value() || !open_.empty(); }
  [[nodiscard]] bool hasPlungeChild() const { return next_.has_value(); }
  /// Bound of the plunge child, +inf without one.
  [[nodiscard]] double plungeChildBound() const { return next_ ? next_->bound : kInf; }
  /// Smallest bound of the open nodes (the plunge child not included), +inf when none.
  [[nodiscard]] double bestOpenBound() const { return open_.empty() ? kInf : open_.begin()->bound; }
  /// Open nodes (the plunge child not included).
  [[nodiscard]] std::size_t size() const { return open_.size(); }
  [[nodiscard]] bool empty() const { return open_.empty(); }

  void push(Node&& node);
  /// Moves the plunge child (if any) to the open set.
  void parkPlungeChild();

  /// The next node to process: the plunge child when there is one (*warm set
  /// true), else one chosen from the open set (*warm false, the plunge ends).
  Node take(bool has_incumbent, bool* warm);

  /// After the root's branching: the first child becomes the plunge child, the second is open.
  void startPlunge(std::vector<Node>& children);
  /// After a branching: the first child (the preferred one) becomes the plunge
  /// child when the plunge goes on, the others are open.
  void addChildren(std::vector<Node>& children, double cutoff, bool has_incumbent);

 private:
  struct Key {
    double bound;
    std::int64_t id;
    bool operator<(const Key& o) const { return bound < o.bound || (bound == o.bound && id < o.id); }
  };
  std::set<Key>::iterator selectDepthFirst();

  const MipSolver::Options& opt_;
  std::set<Key> open_;
  std::unordered_map<std::int64_t, Node> nodes_;
  std::optional<Node> next_;  ///< the plunge child
  std::int64_t next_id_ = 0;
  int plunge_depth_ = 0;
};

}  // namespace duet::milp::mip
