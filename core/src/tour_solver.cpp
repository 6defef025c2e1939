#include "duet/core/tour_solver.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "duet/milp/errors.h"
#include "duet/milp/tsp/exact_reference.h"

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

namespace {

using milp::tsp::CostMatrix;
using milp::tsp::Tour;

// Local search on a tour with t[0] = start fixed. `c` has no infinities (forbidden arcs
// replaced by a large finite penalty).
class LocalSearch {
 public:
  LocalSearch(const CostMatrix& c, Tour tour) : c_(c), t_(std::move(tour)), n_(static_cast<int>(t_.size())) {}

  Tour run(int max_passes) {
    for (int pass = 0; pass < max_passes; ++pass) {
      bool improved = twoOptPass();
      improved = orOptPass() || improved;
      if (!improved) break;
    }
    return t_;
  }

 private:
  double arc(int i, int j) const { return c_(t_[static_cast<std::size_t>(i)], t_[static_cast<std::size_t>(j % n_)]); }
  double tol(double a) const { return 1e-12 * (1.0 + std::abs(a)); }

  // Reverse t[i..j], 1 <= i < j <= n-1, when it shortens the tour. Prefix sums of
  // forward arcs F[k] = sum_{q<k} c(t_q, t_{q+1}) and backward arcs B[k] likewise give
  // the cost change of the reversed inner path in O(1).
  bool twoOptPass() {
    if (n_ < 4) return false;
    bool any = false;
    std::vector<double> fwd(static_cast<std::size_t>(n_), 0.0), bwd(static_cast<std::size_t>(n_), 0.0);
    auto rebuild = [&] {
      for (int k = 1; k < n_; ++k) {
        fwd[static_cast<std::size_t>(k)] = fwd[static_cast<std::size_t>(k - 1)] + arc(k - 1, k);
        bwd[static_cast<std::size_t>(k)] =
            bwd[static_cast<std::size_t>(k - 1)] + c_(t_[static_cast<std::size_t>(k)], t_[static_cast<std::size_t>(k - 1)]);
      }
    };
    rebuild();
    for (int i = 1; i < n_ - 1; ++i) {
      for (int j = i + 1; j < n_; ++j) {
        const double inner_old = fwd[static_cast<std::size_t>(j)] - fwd[static_cast<std::size_t>(i)];
        const double inner_new = bwd[static_cast<std::size_t>(j)] - bwd[static_cast<std::size_t>(i)];
        const double old_ends = arc(i - 1, i) + arc(j, j + 1);
        const double new_ends = c_(t_[static_cast<std::size_t>(i - 1)], t_[static_cast<std::size_t>(j)]) +
                                c_(t_[static_cast<std::size_t>(i)], t_[static_cast<std::size_t>((j + 1) % n_)]);
        const double delta = (new_ends + inner_new) - (old_ends + inner_old);
        if (delta < -tol(old_ends + inner_old)) {
          std::reverse(t_.begin() + i, t_.begin() + j + 1);
          rebuild();
          any = true;
        }
      }
    }
    return any;
  }

  // Move the segment t[i..i+L-1] (L = 1..3, not containing position 0) between t[j]
  // and t[j+1], keeping its direction.
  bool orOptPass() {
    bool any = false;
    for (int len = 1; len <= 3; ++len) {
      for (int i = 1; i + len - 1 <= n_ - 1; ++i) {
        const int last = i + len - 1;
        const double removed = arc(i - 1, i) + arc(last, last + 1) - arc(i - 1, last + 1);
        for (int j = 0; j < n_; ++j) {
          if (j >= i - 1 && j <= last) continue;
          const double added = c_(t_[static_cast<std::size_t>(j)], t_[static_cast<std::size_t>(i)]) +
                               c_(t_[static_cast<std::size_t>(last)], t_[static_cast<std::size_t>((j + 1) % n_)]) -
                               arc(j, j + 1);
          if (added - removed < -tol(removed)) {
            Tour seg(t_.begin() + i, t_.begin() + last + 1);
            t_.erase(t_.begin() + i, t_.begin() + last + 1);
            const int at = j < i ? j + 1 : j + 1 - len;  // insertion index after removal
            t_.insert(t_.begin() + at, seg.begin(), seg.end());
            any = true;
            break;  // the indices moved: continue with the next segment start
          }
        }
      }
    }
    return any;
  }

  const CostMatrix& c_;
  Tour t_;
  int n_;
};

}  // namespace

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
    } else {
      result.status = TourStatus::kInfeasible;
    }
    return result;
  }
  // Penalised finite copy.
  double max_finite = 0.0;
  for (double v : cost.data()) {
    if (std::isfinite(v)) max_finite = std::max(max_finite, std::abs(v));
  }
  const double penalty = 1.0 + static_cast<double>(n) * (1.0 + max_finite);
  CostMatrix c(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c(i, j) = i == j ? 0.0 : (std::isfinite(cost(i, j)) ? cost(i, j) : penalty);
  }
  // Nearest neighbour from the start.
  Tour tour{options.start};
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  used[static_cast<std::size_t>(options.start)] = 1;
  for (int k = 1; k < n; ++k) {
    const int at = tour.back();
    int best = -1;
    for (int j = 0; j < n; ++j) {
      if (used[static_cast<std::size_t>(j)]) continue;
      if (best < 0 || c(at, j) < c(at, best)) best = j;
    }
    used[static_cast<std::size_t>(best)] = 1;
    tour.push_back(best);
  }
  tour = LocalSearch(c, std::move(tour)).run(options.max_passes);
  const double length = milp::tsp::tourLength(cost, tour);
  if (std::isfinite(length)) {
    result.status = TourStatus::kFeasible;
    result.tour = std::move(tour);
    result.length = length;
  } else {
    result.status = TourStatus::kNotFound;
  }
  return result;
}

}  // namespace duet::core
