#pragma once
// A test configuration space: points in a d-dimensional box among
// closed axis-aligned box obstacles, and a pair of such points that must stay at
// least `separation` apart. Exact tests throughout:
//   stateValid(q)     q inside the bounds (closed) and outside every closed obstacle box;
//   edgeValid(a, b)   both ends valid and the segment misses every closed obstacle box
//                     (slab clipping of the segment against the box);
//   pair tests        minimum distance of the two points, or of the two linearly moving
//                     points over the common interval (minimum of a convex quadratic),
//                     >= separation.
// Used by the unit tests of PRM and dRRT* (tests/planners).
#include <vector>

#include "duet/planners/config_space.h"

namespace duet::planners {

struct AxisBox {
  State lower;
  State upper;
};

class BoxArmSpace : public ArmSpace {
 public:
  /// Throws duet::InputError when the sizes disagree or a box is empty.
  BoxArmSpace(State lower, State upper, std::vector<AxisBox> obstacles);
  int dimension() const override { return static_cast<int>(lower_.size()); }
  std::pair<State, State> bounds() const override { return {lower_, upper_}; }
  bool stateValid(const State& q) const override;
  bool edgeValid(const State& a, const State& b) const override;

 private:
  State lower_, upper_;
  std::vector<AxisBox> obstacles_;
};

/// Minimum over u in [0, 1] of |(a0 + u (b0 - a0)) - (a1 + u (b1 - a1))| (exact
/// minimiser of the quadratic, clamped).
double linearClosestApproach(const State& a0, const State& b0, const State& a1, const State& b1);

class BoxPairSpace : public ArmPairSpace {
 public:
  /// The arm spaces must outlive this object.
  BoxPairSpace(const ArmSpace& arm0, const ArmSpace& arm1, double separation);
  const ArmSpace& arm(int k) const override { return k == 0 ? arm0_ : arm1_; }
  bool pairStateValid(const State& q0, const State& q1) const override;
  bool pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const override;

 private:
  const ArmSpace& arm0_;
  const ArmSpace& arm1_;
  double separation_;
};

}  // namespace duet::planners
