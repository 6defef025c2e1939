#include "drrt_search.h"

#include <algorithm>
#include <chrono>

namespace duet::planners::detail {
namespace {

// A cosine below every real one: the direction oracle's "no neighbour chosen yet".
constexpr double kNoCosine = -2.0;

std::pair<double, double> keyOf(const std::array<double, 2>& g) {
  return {std::max(g[0], g[1]), g[0] + g[1]};
}

// a is a Pareto improvement on b: componentwise no worse and a smaller total.
bool dominates(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return a[0] <= b[0] && a[1] <= b[1] && a[0] + a[1] < b[0] + b[1];
}

}  // namespace

DrrtSearch::DrrtSearch(DrrtPlanner& planner, const ArmPairSpace& space, const std::array<int, 2>& start,
                       const std::array<int, 2>& goal, const DrrtOptions& options,
                       const duet::Termination& outer)
    : planner_(planner),
      rm_{&planner.roadmap(0), &planner.roadmap(1)},
      space_(space),
      start_(start),
      goal_(goal),
      options_(options),
      outer_(outer),
      budget_(options.time_limit_s > 0.0 ? outer.within(options.time_limit_s) : outer),
      t_begin_(duet::Termination::Clock::now()),
      use_frontier_(options.mode == DrrtMode::kSweep),
      rng_(options.seed) {}

DrrtResult DrrtSearch::finish(DrrtStatus status) {
  r_.status = status;
  syncEdgeChecks();
  for (std::size_t k = 0; k < 2; ++k) {
    r_.states[k].clear();
    for (const Composite& q : r_.path) r_.states[k].push_back(stateOf(static_cast<int>(k), q[k]));
  }
  r_.time_s = std::chrono::duration<double>(duet::Termination::Clock::now() - t_begin_).count();
  return r_;
}

int DrrtSearch::find(const Composite& q) const {
  const auto w = index_.find(idOf(q));
  return w == index_.end() ? -1 : w->second;
}

int DrrtSearch::addNode(const Composite& q) {
  const int n = static_cast<int>(nodes_.size());
  nodes_.push_back({q, -1, {0.0, 0.0}, {0.0, 0.0}, {}, 0});
  index_.emplace(idOf(q), n);
  return n;
}

bool DrrtSearch::endpointsValid() const {
  for (std::size_t k = 0; k < 2; ++k)
    if (!rm_[k]->vertexValid(start_[k]) || !rm_[k]->vertexValid(goal_[k])) return false;
  return space_.pairStateValid(stateOf(0, start_[0]), stateOf(1, start_[1])) &&
         space_.pairStateValid(stateOf(0, goal_[0]), stateOf(1, goal_[1]));
}

void DrrtSearch::moves(int k, int v, std::vector<Move>& out) const {
  const Roadmap& rm = *rm_[static_cast<std::size_t>(k)];
  out.clear();
  out.push_back({v, -1, 0.0});
  if (options_.fixed[static_cast<std::size_t>(k)]) return;
  for (const Roadmap::Arc& a : rm.arcs(v))
    if (rm.edgeStatus(a.edge) != EdgeStatus::kInvalid) out.push_back({a.to, a.edge, a.length});
}

bool DrrtSearch::edgeValid(const Composite& from, const Composite& to, const std::array<int, 2>& edge) {
  for (std::size_t k = 0; k < 2; ++k)
    if (edge[k] >= 0 && !rm_[k]->checkEdge(edge[k])) return false;
  return space_.pairEdgeValid(stateOf(0, from[0]), stateOf(0, to[0]), stateOf(1, from[1]), stateOf(1, to[1]));
}

void DrrtSearch::reparent(int n, int p, const Vec& e) {
  Node& nn = node(n);
  if (nn.parent >= 0) {
    auto& siblings = node(nn.parent).children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), n));
  }
  nn.parent = p;
  nn.e = e;
  node(p).children.push_back(n);
  std::vector<int> stack{n};
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    Node& cn = node(c);
    const Node& pn = node(cn.parent);
    cn.g = {pn.g[0] + cn.e[0], pn.g[1] + cn.e[1]};
    ++cn.version;
    if (use_frontier_) frontier_.push({bound(cn.v, cn.g), c, cn.version});
    for (int ch : cn.children) stack.push_back(ch);
  }
}

// Every tensor neighbour q whose bound through c is below the best cost is added with
// parent c, or re-parented to c when that is a Pareto improvement (valid edges only).
void DrrtSearch::expand(int c) {
  ++r_.best_first_expansions;
  std::array<std::vector<Move>, 2> m;
  const Composite cv = node(c).v;
  moves(0, cv[0], m[0]);
  moves(1, cv[1], m[1]);
  for (const Move& m0 : m[0]) {
    for (const Move& m1 : m[1]) {
      if (m0.edge < 0 && m1.edge < 0) continue;
      const Composite q{m0.to, m1.to};
      const Vec& gc = node(c).g;
      const Vec g{gc[0] + m0.length, gc[1] + m1.length};
      if (!(bound(q, g) < best_ - kCostTolerance)) continue;
      int qn = find(q);
      if (qn >= 0 && !dominates(g, node(qn).g)) continue;
      if (outerStop()) return;
      if (!edgeValid(cv, q, {m0.edge, m1.edge})) continue;
      if (qn < 0) qn = addNode(q);
      reparent(qn, c, {m0.length, m1.length});
    }
  }
}

int DrrtSearch::nextFrontier() {
  while (!frontier_.empty()) {
    const Entry e = frontier_.top();
    if (!(e.f < best_ - kCostTolerance)) {
      frontier_ = {};  // everything left is >= best
      return -1;
    }
    if (e.version == node(e.node).version) return e.node;
    frontier_.pop();
  }
  return -1;
}

void DrrtSearch::checkTarget() {
  const auto t = index_.find(target_id_);
  if (t == index_.end()) return;
  const Node& tn = node(t->second);
  const double cost = std::max(tn.g[0], tn.g[1]);
  if (!(cost < best_ - kCostTolerance)) return;
  best_ = cost;
  r_.lengths = tn.g;
  r_.cost = cost;
  r_.path.clear();
  for (int n = t->second; n >= 0; n = node(n).parent) r_.path.push_back(node(n).v);
  std::reverse(r_.path.begin(), r_.path.end());
  if (r_.first_solution_iteration < 0) r_.first_solution_iteration = it_;
  r_.improvements.emplace_back(it_, cost);
  r_.improvement_times_s.push_back(
      std::chrono::duration<double>(duet::Termination::Clock::now() - t_begin_).count());
  last_gain_it_ = it_;
}

DrrtSearch::Composite DrrtSearch::informedStep(int near) {
  refreshTables();  // edges found invalid since the tables were built
  Composite q_new{};
  for (std::size_t k = 0; k < 2; ++k) {
    const int v = node(near).v[k];
    const int next = h_[k]->toward[static_cast<std::size_t>(v)];
    q_new[k] = options_.fixed[k] || v == goal_[k] || next < 0 ? v : next;
  }
  return q_new;
}

int DrrtSearch::randomStep(Composite& q_new) {
  std::array<State, 2> x;
  for (std::size_t k = 0; k < 2; ++k) x[k] = rm_[k]->space().sample(rng_);
  // The tree node nearest to the sample (composite Euclidean metric; linear scan).
  double best_d = kUnreachable;
  int near = -1;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double d0 = rm_[0]->space().distance(stateOf(0, nodes_[i].v[0]), x[0]);
    const double d1 = rm_[1]->space().distance(stateOf(1, nodes_[i].v[1]), x[1]);
    const double d = d0 * d0 + d1 * d1;
    if (d < best_d) {
      best_d = d;
      near = static_cast<int>(i);
    }
  }
  // Direction oracle: the neighbour closest in angle to the sample (or stay).
  for (std::size_t k = 0; k < 2; ++k) {
    const int arm = static_cast<int>(k);
    const int v = node(near).v[k];
    q_new[k] = v;
    const bool stay = rng_.uniform01() < options_.stay_probability;
    if (options_.fixed[k] || stay) continue;
    const State dir = x[k] - stateOf(arm, v);
    const double dn = dir.norm();
    if (dn == 0.0) continue;
    double best_cos = kNoCosine;
    for (const Roadmap::Arc& a : rm_[k]->arcs(v)) {
      if (rm_[k]->edgeStatus(a.edge) == EdgeStatus::kInvalid || a.length == 0.0) continue;
      const double c = (stateOf(arm, a.to) - stateOf(arm, v)).dot(dir) / (a.length * dn);
      if (c > best_cos) {
        best_cos = c;
        q_new[k] = a.to;
      }
    }
  }
  return near;
}

bool DrrtSearch::extend(const Composite& q_new, int near) {
  // Tensor neighbours of q_new already in the tree, as parent candidates.
  const int existing = find(q_new);
  moves(0, q_new[0], mv_[0]);
  moves(1, q_new[1], mv_[1]);
  cands_.clear();
  for (const Move& m0 : mv_[0]) {
    for (const Move& m1 : mv_[1]) {
      if (m0.edge < 0 && m1.edge < 0) continue;
      const int w = find({m0.to, m1.to});
      if (w < 0) continue;
      const Node& wn = node(w);
      Candidate c;
      c.node = w;
      c.e = {m0.length, m1.length};
      c.g = {wn.g[0] + m0.length, wn.g[1] + m1.length};
      c.key = keyOf(c.g);
      c.edge = {m0.edge, m1.edge};
      cands_.push_back(c);
    }
  }
  std::sort(cands_.begin(), cands_.end(), [](const Candidate& a, const Candidate& b) {
    return a.key < b.key || (a.key == b.key && a.node < b.node);
  });
  int chosen = -1;
  for (std::size_t i = 0; i < cands_.size(); ++i) {
    const Candidate& c = cands_[i];
    if (existing >= 0 ? !dominates(c.g, node(existing).g) : bound(q_new, c.g) >= best_ - kCostTolerance)
      continue;
    if (outerStop()) return false;
    if (edgeValid(node(c.node).v, q_new, c.edge)) {
      chosen = static_cast<int>(i);
      break;
    }
  }
  if (chosen < 0) return false;
  const int qn = existing >= 0 ? existing : addNode(q_new);
  reparent(qn, cands_[static_cast<std::size_t>(chosen)].node, cands_[static_cast<std::size_t>(chosen)].e);
  if (heuristic(q_new) < heuristic(node(near).v)) last_ = qn;

  // Rewire the tree neighbours through q_new where that is a Pareto improvement.
  for (std::size_t i = 0; i < cands_.size(); ++i) {
    const Candidate& c = cands_[i];
    if (static_cast<int>(i) == chosen) continue;
    const Vec& gq = node(qn).g;
    const Vec g{gq[0] + c.e[0], gq[1] + c.e[1]};
    if (!dominates(g, node(c.node).g)) continue;
    if (outerStop()) return true;
    if (!edgeValid(q_new, node(c.node).v, c.edge)) continue;
    reparent(c.node, qn, c.e);
    ++r_.rewires;
  }
  return true;
}

bool DrrtSearch::outerStop() {
  if (!r_.stopped && outer_.stop()) r_.stopped = true;
  return r_.stopped;
}

bool DrrtSearch::limitReached() {
  if (r_.stopped) return true;
  if (options_.max_iterations > 0 && it_ >= options_.max_iterations) return true;
  if (budget_.stop()) {
    r_.stopped = outer_.stop();  // the caller's condition, not this query's own budget
    return true;
  }
  return false;
}

void DrrtSearch::refreshTables() {
  for (std::size_t k = 0; k < 2; ++k) {
    const int arm = static_cast<int>(k);
    if (!local_[k]) {
      h_[k] = &planner_.table(arm, goal_[k]);
      continue;
    }
    if (local_h_dirty_[k] || local_h_invalid_[k] != local_[k]->invalidEdges()) {
      local_h_[k] = dijkstra(*local_[k], goal_[k]);
      local_h_invalid_[k] = local_[k]->invalidEdges();
      local_h_dirty_[k] = false;
    }
    h_[k] = &local_h_[k];
  }
}

void DrrtSearch::densify() {
  // Samples that cannot lie on a path cheaper than the best one are not added: for arm
  // k every such path has L_k < best and passes x, so d(s_k, x) + d(x, g_k) < best (the
  // informed set of Gammell et al. 2014, a prolate hyperspheroid for the Euclidean metric).
  constexpr int kDrawsPerVertex = 10;
  for (std::size_t k = 0; k < 2; ++k) {
    const int arm = static_cast<int>(k);
    if (options_.fixed[k]) continue;
    if (!local_[k]) {
      local_[k] = std::make_unique<Roadmap>(*rm_[k]);
      rm_[k] = local_[k].get();
      local_h_dirty_[k] = true;
    }
    Roadmap& rm = *local_[k];
    const ArmSpace& sp = rm.space();
    const State s = stateOf(arm, start_[k]);
    const State g = stateOf(arm, goal_[k]);
    int added = 0;
    for (int draw = 0; draw < options_.densify_batch * kDrawsPerVertex && added < options_.densify_batch;
         ++draw) {
      const State x = sp.sample(rng_);
      if (best_ < kUnreachable && !(sp.distance(s, x) + sp.distance(x, g) < best_ - kCostTolerance)) continue;
      if (!sp.stateValid(x)) continue;
      addPrmVertex(rm, x);
      ++added;
    }
    if (added > 0) local_h_dirty_[k] = true;
    r_.added_vertices[k] += added;
  }
  refreshTables();
  r_.lower_bound = lowerBound();
}

void DrrtSearch::startCertify() {
  // A fresh best-first tree from the start, pruned by the best cost so far. The random
  // tree is dropped: its nodes hold one (L0, L1) vector each, found by chance, and the
  // dominance rule would keep better non-dominating vectors out. The best path is stored
  // explicitly and stays; the roadmaps (grown or not) stay too.
  use_frontier_ = true;
  r_.certify_iteration = it_;
  refreshTables();
  nodes_.clear();
  index_.clear();
  last_ = -1;
  addNode(start_);
  frontier_ = {};
  frontier_.push({bound(start_, {0.0, 0.0}), 0, 0});
}

void DrrtSearch::syncEdgeChecks() {
  for (std::size_t k = 0; k < 2; ++k) {
    if (!local_[k]) continue;
    Roadmap& base = planner_.roadmap(static_cast<int>(k));
    for (std::size_t e = 0; e < base.edgeCount(); ++e)
      base.recordEdgeStatus(static_cast<int>(e), local_[k]->edgeStatus(static_cast<int>(e)));
  }
}

void DrrtSearch::treeStep() {
  Composite q_new{};
  int near = -1;
  if (last_ >= 0) {
    near = last_;
    q_new = informedStep(near);
    ++r_.informed_expansions;
  } else {
    near = randomStep(q_new);
    ++r_.random_expansions;
  }
  last_ = -1;
  if (q_new == node(near).v) return;
  if (hOf(0, q_new[0]) == kUnreachable || hOf(1, q_new[1]) == kUnreachable) return;
  if (extend(q_new, near)) checkTarget();
}

DrrtResult DrrtSearch::run() {
  if (!endpointsValid()) return finish(DrrtStatus::kInvalidEndpoint);
  h_ = {&planner_.table(0, goal_[0]), &planner_.table(1, goal_[1])};
  r_.lower_bound = lowerBound();
  if (r_.lower_bound == kUnreachable) return finish(DrrtStatus::kUnreachable);
  if (start_ == goal_) {
    r_.path = {start_};
    r_.tree_size = 1;
    r_.improvements.emplace_back(0, 0.0);
    r_.improvement_times_s.push_back(0.0);
    r_.first_solution_iteration = 0;
    return finish(DrrtStatus::kFound);
  }
  addNode(start_);
  target_id_ = idOf(goal_);
  if (use_frontier_) frontier_.push({bound(start_, {0.0, 0.0}), 0, 0});
  const DrrtResult out = options_.mode == DrrtMode::kSweep ? runSweep() : runPaper();
  return out;
}

bool DrrtSearch::atLowerBound() const {
  return options_.stop_at_lower_bound &&
         best_ <= r_.lower_bound + kCostTolerance * std::max(1.0, r_.lower_bound);
}

DrrtResult DrrtSearch::runPaper() {
  last_ = 0;  // the first iteration is an informed step from the start
  for (;; ++it_) {
    if (limitReached()) break;
    if (atLowerBound()) {
      r_.converged = true;  // optimal over the current roadmaps
      break;
    }
    if (use_frontier_) {
      // Certification sweep: best-first expansions until no node of bound < best is left.
      const int fnode = nextFrontier();
      if (fnode < 0) {
        r_.converged = true;
        break;
      }
      frontier_.pop();
      expand(fnode);
      checkTarget();
      continue;
    }
    if (options_.certify && options_.patience > 0 && it_ - last_gain_it_ >= options_.patience) {
      startCertify();
      continue;
    }
    if (options_.densify_every > 0 && it_ > 0 && it_ % options_.densify_every == 0) {
      densify();
      if (atLowerBound()) continue;
    }
    treeStep();
  }
  r_.iterations = it_;
  r_.tree_size = nodes_.size();
  return finish(r_.path.empty() ? DrrtStatus::kNotFound : DrrtStatus::kFound);
}

DrrtResult DrrtSearch::runSweep() {
  for (;; ++it_) {
    if (limitReached()) break;
    if (atLowerBound()) {
      r_.converged = true;  // optimal over the roadmaps
      break;
    }
    // Certificate: every tree node with bound < best has been expanded.
    const int fnode = nextFrontier();
    if (fnode < 0 && options_.certify) {
      r_.converged = true;
      break;
    }
    if (last_ < 0 && fnode >= 0 && rng_.uniform01() < options_.best_first_probability) {
      frontier_.pop();
      expand(fnode);
      checkTarget();
      continue;
    }
    treeStep();
  }
  r_.iterations = it_;
  r_.tree_size = nodes_.size();
  return finish(r_.path.empty() ? DrrtStatus::kNotFound : DrrtStatus::kFound);
}

}  // namespace duet::planners::detail
