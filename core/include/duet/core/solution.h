// duet — solutions: what solvers return and what duet.solution/1 files hold.
//
// A Solution is a plan (its transfers) made concrete: for each of its operations
// (transit, transfer, ..., transfer, transit; see plan.h) the timed path of each
// arm, the operation's cost, and the total cost, plus the method, the plan space
// it searched, a status and statistics.
//
// Paths. A path is a list of timed waypoints (t, q): t in seconds from the start of
// the operation (the first waypoint has t = 0, times never decrease), q the arm's
// configuration (the picker domain: the disc centre (x, y) in metres, table
// frame; the Kuka domain: the 7 joint angles in radians). Motion between consecutive waypoints is linear in q and in t. An arm whose
// path ends before the other arm's stays where its path ended until the operation
// ends (at the later of the two last times). An arm that waits repeats its position.
// A path's arc length is the sum of |q_{j+1} - q_j| (Euclidean, configuration space:
// metres for the picker, radians for the Kuka arms).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duet/base/enum_names.h"
#include "duet/core/model.h"
#include "duet/core/plan.h"

namespace duet::core {

/// What a method concluded. Only appended to.
enum class SolveStatus {
  kSolved,      ///< a complete plan is given
  kNoPlan,      ///< the method found no plan (e.g. every candidate failed to plan)
  kTimeLimit,   ///< stopped by the time limit (a result may still carry its best plan so far)
  kInfeasible,  ///< proven: no plan exists in the searched space
  kInterrupted, ///< stopped by the cancel flag (Ctrl-C, a user's cancel)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(SolveStatus) {
  return duet::EnumNames<SolveStatus, 5>{{{SolveStatus::kSolved, "solved"}, {SolveStatus::kNoPlan, "no_plan"}, {SolveStatus::kTimeLimit, "time_limit"}, {SolveStatus::kInfeasible, "infeasible"}, {SolveStatus::kInterrupted, "interrupted"}}};
}
/// "solved", "no_plan", "time_limit", "infeasible", "interrupted".

struct Waypoint {
  double t = 0.0;          ///< seconds from the operation's start
  std::vector<double> q;   ///< configuration; picker: {x, y} in metres; kuka: 7 joint angles, radians
};

/// One arm's part of one operation.
struct ArmMotion {
  int object = kIdle;           ///< transfers: the object carried, or kIdle; transits: kIdle
  std::vector<Waypoint> path;   ///< at least one waypoint
};

struct Operation {
  OperationKind kind = OperationKind::kTransit;
  double cost = 0.0;  ///< as recorded by the method; duet check recomputes it
  std::array<ArmMotion, kNumArms> arms;
};

/// An asynchronous schedule (docs/problem-format.md, "Asynchronous schedules"): each
/// arm's own timeline over the whole plan. arms[k][op] is arm k's path of operation op
/// re-timed: the same geometric path as operations[op].arms[k].path (the same vertices
/// in order, possibly with extra waypoints on its segments and repeated positions where
/// the arm waits), with times t in seconds from the start of the plan (not of the
/// operation). Between the end of operation op and the start of op + 1 the arm rests
/// where op left it (picking or dropping there). The schedule's duration (makespan) is
/// the latest time of either timeline.
struct Schedule {
  std::array<std::vector<std::vector<Waypoint>>, kNumArms> arms;
  /// max over arms of the last waypoint time (0 for an empty schedule).
  double duration() const;
};

struct Solution {
  std::string method;                      ///< e.g. "tom", "milp", "exhaustive", "hand"
  PlanSpace space = PlanSpace::kPaired;    ///< the plan space the method searched
  SolveStatus status = SolveStatus::kSolved;
  std::optional<double> cost;              ///< total cost; absent unless solved
  std::vector<Operation> operations;
  /// Named statistics in insertion order, e.g. {"time_s", 0.01}, {"planner_queries", 12}.
  std::vector<std::pair<std::string, double>> stats;
  /// What a file read says about its origin ("" when the file does not say): the
  /// problem's digest (problemDigest, io.h) and the versionLine() of the duet that
  /// wrote it. formatSolution always writes the digest of the problem it is given and
  /// the running duet's version, whatever these hold.
  std::string problem_sha256;
  std::string duet_version;
  /// The asynchronous schedule of the operations, when the plan has been smoothed
  /// (planners/smoothing.h); absent for a synchronous plan.
  std::optional<Schedule> schedule;
};

/// Arc length of a path: sum of Euclidean distances between consecutive waypoints.
double arcLength(const std::vector<Waypoint>& path);

/// The plan (transfers) of a solution: the arms' objects of its transfer operations.
Plan planOf(const Solution& solution);

/// A picker-domain solution that moves each arm along the straight segment of every
/// operation at `speed` metres per second (both arms start at t = 0; an arm that
/// does not move has the single waypoint (0, position)). Costs are computed with
/// planCost over straightLineLengths. Collisions are not considered: run the
/// checker. Throws ModelError when planDefect(problem, plan, space) reports one.
struct StraightLineOptions {
  double speed = 1.0;  ///< metres per second, > 0
};
Solution straightLineSolution(const Problem& problem, const Plan& plan, PlanSpace space, std::string method,
                              const StraightLineOptions& options = {});

}  // namespace duet::core
