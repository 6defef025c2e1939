// duet — smoothing (velocity tuning) of synchronous plans: each arm keeps its sequence of
// geometric paths, and the two arms' timelines are re-timed independently so that an arm
// may start its next motion while the other is still finishing (paper Section VI,
// "Smoothing", and Section VIII-C, Fig. 9). The Eq. 4 cost (a function of the paths only)
// is unchanged; the execution time (duration, core/duration.h) can only shrink.
//
// Model. Arm k's whole plan is one path: the concatenation over the operations of its
// paths (zero-length pieces, i.e. the recorded waits, dropped), with a stationary piece
// of Timing::dwell seconds at each pick and drop. Its path parameter tau_k is the time
// the arm needs to get there at full speed (core::armMotionTime per piece), so
// tau_k in [0, T_k]. A schedule is a monotone curve (tau_0(t), tau_1(t)) from (0, 0) to
// (T_0, T_1) with 0 <= d tau_k / dt <= 1 (the velocity limits); a piece of it from
// (a_0, a_1) to (b_0, b_1) takes at least max(b_0 - a_0, b_1 - a_1) seconds, so its
// duration is its length in the L-infinity norm. Dwell pieces make every pick and drop
// happen at rest; each arm keeps its own order of objects (the order of the other arm's
// objects relative to it may change: objects are non-interactive, paper Assumption 3).
// The pairs (tau_0, tau_1) at which the arms collide form the obstacle region of this
// coordination diagram (O'Donnell and Lozano-Perez 1989; the velocity tuning of
// Kant and Zucker 1986); a collision-free schedule is a monotone curve through its free
// part.
//
// Stage 1, coordination diagram. Each axis is cut into ticks (every piece boundary, and
// uniform steps of at most grid_step seconds in between); the schedule moves from a
// node to its right, upper or upper-right neighbour, each move costing the larger of its
// two tick steps. A dynamic program over the nodes (O(N_0 N_1)) finds the shortest such
// schedule, breaking ties towards moving both arms. Greedy shortcuts then replace runs
// of knots by straight segments wherever those are free (a straight monotone segment is
// never longer in the L-infinity norm than any monotone path between its ends). The
// makespan is what is minimised. Last (on the accepted schedule of either stage), every
// interval in which one arm moves slower than full speed becomes "both at full speed,
// then one alone" (or "one alone, then both") where that is free: the duration is
// unchanged and each arm runs at full speed or rests. The rests lie at the knots of
// the path (around collision regions, or where the arms' lag must be restored): not
// provably only where the other arm must pass first.
//   * Picker (discs): a move is allowed iff the two disc centres, moving linearly inside
//     one piece each, stay at least r_0 + r_1 apart over the whole move: the minimum of a
//     quadratic (geometry/closest_approach.h). The collision set of a piece pair in the
//     (tau_0, tau_1) plane is the set where a quadratic form is below (r_0 + r_1)^2 (an
//     ellipse's interior, or a strip for parallel motions); moves are tested exactly only
//     inside the tick rectangles of piece pairs whose segments come within r_0 + r_1
//     (exact segment distance), all others are free. Every move of the result is
//     collision-free exactly; only optimality is bound to the grid (the L-infinity
//     length of a monotone staircase equals that of the straight line it follows, so the
//     loss is at most about one tick per obstacle the schedule slides along).
//   * Kuka: a node (both arms at rest there) is free when the arms keep a clearance of
//     kuka_grid_clearance metres: the link capsules (exactly the arm model's links,
//     geometry/kuka_arm.h) are compared by exact segment-segment distances; where a held
//     box is involved and its circumscribed sphere comes near, ArmCollisionWorld::pairFree
//     decides. Nodes are tested lazily: only on candidate schedules, then the blocked
//     regions they touch (flood fill), and only where the arms' axis-aligned bounding
//     boxes overlap. Ticks are at most kuka_tick_joint radians apart in every joint (on
//     top of kuka_max_ticks uniform steps). Shortcut segments are tested the same way at
//     every kuka_tick_joint radians. The final schedule is then tested like the checker
//     does (pairFree at every joint_step radians, with a clearance of kuka_final_clearance
//     metres where the checker asks for none, as the checker's samples fall elsewhere on
//     the same motions);
//     if that fails the nodes around the failure are blocked and the search repeated.
//
// Stage 2, refinement (Ipopt, planners/src/smoothing_ipopt.cpp). The stage-1 schedule is
// a list of knots n = 0..N with times; every knot interval lies within one piece of each
// arm. Variables: the knots' tau_k,n, the interval durations dt_n, and for each interval
// near a collision (picker) an angle theta_n. Minimise sum_n dt_n subject to
//     0 <= tau_k,n+1 - tau_k,n <= dt_n                (monotone, velocity limits)
//     tau_k,0 = 0, tau_k,N = T_k, tau_k,n within the pieces of its intervals
//     picker:  nu_n . (p_0(tau_0,m) - p_1(tau_1,m)) >= r_0 + r_1 + margin, m = n, n + 1,
//              nu_n = (cos theta_n, sin theta_n)
// The last family says that a line at distance r_0 + r_1 + margin separates the relative
// position's segment over the interval from the origin: exactly the condition that the
// discs stay apart over the whole interval (a segment misses a disc iff such a line
// exists). Kuka: knots whose intervals come near the other arm stay where stage 1 put
// them (no smooth distance function is available), the others move freely. Start: the
// stage-1 schedule. A refined schedule is accepted only when it is shorter and passes the
// same exact (picker) or resolution-bound (Kuka) test as stage 1.
//
// What is exact: picker collisions (both stages, and the final test), the velocity
// limits, the dwells, the order of each arm's objects. What is resolution-bound: the
// optimality of stage 1 (grid_step), and for the Kuka arms the collision test
// (joint_step, as the checker's). Acceleration limits (Arm::max_accel) are not handled:
// smoothSolution throws core::InputError when one is set.
//
// The result is never longer than the synchronous plan run at full speed
// (core::synchronousDuration): that schedule is always a candidate.
#pragma once

#include <string>

#include "duet/base/termination.h"
#include "duet/core/model.h"
#include "duet/core/solution.h"

namespace duet::planners {

struct SmoothingOptions {
  double grid_step = 0.0;             ///< seconds of arm time between ticks; 0: total time / max_ticks
  int max_ticks = 1500;               ///< picker: ticks per arm when grid_step is 0 (> 0)
  int kuka_max_ticks = 400;           ///< kuka: the same (the joint ticks below come on top)
  bool refine = true;                 ///< run stage 2 (Ipopt)
  int refine_max_iterations = 300;    ///< Ipopt iterations
  double margin = 1e-6;               ///< picker, metres: extra separation the refinement keeps (>= 0)
  double kuka_grid_clearance = 0.02;  ///< kuka, metres: clearance of the stage-1 node tests
  double kuka_tick_joint = 0.05;      ///< kuka, radians: largest joint change between ticks
  double joint_step = 0.01;           ///< kuka, radians: the final test's resolution (the checker's)
  double kuka_final_clearance =
      0.002;  ///< kuka, metres: clearance of the final test (the checker asks for 0)
};

/// Only appended to.
enum class SmoothingStatus {
  kSmoothed,     ///< a schedule shorter than the synchronous one
  kUnchanged,    ///< no shorter schedule found; the schedule is the synchronous plan at full speed
  kTimeLimit,    ///< stopped by the termination's deadline; the best schedule so far
  kInterrupted,  ///< stopped by the cancel flag; the best schedule so far
};
const char* smoothingStatusName(
    SmoothingStatus status);  ///< "smoothed", "unchanged", "time_limit", "interrupted"

struct SmoothingResult {
  SmoothingStatus status = SmoothingStatus::kUnchanged;
  /// The input solution with its schedule (Solution::schedule) set to the best schedule
  /// and stats appended: synchronous_duration_s, diagram_duration_s, diagram_time_s,
  /// refined_duration_s, refine_time_s, duration_s, smoothing_time_s.
  core::Solution solution;
  double synchronous_duration = 0.0;  ///< s, core::synchronousDuration
  /// s, max over the arms of T_k (each arm's own full-speed time with its dwells): no
  /// schedule is shorter.
  double lower_bound = 0.0;
  double diagram_duration = 0.0;  ///< s, stage 1 (the synchronous one if stage 1 found nothing shorter)
  double diagram_time_s = 0.0;    ///< s of computation
  std::string diagram_status;     ///< "shorter", "not shorter", "no schedule", "stopped"
  std::size_t diagram_nodes = 0;  ///< nodes of the coordination grid
  long long collision_tests = 0;  ///< stage 1's move (picker) or node (Kuka) tests
  int diagram_rounds = 1;         ///< Kuka: dynamic programs run (lazy collision tests)
  double refined_duration = 0.0;  ///< s, stage 2's schedule (= diagram_duration when not accepted or not run)
  double refine_time_s = 0.0;     ///< s of computation
  double total_time_s = 0.0;      ///< s, the whole of smoothSolution (both stages, tests, output)
  bool refined_accepted = false;  ///< stage 2 found a shorter schedule that passed the test
  std::string refine_status;      ///< Ipopt's status, "not run", or why it was rejected
  double duration() const { return solution.schedule ? solution.schedule->duration() : synchronous_duration; }
};

/// Smooth `solution` (a solved synchronous plan of `problem`, duet.solution/1; any
/// existing schedule is ignored) as described above. Throws core::InputError when the
/// solution has no plan (status without operations), when a path has a configuration of
/// the wrong size, or when an arm has an acceleration limit. The termination is checked
/// in both stages; when it stops, the best schedule so far is returned.
SmoothingResult smoothSolution(const core::Problem& problem, const core::Solution& solution,
                               const SmoothingOptions& options = {}, const duet::Termination& term = {});

}  // namespace duet::planners
