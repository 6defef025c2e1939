#include "duet/scene/problem_validation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/geometry/closest_approach.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/obstacles.h"

namespace duet::scene {

namespace {

// Kuka: no object footprint (its circumscribed circle, at the object's height range)
// may meet a block (a cuboid turned by its yaw). Touching is allowed.
void validateBlocks(const core::Problem& problem, const std::string& file) {
  for (std::size_t i = 0; i < problem.objects.size(); ++i) {
    const core::Object& o = problem.objects[i];
    for (const char* which : {"start", "goal"}) {
      const core::Pose& q = std::string(which) == "start" ? o.start : o.goal;
      for (std::size_t k = 0; k < problem.blocks.size(); ++k) {
        const core::Block& b = problem.blocks[k];
        const double hz = 0.5 * b.size[2];
        const bool heights_meet = q.z < b.centre.z + hz && b.centre.z - hz < q.z + o.size[2];
        if (!heights_meet) continue;
        // The footprint centre in the block's frame, then its distance to the block's rectangle.
        const double yaw = b.centre.yaw.value_or(0.0), c = std::cos(yaw), s = std::sin(yaw);
        const double dx = q.x - b.centre.x, dy = q.y - b.centre.y;
        const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
        const double ex = std::max(std::abs(lx) - 0.5 * b.size[0], 0.0),
                     ey = std::max(std::abs(ly) - 0.5 * b.size[1], 0.0);
        const double d = std::hypot(ex, ey);
        if (d < o.radius) {
          throw core::InputError(file, "/objects/" + std::to_string(i) + "/" + which,
                                 "the " + std::string(which) + " footprint of object '" + o.name +
                                     "' meets block " + std::to_string(k) + " (distance " +
                                     std::to_string(d) + " < footprint radius " + std::to_string(o.radius) +
                                     ")",
                                 "{x: " + std::to_string(q.x) + ", y: " + std::to_string(q.y) + "}");
        }
      }
    }
  }
}

std::string showPoint(double x, double y, double z) {
  return "[" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + "]";
}

// Kuka: each arm's `home` is its tool point at its home joints (within 1 mm), and the
// home configurations are free (table, blocks, self, the other arm).
void validateHomes(const core::Problem& problem, const std::string& file) {
  const geometry::ArmCollisionWorld world = kukaCollisionWorld(problem);
  for (int k = 0; k < core::kNumArms; ++k) {
    const core::Arm& a = problem.arms[static_cast<std::size_t>(k)];
    const std::string ptr = "/arms/" + std::to_string(k);
    const core::Point3 t = homeToolPoint(problem, k);
    const double d = std::sqrt((t.x - a.home.x) * (t.x - a.home.x) + (t.y - a.home.y) * (t.y - a.home.y) +
                               (t.z - a.home.z) * (t.z - a.home.z));
    if (!(d <= 1e-3)) {
      throw core::InputError(
          file, ptr + "/home",
          "arm '" + a.name + "' home is not the tool point at its home joints (the kinematics give " +
              showPoint(t.x, t.y, t.z) + ", " + std::to_string(d) + " m away; tolerance 0.001 m)",
          showPoint(a.home.x, a.home.y, a.home.z));
    }
    if (!world.armFree(k, jointVector(a.home_joints))) {
      throw core::InputError(file, ptr + "/home_joints",
                             "arm '" + a.name + "' meets the table, a block or itself at its home joints");
    }
  }
  if (!world.pairFree(jointVector(problem.arms[0].home_joints), jointVector(problem.arms[1].home_joints))) {
    throw core::InputError(file, "/arms/1/home_joints", "the two arms collide at their home joints");
  }
}

}  // namespace

void validateProblemGeometry(const core::Problem& problem, const std::string& file) {
  if (problem.domain == core::Domain::kKuka) {
    validateHomes(problem, file);
    validateBlocks(problem, file);
    return;
  }
  const std::vector<geometry::Polygon> polygons = obstaclePolygons(problem);
  for (std::size_t i = 0; i < problem.objects.size(); ++i) {
    const core::Object& o = problem.objects[i];
    for (const char* which : {"start", "goal"}) {
      const core::Pose& q = std::string(which) == "start" ? o.start : o.goal;
      const geometry::Vec2 c(q.x, q.y);
      for (std::size_t k = 0; k < polygons.size(); ++k) {
        const double d = geometry::segmentPolygonDistance(c, c, polygons[k]).distance;
        if (d < o.radius || (o.radius == 0.0 && d == 0.0)) {
          throw core::InputError(file, "/objects/" + std::to_string(i) + "/" + which,
                                 "the " + std::string(which) + " footprint of object '" + o.name +
                                     "' meets obstacle " + std::to_string(k) + " (distance " +
                                     std::to_string(d) + " < radius " + std::to_string(o.radius) + ")",
                                 "[" + std::to_string(q.x) + ", " + std::to_string(q.y) + "]");
        }
      }
    }
  }
}

core::Problem readProblemFile(const std::filesystem::path& path) {
  core::Problem p = core::parseProblemFile(path);
  validateProblemGeometry(p, path.string());
  return p;
}

}  // namespace duet::scene
