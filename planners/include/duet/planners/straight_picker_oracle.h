// The collision-checked straight-line picker oracle (`--planner straight` on a picker
// problem): core's StraightLineOracle (core/motion_oracle.h: both arms start at t = 0
// and move at unit speed along straight segments, an arm that arrives first waits)
// whose motions are rejected (MotionStatus::kFailed) when they are not collision-free
// for the problem as given, so that every plan it yields passes the plan checker.
//
// A straight motion fails when
//   * the two arm discs come closer than r_0 + r_1 at some time: the paths are cut at
//     the arrival time of the first arm; on each piece both centres move linearly and
//     the least distance is the exact minimum of a quadratic (geometry/closest_approach.h);
//   * an arm disc overlaps an obstacle: dist(segment, polygon) < r (exact), or the
//     segment touches the polygon.
// These are the checker's own tests ([arm-collision], [obstacle-collision]). With zero
// radii and no obstacles nothing fails and the oracle is the plain straight-line one.
// Estimates stay the straight-line lengths: a lower bound for any planner.
#pragma once

#include "duet/core/motion_oracle.h"

namespace duet::planners {

class StraightPickerOracle : public core::StraightLineOracle {
 public:
  /// `problem` (a picker problem) must outlive the oracle.
  explicit StraightPickerOracle(const core::Problem& problem);

 protected:
  core::MotionResult computeTransfer(const core::Transfer& t) override;
  core::MotionResult computeTransit(const core::Transfer& from, const core::Transfer& to) override;

 private:
  core::MotionResult checked(core::MotionResult straight, const core::OperationPaths& paths) const;
};

}  // namespace duet::planners
