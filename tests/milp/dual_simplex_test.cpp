// Tests of the dual simplex: every answer is verified by a certificate
// (KKT for optimal, Farkas for infeasible, ray for unbounded), never by
// comparing with hard-coded outputs of the solver itself.
#include <catch2/catch.hpp>

#include <random>

#include "duet/milp/dual_simplex.h"
#include "duet/milp/errors.h"
#include "lp_certificates.h"

using namespace duet::milp;
using duet::milp::testing::checkInfeasible;
using duet::milp::testing::checkOptimal;
using duet::milp::testing::checkUnbounded;

namespace {

DualSimplex::Options quiet() { return DualSimplex::Options{}; }

// A random LP. kind: 0 = built around a feasible point, 1 = random row bounds
// (often infeasible), 2 = feasible with free columns and random costs (often
// unbounded), 3 = degenerate (many rows tight at the feasible point).
LpModel randomLp(std::mt19937_64& rng, int kind, int max_dim) {
  std::uniform_int_distribution<int> dim(1, max_dim);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> coef(-6, 6);
  const int m = dim(rng), n = dim(rng);
  LpModel lp;
  lp.sense = u(rng) < 0.3 ? ObjSense::kMaximize : ObjSense::kMinimize;
  lp.offset = u(rng) < 0.5 ? 0.0 : std::round(10 * u(rng));
  lp.a.rows = m;
  lp.row_lower.assign(m, -kInf);
  lp.row_upper.assign(m, kInf);
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    const double t = u(rng);
    double lo, up;
    if (t < 0.15) {
      lo = -kInf;
      up = kInf;
    }  // free
    else if (t < 0.45) {
      lo = std::round(-3 + 6 * u(rng));
      up = kInf;
    }  // lower only
    else if (t < 0.55) {
      lo = -kInf;
      up = std::round(-3 + 6 * u(rng));
    }  // upper only (often negative)
    else if (t < 0.9) {
      lo = std::round(-5 + 5 * u(rng));
      up = lo + std::round(1 + 6 * u(rng));
    }  // boxed
    else {
      lo = up = std::round(-3 + 6 * u(rng));
    }  // fixed
    if (kind != 2 && t < 0.15 && u(rng) < 0.5) {
      lo = -10;
    }  // keep some runs bounded-ish
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = 0; i < m; ++i)
      if (u(rng) < 0.45) {
        const int v = coef(rng);
        if (v != 0) {
          rows.push_back(i);
          vals.push_back(v);
        }
      }
    const double c = kind == 2 ? std::round(-5 + 10 * u(rng)) : coef(rng);
    lp.addColumn(c, lo, up, rows, vals);
    // feasible point inside the box
    double a = std::isfinite(lo) ? lo : (std::isfinite(up) ? up - 4 : -2);
    double b = std::isfinite(up) ? up : a + 4;
    x0[j] = (kind == 3 && u(rng) < 0.6) ? (u(rng) < 0.5 ? a : b) : std::round(a + (b - a) * u(rng));
  }
  auto ax = lp.rowActivity(x0);
  for (int i = 0; i < m; ++i) {
    const double t = u(rng);
    double base = kind == 1 ? std::round(-8 + 16 * u(rng)) : ax[i];
    double slack_lo = (kind == 3 || u(rng) < 0.3) ? 0.0 : std::round(4 * u(rng));
    double slack_up = (kind == 3 || u(rng) < 0.3) ? 0.0 : std::round(4 * u(rng));
    if (t < 0.3)
      lp.row_upper[i] = base + slack_up;  // <=
    else if (t < 0.6)
      lp.row_lower[i] = base - slack_lo;  // >=
    else if (t < 0.75)
      lp.row_lower[i] = lp.row_upper[i] = base;  // =
    else if (t < 0.95) {
      lp.row_lower[i] = base - slack_lo;
      lp.row_upper[i] = base + slack_up;
    }  // ranged
    // else free row
  }
  return lp;
}

struct Tally {
  int optimal = 0, infeasible = 0, unbounded = 0;
};

void solveAndCheck(const LpModel& lp, DualSimplex::Options opt, Tally& tally, int id) {
  DualSimplex s(std::move(opt));
  s.load(lp);
  const LpResult r = s.solve();
  INFO("instance " << id << " status " << duet::toString(r.status) << " rows " << lp.numRows() << " cols "
                   << lp.numCols());
  switch (r.status) {
    case LpStatus::kOptimal: {
      auto c = checkOptimal(lp, r);
      INFO(c.why);
      CHECK(c.ok);
      ++tally.optimal;
      break;
    }
    case LpStatus::kInfeasible: {
      auto c = checkInfeasible(lp, r);
      INFO(c.why);
      CHECK(c.ok);
      ++tally.infeasible;
      break;
    }
    case LpStatus::kUnbounded: {
      auto c = checkUnbounded(lp, r);
      INFO(c.why);
      CHECK(c.ok);
      ++tally.unbounded;
      break;
    }
    default:
      FAIL("unexpected status " << duet::toString(r.status));
  }
}

}  // namespace

TEST_CASE("DualSimplex: hand-made LP with known optimum", "[milp][simplex]") {
  // max 3x + 2y s.t. x + y <= 4, x + 3y <= 6, x <= 3, x,y >= 0: optimum (3,1), 11
  LpModel lp;
  lp.sense = ObjSense::kMaximize;
  lp.a.rows = 2;
  lp.row_lower = {-kInf, -kInf};
  lp.row_upper = {4, 6};
  const int r01[] = {0, 1};
  const double vx[] = {1, 1}, vy[] = {1, 3};
  lp.addColumn(3, 0, 3, r01, vx);
  lp.addColumn(2, 0, kInf, r01, vy);
  DualSimplex s;
  s.load(lp);
  auto r = s.solve();
  REQUIRE(r.status == LpStatus::kOptimal);
  CHECK(r.objective == Approx(11.0));
  CHECK(r.solution.x[0] == Approx(3.0));
  CHECK(r.solution.x[1] == Approx(1.0));
  auto c = checkOptimal(lp, r);
  INFO(c.why);
  CHECK(c.ok);
}

TEST_CASE("DualSimplex: infeasible and unbounded hand-made LPs", "[milp][simplex]") {
  const int r0[] = {0};
  const double one[] = {1.0};
  SECTION("infeasible: x >= 2 and x <= 1 as rows") {
    LpModel lp;
    lp.a.rows = 2;
    lp.row_lower = {2, -kInf};
    lp.row_upper = {kInf, 1};
    const int r01[] = {0, 1};
    const double v[] = {1, 1};
    lp.addColumn(1, -kInf, kInf, r01, v);
    DualSimplex s;
    s.load(lp);
    auto r = s.solve();
    REQUIRE(r.status == LpStatus::kInfeasible);
    auto c = checkInfeasible(lp, r);
    INFO(c.why);
    CHECK(c.ok);
  }
  SECTION("unbounded: min -x - y, x - y <= 1") {
    LpModel lp;
    lp.a.rows = 1;
    lp.row_lower = {-kInf};
    lp.row_upper = {1};
    lp.addColumn(-1, 0, kInf, r0, one);
    const double m1[] = {-1.0};
    lp.addColumn(-1, 0, kInf, r0, m1);
    DualSimplex s;
    s.load(lp);
    auto r = s.solve();
    REQUIRE(r.status == LpStatus::kUnbounded);
    auto c = checkUnbounded(lp, r);
    INFO(c.why);
    CHECK(c.ok);
  }
  SECTION("no rows, free column with zero cost") {
    LpModel lp;
    lp.addColumn(0, -kInf, kInf, {}, {});
    DualSimplex s;
    s.load(lp);
    auto r = s.solve();
    REQUIRE(r.status == LpStatus::kOptimal);
    CHECK(checkOptimal(lp, r).ok);
  }
}

TEST_CASE("DualSimplex: solutions beyond the artificial bounds of a cold start", "[milp][simplex]") {
  // A cold start whose reduced costs point to infinite bounds gets artificial
  // bounds 1e6 away (dual_simplex.cpp, kArtificialBound). Here the answers lie
  // beyond them: the solver must notice and start again on the true bounds.
  const int r01[] = {0, 1};
  SECTION("the optimum is 3e6: the artificial bound binds") {
    // min -y  s.t.  y - x <= 0,  x >= 2e6 (row),  0 <= x <= 3e6,  y >= 0
    LpModel lp;
    lp.a.rows = 2;
    lp.row_lower = {-kInf, 2e6};
    lp.row_upper = {0, kInf};
    const double vx[] = {-1, 1};
    lp.addColumn(0, 0, 3e6, r01, vx);
    const int r0[] = {0};
    const double vy[] = {1};
    lp.addColumn(-1, 0, kInf, r0, vy);
    DualSimplex s;
    s.load(lp);
    auto r = s.solve();
    REQUIRE(r.status == LpStatus::kOptimal);
    CHECK(r.objective == Approx(-3e6));
    auto c = checkOptimal(lp, r);
    INFO(c.why);
    CHECK(c.ok);
  }
  SECTION("feasible only beyond the artificial bound") {
    // min -y  s.t.  y >= 2e6 (row),  y - x <= 0 (row),  0 <= x <= 3e6,  y >= 0:
    // with y <= 1e6 the LP would be infeasible
    LpModel lp;
    lp.a.rows = 2;
    lp.row_lower = {2e6, -kInf};
    lp.row_upper = {kInf, 0};
    const int r1[] = {1};
    const double vx[] = {-1};
    lp.addColumn(0, 0, 3e6, r1, vx);
    const double vy[] = {1, 1};
    lp.addColumn(-1, 0, kInf, r01, vy);
    DualSimplex s;
    s.load(lp);
    auto r = s.solve();
    REQUIRE(r.status == LpStatus::kOptimal);
    CHECK(r.objective == Approx(-3e6));
    auto c = checkOptimal(lp, r);
    INFO(c.why);
    CHECK(c.ok);
  }
  SECTION("unbounded along free columns") {
    // min -x + y  s.t.  x - y <= 1,  x and y free
    LpModel lp;
    lp.a.rows = 1;
    lp.row_lower = {-kInf};
    lp.row_upper = {1};
    const int r0[] = {0};
    const double one[] = {1.0}, m1[] = {-1.0};
    lp.addColumn(-1, -kInf, kInf, r0, one);
    lp.addColumn(0.5, -kInf, kInf, r0, m1);
    DualSimplex s;
    s.load(lp);
    auto r = s.solve();
    REQUIRE(r.status == LpStatus::kUnbounded);
    auto c = checkUnbounded(lp, r);
    INFO(c.why);
    CHECK(c.ok);
  }
}

TEST_CASE("DualSimplex: random LP battery verified by certificates", "[milp][simplex][random]") {
  std::mt19937_64 rng(20261214);
  Tally tally;
  int id = 0;
  for (int kind = 0; kind < 4; ++kind)
    for (int rep = 0; rep < 80; ++rep) {
      LpModel lp = randomLp(rng, kind, kind == 3 ? 25 : 15);
      auto opt = quiet();
      // vary the engine settings across the battery
      opt.pricing = rep % 3 == 0 ? DualPricing::kSteepestEdge
                                 : (rep % 3 == 1 ? DualPricing::kDevex : DualPricing::kDantzig);
      opt.scaling = rep % 4 != 3;
      opt.perturbation = rep % 5 != 4;
      opt.refactor_interval = rep % 2 == 0 ? 100 : 3;
      solveAndCheck(lp, opt, tally, id++);
    }
  INFO("optimal " << tally.optimal << " infeasible " << tally.infeasible << " unbounded " << tally.unbounded);
  CHECK(tally.optimal > 50);
  CHECK(tally.infeasible > 20);
  CHECK(tally.unbounded > 10);
}

TEST_CASE("DualSimplex: larger random LPs", "[milp][simplex][random]") {
  std::mt19937_64 rng(7);
  Tally tally;
  for (int rep = 0; rep < 12; ++rep) {
    LpModel lp = randomLp(rng, rep % 4, 80);
    solveAndCheck(lp, quiet(), tally, rep);
  }
  CHECK(tally.optimal + tally.infeasible + tally.unbounded == 12);
}

namespace {
// A feasible bounded random LP: boxed columns, rows around a feasible point.
LpModel boxedLp(std::mt19937_64& rng, int m, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LpModel lp;
  lp.a.rows = m;
  lp.row_lower.assign(m, -kInf);
  lp.row_upper.assign(m, kInf);
  std::vector<double> x0(n);
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = 0; i < m; ++i)
      if (u(rng) < 0.1) {
        rows.push_back(i);
        vals.push_back(std::round(-9 + 18 * u(rng)));
      }
    lp.addColumn(std::round(-10 + 20 * u(rng)), 0, 10, rows, vals);
    x0[j] = 10 * u(rng);
  }
  auto ax = lp.rowActivity(x0);
  for (int i = 0; i < m; ++i) {
    if (u(rng) < 0.5)
      lp.row_upper[i] = ax[i] + 5 * u(rng);
    else
      lp.row_lower[i] = ax[i] - 5 * u(rng);
  }
  return lp;
}
}  // namespace

TEST_CASE("DualSimplex: warm start after an added cut or a changed bound", "[milp][simplex][warm]") {
  std::mt19937_64 rng(11);
  LpModel lp = boxedLp(rng, 150, 200);
  DualSimplex s;
  s.load(lp);
  auto cold = s.solve();
  REQUIRE(cold.status == LpStatus::kOptimal);
  REQUIRE(checkOptimal(lp, cold).ok);
  INFO("cold iterations " << cold.iterations);
  REQUIRE(cold.iterations >= 30);

  SECTION("one added cut") {
    // cut off the optimum: sum of the basic structurals' values, tightened
    std::vector<int> cols;
    std::vector<double> vals;
    double act = 0.0;
    for (int j = 0; j < lp.numCols() && cols.size() < 10; ++j)
      if (cold.solution.x[j] > 1e-6 && cold.solution.x[j] < 10 - 1e-6) {
        cols.push_back(j);
        vals.push_back(1.0);
        act += cold.solution.x[j];
      }
    REQUIRE(!cols.empty());
    s.addRow(-kInf, act - 0.5, cols, vals);
    auto warm = s.solve();
    REQUIRE(warm.status == LpStatus::kOptimal);
    auto c = checkOptimal(s.model(), warm);
    INFO(c.why);
    CHECK(c.ok);
    // the same model solved cold agrees
    DualSimplex fresh;
    fresh.load(s.model());
    auto ref = fresh.solve();
    REQUIRE(ref.status == LpStatus::kOptimal);
    CHECK(warm.objective == Approx(ref.objective).epsilon(1e-8));
    INFO("warm iterations " << warm.iterations << " cold of modified " << ref.iterations);
    CHECK(warm.iterations * 3 <= cold.iterations);
  }
  SECTION("one changed bound") {
    int j = -1;
    for (int k = 0; k < lp.numCols(); ++k)
      if (cold.solution.x[k] > 1.0 && cold.solution.x[k] < 9.0) {
        j = k;
        break;
      }
    REQUIRE(j >= 0);
    s.setColBounds(j, 0, std::floor(cold.solution.x[j]));
    auto warm = s.solve();
    REQUIRE(warm.status == LpStatus::kOptimal);
    auto c = checkOptimal(s.model(), warm);
    INFO(c.why);
    CHECK(c.ok);
    INFO("warm iterations " << warm.iterations);
    CHECK(warm.iterations * 3 <= cold.iterations);
  }
  SECTION("changed cost: primal simplex from the old basis") {
    s.setCost(0, lp.cost[0] - 7.0);
    auto warm = s.solve();
    REQUIRE(warm.status == LpStatus::kOptimal);
    auto c = checkOptimal(s.model(), warm);
    INFO(c.why);
    CHECK(c.ok);
    CHECK(warm.iterations * 3 <= cold.iterations);
  }
  SECTION("added column, deleted row, basis round trip") {
    const int rows[] = {0, 1, 2};
    const double vals[] = {1.0, -2.0, 1.0};
    s.addColumn(-30.0, 0, 5, rows, vals);
    auto r1 = s.solve();
    REQUIRE(r1.status == LpStatus::kOptimal);
    CHECK(checkOptimal(s.model(), r1).ok);
    const int del[] = {3, 7};
    s.deleteRows(del);
    auto r2 = s.solve();
    REQUIRE(r2.status == LpStatus::kOptimal);
    CHECK(checkOptimal(s.model(), r2).ok);
    // basis round trip: a fresh solver given this basis needs no iterations
    DualSimplex t;
    t.load(s.model());
    t.setBasis(s.basis());
    auto r3 = t.solve();
    REQUIRE(r3.status == LpStatus::kOptimal);
    CHECK(r3.objective == Approx(r2.objective).epsilon(1e-9));
    CHECK(r3.iterations == 0);
  }
}

TEST_CASE("DualSimplex: tableau rows and basis solves satisfy B^-1 B = I", "[milp][simplex][tableau]") {
  std::mt19937_64 rng(5);
  LpModel lp = boxedLp(rng, 30, 40);
  DualSimplex s;
  s.load(lp);
  auto r = s.solve();
  REQUIRE(r.status == LpStatus::kOptimal);
  const auto head = s.basicVariables();
  const int n = lp.numCols(), m = lp.numRows();
  // The tableau row of position p, applied to the point (x; A x), gives 0.
  for (int p = 0; p < m; p += 3) {
    auto row = s.tableauRow(p);
    double v = 0.0, mag = 0.0;
    for (int j = 0; j < n; ++j) {
      v += row[j] * r.solution.x[j];
      mag += std::abs(row[j] * r.solution.x[j]);
    }
    for (int i = 0; i < m; ++i) {
      v += row[n + i] * r.solution.row_activity[i];
      mag += std::abs(row[n + i] * r.solution.row_activity[i]);
    }
    CHECK(std::abs(v) <= 1e-8 * (1 + mag));
    CHECK(row[head[p]] == 1.0);
  }
  // solveBasis on the column of a basic structural gives a unit vector.
  for (int p = 0; p < m; ++p) {
    const int v = head[p];
    if (v >= n) continue;
    std::vector<double> col(m, 0.0);
    for (int k = lp.a.start[v]; k < lp.a.start[v + 1]; ++k) col[lp.a.index[k]] = lp.a.value[k];
    auto w = s.solveBasis(col);
    for (int q = 0; q < m; ++q) CHECK(w[q] == Approx(q == p ? 1.0 : 0.0).margin(1e-9));
    break;
  }
  // After setBasis the factorisation of the old basis must not be used with the new
  // basis header: solveBasis either refuses (no factorised basis) or solves B w = rhs
  // for the basis now in basicVariables().
  Basis slack;
  slack.col_status.assign(static_cast<std::size_t>(n), VarStatus::kAtLower);
  slack.row_status.assign(static_cast<std::size_t>(m), VarStatus::kBasic);
  s.setBasis(slack);
  const auto head2 = s.basicVariables();
  std::vector<double> rhs(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) rhs[i] = 1.0 + i % 3;
  bool refused = false;
  std::vector<double> w;
  try {
    w = s.solveBasis(rhs);
  } catch (const ModelError&) {
    refused = true;
  }
  if (!refused) {
    std::vector<double> bw(static_cast<std::size_t>(m), 0.0);
    for (int p = 0; p < m; ++p) {
      const int v = head2[p];
      if (v < n) {
        for (int k = lp.a.start[v]; k < lp.a.start[v + 1]; ++k) bw[lp.a.index[k]] += lp.a.value[k] * w[p];
      } else {
        bw[v - n] -= w[p];
      }
    }
    for (int i = 0; i < m; ++i) CHECK(bw[i] == Approx(rhs[i]).margin(1e-9));
  }
  CHECK_THROWS_AS(s.tableauRow(0), ModelError);
}

TEST_CASE("DualSimplex: limits and misuse", "[milp][simplex]") {
  std::mt19937_64 rng(3);
  LpModel lp = boxedLp(rng, 100, 150);
  DualSimplex::Options o;
  o.iteration_limit = 5;
  DualSimplex s(o);
  s.load(lp);
  auto r = s.solve();
  CHECK(r.status == LpStatus::kIterationLimit);
  CHECK(r.iterations <= 6);
  DualSimplex none;
  CHECK_THROWS_AS(none.solve(), ModelError);
  s.options().iteration_limit = INT64_MAX;
  CHECK_THROWS_AS(s.setColBounds(1000, 0, 1), ModelError);
  CHECK_THROWS_AS(s.setColBounds(0, 2, 1), ModelError);
}

// Long warm-start sequences, as in branch-and-cut: bound changes (branching),
// iteration-limited solves that leave the factorisation with etas (strong
// branching, diving), added and deleted rows (cuts, lazy rows) and cost changes,
// all on one DualSimplex object. Every answer is certified and compared with a
// fresh solver on the same modified model.
TEST_CASE("DualSimplex: warm-start sequences with kept factorisations give certified answers",
          "[milp][simplex][warm]") {
  const bool keep = GENERATE(true, false);  // Options::keep_factor_updates
  INFO("keep_factor_updates " << keep);
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int certified = 0, limited = 0, changed_rows = 0;
  for (int inst = 0; inst < 60; ++inst) {
    const LpModel lp0 = randomLp(rng, inst % 2 == 0 ? 0 : 3, 25);
    DualSimplex::Options o;
    o.keep_factor_updates = keep;
    DualSimplex s(o);
    s.load(lp0);
    LpResult last = s.solve();
    std::vector<int> added;  // indices of rows added by the sequence
    for (int step = 0; step < 40; ++step) {
      const LpModel& cur = s.model();
      const int n = cur.numCols();
      const double t = u(rng);
      if (t < 0.45 && n > 0) {
        // branching-like bound change around the last point, or back to the original box
        const int j = static_cast<int>(u(rng) * n) % n;
        double lo = lp0.col_lower[j], up = lp0.col_upper[j];
        if (u(rng) < 0.75 && last.solution.x.size() == static_cast<std::size_t>(n)) {
          const double v = std::floor(last.solution.x[j] + 0.5 * u(rng));
          if (u(rng) < 0.5)
            up = std::max(lo, std::min(up, v));
          else
            lo = std::min(up, std::max(lo, v));
        }
        s.setColBounds(j, lo, up);
      } else if (t < 0.6 && n > 0 && last.status == LpStatus::kOptimal) {
        // a cut through (or just beyond) the last optimum
        std::vector<int> cols;
        std::vector<double> vals;
        double act = 0.0;
        for (int j = 0; j < n; ++j)
          if (u(rng) < 0.4) {
            const double a = std::round(-3 + 6 * u(rng));
            if (a == 0.0) continue;
            cols.push_back(j);
            vals.push_back(a);
            act += a * last.solution.x[j];
          }
        if (!cols.empty()) {
          added.push_back(s.addRow(-kInf, std::floor(act - 0.25 * u(rng)), cols, vals));
          ++changed_rows;
        }
      } else if (t < 0.7 && !added.empty()) {
        const int k =
            static_cast<int>(u(rng) * static_cast<double>(added.size())) % static_cast<int>(added.size());
        const int row = added[static_cast<std::size_t>(k)];
        const int del[] = {row};
        s.deleteRows(del);
        added.erase(added.begin() + k);
        for (int& r : added)
          if (r > row) --r;
        ++changed_rows;
      } else if (t < 0.75 && n > 0) {
        const int j = static_cast<int>(u(rng) * n) % n;
        s.setCost(j, std::round(-6 + 12 * u(rng)));
      }
      // a short iteration-limited solve now and then (leaves etas behind)
      if (u(rng) < 0.4) {
        s.options().iteration_limit = 1 + static_cast<int>(u(rng) * 4);
        const LpResult part = s.solve();
        s.options().iteration_limit = INT64_MAX;
        if (part.status == LpStatus::kIterationLimit) ++limited;
      }
      last = s.solve();
      DualSimplex fresh;
      fresh.load(s.model());
      const LpResult ref = fresh.solve();
      INFO("instance " << inst << " step " << step << " warm " << duet::toString(last.status) << " fresh "
                       << duet::toString(ref.status));
      REQUIRE(last.status == ref.status);
      if (last.status == LpStatus::kOptimal) {
        const auto c = checkOptimal(s.model(), last);
        INFO(c.why);
        CHECK(c.ok);
        CHECK(last.objective == Approx(ref.objective).epsilon(1e-7).margin(1e-7));
      } else if (last.status == LpStatus::kInfeasible) {
        const auto c = checkInfeasible(s.model(), last);
        INFO(c.why);
        CHECK(c.ok);
      } else if (last.status == LpStatus::kUnbounded) {
        const auto c = checkUnbounded(s.model(), last);
        INFO(c.why);
        CHECK(c.ok);
      } else {
        FAIL("unexpected status " << duet::toString(last.status));
      }
      ++certified;
    }
  }
  INFO("certified " << certified << " iteration-limited " << limited << " row changes " << changed_rows);
  CHECK(certified == 60 * 40);
  CHECK(limited > 50);
  CHECK(changed_rows > 100);
}
