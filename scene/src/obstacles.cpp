#include "duet/scene/obstacles.h"

namespace duet::scene {

geometry::Polygon obstaclePolygon(const core::Obstacle& obstacle) {
  geometry::Polygon poly;
  poly.reserve(obstacle.polygon.size());
  for (const core::Point2& v : obstacle.polygon) poly.emplace_back(v.x, v.y);
  return poly;
}

std::vector<geometry::Polygon> obstaclePolygons(const core::Problem& problem) {
  std::vector<geometry::Polygon> out;
  out.reserve(problem.obstacles.size());
  for (const core::Obstacle& o : problem.obstacles) out.push_back(obstaclePolygon(o));
  return out;
}

}  // namespace duet::scene
