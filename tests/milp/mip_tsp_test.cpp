// Lazy constraints: symmetric TSPs with only the degree rows in the model and
// subtour elimination as a constraint handler, against Held-Karp.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "duet/milp/errors.h"
#include "duet/milp/mip_solver.h"
#include "duet/milp/tsp/exact_reference.h"

namespace {

using namespace duet::milp;

struct Edges {
  int n = 0;
  std::vector<std::pair<int, int>> uv;  // edge e joins uv[e].first < uv[e].second
};

Edges completeGraph(int n) {
  Edges g;
  g.n = n;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) g.uv.emplace_back(i, j);
  return g;
}

/// min sum c_e x_e, x(delta(v)) = 2, x binary.
LpModel degreeModel(const Edges& g, const tsp::CostMatrix& c) {
  LpModel m;
  m.row_lower.assign(static_cast<std::size_t>(g.n), 2.0);
  m.row_upper.assign(static_cast<std::size_t>(g.n), 2.0);
  m.a.rows = g.n;
  for (const auto& [u, v] : g.uv) {
    const int rows[2] = {u, v};
    const double vals[2] = {1.0, 1.0};
    m.addColumn(c(u, v), 0.0, 1.0, rows, vals, {}, true);
  }
  return m;
}

/// The row x(delta(S)) >= 2 for the node set S (in_set).
ConstraintRow cutRow(const Edges& g, const std::vector<char>& in_set) {
  ConstraintRow r;
  for (std::size_t e = 0; e < g.uv.size(); ++e)
    if (in_set[g.uv[e].first] != in_set[g.uv[e].second]) {
      r.cols.push_back(static_cast<int>(e));
      r.values.push_back(1.0);
    }
  r.lower = 2.0;
  return r;
}

/// Connected components of the support {e : x_e > threshold}.
std::vector<int> components(const Edges& g, std::span<const double> x, double threshold, int& count) {
  std::vector<int> comp(static_cast<std::size_t>(g.n), -1);
  count = 0;
  for (int s = 0; s < g.n; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> stack{s};
    comp[s] = count;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (std::size_t e = 0; e < g.uv.size(); ++e) {
        if (x[e] <= threshold) continue;
        const auto [a, b] = g.uv[e];
        const int w = a == u ? b : b == u ? a : -1;
        if (w >= 0 && comp[w] < 0) {
          comp[w] = count;
          stack.push_back(w);
        }
      }
    }
    ++count;
  }
  return comp;
}

/// Stoer-Wagner global minimum cut on weights x; returns the cut value and one side.
double minCut(const Edges& g, std::span<const double> x, std::vector<char>& side) {
  const int n = g.n;
  std::vector<std::vector<double>> w(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n), 0.0));
  for (std::size_t e = 0; e < g.uv.size(); ++e) {
    w[g.uv[e].first][g.uv[e].second] += x[e];
    w[g.uv[e].second][g.uv[e].first] += x[e];
  }
  std::vector<std::vector<int>> members(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) members[i] = {i};
  std::vector<int> alive(static_cast<std::size_t>(n));
  std::iota(alive.begin(), alive.end(), 0);
  double best = 1e100;
  std::vector<int> best_set;
  while (alive.size() > 1) {
    std::vector<double> key(static_cast<std::size_t>(n), 0.0);
    std::vector<char> added(static_cast<std::size_t>(n), 0);
    int prev = -1, last = -1;
    for (std::size_t k = 0; k < alive.size(); ++k) {
      int sel = -1;
      for (int v : alive)
        if (!added[v] && (sel < 0 || key[v] > key[sel])) sel = v;
      if (sel < 0) break;
      added[static_cast<std::size_t>(sel)] = 1;
      prev = last;
      last = sel;
      for (int v : alive)
        if (!added[v]) key[v] += w[sel][v];
    }
    if (key[last] < best) {
      best = key[last];
      best_set = members[last];
    }
    // merge last into prev
    for (int v : alive) {
      w[prev][v] += w[last][v];
      w[v][prev] = w[prev][v];
    }
    members[prev].insert(members[prev].end(), members[last].begin(), members[last].end());
    alive.erase(std::find(alive.begin(), alive.end(), last));
  }
  side.assign(static_cast<std::size_t>(n), 0);
  for (int v : best_set) side[v] = 1;
  return best;
}

class SubtourHandler final : public ConstraintHandler {
 public:
  SubtourHandler(const Edges& g, bool separating, RowScope scope = RowScope::kGlobal)
      : g_(g), separating_(separating), scope_(scope) {}
  std::string name() const override { return "subtour"; }
  std::vector<ConstraintRow> check(const CheckContext& ctx) override {
    ++checks;
    int count = 0;
    const std::vector<int> comp = components(g_, ctx.x, 0.5, count);
    std::vector<ConstraintRow> rows;
    if (count == 1) {
      approved.emplace_back(ctx.x.begin(), ctx.x.end());
      return rows;
    }
    for (int k = 0; k < count; ++k) {
      std::vector<char> in(static_cast<std::size_t>(g_.n), 0);
      for (int v = 0; v < g_.n; ++v) in[v] = comp[v] == k;
      rows.push_back(cutRow(g_, in));
      rows.back().scope = scope_;
    }
    return rows;
  }
  std::vector<ConstraintRow> separate(const SeparateContext& ctx) override {
    if (!separating_) return {};
    std::vector<char> side;
    const double v = minCut(g_, ctx.x, side);
    if (v >= 2.0 - 1e-6) return {};
    ConstraintRow r = cutRow(g_, side);
    r.scope = scope_;
    return {r};
  }
  int checks = 0;
  std::vector<std::vector<double>> approved;  ///< every candidate check() accepted

 private:
  const Edges& g_;
  bool separating_;
  RowScope scope_;
};

/// Independent check: x is the incidence vector of a Hamiltonian cycle.
bool isTour(const Edges& g, const std::vector<double>& x) {
  std::vector<int> deg(static_cast<std::size_t>(g.n), 0);
  for (std::size_t e = 0; e < g.uv.size(); ++e) {
    if (x[e] != 0.0 && x[e] != 1.0) return false;
    if (x[e] == 1.0) {
      ++deg[g.uv[e].first];
      ++deg[g.uv[e].second];
    }
  }
  for (int d : deg)
    if (d != 2) return false;
  int count = 0;
  components(g, x, 0.5, count);
  return count == 1;
}

tsp::CostMatrix randomSymmetric(int n, std::mt19937& rng, int kind) {
  tsp::CostMatrix c(n, 0.0);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<std::pair<double, double>> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {u(rng), u(rng)};
  std::uniform_int_distribution<int> small(1, 20);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double d = kind == 0 ? std::round(std::hypot(p[i].first - p[j].first, p[i].second - p[j].second))
                                 : static_cast<double>(small(rng));
      c(i, j) = c(j, i) = d;
    }
  return c;
}

/// A random symmetric TSP as the degree model, with its Held-Karp optimum.
struct LazyTsp {
  Edges g;
  LpModel m;
  double ref = 0.0;
};

LazyTsp randomLazyTsp(int n, std::mt19937& rng, int kind) {
  const tsp::CostMatrix c = randomSymmetric(n, rng, kind);
  LazyTsp t;
  t.ref = tsp::HeldKarp::solve(c).length;
  t.g = completeGraph(n);
  t.m = degreeModel(t.g, c);
  return t;
}

}  // namespace

TEST_CASE("TSP with subtour elimination as lazy constraints matches Held-Karp", "[milp][mip][lazy]") {
  std::mt19937 rng(2026);
  std::int64_t nodes_check = 0, nodes_sep = 0;
  for (int t = 0; t < 40; ++t) {
    const int n = 8 + t % 5;
    const auto [g, m, ref] = randomLazyTsp(n, rng, t % 2);
    for (int sep = 0; sep < 2; ++sep) {
      SubtourHandler h(g, sep == 1);
      MipSolver::Options opt;
      // user cuts only: no generic cuts, so that the node counts compare the handlers
      opt.gomory_cuts = false;
      opt.knapsack_cover_cuts = false;
      // no heuristics either: every tour must come from a node LP
      opt.rounding_heuristic = false;
      opt.diving_frequency = -1;
      opt.rens = false;
      opt.rins_frequency = -1;
      MipSolver solver(opt);
      solver.addHandler(h);
      const MipResult r = solver.solve(m);
      INFO("instance " << t << " n " << n << " separate " << sep << " status " << duet::toString(r.status));
      REQUIRE(r.status == MipStatus::kOptimal);
      REQUIRE(r.has_solution);
      CHECK(isTour(g, r.x));
      CHECK(r.objective == Approx(ref).margin(1e-6));
      CHECK(m.objectiveValue(r.x) == Approx(ref).margin(1e-6));
      CHECK(h.checks > 0);
      (sep ? nodes_sep : nodes_check) += r.nodes;
    }
  }
  WARN("TSP 8-12 nodes, 40 instances: " << nodes_check << " nodes with check() only, " << nodes_sep
                                        << " with separate() too");
  CHECK(nodes_sep <= nodes_check);
}

TEST_CASE("RENS and RINS sub-MIPs on lazy TSPs: only tours that check() approved are returned", "[milp][mip][lazy]") {
  // Only the sub-MIP heuristics produce heuristic candidates here (forced at
  // every node); they run in the full column space with the handler, and the
  // parent checks what they return once more.
  // No generic cuts and check() only, so that the root LP is fractional.
  std::mt19937 rng(4242);
  int with_heuristic_incumbent = 0;
  for (int t = 0; t < 20; ++t) {
    const int n = 10 + t % 5;
    const auto [g, m, ref] = randomLazyTsp(n, rng, t % 2);
    SubtourHandler h(g, false);
    MipSolver::Options opt;
    opt.gomory_cuts = false;
    opt.knapsack_cover_cuts = false;
    opt.mir_cuts = false;
    opt.aggregated_mir_cuts = false;
    opt.rounding_heuristic = false;
    opt.diving_frequency = -1;
    opt.rins_frequency = 1;
    opt.sub_mip_min_fixed = 0.0;
    opt.sub_mip_effort = 1e9;
    std::string log;
    opt.log = [&log](std::string_view s) { log.append(s).push_back('\n'); };
    MipSolver solver(opt);
    solver.addHandler(h);
    const MipResult r = solver.solve(m);
    INFO("instance " << t << " n " << n << " status " << duet::toString(r.status));
    REQUIRE(r.status == MipStatus::kOptimal);
    CHECK(isTour(g, r.x));
    CHECK(r.objective == Approx(ref).margin(1e-6));
    CHECK(std::find(h.approved.begin(), h.approved.end(), r.x) != h.approved.end());
    if (log.find("\n  H ") != std::string::npos) ++with_heuristic_incumbent;
    if (std::getenv("DUET_TEST_LOG")) std::fprintf(stderr, "%s", log.c_str());
  }
  WARN("TSP 10-14 nodes, 20 instances: " << with_heuristic_incumbent << " with an incumbent from RENS / RINS");
  CHECK(with_heuristic_incumbent > 0);
}

TEST_CASE("rows marked local give the same optima", "[milp][mip][lazy]") {
  // Subtour rows are globally valid; marking them local exercises the
  // local-row bookkeeping (install / remove per node, basis padding).
  std::mt19937 rng(77);
  for (int t = 0; t < 16; ++t) {
    const int n = 8 + t % 4;
    const tsp::CostMatrix c = randomSymmetric(n, rng, t % 2);
    const double ref = tsp::HeldKarp::solve(c).length;
    const Edges g = completeGraph(n);
    const LpModel m = degreeModel(g, c);
    SubtourHandler h(g, t % 2 == 0, RowScope::kLocal);
    MipSolver::Options opt;
    opt.gomory_cuts = false;
    MipSolver solver(opt);
    solver.addHandler(h);
    const MipResult r = solver.solve(m);
    INFO("instance " << t << " status " << duet::toString(r.status));
    REQUIRE(r.status == MipStatus::kOptimal);
    CHECK(isTour(g, r.x));
    CHECK(r.objective == Approx(ref).margin(1e-6));
  }
}

TEST_CASE("lazy rows keep a node alive: the first integral LP point is a set of subtours", "[milp][mip][lazy]") {
  // Two far-apart clusters of 4 nodes: the degree LP picks two 4-cycles.
  const int n = 8;
  tsp::CostMatrix c(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) c(i, j) = (i < 4) == (j < 4) ? 1.0 : 100.0;
  const Edges g = completeGraph(n);
  const LpModel m = degreeModel(g, c);
  SubtourHandler h(g, false);
  MipSolver::Options opt;
  opt.rounding_heuristic = false;
  opt.diving_frequency = -1;
  MipSolver solver(opt);
  solver.addHandler(h);
  const MipResult r = solver.solve(m);
  REQUIRE(r.status == MipStatus::kOptimal);
  CHECK(isTour(g, r.x));
  CHECK(r.objective == Approx(tsp::HeldKarp::solve(c).length));
  CHECK(r.lazy_rows_added > 0);
}

namespace {
class BrokenHandler final : public ConstraintHandler {
 public:
  std::string name() const override { return "broken"; }
  std::vector<ConstraintRow> check(const CheckContext&) override {
    ConstraintRow r;
    r.cols = {0};
    r.values = {1.0};
    r.lower = -10.0;  // satisfied by every candidate
    return {r};
  }
};
}  // namespace

TEST_CASE("a handler that rejects without a violated row is a contract error", "[milp][mip][lazy]") {
  LpModel m;
  m.addColumn(1.0, 0.0, 3.0, {}, {}, {}, true);
  BrokenHandler h;
  MipSolver solver;
  solver.addHandler(h);
  CHECK_THROWS_AS(solver.solve(m), ModelError);
}
