// Shared by `duet solve` and `duet compare`: run one task-level method on a problem
// with the commands' oracle (collision_checked_oracle.h) and check the result with
// the independent plan checker (what `duet check` runs).
#pragma once

#include <cstdint>
#include <string>

#include "duet/check/plan_checker.h"
#include "duet/core/rearrangement.h"

namespace duet::app {

struct MethodRequest {
  std::string method = "tom";  ///< tom | milp | exhaustive | random | single
  core::Evaluation evaluation = core::Evaluation::kEager;
  core::PlanSpace space = core::PlanSpace::kGeneral;
  double time_limit_s = 300.0;  ///< seconds
  std::uint64_t seed = 1;       ///< random split
  std::string planner = "auto"; ///< motion planner: auto | fast | fast-only | drrt | straight (collision_checked_oracle.h)
  core::TourMethod tour = core::TourMethod::kAuto;  ///< tour stage of tom / single (tour_solver.h)
};

/// The help text of the commands' --tour option.
inline constexpr const char* kTourOptionHelp =
    "Tour stage of tom and single: auto (proven optimal by branch-and-cut up to 600 tour vertices, "
    "heuristic above) | exact (always branch-and-cut, within the time limit) | heuristic";

struct MethodRun {
  core::SolveResult result;
  core::Solution solution;       ///< what --out writes
  check::CheckReport check;      ///< of `solution` when solved
};

/// The method names `duet solve --method` accepts.
inline constexpr const char* kMethodNames[] = {"tom", "milp", "exhaustive", "random", "single"};

/// Run `request` on `problem`. Throws core::InputError (field `what`) for an unknown
/// or unavailable method or one that refuses the instance (e.g. exhaustive search
/// beyond its size limit).
MethodRun runMethod(const core::Problem& problem, const MethodRequest& request, const std::string& what);

}  // namespace duet::app
