#pragma once
// Internal bridge to CGAL: the only functions of duet_geometry whose bodies see
// CGAL headers (all in cgal_ops.cpp, one translation unit). Inputs and outputs
// are std/Eigen types; inside, coordinates are converted exactly (a double is
// exactly representable in CGAL's exact kernel) and converted back with
// CGAL::to_double (nearest double) at the end.
#include "duet/geometry/polygon.h"

#include <vector>

namespace duet::geometry::detail {

/// Exact simplicity test (CGAL::Polygon_2<Epick>::is_simple); false for < 3 vertices.
bool cgalIsSimple(const Polygon& polygon);

/// The union of the Minkowski sums obstacle_i (+) shape, for counter-clockwise simple
/// obstacles and a convex counter-clockwise `shape` centred at the origin.
/// Exact Minkowski sums (reduced convolution) and exact union (Boolean set
/// operations, Epeck kernel); the result is rounded to doubles once. Outer boundaries
/// come back counter-clockwise and holes clockwise. An empty `shape` means no growth
/// (the plain union of the obstacles).
std::vector<PolygonWithHoles> cgalGrowAndUnion(const std::vector<Polygon>& obstacles, const Polygon& shape);

}  // namespace duet::geometry::detail
