// duet — random monotone picker instances as in the paper's evaluation (Section
// VIII-A): object starts and goals uniform on the table, all footprints of different
// objects pairwise disjoint (an object's own start and goal may overlap), the two arm
// homes beside the table on opposite sides (left: x = min.x - 0.1 W, right:
// x = max.x + 0.1 W, both at mid height).
//
// Sampling is rejection sampling with the RNG of random.h. Every coordinate is rounded
// to a multiple of 1e-6 (micrometres for a metre table) before it is tested, so the
// printed file holds exactly the tested values; the same options give a
// byte-identical file on every machine (only IEEE +, -, *, / and rounding are used).
//
// Obstacles (--obstacles K): K simple polygons inside the table, each drawn from one of
// five shape families with equal probability, all rotated by a random angle:
//   0 rectangle (random aspect),       1 convex polygon (3..8 vertices on an ellipse),
//   2 L shape (arm width 0.3..0.55),   3 U shape (wall width 0.25..0.4, a pocket),
//   4 star (4..6 spikes: alternating outer and inner radii, non-convex).
// Each lies inside its bounding disc of radius R uniform in [0.04, 0.1] * min(W, H) about a
// uniform centre; bounding discs are pairwise disjoint (so obstacles never overlap) and
// inside the table. Directions come from the rational parametrisation of the circle,
// (cos, sin) = ((1 - t^2), 2 t) / (1 + t^2) in each quadrant, so no libm function
// (sin, cos) enters the file. Object poses keep a distance of at least
// max(arm radius, object radius) from every obstacle so that the arm can stand over each
// pose. Split reach: the left arm reaches x in [min.x, min.x + 0.65 W], the right arm x in
// [min.x + 0.35 W, max.x]; an object whose start and goal no arm reaches both of is
// resampled.
//
// Reachability. core knows no geometry (DESIGN section 2), so whether a pose is connected
// to the arms' homes in the free space of the arm disc is asked through the optional
// `pose_reachable` hook (the `duet generate` command passes one built on
// geometry::DiscPathPlanner). A pose the hook refuses is resampled. Without the hook only
// the clearance rule above holds (a pose may then lie in a pocket the arm cannot enter).
// The hook must be deterministic for the file to be.
#pragma once

#include <cstdint>
#include <functional>

#include "duet/core/model.h"

namespace duet::core {

struct PickerGeneratorOptions {
  int objects = 6;              ///< number of objects, >= 0
  std::uint64_t seed = 1;       ///< RNG seed
  double arm_radius = 0.02;     ///< metres, >= 0
  double object_radius = 0.01;  ///< metres, >= 0
  int obstacles = 0;            ///< number of polygonal obstacles, >= 0
  double table_width = 1.0;     ///< metres, > 0; the table is [0, W] x [0, H]
  double table_height = 1.0;    ///< metres, > 0
  double per_unit = 1.0;        ///< cost per metre
  double pick_drop = 0.0;       ///< cost per pick-and-drop
  bool split_reach = false;     ///< each arm reaches only its part of the table (see above)
  int max_attempts = 100000;    ///< rejection-sampling attempts per pose or obstacle before giving up
  /// Optional: true when every arm whose reach region contains q can move its disc from
  /// its home to q among the obstacles. Called for candidate poses that passed every
  /// other test, with the problem's table, arms and obstacles already final.
  std::function<bool(const Problem& problem, Point2 q)> pose_reachable;
};

/// A random instance; throws ModelError for invalid options or when a pose cannot be
/// placed within max_attempts (the table is too crowded).
Problem generatePicker(const PickerGeneratorOptions& options);

}  // namespace duet::core
