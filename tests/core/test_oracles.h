// Test oracles: the straight-line picker oracle, except that a chosen set of transfers
// and transits fails (explicitly listed, or a pseudo-random fraction of all motions
// decided by a hash of the motion and a seed, so that the same motion always fails).
#pragma once

#include <cstdint>
#include <set>
#include <tuple>

#include "duet/core/motion_oracle.h"

namespace duet::test {

class FailingOracle : public core::StraightLineOracle {
 public:
  struct Options {
    double random_fraction = 0.0;  ///< fraction of all motions that fail, in [0, 1]
    std::uint64_t seed = 1;
  };
  FailingOracle(const core::Problem& problem, const Options& options)
      : StraightLineOracle(problem), options_(options) {}

  void failTransfer(const core::Transfer& t) { transfers_.insert(t.object); }
  void failTransit(const core::Transfer& from, const core::Transfer& to) {
    transits_.insert({from.object[0], from.object[1], to.object[0], to.object[1]});
  }

  /// Whether the motion fails (the oracle's ground truth, used by tests to verify plans).
  bool fails(const core::Transfer& t) const {
    return transfers_.count(t.object) > 0 || drawn(0x7f4a7c15u, t.object[0], t.object[1], -2, -2);
  }
  bool fails(const core::Transfer& from, const core::Transfer& to) const {
    return transits_.count({from.object[0], from.object[1], to.object[0], to.object[1]}) > 0 ||
           drawn(0x3c6ef372u, from.object[0], from.object[1], to.object[0], to.object[1]);
  }

 protected:
  core::MotionResult computeTransfer(const core::Transfer& t) override {
    if (fails(t)) return {core::MotionStatus::kFailed, {0.0, 0.0}};
    return StraightLineOracle::computeTransfer(t);
  }
  core::MotionResult computeTransit(const core::Transfer& from, const core::Transfer& to) override {
    if (fails(from, to)) return {core::MotionStatus::kFailed, {0.0, 0.0}};
    return StraightLineOracle::computeTransit(from, to);
  }

 private:
  bool drawn(std::uint64_t salt, int a, int b, int c, int d) const {
    if (options_.random_fraction <= 0.0) return false;
    std::uint64_t h = options_.seed * 0x9e3779b97f4a7c15ull + salt;
    for (int v : {a, b, c, d}) {
      h ^= static_cast<std::uint64_t>(v + 3) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xbf58476d1ce4e5b9ull;
      h ^= h >> 31;
    }
    return static_cast<double>(h >> 11) * 0x1.0p-53 < options_.random_fraction;
  }

  Options options_;
  std::set<std::array<int, 2>> transfers_;
  std::set<std::array<int, 4>> transits_;
};

}  // namespace duet::test
