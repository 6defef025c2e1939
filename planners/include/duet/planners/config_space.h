#pragma once
// Configuration spaces of one arm and of the two arms together (paper Section VI): the
// interface that PRM (roadmap.h) and dRRT* (drrt.h) are written against, so that the
// same planner serves the planar disc picker and the 7-DOF Kuka arms.
//
// A state is a point of R^d (Eigen::VectorXd of size dimension()). The default
// metric is Euclidean and the default interpolation linear, which is what a planar
// disc or a joint-space arm uses; a space may override both.
//
// One arm (ArmSpace):
//   bounds()            the sampling box [lower, upper] (componentwise)
//   sample(rng)         a state drawn uniformly from the box (not necessarily valid)
//   stateValid(q)       q is collision-free for this arm alone
//   edgeValid(a, b)     the motion a -> b along interpolate() is collision-free. The
//                       picker answers exactly (segment clearance); a space without an
//                       exact test may check states at a resolution (checkedEdge below).
//
// Two arms (ArmPairSpace): pairStateValid(q0, q1) says the arms do not collide with
// each other; pairEdgeValid(a0, b0, a1, b1) says they do not collide while both move
// synchronously, arm k from a_k to b_k, each along its own interpolation, over the
// same time interval at constant (possibly different) speeds: at time fraction
// u in [0, 1] the arms are at interpolate(a_k, b_k, u). An arm that stays has
// a_k == b_k. The picker decides this exactly (closest approach of two linearly
// moving disc centres, the test of `duet check`).
//
// Implementations must be deterministic and, for the planners' sake, cheap to call
// many times; they are called from one thread.
#include <Eigen/Core>

#include <memory>
#include <utility>

#include "duet/core/random.h"

namespace duet::planners {

using State = Eigen::VectorXd;

class ArmSpace {
 public:
  virtual ~ArmSpace() = default;
  virtual int dimension() const = 0;
  /// Sampling box: lower and upper corner.
  virtual std::pair<State, State> bounds() const = 0;
  /// Uniform sample of the bounds box (components drawn in order, one uniform each).
  virtual State sample(core::Xoshiro256& rng) const;
  /// Distance between states (default Euclidean).
  virtual double distance(const State& a, const State& b) const { return (a - b).norm(); }
  /// State at fraction u in [0, 1] of the motion a -> b (default linear).
  virtual State interpolate(const State& a, const State& b, double u) const { return a + u * (b - a); }
  virtual bool stateValid(const State& q) const = 0;
  virtual bool edgeValid(const State& a, const State& b) const = 0;
};

class ArmPairSpace {
 public:
  virtual ~ArmPairSpace() = default;
  virtual const ArmSpace& arm(int k) const = 0;
  virtual bool pairStateValid(const State& q0, const State& q1) const = 0;
  virtual bool pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const = 0;
};

/// Edge validity by resolution: states at spacing <= `resolution` (space distance)
/// along a -> b, endpoints included, all pass stateValid. For spaces with no exact test.
bool checkedEdge(const ArmSpace& space, const State& a, const State& b, double resolution);

}  // namespace duet::planners
