#include "duet/planners/roadmap.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "duet/base/error.h"
#include "duet/base/termination.h"

namespace duet::planners {
namespace {

// (squared distance, index): the order of "nearer", ties by the smaller index.
using Candidate = std::pair<double, int>;

}  // namespace

KdTree::KdTree(std::vector<State> points) : points_(std::move(points)) {
  order_.resize(points_.size());
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(points_.size());
  root_ = build(0, static_cast<int>(points_.size()), 0);
}

int KdTree::build(int lo, int hi, int depth) {
  if (lo >= hi) return -1;
  const State& first = points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(lo)])];
  // Split on the axis of largest spread of this cell's points.
  State mn = first, mx = first;
  for (int i = lo + 1; i < hi; ++i) {
    const State& p = points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    mn = mn.cwiseMin(p);
    mx = mx.cwiseMax(p);
  }
  int axis = depth % static_cast<int>(std::max<Eigen::Index>(1, first.size()));
  if (first.size() > 0) (mx - mn).maxCoeff(&axis);
  const int mid = lo + (hi - lo) / 2;
  std::nth_element(order_.begin() + lo, order_.begin() + mid, order_.begin() + hi, [&](int a, int b) {
    const double va = points_[static_cast<std::size_t>(a)][axis],
                 vb = points_[static_cast<std::size_t>(b)][axis];
    return va < vb || (va == vb && a < b);
  });
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({order_[static_cast<std::size_t>(mid)], axis, -1, -1});
  const int left = build(lo, mid, depth + 1);
  const int right = build(mid + 1, hi, depth + 1);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

std::vector<int> KdTree::nearest(const State& q, int k) const {
  std::vector<int> out;
  if (k <= 0 || root_ < 0) return out;
  std::priority_queue<Candidate> best;  // max-heap: the worst kept candidate on top
  const auto kk = static_cast<std::size_t>(k);
  std::function<void(int)> visit = [&](int n) {
    if (n < 0) return;
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    const State& p = points_[static_cast<std::size_t>(node.point)];
    const Candidate c{(p - q).squaredNorm(), node.point};
    if (best.size() < kk) {
      best.push(c);
    } else if (c < best.top()) {
      best.pop();
      best.push(c);
    }
    const double diff = q[node.axis] - p[node.axis];
    const int near = diff < 0.0 ? node.left : node.right;
    const int far = diff < 0.0 ? node.right : node.left;
    visit(near);
    // The far side can hold a nearer point (or an equally near one with a smaller index).
    if (best.size() < kk || diff * diff <= best.top().first) visit(far);
  };
  visit(root_);
  out.resize(best.size());
  for (std::size_t i = best.size(); i-- > 0;) {
    out[i] = best.top().second;
    best.pop();
  }
  return out;
}

std::vector<int> bruteForceNearest(const std::vector<State>& points, const State& q, int k) {
  std::vector<Candidate> all;
  all.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    all.emplace_back((points[i] - q).squaredNorm(), static_cast<int>(i));
  const auto kk = std::min(all.size(), static_cast<std::size_t>(std::max(0, k)));
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kk), all.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < kk; ++i) out.push_back(all[i].second);
  return out;
}

int Roadmap::addVertex(const State& q, bool valid) {
  states_.push_back(q);
  vertex_valid_.push_back(valid ? 1 : 0);
  arcs_.emplace_back();
  return static_cast<int>(states_.size()) - 1;
}

int Roadmap::addEdge(int u, int v, EdgeStatus status) {
  const int id = static_cast<int>(edge_status_.size());
  if (status == EdgeStatus::kInvalid) ++invalid_edges_;
  const double len = space_->distance(state(u), state(v));
  edge_status_.push_back(status);
  edge_ends_.emplace_back(u, v);
  arcs_[static_cast<std::size_t>(u)].push_back({v, id, len});
  arcs_[static_cast<std::size_t>(v)].push_back({u, id, len});
  return id;
}

bool Roadmap::checkEdge(int edge) {
  EdgeStatus& s = edge_status_[static_cast<std::size_t>(edge)];
  if (s == EdgeStatus::kUnknown) {
    const auto [u, v] = edge_ends_[static_cast<std::size_t>(edge)];
    ++edge_checks_;
    s = vertexValid(u) && vertexValid(v) && space_->edgeValid(state(u), state(v)) ? EdgeStatus::kValid
                                                                                  : EdgeStatus::kInvalid;
    if (s == EdgeStatus::kInvalid) ++invalid_edges_;
  }
  return s == EdgeStatus::kValid;
}

int Roadmap::findEdge(int u, int v) const {
  for (const Arc& a : arcs(u))
    if (a.to == v) return a.edge;
  return -1;
}

void Roadmap::recordEdgeStatus(int edge, EdgeStatus status) {
  EdgeStatus& s = edge_status_[static_cast<std::size_t>(edge)];
  if (s != EdgeStatus::kUnknown || status == EdgeStatus::kUnknown) return;
  s = status;
  if (s == EdgeStatus::kInvalid) ++invalid_edges_;
}

int addPrmVertex(Roadmap& roadmap, const State& q) {
  const int v = roadmap.addVertex(q, true);
  const int n = roadmap.vertexCount();
  const int k = prmStarK(n, roadmap.space().dimension());
  std::vector<Candidate> near;
  near.reserve(static_cast<std::size_t>(n));
  for (int u = 0; u < v; ++u)
    if (roadmap.vertexValid(u)) near.emplace_back((roadmap.state(u) - q).squaredNorm(), u);
  const auto kk = std::min(near.size(), static_cast<std::size_t>(k));
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(kk), near.end());
  for (std::size_t i = 0; i < kk; ++i) roadmap.addEdge(near[i].second, v);
  return v;
}

void Roadmap::validateAllEdges() {
  for (std::size_t e = 0; e < edge_status_.size(); ++e) checkEdge(static_cast<int>(e));
}

int prmStarK(int n, int d) {
  if (n <= 1 || d <= 0) return 1;
  const double k = std::exp(1.0) * (1.0 + 1.0 / d) * std::log(static_cast<double>(n));
  return std::max(1, static_cast<int>(std::ceil(k)));
}

Roadmap buildPrm(const ArmSpace& space, const std::vector<State>& special, const PrmOptions& options) {
  return buildPrm(space, special, options, duet::Termination());
}

Roadmap buildPrm(const ArmSpace& space, const std::vector<State>& special, const PrmOptions& options,
                 const duet::Termination& term) {
  // Polls of the termination condition per phase (a draw, a vertex's neighbours and an
  // edge check each cost a few state checks at most).
  constexpr std::uint32_t kPollEvery = 16;
  if (options.vertices < 0) throw duet::InputError("buildPrm: vertices must be >= 0");
  if (options.max_draw_factor < 1) throw duet::InputError("buildPrm: max_draw_factor must be >= 1");
  if (!options.star && options.k < 1) throw duet::InputError("buildPrm: k must be >= 1");
  const int d = space.dimension();
  Roadmap rm(space);
  std::vector<int> special_ids;
  for (std::size_t i = 0; i < special.size(); ++i) {
    if (special[i].size() != d)
      throw duet::InputError("buildPrm: special state " + std::to_string(i) + " has dimension " +
                             std::to_string(special[i].size()) + ", expected " + std::to_string(d));
    int id = -1;
    for (std::size_t j = 0; j < i && id < 0; ++j)
      if (special[j] == special[i]) id = special_ids[j];
    if (id < 0) id = rm.addVertex(special[i], space.stateValid(special[i]));
    special_ids.push_back(id);
  }
  rm.setSpecial(special_ids);
  core::Xoshiro256 rng(options.seed);
  const long max_draws = static_cast<long>(options.vertices) * options.max_draw_factor;
  int added = 0;
  duet::TerminationPoll sampling(term, kPollEvery);
  for (long draw = 0; draw < max_draws && added < options.vertices; ++draw) {
    if (sampling.stop()) {
      rm.setStopped(true);
      return rm;
    }
    const State q = space.sample(rng);
    if (!space.stateValid(q)) continue;
    rm.addVertex(q, true);
    ++added;
  }
  const int n = rm.vertexCount();
  const int k = options.star ? prmStarK(n, d) : options.k;
  rm.setConnectionK(k);
  std::vector<State> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) points.push_back(rm.state(v));
  // The kd-tree for low dimensions; brute force above 4, where it measured faster
  // (docs/benchmarks.md, "k nearest"). Both give the same neighbours in the same order.
  const bool use_tree = d <= 4;
  const KdTree tree(use_tree ? points : std::vector<State>{});
  // Symmetric k-nearest relation: edge u - v when either is among the other's k nearest.
  std::vector<std::vector<int>> nbrs(static_cast<std::size_t>(n));
  duet::TerminationPoll connecting(term, kPollEvery);
  for (int v = 0; v < n; ++v) {
    if (connecting.stop()) {
      rm.setStopped(true);
      return rm;
    }
    if (!rm.vertexValid(v)) continue;
    const std::vector<int> near =
        use_tree ? tree.nearest(rm.state(v), k + 1) : bruteForceNearest(points, rm.state(v), k + 1);
    for (int u : near) {
      if (u == v || !rm.vertexValid(u)) continue;
      nbrs[static_cast<std::size_t>(std::min(u, v))].push_back(std::max(u, v));
    }
  }
  for (int v = 0; v < n; ++v) {
    auto& list = nbrs[static_cast<std::size_t>(v)];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int u : list) {
      if (connecting.stop()) {
        rm.setStopped(true);
        return rm;
      }
      const int e = rm.addEdge(v, u);
      if (!options.lazy) rm.checkEdge(e);
    }
  }
  return rm;
}

ShortestPathTable dijkstra(const Roadmap& roadmap, int source) {
  const auto n = static_cast<std::size_t>(roadmap.vertexCount());
  ShortestPathTable t;
  t.source = source;
  t.dist.assign(n, kUnreachable);
  t.toward.assign(n, -1);
  if (source < 0 || static_cast<std::size_t>(source) >= n) throw duet::InputError("dijkstra: bad source");
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  t.dist[static_cast<std::size_t>(source)] = 0.0;
  heap.emplace(0.0, source);
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > t.dist[static_cast<std::size_t>(v)]) continue;
    for (const Roadmap::Arc& a : roadmap.arcs(v)) {
      if (roadmap.edgeStatus(a.edge) == EdgeStatus::kInvalid) continue;
      const double nd = d + a.length;
      auto& cur = t.dist[static_cast<std::size_t>(a.to)];
      if (nd < cur) {
        cur = nd;
        t.toward[static_cast<std::size_t>(a.to)] = v;
        heap.emplace(nd, a.to);
      }
    }
  }
  return t;
}

}  // namespace duet::planners
