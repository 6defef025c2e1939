#include "duet/planners/drrt.h"

#include <algorithm>
#include <chrono>
#include <queue>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace duet::planners {
namespace {

using Vec = std::array<double, 2>;

struct Node {
  std::array<int, 2> v{-1, -1};
  int parent = -1;
  Vec e{0.0, 0.0};  // arm lengths of the edge from the parent
  Vec g{0.0, 0.0};  // arm lengths from the start
  std::vector<int> children;
  int version = 0;  // bumped whenever g changes (stale heap entries are skipped)
};

std::pair<double, double> keyOf(const Vec& g) { return {std::max(g[0], g[1]), g[0] + g[1]}; }

// a is a Pareto improvement on b: componentwise no worse and a smaller total.
bool dominates(const Vec& a, const Vec& b) { return a[0] <= b[0] && a[1] <= b[1] && a[0] + a[1] < b[0] + b[1]; }

// One arm's move out of a vertex: to vertex `to` over roadmap edge `edge` (-1: stay).
struct Move {
  int to = -1;
  int edge = -1;
  double length = 0.0;
};

struct Candidate {
  std::pair<double, double> key;
  int node = -1;
  Vec g{0.0, 0.0};
  Vec e{0.0, 0.0};
  std::array<int, 2> edge{-1, -1};
};

}  // namespace

const char* toString(DrrtStatus status) {
  switch (status) {
    case DrrtStatus::kFound: return "found";
    case DrrtStatus::kNotFound: return "not_found";
    case DrrtStatus::kInvalidEndpoint: return "invalid_endpoint";
    case DrrtStatus::kUnreachable: return "unreachable";
  }
  return "unknown";
}

DrrtPlanner::DrrtPlanner(Roadmap& arm0, Roadmap& arm1, const ArmPairSpace& space)
    : roadmaps_{&arm0, &arm1}, space_(space) {}

const ShortestPathTable& DrrtPlanner::table(int arm, int v) {
  const auto k = static_cast<std::size_t>(arm);
  Roadmap& rm = *roadmaps_[k];
  auto it = tables_[k].find(v);
  if (it == tables_[k].end() || table_checks_[k][v] != rm.invalidEdges()) {
    ShortestPathTable t = dijkstra(rm, v);
    table_checks_[k][v] = rm.invalidEdges();
    it = tables_[k].insert_or_assign(v, std::move(t)).first;
  }
  return it->second;
}

DrrtResult DrrtPlanner::plan(const std::array<int, 2>& start, const std::array<int, 2>& goal,
                             const DrrtOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t_begin = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t_begin).count(); };
  if (!(options.time_limit_s > 0.0) && options.max_iterations <= 0)
    throw std::invalid_argument("dRRT*: needs a time limit > 0 or max_iterations > 0");
  if (!(options.stay_probability >= 0.0 && options.stay_probability <= 1.0))
    throw std::invalid_argument("dRRT*: stay_probability must be in [0, 1]");
  std::array<Roadmap*, 2>& rm = roadmaps_;
  for (int k = 0; k < 2; ++k) {
    const int n = rm[static_cast<std::size_t>(k)]->vertexCount();
    for (int v : {start[static_cast<std::size_t>(k)], goal[static_cast<std::size_t>(k)]})
      if (v < 0 || v >= n)
        throw std::invalid_argument("dRRT*: arm " + std::to_string(k) + ": vertex " + std::to_string(v) +
                                    " out of range (roadmap has " + std::to_string(n) + ")");
    if (options.fixed[static_cast<std::size_t>(k)] && start[static_cast<std::size_t>(k)] != goal[static_cast<std::size_t>(k)])
      throw std::invalid_argument("dRRT*: arm " + std::to_string(k) + " is fixed but its start is not its goal");
  }

  DrrtResult r;
  const auto stateOf = [&](int k, int v) -> const State& { return rm[static_cast<std::size_t>(k)]->state(v); };
  const auto finish = [&](DrrtStatus s) {
    r.status = s;
    r.time_s = elapsed();
    return r;
  };
  for (int k = 0; k < 2; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (!rm[kk]->vertexValid(start[kk]) || !rm[kk]->vertexValid(goal[kk])) return finish(DrrtStatus::kInvalidEndpoint);
  }
  if (!space_.pairStateValid(stateOf(0, start[0]), stateOf(1, start[1])) ||
      !space_.pairStateValid(stateOf(0, goal[0]), stateOf(1, goal[1])))
    return finish(DrrtStatus::kInvalidEndpoint);

  std::array<const ShortestPathTable*, 2> h{&table(0, goal[0]), &table(1, goal[1])};
  r.lower_bound = std::max(h[0]->dist[static_cast<std::size_t>(start[0])], h[1]->dist[static_cast<std::size_t>(start[1])]);
  if (r.lower_bound == kUnreachable) return finish(DrrtStatus::kUnreachable);
  if (start == goal) {
    r.path = {start};
    r.tree_size = 1;
    r.improvements.emplace_back(0, 0.0);
    r.first_solution_iteration = 0;
    return finish(DrrtStatus::kFound);
  }

  const auto n1 = static_cast<std::int64_t>(rm[1]->vertexCount());
  const auto idOf = [&](const std::array<int, 2>& q) { return static_cast<std::int64_t>(q[0]) * n1 + q[1]; };
  std::vector<Node> nodes;
  std::unordered_map<std::int64_t, int> index;
  nodes.push_back({start, -1, {0.0, 0.0}, {0.0, 0.0}, {}, 0});
  index.emplace(idOf(start), 0);

  const auto hOf = [&](int k, int v) { return h[static_cast<std::size_t>(k)]->dist[static_cast<std::size_t>(v)]; };
  const auto heuristic = [&](const std::array<int, 2>& q) { return std::max(hOf(0, q[0]), hOf(1, q[1])); };
  const auto bound = [&](const std::array<int, 2>& q, const Vec& g) {
    return std::max(g[0] + hOf(0, q[0]), g[1] + hOf(1, q[1]));
  };
  // Moves of arm k out of v: staying first, then the roadmap edges not known invalid.
  const auto moves = [&](int k, int v, std::vector<Move>& out) {
    out.clear();
    out.push_back({v, -1, 0.0});
    if (options.fixed[static_cast<std::size_t>(k)]) return;
    for (const Roadmap::Arc& a : rm[static_cast<std::size_t>(k)]->arcs(v))
      if (rm[static_cast<std::size_t>(k)]->edgeStatus(a.edge) != EdgeStatus::kInvalid) out.push_back({a.to, a.edge, a.length});
  };
  // The composite edge from..to (arm edges `edge`, -1 for a staying arm) is valid.
  const auto edgeValid = [&](const std::array<int, 2>& from, const std::array<int, 2>& to, const std::array<int, 2>& edge) {
    for (std::size_t k = 0; k < 2; ++k)
      if (edge[k] >= 0 && !rm[k]->checkEdge(edge[k])) return false;
    return space_.pairEdgeValid(stateOf(0, from[0]), stateOf(0, to[0]), stateOf(1, from[1]), stateOf(1, to[1]));
  };
  // Best-first frontier: (bound f, node, version), lowest f first.
  struct Entry {
    double f;
    int node;
    int version;
    bool operator>(const Entry& o) const { return f > o.f || (f == o.f && node > o.node); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  // Re-parent node n under p (edge lengths e) and push the new lengths down its subtree.
  const auto reparent = [&](int n, int p, const Vec& e) {
    Node& node = nodes[static_cast<std::size_t>(n)];
    if (node.parent >= 0) {
      auto& siblings = nodes[static_cast<std::size_t>(node.parent)].children;
      siblings.erase(std::find(siblings.begin(), siblings.end(), n));
    }
    node.parent = p;
    node.e = e;
    nodes[static_cast<std::size_t>(p)].children.push_back(n);
    std::vector<int> stack{n};
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      Node& cn = nodes[static_cast<std::size_t>(c)];
      const Node& pn = nodes[static_cast<std::size_t>(cn.parent)];
      cn.g = {pn.g[0] + cn.e[0], pn.g[1] + cn.e[1]};
      ++cn.version;
      frontier.push({bound(cn.v, cn.g), c, cn.version});
      for (int ch : cn.children) stack.push_back(ch);
    }
  };

  core::Xoshiro256 rng(options.seed);
  double best = kUnreachable;
  const double eps = 1e-12;
  int last = -1;  // node to continue the informed expansion from
  std::array<std::vector<Move>, 2> mv;
  std::vector<Candidate> cands;
  const auto target_id = idOf(goal);
  // Best-first expansion of tree node c: every tensor neighbour q whose bound through c
  // is below the best cost is added with parent c, or re-parented to c when that is a
  // Pareto improvement (valid edges only).
  const auto expand = [&](int c) {
    std::array<std::vector<Move>, 2> m;
    const std::array<int, 2> cv = nodes[static_cast<std::size_t>(c)].v;
    moves(0, cv[0], m[0]);
    moves(1, cv[1], m[1]);
    for (const Move& m0 : m[0]) {
      for (const Move& m1 : m[1]) {
        if (m0.edge < 0 && m1.edge < 0) continue;
        const std::array<int, 2> q{m0.to, m1.to};
        const Vec& gc = nodes[static_cast<std::size_t>(c)].g;
        const Vec g{gc[0] + m0.length, gc[1] + m1.length};
        if (!(bound(q, g) < best - eps)) continue;
        const auto w = index.find(idOf(q));
        if (w != index.end() && !dominates(g, nodes[static_cast<std::size_t>(w->second)].g)) continue;
        if (!edgeValid(cv, q, {m0.edge, m1.edge})) continue;
        int qn = w == index.end() ? -1 : w->second;
        if (qn < 0) {
          qn = static_cast<int>(nodes.size());
          nodes.push_back({q, -1, {0.0, 0.0}, {0.0, 0.0}, {}, 0});
          index.emplace(idOf(q), qn);
        }
        reparent(qn, c, {m0.length, m1.length});
      }
    }
  };
  // The unexpanded node of lowest bound below best, or -1 (stale entries dropped).
  const auto nextFrontier = [&] {
    while (!frontier.empty()) {
      const Entry e = frontier.top();
      if (!(e.f < best - eps)) {
        frontier = {};  // everything left is >= best
        return -1;
      }
      if (e.version == nodes[static_cast<std::size_t>(e.node)].version) return e.node;
      frontier.pop();
    }
    return -1;
  };
  frontier.push({bound(start, {0.0, 0.0}), 0, 0});
  long it = 0;
  // Keeps the best solution: the target node's current vector when it is cheaper.
  const auto checkTarget = [&] {
    const auto t = index.find(target_id);
    if (t != index.end()) {
      const Node& tn = nodes[static_cast<std::size_t>(t->second)];
      const double cost = std::max(tn.g[0], tn.g[1]);
      if (cost < best - eps) {
        best = cost;
        r.lengths = tn.g;
        r.cost = cost;
        r.path.clear();
        for (int n = t->second; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent)
          r.path.push_back(nodes[static_cast<std::size_t>(n)].v);
        std::reverse(r.path.begin(), r.path.end());
        if (r.first_solution_iteration < 0) r.first_solution_iteration = it;
        r.improvements.emplace_back(it, cost);
      }
    }
  };
  for (;; ++it) {
    if (options.max_iterations > 0 && it >= options.max_iterations) break;
    if (options.time_limit_s > 0.0 && elapsed() >= options.time_limit_s) break;
    if (options.stop_at_lower_bound && best <= r.lower_bound + eps * std::max(1.0, r.lower_bound)) {
      r.converged = true;  // optimal over the roadmaps
      break;
    }
    // Certificate: every tree node with bound < best has been expanded.
    const int fnode = nextFrontier();
    if (fnode < 0 && options.certify) {
      r.converged = true;
      break;
    }
    std::array<int, 2> q_new{};
    int near = -1;
    if (last < 0 && fnode >= 0 && rng.uniform01() < options.best_first_probability) {
      frontier.pop();
      expand(fnode);
      checkTarget();
      continue;
    }
    if (last >= 0) {
      near = last;
      // Refresh the tables if edges were found invalid since they were built.
      h = {&table(0, goal[0]), &table(1, goal[1])};
      for (std::size_t k = 0; k < 2; ++k) {
        const int v = nodes[static_cast<std::size_t>(near)].v[k];
        const int next = h[k]->toward[static_cast<std::size_t>(v)];
        q_new[k] = options.fixed[k] || v == goal[k] || next < 0 ? v : next;
      }
    } else {
      std::array<State, 2> x;
      for (std::size_t k = 0; k < 2; ++k) x[k] = rm[k]->space().sample(rng);
      double best_d = kUnreachable;
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        const double d0 = rm[0]->space().distance(stateOf(0, nodes[i].v[0]), x[0]);
        const double d1 = rm[1]->space().distance(stateOf(1, nodes[i].v[1]), x[1]);
        const double d = d0 * d0 + d1 * d1;
        if (d < best_d) {
          best_d = d;
          near = static_cast<int>(i);
        }
      }
      // Direction oracle: the neighbour closest in angle to the sample (or stay).
      for (std::size_t k = 0; k < 2; ++k) {
        const int v = nodes[static_cast<std::size_t>(near)].v[k];
        q_new[k] = v;
        const bool stay = rng.uniform01() < options.stay_probability;
        if (options.fixed[k] || stay) continue;
        const State dir = x[k] - stateOf(static_cast<int>(k), v);
        const double dn = dir.norm();
        if (dn == 0.0) continue;
        double best_cos = -2.0;
        for (const Roadmap::Arc& a : rm[k]->arcs(v)) {
          if (rm[k]->edgeStatus(a.edge) == EdgeStatus::kInvalid || a.length == 0.0) continue;
          const double c = (stateOf(static_cast<int>(k), a.to) - stateOf(static_cast<int>(k), v)).dot(dir) / (a.length * dn);
          if (c > best_cos) {
            best_cos = c;
            q_new[k] = a.to;
          }
        }
      }
    }
    last = -1;
    if (q_new == nodes[static_cast<std::size_t>(near)].v) continue;
    if (hOf(0, q_new[0]) == kUnreachable || hOf(1, q_new[1]) == kUnreachable) continue;

    // Tensor neighbours of q_new already in the tree, as parent candidates.
    const auto found = index.find(idOf(q_new));
    const int existing = found == index.end() ? -1 : found->second;
    moves(0, q_new[0], mv[0]);
    moves(1, q_new[1], mv[1]);
    cands.clear();
    for (const Move& m0 : mv[0]) {
      for (const Move& m1 : mv[1]) {
        if (m0.edge < 0 && m1.edge < 0) continue;
        const auto w = index.find(idOf({m0.to, m1.to}));
        if (w == index.end()) continue;
        const Node& wn = nodes[static_cast<std::size_t>(w->second)];
        Candidate c;
        c.node = w->second;
        c.e = {m0.length, m1.length};
        c.g = {wn.g[0] + m0.length, wn.g[1] + m1.length};
        c.key = keyOf(c.g);
        c.edge = {m0.edge, m1.edge};
        cands.push_back(c);
      }
    }
    std::sort(cands.begin(), cands.end(),
              [](const Candidate& a, const Candidate& b) { return a.key < b.key || (a.key == b.key && a.node < b.node); });
    int chosen = -1;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const Candidate& c = cands[i];
      if (existing >= 0 ? !dominates(c.g, nodes[static_cast<std::size_t>(existing)].g) : bound(q_new, c.g) >= best - eps)
        continue;
      if (edgeValid(nodes[static_cast<std::size_t>(c.node)].v, q_new, c.edge)) {
        chosen = static_cast<int>(i);
        break;
      }
    }
    if (chosen < 0) continue;
    int qn = existing;
    if (qn < 0) {
      qn = static_cast<int>(nodes.size());
      nodes.push_back({q_new, -1, {0.0, 0.0}, {0.0, 0.0}, {}, 0});
      index.emplace(idOf(q_new), qn);
    }
    reparent(qn, cands[static_cast<std::size_t>(chosen)].node, cands[static_cast<std::size_t>(chosen)].e);
    if (heuristic(q_new) < heuristic(nodes[static_cast<std::size_t>(near)].v)) last = qn;

    // Rewire the tree neighbours through q_new where that is a Pareto improvement.
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const Candidate& c = cands[i];
      if (static_cast<int>(i) == chosen) continue;
      const Vec& gq = nodes[static_cast<std::size_t>(qn)].g;
      const Vec g{gq[0] + c.e[0], gq[1] + c.e[1]};
      if (!dominates(g, nodes[static_cast<std::size_t>(c.node)].g)) continue;
      if (!edgeValid(q_new, nodes[static_cast<std::size_t>(c.node)].v, c.edge)) continue;
      reparent(c.node, qn, c.e);
    }

    checkTarget();
  }
  r.iterations = it;
  r.tree_size = nodes.size();
  return finish(r.path.empty() ? DrrtStatus::kNotFound : DrrtStatus::kFound);
}

std::array<std::vector<core::Waypoint>, 2> timedPaths(const Roadmap& arm0, const Roadmap& arm1,
                                                      const std::vector<std::array<int, 2>>& path, double speed) {
  if (!(speed > 0.0)) throw std::invalid_argument("timedPaths: speed must be > 0");
  const std::array<const Roadmap*, 2> rm{&arm0, &arm1};
  std::array<std::vector<core::Waypoint>, 2> out;
  const auto toVector = [](const State& s) { return std::vector<double>(s.data(), s.data() + s.size()); };
  double t = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      double longest = 0.0;
      for (std::size_t k = 0; k < 2; ++k)
        longest = std::max(longest, rm[k]->space().distance(rm[k]->state(path[i - 1][k]), rm[k]->state(path[i][k])));
      t += longest / speed;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      auto& w = out[k];
      // Drop the previous waypoint when the arm rested through it (same position on both sides).
      if (w.size() >= 2 && path[i][k] == path[i - 1][k] && i >= 2 && path[i - 1][k] == path[i - 2][k]) w.pop_back();
      w.push_back({t, toVector(rm[k]->state(path[i][k]))});
    }
  }
  return out;
}

}  // namespace duet::planners
