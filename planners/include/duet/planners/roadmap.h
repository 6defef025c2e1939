#pragma once
// PRM / PRM* roadmaps of one arm and their shortest-path tables.
//
// Construction (buildPrm). The special states (homes, every object's start and goal)
// become the first vertices, in the order given (equal states share one vertex;
// invalid ones are kept as isolated vertices, so a query that needs them fails
// cleanly). Then states are drawn from the space's sampler with a seeded Xoshiro256
// until `vertices` valid random states are found (invalid draws are discarded; at
// most `vertices * max_draw_factor` draws). Every vertex is joined to its k nearest
// vertices (a kd-tree of our own, KdTree below, for d <= 4; brute force above, which
// measured faster at d = 7; the neighbour relation is made symmetric), where for PRM*
//
//     k = ceil( e (1 + 1/d) ln n ),     n = number of vertices, d = dimension,
//
// the connection rule of Karaman and Frazzoli that keeps the roadmap asymptotically
// optimal; plain PRM uses a fixed k. Edges are weighted by the space's distance.
//
// Lazy edge checking. With `lazy` the edges are not checked during construction:
// an edge's status is kUnknown until a planner needs it (checkEdge), which calls
// the space's edgeValid once and caches the answer. validateAllEdges() checks them
// all (for spaces where that is cheap). Shortest paths use every edge not known to be
// invalid, so their lengths are lower bounds on the lengths over valid edges only.
//
// Shortest-path tables (dijkstra). From one source vertex: the distance of every
// vertex and the next vertex on a shortest path back toward the source; the
// planners use tables from the target's vertices as heuristics (drrt.h).
//
// Determinism: the same space, special states and options (seed) give the same
// roadmap on the same build. Complexity: O(n log n) kd-tree build, O(n k log n)
// expected neighbour queries, O(m log n) per Dijkstra for m edges.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "duet/planners/config_space.h"

namespace duet {
class Termination;  // duet/base/termination.h
}  // namespace duet

namespace duet::planners {

/// Static kd-tree over points of R^d (Euclidean metric).
class KdTree {
 public:
  explicit KdTree(std::vector<State> points);
  /// Indices of the k nearest points to q (fewer if there are fewer points), nearest
  /// first; ties broken by the smaller index.
  std::vector<int> nearest(const State& q, int k) const;
  std::size_t size() const { return points_.size(); }

 private:
  int build(int lo, int hi, int depth);
  struct Node {
    int point = -1;
    int axis = 0;
    int left = -1, right = -1;
  };
  std::vector<State> points_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

/// k nearest by brute force (reference for tests and benchmarks), same order as KdTree.
std::vector<int> bruteForceNearest(const std::vector<State>& points, const State& q, int k);

enum class EdgeStatus : std::uint8_t { kUnknown, kValid, kInvalid };

struct PrmOptions {
  int vertices = 1000;       ///< valid random vertices to add (>= 0)
  int max_draw_factor = 50;  ///< at most vertices * max_draw_factor draws
  bool star = true;          ///< PRM*: k from the formula above; otherwise `k`
  int k = 10;                ///< neighbours per vertex for plain PRM (>= 1)
  bool lazy = true;          ///< check edges on first use only
  std::uint64_t seed = 1;
};

class Roadmap {
 public:
  struct Arc {
    int to = -1;
    int edge = -1;  ///< undirected edge id
    double length = 0.0;
  };
  /// An empty roadmap over `space` (which must outlive it).
  explicit Roadmap(const ArmSpace& space) : space_(&space) {}

  const ArmSpace& space() const { return *space_; }
  int vertexCount() const { return static_cast<int>(states_.size()); }
  std::size_t edgeCount() const { return edge_status_.size(); }
  const State& state(int v) const { return states_[static_cast<std::size_t>(v)]; }
  bool vertexValid(int v) const { return vertex_valid_[static_cast<std::size_t>(v)] != 0; }
  const std::vector<Arc>& arcs(int v) const { return arcs_[static_cast<std::size_t>(v)]; }
  EdgeStatus edgeStatus(int edge) const { return edge_status_[static_cast<std::size_t>(edge)]; }
  /// Checks the edge with the space on first call (lazy), cached afterwards.
  bool checkEdge(int edge);
  void validateAllEdges();
  /// Edge checks made so far (diagnostics).
  std::size_t edgeChecks() const { return edge_checks_; }
  /// Edges found invalid so far.
  std::size_t invalidEdges() const { return invalid_edges_; }
  /// Vertex of the i-th special state given to buildPrm.
  int specialVertex(std::size_t i) const { return special_[i]; }
  std::size_t specialCount() const { return special_.size(); }
  /// Neighbour count k used by the construction.
  int connectionK() const { return k_; }

  /// Building blocks (buildPrm uses them; tests build hand-made roadmaps with them).
  int addVertex(const State& q, bool valid);
  /// Undirected edge u - v with the space's distance as length; returns its id.
  int addEdge(int u, int v, EdgeStatus status = EdgeStatus::kUnknown);
  /// The roadmap edge u - v, or -1.
  int findEdge(int u, int v) const;
  void setSpecial(std::vector<int> special) { special_ = std::move(special); }
  void setConnectionK(int k) { k_ = k; }
  /// Records the status of an edge checked elsewhere (a copy of this roadmap); only an
  /// unknown status changes.
  void recordEdgeStatus(int edge, EdgeStatus status);
  /// The construction was cut short by its termination condition (buildPrm with a
  /// Termination): fewer vertices than asked for and / or not every k-nearest edge.
  bool stopped() const { return stopped_; }
  void setStopped(bool stopped) { stopped_ = stopped; }

 private:
  const ArmSpace* space_;
  std::vector<State> states_;
  std::vector<char> vertex_valid_;
  std::vector<std::vector<Arc>> arcs_;
  std::vector<EdgeStatus> edge_status_;
  std::vector<std::pair<int, int>> edge_ends_;
  std::vector<int> special_;
  std::size_t edge_checks_ = 0;
  std::size_t invalid_edges_ = 0;
  int k_ = 0;
  bool stopped_ = false;
};

/// k of PRM* for n vertices in dimension d: ceil(e (1 + 1/d) ln n), at least 1.
int prmStarK(int n, int d);

/// Builds the roadmap (see the header comment). Throws duet::InputError on bad
/// options or a special state of the wrong dimension.
Roadmap buildPrm(const ArmSpace& space, const std::vector<State>& special, const PrmOptions& options);
/// The same, polling `term` while sampling (every 16 draws), while finding neighbours
/// (every 16 vertices) and while adding (and, not lazy, checking) edges (every 16). When
/// it says stop, returns the roadmap built so far with stopped() true: the special
/// vertices and the random vertices drawn until then, and only the edges added before
/// the stop (none when it stopped while sampling). Callers should not keep such a roadmap
/// as if complete.
Roadmap buildPrm(const ArmSpace& space, const std::vector<State>& special, const PrmOptions& options,
                 const duet::Termination& term);

/// Densification: adds q (valid for the arm) as a vertex joined, with lazy (unknown)
/// edges, to its k nearest valid vertices, k = prmStarK(n, d) for the new vertex count n
/// (PRM*: as n grows the ball holding the k nearest shrinks like (log n / n)^(1/d)).
/// Brute-force neighbours, O(n d). Returns the new vertex.
int addPrmVertex(Roadmap& roadmap, const State& q);

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

/// Single-source shortest paths over the edges not known to be invalid.
struct ShortestPathTable {
  int source = -1;
  std::vector<double> dist;  ///< kUnreachable when not connected
  std::vector<int> toward;   ///< next vertex on a shortest path toward source (-1 at source / unreachable)
};
ShortestPathTable dijkstra(const Roadmap& roadmap, int source);

}  // namespace duet::planners
