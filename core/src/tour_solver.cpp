#include "duet/core/tour_solver.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "duet/milp/errors.h"
#include "duet/milp/tsp/exact_reference.h"
#include "duet/milp/tsp/heuristic.h"

namespace duet::core {

const char* tourStatusName(TourStatus status) {
  switch (status) {
    case TourStatus::kOptimal:
      return "optimal";
    case TourStatus::kFeasible:
      return "feasible";
    case TourStatus::kInfeasible:
      return "infeasible";
    case TourStatus::kNotFound:
      return "not_found";
  }
  return "?";
}

using milp::tsp::CostMatrix;

TourResult TourSolver::solve(const CostMatrix& cost, const Options& options) {
  const int n = cost.size();
  if (n == 0) throw milp::ModelError("TourSolver: empty cost matrix");
  if (options.start < 0 || options.start >= n) {
    throw milp::ModelError("TourSolver: start " + std::to_string(options.start) + " out of range (n = " +
                           std::to_string(n) + ")");
  }
  cost.validate();
  TourResult result;
  if (n <= options.exact_max_nodes) {
    const milp::tsp::ReferenceResult r =
        milp::tsp::HeldKarp::solve(cost, {.start = options.start, .max_nodes = std::max(options.exact_max_nodes, 1)});
    if (r.status == milp::tsp::ReferenceStatus::optimal) {
      result.status = TourStatus::kOptimal;
      result.tour = r.tour;
      result.length = r.length;
      result.lower_bound = r.length;
    } else {
      result.status = TourStatus::kInfeasible;
    }
    return result;
  }
  milp::tsp::AtspHeuristic::Options h;
  h.start = options.start;
  h.time_limit_s = options.heuristic_time_limit_s;
  h.max_kicks = options.heuristic_max_kicks;
  h.exact_max_nodes = 0;
  const milp::tsp::AtspHeuristic::Result r = milp::tsp::AtspHeuristic::solve(cost, h);
  if (std::isfinite(r.ap_bound)) result.lower_bound = r.ap_bound;
  switch (r.status) {
    case milp::tsp::HeuristicStatus::tour_found: {
      const bool proven = r.length <= r.ap_bound + 1e-12 * std::max(1.0, std::abs(r.ap_bound));
      result.status = proven ? TourStatus::kOptimal : TourStatus::kFeasible;
      result.tour = r.tour;
      result.length = r.length;
      if (proven) result.lower_bound = r.length;
      break;
    }
    case milp::tsp::HeuristicStatus::infeasible:
      result.status = TourStatus::kInfeasible;
      break;
    case milp::tsp::HeuristicStatus::no_tour_found:
      result.status = TourStatus::kNotFound;
      break;
  }
  return result;
}

}  // namespace duet::core
