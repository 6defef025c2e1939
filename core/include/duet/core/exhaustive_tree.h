// duet — the paper's exhaustive search as a search tree (Section IV-A, Fig. 3, Eq. 5).
//
// The tree's root is S (both arms at home); a node at depth d is a sequence
// w_1 .. w_d of disjoint transfers of the plan space, its children are the transfers
// w_{d+1} disjoint from all of them (in the paired space an idle-arm transfer only as
// the last, odd transfer), and a leaf is a sequence that moves every object. Each edge
// is a transit M(w_d -> w_{d+1}), each node a transfer T(w_{d+1}); a leaf adds
// M(w_m -> S). The search expands every branch depth first and keeps the cheapest leaf
// under the Eq. 4 cost
//     cost(w_1 .. w_m) = sum_d [cost(M(w_{d-1} -> w_d)) + cost(T(w_d))] + cost(M(w_m -> S)).
// For even n in the paired space the tree has Eq. 5's
//     nP2 + nP2 (n-2)P2 + ... + nP2 (n-2)P2 ... 2P2
// nodes below the root and n! leaves.
//
// Plan reuse: a motion that appears on many branches is planned once (the oracle's
// cache behind MotionCosts, and a local table of the transits already read), so the
// distinct planner queries are Eq. 6's, as for the memoised programme `exhaustive`
// (rearrangement.h). What differs is the combinatorial work: the tree visits every
// branch, O(n!) for the paired space, where the programme merges equal subtrees.
// No pruning: a branch whose motion is impossible or failed (+infinity) is cut, every
// other branch is expanded to its leaf, as the paper describes.
//
// Both are exact over the space under the costs they see, so they return plans of the
// same cost. When the termination condition stops the search, the best leaf found so
// far is returned as a stopped candidate (Candidate::stopped).
#pragma once

#include <string>

#include "duet/core/rearrangement.h"

namespace duet::core {

class ExhaustiveTreeMethod : public RearrangementMethod {
 public:
  std::string name() const override { return "exhaustive-tree"; }
  /// Throws ModelError beyond 30 objects (the moved set is a 32-bit mask).
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;
};

}  // namespace duet::core
