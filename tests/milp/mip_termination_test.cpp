// MipSolver::Options::termination (duet/base/termination.h): a deadline ends
// the search with time_limit, the cancel flag with interrupted, in both cases
// with a valid incumbent, bound and gap; a termination that has already
// stopped returns at once; the constraint handlers see the termination.
//
// The long-running model is a market-split instance (Cornuejols and Dawande
// 1999, the family of MIPLIB's markshare): m equality rows
//     sum_j a_ij x_j + s_i^+ - s_i^- = floor(sum_j a_ij / 2),  x binary, s >= 0,
// minimise sum_i (s_i^+ + s_i^-), with random a_ij in [0, 99]. For m = 6 and
// 50 columns branch-and-cut needs far more than a few seconds (the LP bound
// stays 0 until deep in the tree), and every x is feasible with its slacks,
// so the rounding heuristic finds an incumbent at once.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "duet/base/termination.h"
#include "duet/milp/mip_solver.h"

namespace {

using namespace duet::milp;
using Clock = std::chrono::steady_clock;

/// A small deterministic generator (splitmix64), the same numbers everywhere.
std::uint64_t nextRandom(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

LpModel marketSplit(int m, int n, std::uint64_t seed) {
  LpModel model;
  std::vector<std::vector<double>> a(static_cast<std::size_t>(m),
                                     std::vector<double>(static_cast<std::size_t>(n)));
  for (auto& row : a)
    for (double& v : row) v = static_cast<double>(nextRandom(seed) % 100);
  for (int i = 0; i < m; ++i) {
    double sum = 0.0;
    for (double v : a[i]) sum += v;
    const double b = std::floor(sum / 2.0);
    model.addRow(b, b, {}, {});
  }
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = 0; i < m; ++i)
      if (a[i][j] != 0.0) {
        rows.push_back(i);
        vals.push_back(a[i][j]);
      }
    model.addColumn(0.0, 0.0, 1.0, rows, vals, {}, true);
  }
  for (int i = 0; i < m; ++i) {
    const std::vector<int> row{i};
    const std::vector<double> plus{1.0}, minus{-1.0};
    model.addColumn(1.0, 0.0, kInf, row, plus);
    model.addColumn(1.0, 0.0, kInf, row, minus);
  }
  return model;
}

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The incumbent satisfies the rows and bounds, and bound <= objective with the
/// gap they give. Without a node LP (bound_known false) the bound is -inf and the gap +inf.
void checkValidResult(const LpModel& model, const MipResult& r, bool bound_known = true) {
  REQUIRE(r.has_solution);
  REQUIRE(r.x.size() == static_cast<std::size_t>(model.numCols()));
  const std::vector<double> act = model.rowActivity(r.x);
  for (int i = 0; i < model.numRows(); ++i)
    CHECK(std::abs(act[i] - model.row_lower[i]) <= 1e-6 * std::max(1.0, std::abs(model.row_lower[i])));
  for (int j = 0; j < model.numCols(); ++j) {
    CHECK(r.x[j] >= model.col_lower[j] - 1e-9);
    CHECK(r.x[j] <= model.col_upper[j] + 1e-9);
    if (model.is_integer[j]) CHECK(r.x[j] == std::round(r.x[j]));
  }
  CHECK(r.objective == Approx(model.objectiveValue(r.x)).margin(1e-6));
  CHECK(r.bound <= r.objective + 1e-6);
  if (!bound_known) {
    CHECK(r.bound == -kInf);
    CHECK(r.gap == kInf);
    return;
  }
  CHECK(std::isfinite(r.bound));
  CHECK(r.gap >= 0.0);
  CHECK(r.gap ==
        Approx(std::abs(r.objective - r.bound) / std::max(std::abs(r.objective), 1e-10)).margin(1e-9));
}

}  // namespace

TEST_CASE("MIP: a termination deadline ends a long search with time_limit and a valid incumbent",
          "[mip][termination]") {
  const LpModel model = marketSplit(6, 50, 1);
  MipSolver::Options opt;
  const double limit = 1.0;
  const auto t0 = Clock::now();
  opt.termination = duet::Termination::after(limit);
  MipSolver solver(opt);
  const MipResult r = solver.solve(model);
  const double elapsed = secondsSince(t0);
  CHECK(r.status == MipStatus::kTimeLimit);
  CHECK(elapsed < limit + 1.0);
  CHECK(r.nodes > 0);
  checkValidResult(model, r);
}

TEST_CASE("MIP: the shorter of time_limit_s and the termination's deadline stops the search",
          "[mip][termination]") {
  const LpModel model = marketSplit(6, 50, 2);
  MipSolver::Options opt;
  opt.termination = duet::Termination::after(100.0);
  opt.time_limit_s = 0.5;
  const auto t0 = Clock::now();
  MipSolver solver(opt);
  const MipResult r = solver.solve(model);
  CHECK(r.status == MipStatus::kTimeLimit);
  CHECK(secondsSince(t0) < 0.5 + 1.0);
  checkValidResult(model, r);
}

TEST_CASE("MIP: a cancel flag set from another thread ends the search with interrupted",
          "[mip][termination]") {
  const LpModel model = marketSplit(6, 50, 3);
  duet::CancelFlag flag;
  MipSolver::Options opt;
  opt.termination = duet::Termination::onCancel(&flag);
  MipSolver solver(opt);
  const auto t0 = Clock::now();
  std::thread canceller([&flag] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    flag.request();
  });
  const MipResult r = solver.solve(model);
  const double elapsed = secondsSince(t0);
  canceller.join();
  CHECK(r.status == MipStatus::kInterrupted);
  CHECK(elapsed >= 0.3);
  CHECK(elapsed < 0.3 + 1.0);
  checkValidResult(model, r);
}

TEST_CASE("MIP: a termination that has already stopped returns at once", "[mip][termination]") {
  const LpModel model = marketSplit(6, 50, 4);
  SECTION("expired deadline: time_limit") {
    MipSolver::Options opt;
    opt.termination = duet::Termination::after(0.0);
    const auto t0 = Clock::now();
    const MipResult r = MipSolver(opt).solve(model);
    CHECK(r.status == MipStatus::kTimeLimit);
    CHECK(r.nodes == 0);
    CHECK(secondsSince(t0) < 1.0);
    CHECK(r.bound <= r.objective);
  }
  SECTION("cancel flag already set: interrupted, even past a deadline") {
    duet::CancelFlag flag;
    flag.request();
    MipSolver::Options opt;
    opt.termination = duet::Termination::after(0.0, &flag);
    const auto t0 = Clock::now();
    const MipResult r = MipSolver(opt).solve(model);
    CHECK(r.status == MipStatus::kInterrupted);
    CHECK(r.nodes == 0);
    CHECK(secondsSince(t0) < 1.0);
  }
  SECTION("a start solution is still checked and returned") {
    MipSolver::Options opt;
    opt.termination = duet::Termination::after(0.0);
    opt.start_solution.assign(static_cast<std::size_t>(model.numCols()), 0.0);
    // x = 0: every slack s_i^+ takes its row's right-hand side
    for (int i = 0; i < model.numRows(); ++i)
      opt.start_solution[static_cast<std::size_t>(50 + 2 * i)] = model.row_lower[i];
    const MipResult r = MipSolver(opt).solve(model);
    CHECK(r.status == MipStatus::kTimeLimit);
    CHECK(r.nodes == 0);
    checkValidResult(model, r, false);
  }
}

namespace {

/// Accepts everything and records what termination it was shown.
class RecordingHandler final : public ConstraintHandler {
 public:
  std::string name() const override { return "recording"; }
  std::vector<ConstraintRow> check(const CheckContext& c) override {
    ++checks;
    if (c.termination.cancelFlag() != expected_flag || !c.termination.hasDeadline()) ++wrong;
    return {};
  }
  std::vector<ConstraintRow> separate(const SeparateContext& c) override {
    ++separations;
    if (c.termination.cancelFlag() != expected_flag || !c.termination.hasDeadline()) ++wrong;
    return {};
  }
  const duet::CancelFlag* expected_flag = nullptr;
  int checks = 0;
  int separations = 0;
  int wrong = 0;
};

}  // namespace

TEST_CASE("MIP: constraint handlers see the search's termination", "[mip][termination]") {
  const LpModel model = marketSplit(3, 12, 5);
  duet::CancelFlag flag;
  RecordingHandler handler;
  handler.expected_flag = &flag;
  MipSolver::Options opt;
  opt.termination = duet::Termination::onCancel(&flag);
  opt.time_limit_s = 30.0;  // the deadline the handler must see comes from here
  MipSolver solver(opt);
  solver.addHandler(handler);
  const MipResult r = solver.solve(model);
  CHECK(r.status == MipStatus::kOptimal);
  CHECK(handler.checks > 0);
  CHECK(handler.separations > 0);
  CHECK(handler.wrong == 0);
}
