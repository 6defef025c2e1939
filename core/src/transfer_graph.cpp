#include "duet/core/transfer_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "duet/core/matching.h"

namespace duet::core {

std::vector<Transfer> possibleTransfers(const Problem& problem, PlanSpace space) {
  const int n = problem.numObjects();
  std::vector<Transfer> out;
  for (int i = 0; i < n; ++i) {
    if (!problem.reaches(0, i)) continue;
    for (int j = 0; j < n; ++j) {
      if (j != i && problem.reaches(1, j)) out.push_back(Transfer{{i, j}});
    }
  }
  if (space == PlanSpace::kGeneral || n % 2 == 1) {
    for (int i = 0; i < n; ++i) {
      if (problem.reaches(0, i)) out.push_back(Transfer{{i, kIdle}});
      if (problem.reaches(1, i)) out.push_back(Transfer{{kIdle, i}});
    }
  }
  return out;
}

std::optional<std::string> spaceInfeasibility(const Problem& problem, PlanSpace space) {
  const int n = problem.numObjects();
  int only0 = 0, only1 = 0;
  for (int i = 0; i < n; ++i) {
    const bool r0 = problem.reaches(0, i), r1 = problem.reaches(1, i);
    if (!r0 && !r1) return "object '" + problem.objects[static_cast<std::size_t>(i)].name + "' is reached by no arm";
    if (r0 && !r1) ++only0;
    if (r1 && !r0) ++only1;
  }
  if (space == PlanSpace::kGeneral) return std::nullopt;
  for (int k0 : {n / 2, (n + 1) / 2}) {
    if (only0 <= k0 && k0 <= n - only1) return std::nullopt;
  }
  return "the paired space has no plan: " + std::to_string(only0) + " objects only arm '" + problem.arms[0].name +
         "' reaches and " + std::to_string(only1) + " only arm '" + problem.arms[1].name + "' reaches cannot be split " +
         std::to_string(n / 2) + " / " + std::to_string(n - n / 2) + " between the arms";
}

namespace {

bool excludedPair(const std::vector<PairBlock>& excluded, int u, int v) {
  for (const PairBlock& b : excluded) {
    if ((b.u == u && b.v == v) || (b.u == v && b.v == u)) return true;
  }
  return false;
}

// The cheaper orientation of the pair {i, j} (j may be kIdle) and its cost.
std::pair<Transfer, double> cheaper(MotionCosts& costs, int i, int j) {
  const Transfer a{{i, j}}, b{{j, i}};
  const double ca = costs.transfer(a), cb = costs.transfer(b);
  return cb < ca ? std::pair{b, cb} : std::pair{a, ca};
}

}  // namespace

TransferMatching matchTransfers(MotionCosts& costs, PlanSpace space, const std::vector<PairBlock>& excluded) {
  const Problem& problem = costs.problem();
  const int n = problem.numObjects();
  TransferMatching result;
  if (n == 0) {
    result.found = true;
    return result;
  }
  const bool general = space == PlanSpace::kGeneral;
  const int dummies = general ? n : n % 2;
  const int v = n + dummies;
  const auto idx = [v](int a, int b) { return static_cast<std::size_t>(a) * static_cast<std::size_t>(v) + static_cast<std::size_t>(b); };
  std::vector<double> c(static_cast<std::size_t>(v) * static_cast<std::size_t>(v), kNoMotion);
  std::vector<Transfer> orient(c.size());
  const auto setEdge = [&](int a, int b, const Transfer& t, double w) {
    c[idx(a, b)] = c[idx(b, a)] = w;
    orient[idx(a, b)] = orient[idx(b, a)] = t;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (excludedPair(excluded, i, j)) continue;
      auto [t, w] = cheaper(costs, i, j);
      if (std::isfinite(w)) setEdge(i, j, t, w);
    }
  }
  if (dummies > 0) {
    for (int i = 0; i < n; ++i) {
      if (excludedPair(excluded, i, kIdle)) continue;
      auto [t, w] = cheaper(costs, i, kIdle);
      if (!std::isfinite(w)) continue;
      setEdge(i, general ? n + i : n, t, w);
    }
  }
  if (general) {
    for (int a = n; a < v; ++a) {
      for (int b = a + 1; b < v; ++b) setEdge(a, b, kHome, 0.0);
    }
  }
  const PerfectMatchingResult m = MinWeightPerfectMatching::solve(v, c);
  if (m.status != MatchingStatus::kOptimal) return result;
  result.found = true;
  for (int a = 0; a < n; ++a) {
    const int b = m.mate[static_cast<std::size_t>(a)];
    if (b < a && b < n) continue;  // the pair was taken from its smaller end
    const Transfer& t = orient[idx(a, b)];
    result.transfers.push_back(t);
    result.cost += c[idx(a, b)];
  }
  return result;
}

}  // namespace duet::core
