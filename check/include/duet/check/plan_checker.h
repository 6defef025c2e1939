// duet — the plan checker behind `duet check`: decides whether a solution is a valid
// plan for its problem, independently of any solver.
//
// Rules (each violation names one; see docs/problem-format.md, "Checking"):
//   [status]             the solution is not "solved" (there is no plan to check)
//   [alternation]        operations are transit, transfer, ..., transfer, transit
//                        (2m+1 of them; none at all only when there are no objects)
//   [object-once]        every object is transferred exactly once
//   [reach]              each object is transferred by an arm that reaches it
//   [space]              no transfer has both arms idle; the paired space allows one
//                        transfer with an idle arm, and only when n is odd
//   [idle-at-home]       an idle arm stays at its home during the whole transfer
//   [path-endpoints]     each path starts where the arm is and ends where the
//                        operation leaves it (core::armEndpoints), within position_tol
//   [timing]             waypoint times start at 0 and never decrease; no jump (two
//                        waypoints at the same time at different positions)
//   [cost]               recorded operation costs and total equal the recomputed
//                        ones (paper Eq. 4, arc lengths of the paths) within cost_rel_tol
//   [arm-collision]      picker: the arm discs never come closer than the sum of their
//                        radii (touching is allowed); kuka: ArmCollisionWorld::pairFree
//                        (links and held boxes of both arms at common times)
//   [obstacle-collision] picker: no arm disc ever overlaps an obstacle polygon; kuka:
//                        ArmCollisionWorld::armFree (table, blocks, self, held box)
//   [joint-limits]       kuka: every waypoint within the iiwa joint limits
//
// Asynchronous schedules (core::Schedule, when the solution has one; the rules above
// still check its operations as a synchronous plan, so its paths are valid ones):
//   [schedule-shape]     one non-empty scheduled path per operation and arm
//   [schedule-timing]    times >= 0, never decreasing within an arm's timeline (an
//                        operation starts no earlier than the previous one ended), no jumps
//   [schedule-path]      each scheduled path runs along the operation's path: from its
//                        first to its last waypoint through every vertex in order, every
//                        scheduled waypoint on the segment being run (position_tol), never
//                        going back (extra waypoints and waits allowed)
//   [dwell]              an arm rests at least Timing::dwell seconds before each transfer
//                        in which it carries an object (the pick) and after it (the drop)
//   [velocity]           every scheduled piece within the arm's speed limits
//                        (core::armMotionTime: picker max_speed, Kuka joint_speed)
//   [arm-collision]      over the whole timelines (each arm resting where it is between
//                        its operations and after its last): picker exactly (closest
//                        approach on every piece between the merged breakpoints); kuka by
//                        pairFree at the breakpoints and every joint_step radians, each arm
//                        with the box of the object it carries, also while it rests at
//                        that object's pick or drop
//   [obstacle-collision] picker: every scheduled segment against the obstacle polygons
//   [joint-limits]       kuka: every scheduled waypoint
// A valid schedule's duration (core::Schedule::duration) is reported as a note.
//
// Kuka plans (scene/kuka_scene.h for the arm model): [path-endpoints] compares joints:
// a path starts with the joints the previous operation ended with (the home joints
// before the first), and where the arm must be at home its joints equal the home joints
// (joint_tol); where it must be at an object's start or goal the tool frame (forward
// kinematics) is the top-down grasp frame of the object there (tool point at the top
// face's centre within grasp_position_tol, orientation within grasp_angle_tol);
// [idle-at-home]: every waypoint of an idle arm has the home joints. Collisions are
// tested on samples: the union of both paths' waypoint times and, between them, steps
// of at most joint_step radians in every joint (linear interpolation in joint space),
// each arm with the box of the object it carries in a transfer. Objects resting on the
// table are not obstacles (the grasps are top-down; geometry/arm_collision.h).
//
// Collisions are decided exactly: the two paths are cut at the union of their waypoint
// times; on every piece both centres move linearly, and the minimum distance over the
// piece is the minimum of a quadratic in t (geometry/closest_approach.h). An arm stays
// at its last waypoint until the later arm's path ends. Against obstacles, each path
// segment is tested by the exact segment-polygon distance. No sampling. Carried
// objects are assumed to lie under the arm disc and are not tested separately.
// Complexity O(total waypoints * (1 + obstacle vertices)).
#pragma once

#include <string>
#include <vector>

#include "duet/core/model.h"
#include "duet/core/solution.h"

namespace duet::check {

struct Violation {
  std::string rule;     ///< e.g. "arm-collision" (printed as [arm-collision])
  int operation = -1;   ///< operation index, -1 for the plan as a whole
  std::string message;  ///< human-readable detail, names arms / objects / values
};

struct CheckOptions {
  double cost_rel_tol = 1e-9;   ///< relative tolerance on costs (plus 1e-12 absolute)
  double position_tol = 1e-9;   ///< metres: endpoint and idle-at-home comparisons (picker); jumps
  double clearance_tol = 1e-9;  ///< metres: allowed penetration before a collision counts (picker)
  double joint_tol = 1e-9;            ///< kuka, radians: home joints, idle arms, joints carried between operations
  double grasp_position_tol = 1e-3;   ///< kuka, metres: tool point to the object's grasp point
  double grasp_angle_tol = 1e-2;      ///< kuka, radians: tool frame to the top-down grasp frame
  double joint_step = 0.01;           ///< kuka, radians: largest joint change between collision samples
};

struct CheckReport {
  std::vector<Violation> violations;
  /// Remarks that do not make the plan invalid, e.g. a solution file whose recorded
  /// problem digest is not the digest of the problem it is checked against.
  std::vector<std::string> notes;
  bool valid() const { return violations.empty(); }
};

/// Check `solution` against `problem` under all rules above.
CheckReport checkSolution(const core::Problem& problem, const core::Solution& solution,
                          const CheckOptions& options = {});

}  // namespace duet::check
