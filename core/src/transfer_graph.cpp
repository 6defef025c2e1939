#include "duet/core/transfer_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_set>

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
    if (!r0 && !r1)
      return "object '" + problem.objects[static_cast<std::size_t>(i)].name + "' is reached by no arm";
    if (r0 && !r1) ++only0;
    if (r1 && !r0) ++only1;
  }
  if (space == PlanSpace::kGeneral) return std::nullopt;
  for (int k0 : {n / 2, (n + 1) / 2}) {
    if (only0 <= k0 && k0 <= n - only1) return std::nullopt;
  }
  return "the paired space has no plan: " + std::to_string(only0) + " objects only arm '" +
         problem.arms[0].name + "' reaches and " + std::to_string(only1) + " only arm '" +
         problem.arms[1].name + "' reaches cannot be split " + std::to_string(n / 2) + " / " +
         std::to_string(n - n / 2) + " between the arms";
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

namespace {

TransferMatching denseMatch(MotionCosts& costs, PlanSpace space, const std::vector<PairBlock>& excluded) {
  const Problem& problem = costs.problem();
  const int n = problem.numObjects();
  TransferMatching result;
  const bool general = space == PlanSpace::kGeneral;
  const int dummies = general ? n : n % 2;
  const int v = n + dummies;
  const auto idx = [v](int a, int b) {
    return static_cast<std::size_t>(a) * static_cast<std::size_t>(v) + static_cast<std::size_t>(b);
  };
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

// The pairs kept out of the matching, for O(1) look-ups (kIdle as -1).
class ExcludedSet {
 public:
  explicit ExcludedSet(const std::vector<PairBlock>& excluded) {
    for (const PairBlock& b : excluded) keys_.insert(key(b.u, b.v));
  }
  bool contains(int u, int v) const { return !keys_.empty() && keys_.count(key(u, v)) > 0; }

 private:
  static std::uint64_t key(int u, int v) {
    const auto a = static_cast<std::uint32_t>(std::min(u, v)), b = static_cast<std::uint32_t>(std::max(u, v));
    return (static_cast<std::uint64_t>(a) << 32) | b;
  }
  std::unordered_set<std::uint64_t> keys_;
};

std::uint64_t edgeKey(int u, int v) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(u, v))) << 32) |
         static_cast<std::uint32_t>(std::max(u, v));
}

// The sparse path of matchTransfers (see transfer_graph.h).
TransferMatching sparseMatch(MotionCosts& costs, PlanSpace space, const std::vector<PairBlock>& excluded,
                             const MatchTransfersOptions& options) {
  const Problem& problem = costs.problem();
  const int n = problem.numObjects();
  const ExcludedSet blocked(excluded);
  const duet::Termination& term = options.termination;
  TransferMatching result;
  const auto stopped = [&] {
    result.stopped = true;
    return result;
  };
  const auto evaluate = [&](int i, int j) {
    return blocked.contains(i, j) ? kNoMotion : cheaper(costs, i, j).second;
  };
  // c_U of every pair, kept (upper triangle, row by row) when it fits the budget, so
  // that the pricing rounds re-read it instead of evaluating it again.
  const auto un = static_cast<std::size_t>(n);
  const std::size_t num_pairs = un * (un - 1) / 2;
  std::vector<double> stored;
  const auto pairIndex = [un](int i, int j) {  // i < j
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    return a * un - a * (a + 1) / 2 + (b - a - 1);
  };
  const auto pairCost = [&](int i, int j) {
    if (stored.empty()) return evaluate(i, j);
    return i < j ? stored[pairIndex(i, j)] : stored[pairIndex(j, i)];
  };
  if (static_cast<double>(num_pairs) <= options.max_stored_pairs || costs.mode() == CostMode::kPlanned) {
    // Evaluate in the dense path's order (pairs, then idle transfers), so that a planner
    // whose answers depend on the order of its queries answers as it would.
    const bool keep = static_cast<double>(num_pairs) <= options.max_stored_pairs;
    std::vector<double> values;
    if (keep) values.resize(num_pairs);
    for (int i = 0; i < n; ++i) {
      if (term.stop()) return stopped();
      for (int j = i + 1; j < n; ++j) {
        const double w = evaluate(i, j);
        if (keep) values[pairIndex(i, j)] = w;
      }
    }
    stored = std::move(values);
  }
  std::vector<double> idle(static_cast<std::size_t>(n), kNoMotion);
  if (space == PlanSpace::kGeneral || n % 2 == 1)
    for (int i = 0; i < n; ++i)
      if (!blocked.contains(i, kIdle)) idle[static_cast<std::size_t>(i)] = cheaper(costs, i, kIdle).second;
  // The general space with every idle transfer usable is a matching in which an object
  // left unmatched costs its idle transfer (SparseMatching's exposure form: no dummies,
  // whose 0-cost clique nests deep blossoms). Otherwise the dummies of the dense path.
  const bool exposure = space == PlanSpace::kGeneral &&
                        std::all_of(idle.begin(), idle.end(), [](double s) { return std::isfinite(s); });
  const bool general = space == PlanSpace::kGeneral && !exposure;
  const int dummies = exposure ? 0 : (general ? n : n % 2);
  const int v = n + dummies;
  const auto idleDummy = [&](int i) { return general ? n + i : n; };

  std::vector<MatchingEdge> edges;
  std::unordered_set<std::uint64_t> present;
  const auto addEdge = [&](int a, int b, double w) {
    if (present.insert(edgeKey(a, b)).second) edges.push_back({a, b, w});
  };
  for (int i = 0; i < n && dummies > 0; ++i)
    if (std::isfinite(idle[static_cast<std::size_t>(i)]))
      addEdge(i, idleDummy(i), idle[static_cast<std::size_t>(i)]);
  if (general)
    for (int a = 0; a < n; ++a)
      for (int t = 1; t < n; t *= 2) addEdge(n + a, n + (a + t) % n, 0.0);

  // Candidates: per object the k pairs of least c_U(i, j) - s_j / 2 (bounded max-heaps).
  using Entry = std::pair<double, int>;  // (key, partner); ties: smaller partner first
  const auto addCandidates = [&](int k) -> bool {
    std::vector<std::vector<Entry>> best(static_cast<std::size_t>(n));
    const auto offer = [&](int i, int j, double key) {
      auto& h = best[static_cast<std::size_t>(i)];
      const Entry e{key, j};
      if (static_cast<int>(h.size()) < k) {
        h.push_back(e);
        std::push_heap(h.begin(), h.end());
      } else if (e < h.front()) {
        std::pop_heap(h.begin(), h.end());
        h.back() = e;
        std::push_heap(h.begin(), h.end());
      }
    };
    const auto half = [&](int j) {
      const double sj = idle[static_cast<std::size_t>(j)];
      return std::isfinite(sj) ? 0.5 * sj : 0.0;
    };
    for (int i = 0; i < n; ++i) {
      if (term.stop()) return false;
      for (int j = i + 1; j < n; ++j) {
        const double w = pairCost(i, j);
        if (!std::isfinite(w)) continue;
        offer(i, j, w - half(j));
        offer(j, i, w - half(i));
      }
    }
    for (int i = 0; i < n; ++i)
      for (const Entry& e : best[static_cast<std::size_t>(i)]) addEdge(i, e.second, pairCost(i, e.second));
    return true;
  };
  int k = std::max(1, options.candidates);
  if (!addCandidates(k)) return stopped();

  SparseMatching m;
  for (;;) {
    if (term.stop()) return stopped();
    ++result.pricing_rounds;
    m.solve(v, edges, exposure ? idle : std::vector<double>{});
    if (m.status() != MatchingStatus::kOptimal) {
      if (k >= n - 1) return result;  // the candidate graph was complete: no perfect matching
      k = std::min(n - 1, 4 * k);
      if (!addCandidates(k)) return stopped();
      continue;
    }
    // Pricing: every edge of the complete transfer graph, against the dual (y, z).
    const double tolerance = 1e-9 * m.shift();
    const int per_node = std::max(1, options.candidates);
    std::vector<std::vector<Entry>> worst(static_cast<std::size_t>(v));
    std::size_t violated = 0;
    const auto offer = [&](int a, int b, double rc) {
      auto& h = worst[static_cast<std::size_t>(a)];
      const Entry e{rc, b};
      if (static_cast<int>(h.size()) < per_node) {
        h.push_back(e);
        std::push_heap(h.begin(), h.end());
      } else if (e < h.front()) {
        std::pop_heap(h.begin(), h.end());
        h.back() = e;
        std::push_heap(h.begin(), h.end());
      }
    };
    const auto price = [&](int a, int b, double w) {
      if (m.nodeReducedCost(a, b, w) >= -tolerance) return;
      const double rc = m.reducedCost(a, b, w);
      if (rc >= -tolerance || present.count(edgeKey(a, b)) > 0) return;
      ++violated;
      offer(a, b, rc);
      offer(b, a, rc);
    };
    for (int i = 0; i < n; ++i) {
      if (term.stop()) return stopped();
      for (int j = i + 1; j < n; ++j) {
        const double w = pairCost(i, j);
        if (std::isfinite(w)) price(i, j, w);
      }
    }
    if (general)
      for (int a = n; a < v; ++a)
        for (int b = a + 1; b < v; ++b) price(a, b, 0.0);
    if (violated == 0) break;
    for (int a = 0; a < v; ++a)
      for (const Entry& e : worst[static_cast<std::size_t>(a)])
        addEdge(a, e.second, e.second < n && a < n ? pairCost(a, e.second) : 0.0);
  }
  result.found = true;
  const std::vector<int>& mate = m.mate();
  for (int a = 0; a < n; ++a) {
    const int b = mate[static_cast<std::size_t>(a)];
    if (b >= 0 && b < a && b < n) continue;  // the pair was taken from its smaller end
    const auto [t, w] = cheaper(costs, a, b >= 0 && b < n ? b : kIdle);
    result.transfers.push_back(t);
    result.cost += w;
  }
  return result;
}

}  // namespace

TransferMatching matchTransfers(MotionCosts& costs, PlanSpace space, const std::vector<PairBlock>& excluded,
                                const MatchTransfersOptions& options) {
  const int n = costs.problem().numObjects();
  if (n == 0) {
    TransferMatching result;
    result.found = true;
    return result;
  }
  if (n <= options.dense_max_objects) return denseMatch(costs, space, excluded);
  return sparseMatch(costs, space, excluded, options);
}

}  // namespace duet::core
