// duet — the cost view every task-level method searches over (paper Eqs. 4, 9, 10;
// Algorithm 2's blocked set E_b).
//
// A method never asks the oracle directly; it asks a MotionCosts for
//
//     transfer(w)      = cost(T(w))          Eq. 4 cost of the synchronous transfer w
//     transit(u, v)    = cost(M(u -> v))     Eq. 4 cost of the transit joining u and v
//                                            (kHome for the start / the end, see
//                                            motion_oracle.h)
//
// and +infinity means "this motion may not be used": an arm would carry an object it
// does not reach (such transfers are never queried: only possible transfers enter the
// graphs), the motion is blocked (MotionBlocks), or the planner failed on it.
//
// Two modes (Algorithm 2):
//   kPlanned    every value is a planner query (cached by the oracle, counted once).
//   kEstimated  the values are the oracle's cheap admissible estimates, except that a
//               motion the planner has already answered uses its real answer (its real
//               cost, or +infinity when it failed). Lazy evaluation searches in this
//               mode and plans only the motions of the candidate it gets.
//
// Blocking is the only way a method learns about failures it did not see itself, so
// any method that reads its costs here (TOM, exhaustive, random split, single arm, and
// the MILP when it lands) plugs into lazy evaluation unchanged: blocked motions simply
// cost +infinity (arcs / edges / transfers absent from the model).
//
// Keeps references to the oracle and the blocks (both must outlive it).
#pragma once

#include <array>
#include <limits>
#include <set>

#include <functional>
#include <utility>

#include "duet/core/motion_oracle.h"

namespace duet::core {

inline constexpr double kNoMotion = std::numeric_limits<double>::infinity();

/// Algorithm 2's E_b: transfers and transits that must not be used.
class MotionBlocks {
 public:
  void blockTransfer(const Transfer& t) { transfers_.insert(t.object); }
  void blockTransit(const Transfer& from, const Transfer& to) {
    transits_.insert({from.object[0], from.object[1], to.object[0], to.object[1]});
  }
  bool blocked(const Transfer& t) const { return transfers_.count(t.object) > 0; }
  bool blocked(const Transfer& from, const Transfer& to) const {
    return transits_.count({from.object[0], from.object[1], to.object[0], to.object[1]}) > 0;
  }
  std::size_t numTransfers() const { return transfers_.size(); }
  std::size_t numTransits() const { return transits_.size(); }

 private:
  std::set<std::array<int, kNumArms>> transfers_;
  std::set<std::array<int, 2 * kNumArms>> transits_;
};

enum class CostMode {
  kPlanned,    ///< ask the planner (counted queries)
  kEstimated,  ///< estimates, real answers where already known (lazy evaluation)
};

class MotionCosts {
 public:
  /// `oracle` and `blocks` (may be nullptr: nothing blocked) must outlive this object.
  MotionCosts(MotionOracle& oracle, CostMode mode, const MotionBlocks* blocks = nullptr)
      : oracle_(oracle), mode_(mode), blocks_(blocks) {}

  const Problem& problem() const { return oracle_.problem(); }
  CostMode mode() const { return mode_; }
  MotionOracle& oracle() { return oracle_; }

  /// True when every arm that carries an object in `t` reaches it, and t != kHome.
  bool possible(const Transfer& t) const;
  /// cost(T(t)), or kNoMotion (see the header comment). O(1) plus one query.
  double transfer(const Transfer& t);
  /// cost(M(from -> to)), or kNoMotion. `from` / `to` may be kHome (not both).
  double transit(const Transfer& from, const Transfer& to);

  /// In kPlanned mode, lets the oracle plan these queries in parallel before they are
  /// asked (MotionOracle::prefetch; impossible and blocked ones are left out). Costs and
  /// query counts are unchanged. Does nothing in kEstimated mode.
  void prefetch(const std::vector<Transfer>& transfers,
                const std::vector<std::pair<Transfer, Transfer>>& transits);

  /// Called after every transfer() / transit() (whether it asked the planner, the cache,
  /// the estimate or nothing); the rearrangement driver uses it to report progress.
  /// It must be cheap: it runs once per cost a method reads. Empty: nothing is called.
  void setObserver(std::function<void()> observer) { observer_ = std::move(observer); }

 private:
  double transferValue(const Transfer& t);
  double transitValue(const Transfer& from, const Transfer& to);

  MotionOracle& oracle_;
  CostMode mode_;
  const MotionBlocks* blocks_;
  std::function<void()> observer_;
};

}  // namespace duet::core
