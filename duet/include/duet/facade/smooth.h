// duet — smoothing through the facade: re-time a synchronous plan so that each arm runs
// its own timeline (paper Sections VI and VIII-C: velocity tuning that removes the waits
// at the end of every synchronous operation). The geometric paths and the Eq. 4 cost stay
// as they are; only the duration (execution time) shrinks. The smoother is
// planners::smoothSolution (coordination diagram, then an Ipopt refinement;
// docs/smoothing.md); the result is checked by the independent checker's schedule rules.
#pragma once

#include <string>

#include "duet/base/termination.h"
#include "duet/check/plan_checker.h"
#include "duet/core/model.h"
#include "duet/core/solution.h"

namespace duet {

struct SmoothRequest {
  double time_limit_s = 60.0;  ///< wall time, seconds, > 0 (+infinity: none)
  /// The caller's termination condition, combined with time_limit_s. Default: never.
  Termination termination{};
  bool refine = true;  ///< run the Ipopt refinement after the coordination diagram
};

struct SmoothReport {
  /// "smoothed", "unchanged" (no shorter schedule), "time_limit" or "interrupted" (the
  /// best schedule found so far is kept).
  std::string status;
  core::Solution solution;          ///< the input with its schedule (what --out writes)
  double synchronous_duration = 0;  ///< s, the synchronous plan at full speed
  double diagram_duration = 0;      ///< s, the coordination-diagram schedule
  double refined_duration = 0;      ///< s, after the refinement (= diagram when it found nothing shorter)
  double duration = 0;              ///< s, of the schedule in `solution`
  double lower_bound = 0;           ///< s, the longer arm's own full-speed time: no schedule is shorter
  double diagram_time_s = 0;        ///< s of computation, stage 1
  double refine_time_s = 0;         ///< s of computation, stage 2
  double time_s = 0;                ///< s, the whole smoothing
  bool refined_accepted = false;    ///< the refinement shortened the schedule
  check::CheckReport check;         ///< the checker's verdict on `solution` (schedule rules included)
  double improvement() const {      ///< fraction of the synchronous duration saved
    return synchronous_duration > 0 ? 1.0 - duration / synchronous_duration : 0.0;
  }
};

/// Smooth `solution` (a plan of `problem`: status solved, or a stopped search's plan).
/// Throws duet::InputError for a solution without a plan or a problem the smoother does
/// not take (e.g. acceleration limits, which it does not model).
SmoothReport smooth(const core::Problem& problem, const core::Solution& solution,
                    const SmoothRequest& request = {});

/// The duration (s) of a solution at full speed: its schedule's makespan when it has one,
/// else the synchronous plan's (core/duration.h).
double solutionDuration(const core::Problem& problem, const core::Solution& solution);

}  // namespace duet
