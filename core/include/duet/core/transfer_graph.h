// duet — the transfer graph and its minimum-weight perfect matching (paper Section V,
// Eq. 9, Lemmas 2-3; Algorithm 1 lines 1-2), and the transit graph (Eq. 10, line 3).
//
// Transfer graph. Directed: one vertex per object, arc (i, j) = transfer w = (i, j)
// (arm 0 carries i, arm 1 carries j), cost(T(w)) from a MotionCosts (Eq. 4). The
// undirected graph G_U keeps, for every pair {i, j}, the cheaper orientation:
//     c_U(i, j) = min(cost(T(i, j)), cost(T(j, i))).
// Transfers that are not possible (an arm would carry an object it does not reach) or
// blocked / failed have cost +infinity and so never enter G_U.
//
// Plan spaces (plan.h) and idle transfers (NO_ACT) as dummy vertices:
//   * paired, n even: G_U on the n objects; every perfect matching is a set of n/2
//     paired transfers.
//   * paired, n odd:  one dummy vertex d; edge {i, d} costs the cheaper idle transfer
//     of i: min(cost(T(i, idle)), cost(T(idle, i))). A perfect matching leaves exactly
//     one object to an idle transfer.
//   * general: one dummy d_i per object; edge {i, d_i} costs i's cheaper idle transfer,
//     edges {d_i, d_j} cost 0, no edge {i, d_j} for j != i. A perfect matching is a
//     set of pairs plus a set S of objects matched to their own dummy (transferred
//     alone); the n - |S| unused dummies are even in number and pair up at cost 0. So
//     perfect matchings correspond one-to-one (up to the 0-cost dummy pairs) to the
//     transfer sets of the general space, with equal cost.
// The minimum-weight perfect matching (core/matching.h, LEMON's blossom) is therefore
// a minimum-cost set of transfers of the space (Lemma 3). O(V^3)-ish with V = n, n + 1
// or 2n vertices; nP2 (+ 2n idle) transfer cost evaluations.
#pragma once

#include <vector>

#include "duet/base/termination.h"

#include "duet/core/motion_costs.h"
#include "duet/core/plan.h"

namespace duet::core {

/// Every possible transfer of `space` for `problem` (reach respected): all ordered
/// pairs (i, j), i != j, and, in the general space or the paired space with odd n, the
/// idle transfers (i, idle) and (idle, i). Order: pairs by (i, j), then idle ones.
std::vector<Transfer> possibleTransfers(const Problem& problem, PlanSpace space);

/// Why `space` has no plan for `problem` on reach grounds alone, or nullopt. The
/// paired space needs the two arms' shares k_0 + k_1 = n with |k_0 - k_1| = n mod 2,
/// where arm 0's share must contain every object only arm 0 reaches (a of them) and
/// arm 1's every object only arm 1 reaches (b): some k_0 in {floor(n/2), ceil(n/2)}
/// with a <= k_0 <= n - b.
std::optional<std::string> spaceInfeasibility(const Problem& problem, PlanSpace space);

/// One pair {u, v} of objects kept out of the matching (both orientations): the
/// iterative TOM's temporary blocks (paper Section VI). v may be kIdle (the object's
/// idle transfers).
struct PairBlock {
  int u = kIdle;
  int v = kIdle;
  friend auto operator<=>(const PairBlock&, const PairBlock&) = default;
};

struct TransferMatching {
  bool found = false;               ///< a perfect matching exists (finite costs only)
  std::vector<Transfer> transfers;  ///< the matched transfers, cheaper orientation each
  double cost = 0.0;                ///< sum of their Eq. 4 costs (the matching's weight)
  bool stopped = false;             ///< the termination condition stopped the matching
  int pricing_rounds = 0;           ///< sparse path: candidate graphs solved (0: dense path)
};

/// How matchTransfers solves the matching.
///
/// Dense (n <= dense_max_objects): LEMON's blossom on the whole transfer graph, with
/// its V x V cost matrix (O(V^2) memory).
///
/// Sparse (larger n): a candidate graph keeps, for every object i, the `candidates`
/// pairs {i, j} of least  c_U(i, j) - s_j / 2  (s_j = j's idle cost in the general
/// space, 0 otherwise: a partner worth pairing with), every idle edge {i, d_i}, and
/// O(n log n) 0-cost dummy edges {d_a, d_(a + 2^t mod n)}. Its minimum perfect matching
/// comes with an optimal dual (y, z) (matching.h, SparseMatching). Pricing then
/// evaluates every edge of the complete transfer graph once more, without storing it:
/// an edge of negative reduced cost is added and the candidate graph re-solved; when
/// none is left, (y, z) is dual feasible on the complete graph and complementary
/// slackness holds, so the matching is a minimum-cost transfer set of the space, as
/// the dense one (up to the dual tolerance 1e-9 W per edge). A candidate graph
/// without a perfect matching gets 4 x the candidates (at n - 1 it is complete).
/// Memory O(n k + V) besides the cost evaluations (and the kept c_U, see below); time
/// O(n^2) evaluations in the first round, and in each other one unless kept.
struct MatchTransfersOptions {
  int dense_max_objects = 200;
  int candidates = 8;
  /// The sparse path keeps every pair's c_U (8 bytes each) when there are at most this
  /// many pairs (default: 512 MB, n up to about 11 300), instead of evaluating the pairs
  /// again in every pricing round.
  double max_stored_pairs = 64.0 * 1024 * 1024;
  /// Honoured between the pricing rounds and every few rows of a pass: when it says
  /// stop, the result has found = false and stopped = true.
  duet::Termination termination{};
};

/// Minimum-cost transfer set of `space` (see the header comment), skipping the pairs
/// in `excluded`. Evaluates each possible transfer through `costs` (the sparse path
/// evaluates them again in each pricing round: cached queries, or estimates).
TransferMatching matchTransfers(MotionCosts& costs, PlanSpace space, const std::vector<PairBlock>& excluded,
                                const MatchTransfersOptions& options);
inline TransferMatching matchTransfers(MotionCosts& costs, PlanSpace space,
                                       const std::vector<PairBlock>& excluded = {}) {
  return matchTransfers(costs, space, excluded, MatchTransfersOptions{});
}

}  // namespace duet::core
