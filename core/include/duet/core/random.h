// duet — a small, fully specified random number generator, so that generated
// instances are identical on every machine and standard library (std::mt19937 is
// portable but std::uniform_real_distribution is not).
//
// Xoshiro256** (Blackman & Vigna, "Scrambled linear pseudorandom number generators",
// 2018), state seeded from one 64-bit seed by SplitMix64 (Steele, Lea, Flood 2014).
// uniform01() takes the top 53 bits: k * 2^-53 with k uniform in [0, 2^53), so every
// value is an exact double in [0, 1).
#pragma once

#include <array>
#include <cstdint>

namespace duet::core {

/// SplitMix64 step: advances `state` and returns the next output.
std::uint64_t splitMix64(std::uint64_t& state);

class Xoshiro256 {
 public:
  explicit Xoshiro256(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform double in [0, 1) from the top 53 bits of next().
  double uniform01();
  /// Uniform double in [lo, hi): lo + (hi - lo) * uniform01().
  double uniform(double lo, double hi);

 private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace duet::core
