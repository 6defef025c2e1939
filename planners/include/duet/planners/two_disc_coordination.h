#pragma once
// Time coordination of two discs along fixed paths (the picker domain's
// synchronous operations, paper Eq. 4: waiting costs no arc length).
//
// Input: two polylines P_0, P_1 in the plane (metres), each parametrised by arc
// length s_a in [0, L_a] (a single point is a path with L_a = 0: an arm that
// stays), and the disc radii r_0, r_1. Let d = r_0 + r_1.
//
// A schedule is a pair of monotone non-decreasing progress functions s_0(t),
// s_1(t) with s_a(0) = 0, s_a(T) = L_a and |ds_a/dt| <= v (v = max_speed, the
// same for both arms), such that |P_0(s_0(t)) - P_1(s_1(t))| >= d for all t.
// The arms move along their own paths only, so the arc lengths (and the Eq. 4
// cost) stay L_0 and L_1; we minimise the duration T >= max(L_0, L_1) / v.
//
// Coordination diagram. The schedule is a monotone curve in the rectangle
// [0, L_0] x [0, L_1] from (0, 0) to (L_0, L_1), and its duration is its
// L-infinity length over v (the faster-moving arm runs at full speed). The
// obstacle region is  X = {(s_0, s_1) : |P_0(s_0) - P_1(s_1)| < d}. For segment i
// of P_0 (start A, unit direction u, length l) and segment j of P_1 (start B,
// unit direction w, length m), with local coordinates a = s_0 - sigma_i in
// [0, l], b = s_1 - tau_j in [0, m] and c = A - B:
//
//   |c + u a - w b|^2 - d^2 < 0
//   <=>  q(a, b) = a^2 - 2 (u.w) a b + b^2 + 2 (c.u) a - 2 (c.w) b + |c|^2 - d^2 < 0,
//
// a conic whose quadratic part [[1, -u.w], [-u.w, 1]] is positive semidefinite
// (determinant 1 - (u.w)^2 >= 0): an elliptic disc (a strip when the segments
// are parallel), so X restricted to each cell is convex. CollisionConic holds
// the exact coefficients; restricted to a straight diagram segment q is a 1-D
// convex quadratic, whose minimum decides exactly whether that diagram
// segment touches X.
//
// Search. A grid over the diagram whose lines are the multiples of grid_step
// and every path breakpoint (so each grid cell lies in one segment pair, where
// both discs move linearly). Nodes are joined by the three monotone moves
// (+s_0, +s_1, both); a move is allowed iff its exact conic minimum keeps
// separation >= d + separation_margin; its cost is its L-infinity length.
// Dynamic programming over the DAG gives the shortest grid schedule (exact
// L-infinity distances on a uniform grid); greedy shortcutting then replaces
// runs of moves by straight diagram segments that stay free (never longer, by
// the triangle inequality). If no grid path exists the grid is refined
// (grid_step / 4, up to `refinements` times) before reporting kNoSchedule.
// The search is resolution-complete, not complete: a free corridor of the
// diagram thinner than the grid may be missed.
//
// Verification. The timed paths are piecewise linear in time; over each common
// time interval both discs move linearly, and the exact minimum distance of
// two linearly moving points (closest approach, a 1-D quadratic) is compared
// with d, with no tolerance. A schedule that fails it is not returned
// (kNoSchedule, reason kVerificationFailed).
//
// Complexity: O(N_0 N_1) moves for N_a = L_a / grid_step + (#breakpoints) grid
// lines (capped by max_grid_nodes, the step grows if needed), plus O(K^2 * P)
// for shortcutting a K-vertex grid path with P breakpoints per diagram segment.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "duet/base/enum_names.h"
#include "duet/base/error.h"

namespace duet {
class Termination;  // duet/base/termination.h
}  // namespace duet

namespace duet::planners {

using Point2 = Eigen::Vector2d;

/// One timed waypoint [t, x, y]: time in seconds, position in metres.
struct TimedPoint {
  double t = 0.0;
  Point2 p = Point2::Zero();
};
/// Piecewise-linear motion through the waypoints (times non-decreasing); before the
/// first and after the last waypoint the disc rests there.
using TimedPath = std::vector<TimedPoint>;

/// Misuse or bad input (empty path, non-finite point, negative radius, bad option).
class CoordinationError : public duet::InputError {
 public:
  using duet::InputError::InputError;
};

struct CoordinationOptions {
  /// Speed limit of each arm along its path, metres per second (> 0).
  double max_speed = 1.0;
  /// Spacing of the diagram grid, metres of arc length (> 0).
  double grid_step = 0.005;
  /// Upper bound on grid nodes; the step is enlarged to respect it (>= 4).
  std::size_t max_grid_nodes = 4'000'000;
  /// Retries with a four times finer grid when no grid schedule exists (>= 0).
  int refinements = 1;
  /// The search keeps centres >= r0 + r1 + separation_margin apart (metres, >= 0), so that
  /// the verification (>= r0 + r1 exactly) passes despite rounding.
  double separation_margin = 1e-9;
  /// Replace runs of grid moves by straight free diagram segments.
  bool shortcut = true;
};

/// Outcome (append only).
enum class CoordinationStatus { kFound, kNoSchedule };
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(CoordinationStatus) {
  return duet::EnumNames<CoordinationStatus, 2>{{{CoordinationStatus::kFound, "found"}, {CoordinationStatus::kNoSchedule, "no_schedule"}}};
}
/// Why no schedule was returned (append only).
enum class NoScheduleReason {
  kNone,                ///< status is kFound
  kStartsTooClose,      ///< the discs overlap at the paths' starts
  kGoalsTooClose,       ///< the discs overlap at the paths' ends
  kBlocked,             ///< no monotone collision-free curve found in the diagram
  kVerificationFailed,  ///< a schedule was found but failed the exact check (a bug guard)
  kStopped,             ///< the termination condition stopped the search (undecided)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(NoScheduleReason) {
  return duet::EnumNames<NoScheduleReason, 6>{{{NoScheduleReason::kNone, "none"}, {NoScheduleReason::kStartsTooClose, "starts_too_close"}, {NoScheduleReason::kGoalsTooClose, "goals_too_close"}, {NoScheduleReason::kBlocked, "blocked"}, {NoScheduleReason::kVerificationFailed, "verification_failed"}, {NoScheduleReason::kStopped, "stopped"}}};
}

struct CoordinationResult {
  CoordinationStatus status = CoordinationStatus::kNoSchedule;
  NoScheduleReason reason = NoScheduleReason::kBlocked;
  /// Duration T of the schedule, seconds (0 unless kFound).
  double duration = 0.0;
  /// Timed waypoints per arm, same time stamps for both, from t = 0 to t = T.
  std::array<TimedPath, 2> paths;
  /// The schedule's vertices in the diagram, (s_0, s_1) in metres.
  std::vector<Eigen::Vector2d> diagram_path;
  /// Arc lengths L_0, L_1 of the input paths, metres.
  std::array<double, 2> lengths{0.0, 0.0};
  /// Minimum centre distance over the schedule by the exact check, metres.
  double min_separation = 0.0;
  /// Grid nodes of the last search (diagnostics).
  std::size_t grid_nodes = 0;
};

/// Exact coefficients of the collision conic of one segment pair (see the header):
/// q(a, b) = qaa a^2 + 2 qab a b + qbb b^2 + 2 qa a + 2 qb b + q0, colliding iff q < 0,
/// on the cell a in [0, len_a], b in [0, len_b].
struct CollisionConic {
  double qaa = 0.0, qab = 0.0, qbb = 0.0, qa = 0.0, qb = 0.0, q0 = 0.0;
  double len_a = 0.0, len_b = 0.0;
  double operator()(double a, double b) const {
    return qaa * a * a + 2.0 * qab * a * b + qbb * b * b + 2.0 * qa * a + 2.0 * qb * b + q0;
  }
  /// Exact minimum of q over the straight segment from (a0, b0) to (a1, b1).
  double minOnSegment(double a0, double b0, double a1, double b1) const;
  /// Exact minimum of q over the whole cell (convex quadratic on a rectangle).
  double minOnCell() const;
};

/// The coordination diagram of two polylines for a required separation.
/// Keeps copies of the paths (consecutive duplicate points removed).
class CoordinationDiagram {
 public:
  CoordinationDiagram(const std::vector<Point2>& path0, const std::vector<Point2>& path1, double separation);

  double length(int arm) const { return arms_[arm].total; }
  double separation() const { return separation_; }
  /// Position of arm's disc centre at arc length s (clamped to [0, L]).
  Point2 position(int arm, double s) const;
  /// Arc lengths of the path's interior vertices (breakpoints), increasing.
  const std::vector<double>& breakpoints(int arm) const { return arms_[arm].offsets; }
  /// Index of the segment containing arc length s (the one starting at s at a breakpoint).
  std::size_t segmentAt(int arm, double s) const;
  std::size_t segmentCount(int arm) const { return arms_[arm].starts.size(); }
  const CollisionConic& conic(std::size_t i, std::size_t j) const { return conics_[i * arms_[1].starts.size() + j]; }
  /// True iff the segment pair's cell meets no collision (conic minimum >= 0).
  bool cellFree(std::size_t i, std::size_t j) const { return cell_free_[i * arms_[1].starts.size() + j] != 0; }

  /// |P0(s0) - P1(s1)| >= separation.
  bool isFree(const Eigen::Vector2d& s) const;
  /// The straight diagram segment from `from` to `to` stays free (split at breakpoints,
  /// exact conic minimum per piece). Requires from <= to componentwise.
  bool isSegmentFree(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;

 private:
  struct Arm {
    std::vector<Point2> starts;      // segment start points (one pseudo-segment for a point path)
    std::vector<Point2> directions;  // unit directions (zero for a point path)
    std::vector<double> lengths;     // segment lengths
    std::vector<double> offsets;     // arc length at each segment start (offsets[0] = 0)
    double total = 0.0;
  };
  bool pieceFree(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;

  std::array<Arm, 2> arms_;
  double separation_;
  std::vector<CollisionConic> conics_;
  std::vector<char> cell_free_;
};

/// Minimum centre distance between two timed piecewise-linear motions over the union of
/// their time spans (each rests at its end points outside its own span), by the exact
/// closest approach of two linearly moving points on every common time interval
/// (geometry::closestApproach, the routine `duet check` uses).
double minSeparation(const TimedPath& a, const TimedPath& b);

/// Finds a minimum-duration schedule (see the header comment).
class TwoDiscCoordinator {
 public:
  explicit TwoDiscCoordinator(CoordinationOptions options = {});
  const CoordinationOptions& options() const { return options_; }

  /// Throws CoordinationError on an empty path, non-finite coordinates or a negative
  /// radius; every algorithmic outcome is a status.
  CoordinationResult solve(const std::array<std::vector<Point2>, 2>& paths, const std::array<double, 2>& radii) const;
  /// The same, polling `term` once per grid row of the search and once per vertex of
  /// the shortcutting; when it says stop the result is kNoSchedule with reason kStopped.
  CoordinationResult solve(const std::array<std::vector<Point2>, 2>& paths, const std::array<double, 2>& radii,
                           const duet::Termination& term) const;

 private:
  CoordinationOptions options_;
};

}  // namespace duet::planners
