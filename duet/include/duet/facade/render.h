// Pictures of plans: an SVG drawing and a self-contained HTML animation
// (`duet render`). Picker plans are described here; for a problem of domain "kuka"
// the same two calls give a top view (SVG: table, blocks, objects' start and goal
// footprints, the arm bases, each operation's tool-point path per arm, one <path
// class="motion arm-K transfer|transit" data-op data-arm> per arm per operation) and a
// 3-D animation (HTML: a canvas drawn by an inline perspective renderer, both arms as
// their link capsules from forward kinematics, table, blocks, objects and held boxes;
// orbit, zoom, play, pause, scrub; the top view below). See docs/kuka.md, "Pictures".
//
// The SVG shows, in table coordinates mapped to pixels (x to the right, y up; the
// picture is scaled so that its width is `width_px`):
//   * the table (grey rectangle) and the obstacles (dark polygons);
//   * for every distinct arm radius r, the outline of the obstacles grown by r, as the
//     planner sees them (geometry::FreeSpace::grownRegions: the conservative 32-gon
//     approximation of free_space.h), dashed, in the arm's colour (grey when both arms
//     share the radius);
//   * each object's start (filled disc of its radius) and goal (hollow disc), joined
//     by a faint line, with its name; the arms' homes (discs of the arm radius);
//   * each operation's path of each arm: exactly one <path> element per arm per
//     operation, class "motion arm-K transfer|transit", attributes data-op (0-based
//     operation index) and data-arm (0 or 1). Transfers are solid, transits dashed; an
//     arm that does not move gets a path of a single point ("M x y"). The operation
//     index is written at the middle (by arc length) of every path that moves.
//
// The HTML file holds that SVG inline plus a small JavaScript player (no external
// assets): both arm discs and the carried objects move along the timed paths, with
// play / pause, a scrub slider and a speed choice; the current operation's paths are
// highlighted. Time runs through the operations one after the other, each lasting
// until the later of its two arms' last waypoints.
#pragma once

#include <string>

#include "duet/core/model.h"
#include "duet/core/solution.h"

namespace duet {

struct RenderOptions {
  double width_px = 900.0;                   ///< width of the picture, pixels (> 0)
  std::string title;                         ///< shown in the legend and as <title>
  std::string solution_file = "<solution>";  ///< names the solution in error messages
};

/// The SVG document (UTF-8 text). Throws core::InputError naming options.solution_file when a
/// waypoint is not a configuration of the problem's domain (2 coordinates, or 7 joint angles).
std::string renderPlanSvg(const core::Problem& problem, const core::Solution& solution,
                          const RenderOptions& options);

/// The self-contained HTML animation (the SVG inline plus the player script).
std::string renderPlanHtml(const core::Problem& problem, const core::Solution& solution,
                           const RenderOptions& options);

}  // namespace duet
