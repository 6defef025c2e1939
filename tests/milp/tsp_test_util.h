// Shared helpers for the TSP tests: random instance families.
#pragma once

#include <filesystem>
#include <random>

#include "duet/milp/tsp/cost_matrix.h"

namespace duet::milp::tsp::testing {

/// Random ATSP on n nodes. kind 0: costs 0..9 (many ties and zeros);
/// 1: costs 0..1e6; 2: mixture with huge costs 1e12; in every kind each arc is
/// forbidden with probability `forbid`.
inline CostMatrix randomAtsp(int n, int kind, double forbid, std::mt19937& rng) {
  CostMatrix c(n, 0.0);
  std::uniform_int_distribution<int> small(0, 9);
  std::uniform_int_distribution<int> big(0, 1000000);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      double v = 0.0;
      if (kind == 0)
        v = small(rng);
      else if (kind == 1)
        v = big(rng);
      else
        v = u(rng) < 0.2 ? 1e12 : small(rng);
      if (u(rng) < forbid) v = kForbidden;
      c(i, j) = v;
    }
  return c;
}

inline CostMatrix symmetrized(const CostMatrix& a) {
  CostMatrix c = a;
  for (int i = 0; i < c.size(); ++i)
    for (int j = 0; j < i; ++j) c(i, j) = c(j, i);
  return c;
}

inline const std::filesystem::path& dataDir() {
  static const std::filesystem::path p = DUET_DATA_DIR;
  return p;
}

}  // namespace duet::milp::tsp::testing
