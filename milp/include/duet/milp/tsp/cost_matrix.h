// duet — dense cost matrix and tours for the (asymmetric) travelling salesman
// problem.
//
// A CostMatrix holds c(i, j) for an ordered pair of nodes 0 <= i, j < n, row-major
// (c(i, j) = cost of the arc i -> j). +infinity marks a forbidden arc. The
// diagonal c(i, i) is never used by any TSP routine (TSPLIB files store anything
// there); readers store 0 on it. The matrix is symmetric for a symmetric TSP; all
// routines accept both.
//
// A Tour is a cyclic order of all n nodes, tour[0] being the start node; its
// length is sum_k c(tour[k], tour[(k+1) mod n]) (the closing arc included).
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace duet::milp::tsp {

inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

class CostMatrix {
 public:
  CostMatrix() = default;
  /// An n x n matrix filled with `fill`. Throws ModelError for n < 0.
  explicit CostMatrix(int n, double fill = 0.0);

  [[nodiscard]] int size() const { return n_; }
  [[nodiscard]] double operator()(int i, int j) const {
    return data_[static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j)];
  }
  double& operator()(int i, int j) {
    return data_[static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j)];
  }
  /// Row-major storage, size n*n.
  [[nodiscard]] std::span<const double> data() const { return data_; }

  /// True when c(i, j) == c(j, i) for all i != j (exact comparison).
  [[nodiscard]] bool isSymmetric() const;
  /// Throws ModelError when an off-diagonal entry is NaN or -infinity.
  void validate() const;

 private:
  int n_ = 0;
  std::vector<double> data_;
};

using Tour = std::vector<int>;

/// True when `tour` lists each of 0..n-1 exactly once.
[[nodiscard]] bool isHamiltonianCycle(int n, std::span<const int> tour);

/// Length of the closed tour (closing arc included); +infinity if it uses a
/// forbidden arc. Throws ModelError when `tour` is not a permutation of 0..n-1.
/// A tour of one node has length 0. O(n).
[[nodiscard]] double tourLength(const CostMatrix& cost, std::span<const int> tour);

/// The tour rotated so that it starts at `start` (same cycle, same direction).
[[nodiscard]] Tour rotateToStart(std::span<const int> tour, int start);

}  // namespace duet::milp::tsp
