#include "duet/core/model.h"

#include <cmath>
#include <string>

#include "duet/core/errors.h"

namespace duet::core {

InputError::InputError(std::string file, std::string pointer, std::string what, std::string value)
    : duet::InputError(file + (pointer.empty() ? std::string() : ": " + pointer) + ": " + what +
                         (value.empty() ? std::string() : " (value " + value + ")")),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      reason_(std::move(what)),
      value_(std::move(value)) {}

double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

double kukaJointLimit(int j) {
  if (j < 0 || j >= kKukaJoints) throw ModelError("kukaJointLimit: joint index " + std::to_string(j) + " out of range 0..6");
  return kKukaJointLimitsDeg[static_cast<std::size_t>(j)] * (3.14159265358979323846 / 180.0);
}

std::array<double, 7> Arm::kukaDefaultJointSpeeds() {
  std::array<double, 7> v{};
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = kKukaJointSpeedLimitsDeg[j] * (3.14159265358979323846 / 180.0);
  return v;
}

double cuboidFootprintRadius(const std::array<double, 3>& size) {
  return 0.5 * std::sqrt(size[0] * size[0] + size[1] * size[1]);
}

bool footprintsOverlap(Point2 a, double ra, Point2 b, double rb) {
  const double dx = a.x - b.x, dy = a.y - b.y, rr = ra + rb;
  return dx * dx + dy * dy < rr * rr;
}

Point3 kukaGraspPoint(const Pose& pose, const std::array<double, 3>& size) {
  return {pose.x, pose.y, pose.z + size[2]};
}

int Problem::objectIndex(const std::string& name) const {
  for (int i = 0; i < numObjects(); ++i) {
    if (objects[static_cast<std::size_t>(i)].name == name) return i;
  }
  return -1;
}

bool Problem::reaches(int arm, int object) const {
  if (arm < 0 || arm >= static_cast<int>(arms.size()) || object < 0 || object >= numObjects()) {
    throw ModelError("Problem::reaches: arm " + std::to_string(arm) + " or object " + std::to_string(object) +
                     " out of range");
  }
  const Reach& r = arms[static_cast<std::size_t>(arm)].reach;
  const Object& o = objects[static_cast<std::size_t>(object)];
  return r.contains(o.start.planar()) && r.contains(o.goal.planar());
}

}  // namespace duet::core
