// The RNG against an independent reference implementation of SplitMix64 and
// Xoshiro256** (values computed with a separate Python implementation of the
// published algorithms), and the picker generator: determinism (golden file) and its
// errors. That generated instances pass the complete reader (core's and the geometric
// validation) is tested with the scene, tests/scene/picker_generator_test.cpp.
#include <catch2/catch.hpp>

#include <string>

#include "duet/core/io.h"
#include "duet/core/picker_generator.h"
#include "duet/core/random.h"

using namespace duet::core;

TEST_CASE("rng: SplitMix64 and Xoshiro256** match the reference", "[core][rng]") {
  std::uint64_t state = 0;
  CHECK(splitMix64(state) == 0xe220a8397b1dcdafULL);
  Xoshiro256 rng(2026);
  CHECK(rng.next() == 0x92e011592e98ae15ULL);
  CHECK(rng.next() == 0x489f37946d6d18d8ULL);
  CHECK(rng.next() == 0xd0009e279d9cdedaULL);
  Xoshiro256 again(2026);
  CHECK(again.uniform01() == 0.5737315027932676);  // (0x92e0...ae15 >> 11) * 2^-53
  for (int i = 0; i < 10000; ++i) {
    const double u = again.uniform01();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
  }
}

TEST_CASE("generator: golden file for one seed", "[core][generator]") {
  PickerGeneratorOptions o;
  o.objects = 8;
  o.seed = 2026;
  o.obstacles = 2;
  o.pick_drop = 0.05;
  o.split_reach = true;
  const std::string golden = readTextFile(std::string(DUET_TEST_DATA_DIR) + "/picker-n8-s2026.json");
  CHECK(formatProblem(generatePicker(o)) == golden);
  // A different seed gives a different instance.
  o.seed = 2027;
  CHECK(formatProblem(generatePicker(o)) != golden);
}

TEST_CASE("generator: too crowded a table is an error, not a loop", "[core][generator]") {
  PickerGeneratorOptions o;
  o.objects = 500;
  o.object_radius = 0.05;
  o.max_attempts = 200;
  CHECK_THROWS_AS(generatePicker(o), ModelError);
  o.objects = -1;
  CHECK_THROWS_AS(generatePicker(o), ModelError);
}
