#pragma once
// Reachability of table poses in the picker domain: can an arm's disc get from its
// home to a pose among the problem's obstacles?
//
// A pose q is reachable by arm k when the shortest-path query of disc k (radius
// Problem::arms[k].radius) from the arm's home to q succeeds in the free space of
// geometry/free_space.h: q is free and lies in the same connected component of the
// (conservatively approximated) free space as the home. This is the same free space
// and the same query the PickerOracle plans with (default FreeSpaceOptions), so a pose
// found reachable here is one the oracle can reach, and one refused here is one it
// cannot. Complexity: the free space of each radius is built once (O(V^2 E)); one
// query is O(V E + V^2).
//
// Used by `duet generate picker` as core::PickerGeneratorOptions::pose_reachable
// (core itself knows no geometry, DESIGN section 2). The obstacles are those of
// scene/obstacles.h.
#include <functional>
#include <vector>

#include "duet/core/model.h"
#include "duet/geometry/free_space.h"

namespace duet::scene {

class PickerReachability {
 public:
  /// Copies the arms and obstacles of `problem` (throws geometry::GeometryError for an
  /// invalid obstacle polygon).
  explicit PickerReachability(const core::Problem& problem, geometry::FreeSpaceOptions options = {});

  /// True when arm `arm` can move from its home to q (ignores the reach region).
  bool armReaches(int arm, core::Point2 q);
  /// True when every arm whose reach region contains q reaches q (armReaches), and
  /// at least one arm's reach region contains q.
  bool reachable(core::Point2 q);

 private:
  std::vector<core::Arm> arms_;
  geometry::DiscPathPlanner planner_;
};

/// A pose_reachable hook for core::generatePicker: builds a PickerReachability from the
/// problem it is first called with (the generator's obstacles are final by then) and
/// answers reachable(q). The hook keeps its state: use one per generated problem.
std::function<bool(const core::Problem&, core::Point2)> pickerReachabilityHook(
    geometry::FreeSpaceOptions options = {});

}  // namespace duet::scene
