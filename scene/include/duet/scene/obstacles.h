// duet — the obstacles of a problem as planar polygons.
//
// core::Obstacle keeps a polygon as the file gives it (core::Point2 vertices, closing
// edge implicit). Geometry works on geometry::Polygon (Eigen::Vector2d vertices, same
// convention, geometry/polygon.h). These are the one conversion between the two: the
// vertices are copied in file order, not reoriented and not validated (the reader
// checks the coordinates; geometry::normalizedPolygon checks simplicity and orients).
// Used by the problem validation, the plan checker, the picker planners and the
// renderer, so that all of them see the same polygons.
#pragma once

#include <vector>

#include "duet/core/model.h"
#include "duet/geometry/polygon.h"

namespace duet::scene {

/// The polygon of one obstacle: vertex i is (polygon[i].x, polygon[i].y). O(vertices).
geometry::Polygon obstaclePolygon(const core::Obstacle& obstacle);

/// obstaclePolygon of every obstacle of `problem`, in the order of Problem::obstacles.
std::vector<geometry::Polygon> obstaclePolygons(const core::Problem& problem);

}  // namespace duet::scene
