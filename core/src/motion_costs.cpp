#include "duet/core/motion_costs.h"

namespace duet::core {

bool MotionCosts::possible(const Transfer& t) const {
  if (t == kHome) return false;
  const Problem& p = oracle_.problem();
  for (int arm = 0; arm < kNumArms; ++arm) {
    const int o = t.object[static_cast<std::size_t>(arm)];
    if (o != kIdle && !p.reaches(arm, o)) return false;
  }
  return true;
}

void MotionCosts::prefetch(const std::vector<Transfer>& transfers,
                           const std::vector<std::pair<Transfer, Transfer>>& transits) {
  if (mode_ != CostMode::kPlanned) return;
  std::vector<Transfer> ts;
  for (const Transfer& t : transfers)
    if (possible(t) && (blocks_ == nullptr || !blocks_->blocked(t))) ts.push_back(t);
  std::vector<std::pair<Transfer, Transfer>> ms;
  for (const auto& m : transits)
    if (blocks_ == nullptr || !blocks_->blocked(m.first, m.second)) ms.push_back(m);
  oracle_.prefetch(ts, ms);
}

double MotionCosts::transfer(const Transfer& t) {
  const double c = transferValue(t);
  if (observer_) observer_();
  return c;
}

double MotionCosts::transit(const Transfer& from, const Transfer& to) {
  const double c = transitValue(from, to);
  if (observer_) observer_();
  return c;
}

double MotionCosts::transferValue(const Transfer& t) {
  if (!possible(t)) return kNoMotion;
  if (blocks_ != nullptr && blocks_->blocked(t)) return kNoMotion;
  const Costs& c = oracle_.problem().cost;
  if (mode_ == CostMode::kEstimated) {
    if (const MotionResult* known = oracle_.cachedTransfer(t)) {
      return known->planned() ? transferCost(c, t, known->length) : kNoMotion;
    }
    return transferCost(c, t, oracle_.estimateTransfer(t));
  }
  const MotionResult r = oracle_.transfer(t);
  return r.planned() ? transferCost(c, t, r.length) : kNoMotion;
}

double MotionCosts::transitValue(const Transfer& from, const Transfer& to) {
  if (blocks_ != nullptr && blocks_->blocked(from, to)) return kNoMotion;
  const Costs& c = oracle_.problem().cost;
  if (mode_ == CostMode::kEstimated) {
    if (const MotionResult* known = oracle_.cachedTransit(from, to)) {
      return known->planned() ? transitCost(c, known->length) : kNoMotion;
    }
    return transitCost(c, oracle_.estimateTransit(from, to));
  }
  const MotionResult r = oracle_.transit(from, to);
  return r.planned() ? transitCost(c, r.length) : kNoMotion;
}

}  // namespace duet::core
