// Branch-and-cut against brute-force enumeration on a few hundred small random
// MILPs (knapsacks, set covers, assignments with side constraints, general
// integers with negative bounds and one continuous column), plus infeasible,
// unbounded and LP-integral models.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "duet/milp/errors.h"
#include "duet/milp/mip_solver.h"

namespace {

using namespace duet::milp;

/// Independent feasibility check of x (rows, bounds, integrality).
bool feasible(const LpModel& m, const std::vector<double>& x, double tol = 1e-6) {
  if (static_cast<int>(x.size()) != m.numCols()) return false;
  for (int j = 0; j < m.numCols(); ++j) {
    if (x[j] < m.col_lower[j] - tol || x[j] > m.col_upper[j] + tol) return false;
    if (m.is_integer[j] && std::abs(x[j] - std::round(x[j])) > 1e-9) return false;
  }
  std::vector<double> act(static_cast<std::size_t>(m.numRows()), 0.0);
  for (int j = 0; j < m.numCols(); ++j)
    for (int e = m.a.start[j]; e < m.a.start[j + 1]; ++e) act[m.a.index[e]] += m.a.value[e] * x[j];
  for (int i = 0; i < m.numRows(); ++i)
    if (act[i] < m.row_lower[i] - tol * std::max(1.0, std::abs(m.row_lower[i])) ||
        act[i] > m.row_upper[i] + tol * std::max(1.0, std::abs(m.row_upper[i])))
      return false;
  return true;
}

/// Brute force: enumerates every integer column over its (finite) bounds; at
/// most one continuous column, optimised exactly over the interval the rows
/// leave it. Returns the optimum in the model's sense, nullopt if infeasible.
std::optional<double> bruteForce(const LpModel& m) {
  const int n = m.numCols();
  std::vector<int> ints;
  int cont = -1;
  for (int j = 0; j < n; ++j) {
    if (m.is_integer[j])
      ints.push_back(j);
    else
      cont = j;
  }
  const double sgn = m.sense == ObjSense::kMaximize ? -1.0 : 1.0;
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  for (int j : ints) x[j] = m.col_lower[j];
  std::optional<double> best;
  // rows as dense
  std::vector<std::vector<double>> A(static_cast<std::size_t>(m.numRows()),
                                     std::vector<double>(static_cast<std::size_t>(n), 0.0));
  for (int j = 0; j < n; ++j)
    for (int e = m.a.start[j]; e < m.a.start[j + 1]; ++e) A[m.a.index[e]][j] = m.a.value[e];
  for (;;) {
    double lo = cont >= 0 ? m.col_lower[cont] : 0.0, hi = cont >= 0 ? m.col_upper[cont] : 0.0;
    bool ok = true;
    for (int i = 0; i < m.numRows() && ok; ++i) {
      double act = 0.0;
      for (int j : ints) act += A[i][j] * x[j];
      const double a = cont >= 0 ? A[i][cont] : 0.0;
      if (a == 0.0) {
        if (act < m.row_lower[i] - 1e-9 || act > m.row_upper[i] + 1e-9) ok = false;
      } else {
        double l = (m.row_lower[i] - act) / a, u = (m.row_upper[i] - act) / a;
        if (a < 0) std::swap(l, u);
        lo = std::max(lo, l);
        hi = std::min(hi, u);
      }
    }
    if (ok && cont >= 0 && lo > hi + 1e-9) ok = false;
    if (ok) {
      double obj = m.offset;
      for (int j : ints) obj += m.cost[j] * x[j];
      if (cont >= 0) {
        const double c = sgn * m.cost[cont];
        const double v = c > 0 ? lo : c < 0 ? hi : (std::isfinite(lo) ? lo : std::isfinite(hi) ? hi : 0.0);
        if (!std::isfinite(v)) return std::nullopt;  // unbounded: not generated
        obj += m.cost[cont] * v;
      }
      if (!best || sgn * obj < sgn * *best) best = obj;
    }
    std::size_t k = 0;
    while (k < ints.size()) {
      const int j = ints[k];
      if (x[j] < m.col_upper[j]) {
        x[j] += 1.0;
        break;
      }
      x[j] = m.col_lower[j];
      ++k;
    }
    if (k == ints.size()) break;
  }
  return best;
}

LpModel fromDense(const std::vector<std::vector<double>>& A, std::vector<double> lo, std::vector<double> up,
                  std::vector<double> c, std::vector<double> cl, std::vector<double> cu,
                  std::vector<char> integer, ObjSense sense) {
  LpModel m;
  m.sense = sense;
  m.row_lower = std::move(lo);
  m.row_upper = std::move(up);
  m.a.rows = static_cast<int>(A.size());
  m.a.cols = 0;
  for (std::size_t j = 0; j < c.size(); ++j) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (std::size_t i = 0; i < A.size(); ++i)
      if (A[i][j] != 0.0) {
        rows.push_back(static_cast<int>(i));
        vals.push_back(A[i][j]);
      }
    m.addColumn(c[j], cl[j], cu[j], rows, vals, {}, integer[j] != 0);
  }
  return m;
}

LpModel randomKnapsack(std::mt19937& rng) {
  std::uniform_int_distribution<int> nd(6, 13), w(1, 30), v(1, 40);
  const int n = nd(rng);
  const int rows = 1 + static_cast<int>(rng() % 2);
  std::vector<std::vector<double>> A(static_cast<std::size_t>(rows),
                                     std::vector<double>(static_cast<std::size_t>(n)));
  std::vector<double> lo(static_cast<std::size_t>(rows), -kInf), up;
  for (int i = 0; i < rows; ++i) {
    double total = 0.0;
    for (int j = 0; j < n; ++j) total += A[i][j] = w(rng);
    up.push_back(std::floor(total * 0.4));
  }
  std::vector<double> c(static_cast<std::size_t>(n));
  for (double& x : c) x = v(rng);
  return fromDense(A, lo, up, c, std::vector<double>(static_cast<std::size_t>(n), 0.0),
                   std::vector<double>(static_cast<std::size_t>(n), 1.0),
                   std::vector<char>(static_cast<std::size_t>(n), 1), ObjSense::kMaximize);
}

LpModel randomSetCover(std::mt19937& rng) {
  std::uniform_int_distribution<int> nd(6, 12), md(4, 9), cd(1, 20);
  const int n = nd(rng), m = md(rng);
  std::vector<std::vector<double>> A(static_cast<std::size_t>(m),
                                     std::vector<double>(static_cast<std::size_t>(n), 0.0));
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j)
      if (rng() % 3 == 0) A[i][j] = 1.0;
    A[i][rng() % n] = 1.0;
  }
  std::vector<double> c(static_cast<std::size_t>(n));
  for (double& x : c) x = cd(rng);
  return fromDense(A, std::vector<double>(static_cast<std::size_t>(m), 1.0),
                   std::vector<double>(static_cast<std::size_t>(m), kInf), c,
                   std::vector<double>(static_cast<std::size_t>(n), 0.0),
                   std::vector<double>(static_cast<std::size_t>(n), 1.0),
                   std::vector<char>(static_cast<std::size_t>(n), 1), ObjSense::kMinimize);
}

LpModel randomAssignment(std::mt19937& rng) {
  const int k = 3 + static_cast<int>(rng() % 2);  // 9 or 16 binaries
  const int n = k * k;
  std::uniform_int_distribution<int> cd(0, 30), wd(1, 9);
  std::vector<std::vector<double>> A;
  std::vector<double> lo, up;
  for (int i = 0; i < k; ++i) {
    std::vector<double> r(static_cast<std::size_t>(n), 0.0), q(static_cast<std::size_t>(n), 0.0);
    for (int j = 0; j < k; ++j) {
      r[i * k + j] = 1.0;
      q[j * k + i] = 1.0;
    }
    A.push_back(r);
    A.push_back(q);
    lo.insert(lo.end(), {1.0, 1.0});
    up.insert(up.end(), {1.0, 1.0});
  }
  // side constraint: a budget on random weights
  std::vector<double> w(static_cast<std::size_t>(n));
  double total = 0.0;
  for (double& x : w) total += x = wd(rng);
  A.push_back(w);
  lo.push_back(-kInf);
  up.push_back(std::floor(total / k * 0.8));
  std::vector<double> c(static_cast<std::size_t>(n));
  for (double& x : c) x = cd(rng);
  return fromDense(A, lo, up, c, std::vector<double>(static_cast<std::size_t>(n), 0.0),
                   std::vector<double>(static_cast<std::size_t>(n), 1.0),
                   std::vector<char>(static_cast<std::size_t>(n), 1), ObjSense::kMinimize);
}

LpModel randomGeneral(std::mt19937& rng, bool with_continuous) {
  std::uniform_int_distribution<int> nd(2, 5), md(2, 4), ad(-5, 5), bd(-3, 0), wd(0, 4), cd(-9, 9);
  const int ni = nd(rng), m = md(rng);
  const int n = ni + (with_continuous ? 1 : 0);
  std::vector<double> cl, cu;
  std::vector<char> integer;
  for (int j = 0; j < ni; ++j) {
    const double l = bd(rng);
    cl.push_back(l);
    cu.push_back(l + wd(rng));
    integer.push_back(1);
  }
  if (with_continuous) {
    cl.push_back(-2.5);
    cu.push_back(3.5);
    integer.push_back(0);
  }
  std::vector<std::vector<double>> A(static_cast<std::size_t>(m),
                                     std::vector<double>(static_cast<std::size_t>(n), 0.0));
  std::vector<double> lo, up;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) A[i][j] = ad(rng);
    // rhs around the activity of the box centre, sometimes an equality or a range
    double centre = 0.0;
    for (int j = 0; j < n; ++j) centre += A[i][j] * 0.5 * (cl[j] + cu[j]);
    const int kind = static_cast<int>(rng() % 4);
    const double b = std::round(centre) + static_cast<int>(rng() % 5) - 2;
    if (kind == 0) {
      lo.push_back(-kInf);
      up.push_back(b);
    } else if (kind == 1) {
      lo.push_back(b);
      up.push_back(kInf);
    } else if (kind == 2) {
      lo.push_back(b - 2);
      up.push_back(b + 1);
    } else {
      lo.push_back(b);
      up.push_back(with_continuous ? b + 0.5 : b);
    }
  }
  std::vector<double> c(static_cast<std::size_t>(n));
  for (double& x : c) x = cd(rng);
  if (with_continuous) c.back() = cd(rng) + 0.25;
  return fromDense(A, lo, up, c, cl, cu, integer, rng() % 2 ? ObjSense::kMinimize : ObjSense::kMaximize);
}

void checkAgainstBruteForce(const LpModel& m, const MipSolver::Options& opt, int id) {
  const std::optional<double> ref = bruteForce(m);
  MipSolver solver(opt);
  const MipResult r = solver.solve(m);
  INFO("instance " << id << " status " << duet::toString(r.status) << " objective " << r.objective << " ref "
                   << (ref ? *ref : 0.0) << " nodes " << r.nodes);
  if (!ref) {
    CHECK(r.status == MipStatus::kInfeasible);
    CHECK_FALSE(r.has_solution);
    return;
  }
  REQUIRE(r.status == MipStatus::kOptimal);
  REQUIRE(r.has_solution);
  CHECK(feasible(m, r.x));
  CHECK(r.objective == Approx(*ref).margin(1e-6));
  CHECK(m.objectiveValue(r.x) == Approx(*ref).margin(1e-6));
  // the bound is a valid bound and closes the gap
  if (m.sense == ObjSense::kMinimize)
    CHECK(r.bound <= *ref + 1e-6);
  else
    CHECK(r.bound >= *ref - 1e-6);
}

MipSolver::Options quiet() {
  MipSolver::Options o;
  if (std::getenv("DUET_TEST_LOG"))
    o.log = [](std::string_view s) { std::fprintf(stderr, "%.*s\n", static_cast<int>(s.size()), s.data()); };
  if (std::getenv("DUET_NO_GMI")) o.gomory_cuts = false;
  if (std::getenv("DUET_NO_COVER")) o.knapsack_cover_cuts = false;
  return o;
}

}  // namespace

TEST_CASE("random knapsacks match brute force", "[milp][mip]") {
  std::mt19937 rng(11);
  for (int t = 0; t < 60; ++t) checkAgainstBruteForce(randomKnapsack(rng), quiet(), t);
}

TEST_CASE("random set covers match brute force", "[milp][mip]") {
  std::mt19937 rng(12);
  for (int t = 0; t < 60; ++t) checkAgainstBruteForce(randomSetCover(rng), quiet(), t);
}

TEST_CASE("random assignments with a side constraint match brute force", "[milp][mip]") {
  std::mt19937 rng(13);
  for (int t = 0; t < 50; ++t) {
    const LpModel m = randomAssignment(rng);
    if (std::getenv("DUET_TEST_ONLY") && std::atoi(std::getenv("DUET_TEST_ONLY")) != t) continue;
    checkAgainstBruteForce(m, quiet(), t);
  }
}

TEST_CASE("random general integers with negative bounds match brute force", "[milp][mip]") {
  std::mt19937 rng(14);
  for (int t = 0; t < 80; ++t) checkAgainstBruteForce(randomGeneral(rng, t % 3 == 0), quiet(), t);
}

TEST_CASE("with probing on, random models match brute force", "[milp][mip]") {
  // Probing is off by default (MipSolver::Options::probing); this runs the
  // solver with it on models with binaries (knapsacks, set covers, assignments,
  // general integers with binaries among them).
  std::mt19937 rng(16);
  MipSolver::Options opt = quiet();
  opt.probing = true;
  for (int t = 0; t < 60; ++t) {
    const LpModel m = t % 4 == 0   ? randomKnapsack(rng)
                      : t % 4 == 1 ? randomSetCover(rng)
                      : t % 4 == 2 ? randomAssignment(rng)
                                   : randomGeneral(rng, t % 8 == 3);
    checkAgainstBruteForce(m, opt, t);
  }
}

TEST_CASE("options variants give the same optima", "[milp][mip]") {
  std::mt19937 rng(15);
  MipSolver::Options plain;
  plain.branching = BranchingRule::kMostFractional;
  plain.presolve = false;
  plain.gomory_cuts = false;
  plain.knapsack_cover_cuts = false;
  plain.mir_cuts = false;
  plain.rounding_heuristic = false;
  plain.diving_frequency = -1;
  for (int t = 0; t < 40; ++t) {
    const LpModel m = t % 2 ? randomKnapsack(rng) : randomGeneral(rng, t % 4 == 0);
    checkAgainstBruteForce(m, plain, t);
  }
}

TEST_CASE("an integer-infeasible model with a feasible LP relaxation", "[milp][mip]") {
  // 2 x1 + 2 x2 = 1, x integer in [0, 3]
  const LpModel m =
      fromDense({{2.0, 2.0}}, {1.0}, {1.0}, {1.0, 1.0}, {0.0, 0.0}, {3.0, 3.0}, {1, 1}, ObjSense::kMinimize);
  MipSolver solver;
  const MipResult r = solver.solve(m);
  CHECK(r.status == MipStatus::kInfeasible);
  CHECK_FALSE(r.has_solution);
}

TEST_CASE("an unbounded model", "[milp][mip]") {
  // max x1 + x2, x1 - x2 <= 3, x integer >= 0
  const LpModel m = fromDense({{1.0, -1.0}}, {-kInf}, {3.0}, {1.0, 1.0}, {0.0, 0.0}, {kInf, kInf}, {1, 1},
                              ObjSense::kMaximize);
  MipSolver solver;
  const MipResult r = solver.solve(m);
  CHECK(r.status == MipStatus::kUnbounded);
}

TEST_CASE("a model whose LP relaxation is integral needs one node", "[milp][mip]") {
  // a 4x4 assignment problem (totally unimodular)
  std::mt19937 rng(3);
  const int k = 4, n = k * k;
  std::vector<std::vector<double>> A;
  std::vector<double> lo, up;
  for (int i = 0; i < k; ++i) {
    std::vector<double> r(n, 0.0), q(n, 0.0);
    for (int j = 0; j < k; ++j) {
      r[i * k + j] = 1.0;
      q[j * k + i] = 1.0;
    }
    A.push_back(r);
    A.push_back(q);
    lo.insert(lo.end(), {1.0, 1.0});
    up.insert(up.end(), {1.0, 1.0});
  }
  std::vector<double> c(n);
  for (double& x : c) x = static_cast<double>(rng() % 50);
  const LpModel m = fromDense(A, lo, up, c, std::vector<double>(n, 0.0), std::vector<double>(n, 1.0),
                              std::vector<char>(n, 1), ObjSense::kMinimize);
  MipSolver solver;
  const MipResult r = solver.solve(m);
  REQUIRE(r.status == MipStatus::kOptimal);
  CHECK(r.nodes == 1);
  CHECK(r.objective == Approx(*bruteForce(m)));
  CHECK(r.cuts_added == 0);
}

TEST_CASE("a start solution is used and checked", "[milp][mip]") {
  std::mt19937 rng(21);
  const LpModel m = randomKnapsack(rng);
  MipSolver::Options opt;
  opt.start_solution.assign(static_cast<std::size_t>(m.numCols()), 0.0);  // feasible: empty knapsack
  MipSolver solver(opt);
  const MipResult r = solver.solve(m);
  REQUIRE(r.status == MipStatus::kOptimal);
  CHECK(r.objective == Approx(*bruteForce(m)));
  MipSolver::Options bad;
  bad.start_solution.assign(3, 0.0);
  MipSolver s2(bad);
  CHECK_THROWS_AS(s2.solve(m), ModelError);
}

TEST_CASE("limits stop the search with a valid bound", "[milp][mip]") {
  std::mt19937 rng(5);
  MipSolver::Options opt;
  opt.node_limit = 1;
  opt.root_cut_rounds = 0;
  opt.diving_frequency = -1;
  opt.rounding_heuristic = false;
  for (int t = 0; t < 20; ++t) {
    const LpModel m = randomKnapsack(rng);
    const double ref = *bruteForce(m);
    MipSolver solver(opt);
    const MipResult r = solver.solve(m);
    CHECK((r.status == MipStatus::kNodeLimit || r.status == MipStatus::kOptimal));
    CHECK(r.bound >= ref - 1e-6);  // maximisation: the bound is an upper bound
    if (r.has_solution) CHECK(feasible(m, r.x));
  }
}

TEST_CASE("RENS and RINS at every node give the same optima", "[milp][mip]") {
  // The sub-MIP heuristics forced everywhere (no minimum fixing rate, no
  // effort budget), rounding and diving off: every heuristic incumbent comes
  // from a restricted sub-model whose solution is expanded back.
  std::mt19937 rng(16);
  MipSolver::Options opt = quiet();
  opt.rounding_heuristic = false;
  opt.diving_frequency = -1;
  opt.rins_frequency = 1;
  opt.sub_mip_min_fixed = 0.0;
  opt.sub_mip_effort = 1e9;
  for (int t = 0; t < 80; ++t) {
    const LpModel m = t % 4 == 0   ? randomKnapsack(rng)
                      : t % 4 == 1 ? randomAssignment(rng)
                      : t % 4 == 2 ? randomSetCover(rng)
                                   : randomGeneral(rng, t % 8 == 3);
    checkAgainstBruteForce(m, opt, t);
  }
}

TEST_CASE("an objective cutoff keeps only strictly better solutions", "[milp][mip]") {
  std::mt19937 rng(17);
  int tried = 0;
  for (int t = 0; t < 60; ++t) {
    const LpModel m = t % 2 ? randomKnapsack(rng) : randomGeneral(rng, t % 4 == 0);
    const std::optional<double> ref = bruteForce(m);
    if (!ref) continue;
    ++tried;
    const double worse = m.sense == ObjSense::kMinimize ? 0.5 : -0.5;
    MipSolver::Options opt = quiet();
    opt.objective_cutoff = *ref + worse;  // the optimum is strictly better
    const MipResult a = MipSolver(opt).solve(m);
    INFO("instance " << t << " ref " << *ref << " status " << duet::toString(a.status));
    REQUIRE(a.status == MipStatus::kOptimal);
    CHECK(a.objective == Approx(*ref).margin(1e-6));
    CHECK(feasible(m, a.x));
    opt.objective_cutoff = *ref;  // nothing is strictly better than the optimum
    const MipResult b = MipSolver(opt).solve(m);
    CHECK(b.status == MipStatus::kInfeasible);
    CHECK_FALSE(b.has_solution);
  }
  CHECK(tried > 30);
}
