#include "duet/planners/picker_space.h"

#include <stdexcept>
#include <utility>

#include "duet/base/error.h"
#include "duet/geometry/clearance.h"
#include "duet/geometry/closest_approach.h"

namespace duet::planners {
namespace {

geometry::Point2 planar(const State& q) { return {q[0], q[1]}; }

}  // namespace

PickerArmSpace::PickerArmSpace(std::vector<geometry::Polygon> obstacles, double radius, const geometry::Point2& lower,
                               const geometry::Point2& upper, double tolerance)
    : obstacles_(std::move(obstacles)), radius_(radius), lower_(lower), upper_(upper), tolerance_(tolerance) {
  if (!(radius >= 0.0)) throw duet::InputError("PickerArmSpace: radius must be >= 0");
  if (!(tolerance >= 0.0)) throw duet::InputError("PickerArmSpace: tolerance must be >= 0");
  if (!(lower.x() < upper.x() && lower.y() < upper.y())) throw duet::InputError("PickerArmSpace: empty sampling box");
}

bool PickerArmSpace::stateValid(const State& q) const {
  const double c = geometry::pointClearance(obstacles_, planar(q));
  return c > 0.0 && c >= radius_ - tolerance_;
}

bool PickerArmSpace::edgeValid(const State& a, const State& b) const {
  const double c = geometry::segmentClearance(obstacles_, planar(a), planar(b));
  return c > 0.0 && c >= radius_ - tolerance_;
}

PickerPairSpace::PickerPairSpace(const PickerArmSpace& arm0, const PickerArmSpace& arm1) : arm0_(arm0), arm1_(arm1) {}

const ArmSpace& PickerPairSpace::arm(int k) const {
  if (k == 0) return arm0_;
  return arm1_;
}

bool PickerPairSpace::pairStateValid(const State& q0, const State& q1) const {
  return (q0 - q1).norm() >= arm0_.radius() + arm1_.radius();
}

bool PickerPairSpace::pairEdgeValid(const State& a0, const State& b0, const State& a1, const State& b1) const {
  const geometry::LinearMotion m0{planar(a0), planar(b0), 0.0, 1.0};
  const geometry::LinearMotion m1{planar(a1), planar(b1), 0.0, 1.0};
  return geometry::closestApproach(m0, m1).distance >= arm0_.radius() + arm1_.radius();
}

}  // namespace duet::planners
