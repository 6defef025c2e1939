// The sparse matching with dual pricing (core/matching.h SparseMatching, the sparse
// path of core/transfer_graph.h matchTransfers) against the dense blossom and brute
// force: equal optimal costs, and a dual that is feasible on every edge.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "duet/core/matching.h"
#include "duet/core/motion_costs.h"
#include "duet/core/motion_oracle.h"
#include "duet/core/picker_generator.h"
#include "duet/core/transfer_graph.h"

using namespace duet::core;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Minimum over all matchings where node v may stay unmatched at cost s[v].
double bruteForceExposed(int n, const std::vector<double>& c, const std::vector<double>& s,
                         std::vector<char>& used) {
  int i = 0;
  while (i < n && used[static_cast<std::size_t>(i)]) ++i;
  if (i == n) return 0.0;
  used[static_cast<std::size_t>(i)] = 1;
  double best = s[static_cast<std::size_t>(i)] + bruteForceExposed(n, c, s, used);
  for (int j = i + 1; j < n; ++j) {
    if (used[static_cast<std::size_t>(j)]) continue;
    const double w = c[static_cast<std::size_t>(i * n + j)];
    if (w == kInf) continue;
    used[static_cast<std::size_t>(j)] = 1;
    best = std::fmin(best, w + bruteForceExposed(n, c, s, used));
    used[static_cast<std::size_t>(j)] = 0;
  }
  used[static_cast<std::size_t>(i)] = 0;
  return best;
}

// Transfer lengths drawn from a hash of the pair (no structure), some transfers failing;
// transits of length 1. Estimates equal the answers.
class RandomOracle : public MotionOracle {
 public:
  RandomOracle(const Problem& p, std::uint64_t seed, double fail)
      : MotionOracle(p), seed_(seed), fail_(fail) {}

 protected:
  MotionResult computeTransfer(const Transfer& t) override {
    const OperationLengths l = computeTransferEstimate(t);
    if (unit(t, 7) < fail_ && !t.idle(0) && !t.idle(1)) return {MotionStatus::kFailed, {0.0, 0.0}};
    return {MotionStatus::kPlanned, l};
  }
  MotionResult computeTransit(const Transfer&, const Transfer&) override {
    return {MotionStatus::kPlanned, {1.0, 1.0}};
  }
  OperationLengths computeTransferEstimate(const Transfer& t) override {
    if (unit(t, 7) < fail_ && !t.idle(0) && !t.idle(1)) return {0.0, 0.0};
    return {t.idle(0) ? 0.0 : 0.2 + unit(t, 1), t.idle(1) ? 0.0 : 0.2 + unit(t, 2)};
  }
  OperationLengths computeTransitEstimate(const Transfer&, const Transfer&) override { return {1.0, 1.0}; }
  OperationPaths computeTransferPaths(const Transfer&) override { return {}; }
  OperationPaths computeTransitPaths(const Transfer&, const Transfer&) override { return {}; }

 private:
  double unit(const Transfer& t, std::uint64_t salt) const {
    std::uint64_t h = seed_ * 0x9E3779B97F4A7C15ull + salt;
    for (int o : t.object) {
      h ^= static_cast<std::uint64_t>(o + 2) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h *= 0xBF58476D1CE4E5B9ull;
      h ^= h >> 31;
    }
    return static_cast<double>(h >> 11) * 0x1.0p-53;
  }
  std::uint64_t seed_;
  double fail_;
};

}  // namespace

TEST_CASE("Sparse matching: optimal with a feasible dual on random complete graphs", "[core][matching]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + 2 * static_cast<int>(rng() % 9);  // 2..18
    std::uniform_real_distribution<double> u(0.0, 10.0);
    std::vector<double> c(static_cast<std::size_t>(n * n), kInf);
    std::vector<MatchingEdge> edges;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double w = trial % 2 == 0 ? std::round(u(rng)) : u(rng);  // ties in even trials
        c[static_cast<std::size_t>(i * n + j)] = c[static_cast<std::size_t>(j * n + i)] = w;
        edges.push_back({i, j, w});
      }
    const PerfectMatchingResult dense = MinWeightPerfectMatching::solve(n, c);
    SparseMatching m;
    m.solve(n, edges);
    REQUIRE(m.status() == MatchingStatus::kOptimal);
    CHECK(m.cost() == Approx(dense.cost).margin(1e-9));
    for (const MatchingEdge& e : edges) {
      const double rc = m.reducedCost(e.u, e.v, e.cost);
      CHECK(rc >= -1e-7);
      CHECK(m.nodeReducedCost(e.u, e.v, e.cost) <= rc + 1e-12);
      if (m.mate()[static_cast<std::size_t>(e.u)] == e.v) CHECK(std::fabs(rc) <= 1e-7);
    }
  }
}

TEST_CASE("Sparse matching with exposure costs equals brute force", "[core][matching]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 10);  // 1..10, odd too
    std::uniform_real_distribution<double> u(0.0, 10.0);
    std::vector<double> c(static_cast<std::size_t>(n * n), kInf), s(static_cast<std::size_t>(n));
    for (double& x : s) x = u(rng);
    std::vector<MatchingEdge> edges;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (rng() % 4 == 0) continue;
        const double w = u(rng) + 3.0;
        c[static_cast<std::size_t>(i * n + j)] = w;
        edges.push_back({i, j, w});
      }
    std::vector<char> used(static_cast<std::size_t>(n), 0);
    const double best = bruteForceExposed(n, c, s, used);
    SparseMatching m;
    m.solve(n, edges, s);
    REQUIRE(m.status() == MatchingStatus::kOptimal);
    CHECK(m.cost() == Approx(best).margin(1e-9));
    double recomputed = 0.0;
    for (int i = 0; i < n; ++i) {
      const int j = m.mate()[static_cast<std::size_t>(i)];
      if (j < 0) recomputed += s[static_cast<std::size_t>(i)];
      if (j > i) recomputed += c[static_cast<std::size_t>(i * n + j)];
      if (j >= 0) CHECK(m.mate()[static_cast<std::size_t>(j)] == i);
    }
    CHECK(recomputed == Approx(m.cost()).margin(1e-9));
    for (const MatchingEdge& e : edges) CHECK(m.reducedCost(e.u, e.v, e.cost) >= -1e-7);
  }
}

TEST_CASE("matchTransfers: the sparse path with pricing equals the dense one", "[core][matching]") {
  for (const PlanSpace space : {PlanSpace::kGeneral, PlanSpace::kPaired}) {
    for (const int n : {30, 31, 60}) {
      for (const double fail : {0.0, 0.3}) {
        for (const std::uint64_t seed : {1u, 2u}) {
          PickerGeneratorOptions g;
          g.objects = n;
          g.seed = seed;
          g.arm_radius = 0.0;
          g.object_radius = 0.005;
          const Problem p = generatePicker(g);
          RandomOracle oracle(p, seed, fail);
          for (const CostMode mode : {CostMode::kEstimated, CostMode::kPlanned}) {
            MotionCosts costs(oracle, mode);
            const std::vector<PairBlock> excluded{{0, 1}, {2, kIdle}, {3, 5}};
            MatchTransfersOptions dense, sparse;
            dense.dense_max_objects = 1000;
            sparse.dense_max_objects = 0;
            sparse.candidates = 2;  // few candidates: pricing must add the rest
            const TransferMatching a = matchTransfers(costs, space, excluded, dense);
            const TransferMatching b = matchTransfers(costs, space, excluded, sparse);
            CAPTURE(n, fail, seed, static_cast<int>(space), static_cast<int>(mode));
            REQUIRE(a.found == b.found);
            if (!a.found) continue;
            CHECK(b.cost == Approx(a.cost).epsilon(1e-9));  // the pricing tolerance (transfer_graph.h)
            CHECK(b.pricing_rounds >= 1);
            // b is a transfer set of the space: every object exactly once, no excluded pair.
            std::vector<int> seen(static_cast<std::size_t>(n), 0);
            double total = 0.0;
            for (const Transfer& t : b.transfers) {
              for (int o : t.object)
                if (o != kIdle) ++seen[static_cast<std::size_t>(o)];
              if (space == PlanSpace::kPaired && n % 2 == 0) CHECK((!t.idle(0) && !t.idle(1)));
              for (const PairBlock& e : excluded)
                CHECK(!((t.object[0] == e.u && t.object[1] == e.v) ||
                        (t.object[0] == e.v && t.object[1] == e.u)));
              total += costs.transfer(t);
            }
            for (int k : seen) CHECK(k == 1);
            CHECK(total == Approx(b.cost).epsilon(1e-12));
          }
        }
      }
    }
  }
}

TEST_CASE("matchTransfers: sparse and dense agree on picker instances with straight lines",
          "[core][matching]") {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    PickerGeneratorOptions g;
    g.objects = 80;
    g.seed = seed;
    g.arm_radius = 0.0;
    g.object_radius = 0.005;
    g.pick_drop = seed == 2 ? 0.05 : 0.0;
    const Problem p = generatePicker(g);
    StraightLineOracle oracle(p);
    MotionCosts costs(oracle, CostMode::kEstimated);
    MatchTransfersOptions dense, sparse;
    dense.dense_max_objects = 1000;
    sparse.dense_max_objects = 0;
    for (const PlanSpace space : {PlanSpace::kGeneral, PlanSpace::kPaired}) {
      const TransferMatching a = matchTransfers(costs, space, {}, dense);
      const TransferMatching b = matchTransfers(costs, space, {}, sparse);
      REQUIRE(a.found);
      REQUIRE(b.found);
      CHECK(b.cost == Approx(a.cost).epsilon(1e-9));  // the pricing tolerance (transfer_graph.h)
    }
  }
}
