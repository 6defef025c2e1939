#include "duet/core/rearrangement_bound.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <queue>
#include <utility>

#include "duet/core/errors.h"
#include "duet/core/transfer_graph.h"

namespace duet::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The transfer graph of the header comment: usable transfers (possible, finite cost)
// and the arc costs d(u, v) between disjoint ones, index T standing for S.
class PathGraph {
 public:
  // Reads the transfer costs only; call readTransits() for the arcs.
  PathGraph(MotionCosts& costs, PlanSpace space) : space_(space), n_(costs.problem().numObjects()) {
    for (const Transfer& t : possibleTransfers(costs.problem(), space)) {
      const double c = costs.transfer(t);
      if (!std::isfinite(c)) continue;
      transfers_.push_back(t);
      cost_.push_back(c);
      size_.push_back(static_cast<int>(!t.idle(0)) + static_cast<int>(!t.idle(1)));
      std::uint64_t mask = 0;
      for (int o : t.object) {
        if (o != kIdle && o < 64) mask |= std::uint64_t{1} << o;
      }
      mask_.push_back(mask);
    }
    t_ = static_cast<int>(transfers_.size());
  }

  // Reads d(u, v) for every ordered pair of disjoint usable transfers and from / to S.
  // False when `term` stopped it first.
  bool readTransits(MotionCosts& costs, const duet::Termination& term) {
    const std::size_t w = width();
    out_.assign(w * w, kInf);
    duet::TerminationPoll poll(term, 256);
    for (int u = 0; u <= t_; ++u) {
      for (int v = 0; v <= t_; ++v) {
        if (u == v || !disjoint(u, v)) continue;
        if (poll.stop()) return false;
        out_[static_cast<std::size_t>(u) * w + static_cast<std::size_t>(v)] =
            costs.transit(vertex(u), vertex(v));
      }
    }
    return true;
  }

  int numTransfers() const { return t_; }
  int numObjects() const { return n_; }
  int home() const { return t_; }
  std::size_t width() const { return static_cast<std::size_t>(t_) + 1; }
  const Transfer& vertex(int k) const { return k == t_ ? kHome : transfers_[static_cast<std::size_t>(k)]; }
  double cost(int k) const { return cost_[static_cast<std::size_t>(k)]; }
  int size(int k) const { return size_[static_cast<std::size_t>(k)]; }
  std::uint64_t mask(int k) const { return k == t_ ? 0 : mask_[static_cast<std::size_t>(k)]; }
  bool idle(int k) const { return size(k) == 1; }
  double arc(int u, int v) const {
    return out_[static_cast<std::size_t>(u) * width() + static_cast<std::size_t>(v)];
  }
  const double* arcsFrom(int u) const { return out_.data() + static_cast<std::size_t>(u) * width(); }
  /// v may follow when r objects are still to carry (size and the paired idle rule).
  bool allowed(int v, int r) const {
    if (size(v) > r) return false;
    return !idle(v) || space_ == PlanSpace::kGeneral || r % 2 == 1;
  }
  double lambdaOf(int k, const std::vector<double>& lambda) const {
    if (k == t_) return 0.0;
    double s = 0.0;
    for (int o : vertex(k).object) {
      if (o != kIdle) s += lambda[static_cast<std::size_t>(o)];
    }
    return s;
  }

  // B_lambda(r, u) for r = 0..n, all u (row r at table[r * width()]). False when `term`
  // stopped it.
  bool backward(const std::vector<double>& lambda, std::vector<double>& table,
                const duet::Termination& term) const {
    const std::size_t w = width();
    table.assign((static_cast<std::size_t>(n_) + 1) * w, kInf);
    for (int u = 0; u < t_; ++u) table[static_cast<std::size_t>(u)] = arc(u, t_);
    if (n_ == 0) table[static_cast<std::size_t>(t_)] = 0.0;
    std::vector<double> through(w, kInf);  // t_lambda(v) + B(r - s(v), v), allowed v only
    std::vector<double> penalised(static_cast<std::size_t>(t_));
    for (int v = 0; v < t_; ++v) penalised[static_cast<std::size_t>(v)] = cost(v) - lambdaOf(v, lambda);
    for (int r = 1; r <= n_; ++r) {
      if (term.stop()) return false;
      for (int v = 0; v < t_; ++v) {
        through[static_cast<std::size_t>(v)] =
            allowed(v, r) ? penalised[static_cast<std::size_t>(v)] +
                                table[static_cast<std::size_t>(r - size(v)) * w + static_cast<std::size_t>(v)]
                          : kInf;
      }
      double* row = table.data() + static_cast<std::size_t>(r) * w;
      for (int u = 0; u <= t_; ++u) {
        const double* a = arcsFrom(u);
        double best = kInf;
        for (int v = 0; v < t_; ++v) best = std::min(best, a[v] + through[static_cast<std::size_t>(v)]);
        row[u] = best;
      }
    }
    return true;
  }

  // The minimising q-path of a backward table (transfer indices, S excluded).
  std::vector<int> path(const std::vector<double>& lambda, const std::vector<double>& table) const {
    const std::size_t w = width();
    std::vector<int> out;
    int u = t_;
    int r = n_;
    while (r > 0) {
      const double target = table[static_cast<std::size_t>(r) * w + static_cast<std::size_t>(u)];
      int arg = -1;
      double best = kInf;
      for (int v = 0; v < t_; ++v) {
        if (!allowed(v, r)) continue;
        const double x = arc(u, v) + cost(v) - lambdaOf(v, lambda) +
                         table[static_cast<std::size_t>(r - size(v)) * w + static_cast<std::size_t>(v)];
        if (x < best) {
          best = x;
          arg = v;
        }
      }
      if (arg < 0 || !std::isfinite(target)) break;
      out.push_back(arg);
      r -= size(arg);
      u = arg;
    }
    return out;
  }

 private:
  bool disjoint(int u, int v) const {
    if (u == t_ || v == t_) return true;
    for (int a : vertex(u).object) {
      if (a == kIdle) continue;
      for (int b : vertex(v).object) {
        if (a == b) return false;
      }
    }
    return true;
  }

  PlanSpace space_;
  int n_;
  int t_ = 0;
  std::vector<Transfer> transfers_;
  std::vector<double> cost_;
  std::vector<int> size_;
  std::vector<std::uint64_t> mask_;
  std::vector<double> out_;  // d(u, v), row-major, width() x width()
};

// Subgradient ascent on L(lambda) over a graph with its transits read.
void ascend(const PathGraph& g, const BoundOptions& options, const duet::Termination& term, PlanBound& b) {
  const int n = g.numObjects();
  std::vector<double> lambda(static_cast<std::size_t>(n), 0.0);
  std::vector<double> table;
  double mu = 1.0;
  int since_improved = 0;
  b.lambda = lambda;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (!g.backward(lambda, table, term)) {
      b.stopped = true;
      return;
    }
    ++b.iterations;
    double sum = 0.0;
    for (double l : lambda) sum += l;
    const double inner = table[static_cast<std::size_t>(n) * g.width() + static_cast<std::size_t>(g.home())];
    if (!std::isfinite(inner)) {
      // No q-path at all: no plan of the space under these costs.
      b.lagrangian = kInf;
      return;
    }
    const double value = sum + inner;
    if (!(value <= b.lagrangian) || std::isnan(b.lagrangian)) {
      if (std::isnan(b.lagrangian) || value > b.lagrangian + 1e-12 * std::max(1.0, std::abs(value)))
        since_improved = 0;
      b.lagrangian = value;
      b.lambda = lambda;
    } else if (++since_improved >= 8) {
      mu *= 0.5;
      since_improved = 0;
    }
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (int k : g.path(lambda, table)) {
      for (int o : g.vertex(k).object) {
        if (o != kIdle) ++count[static_cast<std::size_t>(o)];
      }
    }
    double norm = 0.0;
    for (int o = 0; o < n; ++o) {
      const double s = 1.0 - count[static_cast<std::size_t>(o)];
      norm += s * s;
    }
    if (norm == 0.0) {  // the q-path is a plan: L is its cost and the optimum
      b.plan_found = true;
      b.lagrangian = value;
      b.lambda = lambda;
      return;
    }
    const double scale = std::max(1.0, std::abs(b.lagrangian));
    double target = options.upper;
    if (!(target > b.lagrangian)) target = b.lagrangian + 0.05 * scale;
    if ((target - b.lagrangian) <= 1e-9 * scale || mu < 1e-5) return;
    const double step = mu * (target - value) / norm;
    for (int o = 0; o < n; ++o)
      lambda[static_cast<std::size_t>(o)] += step * (1.0 - count[static_cast<std::size_t>(o)]);
  }
}

// The bound of the header comment; `graph` receives the transfer graph with its
// transits read (nullptr when the instance is too large for it or `term` stopped the
// reading). A bound computed from a query that `term` cut short is no bound: then the
// result has stopped set and value -infinity.
PlanBound computeBound(MotionCosts& costs, PlanSpace space, const duet::Termination& term,
                       const BoundOptions& options, std::unique_ptr<PathGraph>& graph) {
  PlanBound b;
  graph.reset();
  const Problem& problem = costs.problem();
  const std::int64_t stopped_before = costs.oracle().stats().stopped_queries;
  const auto cut = [&] { return costs.oracle().stats().stopped_queries > stopped_before; };
  if (problem.numObjects() == 0) {
    b.value = 0.0;
    b.method = "lagrangian";
    b.plan_found = true;
    return b;
  }
  if (spaceInfeasibility(problem, space)) {
    b.value = kInf;
    b.method = "matching";
    return b;
  }
  const TransferMatching m = matchTransfers(costs, space);
  if (cut()) {
    b.stopped = true;
    return b;
  }
  b.method = "matching";
  b.matching = m.found ? m.cost : kInf;
  b.value = b.matching;
  if (!m.found) return b;  // no transfer set of the space: no plan
  auto g = std::make_unique<PathGraph>(costs, space);
  if (static_cast<std::size_t>(g->numTransfers()) > options.max_transfers) return b;
  if (!g->readTransits(costs, term) || cut()) {
    b.stopped = true;
    if (cut()) b.value = -kInf;
    return b;
  }
  ascend(*g, options, term, b);
  if (b.lagrangian == kInf) {
    b.value = kInf;
    b.method = "lagrangian";
  } else if (b.lagrangian > b.value) {
    b.value = b.lagrangian;
    b.method = "lagrangian";
  }
  graph = std::move(g);
  return b;
}

// Open-addressing table of the search states (set carried, last transfer).
class StateTable {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  struct Entry {
    std::uint64_t key = kEmpty;
    double g = kInf;
    std::int32_t parent = -1;  // last transfer of the predecessor state (-1: the root)
    std::uint32_t closed = 0;
  };
  StateTable() : slots_(1u << 16) {}
  std::size_t size() const { return used_; }
  // The entry of `key`, inserted (g = +infinity) when absent; `fresh` tells which.
  Entry& find(std::uint64_t key, bool& fresh) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    Entry& e = slot(key);
    fresh = e.key == kEmpty;
    if (fresh) {
      e.key = key;
      ++used_;
    }
    return e;
  }
  const Entry* lookup(std::uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i].key == key) return &slots_[i];
      if (slots_[i].key == kEmpty) return nullptr;
    }
  }

 private:
  static std::size_t hash(std::uint64_t x) {
    x ^= x >> 31;
    x *= 0x9e3779b97f4a7c15ULL;
    x ^= x >> 29;
    return static_cast<std::size_t>(x);
  }
  Entry& slot(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i].key == key || slots_[i].key == kEmpty) return slots_[i];
    }
  }
  void grow() {
    std::vector<Entry> old(slots_.size() * 2);
    old.swap(slots_);
    for (const Entry& e : old) {
      if (e.key != kEmpty) slot(e.key) = e;
    }
  }
  std::vector<Entry> slots_;
  std::size_t used_ = 0;
};

// A beam search over the states of the exact search, guided by f = g + h with the
// heuristic of the header comment: each step keeps the `width` states of smallest f
// (one per (set, last transfer), the smallest g), and any complete plan cheaper than
// `ub` found on the way becomes the new incumbent. A primal heuristic only: it proves
// nothing. Returns true when it improved `ub` (then `plan` holds the plan).
bool beamSearch(const PathGraph& g, const std::vector<double>& lambda, const std::vector<double>& table,
                std::size_t width, const duet::Termination& term, double& ub, Plan& plan) {
  struct Node {
    std::uint64_t mask;
    int last;
    int parent;  // index in the previous step
    double g;
    double f;
  };
  const int n = g.numObjects();
  const std::size_t w = g.width();
  const int home = g.home();
  double lambda_total = 0.0;
  for (double l : lambda) lambda_total += l;
  std::vector<std::vector<Node>> steps;
  steps.push_back({Node{0, home, -1, 0.0, 0.0}});
  bool improved = false;
  int best_step = -1, best_parent = -1, best_last = -1;
  std::vector<Node> children;
  while (!steps.back().empty()) {
    if (term.stop()) break;
    const std::vector<Node>& layer = steps.back();
    children.clear();
    for (std::size_t i = 0; i < layer.size(); ++i) {
      const Node& s = layer[i];
      const int r = n - std::popcount(s.mask);
      double lambda_rest = lambda_total;
      for (int o = 0; o < n; ++o) {
        if ((s.mask >> o) & 1u) lambda_rest -= lambda[static_cast<std::size_t>(o)];
      }
      const double* arcs = g.arcsFrom(s.last);
      for (int v = 0; v < g.numTransfers(); ++v) {
        if ((g.mask(v) & s.mask) != 0 || !g.allowed(v, r) || !std::isfinite(arcs[v])) continue;
        const double g2 = s.g + arcs[v] + g.cost(v);
        const int r2 = r - g.size(v);
        if (r2 == 0) {
          const double total = g2 + g.arc(v, home);
          if (total < ub) {
            ub = total;
            improved = true;
            best_step = static_cast<int>(steps.size()) - 1;
            best_parent = static_cast<int>(i);
            best_last = v;
          }
          continue;
        }
        const double f2 = g2 + lambda_rest - g.lambdaOf(v, lambda) +
                          table[static_cast<std::size_t>(r2) * w + static_cast<std::size_t>(v)];
        if (!(f2 < ub)) continue;
        children.push_back(Node{s.mask | g.mask(v), v, static_cast<int>(i), g2, f2});
      }
    }
    // One node per (set, last): the smallest g (then f is the smallest too).
    std::sort(children.begin(), children.end(), [](const Node& a, const Node& b) {
      return a.mask != b.mask ? a.mask < b.mask : (a.last != b.last ? a.last < b.last : a.g < b.g);
    });
    std::size_t kept = 0;
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (kept > 0 && children[kept - 1].mask == children[i].mask &&
          children[kept - 1].last == children[i].last)
        continue;
      children[kept++] = children[i];
    }
    children.resize(kept);
    if (children.size() > width) {
      std::nth_element(children.begin(), children.begin() + static_cast<std::ptrdiff_t>(width),
                       children.end(), [](const Node& a, const Node& b) { return a.f < b.f; });
      children.resize(width);
    }
    steps.push_back(children);
  }
  if (!improved) return false;
  std::vector<Transfer> reversed{g.vertex(best_last)};
  for (int k = best_step, i = best_parent; k > 0;
       i = steps[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)].parent, --k)
    reversed.push_back(g.vertex(steps[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)].last));
  plan.transfers.assign(reversed.rbegin(), reversed.rend());
  return true;
}

Candidate solvedCandidateOf(Plan plan, double cost, bool optimal, double bound) {
  Candidate c;
  c.status = SolveStatus::kSolved;
  c.plan = std::move(plan);
  c.cost = cost;
  c.tour_optimal = optimal;
  c.bound = bound;
  return c;
}

}  // namespace

double certifiedGap(double cost, double bound) {
  if (std::isnan(cost) || std::isnan(bound) || !std::isfinite(cost) || bound == -kInf) return std::nan("");
  if (cost <= bound) return 0.0;
  if (bound <= 0.0) return kInf;
  return (cost - bound) / bound;
}

PlanBound planLowerBound(MotionCosts& costs, PlanSpace space, const duet::Termination& term,
                         const BoundOptions& options) {
  std::unique_ptr<PathGraph> graph;
  return computeBound(costs, space, term, options, graph);
}

Candidate ExactMethod::propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) {
  const int n = costs.problem().numObjects();
  if (n > options_.max_objects || n > 32) {
    throw ModelError("exact search: " + std::to_string(n) +
                     " objects exceed max_objects = " + std::to_string(std::min(options_.max_objects, 32)));
  }
  if (n == 0) return solvedCandidateOf(Plan{}, 0.0, true, 0.0);
  const std::int64_t stopped_before = costs.oracle().stats().stopped_queries;
  const auto cut = [&] { return costs.oracle().stats().stopped_queries > stopped_before; };

  // The starting incumbent: TOM's plan.
  TomMethod tom(TomMethod::Options{.tour = options_.tour});
  Candidate best = tom.propose(costs, space, term);
  const bool have_tom = best.status == SolveStatus::kSolved && std::isfinite(best.cost);
  double ub = have_tom ? best.cost : kInf;
  const auto stoppedWith = [&](double bound, const std::string& why) {
    if (best.status != SolveStatus::kSolved || !std::isfinite(best.cost)) {
      Candidate c;
      c.status = term.interrupted() ? SolveStatus::kInterrupted : SolveStatus::kTimeLimit;
      c.message = why;
      return c;
    }
    best.stopped = true;
    best.tour_optimal = false;
    best.bound = std::min(bound, best.cost);
    best.message = why;
    return best;
  };

  BoundOptions bo = options_.bound;
  if (std::isfinite(ub)) bo.upper = ub;
  std::unique_ptr<PathGraph> graph;
  const PlanBound root = computeBound(costs, space, term, bo, graph);
  if (cut() || root.value == -kInf) return stoppedWith(std::nan(""), "stopped while reading the costs");
  if (root.value == kInf) {
    Candidate c;
    c.status = SolveStatus::kNoPlan;
    c.message = "no plan of the space avoids the impossible and failed motions";
    return c;
  }
  if (!graph) return stoppedWith(root.value, "stopped while computing the root bound");
  const PathGraph& g = *graph;
  const double scale = std::max(1.0, std::abs(ub) < kInf ? std::abs(ub) : std::abs(root.value));
  const double tol = 1e-10 * scale;

  std::vector<double> table;
  if (!g.backward(root.lambda, table, term)) return stoppedWith(root.value, "stopped before the search");
  if (root.plan_found) {
    // The minimising q-path of the root carries every object once: an optimal plan.
    Plan plan;
    for (int k : g.path(root.lambda, table)) plan.transfers.push_back(g.vertex(k));
    if (!(root.lagrangian < ub)) return solvedCandidateOf(best.plan, best.cost, true, best.cost);
    return solvedCandidateOf(std::move(plan), root.lagrangian, true, root.lagrangian);
  }

  // Better incumbents first: beam searches of growing width, while they improve.
  for (std::size_t width : {std::size_t{256}, std::size_t{4096}, std::size_t{32768}}) {
    if (term.stop()) break;
    Plan plan;
    if (beamSearch(g, root.lambda, table, width, term, ub, plan))
      best = solvedCandidateOf(std::move(plan), ub, false, std::nan(""));
  }

  // A* over (set carried, last transfer).
  const std::size_t w = g.width();
  const int home = g.home();
  double lambda_total = 0.0;
  for (double l : root.lambda) lambda_total += l;
  std::vector<double> lambda_of(w, 0.0);
  for (int k = 0; k < g.numTransfers(); ++k)
    lambda_of[static_cast<std::size_t>(k)] = g.lambdaOf(k, root.lambda);
  constexpr int kShift = 12;
  if (w > (std::size_t{1} << kShift)) return stoppedWith(root.value, "too many transfers for the search");
  const auto keyOf = [](std::uint64_t mask, int last) {
    return (mask << kShift) | static_cast<std::uint64_t>(last);
  };

  StateTable states;
  using Item = std::pair<double, std::uint64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  bool fresh = false;
  {
    StateTable::Entry& e = states.find(keyOf(0, home), fresh);
    e.g = 0.0;
    e.parent = -1;
  }
  const double root_f =
      lambda_total + table[static_cast<std::size_t>(n) * w + static_cast<std::size_t>(home)];
  if (root_f < ub - tol) open.push({root_f, keyOf(0, home)});
  std::uint64_t goal = StateTable::kEmpty;
  duet::TerminationPoll poll(term, 1024);
  std::string why;
  while (!open.empty()) {
    const auto [f, key] = open.top();
    if (!(f < ub - tol)) break;
    if (poll.stop()) {
      why = term.interrupted() ? "interrupted during the exact search" : "time limit during the exact search";
      break;
    }
    if (states.size() >= options_.max_states) {
      why = "the exact search reached its state cap (" + std::to_string(options_.max_states) + " states)";
      break;
    }
    open.pop();
    bool dummy = false;
    StateTable::Entry& cur = states.find(key, dummy);
    if (cur.closed) continue;
    cur.closed = 1;
    const double g0 = cur.g;
    const std::uint64_t mask = key >> kShift;
    const int last = static_cast<int>(key & ((std::uint64_t{1} << kShift) - 1));
    const int r = n - std::popcount(mask);
    double lambda_rest = lambda_total;
    for (int o = 0; o < n; ++o) {
      if ((mask >> o) & 1u) lambda_rest -= root.lambda[static_cast<std::size_t>(o)];
    }
    const double* arcs = g.arcsFrom(last);
    for (int v = 0; v < g.numTransfers(); ++v) {
      if ((g.mask(v) & mask) != 0 || !g.allowed(v, r)) continue;
      const double a = arcs[v];
      if (!std::isfinite(a)) continue;
      const double g2 = g0 + a + g.cost(v);
      const std::uint64_t mask2 = mask | g.mask(v);
      const int r2 = r - g.size(v);
      if (r2 == 0) {
        const double total = g2 + g.arc(v, home);
        if (!(total < ub - tol)) continue;
        StateTable::Entry& e = states.find(keyOf(mask2, v), fresh);
        e.g = g2;
        e.parent = last;
        e.closed = 1;
        ub = total;
        goal = keyOf(mask2, v);
        continue;
      }
      const double h2 = lambda_rest - lambda_of[static_cast<std::size_t>(v)] +
                        table[static_cast<std::size_t>(r2) * w + static_cast<std::size_t>(v)];
      const double f2 = g2 + h2;
      if (!(f2 < ub - tol)) continue;
      StateTable::Entry& e = states.find(keyOf(mask2, v), fresh);
      if (e.closed || !(g2 < e.g)) continue;
      e.g = g2;
      e.parent = last;
      open.push({f2, keyOf(mask2, v)});
    }
  }
  if (goal != StateTable::kEmpty) {
    Plan plan;
    std::uint64_t key = goal;
    while (true) {
      const StateTable::Entry* e = states.lookup(key);
      if (e == nullptr) throw duet::InternalError("exact search: a state of the best plan was lost");
      const int last = static_cast<int>(key & ((std::uint64_t{1} << kShift) - 1));
      if (e->parent < 0) break;
      plan.transfers.push_back(g.vertex(last));
      key = keyOf((key >> kShift) & ~g.mask(last), e->parent);
    }
    std::reverse(plan.transfers.begin(), plan.transfers.end());
    best = solvedCandidateOf(std::move(plan), ub, false, std::nan(""));
  }
  if (best.status != SolveStatus::kSolved || !std::isfinite(best.cost)) {
    if (!why.empty()) return stoppedWith(root.value, why);
    Candidate c;
    c.status = SolveStatus::kNoPlan;
    c.message = "no plan of the space avoids the impossible and failed motions";
    return c;
  }
  if (why.empty()) {  // the open list holds no state below the incumbent: proven
    best.tour_optimal = true;
    best.bound = best.cost;
    best.stopped = false;
    return best;
  }
  const double open_min = open.empty() ? best.cost : open.top().first;
  return stoppedWith(std::max(root.value, open_min), why);
}

}  // namespace duet::core
