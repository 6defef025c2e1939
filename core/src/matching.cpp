// Compiled as C++17: LEMON 1.3's maps do not compile as C++20.
#include "duet/core/matching.h"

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

PerfectMatchingResult MinWeightPerfectMatching::solve(int n, const std::vector<double>& cost, const Options& options) {
  if (n < 0 || n % 2 != 0) fail("n = " + std::to_string(n) + " must be even and non-negative (add dummy nodes)");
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
        fail("cost(" + std::to_string(i) + ", " + std::to_string(j) + ") = " + std::to_string(a) + " but cost(" +
             std::to_string(j) + ", " + std::to_string(i) + ") = " + std::to_string(b) +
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

}  // namespace duet::core
