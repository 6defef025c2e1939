// The usable transfers of a plan space, as the bitmask searches over object sets
// (ExhaustiveSearch in rearrangement.cpp, TreeSearch in exhaustive_tree.cpp) index them.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "duet/core/motion_costs.h"
#include "duet/core/plan.h"

namespace duet::core {

/// Transfers with a finite motion cost, in the order given, with per transfer its cost,
/// the bit set of the objects it moves (bit o for object o; n <= 32) and whether one
/// arm idles (a NO_ACT half).
struct UsableTransfers {
  std::vector<Transfer> transfers;
  std::vector<double> cost;
  std::vector<std::uint32_t> mask;
  std::vector<char> idle;
  int size() const { return static_cast<int>(transfers.size()); }
};

/// Asks `costs` for each transfer of `possible` and keeps the usable ones.
inline UsableTransfers usableTransfers(MotionCosts& costs, const std::vector<Transfer>& possible) {
  UsableTransfers u;
  for (const Transfer& t : possible) {
    const double c = costs.transfer(t);
    if (!std::isfinite(c)) continue;
    std::uint32_t mask = 0;
    for (int o : t.object) {
      if (o != kIdle) mask |= 1u << o;
    }
    u.transfers.push_back(t);
    u.cost.push_back(c);
    u.mask.push_back(mask);
    u.idle.push_back(static_cast<char>(t.idle(0) || t.idle(1)));
  }
  return u;
}

}  // namespace duet::core
