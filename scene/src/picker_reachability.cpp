#include "duet/scene/picker_reachability.h"

#include <memory>
#include <utility>

#include "duet/scene/obstacles.h"

namespace duet::scene {

PickerReachability::PickerReachability(const core::Problem& problem, geometry::FreeSpaceOptions options)
    : arms_(problem.arms), planner_(obstaclePolygons(problem), options) {}

bool PickerReachability::armReaches(int arm, core::Point2 q) {
  const core::Arm& a = arms_.at(static_cast<std::size_t>(arm));
  const geometry::DiscPath path =
      planner_.shortestPath(a.radius, geometry::Point2(a.home.x, a.home.y), geometry::Point2(q.x, q.y));
  return path.status == geometry::PathStatus::kFound;
}

bool PickerReachability::reachable(core::Point2 q) {
  bool any = false;
  for (std::size_t k = 0; k < arms_.size(); ++k) {
    if (!arms_[k].reach.contains(q)) continue;
    any = true;
    if (!armReaches(static_cast<int>(k), q)) return false;
  }
  return any;
}

std::function<bool(const core::Problem&, core::Point2)> pickerReachabilityHook(
    geometry::FreeSpaceOptions options) {
  auto state = std::make_shared<std::unique_ptr<PickerReachability>>();
  return [state, options](const core::Problem& problem, core::Point2 q) {
    if (!*state) *state = std::make_unique<PickerReachability>(problem, options);
    return (*state)->reachable(q);
  };
}

}  // namespace duet::scene
