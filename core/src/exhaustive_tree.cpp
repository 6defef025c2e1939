#include "duet/core/exhaustive_tree.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "duet/core/errors.h"
#include "duet/core/transfer_graph.h"
#include "usable_transfers.h"

namespace duet::core {
namespace {

class TreeSearch {
 public:
  TreeSearch(MotionCosts& costs, PlanSpace space, const duet::Termination& term)
      : costs_(costs), space_(space), term_(term), n_(costs.problem().numObjects()) {
    usable_ = usableTransfers(costs, possibleTransfers(costs.problem(), space));
    t_ = usable_.size();
    transit_.assign(static_cast<std::size_t>(t_ + 1) * static_cast<std::size_t>(t_ + 1), std::nan(""));
    full_ = n_ == 0 ? 0u : static_cast<std::uint32_t>((std::uint64_t{1} << n_) - 1);
  }

  Candidate run() {
    Candidate c;
    if (n_ == 0) {
      c.status = SolveStatus::kSolved;
      c.cost = 0.0;
      c.tour_optimal = true;
      return c;
    }
    branch_.reserve(static_cast<std::size_t>(n_));
    expand(0, t_, 0.0);
    if (stopped_) {
      const bool interrupted = term_.interrupted();
      c.status = interrupted ? SolveStatus::kInterrupted : SolveStatus::kTimeLimit;
      c.message =
          std::string(interrupted ? "interrupted" : "time limit") + " during the exhaustive search tree";
      if (!best_.empty()) {
        c.status = SolveStatus::kSolved;
        c.stopped = true;
        c.plan = bestPlan();
        c.cost = best_cost_;
      }
      return c;
    }
    if (best_.empty()) {
      c.status = SolveStatus::kNoPlan;
      c.message = "no plan of the space avoids the impossible and failed motions";
      return c;
    }
    c.status = SolveStatus::kSolved;
    c.plan = bestPlan();
    c.cost = best_cost_;
    c.tour_optimal = true;
    return c;
  }

 private:
  const Transfer& vertex(int k) const {
    return k == t_ ? kHome : usable_.transfers[static_cast<std::size_t>(k)];
  }
  double transit(int from, int to) {
    double& v = transit_[static_cast<std::size_t>(from) * static_cast<std::size_t>(t_ + 1) +
                         static_cast<std::size_t>(to)];
    if (std::isnan(v)) v = costs_.transit(vertex(from), vertex(to));
    return v;
  }
  Plan bestPlan() const {
    Plan plan;
    for (int k : best_) plan.transfers.push_back(usable_.transfers[static_cast<std::size_t>(k)]);
    return plan;
  }

  // Expand the node reached by branch_ (objects `mask` moved, arms where transfer
  // `last` left them, cost `so_far` of the branch).
  void expand(std::uint32_t mask, int last, double so_far) {
    if ((++nodes_ & 1023u) == 0 && term_.stop()) stopped_ = true;
    if (stopped_) return;
    if (mask == full_) {
      const double total = so_far + transit(last, t_);
      if (total < best_cost_) {
        best_cost_ = total;
        best_ = branch_;
      }
      return;
    }
    const int moved = std::popcount(mask);
    const bool idle_allowed = space_ == PlanSpace::kGeneral || (n_ - moved) % 2 == 1;
    for (int k = 0; k < t_ && !stopped_; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      if ((usable_.mask[ks] & mask) != 0) continue;
      if (usable_.idle[ks] && !idle_allowed) continue;
      const double move = transit(last, k);
      if (!std::isfinite(move)) continue;
      branch_.push_back(k);
      expand(mask | usable_.mask[ks], k, so_far + move + usable_.cost[ks]);
      branch_.pop_back();
    }
  }

  MotionCosts& costs_;
  PlanSpace space_;
  const duet::Termination& term_;
  int n_;
  int t_ = 0;
  std::uint32_t full_ = 0;
  UsableTransfers usable_;
  std::vector<double> transit_;
  std::vector<int> branch_;
  std::vector<int> best_;
  double best_cost_ = kNoMotion;
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
};

}  // namespace

Candidate ExhaustiveTreeMethod::propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) {
  const int n = costs.problem().numObjects();
  if (n > 30) {
    throw ModelError("exhaustive search tree: " + std::to_string(n) + " objects exceed 30");
  }
  return TreeSearch(costs, space, term).run();
}

}  // namespace duet::core
