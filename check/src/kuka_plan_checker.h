// The Kuka-domain rules of the plan checker (plan_checker.h), behind checkSolution.
#pragma once

#include <vector>

#include "duet/check/plan_checker.h"

namespace duet::check::detail {

/// Adds the violations of the Kuka rules (joint-limits, path-endpoints, idle-at-home,
/// obstacle-collision, arm-collision; see plan_checker.h) to `out`. `structured`: the
/// operations alternate as they must (the endpoint rules need it).
void checkKukaPlan(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options,
                   bool structured, std::vector<Violation>& out);

}  // namespace duet::check::detail
