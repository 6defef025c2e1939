// The motion oracle of `duet solve` / `duet compare` until the picker domain's real
// planners are plugged in: the straight-line picker oracle (core/motion_oracle.h) whose
// motions are rejected (MotionStatus::kFailed) when they are not collision-free for the
// problem as given — so that every plan the commands write passes `duet check`.
//
// A straight motion (both arms start at t = 0 and move at unit speed along their
// segments, an arm that arrives first waits there) fails when
//   * the two arm discs come closer than r_0 + r_1 at some time: the paths are cut at
//     the arrival time of the first arm; on each piece both centres move linearly and
//     the least distance is the exact minimum of a quadratic (geometry/closest_approach.h);
//   * an arm disc overlaps an obstacle: dist(segment, polygon) < r (exact).
// These are the checker's own tests ([arm-collision], [obstacle-collision]). With
// zero radii and no obstacles nothing fails and the oracle is the plain straight-line
// one. Estimates stay the straight-line lengths: a lower bound for any planner.
#pragma once

#include <memory>
#include <string>

#include "duet/core/motion_oracle.h"

namespace duet::app {

class CollisionCheckedStraightLineOracle : public core::StraightLineOracle {
 public:
  /// `problem` must outlive the oracle.
  explicit CollisionCheckedStraightLineOracle(const core::Problem& problem);

 protected:
  core::MotionResult computeTransfer(const core::Transfer& t) override;
  core::MotionResult computeTransit(const core::Transfer& from, const core::Transfer& to) override;

 private:
  core::MotionResult checked(core::MotionResult straight, const core::OperationPaths& paths) const;
};

/// The planner names `--planner` accepts. "auto" (the default) is "fast" for a picker
/// problem and "drrt" for a Kuka problem.
///   picker: "fast" (planners::PickerOracle: shortest paths among the obstacles,
///           coordinated in time, dRRT* where the coordination fails), "fast-only"
///           (the same without the dRRT* fallback), "drrt" (dRRT* for every operation,
///           planners/drrt.h) and "straight" (the collision-checked straight-line
///           oracle above).
///   kuka:   "drrt" (planners::KukaOracle: dRRT* over one PRM* per arm, 3 s per
///           query) and "straight" (KukaOracle with joint-space straight segments,
///           colliding motions fail); "fast" and "fast-only" are picker planners.
inline constexpr const char* kPlannerNames[] = {"auto", "fast", "fast-only", "drrt", "straight"};
/// The help text of the commands' --planner option.
inline constexpr const char* kPlannerHelp =
    "Motion planner: auto (fast for picker problems, drrt for kuka) | fast (picker: shortest paths among "
    "obstacles, time-coordinated; dRRT* where that fails) | fast-only (picker: no dRRT* fallback) | drrt "
    "(dRRT* on PRM* roadmaps for every operation, 3 s per query) | straight (straight segments, in joint "
    "space for kuka; colliding motions fail)";

/// The oracle named `planner` for `problem` (which must outlive it). Throws
/// core::InputError (field `what`) for an unknown name, a planner of another domain or
/// a problem the planner cannot take (e.g. invalid obstacle polygons, a Kuka arm in
/// collision at its home).
std::unique_ptr<core::MotionOracle> makeCommandOracle(const core::Problem& problem, const std::string& planner,
                                                      const std::string& what);

}  // namespace duet::app
