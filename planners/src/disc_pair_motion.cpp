#include "duet/planners/disc_pair_motion.h"

#include "duet/base/termination.h"

namespace duet::planners {

DiscPairMotion planDiscPairMotion(geometry::DiscPathPlanner& planner, const std::array<Point2, 2>& starts,
                                  const std::array<Point2, 2>& goals, const std::array<double, 2>& radii,
                                  const TwoDiscCoordinator& coordinator) {
  return planDiscPairMotion(planner, starts, goals, radii, coordinator, duet::Termination());
}

DiscPairMotion planDiscPairMotion(geometry::DiscPathPlanner& planner, const std::array<Point2, 2>& starts,
                                  const std::array<Point2, 2>& goals, const std::array<double, 2>& radii,
                                  const TwoDiscCoordinator& coordinator, const duet::Termination& term) {
  DiscPairMotion out;
  for (int a = 0; a < 2; ++a) {
    if (term.stop()) {
      out.status = DiscPairStatus::kStopped;
      return out;
    }
    out.paths[a] = planner.shortestPath(radii[a], starts[a], goals[a]);
    if (out.paths[a].status != geometry::PathStatus::kFound) {
      out.status = DiscPairStatus::kNoPath;
      return out;
    }
  }
  out.coordination = coordinator.solve({out.paths[0].waypoints, out.paths[1].waypoints}, radii, term);
  out.status = out.coordination.status == CoordinationStatus::kFound      ? DiscPairStatus::kFound
               : out.coordination.reason == NoScheduleReason::kStopped ? DiscPairStatus::kStopped
                                                                        : DiscPairStatus::kNoSchedule;
  return out;
}

}  // namespace duet::planners
