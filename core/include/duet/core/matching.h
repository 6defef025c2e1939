// duet — minimum-weight perfect matching (paper Section V, Eq. 9: TOM pairs the
// objects into synchronous transfers by a minimum-cost perfect matching of the
// transfer graph).
//
// Given an undirected graph on n nodes (n even) by a symmetric cost matrix
// c (row-major, n x n, c(i, j) = c(j, i); +infinity = no edge; the diagonal is
// ignored), find a perfect matching M (every node in exactly one edge of M)
// minimising  sum_{ {i,j} in M } c(i, j).  If the finite edges admit no perfect
// matching the status is `infeasible`. Callers that need to leave nodes single
// (idle transfers in the general plan space, odd n) add dummy nodes themselves.
//
// Method: Edmonds' weighted blossom algorithm as implemented by LEMON 1.3
// (lemon::MaxWeightedPerfectMatching, Edmonds 1965; Galil 1986), run on the
// weights w(i, j) = W - c(i, j) with W = 1 + max finite c, so a maximum-weight
// perfect matching under w is a minimum-cost one under c (every perfect matching
// has n/2 edges). O(n m log n) time for m finite edges, O(n + m) memory.
// Costs are doubles; the cost reported is recomputed from c over the matching.
//
// This header is C++17 so that its implementation can be compiled as C++17
// (LEMON's maps do not compile as C++20).
#pragma once

#include <stdexcept>
#include <vector>

#include "duet/base/error.h"

namespace duet::core {

/// Invalid input to the matching (odd n, wrong matrix size, asymmetric or NaN costs).
class MatchingError : public duet::InputError {
 public:
  using duet::InputError::InputError;
};

enum class MatchingStatus {
  kOptimal,     ///< mate is a minimum-cost perfect matching
  kInfeasible,  ///< the finite edges admit no perfect matching
};

struct PerfectMatchingResult {
  MatchingStatus status = MatchingStatus::kInfeasible;
  std::vector<int> mate;  ///< mate[i] = node matched to i; empty when infeasible
  double cost = 0.0;      ///< sum of c over the matched edges; +inf when infeasible
};

class MinWeightPerfectMatching {
 public:
  struct Options {
    /// Largest |c(i,j) - c(j,i)| accepted (absolute, in cost units); the
    /// smaller of the two is used. Larger differences throw MatchingError.
    double symmetry_tolerance = 1e-9;
  };

  /// `cost` is n x n row-major. Throws MatchingError when n is odd or negative,
  /// cost.size() != n*n, or an off-diagonal entry is NaN, -inf or asymmetric
  /// beyond the tolerance.
  static PerfectMatchingResult solve(int n, const std::vector<double>& cost, const Options& options);
  static PerfectMatchingResult solve(int n, const std::vector<double>& cost) {
    return solve(n, cost, Options{});
  }
};

/// One edge of a sparse matching instance: {u, v}, u != v, of cost `cost` (finite).
struct MatchingEdge {
  int u = 0;
  int v = 0;
  double cost = 0.0;
};

/// Minimum-cost perfect matching on an edge list, with the optimal dual it ends with,
/// so that a caller can prove a matching of a sparse candidate graph optimal for a
/// larger (e.g. complete) graph it never builds.
///
/// LP duality (Edmonds 1965). For the weights w(e) = W - c(e) (W = 1 + max |c| over the
/// given edges) the blossom algorithm ends with node potentials y_v and odd-set
/// potentials z_B >= 0 on a laminar family of odd node sets B with
///     y_u + y_v + sum_{B contains u and v} z_B >= w(u, v)   for every given edge,
/// with equality on the matched edges and z_B > 0 only on sets the matching leaves
/// with one edge out of their interior (|B| - 1)/2 times. The same (y, z) is then a
/// feasible dual for ANY graph on the same nodes whose extra edges {u, v} satisfy
///     reducedCost(u, v, c) = c - W + y_u + y_v + sum_{B contains u, v} z_B >= 0,
/// and complementary slackness still holds, so the matching is a minimum-cost
/// perfect matching of the larger graph too. A negative reduced cost marks an edge
/// that must be added (and the instance re-solved) before that conclusion.
/// Duals are floating point: callers compare with a tolerance (a few 1e-9 W).
class SparseMatching {
 public:
  /// Perfect matching (exposure empty): minimise the cost of a perfect matching.
  /// With exposure (one finite cost s_v per node): any matching, minimising
  ///     sum_{matched e} c(e) + sum_{unmatched v} s_v,
  /// solved as a maximum-weight matching under w(u, v) = s_u + s_v - c(u, v) whose
  /// dual has y_v >= 0, z_B >= 0 and y_u + y_v + sum z_B >= w(u, v); the reduced cost
  /// below then uses s_u + s_v in place of W. Never infeasible; mate[v] = -1 for an
  /// unmatched node, and n may be odd.
  /// Throws MatchingError for odd (perfect) / negative n, an endpoint out of range, a
  /// loop, a NaN / infinite cost or exposure cost, or exposure.size() != n. Parallel
  /// edges are allowed (the cheaper one matters).
  void solve(int n, const std::vector<MatchingEdge>& edges, const std::vector<double>& exposure = {});

  MatchingStatus status() const { return status_; }
  const std::vector<int>& mate() const { return mate_; }  ///< empty when infeasible; -1: unmatched
  double cost() const { return cost_; }                   ///< sum over the matched edges
  double shift() const { return shift_; }                 ///< W above
  /// reducedCost as above (optimal status only). O(1) when y_u + y_v alone already
  /// proves it non-negative, O(depth of the blossom family) otherwise.
  double reducedCost(int u, int v, double c) const;
  /// c - W + y_u + y_v: a lower bound on reducedCost (the z_B are >= 0).
  double nodeReducedCost(int u, int v, double c) const {
    return c - base(u, v) + y_[static_cast<std::size_t>(u)] + y_[static_cast<std::size_t>(v)];
  }

 private:
  struct Blossom {
    int begin = 0;
    int end = 0;
    double z = 0.0;
    int parent = -1;          ///< the smallest blossom strictly containing this one
    int depth = 0;            ///< number of blossoms strictly containing it
    double cumulative = 0.0;  ///< z of this blossom and of all that contain it
  };
  double base(int u, int v) const {
    return exposure_.empty()
               ? shift_
               : exposure_[static_cast<std::size_t>(u)] + exposure_[static_cast<std::size_t>(v)];
  }
  template <class Algorithm, class Graph, class NodeIndex, class EdgeCost>
  void extract(const Algorithm& algorithm, const Graph& graph, const std::vector<typename Graph::Node>& nodes,
               const NodeIndex& index, const EdgeCost& cost, bool perfect);

  MatchingStatus status_ = MatchingStatus::kInfeasible;
  std::vector<double> exposure_;
  std::vector<int> mate_;
  double cost_ = 0.0;
  double shift_ = 0.0;
  std::vector<double> y_;
  std::vector<int> inner_;  ///< node -> its innermost blossom, -1 if in none
  std::vector<Blossom> blossoms_;
};

}  // namespace duet::core
