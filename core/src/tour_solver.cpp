#include "duet/core/tour_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "duet/milp/errors.h"
#include "duet/milp/tsp/atsp_solver.h"
#include "duet/milp/tsp/exact_reference.h"
#include "duet/milp/tsp/heuristic.h"

namespace duet::core {

using milp::tsp::CostMatrix;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TourResult TourSolver::solve(const CostMatrix& cost, const Options& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = cost.size();
  if (n == 0) throw milp::ModelError("TourSolver: empty cost matrix");
  if (options.start < 0 || options.start >= n) {
    throw milp::ModelError("TourSolver: start " + std::to_string(options.start) + " out of range (n = " +
                           std::to_string(n) + ")");
  }
  if (!(options.time_limit_s > 0.0)) {
    throw milp::ModelError("TourSolver: time_limit_s must be positive, got " + std::to_string(options.time_limit_s));
  }
  cost.validate();
  TourResult result;
  if (n <= options.exact_max_nodes) {
    const milp::tsp::ReferenceResult r =
        milp::tsp::HeldKarp::solve(cost, {.start = options.start, .max_nodes = std::max(options.exact_max_nodes, 1)});
    result.method = "held-karp";
    if (r.status == milp::tsp::ReferenceStatus::kOptimal) {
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
  h.time_limit_s = std::min({options.heuristic_time_limit_s, options.time_limit_s,
                             std::max(1e-3, options.termination.remainingSeconds())});
  h.max_kicks = options.heuristic_max_kicks;
  h.exact_max_nodes = 0;
  const milp::tsp::AtspHeuristic::Result r = milp::tsp::AtspHeuristic::solve(cost, h);
  result.method = "heuristic";
  if (std::isfinite(r.ap_bound)) result.lower_bound = r.ap_bound;
  switch (r.status) {
    case milp::tsp::HeuristicStatus::kTourFound: {
      const bool proven = r.length <= r.ap_bound + 1e-12 * std::max(1.0, std::abs(r.ap_bound));
      result.status = proven ? TourStatus::kOptimal : TourStatus::kFeasible;
      result.tour = r.tour;
      result.length = r.length;
      if (proven) {
        result.lower_bound = r.length;
        result.method = "heuristic+ap-bound";
        return result;
      }
      break;
    }
    case milp::tsp::HeuristicStatus::kInfeasible:
      result.status = TourStatus::kInfeasible;
      return result;
    case milp::tsp::HeuristicStatus::kNoTourFound:
      result.status = TourStatus::kNotFound;
      break;
  }
  const bool exact = options.method == TourMethod::kExact ||
                     (options.method == TourMethod::kAuto && n <= options.branch_and_cut_max_nodes);
  const double left = std::min(options.time_limit_s - secondsSince(t0), options.termination.remainingSeconds());
  if (!exact || !(left > 0.0) || options.termination.stop()) return result;

  // Exact ATSP by branch-and-cut, started from the heuristic tour.
  milp::tsp::TspSolver::Options e;
  e.start = options.start;
  e.time_limit_s = left;
  e.termination = options.termination;
  e.exact_max_nodes = 0;  // n > exact_max_nodes here; Held-Karp was the caller's choice
  e.heuristic_time_s = 0.0;  // only used when the heuristic above found no tour
  if (result.hasTour()) e.start_tour = result.tour;
  const milp::tsp::TspResult x = milp::tsp::TspSolver::solve(cost, e);
  result.method = "branch-and-cut";
  result.nodes = x.stats.nodes;
  const auto take_tour = [&] {
    if (!x.tour.empty() && (!result.hasTour() || x.length < result.length)) {
      result.tour = x.tour;
      result.length = x.length;
    }
  };
  switch (x.status) {
    case milp::tsp::TspStatus::kOptimal:
      take_tour();
      result.status = TourStatus::kOptimal;
      result.lower_bound = result.length;
      break;
    case milp::tsp::TspStatus::kInfeasible:
      result = TourResult{};
      result.status = TourStatus::kInfeasible;
      result.method = "branch-and-cut";
      result.nodes = x.stats.nodes;
      break;
    case milp::tsp::TspStatus::kTimeLimit:
    case milp::tsp::TspStatus::kInterrupted:
    case milp::tsp::TspStatus::kNumericalError:
      take_tour();
      if (result.hasTour()) result.status = TourStatus::kFeasible;
      if (std::isfinite(x.bound)) result.lower_bound = std::max(result.lower_bound, std::min(x.bound, result.length));
      break;
  }
  return result;
}

}  // namespace duet::core
