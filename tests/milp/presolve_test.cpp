// Presolve + postsolve: the postsolved point of an optimal reduced solution must
// pass the optimality certificate on the ORIGINAL model, give the objective of a
// solve without presolve, and come with a basis of exactly numRows() basic
// variables from which the simplex confirms optimality.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "../support/shared_data.h"
#include "duet/milp/dual_simplex.h"
#include "duet/milp/errors.h"
#include "duet/milp/lp_solve.h"
#include "duet/milp/mps.h"
#include "duet/milp/presolve.h"
#include "lp_certificates.h"

using namespace duet::milp;

namespace {

// Random LP built to contain the structures presolve reduces: singleton rows,
// doubleton equations, forcing rows, empty rows and columns, fixed columns,
// zero-cost column singletons, free columns and ranged rows. Row bounds are
// placed around A x0 for a point x0 inside the column bounds, so the LP is
// feasible; it may be unbounded when free columns are drawn.
LpModel randomStructuredLp(std::mt19937& rng) {
  std::uniform_int_distribution<int> nd(2, 12), md(1, 10), pick(0, 99);
  std::uniform_real_distribution<double> u(-3.0, 3.0), pos(0.5, 4.0);
  const int n = nd(rng), m = md(rng);
  LpModel lp;
  lp.sense = pick(rng) < 30 ? ObjSense::kMaximize : ObjSense::kMinimize;
  std::vector<double> x0(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int t = pick(rng);
    double lo = std::round(u(rng)), up = lo + std::round(pos(rng));
    if (t < 8)
      lo = up = std::round(u(rng));  // fixed
    else if (t < 14)
      lo = -kInf;  // upper only
    else if (t < 20)
      up = kInf;  // lower only
    else if (t < 23)
      lo = -kInf, up = kInf;  // free
    lp.col_lower.push_back(lo);
    lp.col_upper.push_back(up);
    const double a = std::isfinite(lo) ? lo : (std::isfinite(up) ? up - 1.0 : 0.0);
    const double b = std::isfinite(up) ? up : a + 2.0;
    x0[j] = a + (b - a) * std::uniform_real_distribution<double>(0, 1)(rng);
    lp.cost.push_back(pick(rng) < 15 ? 0.0 : std::round(u(rng) * 2) / 2);
    lp.is_integer.push_back(0);
  }
  lp.a.cols = n;
  // Rows as lists of (col, value).
  std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(m));
  std::vector<double> rlo(static_cast<std::size_t>(m)), rup(static_cast<std::size_t>(m));
  std::vector<char> forcing(static_cast<std::size_t>(m), 0);
  auto coef = [&] {
    double v = std::round(u(rng) * 2) / 2;
    return v == 0.0 ? 1.0 : v;
  };
  for (int i = 0; i < m; ++i) {
    const int t = pick(rng);
    int len;
    if (t < 10)
      len = 0;
    else if (t < 30)
      len = 1;
    else if (t < 50)
      len = 2;
    else
      len = std::uniform_int_distribution<int>(2, n)(rng);
    std::vector<int> cols(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) cols[j] = j;
    std::shuffle(cols.begin(), cols.end(), rng);
    for (int k = 0; k < std::min(len, n); ++k) rows[i].emplace_back(cols[k], coef());
    // Forcing row: all its columns bounded; the row demands the maximum activity.
    if (len >= 2 && pick(rng) < 15) {
      bool bounded = true;
      for (auto [j, v] : rows[i])
        bounded = bounded && std::isfinite(lp.col_lower[j]) && std::isfinite(lp.col_upper[j]);
      if (bounded) {
        double maxact = 0.0;
        for (auto [j, v] : rows[i]) {
          const double xb = v > 0 ? lp.col_upper[j] : lp.col_lower[j];
          maxact += v * xb;
          x0[j] = xb;
        }
        rlo[i] = maxact;
        rup[i] = pick(rng) < 50 ? kInf : maxact + 3.0;
        forcing[i] = 1;
      }
    }
  }
  // Forced columns must not be pulled elsewhere by another forcing row: keep
  // only the first forcing row touching a column.
  std::vector<char> forced(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < m; ++i) {
    if (!forcing[i]) continue;
    bool clash = false;
    for (auto [j, v] : rows[i]) clash = clash || forced[j];
    if (clash) {
      forcing[i] = 0;
      continue;
    }
    for (auto [j, v] : rows[i]) forced[j] = 1;
  }
  for (int i = 0; i < m; ++i) {
    if (forcing[i]) {
      // Recompute with the final x0 (unchanged for this row's columns).
      double act = 0.0;
      for (auto [j, v] : rows[i]) act += v * x0[j];
      rlo[i] = act;
      continue;
    }
    double act = 0.0;
    for (auto [j, v] : rows[i]) act += v * x0[j];
    const int t = pick(rng);
    if (rows[i].size() == 2 && t < 50)
      rlo[i] = rup[i] = act;  // doubleton equation
    else if (t < 25)
      rlo[i] = rup[i] = act;  // equality
    else if (t < 50)
      rlo[i] = -kInf, rup[i] = act + pos(rng) * (t % 2);  // <=
    else if (t < 75)
      rlo[i] = act - pos(rng) * (t % 2), rup[i] = kInf;  // >=
    else if (t < 95)
      rlo[i] = act - pos(rng), rup[i] = act + pos(rng);  // ranged
    else
      rlo[i] = -kInf, rup[i] = kInf;  // free
  }
  lp.row_lower = rlo;
  lp.row_upper = rup;
  // Assemble the CSC.
  std::vector<std::vector<std::pair<int, double>>> colv(static_cast<std::size_t>(n));
  for (int i = 0; i < m; ++i)
    for (auto [j, v] : rows[i]) colv[j].emplace_back(i, v);
  lp.a.rows = m;
  lp.a.start = {0};
  for (int j = 0; j < n; ++j) {
    for (auto [i, v] : colv[j]) {
      lp.a.index.push_back(i);
      lp.a.value.push_back(v);
    }
    lp.a.start.push_back(static_cast<int>(lp.a.index.size()));
  }
  lp.validate();
  return lp;
}

struct PostsolveCheck {
  bool optimal_reference = false;
  int cleanup_iterations = 0;
};

// Presolve, solve the reduced model, postsolve, and check on the original.
PostsolveCheck checkPresolve(const LpModel& lp, const std::string& what) {
  PostsolveCheck out;
  LpSolveOptions off;
  off.presolve = false;
  const LpSolveResult ref = solveLp(lp, off);
  const LpSolveResult with = solveLp(lp);
  INFO(what << ": reference " << duet::toString(ref.lp.status) << " " << ref.lp.objective
            << ", with presolve " << duet::toString(with.lp.status) << " " << with.lp.objective);
  if (ref.lp.status != LpStatus::kOptimal) {
    // Infeasible / unbounded answers come from the original model either way.
    CHECK(with.lp.status == ref.lp.status);
    return out;
  }
  out.optimal_reference = true;
  REQUIRE(with.lp.status == LpStatus::kOptimal);
  CHECK(std::fabs(with.lp.objective - ref.lp.objective) <= 1e-7 * (1.0 + std::fabs(ref.lp.objective)));
  CHECK(testing::checkOptimal(lp, with.lp).ok);

  // The postsolved point itself (before the cleanup solve).
  Presolve pre;
  const PresolveStatus st = pre.run(lp);
  REQUIRE(st == PresolveStatus::kReduced);
  LpSolution reduced_solution;
  if (pre.reduced().numCols() + pre.reduced().numRows() > 0) {
    DualSimplex ds;
    ds.load(pre.reduced());
    LpResult r = ds.solve();
    REQUIRE(r.status == LpStatus::kOptimal);
    reduced_solution = r.solution;
  }
  LpResult post;
  post.status = LpStatus::kOptimal;
  post.solution = pre.postsolve(reduced_solution);
  post.objective = lp.objectiveValue(post.solution.x);
  const auto cert = testing::checkOptimal(lp, post);
  INFO("postsolved certificate: " << cert.why);
  CHECK(cert.ok);
  CHECK(std::fabs(post.objective - ref.lp.objective) <= 1e-7 * (1.0 + std::fabs(ref.lp.objective)));
  int basic = 0;
  for (auto s : post.solution.basis.col_status) basic += s == VarStatus::kBasic;
  for (auto s : post.solution.basis.row_status) basic += s == VarStatus::kBasic;
  CHECK(basic == lp.numRows());
  out.cleanup_iterations = static_cast<int>(with.cleanup_iterations);
  return out;
}

}  // namespace

TEST_CASE("Presolve: random structured LPs, postsolve certified on the original model", "[milp][presolve]") {
  std::mt19937 rng(20261214);
  int optimal = 0, reduced_something = 0, clean = 0;
  PresolveStats total;
  for (int t = 0; t < 400; ++t) {
    const LpModel lp = randomStructuredLp(rng);
    Presolve pre;
    if (pre.run(lp) == PresolveStatus::kReduced) {
      const auto& s = pre.stats();
      reduced_something += s.rows_removed + s.cols_removed > 0;
      total.singleton_rows += s.singleton_rows;
      total.doubletons += s.doubletons;
      total.forcing_rows += s.forcing_rows;
      total.slack_cols += s.slack_cols;
      total.fixed_cols += s.fixed_cols;
      total.empty_cols += s.empty_cols;
      total.redundant_rows += s.redundant_rows;
      total.dual_fixed_cols += s.dual_fixed_cols;
      total.free_col_singletons += s.free_col_singletons;
    }
    const auto c = checkPresolve(lp, "random LP " + std::to_string(t));
    optimal += c.optimal_reference;
    clean += c.optimal_reference && c.cleanup_iterations == 0;
  }
  // The battery exercises every reduction and mostly optimal LPs.
  CHECK(optimal > 200);
  CHECK(reduced_something > 300);
  CHECK(total.singleton_rows > 0);
  CHECK(total.doubletons > 0);
  CHECK(total.forcing_rows > 0);
  CHECK(total.slack_cols > 0);
  CHECK(total.fixed_cols > 0);
  CHECK(total.empty_cols > 0);
  CHECK(total.redundant_rows > 0);
  INFO("dual fixed " << total.dual_fixed_cols << ", free column singletons " << total.free_col_singletons);
  CHECK(total.dual_fixed_cols > 0);
  CHECK(total.free_col_singletons > 0);
  // The postsolved basis is optimal for the original: the cleanup solve
  // should (almost always) need no iteration.
  CHECK(clean >= optimal * 9 / 10);
  WARN("presolve battery: " << optimal << " optimal LPs, cleanup without iterations on " << clean);
}

TEST_CASE("Presolve: Netlib instances, postsolve certified on the original model", "[milp][presolve][data]") {
  const std::filesystem::path dir = std::filesystem::path(DUET_DATA_DIR) / "netlib";
  if (!duet::testing::haveSharedData(dir / "afiro.mps")) return;
  for (const char* name : {"afiro",   "adlittle", "blend",    "sc50a",   "sc105",    "share2b", "kb2",
                           "boeing2", "scagr7",   "stocfor1", "recipe",  "brandy",   "e226",    "israel",
                           "vtpbase", "lotfi",    "capri",    "forplan", "standgub", "bore3d"}) {
    const LpModel lp = readMps(dir / (std::string(name) + ".mps"));
    const auto c = checkPresolve(lp, name);
    CHECK(c.optimal_reference);
  }
}

TEST_CASE("Presolve: detects infeasibility and rejects bad postsolve input", "[milp][presolve]") {
  LpModel lp;
  lp.row_lower = {2.0};
  lp.row_upper = {3.0};
  lp.a.rows = 1;
  const int r0[] = {0};
  const double v[] = {1.0};
  lp.addColumn(1.0, 0.0, 1.0, r0, v);  // x <= 1 but the row needs x >= 2
  Presolve pre;
  CHECK(pre.run(lp) == PresolveStatus::kInfeasible);
  const LpSolveResult r = solveLp(lp);
  CHECK(r.lp.status == LpStatus::kInfeasible);
  CHECK(testing::checkInfeasible(lp, r.lp).ok);

  LpModel ok;
  ok.row_lower = {1.0};
  ok.row_upper = {kInf};
  ok.a.rows = 1;
  const int rows[] = {0};
  const double vals[] = {1.0};
  ok.addColumn(1.0, 0.0, 5.0, rows, vals);
  ok.addColumn(1.0, 0.0, 5.0, rows, vals);
  Presolve p2;
  REQUIRE(p2.run(ok) == PresolveStatus::kReduced);
  LpSolution wrong;
  wrong.x = {1.0, 2.0, 3.0};
  CHECK_THROWS_AS(p2.postsolve(wrong), ModelError);
}
