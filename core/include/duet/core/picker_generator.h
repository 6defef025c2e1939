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
// Obstacles (--obstacles K): K axis-aligned rectangles inside the table, sides uniform
// in [0.05, 0.15] * min(W, H), pairwise disjoint; object poses keep a distance of at
// least max(arm radius, object radius) from every obstacle so that the arm can stand
// over each pose. Split reach: the left arm reaches x in [min.x, min.x + 0.65 W], the
// right arm x in [min.x + 0.35 W, max.x]; an object whose start and goal no arm
// reaches both of is resampled.
#pragma once

#include <cstdint>

#include "duet/core/model.h"

namespace duet::core {

struct PickerGeneratorOptions {
  int objects = 6;              ///< number of objects, >= 0
  std::uint64_t seed = 1;       ///< RNG seed
  double arm_radius = 0.02;     ///< metres, >= 0
  double object_radius = 0.01;  ///< metres, >= 0
  int obstacles = 0;            ///< number of rectangular obstacles, >= 0
  double table_width = 1.0;     ///< metres, > 0; the table is [0, W] x [0, H]
  double table_height = 1.0;    ///< metres, > 0
  double per_unit = 1.0;        ///< cost per metre
  double pick_drop = 0.0;       ///< cost per pick-and-drop
  bool split_reach = false;     ///< each arm reaches only its part of the table (see above)
  int max_attempts = 100000;    ///< rejection-sampling attempts per pose or obstacle before giving up
};

/// A random instance; throws ModelError for invalid options or when a pose cannot be
/// placed within max_attempts (the table is too crowded).
Problem generatePicker(const PickerGeneratorOptions& options);

}  // namespace duet::core
