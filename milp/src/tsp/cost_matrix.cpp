#include "duet/milp/tsp/cost_matrix.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "duet/milp/errors.h"

namespace duet::milp::tsp {

CostMatrix::CostMatrix(int n, double fill) : n_(n) {
  if (n < 0) throw ModelError("CostMatrix: size n = " + std::to_string(n) + " is negative");
  data_.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), fill);
}

bool CostMatrix::isSymmetric() const {
  for (int i = 0; i < n_; ++i)
    for (int j = i + 1; j < n_; ++j)
      if ((*this)(i, j) != (*this)(j, i)) return false;
  return true;
}

void CostMatrix::validate() const {
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) {
      if (i == j) continue;
      const double c = (*this)(i, j);
      if (std::isnan(c) || c == -kForbidden)
        throw ModelError("CostMatrix: entry c(" + std::to_string(i) + ", " + std::to_string(j) +
                         ") = " + std::to_string(c) + " is NaN or -inf");
    }
}

bool isHamiltonianCycle(int n, std::span<const int> tour) {
  if (n < 0 || static_cast<int>(tour.size()) != n) return false;
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (int v : tour) {
    if (v < 0 || v >= n || seen[static_cast<std::size_t>(v)]) return false;
    seen[static_cast<std::size_t>(v)] = 1;
  }
  return true;
}

double tourLength(const CostMatrix& cost, std::span<const int> tour) {
  const int n = cost.size();
  if (!isHamiltonianCycle(n, tour))
    throw ModelError("tourLength: tour of size " + std::to_string(tour.size()) +
                     " is not a permutation of 0.." + std::to_string(n - 1));
  if (n <= 1) return 0.0;
  double len = 0.0;
  for (int k = 0; k < n; ++k)
    len += cost(tour[static_cast<std::size_t>(k)], tour[static_cast<std::size_t>((k + 1) % n)]);
  return len;
}

Tour rotateToStart(std::span<const int> tour, int start) {
  Tour out(tour.begin(), tour.end());
  auto it = std::find(out.begin(), out.end(), start);
  if (it == out.end())
    throw ModelError("rotateToStart: start node " + std::to_string(start) + " is not in the tour");
  std::rotate(out.begin(), it, out.end());
  return out;
}

}  // namespace duet::milp::tsp
