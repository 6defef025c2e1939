#include "duet/check/problem_validation.h"

#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/geometry/closest_approach.h"

namespace duet::check {

void validateProblemGeometry(const core::Problem& problem, const std::string& file) {
  std::vector<std::vector<geometry::Vec2>> polygons;
  for (const core::Obstacle& ob : problem.obstacles) {
    std::vector<geometry::Vec2> poly;
    for (core::Point2 v : ob.polygon) poly.emplace_back(v.x, v.y);
    polygons.push_back(std::move(poly));
  }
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
                                     "' meets obstacle " + std::to_string(k) + " (distance " + std::to_string(d) +
                                     " < radius " + std::to_string(o.radius) + ")",
                                 "[" + std::to_string(q.x) + ", " + std::to_string(q.y) + "]");
        }
      }
    }
  }
}

core::Problem readProblemFile(const std::filesystem::path& path) {
  core::Problem p = core::readProblemFile(path);
  validateProblemGeometry(p, path.string());
  return p;
}

}  // namespace duet::check
