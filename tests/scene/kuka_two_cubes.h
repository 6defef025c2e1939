// A two-arm Kuka problem for the scene and checker tests: two arms as in the paper,
// two cubes within reach of one arm each.
#pragma once

#include <optional>

#include "duet/core/model.h"
#include "duet/scene/kuka_scene.h"

namespace duet::test {

constexpr double kPi = 3.14159265358979323846;

inline core::Pose at(double x, double y, double yaw) { return core::Pose{x, y, 0.0, yaw}; }

// Two arms as in the paper (bases 1.1 m apart, straight up at home), two cubes: the left
// arm moves a on its own side (x < 0, y < 0), the right arm b on its own (x > 0, y > 0),
// so that the arms, reaching in parallel planes 0.26 m apart, stay clear of each other.
inline core::Problem twoCubes() {
  core::Problem p;
  p.domain = core::Domain::kKuka;
  p.table = {{-0.75, -0.6}, {0.75, 0.6}};
  const char* names[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    core::Arm a;
    a.name = names[k];
    a.base = core::Pose{k == 0 ? -0.55 : 0.55, 0.0, 0.0, k == 0 ? 0.0 : kPi};
    a.home_joints.assign(7, 0.0);
    p.arms.push_back(a);
  }
  for (int k = 0; k < 2; ++k) {
    const core::Point3 t = scene::homeToolPoint(p, k);
    p.arms[static_cast<std::size_t>(k)].home = core::Pose{t.x, t.y, t.z, std::nullopt};
  }
  for (int i = 0; i < 2; ++i) {
    core::Object o;
    o.name = i == 0 ? "a" : "b";
    o.size = {0.05, 0.05, 0.10};
    o.radius = core::cuboidFootprintRadius(o.size);
    o.start = i == 0 ? at(-0.05, -0.22, 0.3) : at(0.05, 0.22, -0.4);
    o.goal = i == 0 ? at(-0.06, -0.12, -0.2) : at(0.06, 0.12, 0.5);
    p.objects.push_back(o);
  }
  return p;
}

}  // namespace duet::test
