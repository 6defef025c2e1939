// Compiled as C++17: LEMON 1.3's maps do not compile as C++20.
#include "duet/core/matching.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <lemon/list_graph.h>
#include <lemon/matching.h>

namespace duet::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const std::string& what) { throw MatchingError("MinWeightPerfectMatching: " + what); }

}  // namespace

PerfectMatchingResult MinWeightPerfectMatching::solve(int n, const std::vector<double>& cost,
                                                      const Options& options) {
  if (n < 0 || n % 2 != 0)
    fail("n = " + std::to_string(n) + " must be even and non-negative (add dummy nodes)");
  const std::size_t un = static_cast<std::size_t>(n);
  if (cost.size() != un * un)
    fail("cost has " + std::to_string(cost.size()) + " entries, expected n*n = " + std::to_string(un * un));
  if (!(options.symmetry_tolerance >= 0.0))
    fail("Options::symmetry_tolerance = " + std::to_string(options.symmetry_tolerance) + " must be >= 0");
  auto c = [&](int i, int j) { return cost[static_cast<std::size_t>(i) * un + static_cast<std::size_t>(j)]; };

  PerfectMatchingResult result;
  result.cost = kInf;
  if (n == 0) {
    result.status = MatchingStatus::kOptimal;
    result.cost = 0.0;
    return result;
  }
  double max_cost = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double a = c(i, j);
      const double b = c(j, i);
      if (std::isnan(a) || std::isnan(b) || a == -kInf || b == -kInf)
        fail("cost(" + std::to_string(i) + ", " + std::to_string(j) + ") is NaN or -inf");
      if (a != b && !(std::fabs(a - b) <= options.symmetry_tolerance))
        fail("cost(" + std::to_string(i) + ", " + std::to_string(j) + ") = " + std::to_string(a) +
             " but cost(" + std::to_string(j) + ", " + std::to_string(i) + ") = " + std::to_string(b) +
             " (asymmetric beyond Options::symmetry_tolerance)");
      const double w = std::fmin(a, b);
      if (w != kInf) max_cost = std::fmax(max_cost, std::fabs(w));
    }
  const double shift = 1.0 + max_cost;

  lemon::ListGraph g;
  std::vector<lemon::ListGraph::Node> nodes;
  nodes.reserve(un);
  for (int i = 0; i < n; ++i) nodes.push_back(g.addNode());
  lemon::ListGraph::NodeMap<int> index(g);
  for (int i = 0; i < n; ++i) index[nodes[static_cast<std::size_t>(i)]] = i;
  lemon::ListGraph::EdgeMap<double> weight(g);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double w = std::fmin(c(i, j), c(j, i));
      if (w == kInf) continue;
      weight[g.addEdge(nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(j)])] = shift - w;
    }
  lemon::MaxWeightedPerfectMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<double>> mwpm(g, weight);
  if (!mwpm.run()) return result;

  result.mate.assign(un, -1);
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const lemon::ListGraph::Node m = mwpm.mate(nodes[static_cast<std::size_t>(i)]);
    if (m == lemon::INVALID) {
      result.mate.clear();
      return result;
    }
    const int j = index[m];
    result.mate[static_cast<std::size_t>(i)] = j;
    if (i < j) total += std::fmin(c(i, j), c(j, i));
  }
  result.status = MatchingStatus::kOptimal;
  result.cost = total;
  return result;
}

void SparseMatching::solve(int n, const std::vector<MatchingEdge>& edges,
                           const std::vector<double>& exposure) {
  const bool perfect = exposure.empty();
  if (n < 0 || (perfect && n % 2 != 0))
    fail("n = " + std::to_string(n) + " must be even and non-negative (add dummy nodes)");
  const std::size_t un = static_cast<std::size_t>(n);
  if (!perfect && exposure.size() != un)
    fail("exposure has " + std::to_string(exposure.size()) + " entries, expected n = " + std::to_string(n));
  for (const double s : exposure)
    if (!std::isfinite(s)) fail("an exposure cost is NaN or infinite");
  status_ = MatchingStatus::kInfeasible;
  mate_.clear();
  cost_ = kInf;
  exposure_ = exposure;
  y_.assign(un, 0.0);
  inner_.assign(un, -1);
  blossoms_.clear();
  double max_cost = 0.0;
  for (const MatchingEdge& e : edges) {
    if (e.u < 0 || e.u >= n || e.v < 0 || e.v >= n || e.u == e.v)
      fail("edge {" + std::to_string(e.u) + ", " + std::to_string(e.v) + "} is a loop or leaves 0.." +
           std::to_string(n - 1));
    if (!std::isfinite(e.cost))
      fail("edge {" + std::to_string(e.u) + ", " + std::to_string(e.v) + "} has a NaN or infinite cost");
    max_cost = std::fmax(max_cost, std::fabs(e.cost));
  }
  shift_ = 1.0 + max_cost;
  for (const double s : exposure) shift_ = std::fmax(shift_, 1.0 + std::fabs(s));
  if (n == 0) {
    status_ = MatchingStatus::kOptimal;
    cost_ = 0.0;
    return;
  }
  lemon::ListGraph g;
  g.reserveNode(n);
  g.reserveEdge(static_cast<int>(edges.size()));
  std::vector<lemon::ListGraph::Node> nodes;
  nodes.reserve(un);
  for (int i = 0; i < n; ++i) nodes.push_back(g.addNode());
  lemon::ListGraph::NodeMap<int> index(g);
  for (int i = 0; i < n; ++i) index[nodes[static_cast<std::size_t>(i)]] = i;
  lemon::ListGraph::EdgeMap<double> weight(g);
  lemon::ListGraph::EdgeMap<double> cost(g);
  for (const MatchingEdge& e : edges) {
    const auto edge = g.addEdge(nodes[static_cast<std::size_t>(e.u)], nodes[static_cast<std::size_t>(e.v)]);
    weight[edge] = base(e.u, e.v) - e.cost;
    cost[edge] = e.cost;
  }
  if (perfect) {
    lemon::MaxWeightedPerfectMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<double>> mwpm(g, weight);
    if (!mwpm.run()) return;
    extract(mwpm, g, nodes, index, cost, true);
  } else {
    lemon::MaxWeightedMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<double>> mwm(g, weight);
    mwm.run();
    extract(mwm, g, nodes, index, cost, false);
  }
}

template <class Algorithm, class Graph, class NodeIndex, class EdgeCost>
void SparseMatching::extract(const Algorithm& mwpm, const Graph& /*graph*/,
                             const std::vector<typename Graph::Node>& nodes, const NodeIndex& index,
                             const EdgeCost& cost, bool perfect) {
  const int n = static_cast<int>(nodes.size());
  const std::size_t un = nodes.size();
  using Mwpm = Algorithm;
  mate_.assign(un, -1);
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const lemon::ListGraph::Node node = nodes[static_cast<std::size_t>(i)];
    const lemon::ListGraph::Node m = mwpm.mate(node);
    y_[static_cast<std::size_t>(i)] = mwpm.nodeValue(node);
    if (m == lemon::INVALID) {
      if (perfect) {
        mate_.clear();
        return;
      }
      total += exposure_[static_cast<std::size_t>(i)];
      continue;
    }
    mate_[static_cast<std::size_t>(i)] = index[m];
    if (i < index[m]) total += cost[mwpm.matching(node)];
  }
  // LEMON lists every node once; a blossom is a consecutive range of that list, pushed
  // after the blossoms nested in it. Walking the blossoms from the last (outermost)
  // one, each range either is new (its nodes get the next positions in list order) or
  // lies inside one already seen (its first node's position starts it).
  int next = 0;
  std::vector<int> seen_at(un, -1);
  for (int k = mwpm.blossomNum() - 1; k >= 0; --k) {
    Blossom b;
    b.z = mwpm.blossomValue(k);
    const int size = mwpm.blossomSize(k);
    typename Mwpm::BlossomIt it(mwpm, k);
    const int first = index[static_cast<lemon::ListGraph::Node>(it)];
    if (seen_at[static_cast<std::size_t>(first)] < 0) {
      b.begin = next;
      for (; it != lemon::INVALID; ++it)
        seen_at[static_cast<std::size_t>(index[static_cast<lemon::ListGraph::Node>(it)])] = next++;
    } else {
      b.begin = seen_at[static_cast<std::size_t>(first)];
    }
    b.end = b.begin + size;
    blossoms_.push_back(b);
  }
  // The laminar family as a forest: parents by a sweep over the ranges sorted by begin
  // (outer before inner), each blossom's z summed from its root, and every node's
  // innermost blossom.
  std::sort(blossoms_.begin(), blossoms_.end(), [](const Blossom& a, const Blossom& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end > b.end;
  });
  std::vector<int> stack;
  std::vector<int> inner_at(static_cast<std::size_t>(next), -1);
  for (int k = 0; k < static_cast<int>(blossoms_.size()); ++k) {
    Blossom& b = blossoms_[static_cast<std::size_t>(k)];
    while (!stack.empty() && blossoms_[static_cast<std::size_t>(stack.back())].end <= b.begin)
      stack.pop_back();
    b.parent = stack.empty() ? -1 : stack.back();
    const Blossom* p = b.parent < 0 ? nullptr : &blossoms_[static_cast<std::size_t>(b.parent)];
    b.depth = p == nullptr ? 0 : p->depth + 1;
    b.cumulative = b.z + (p == nullptr ? 0.0 : p->cumulative);
    for (int q = b.begin; q < b.end; ++q) inner_at[static_cast<std::size_t>(q)] = k;
    stack.push_back(k);
  }
  inner_.assign(un, -1);
  for (std::size_t i = 0; i < un; ++i)
    if (seen_at[i] >= 0) inner_[i] = inner_at[static_cast<std::size_t>(seen_at[i])];
  status_ = MatchingStatus::kOptimal;
  cost_ = total;
}

double SparseMatching::reducedCost(int u, int v, double c) const {
  const double rc = nodeReducedCost(u, v, c);
  if (rc >= 0.0 || blossoms_.empty()) return rc;
  int a = inner_[static_cast<std::size_t>(u)], b = inner_[static_cast<std::size_t>(v)];
  if (a < 0 || b < 0) return rc;
  const auto at = [&](int k) -> const Blossom& { return blossoms_[static_cast<std::size_t>(k)]; };
  while (a != b && a >= 0 && b >= 0) {  // the innermost blossom holding both (their LCA)
    if (at(a).depth >= at(b).depth)
      a = at(a).parent;
    else
      b = at(b).parent;
  }
  return a == b && a >= 0 ? rc + at(a).cumulative : rc;
}

}  // namespace duet::core
