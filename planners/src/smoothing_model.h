// Internal model of the smoother (planners/smoothing.h): each arm's whole plan as one
// path over its arm-time parameter tau, and schedules as knot lists. Shared by
// smoothing.cpp (timelines, coordination diagram, tests, output) and smoothing_ipopt.cpp
// (the refinement); nothing here is public.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "duet/base/termination.h"
#include "duet/core/model.h"
#include "duet/core/plan.h"

namespace duet::planners::detail {

/// One piece of an arm's whole path: tau in [t0, t1] (t1 > t0), configuration linear
/// from a (at t0) to b (at t1); a dwell piece has a == b.
struct Piece {
  double t0 = 0.0;
  double t1 = 0.0;
  std::vector<double> a;
  std::vector<double> b;
  int op = 0;              ///< the operation it belongs to (a dwell: the adjacent transfer)
  int held = core::kIdle;  ///< the object the arm holds on it (transfer pieces and their dwells)
  bool dwell = false;
  /// The configuration at tau (clamped to [t0, t1]; exactly a and b at the ends).
  std::vector<double> at(double tau) const;
};

struct ArmTimeline {
  std::vector<Piece> pieces;
  std::vector<double> op_start;  ///< tau where operation i's path begins (after a pick dwell)
  std::vector<double> op_end;    ///< tau where it ends (before a drop dwell)
  std::vector<double> start_q;   ///< configuration at tau = 0
  double total = 0.0;            ///< T_k
  /// Index of a piece containing [lo, hi] (lo <= hi), or -1 when there is none (no
  /// pieces at all). For lo == hi on a boundary, the later piece.
  int pieceFor(double lo, double hi) const;
  /// Configuration at tau.
  std::vector<double> at(double tau) const;
};

/// A schedule: knots with times t (non-decreasing, from 0) and each arm's tau; between
/// consecutive knots each arm moves linearly in tau inside one piece. The duration is
/// the last knot's time.
struct Knot {
  double t = 0.0;
  std::array<double, core::kNumArms> tau{0.0, 0.0};
};
using SchedulePath = std::vector<Knot>;

struct Timelines {
  std::array<ArmTimeline, core::kNumArms> arm;
};

/// Piece pairs that may collide: near[p0 * P1 + p1] (picker: the segments come within
/// r_0 + r_1 + margin; kuka: the swept bounding boxes overlap).
struct NearPairs {
  int p1 = 0;
  std::vector<char> near;
  bool at(int a, int b) const { return a >= 0 && b >= 0 && near[static_cast<std::size_t>(a * p1 + b)] != 0; }
};

struct RefineSettings {
  bool picker = true;
  double separation = 0.0;  ///< picker: r_0 + r_1 + margin
  int max_iterations = 300;
};

struct RefineOutcome {
  bool solved = false;  ///< Ipopt returned a (locally) optimal or acceptable point
  SchedulePath path;    ///< the cleaned-up refined schedule (when solved)
  std::string status;   ///< Ipopt's status in words
  int iterations = 0;
};

/// Stage 2 (smoothing_ipopt.cpp): the NLP of planners/smoothing.h started at `start`.
RefineOutcome refineSchedule(const Timelines& timelines, const NearPairs& near, const SchedulePath& start,
                             const RefineSettings& settings, const duet::Termination& term);

}  // namespace duet::planners::detail
