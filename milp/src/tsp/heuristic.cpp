#include "duet/milp/tsp/heuristic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <numeric>
#include <random>
#include <string>

#include "duet/milp/errors.h"
#include "duet/milp/tsp/exact_reference.h"

namespace duet::milp::tsp {

namespace {

using Clock = std::chrono::steady_clock;

/// Relative rounding tolerance of a move's gain (about 18 ulps of its terms).
constexpr double kRelativeTolerance = 4e-15;

std::size_t idx(int v) { return static_cast<std::size_t>(v); }

/// The finite working matrix: forbidden arcs (and the diagonal) become a big M
/// that exceeds the cost of any assignment of finite arcs.
struct FiniteCosts {
  int n = 0;
  std::vector<double> d;
  double big_m = 0.0;
  double scale = 1.0;  ///< max |finite cost| (at least 1)
  bool any_finite = false;

  explicit FiniteCosts(const CostMatrix& c) : n(c.size()), d(idx(c.size()) * idx(c.size())) {
    double lo = kForbidden;
    double hi = -kForbidden;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const double x = c(i, j);
        if (x == kForbidden) continue;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    any_finite = lo <= hi;
    if (!any_finite) lo = hi = 0.0;
    scale = std::max({1.0, std::fabs(lo), std::fabs(hi)});
    big_m = hi + static_cast<double>(n + 1) * (hi - lo + 1.0) + std::fabs(hi);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = c(i, j);
        d[idx(i) * idx(n) + idx(j)] = (i == j || x == kForbidden) ? big_m : x;
      }
  }
  [[nodiscard]] double operator()(int i, int j) const { return d[idx(i) * idx(n) + idx(j)]; }
};

AssignmentResult solveAssignment(const FiniteCosts& a) {
  const int n = a.n;
  AssignmentResult r;
  // Shortest augmenting paths with potentials; rows and columns 1-based, 0 = dummy.
  std::vector<double> u(idx(n) + 1, 0.0), v(idx(n) + 1, 0.0), minv(idx(n) + 1);
  std::vector<int> p(idx(n) + 1, 0), way(idx(n) + 1, 0);
  std::vector<char> used(idx(n) + 1);
  // Start (Jonker & Volgenant 1987): column reduction v_j = min_i a_ij, row reduction
  // u_i = min_j (a_ij - v_j), then every row takes a free column of zero reduced cost
  // when it has one. The potentials are dual feasible (a - u - v >= 0) with equality on
  // the pairs taken, which is all the augmentations below need; they then only run
  // for the rows left free. Same optimum as starting from nothing, fewer O(n) scans.
  for (int j = 1; j <= n; ++j) {
    double m = kForbidden;
    for (int i = 1; i <= n; ++i) m = std::min(m, a(i - 1, j - 1));
    v[idx(j)] = m;
  }
  std::vector<char> row_done(idx(n) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    double m = kForbidden;
    int arg = 0;
    for (int j = 1; j <= n; ++j) {
      const double r = a(i - 1, j - 1) - v[idx(j)];
      if (r < m || (r == m && arg != 0 && p[idx(arg)] != 0 && p[idx(j)] == 0)) {
        m = r;
        arg = j;
      }
    }
    u[idx(i)] = m;
    if (arg != 0 && p[idx(arg)] == 0) {
      p[idx(arg)] = i;
      row_done[idx(i)] = 1;
    }
  }
  for (int i = 1; i <= n; ++i) {
    if (row_done[idx(i)]) continue;
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), kForbidden);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[idx(j0)] = 1;
      const int i0 = p[idx(j0)];
      double delta = kForbidden;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[idx(j)]) continue;
        const double cur = a(i0 - 1, j - 1) - u[idx(i0)] - v[idx(j)];
        if (cur < minv[idx(j)]) {
          minv[idx(j)] = cur;
          way[idx(j)] = j0;
        }
        if (minv[idx(j)] < delta) {
          delta = minv[idx(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[idx(j)]) {
          u[idx(p[idx(j)])] += delta;
          v[idx(j)] -= delta;
        } else {
          minv[idx(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[idx(j0)] != 0);
    do {
      const int j1 = way[idx(j0)];
      p[idx(j0)] = p[idx(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  r.succ.assign(idx(n), -1);
  for (int j = 1; j <= n; ++j) r.succ[idx(p[idx(j)] - 1)] = j - 1;
  double cost = 0.0;
  bool uses_big = false;
  for (int i = 0; i < n; ++i) {
    const int j = r.succ[idx(i)];
    if (i == j || a(i, j) >= a.big_m) uses_big = true;
    cost += a(i, j);
  }
  r.u.assign(u.begin() + 1, u.end());
  r.v.assign(v.begin() + 1, v.end());
  if (uses_big) {
    r.status = AssignmentStatus::kInfeasible;
    r.cost = kForbidden;
    return r;
  }
  r.status = AssignmentStatus::kOptimal;
  r.cost = cost;
  return r;
}

/// Karp's patching of a cycle cover into one cycle; returns the successor array.
std::vector<int> patchCycles(const FiniteCosts& d, std::vector<int> succ) {
  const int n = d.n;
  std::vector<int> label(idx(n), -1);
  std::vector<int> size;
  for (int s = 0; s < n; ++s) {
    if (label[idx(s)] >= 0) continue;
    const int id = static_cast<int>(size.size());
    int count = 0;
    for (int x = s; label[idx(x)] < 0; x = succ[idx(x)]) {
      label[idx(x)] = id;
      ++count;
    }
    size.push_back(count);
  }
  int cycles = static_cast<int>(size.size());
  while (cycles > 1) {
    int small = -1;
    for (int c = 0; c < static_cast<int>(size.size()); ++c)
      if (size[idx(c)] > 0 && (small < 0 || size[idx(c)] < size[idx(small)])) small = c;
    double best = kForbidden;
    int ba = -1;
    int bb = -1;
    for (int a = 0; a < n; ++a) {
      if (label[idx(a)] != small) continue;
      const int sa = succ[idx(a)];
      for (int b = 0; b < n; ++b) {
        if (label[idx(b)] == small) continue;
        const int sb = succ[idx(b)];
        const double delta = d(a, sb) + d(b, sa) - d(a, sa) - d(b, sb);
        if (delta < best) {
          best = delta;
          ba = a;
          bb = b;
        }
      }
    }
    const int into = label[idx(bb)];
    std::swap(succ[idx(ba)], succ[idx(bb)]);
    for (int x = 0; x < n; ++x)
      if (label[idx(x)] == small) label[idx(x)] = into;
    size[idx(into)] += size[idx(small)];
    size[idx(small)] = 0;
    --cycles;
  }
  return succ;
}

/// Array-based tour with the local search moves.
class Search {
 public:
  Search(const FiniteCosts& d, int candidates, bool symmetric)
      : d_(d), n_(d.n), symmetric_(symmetric), pos_(idx(d.n)), in_queue_(idx(d.n), 0), cand_(idx(d.n)) {
    std::vector<int> others;
    for (int a = 0; a < n_; ++a) {
      others.clear();
      for (int c = 0; c < n_; ++c)
        if (c != a && d(a, c) < d.big_m) others.push_back(c);
      const auto k = std::min(others.size(), idx(std::max(candidates, 1)));
      std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(k), others.end(),
                        [&](int x, int y) { return d(a, x) < d(a, y) || (d(a, x) == d(a, y) && x < y); });
      cand_[idx(a)].assign(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }

  void setOrder(std::vector<int> order) {
    order_ = std::move(order);
    for (int k = 0; k < n_; ++k) pos_[idx(order_[idx(k)])] = k;
    len_ = 0.0;
    for (int k = 0; k < n_; ++k) len_ += d_(order_[idx(k)], order_[idx((k + 1) % n_)]);
  }
  [[nodiscard]] const std::vector<int>& order() const { return order_; }
  [[nodiscard]] double length() const { return len_; }

  /// Local search from the nodes in `active` (all nodes when empty).
  void optimize(const std::vector<int>& active) {
    queue_.clear();
    head_ = 0;
    std::fill(in_queue_.begin(), in_queue_.end(), 0);
    if (active.empty()) {
      for (int v = 0; v < n_; ++v) push(v);
    } else {
      for (int v : active) push(v);
    }
    while (head_ < queue_.size()) {
      const int a = queue_[head_++];
      in_queue_[idx(a)] = 0;
      while (tryOr3(a) || (symmetric_ && try2opt(a))) {
      }
    }
  }

  /// Random reversal-free 4-change A B C D E -> A D C B E; returns touched nodes.
  std::vector<int> kick(std::mt19937_64& rng, int max_segment) {
    if (n_ < 5) return {};
    const int cap = std::max(1, std::min(max_segment, (n_ - 2) / 3));
    std::uniform_int_distribution<int> len(1, cap);
    std::uniform_int_distribution<int> at(0, n_ - 1);
    const int p = at(rng);
    const int l1 = len(rng);
    const int l2 = len(rng);
    const int l3 = len(rng);
    auto node = [&](int r) { return order_[idx((p + r) % n_)]; };  // r = 0 is the end of A
    std::vector<int> next;
    next.reserve(idx(n_));
    const int b0 = 1, c0 = 1 + l1, d0 = 1 + l1 + l2, e0 = 1 + l1 + l2 + l3;
    for (int r = d0; r < e0; ++r) next.push_back(node(r));
    for (int r = c0; r < d0; ++r) next.push_back(node(r));
    for (int r = b0; r < c0; ++r) next.push_back(node(r));
    for (int r = e0; r <= n_; ++r) next.push_back(node(r));  // E ... A (r = n_ is the end of A)
    std::vector<int> touched{node(0),      node(b0), node(c0 - 1), node(c0),
                             node(d0 - 1), node(d0), node(e0 - 1), node(e0)};
    setOrder(std::move(next));
    return touched;
  }

 private:
  void push(int v) {
    if (!in_queue_[idx(v)]) {
      in_queue_[idx(v)] = 1;
      queue_.push_back(v);
    }
  }
  /// A move improves when its gain exceeds the rounding noise of its terms
  /// (exact for integer costs below 2^53).
  static bool improves(double delta, std::initializer_list<double> terms) {
    double mag = 0.0;
    for (double t : terms) mag += std::fabs(t);
    return delta < -kRelativeTolerance * mag;
  }
  [[nodiscard]] int succ(int v) const { return order_[idx((pos_[idx(v)] + 1) % n_)]; }
  [[nodiscard]] int pred(int v) const { return order_[idx((pos_[idx(v)] + n_ - 1) % n_)]; }

  /// Segment exchange with the new arc a -> c from a's candidate list.
  bool tryOr3(int a) {
    const int sa = succ(a);
    const int base = pos_[idx(a)] + 1;  // rel 0 = succ(a)
    auto at = [&](int r) { return order_[idx((base + r) % n_)]; };
    for (int c : cand_[idx(a)]) {
      if (c == sa) continue;
      const double g1 = d_(a, sa) - d_(a, c);
      if (g1 <= 0.0) break;
      const int rc = (pos_[idx(c)] - base + 2 * n_) % n_;
      const int pc = at(rc - 1);
      const double fixed = d_(a, c) - d_(a, sa) - d_(pc, c);
      double best = 0.0;
      int best_r3 = -1;
      for (int r3 = rc; r3 <= n_ - 2; ++r3) {
        const int u3 = at(r3);
        const int v3 = at(r3 + 1);
        const double delta = fixed + d_(u3, sa) + d_(pc, v3) - d_(u3, v3);
        if (delta < best) {
          best = delta;
          best_r3 = r3;
        }
      }
      if (best_r3 < 0) continue;
      {
        const int u3 = at(best_r3);
        const int v3 = at(best_r3 + 1);
        if (!improves(best, {d_(a, c), d_(a, sa), d_(pc, c), d_(u3, sa), d_(pc, v3), d_(u3, v3)})) continue;
      }
      std::vector<int> next;
      next.reserve(idx(n_));
      for (int r = rc; r <= best_r3; ++r) next.push_back(at(r));
      for (int r = 0; r < rc; ++r) next.push_back(at(r));
      for (int r = best_r3 + 1; r < n_; ++r) next.push_back(at(r));
      const int u3 = at(best_r3);
      const int v3 = at(best_r3 + 1);
      setOrder(std::move(next));
      for (int x : {a, sa, pc, c, u3, v3}) push(x);
      return true;
    }
    return false;
  }

  /// 2-opt (symmetric matrices only): new edge {a, c} from a's candidates.
  bool try2opt(int a) {
    for (int dir = 0; dir < 2; ++dir) {
      const int na = dir == 0 ? succ(a) : pred(a);
      for (int c : cand_[idx(a)]) {
        const double g1 = d_(a, na) - d_(a, c);
        if (g1 <= 0.0) break;
        const int nc = dir == 0 ? succ(c) : pred(c);
        if (c == na || nc == a) continue;
        const double delta = d_(a, c) + d_(na, nc) - d_(a, na) - d_(c, nc);
        if (!improves(delta, {d_(a, c), d_(na, nc), d_(a, na), d_(c, nc)})) continue;
        // dir 0: a na ... c nc -> a c ... na nc (reverse na..c);
        // dir 1: nc c ... na a -> nc na ... c a (reverse c..na).
        if (dir == 0)
          reverse(pos_[idx(na)], pos_[idx(c)]);
        else
          reverse(pos_[idx(c)], pos_[idx(na)]);
        len_ += delta;
        for (int x : {a, na, c, nc}) push(x);
        return true;
      }
    }
    return false;
  }

  /// Reverses the cyclic position range i..j (forward), or its complement when
  /// shorter (the same cycle for symmetric costs).
  void reverse(int i, int j) {
    int len = (j - i + n_) % n_ + 1;
    if (2 * len > n_) {
      const int ni = (j + 1) % n_;
      const int nj = (i - 1 + n_) % n_;
      i = ni;
      j = nj;
      len = n_ - len;
    }
    for (int k = 0; k < len / 2; ++k) {
      const int pi = (i + k) % n_;
      const int pj = (j - k + n_) % n_;
      std::swap(order_[idx(pi)], order_[idx(pj)]);
      pos_[idx(order_[idx(pi)])] = pi;
      pos_[idx(order_[idx(pj)])] = pj;
    }
  }

  const FiniteCosts& d_;
  int n_;
  bool symmetric_;
  std::vector<int> order_;
  std::vector<int> pos_;
  std::vector<char> in_queue_;
  std::vector<int> queue_;
  std::size_t head_ = 0;
  std::vector<std::vector<int>> cand_;
  double len_ = 0.0;
};

void checkOptions(const CostMatrix& cost, const AtspHeuristic::Options& o) {
  const int n = cost.size();
  if (n == 0) throw ModelError("AtspHeuristic: empty cost matrix (n = 0)");
  if (o.start < 0 || o.start >= n)
    throw ModelError("AtspHeuristic: Options::start = " + std::to_string(o.start) + " is not a node of 0.." +
                     std::to_string(n - 1));
  if (!(o.time_limit_s >= 0.0))
    throw ModelError("AtspHeuristic: Options::time_limit_s = " + std::to_string(o.time_limit_s) +
                     " must be >= 0");
  if (o.max_kicks < 0) throw ModelError("AtspHeuristic: Options::max_kicks must be >= 0");
  if (o.candidates < 1) throw ModelError("AtspHeuristic: Options::candidates must be >= 1");
  if (o.kick_segment < 1) throw ModelError("AtspHeuristic: Options::kick_segment must be >= 1");
  if (o.exact_max_nodes < 0 || o.exact_max_nodes > 20)
    throw ModelError("AtspHeuristic: Options::exact_max_nodes = " + std::to_string(o.exact_max_nodes) +
                     " must be in 0..20");
  cost.validate();
}

AtspHeuristic::Result finishResult(const CostMatrix& cost, AtspHeuristic::Result r,
                                   const std::vector<int>& order, int start, Clock::time_point t0) {
  r.tour = rotateToStart(order, start);
  r.length = tourLength(cost, r.tour);
  r.status = r.length < kForbidden ? HeuristicStatus::kTourFound : HeuristicStatus::kNoTourFound;
  if (r.status != HeuristicStatus::kTourFound) r.length = kForbidden;
  r.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

AtspHeuristic::Result runSearch(const CostMatrix& cost, const FiniteCosts& d, std::vector<int> order,
                                const AtspHeuristic::Options& o, std::int64_t max_kicks,
                                AtspHeuristic::Result r, Clock::time_point t0) {
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.time_limit_s));
  Search s(d, o.candidates, cost.isSymmetric());
  s.setOrder(std::move(order));
  s.optimize({});
  r.best_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<int> best = s.order();
  double best_len = s.length();
  std::mt19937_64 rng(o.seed);
  std::vector<int> saved;
  std::int64_t stall = 0;
  const std::int64_t stall_limit = std::max<std::int64_t>(o.restart_after_kicks, 1);
  while (r.kicks < max_kicks && Clock::now() < deadline && d.n >= 5 && !o.termination.stop()) {
    if (stall >= stall_limit) {
      // Escape the basin: several kicks in a row, accepted whatever they cost.
      std::vector<int> touched;
      for (int k = 0; k < o.restart_kicks; ++k) {
        const auto t = s.kick(rng, o.kick_segment);
        touched.insert(touched.end(), t.begin(), t.end());
      }
      s.optimize(touched);
      ++r.kicks;
      stall = 0;
      continue;
    }
    saved = s.order();
    const double saved_len = s.length();
    const std::vector<int> touched = s.kick(rng, o.kick_segment);
    s.optimize(touched);
    ++r.kicks;
    ++stall;
    if (s.length() <= saved_len + kRelativeTolerance * std::fabs(saved_len)) {
      if (s.length() < best_len - kRelativeTolerance * std::fabs(best_len)) {
        best = s.order();
        best_len = s.length();
        stall = 0;
        r.best_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
      }
    } else {
      s.setOrder(saved);
    }
  }
  return finishResult(cost, std::move(r), best, o.start, t0);
}

}  // namespace

AssignmentResult AssignmentSolver::solve(const CostMatrix& cost) {
  const int n = cost.size();
  if (n == 0) throw ModelError("AssignmentSolver: empty cost matrix (n = 0)");
  cost.validate();
  if (n == 1) {
    AssignmentResult r;
    r.status = AssignmentStatus::kOptimal;
    r.succ = {0};
    r.cost = 0.0;
    r.u = {0.0};
    r.v = {0.0};
    return r;
  }
  const FiniteCosts d(cost);
  if (!d.any_finite) {
    AssignmentResult r;
    return r;
  }
  AssignmentResult r = solveAssignment(d);
  if (r.status == AssignmentStatus::kOptimal) {
    double exact = 0.0;
    for (int i = 0; i < n; ++i) exact += cost(i, r.succ[idx(i)]);
    r.cost = exact;
  }
  return r;
}

AtspHeuristic::Result AtspHeuristic::solve(const CostMatrix& cost, const Options& o) {
  const auto t0 = Clock::now();
  checkOptions(cost, o);
  const int n = cost.size();
  Result r;
  const AssignmentResult ap = AssignmentSolver::solve(cost);
  r.ap_bound = ap.cost;
  if (ap.status == AssignmentStatus::kInfeasible) {
    r.status = HeuristicStatus::kInfeasible;
    r.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  r.ap_u = ap.u;
  r.ap_v = ap.v;
  if (n <= 3 || n <= o.exact_max_nodes) {
    const ReferenceResult exact = n <= 3 ? BruteForceTsp::solve(cost, {.start = o.start})
                                         : HeldKarp::solve(cost, {.start = o.start, .max_nodes = n});
    r.patched_length = exact.length;
    if (exact.status == ReferenceStatus::kInfeasible) {
      r.status = HeuristicStatus::kInfeasible;
    } else {
      r.status = HeuristicStatus::kTourFound;
      r.tour = exact.tour;
      r.length = exact.length;
    }
    r.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  const FiniteCosts d(cost);
  const std::vector<int> succ = patchCycles(d, ap.succ);
  std::vector<int> order;
  order.reserve(idx(n));
  for (int v = 0, k = 0; k < n; ++k, v = succ[idx(v)]) order.push_back(v);
  r.patched_length = tourLength(cost, order);
  return runSearch(cost, d, std::move(order), o, o.max_kicks, std::move(r), t0);
}

AtspHeuristic::Result AtspHeuristic::improve(const CostMatrix& cost, const Tour& tour, const Options& o) {
  const auto t0 = Clock::now();
  checkOptions(cost, o);
  if (!isHamiltonianCycle(cost.size(), tour))
    throw ModelError("AtspHeuristic::improve: the tour is not a permutation of 0.." +
                     std::to_string(cost.size() - 1));
  Result r;
  r.patched_length = tourLength(cost, tour);
  if (cost.size() <= 3) return finishResult(cost, std::move(r), tour, o.start, t0);
  const FiniteCosts d(cost);
  return runSearch(cost, d, tour, o, 0, std::move(r), t0);
}

}  // namespace duet::milp::tsp
