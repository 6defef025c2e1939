#include <catch2/catch.hpp>

#include <filesystem>

#include "../support/shared_data.h"
#include "duet/milp/errors.h"
#include "duet/milp/tsp/exact_reference.h"
#include "duet/milp/tsp/tsplib.h"
#include "tsp_test_util.h"

using namespace duet::milp;
using namespace duet::milp::tsp;
using namespace duet::milp::tsp::testing;

TEST_CASE("Held-Karp reproduces published optima", "[milp][tsp][reference]") {
  struct Case {
    const char* file;
    double optimum;
  };
  for (const Case c : {Case{"tsplib-atsp/br17.atsp", 39}, Case{"tsplib-tsp/burma14.tsp", 3323},
                       Case{"tsplib-tsp/gr17.tsp", 2085}}) {
    const auto path = dataDir() / c.file;
    if (!duet::testing::haveSharedData(path)) continue;
    INFO(c.file);
    const TsplibProblem p = readTsplib(path.string());
    const ReferenceResult r = HeldKarp::solve(p.cost, {.start = 3});
    REQUIRE(r.status == ReferenceStatus::kOptimal);
    CHECK(r.length == c.optimum);
    CHECK(isHamiltonianCycle(p.dimension, r.tour));
    CHECK(r.tour.front() == 3);
    CHECK(tourLength(p.cost, r.tour) == c.optimum);
  }
}

TEST_CASE("Held-Karp agrees with brute force on random ATSPs", "[milp][tsp][reference]") {
  std::mt19937 rng(12345);
  int infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 9;
    const int kind = trial % 3;
    const double forbid = (trial / 3) % 4 == 0 ? 0.0 : 0.15 * ((trial / 3) % 4);
    CostMatrix c = randomAtsp(n, kind, forbid, rng);
    if (trial % 5 == 0) c = symmetrized(c);
    const int start = static_cast<int>(rng() % static_cast<unsigned>(n));
    INFO("trial " << trial << " n " << n);
    const ReferenceResult hk = HeldKarp::solve(c, {.start = start});
    const ReferenceResult bf = BruteForceTsp::solve(c, {.start = start});
    REQUIRE(hk.status == bf.status);
    if (bf.status == ReferenceStatus::kInfeasible) {
      ++infeasible;
      CHECK(hk.tour.empty());
      continue;
    }
    CHECK(hk.length == bf.length);
    for (const Tour* t : {&hk.tour, &bf.tour}) {
      CHECK(isHamiltonianCycle(n, *t));
      CHECK(t->front() == start);
      CHECK(tourLength(c, *t) == bf.length);
    }
  }
  CHECK(infeasible > 10);  // the family must exercise "no Hamiltonian cycle"
}

TEST_CASE("Exact references: small cases and misuse", "[milp][tsp][reference]") {
  CostMatrix one(1);
  CHECK(HeldKarp::solve(one).length == 0.0);
  CostMatrix two(2);
  two(0, 1) = 3;
  two(1, 0) = 4;
  CHECK(HeldKarp::solve(two).length == 7.0);
  CHECK(BruteForceTsp::solve(two, {.start = 1}).tour == Tour{1, 0});
  two(1, 0) = kForbidden;
  CHECK(HeldKarp::solve(two).status == ReferenceStatus::kInfeasible);
  CHECK_THROWS_AS(HeldKarp::solve(CostMatrix(21)), ModelError);
  CHECK_THROWS_AS(BruteForceTsp::solve(CostMatrix(11)), ModelError);
  CHECK_THROWS_AS(HeldKarp::solve(CostMatrix(3), {.start = 3}), ModelError);
  CHECK_THROWS_AS(HeldKarp::solve(CostMatrix(0)), ModelError);
}
