#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "../support/shared_data.h"
#include "duet/milp/errors.h"
#include "duet/milp/tsp/exact_reference.h"
#include "duet/milp/tsp/heuristic.h"
#include "duet/milp/tsp/tsplib.h"
#include "tsp_test_util.h"

using namespace duet::milp;
using namespace duet::milp::tsp;
using namespace duet::milp::tsp::testing;

namespace {

/// Minimum cost cycle cover by enumeration of all permutations (n <= 8).
double bruteForceAssignment(const CostMatrix& c) {
  const int n = c.size();
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  double best = kForbidden;
  do {
    double s = 0.0;
    for (int i = 0; i < n && s < kForbidden; ++i)
      s += i == p[static_cast<std::size_t>(i)] ? kForbidden : c(i, p[static_cast<std::size_t>(i)]);
    best = std::min(best, s);
  } while (std::next_permutation(p.begin(), p.end()));
  return best;
}

}  // namespace

TEST_CASE("Assignment: optimum, dual certificate and infeasibility against brute force",
          "[milp][tsp][heuristic]") {
  std::mt19937 rng(5);
  int infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 7;  // 2..8
    const CostMatrix c = randomAtsp(n, trial % 3, 0.1 * ((trial / 3) % 6), rng);
    INFO("trial " << trial << " n " << n);
    const AssignmentResult r = AssignmentSolver::solve(c);
    const double ref = bruteForceAssignment(c);
    if (ref == kForbidden) {
      ++infeasible;
      CHECK(r.status == AssignmentStatus::kInfeasible);
      continue;
    }
    REQUIRE(r.status == AssignmentStatus::kOptimal);
    CHECK(r.cost == ref);
    // Certificate: a derangement, reduced costs >= 0 on finite arcs, 0 on the cover.
    std::vector<char> hit(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
      const int j = r.succ[static_cast<std::size_t>(i)];
      CHECK(j != i);
      hit[static_cast<std::size_t>(j)] = 1;
    }
    CHECK(std::count(hit.begin(), hit.end(), 1) == n);
    const double tol = 1e-6 * std::max(1.0, std::fabs(ref));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j || c(i, j) == kForbidden) continue;
        const double reduced = c(i, j) - r.u[static_cast<std::size_t>(i)] - r.v[static_cast<std::size_t>(j)];
        CHECK(reduced >= -tol);
        if (r.succ[static_cast<std::size_t>(i)] == j) CHECK(std::fabs(reduced) <= tol);
      }
  }
  CHECK(infeasible > 10);
}

TEST_CASE("Heuristic tours on random ATSPs are valid and never below Held-Karp", "[milp][tsp][heuristic]") {
  // exact_max_nodes = 0: the iterated local search itself, not its Held-Karp shortcut.
  const int exact_max_nodes = GENERATE(0, 12);
  std::mt19937 rng(8);
  int feasible = 0;
  int optimal = 0;
  for (int trial = 0; trial < 390; ++trial) {
    const int n = 4 + trial % 13;  // 4..16
    const int kind = trial % 3;
    const double forbid = (trial / 3) % 4 == 0 ? 0.0 : 0.12 * ((trial / 3) % 4);
    CostMatrix c = randomAtsp(n, kind, forbid, rng);
    if (trial % 4 == 0) c = symmetrized(c);
    const int start = static_cast<int>(rng() % static_cast<unsigned>(n));
    INFO("trial " << trial << " n " << n);
    const ReferenceResult hk = HeldKarp::solve(c, {.start = start});
    const AtspHeuristic::Result h = AtspHeuristic::solve(c, {.start = start,
                                                             .time_limit_s = 60.0,
                                                             .max_kicks = 300,
                                                             .seed = 3,
                                                             .exact_max_nodes = exact_max_nodes});
    if (hk.status == ReferenceStatus::kInfeasible) {
      CHECK(h.status != HeuristicStatus::kTourFound);
      CHECK(h.length == kForbidden);
      continue;
    }
    ++feasible;
    CHECK(h.status != HeuristicStatus::kInfeasible);  // "infeasible" must be a proof
    CHECK(h.ap_bound <= hk.length);
    if (h.status != HeuristicStatus::kTourFound) continue;
    REQUIRE(isHamiltonianCycle(n, h.tour));
    CHECK(h.tour.front() == start);
    CHECK(tourLength(c, h.tour) == h.length);
    CHECK(h.length >= hk.length);
    CHECK(h.length <= h.patched_length);
    if (h.length == hk.length) ++optimal;
    if (n <= exact_max_nodes) CHECK(h.length == hk.length);
  }
  CHECK(feasible > 150);
  CHECK(optimal >= feasible * 9 / 10);
}

TEST_CASE("Heuristic on TSPLIB: valid tours, bounds around the published optimum", "[milp][tsp][heuristic]") {
  struct Case {
    const char* file;
    double optimum;
  };
  for (const Case cs : {Case{"tsplib-atsp/br17.atsp", 39}, Case{"tsplib-atsp/ftv33.atsp", 1286},
                        Case{"tsplib-atsp/ry48p.atsp", 14422}, Case{"tsplib-tsp/berlin52.tsp", 7542},
                        Case{"tsplib-atsp/rbg323.atsp", 1326}}) {
    const auto path = dataDir() / cs.file;
    if (!duet::testing::haveSharedData(path)) continue;
    INFO(cs.file);
    const TsplibProblem p = readTsplib(path.string());
    const auto h = AtspHeuristic::solve(p.cost, {.start = 1, .time_limit_s = 60.0, .max_kicks = 200});
    REQUIRE(h.status == HeuristicStatus::kTourFound);
    CHECK(isHamiltonianCycle(p.dimension, h.tour));
    CHECK(h.tour.front() == 1);
    CHECK(tourLength(p.cost, h.tour) == h.length);
    CHECK(h.ap_bound <= cs.optimum);
    CHECK(h.length >= cs.optimum);
    CHECK(h.length <= h.patched_length);
    // improve() never makes a tour longer.
    Tour canonical(static_cast<std::size_t>(p.dimension));
    std::iota(canonical.begin(), canonical.end(), 0);
    const auto imp = AtspHeuristic::improve(p.cost, canonical, {});
    CHECK(isHamiltonianCycle(p.dimension, imp.tour));
    CHECK(imp.length <= tourLength(p.cost, canonical));
    CHECK(imp.length >= cs.optimum);
  }
}

TEST_CASE("Heuristic: tiny instances and misuse", "[milp][tsp][heuristic]") {
  CostMatrix one(1);
  CHECK(AtspHeuristic::solve(one).length == 0.0);
  CostMatrix three(3, 1.0);
  three(0, 1) = kForbidden;
  three(1, 2) = 5.0;
  const auto r3 = AtspHeuristic::solve(three, {.start = 2});
  CHECK(r3.status == HeuristicStatus::kTourFound);
  CHECK(r3.length == 3.0);  // 2 -> 1 -> 0 -> 2
  CHECK(r3.tour == Tour{2, 1, 0});
  CostMatrix none(4, kForbidden);
  CHECK(AtspHeuristic::solve(none).status == HeuristicStatus::kInfeasible);
  CHECK_THROWS_AS(AtspHeuristic::solve(CostMatrix(0)), ModelError);
  CHECK_THROWS_AS(AtspHeuristic::solve(CostMatrix(4), {.start = 4}), ModelError);
  CHECK_THROWS_AS(AtspHeuristic::solve(CostMatrix(4), {.candidates = 0}), ModelError);
  CHECK_THROWS_AS(AtspHeuristic::solve(CostMatrix(4), {.exact_max_nodes = 21}), ModelError);
  CHECK_THROWS_AS(AtspHeuristic::improve(CostMatrix(4), Tour{0, 1, 2}, {}), ModelError);
}

TEST_CASE("Heuristic: a set cancel flag stops the kicks, the local-search tour is returned",
          "[milp][tsp][heuristic]") {
  std::mt19937 rng(21);
  const CostMatrix c = randomAtsp(60, 1, 0.0, rng);
  duet::CancelFlag flag;
  AtspHeuristic::Options o;
  o.time_limit_s = 60.0;
  o.max_kicks = 300;
  o.exact_max_nodes = 0;
  o.termination = duet::Termination::onCancel(&flag);
  const auto free_run = AtspHeuristic::solve(c, o);  // the flag is not set: every kick is made
  CHECK(free_run.kicks == 300);
  flag.request();
  const auto stopped = AtspHeuristic::solve(c, o);
  CHECK(stopped.kicks == 0);
  REQUIRE(stopped.status == HeuristicStatus::kTourFound);
  CHECK(isHamiltonianCycle(60, stopped.tour));
  CHECK(stopped.length == tourLength(c, stopped.tour));
  CHECK(stopped.length >= free_run.length);
  CHECK(stopped.length <= stopped.patched_length);
}
