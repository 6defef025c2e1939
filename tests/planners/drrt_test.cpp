// PRM, Dijkstra tables and dRRT* on the box test space (planners/box_space.h).
#include "duet/planners/drrt.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "duet/base/error.h"
#include "duet/planners/box_space.h"
#include "duet/planners/roadmap.h"

using namespace duet;
using planners::State;

namespace {

State s2(double x, double y) {
  State q(2);
  q << x, y;
  return q;
}

planners::AxisBox box2(double x0, double y0, double x1, double y1) { return {s2(x0, y0), s2(x1, y1)}; }

// Unit square with a vertical wall at x in [0.45, 0.55] that leaves a gap y in [0.4, 0.6].
planners::BoxArmSpace wallSpace() {
  return planners::BoxArmSpace(s2(0, 0), s2(1, 1), {box2(0.45, 0.0, 0.55, 0.4), box2(0.45, 0.6, 0.55, 1.0)});
}

// Floyd-Warshall over the edges not known invalid (the reference for dijkstra).
std::vector<std::vector<double>> floydWarshall(const planners::Roadmap& rm) {
  const auto n = static_cast<std::size_t>(rm.vertexCount());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (std::size_t v = 0; v < n; ++v) {
    d[v][v] = 0.0;
    for (const auto& a : rm.arcs(static_cast<int>(v)))
      if (rm.edgeStatus(a.edge) != planners::EdgeStatus::kInvalid)
        d[v][static_cast<std::size_t>(a.to)] = std::min(d[v][static_cast<std::size_t>(a.to)], a.length);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

// Exact minimum of max(L0, L1) over all walks of the explicit tensor graph (both arms'
// roadmaps, every edge checked directly with the spaces): label-correcting search with
// Pareto sets of (L0, L1) per composite vertex. Independent of DrrtPlanner.
double tensorOptimum(const planners::Roadmap& r0, const planners::Roadmap& r1,
                     const planners::ArmPairSpace& pair, std::array<int, 2> start, std::array<int, 2> goal) {
  using Label = std::array<double, 2>;
  std::map<std::array<int, 2>, std::vector<Label>> labels;
  std::vector<std::pair<std::array<int, 2>, Label>> queue{{start, {0.0, 0.0}}};
  labels[start].push_back({0.0, 0.0});
  const auto moves = [](const planners::Roadmap& rm, int v) {
    std::vector<std::pair<int, double>> out{{v, 0.0}};
    for (const auto& a : rm.arcs(v))
      if (rm.space().edgeValid(rm.state(v), rm.state(a.to))) out.emplace_back(a.to, a.length);
    return out;
  };
  while (!queue.empty()) {
    const auto [q, g] = queue.back();
    queue.pop_back();
    const auto& cur = labels[q];
    if (std::find(cur.begin(), cur.end(), g) == cur.end()) continue;  // superseded
    for (const auto& [u0, l0] : moves(r0, q[0])) {
      for (const auto& [u1, l1] : moves(r1, q[1])) {
        if (u0 == q[0] && u1 == q[1]) continue;
        if (!pair.pairEdgeValid(r0.state(q[0]), r0.state(u0), r1.state(q[1]), r1.state(u1))) continue;
        const Label ng{g[0] + l0, g[1] + l1};
        auto& ls = labels[{u0, u1}];
        bool dominated = false;
        for (const Label& l : ls) dominated = dominated || (l[0] <= ng[0] + 1e-12 && l[1] <= ng[1] + 1e-12);
        if (dominated) continue;
        ls.erase(std::remove_if(ls.begin(), ls.end(),
                                [&](const Label& l) { return ng[0] <= l[0] && ng[1] <= l[1]; }),
                 ls.end());
        ls.push_back(ng);
        queue.push_back({{u0, u1}, ng});
      }
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Label& l : labels[goal]) best = std::min(best, std::max(l[0], l[1]));
  return best;
}

// Every composite edge of the path: arm motions valid by a fine resolution check, and
// the two points never closer than `separation` by dense sampling of the synchronous
// motion (independent of the exact tests the planner uses). The geometry is the result's
// states; path vertices of the given roadmaps (not added by densification) must carry
// their states, and two such consecutive vertices must be joined by a roadmap edge.
void requireValidPath(const planners::Roadmap& r0, const planners::Roadmap& r1, const planners::DrrtResult& r,
                      double separation) {
  const std::array<const planners::Roadmap*, 2> rm{&r0, &r1};
  const auto& path = r.path;
  for (std::size_t k = 0; k < 2; ++k) {
    REQUIRE(r.states[k].size() == path.size());
    for (std::size_t i = 0; i < path.size(); ++i)
      if (path[i][k] < rm[k]->vertexCount()) REQUIRE(r.states[k][i] == rm[k]->state(path[i][k]));
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    const State& a0 = r.states[0][i - 1];
    const State& b0 = r.states[0][i];
    const State& a1 = r.states[1][i - 1];
    const State& b1 = r.states[1][i];
    for (std::size_t k = 0; k < 2; ++k) {
      const int u = path[i - 1][k], v = path[i][k];
      if (u != v && u < rm[k]->vertexCount() && v < rm[k]->vertexCount()) REQUIRE(rm[k]->findEdge(u, v) >= 0);
    }
    REQUIRE(planners::checkedEdge(r0.space(), a0, b0, 1e-4));
    REQUIRE(planners::checkedEdge(r1.space(), a1, b1, 1e-4));
    for (int s = 0; s <= 1000; ++s) {
      const double u = s / 1000.0;
      REQUIRE(((a0 + u * (b0 - a0)) - (a1 + u * (b1 - a1))).norm() >= separation - 1e-12);
    }
  }
}

// Corridor y = 0 with vertices at x = 0, step, ..., 4 and a pocket vertex (2, 1) above
// x = 2; both arms use the same hand-made roadmap.
planners::Roadmap corridorRoadmap(const planners::ArmSpace& space, double step, int& pocket, int& right_end) {
  planners::Roadmap rm(space);
  const int n = static_cast<int>(std::lround(4.0 / step));
  int mid = -1;
  for (int i = 0; i <= n; ++i) {
    const int v = rm.addVertex(s2(i * step, 0.0), true);
    if (i > 0) rm.addEdge(v - 1, v);
    if (std::abs(i * step - 2.0) < 1e-12) mid = v;
  }
  right_end = n;
  pocket = rm.addVertex(s2(2.0, 1.0), true);
  rm.addEdge(mid, pocket);
  return rm;
}

}  // namespace

TEST_CASE("kd-tree: k nearest equal brute force", "[planners][prm]") {
  core::Xoshiro256 rng(5);
  for (int dim : {1, 2, 3, 7}) {
    std::vector<State> pts;
    for (int i = 0; i < 400; ++i) {
      State p(dim);
      for (int j = 0; j < dim; ++j) p[j] = std::floor(rng.uniform(0.0, 20.0));  // many ties
      pts.push_back(p);
    }
    const planners::KdTree tree(pts);
    for (int q = 0; q < 50; ++q) {
      State x(dim);
      for (int j = 0; j < dim; ++j) x[j] = rng.uniform(-1.0, 21.0);
      for (int k : {1, 5, 17, 400, 500}) {
        INFO("dim " << dim << " k " << k);
        CHECK(tree.nearest(x, k) == planners::bruteForceNearest(pts, x, k));
      }
    }
  }
}

TEST_CASE("PRM*: connected through the gap, k-nearest edges, edges valid", "[planners][prm]") {
  const planners::BoxArmSpace space = wallSpace();
  planners::PrmOptions opt;
  opt.vertices = 300;
  opt.seed = 3;
  planners::Roadmap rm = planners::buildPrm(space, {s2(0.1, 0.5), s2(0.9, 0.5), s2(0.1, 0.5)}, opt);
  REQUIRE(rm.specialCount() == 3);
  CHECK(rm.specialVertex(0) == rm.specialVertex(2));  // equal special states share a vertex
  REQUIRE(rm.vertexCount() == 302);
  CHECK(rm.connectionK() == static_cast<int>(std::ceil(std::exp(1.0) * 1.5 * std::log(302.0))));
  // Lazy: nothing checked yet.
  CHECK(rm.edgeChecks() == 0);
  std::vector<State> pts;
  for (int v = 0; v < rm.vertexCount(); ++v) {
    CHECK(space.stateValid(rm.state(v)));
    pts.push_back(rm.state(v));
  }
  // Every vertex is joined to its k nearest (brute force).
  for (int v = 0; v < rm.vertexCount(); v += 7) {
    for (int u : planners::bruteForceNearest(pts, rm.state(v), rm.connectionK() + 1))
      if (u != v) CHECK(rm.findEdge(v, u) >= 0);
  }
  rm.validateAllEdges();
  std::size_t valid = 0;
  for (std::size_t e = 0; e < rm.edgeCount(); ++e)
    valid += rm.edgeStatus(static_cast<int>(e)) == planners::EdgeStatus::kValid;
  CHECK(valid > 0);
  CHECK(valid < rm.edgeCount());  // some edges cross the wall
  for (int v = 0; v < rm.vertexCount(); ++v)
    for (const auto& a : rm.arcs(v))
      CHECK((rm.edgeStatus(a.edge) == planners::EdgeStatus::kValid) ==
            planners::checkedEdge(space, rm.state(v), rm.state(a.to), 1e-4));
  const planners::ShortestPathTable t = planners::dijkstra(rm, rm.specialVertex(0));
  const double d = t.dist[static_cast<std::size_t>(rm.specialVertex(1))];
  REQUIRE(d < planners::kUnreachable);
  // Through the gap: at least the straight distance; the path follows `toward`.
  CHECK(d >= 0.8);
  double walked = 0.0;
  for (int v = rm.specialVertex(1); v != rm.specialVertex(0); v = t.toward[static_cast<std::size_t>(v)]) {
    const int next = t.toward[static_cast<std::size_t>(v)];
    REQUIRE(next >= 0);
    const int e = rm.findEdge(v, next);
    REQUIRE(e >= 0);
    CHECK(rm.edgeStatus(e) == planners::EdgeStatus::kValid);
    walked += (rm.state(v) - rm.state(next)).norm();
  }
  CHECK(walked == Approx(d).epsilon(1e-12));
}

TEST_CASE("Dijkstra tables equal Floyd-Warshall on small roadmaps", "[planners][prm]") {
  const planners::BoxArmSpace space = wallSpace();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    planners::PrmOptions opt;
    opt.vertices = 40;
    opt.seed = seed;
    opt.star = seed % 2 == 0;
    opt.k = 4;
    opt.lazy = seed % 3 != 0;
    planners::Roadmap rm = planners::buildPrm(space, {s2(0.1, 0.1)}, opt);
    // Discover part of the edges (every other one) as a lazy search would.
    for (std::size_t e = 0; e < rm.edgeCount(); e += 2) rm.checkEdge(static_cast<int>(e));
    const auto ref = floydWarshall(rm);
    for (int s = 0; s < rm.vertexCount(); ++s) {
      const planners::ShortestPathTable t = planners::dijkstra(rm, s);
      for (int v = 0; v < rm.vertexCount(); ++v) {
        const double a = t.dist[static_cast<std::size_t>(v)],
                     b = ref[static_cast<std::size_t>(s)][static_cast<std::size_t>(v)];
        INFO("seed " << seed << " source " << s << " vertex " << v);
        if (std::isinf(b)) {
          CHECK(std::isinf(a));
        } else {
          CHECK(a == Approx(b).epsilon(1e-12).margin(1e-15));
        }
      }
    }
  }
}

TEST_CASE("dRRT*: corridor swap with a side pocket reaches the hand-computed optimum", "[planners][drrt]") {
  // Two points 0.8 apart at least swap ends of a corridor; one must wait in the pocket.
  // By hand: the arm that uses the pocket walks 4 + 2 (in and out), the other 4, so the
  // Eq. 4 optimum is 6; the exhaustive tensor search must agree.
  const planners::BoxArmSpace space(s2(-1, -1), s2(5, 2), {});
  const planners::BoxPairSpace pair(space, space, 0.8);
  for (double step : {1.0, 0.5}) {
    int pocket = -1, right = -1;
    planners::Roadmap r0 = corridorRoadmap(space, step, pocket, right);
    planners::Roadmap r1 = corridorRoadmap(space, step, pocket, right);
    const std::array<int, 2> start{0, right}, goal{right, 0};
    const double exact = tensorOptimum(r0, r1, pair, start, goal);
    CHECK(exact == Approx(6.0).epsilon(1e-12));
    planners::DrrtPlanner planner(r0, r1, pair);
    // The sweep; the paper's expansions on these fixed roadmaps (densification off: a
    // grown roadmap leaves the corridor) with and without the certification sweep.
    for (const char* variant : {"sweep", "paper", "paper without certification"}) {
      planners::DrrtOptions opt;
      opt.time_limit_s = 0.0;
      opt.max_iterations = 3000;
      opt.seed = 2;
      opt.mode = std::string(variant) == "sweep" ? planners::DrrtMode::kSweep : planners::DrrtMode::kPaper;
      opt.densify_every = 0;
      opt.certify = std::string(variant) != "paper without certification";
      if (!opt.certify) opt.max_iterations = 20000;
      const planners::DrrtResult r = planner.plan(start, goal, opt);
      INFO(variant << " step " << step << " iterations " << r.iterations);
      if (opt.mode == planners::DrrtMode::kPaper) {
        CHECK(r.informed_expansions > 0);
        CHECK(r.random_expansions > 0);
      }
      if (!opt.certify) CHECK(r.best_first_expansions == 0);
      REQUIRE(r.status == planners::DrrtStatus::kFound);
      CHECK(r.cost == Approx(exact).epsilon(1e-12));
      CHECK(std::min(r.lengths[0], r.lengths[1]) == Approx(4.0).epsilon(1e-12));
      CHECK(r.lower_bound == Approx(4.0).epsilon(1e-12));
      REQUIRE(r.path.front() == start);
      REQUIRE(r.path.back() == goal);
      requireValidPath(r0, r1, r, 0.8);
      // Some composite vertex has one arm in the pocket.
      bool pocketed = false;
      for (const auto& q : r.path) pocketed = pocketed || q[0] == pocket || q[1] == pocket;
      CHECK(pocketed);
    }
  }
}

namespace {

// A 2-D box world with obstacles and two arms of "radius" 0.05 (separation 0.1).
struct RandomWorld {
  planners::BoxArmSpace space{
      s2(0, 0), s2(1, 1), {box2(0.3, 0.0, 0.4, 0.45), box2(0.3, 0.55, 0.4, 1.0), box2(0.6, 0.2, 0.75, 0.8)}};
  planners::BoxPairSpace pair{space, space, 0.1};
};

}  // namespace

TEST_CASE("dRRT*: cost never increases with more iterations, paths valid", "[planners][drrt]") {
  RandomWorld w;
  planners::PrmOptions opt;
  opt.vertices = 200;
  opt.seed = 11;
  const std::vector<State> special{s2(0.1, 0.3), s2(0.9, 0.7), s2(0.9, 0.3), s2(0.1, 0.7)};
  // Fresh roadmaps per run: lazy edge checks of one query change what the next one
  // sees, so "more iterations" is compared on identical starting states.
  opt.seed = 12;
  const planners::PrmOptions opt1 = opt;
  opt.seed = 11;
  // Sweep with best-first shares 0.3 and 0.95 (-1 below), and the paper's mode (densifying).
  for (double best_first : {0.3, 0.95, -1.0}) {
    double previous = std::numeric_limits<double>::infinity();
    bool found_before = false;
    int found_runs = 0;
    for (long iters : {20L, 50L, 100L, 200L, 400L, 800L, 1600L, 2400L, 3200L}) {
      planners::Roadmap r0 = planners::buildPrm(w.space, special, opt);
      planners::Roadmap r1 = planners::buildPrm(w.space, special, opt1);
      planners::DrrtPlanner planner(r0, r1, w.pair);
      const std::array<int, 2> start{r0.specialVertex(0), r1.specialVertex(2)};
      const std::array<int, 2> goal{r0.specialVertex(1), r1.specialVertex(3)};
      planners::DrrtOptions d;
      d.time_limit_s = 0.0;
      d.max_iterations = iters;
      d.seed = 4;
      d.stop_at_lower_bound = false;
      d.mode = best_first < 0 ? planners::DrrtMode::kPaper : planners::DrrtMode::kSweep;
      if (best_first >= 0) d.best_first_probability = best_first;
      const planners::DrrtResult r = planner.plan(start, goal, d);
      INFO("best-first " << best_first << ", iterations " << iters);
      if (found_before) REQUIRE(r.status == planners::DrrtStatus::kFound);
      if (r.status != planners::DrrtStatus::kFound) continue;
      found_before = true;
      ++found_runs;
      CHECK(r.cost <= previous);
      CHECK(r.cost >= r.lower_bound - 1e-12);
      CHECK(r.cost == Approx(std::max(r.lengths[0], r.lengths[1])).epsilon(1e-15));
      for (std::size_t i = 1; i < r.improvements.size(); ++i)
        CHECK(r.improvements[i].second < r.improvements[i - 1].second);
      previous = r.cost;
      requireValidPath(r0, r1, r, 0.1);
      // Lengths are the sums along the path.
      std::array<double, 2> sum{0.0, 0.0};
      for (std::size_t i = 1; i < r.path.size(); ++i)
        for (std::size_t k = 0; k < 2; ++k) sum[k] += (r.states[k][i] - r.states[k][i - 1]).norm();
      CHECK(sum[0] == Approx(r.lengths[0]).epsilon(1e-12));
      CHECK(sum[1] == Approx(r.lengths[1]).epsilon(1e-12));
      // Timed paths: shared stamps per composite vertex, arc lengths preserved.
      const auto timed = planner.timedPaths(r, 2.0);
      for (int k = 0; k < 2; ++k) {
        double arc = 0.0;
        const auto& p = timed[static_cast<std::size_t>(k)];
        REQUIRE(p.front().t == 0.0);
        for (std::size_t i = 1; i < p.size(); ++i) {
          CHECK(p[i].t >= p[i - 1].t);
          arc += std::hypot(p[i].q[0] - p[i - 1].q[0], p[i].q[1] - p[i - 1].q[1]);
        }
        CHECK(arc == Approx(r.lengths[static_cast<std::size_t>(k)]).epsilon(1e-12));
      }
    }
    CHECK(found_runs >= 2);
  }
}

TEST_CASE("dRRT*: a fixed arm stays, bad queries", "[planners][drrt]") {
  RandomWorld w;
  planners::PrmOptions opt;
  opt.vertices = 150;
  const std::vector<State> special{s2(0.1, 0.5), s2(0.9, 0.5), s2(0.5, 0.1)};
  planners::Roadmap r0 = planners::buildPrm(w.space, special, opt);
  planners::Roadmap r1 = planners::buildPrm(w.space, special, opt);
  planners::DrrtPlanner planner(r0, r1, w.pair);
  planners::DrrtOptions d;
  d.time_limit_s = 0.0;
  d.max_iterations = 2000;
  d.fixed = {false, true};
  const planners::DrrtResult r =
      planner.plan({r0.specialVertex(0), r1.specialVertex(2)}, {r0.specialVertex(1), r1.specialVertex(2)}, d);
  REQUIRE(r.status == planners::DrrtStatus::kFound);
  for (const auto& q : r.path) CHECK(q[1] == r1.specialVertex(2));
  CHECK(r.lengths[1] == 0.0);
  CHECK_THROWS_AS(
      planner.plan({r0.specialVertex(0), r1.specialVertex(2)}, {r0.specialVertex(1), r1.specialVertex(1)}, d),
      duet::InputError);
  CHECK_THROWS_AS(planner.plan({-1, 0}, {0, 0}, d), duet::InputError);
  // Both arms wanting the same goal point: the goal pair collides.
  d.fixed = {false, false};
  CHECK(
      planner.plan({r0.specialVertex(0), r1.specialVertex(1)}, {r0.specialVertex(2), r1.specialVertex(2)}, d)
          .status == planners::DrrtStatus::kInvalidEndpoint);
}

TEST_CASE("PRM and dRRT*: same seed, same roadmap and path", "[planners][drrt]") {
  RandomWorld w;
  const std::vector<State> special{s2(0.1, 0.3), s2(0.9, 0.7), s2(0.9, 0.3), s2(0.1, 0.7)};
  const auto run = [&](std::uint64_t seed) {
    planners::PrmOptions opt;
    opt.vertices = 150;
    opt.seed = seed;
    planners::Roadmap r0 = planners::buildPrm(w.space, special, opt);
    planners::Roadmap r1 = planners::buildPrm(w.space, special, opt);
    planners::DrrtPlanner planner(r0, r1, w.pair);
    planners::DrrtOptions d;
    d.time_limit_s = 0.0;
    d.max_iterations = 500;
    d.seed = seed;
    d.stop_at_lower_bound = false;
    const auto r = planner.plan({r0.specialVertex(0), r1.specialVertex(2)},
                                {r0.specialVertex(1), r1.specialVertex(3)}, d);
    std::vector<std::vector<double>> states;
    for (int v = 0; v < r0.vertexCount(); ++v) states.push_back({r0.state(v)[0], r0.state(v)[1]});
    std::vector<std::pair<int, int>> edges;
    for (int v = 0; v < r0.vertexCount(); ++v)
      for (const auto& a : r0.arcs(v)) edges.emplace_back(v, a.to);
    return std::make_tuple(states, edges, r.path, r.cost);
  };
  CHECK(run(7) == run(7));
  CHECK(std::get<0>(run(7)) != std::get<0>(run(8)));
}

TEST_CASE("PRM*: edges are exactly the symmetric k-nearest relation (d = 2 kd-tree, d = 7 brute force)",
          "[planners][prm]") {
  for (int d : {2, 7}) {
    const planners::BoxArmSpace space(State::Zero(d), State::Ones(d), {});
    planners::PrmOptions opt;
    opt.vertices = 120;
    opt.seed = 21;
    const planners::Roadmap rm = planners::buildPrm(space, {}, opt);
    std::vector<State> pts;
    for (int v = 0; v < rm.vertexCount(); ++v) pts.push_back(rm.state(v));
    std::set<std::pair<int, int>> expected, actual;
    for (int v = 0; v < rm.vertexCount(); ++v) {
      for (int u : planners::bruteForceNearest(pts, pts[static_cast<std::size_t>(v)], rm.connectionK() + 1))
        if (u != v) expected.insert({std::min(u, v), std::max(u, v)});
      for (const auto& a : rm.arcs(v)) actual.insert({std::min(a.to, v), std::max(a.to, v)});
    }
    INFO("d = " << d);
    CHECK(actual == expected);
    CHECK(rm.edgeCount() == expected.size());
  }
}

TEST_CASE("dRRT* paper mode: informed and random expansions, rewiring and densification all run",
          "[planners][drrt]") {
  RandomWorld w;
  planners::PrmOptions opt;
  opt.vertices = 200;
  opt.seed = 11;
  const std::vector<State> special{s2(0.1, 0.3), s2(0.9, 0.7), s2(0.9, 0.3), s2(0.1, 0.7)};
  planners::Roadmap r0 = planners::buildPrm(w.space, special, opt);
  planners::Roadmap r1 = planners::buildPrm(w.space, special, opt);
  const int base0 = r0.vertexCount(), base1 = r1.vertexCount();
  planners::DrrtPlanner planner(r0, r1, w.pair);
  planners::DrrtOptions d;  // the default mode
  REQUIRE(d.mode == planners::DrrtMode::kPaper);
  d.time_limit_s = 0.0;
  d.max_iterations = 3000;
  d.stop_at_lower_bound = false;
  d.patience = 0;  // no certification sweep: only the paper's expansions
  const std::array<int, 2> start{r0.specialVertex(0), r1.specialVertex(2)};
  const std::array<int, 2> goal{r0.specialVertex(1), r1.specialVertex(3)};
  const planners::DrrtResult r = planner.plan(start, goal, d);
  INFO("informed " << r.informed_expansions << " random " << r.random_expansions << " rewires " << r.rewires
                   << " added " << r.added_vertices[0] << "/" << r.added_vertices[1]);
  REQUIRE(r.status == planners::DrrtStatus::kFound);
  CHECK(r.iterations == 3000);
  CHECK(r.informed_expansions > 0);
  CHECK(r.random_expansions > 0);
  CHECK(r.best_first_expansions == 0);
  CHECK(r.rewires > 0);
  CHECK(r.added_vertices[0] > 0);
  CHECK(r.added_vertices[1] > 0);
  CHECK(r.informed_expansions + r.random_expansions <= r.iterations);
  // The query grew its own copies: the planner's roadmaps keep their vertices.
  CHECK(r0.vertexCount() == base0);
  CHECK(r1.vertexCount() == base1);
  requireValidPath(r0, r1, r, 0.1);
  for (std::size_t k = 0; k < 2; ++k)
    CHECK(r.cost >= (r.states[k].front() - r.states[k].back()).norm() - 1e-12);
}

TEST_CASE("dRRT* paper mode: densification takes the cost below the fixed roadmaps' optimum",
          "[planners][drrt]") {
  // An empty unit square and two arms far apart: the continuous optimum is the longer
  // straight segment. A sparse roadmap is well above it; the grown roadmaps come closer.
  const planners::BoxArmSpace space(s2(0, 0), s2(1, 1), {});
  const planners::BoxPairSpace pair(space, space, 0.05);
  planners::PrmOptions opt;
  opt.vertices = 30;
  opt.seed = 3;
  const std::vector<State> special{s2(0.1, 0.1), s2(0.9, 0.2), s2(0.1, 0.9), s2(0.9, 0.8)};
  const double straight = (special[1] - special[0]).norm();
  double previous = std::numeric_limits<double>::infinity();
  double fixed_optimum = 0.0;
  for (long iters : {100L, 1000L, 4000L}) {
    planners::Roadmap r0 = planners::buildPrm(space, special, opt);
    planners::Roadmap r1 = planners::buildPrm(space, special, opt);
    planners::DrrtPlanner planner(r0, r1, pair);
    const std::array<int, 2> start{r0.specialVertex(0), r1.specialVertex(2)};
    const std::array<int, 2> goal{r0.specialVertex(1), r1.specialVertex(3)};
    fixed_optimum = std::max(planner.table(0, goal[0]).dist[static_cast<std::size_t>(start[0])],
                             planner.table(1, goal[1]).dist[static_cast<std::size_t>(start[1])]);
    planners::DrrtOptions d;
    d.time_limit_s = 0.0;
    d.max_iterations = iters;
    d.stop_at_lower_bound = false;
    d.patience = 0;
    const planners::DrrtResult r = planner.plan(start, goal, d);
    INFO("iterations " << iters << " cost " << r.cost << " fixed " << fixed_optimum << " straight "
                       << straight);
    REQUIRE(r.status == planners::DrrtStatus::kFound);
    CHECK(r.cost <= previous);
    CHECK(r.cost >= straight - 1e-12);
    CHECK(r.lower_bound <= fixed_optimum + 1e-12);
    requireValidPath(r0, r1, r, 0.05);
    previous = r.cost;
  }
  CHECK(fixed_optimum > straight * 1.01);
  CHECK(previous < fixed_optimum - 1e-9);
}

TEST_CASE("dRRT* paper mode: iteration budget, same result on every run", "[planners][drrt]") {
  RandomWorld w;
  const std::vector<State> special{s2(0.1, 0.3), s2(0.9, 0.7), s2(0.9, 0.3), s2(0.1, 0.7)};
  const auto run = [&](std::uint64_t seed) {
    planners::PrmOptions opt;
    opt.vertices = 150;
    planners::Roadmap r0 = planners::buildPrm(w.space, special, opt);
    planners::Roadmap r1 = planners::buildPrm(w.space, special, opt);
    planners::DrrtPlanner planner(r0, r1, w.pair);
    planners::DrrtOptions d;
    d.time_limit_s = 0.0;
    d.max_iterations = 1500;
    d.seed = seed;
    d.stop_at_lower_bound = false;
    const auto r = planner.plan({r0.specialVertex(0), r1.specialVertex(2)},
                                {r0.specialVertex(1), r1.specialVertex(3)}, d);
    std::vector<double> flat;
    for (const auto& arm : r.states)
      for (const State& q : arm) flat.insert(flat.end(), {q[0], q[1]});
    return std::make_tuple(r.path, flat, r.cost, r.iterations, r.informed_expansions, r.random_expansions,
                           r.added_vertices, r.improvements);
  };
  CHECK(run(5) == run(5));
  CHECK(std::get<1>(run(5)) != std::get<1>(run(6)));
}
