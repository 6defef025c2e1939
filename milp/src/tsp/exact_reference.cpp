#include "duet/milp/tsp/exact_reference.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include "duet/milp/errors.h"

namespace duet::milp::tsp {

namespace {

void checkInput(const CostMatrix& cost, int start, int max_nodes, const char* who) {
  const int n = cost.size();
  if (n <= 0) throw ModelError(std::string(who) + ": empty cost matrix (n = 0)");
  if (n > max_nodes)
    throw ModelError(std::string(who) + ": n = " + std::to_string(n) + " exceeds Options::max_nodes = " +
                     std::to_string(max_nodes));
  if (start < 0 || start >= n)
    throw ModelError(std::string(who) + ": Options::start = " + std::to_string(start) + " is not a node of 0.." +
                     std::to_string(n - 1));
  cost.validate();
}

ReferenceResult trivial(int start) {
  ReferenceResult r;
  r.status = ReferenceStatus::kOptimal;
  r.tour = {start};
  r.length = 0.0;
  return r;
}

}  // namespace

ReferenceResult HeldKarp::solve(const CostMatrix& cost, const Options& options) {
  checkInput(cost, options.start, options.max_nodes, "HeldKarp");
  const int n = cost.size();
  const int s = options.start;
  if (n == 1) return trivial(s);
  // Non-start nodes get bit positions 0..m-1.
  const int m = n - 1;
  std::vector<int> node(static_cast<std::size_t>(m));
  for (int k = 0, v = 0; v < n; ++v)
    if (v != s) node[static_cast<std::size_t>(k++)] = v;
  const std::size_t full = (std::size_t{1} << m) - 1;
  const auto um = static_cast<std::size_t>(m);
  std::vector<double> d((full + 1) * um, kForbidden);
  auto at = [&](std::size_t mask, int j) -> double& { return d[mask * um + static_cast<std::size_t>(j)]; };
  for (int j = 0; j < m; ++j) at(std::size_t{1} << j, j) = cost(s, node[static_cast<std::size_t>(j)]);
  for (std::size_t mask = 1; mask <= full; ++mask) {
    if ((mask & (mask - 1)) == 0) continue;  // singletons are initialised
    for (int j = 0; j < m; ++j) {
      if (!(mask & (std::size_t{1} << j))) continue;
      const std::size_t prev = mask & ~(std::size_t{1} << j);
      double best = kForbidden;
      for (int k = 0; k < m; ++k) {
        if (!(prev & (std::size_t{1} << k))) continue;
        const double v = at(prev, k) + cost(node[static_cast<std::size_t>(k)], node[static_cast<std::size_t>(j)]);
        if (v < best) best = v;
      }
      at(mask, j) = best;
    }
  }
  double best = kForbidden;
  int last = -1;
  for (int j = 0; j < m; ++j) {
    const double v = at(full, j) + cost(node[static_cast<std::size_t>(j)], s);
    if (v < best) {
      best = v;
      last = j;
    }
  }
  ReferenceResult r;
  if (last < 0) return r;  // every completion uses a forbidden arc
  // Walk back: find the predecessor that attains each D(S, j) exactly.
  std::vector<int> rev;
  std::size_t mask = full;
  int j = last;
  while (true) {
    rev.push_back(node[static_cast<std::size_t>(j)]);
    const std::size_t prev = mask & ~(std::size_t{1} << j);
    if (prev == 0) break;
    int pk = -1;
    for (int k = 0; k < m; ++k) {
      if (!(prev & (std::size_t{1} << k))) continue;
      if (at(prev, k) + cost(node[static_cast<std::size_t>(k)], node[static_cast<std::size_t>(j)]) == at(mask, j)) {
        pk = k;
        break;
      }
    }
    mask = prev;
    j = pk;
  }
  r.status = ReferenceStatus::kOptimal;
  r.tour.push_back(s);
  r.tour.insert(r.tour.end(), rev.rbegin(), rev.rend());
  r.length = tourLength(cost, r.tour);
  return r;
}

ReferenceResult BruteForceTsp::solve(const CostMatrix& cost, const Options& options) {
  checkInput(cost, options.start, options.max_nodes, "BruteForceTsp");
  const int n = cost.size();
  const int s = options.start;
  if (n == 1) return trivial(s);
  Tour order;
  for (int v = 0; v < n; ++v)
    if (v != s) order.push_back(v);
  ReferenceResult r;
  do {
    double len = cost(s, order.front());
    for (std::size_t k = 0; k + 1 < order.size(); ++k) len += cost(order[k], order[k + 1]);
    len += cost(order.back(), s);
    if (len < r.length) {
      r.length = len;
      r.tour.assign(1, s);
      r.tour.insert(r.tour.end(), order.begin(), order.end());
      r.status = ReferenceStatus::kOptimal;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return r;
}

}  // namespace duet::milp::tsp
