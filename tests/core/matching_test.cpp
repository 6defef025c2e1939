#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "duet/core/matching.h"

using namespace duet::core;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Minimum over all perfect matchings by recursion (pair the lowest free node
/// with every other free node): (n-1)!! matchings, 10395 for n = 12.
double bruteForce(int n, const std::vector<double>& c, std::vector<char>& used) {
  int i = 0;
  while (i < n && used[static_cast<std::size_t>(i)]) ++i;
  if (i == n) return 0.0;
  used[static_cast<std::size_t>(i)] = 1;
  double best = kInf;
  for (int j = i + 1; j < n; ++j) {
    if (used[static_cast<std::size_t>(j)]) continue;
    const double w = c[static_cast<std::size_t>(i * n + j)];
    if (w == kInf) continue;
    used[static_cast<std::size_t>(j)] = 1;
    best = std::fmin(best, w + bruteForce(n, c, used));
    used[static_cast<std::size_t>(j)] = 0;
  }
  used[static_cast<std::size_t>(i)] = 0;
  return best;
}

}  // namespace

TEST_CASE("Min-weight perfect matching equals brute force on random graphs", "[core][matching]") {
  std::mt19937 rng(2024);
  int infeasible = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 2 * (1 + trial % 6);  // 2..12
    const int kind = (trial / 6) % 4;   // 0: ties 0..3, 1: reals, 2: reals + huge, 3: sparse
    const double missing = kind == 3 ? 0.6 : 0.1 * ((trial / 24) % 4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> c(static_cast<std::size_t>(n * n), 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        double w = 0.0;
        if (kind == 0) w = static_cast<double>(rng() % 4);
        else if (kind == 2 && u(rng) < 0.3) w = 1e9 + u(rng);
        else w = 100.0 * u(rng);
        if (u(rng) < missing) w = kInf;
        c[static_cast<std::size_t>(i * n + j)] = c[static_cast<std::size_t>(j * n + i)] = w;
      }
    INFO("trial " << trial << " n " << n << " kind " << kind);
    std::vector<char> used(static_cast<std::size_t>(n), 0);
    const double ref = bruteForce(n, c, used);
    const PerfectMatchingResult r = MinWeightPerfectMatching::solve(n, c);
    if (ref == kInf) {
      ++infeasible;
      CHECK(r.status == MatchingStatus::kInfeasible);
      CHECK(r.mate.empty());
      continue;
    }
    REQUIRE(r.status == MatchingStatus::kOptimal);
    REQUIRE(r.mate.size() == static_cast<std::size_t>(n));
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      const int j = r.mate[static_cast<std::size_t>(i)];
      REQUIRE(j >= 0);
      REQUIRE(j < n);
      CHECK(j != i);
      CHECK(r.mate[static_cast<std::size_t>(j)] == i);
      if (i < j) total += c[static_cast<std::size_t>(i * n + j)];
    }
    CHECK(total == r.cost);
    CHECK(std::fabs(r.cost - ref) <= 1e-9 * std::fmax(1.0, std::fabs(ref)));
  }
  CHECK(infeasible > 10);
}

TEST_CASE("Min-weight perfect matching: edge cases and misuse", "[core][matching]") {
  CHECK(MinWeightPerfectMatching::solve(0, {}).status == MatchingStatus::kOptimal);
  const PerfectMatchingResult two = MinWeightPerfectMatching::solve(2, {0, 5, 5, 0});
  CHECK(two.cost == 5.0);
  CHECK(two.mate == std::vector<int>{1, 0});
  CHECK(MinWeightPerfectMatching::solve(2, {0, kInf, kInf, 0}).status == MatchingStatus::kInfeasible);
  // Negative costs are allowed.
  CHECK(MinWeightPerfectMatching::solve(4, {0, -1, 3, 3, -1, 0, 3, 3, 3, 3, 0, -2, 3, 3, -2, 0}).cost == -3.0);
  CHECK_THROWS_AS(MinWeightPerfectMatching::solve(3, std::vector<double>(9, 1.0)), MatchingError);
  CHECK_THROWS_AS(MinWeightPerfectMatching::solve(2, {0, 1, 1}), MatchingError);
  CHECK_THROWS_AS(MinWeightPerfectMatching::solve(2, {0, 1, 2, 0}), MatchingError);
  CHECK_THROWS_AS(MinWeightPerfectMatching::solve(2, {0, std::nan(""), 1, 0}), MatchingError);
  CHECK(MinWeightPerfectMatching::solve(2, {0, 1, 2, 0}, {.symmetry_tolerance = 1.0}).cost == 1.0);
}
