// The asynchronous-schedule rules of the plan checker (plan_checker.h), behind
// checkSolution when a solution carries a schedule (core::Schedule).
#pragma once

#include <string>
#include <vector>

#include "duet/check/plan_checker.h"

namespace duet::check::detail {

/// Adds the violations of the schedule rules to `out` and a note with the schedule's
/// duration to `notes`. `structured`: the operations alternate as they must.
void checkSchedule(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options,
                   std::vector<Violation>& out, std::vector<std::string>& notes);

}  // namespace duet::check::detail
