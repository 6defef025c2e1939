#pragma once
// The picker domain's configuration spaces: an arm is a disc of
// radius r whose centre moves in the plane among the problem's polygonal obstacles.
//   state valid  clearance(p) >= r - tolerance and > 0 (exact distance to the original
//                obstacles, geometry/clearance.h; no polygonal approximation);
//   edge valid   the segment's clearance >= r - tolerance (exact, same module);
//   pair valid   the two centres >= r0 + r1 apart; on a composite edge (both centres
//                moving linearly over the same interval) the exact closest approach
//                (geometry/closest_approach.h, the test of `duet check`) >= r0 + r1.
// The tolerance (default 1e-10 m) is below the checker's 1e-9 m, so a path accepted
// here passes `duet check`. The sampling box is given by the caller (the oracle uses
// the bounding box of table, homes and obstacles, grown by a margin).
#include <vector>

#include "duet/geometry/polygon.h"
#include "duet/planners/config_space.h"

namespace duet::planners {

class PickerArmSpace : public ArmSpace {
 public:
  /// Throws duet::InputError for a negative radius or an empty box.
  PickerArmSpace(std::vector<geometry::Polygon> obstacles, double radius, const geometry::Point2& lower,
                 const geometry::Point2& upper, double tolerance = 1e-10);
  int dimension() const override { return 2; }
  std::pair<State, State> bounds() const override { return {lower_, upper_}; }
  bool stateValid(const State& q) const override;
  bool edgeValid(const State& a, const State& b) const override;
  double radius() const { return radius_; }

 private:
  std::vector<geometry::Polygon> obstacles_;
  double radius_;
  State lower_, upper_;
  double tolerance_;
};

class PickerPairSpace : public ArmPairSpace {
 public:
  /// The arm spaces must outlive this object.
  PickerPairSpace(const PickerArmSpace& arm0, const PickerArmSpace& arm1);
  const ArmSpace& arm(int k) const override;
  bool pairStateValid(const State& q0, const State& q1) const override;
  bool pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const override;

 private:
  const PickerArmSpace& arm0_;
  const PickerArmSpace& arm1_;
};

}  // namespace duet::planners
