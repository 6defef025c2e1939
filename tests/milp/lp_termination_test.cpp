// The dual simplex and solveLp stop at the caller's Termination (deadline or
// cancel flag, duet/base/termination.h): a deadline ends the solve with
// LpStatus::kTimeLimit, the cancel flag with LpStatus::kInterrupted, whichever
// comes first, within a few simplex iterations.
//
// The timed cases use dfl001 from the shared Netlib data (skipped when it is
// absent), the slowest Netlib LP for duet's simplex: about 25 s on the
// development machine, so a solve that stops after 1 s has certainly not ended
// on its own.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <optional>
#include <random>
#include <thread>

#include "../support/shared_data.h"
#include "duet/base/termination.h"
#include "duet/milp/dual_simplex.h"
#include "duet/milp/lp_solve.h"
#include "duet/milp/mps.h"

using namespace duet::milp;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A feasible, bounded covering LP: min c^T x, A x >= b, 0 <= x <= 10, with
// positive random A, b and c (x = 10 is feasible: 10 * row sum >= 10 > b).
LpModel coveringLp(int m, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  LpModel lp;
  lp.a.rows = m;
  lp.row_lower.assign(static_cast<std::size_t>(m), 0.0);
  lp.row_upper.assign(static_cast<std::size_t>(m), kInf);
  for (int i = 0; i < m; ++i) lp.row_lower[i] = u(rng);
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = 0; i < m; ++i) {
      rows.push_back(i);
      vals.push_back(u(rng));
    }
    lp.addColumn(u(rng), 0.0, 10.0, rows, vals);
  }
  return lp;
}

// dfl001 of the shared data, or nullopt (with a warning) when it is absent.
std::optional<LpModel> slowNetlibLp() {
  const std::filesystem::path file = std::filesystem::path(DUET_DATA_DIR) / "netlib" / "dfl001.mps";
  if (!duet::testing::haveSharedData(file)) return std::nullopt;
  return readMps(file);
}

}  // namespace

TEST_CASE("DualSimplex: an expired deadline gives time_limit, a set cancel flag interrupted",
          "[lp][termination]") {
  const LpModel lp = coveringLp(30, 40, 7);
  {
    DualSimplex ds;
    ds.load(lp);
    REQUIRE(ds.solve().status == LpStatus::kOptimal);  // the model solves without a limit
  }
  SECTION("deadline") {
    DualSimplex::Options o;
    o.termination = duet::Termination::after(0.0);
    DualSimplex ds(o);
    ds.load(lp);
    const LpResult r = ds.solve();
    CHECK(r.status == LpStatus::kTimeLimit);
    CHECK(r.iterations == 0);
  }
  SECTION("cancel flag, also past the deadline") {
    duet::CancelFlag flag;
    flag.request();
    for (const double limit : {1e9, 0.0}) {
      DualSimplex::Options o;
      o.termination = duet::Termination::after(limit, &flag);
      DualSimplex ds(o);
      ds.load(lp);
      const LpResult r = ds.solve();
      CHECK(r.status == LpStatus::kInterrupted);
      CHECK(r.iterations == 0);
    }
  }
  SECTION("a cancel flag that is not set changes nothing") {
    duet::CancelFlag flag;
    DualSimplex::Options o;
    o.termination = duet::Termination::onCancel(&flag);
    DualSimplex with(o), without;
    with.load(lp);
    without.load(lp);
    const LpResult a = with.solve(), b = without.solve();
    CHECK(a.status == LpStatus::kOptimal);
    CHECK(a.iterations == b.iterations);
    CHECK(a.objective == b.objective);
  }
}

TEST_CASE("solveLp: the Termination stops presolve, the reduced solve and the cleanup", "[lp][termination]") {
  const LpModel lp = coveringLp(30, 40, 11);
  for (const bool presolve : {true, false}) {
    INFO("presolve " << presolve);
    LpSolveOptions o;
    o.presolve = presolve;
    REQUIRE(solveLp(lp, o).lp.status == LpStatus::kOptimal);
    o.simplex.termination = duet::Termination::after(0.0);
    CHECK(solveLp(lp, o).lp.status == LpStatus::kTimeLimit);
    duet::CancelFlag flag;
    flag.request();
    o.simplex.termination = duet::Termination::after(0.0, &flag);
    const LpSolveResult r = solveLp(lp, o);
    CHECK(r.lp.status == LpStatus::kInterrupted);
    CHECK(r.lp.iterations == 0);
  }
}

TEST_CASE("solveLp on dfl001: a 1 s deadline ends it with time_limit in < 2 s", "[lp][termination]") {
  const auto model = slowNetlibLp();
  if (!model) return;
  LpSolveOptions o;
  o.simplex.termination = duet::Termination::after(1.0);
  const auto t0 = Clock::now();
  const LpSolveResult r = solveLp(*model, o);
  const double wall = secondsSince(t0);
  INFO("status " << duet::toString(r.lp.status) << ", " << r.lp.iterations << " iterations, " << wall
                 << " s");
  CHECK(r.lp.status == LpStatus::kTimeLimit);
  CHECK(r.lp.iterations > 0);
  CHECK(wall >= 1.0);
  CHECK(wall < 2.0);
}

TEST_CASE("solveLp on dfl001: a cancel flag set from another thread after 0.3 s ends it with interrupted",
          "[lp][termination]") {
  const auto model = slowNetlibLp();
  if (!model) return;
  for (const bool presolve : {false, true}) {
    INFO("through solveLp, presolve " << presolve);
    duet::CancelFlag flag;
    LpSolveOptions o;
    o.presolve = presolve;
    o.simplex.termination = duet::Termination::onCancel(&flag);
    const auto t0 = Clock::now();
    std::thread canceller([&flag] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      flag.request();
    });
    const LpSolveResult r = solveLp(*model, o);
    const double wall = secondsSince(t0);
    canceller.join();
    INFO("status " << duet::toString(r.lp.status) << ", " << r.lp.iterations << " iterations, " << wall
                   << " s");
    CHECK(r.lp.status == LpStatus::kInterrupted);
    CHECK(wall >= 0.3);
    CHECK(wall < 1.5);
  }
}
