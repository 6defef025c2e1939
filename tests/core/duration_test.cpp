// The time model of the problem file and core/duration.h: defaults, reading and writing
// the optional fields (files without them keep their canonical text), durations by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "duet/core/duration.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"

using namespace duet::core;

namespace {

Pose at(double x, double y) { return Pose::onTable(x, y); }

Problem picker() {
  Problem p;
  p.arms = {Arm::picker("a", at(0.0, 0.5), 0.02), Arm::picker("b", at(1.0, 0.5), 0.02)};
  p.objects = {Object::picker("o", at(0.2, 0.2), at(0.2, 0.8), 0.01),
               Object::picker("q", at(0.8, 0.3), at(0.7, 0.3), 0.01)};
  return p;
}

}  // namespace

TEST_CASE("time model: defaults and the iiwa14 joint speeds", "[core][duration]") {
  const Arm a;
  CHECK(a.max_speed == kDefaultPickerMaxSpeed);
  CHECK_FALSE(a.max_accel);
  const double deg = 3.14159265358979323846 / 180.0;
  const std::array<double, 7> expect{85 * deg,  85 * deg,  100 * deg, 75 * deg,
                                     130 * deg, 135 * deg, 135 * deg};
  for (std::size_t j = 0; j < 7; ++j) CHECK(a.joint_speed[j] == Approx(expect[j]).epsilon(1e-15));
  CHECK(Problem{}.timing.dwell == 0.0);
}

TEST_CASE("time model: optional fields round-trip and absent ones are not written", "[core][duration][io]") {
  const std::string plain = formatProblem(picker());
  CHECK(plain.find("max_speed") == std::string::npos);
  CHECK(plain.find("timing") == std::string::npos);
  CHECK(formatProblem(parseProblem(plain)) == plain);
  Problem p = picker();
  p.arms[1].max_speed = 0.5;
  p.arms[0].max_accel = 2.0;
  p.timing.dwell = 0.25;
  const std::string text = formatProblem(p);
  const Problem back = parseProblem(text);
  CHECK(back.arms[1].max_speed == 0.5);
  CHECK(back.arms[0].max_speed == kDefaultPickerMaxSpeed);
  CHECK(back.arms[0].max_accel == 2.0);
  CHECK_FALSE(back.arms[1].max_accel);
  CHECK(back.timing.dwell == 0.25);
  CHECK(formatProblem(back) == text);
  CHECK(problemDigest(back) != problemDigest(picker()));
  // Bad values name the field.
  std::string bad = text;
  const std::string speed = "\"max_speed\":0.5";
  REQUIRE(bad.find(speed) != std::string::npos);
  bad.replace(bad.find(speed), speed.size(), "\"max_speed\":0");
  CHECK_THROWS_WITH(parseProblem(bad), Catch::Contains("/arms/1/max_speed"));
  std::string zero = text;
  REQUIRE(zero.find("\"dwell\": 0.25") != std::string::npos);
  zero.replace(zero.find("\"dwell\": 0.25"), 13, "\"dwell\": -0.1");
  CHECK_THROWS_WITH(parseProblem(zero), Catch::Contains("/timing/dwell"));
}

TEST_CASE("time model: the Kuka joint speeds in a file", "[core][duration][io]") {
  const Problem k = parseProblemFile(std::string(DUET_TEST_DATA_DIR) + "/kuka-n4-s2026.json");
  CHECK(k.arms[0].joint_speed == Arm::kukaDefaultJointSpeeds());
  Problem slow = k;
  slow.arms[1].joint_speed[3] = 0.5;
  const Problem back = parseProblem(formatProblem(slow));
  CHECK(back.arms[1].joint_speed[3] == 0.5);
  CHECK(back.arms[0].joint_speed == Arm::kukaDefaultJointSpeeds());
  CHECK(formatProblem(k).find("joint_speed") == std::string::npos);
}

TEST_CASE("duration: straight-line plans by hand", "[core][duration]") {
  Problem p = picker();
  p.timing.dwell = 0.5;
  p.arms[1].max_speed = 0.5;
  const Plan plan{{Transfer{{0, 1}}}};
  const Solution s = straightLineSolution(p, plan, PlanSpace::kPaired, "hand");
  // Arm a: 0.2 + 0.36^2.. lengths from the homes; arm b at half speed.
  const double a0 = std::hypot(0.2, 0.3), a1 = 0.6, a2 = std::hypot(0.2, 0.3);
  const double b0 = std::hypot(0.2, 0.2) / 0.5, b1 = 0.1 / 0.5, b2 = std::hypot(0.3, 0.2) / 0.5;
  const double expect = std::max(a0, b0) + std::max(a1, b1) + std::max(a2, b2) + 2 * 0.5;
  // The straight-line solution moves both arms at 1 m/s from t = 0, so its recorded
  // coordination differs from full speed for arm b: the duration re-times it.
  CHECK(armPathTime(p, 1, s.operations[0].arms[1].path) == Approx(b0).epsilon(1e-12));
  CHECK(synchronousDuration(p, s) >= expect - 1e-12);
  // With equal speeds the recorded coordination is full speed: exactly the hand value.
  p.arms[1].max_speed = 1.0;
  const double expect1 = std::max(a0, b0 * 0.5) + std::max(a1, b1 * 0.5) + std::max(a2, b2 * 0.5) + 2 * 0.5;
  CHECK(synchronousDuration(p, s) == Approx(expect1).epsilon(1e-12));
}

TEST_CASE("duration: a Kuka motion is bounded by its slowest joint", "[core][duration]") {
  Problem p;
  p.domain = Domain::kKuka;
  p.arms.resize(2);
  const std::vector<double> a(7, 0.0);
  std::vector<double> b(7, 0.0);
  b[3] = 0.3;  // joint 4, 75 deg/s
  b[0] = 0.3;  // joint 1, 85 deg/s
  CHECK(armMotionTime(p, 0, a, b) == Approx(0.3 / (75 * 3.14159265358979323846 / 180.0)).epsilon(1e-12));
  CHECK_THROWS_AS(armMotionTime(p, 0, a, std::vector<double>{0.0, 0.0}), ModelError);
}
