#pragma once
// One synchronous operation of the two-disc picker: each disc takes its own
// shortest path among the obstacles (geometry/free_space.h, for its radius),
// then the two are coordinated in time along those paths
// (two_disc_coordination.h). The arc lengths, and so each arm's Eq. 4 cost,
// are those of the shortest paths; waiting only lengthens the duration.
// An arm that stays (start == goal) gets a single-point path.
//
// This is the building block of the picker MotionOracle: an
// oracle's estimate is max(L0, L1) of the two shortest paths (a lower bound on
// the operation's cost), its plan is this function's result.
// Complexity: two shortest-path queries plus one coordination.
#include "duet/base/enum_names.h"
#include "duet/geometry/free_space.h"
#include "duet/planners/two_disc_coordination.h"

#include <array>

namespace duet::planners {

/// Outcome (append only).
enum class DiscPairStatus {
  kFound,       ///< both paths and a verified schedule
  kNoPath,      ///< an arm has no shortest path (see path_status)
  kNoSchedule,  ///< both paths exist but no schedule along them (see coordination.reason)
  kStopped,     ///< the termination condition stopped the coordination (undecided)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(DiscPairStatus) {
  return duet::EnumNames<DiscPairStatus, 4>{{{DiscPairStatus::kFound, "found"}, {DiscPairStatus::kNoPath, "no_path"}, {DiscPairStatus::kNoSchedule, "no_schedule"}, {DiscPairStatus::kStopped, "stopped"}}};
}

struct DiscPairMotion {
  DiscPairStatus status = DiscPairStatus::kNoPath;
  /// Per arm: the shortest-path query (status, waypoints, length in metres).
  std::array<geometry::DiscPath, 2> paths;
  /// The coordination (timed waypoints, duration); meaningful when both paths exist.
  CoordinationResult coordination;
};

/// Plans the operation. `planner` caches one free space per radius and must outlive
/// the call only. Throws on bad input (non-finite points, negative radii).
DiscPairMotion planDiscPairMotion(geometry::DiscPathPlanner& planner, const std::array<Point2, 2>& starts,
                                  const std::array<Point2, 2>& goals, const std::array<double, 2>& radii,
                                  const TwoDiscCoordinator& coordinator);
/// The same, passing `term` to the coordination (TwoDiscCoordinator::solve) and checking
/// it between the two shortest-path queries: kStopped when it says stop.
DiscPairMotion planDiscPairMotion(geometry::DiscPathPlanner& planner, const std::array<Point2, 2>& starts,
                                  const std::array<Point2, 2>& goals, const std::array<double, 2>& radii,
                                  const TwoDiscCoordinator& coordinator, const duet::Termination& term);

}  // namespace duet::planners
