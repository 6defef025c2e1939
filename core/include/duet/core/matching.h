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
  static PerfectMatchingResult solve(int n, const std::vector<double>& cost) { return solve(n, cost, Options{}); }
};

}  // namespace duet::core
