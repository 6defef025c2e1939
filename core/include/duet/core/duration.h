// duet — execution time (duration) of plans under the problem's time model
// (docs/problem-format.md, "Time model"; paper Section VIII-C, Fig. 9).
//
// Time model. A picker arm's disc centre moves at most Arm::max_speed (m/s); a Kuka arm's
// joint j turns at most Arm::joint_speed[j] (rad/s, the iiwa14's limits by default).
// Along a straight piece of a path from q_a to q_b (configuration space) an arm needs at
// least
//     picker:  |q_b - q_a| / max_speed
//     kuka:    max_j |q_b,j - q_a,j| / joint_speed[j]
// seconds (armMotionTime). An arm rests Timing::dwell seconds at each pick (before a
// transfer in which it carries an object) and each drop (after it).
//
// Duration of a synchronous plan: its operations run one after the other, and between a
// transit and a transfer (a pick) and after a transfer (a drop) both arms wait for the
// dwell. An operation lasts the time of its recorded coordination run at full speed
// (operationDuration): the two paths are cut at the union of their waypoint times, and
// each piece lasts the larger of the two arms' armMotionTime over it. When neither arm
// waits for the other inside an operation (both paths start together at full speed,
// as straight-line plans do), this is the slower arm's time at full speed,
// max_k armPathTime; it is never less. So
//     synchronousDuration = sum over operations of operationDuration
//                           + 2 * dwell * (number of transfers).
// An asynchronous schedule's duration is Schedule::duration() (its makespan).
//
// Acceleration limits (Arm::max_accel) are part of the file format but not of these
// durations yet: every duration here assumes velocity limits only (a speed may jump).
#pragma once

#include <vector>

#include "duet/core/model.h"
#include "duet/core/solution.h"

namespace duet::core {

/// Least time for arm `arm` to move along the straight piece a -> b (see above), s.
/// a and b have 2 values (picker) or 7 (kuka); ModelError otherwise.
double armMotionTime(const Problem& problem, int arm, const std::vector<double>& a,
                     const std::vector<double>& b);

/// Least time for arm `arm` to run along `path` at full speed, ignoring its recorded
/// times (waits take no time): the sum of armMotionTime over consecutive waypoints.
double armPathTime(const Problem& problem, int arm, const std::vector<Waypoint>& path);

/// The recorded coordination of `op` run at full speed (see above), s.
double operationDuration(const Problem& problem, const Operation& op);

/// Duration of the synchronous plan of `solution` (see above), s. O(total waypoints).
double synchronousDuration(const Problem& problem, const Solution& solution);

}  // namespace duet::core
