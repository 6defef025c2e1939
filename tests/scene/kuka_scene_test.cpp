// The Kuka scene against the arm model of geometry/: core's joint limits and the home
// tool point agree with geometry::KukaArm, the problem validation (homes, blocks), and
// the generator with the real hooks (grasps exist, forward kinematics confirms them).
#include <catch2/catch.hpp>

#include <string>

#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/core/kuka_generator.h"
#include "duet/geometry/kuka_arm.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/problem_validation.h"
#include "kuka_two_cubes.h"

using namespace duet;
using test::twoCubes;

TEST_CASE("kuka model: core's joint limits and the q = 0 tool point agree with geometry's arm",
          "[scene][kuka]") {
  const Eigen::VectorXd lo = geometry::KukaArm::lowerLimits(), hi = geometry::KukaArm::upperLimits();
  REQUIRE(hi.size() == core::kKukaJoints);
  for (int j = 0; j < core::kKukaJoints; ++j) {
    CHECK(hi[j] == Approx(core::kukaJointLimit(j)).epsilon(1e-12));
    CHECK(lo[j] == Approx(-core::kukaJointLimit(j)).epsilon(1e-12));
  }
  // The generator test's stand-in hook (straight up: 1.306 m to the flange, 0.15 m tool).
  const core::Problem p = twoCubes();
  CHECK(p.arms[0].home.x == Approx(-0.55).margin(1e-12));
  CHECK(p.arms[0].home.y == Approx(0.0).margin(1e-12));
  CHECK(p.arms[0].home.z == Approx(1.456).margin(1e-12));
  CHECK(p.arms[1].home.x == Approx(0.55).margin(1e-12));
}

TEST_CASE("kuka validation: homes must match the kinematics, blocks keep off footprints", "[scene][kuka]") {
  const core::Problem p = twoCubes();
  REQUIRE_NOTHROW(scene::validateProblemGeometry(p, "two.json"));
  {
    core::Problem bad = p;
    bad.arms[1].home.z -= 0.01;
    try {
      scene::validateProblemGeometry(bad, "two.json");
      FAIL("no error");
    } catch (const core::InputError& e) {
      CHECK(e.pointer() == "/arms/1/home");
    }
  }
  {
    core::Problem bad = p;
    core::Block b;
    b.centre = core::Pose{0.05, 0.24, 0.05, 0.7};  // 2 cm from b's start centre, 0.1 m high
    b.size = {0.04, 0.04, 0.1};
    bad.blocks.push_back(b);
    try {
      scene::validateProblemGeometry(bad, "two.json");
      FAIL("no error");
    } catch (const core::InputError& e) {
      CHECK(e.pointer() == "/objects/1/start");
      CHECK(std::string(e.what()).find("block 0") != std::string::npos);
    }
    bad.blocks[0].centre.z = 0.25;  // above the cube (0 .. 0.1): no longer in the way of the footprint
    CHECK_NOTHROW(scene::validateProblemGeometry(bad, "two.json"));
  }
}

TEST_CASE("kuka generator with the real hooks: grasps exist and the file validates",
          "[scene][generator][kuka]") {
  core::KukaGeneratorOptions o;
  o.objects = 3;
  o.seed = 11;
  o.blocks = 1;
  o.home_tool_point = scene::homeToolPoint;
  o.pose_reachable = scene::kukaReachabilityHook();
  const core::Problem p = core::parseProblem(core::formatProblem(core::generateKuka(o)), "gen");
  REQUIRE_NOTHROW(scene::validateProblemGeometry(p, "gen"));
  const scene::KukaReachability reach(p);
  for (const core::Object& obj : p.objects) {
    for (const core::Pose& pose : {obj.start, obj.goal}) {
      for (int k = 0; k < 2; ++k) {
        const auto q = reach.grasp(k, pose, obj.size);
        REQUIRE(q.has_value());
        // Independently of the IK's own tolerance test: forward kinematics puts the tool
        // at the top face's centre, pointing down.
        const Eigen::Isometry3d tool = scene::kukaArm(p.arms[static_cast<std::size_t>(k)]).tool(*q);
        const core::Point3 g = core::kukaGraspPoint(pose, obj.size);
        CHECK((tool.translation() - Eigen::Vector3d(g.x, g.y, g.z)).norm() < 1e-3);
        CHECK(tool.linear().col(2).z() < -0.999);
      }
    }
  }
}

TEST_CASE("kuka generator with the real hooks: n = 12 on every seed 1..20", "[scene][generator][kuka]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    core::KukaGeneratorOptions o;
    o.objects = 12;
    o.seed = seed;
    o.home_tool_point = scene::homeToolPoint;
    o.pose_reachable = scene::kukaReachabilityHook();
    core::Problem p;
    REQUIRE_NOTHROW(p = core::parseProblem(core::formatProblem(core::generateKuka(o)), "gen"));
    REQUIRE(p.numObjects() == 12);
    REQUIRE_NOTHROW(scene::validateProblemGeometry(p, "gen"));
    const scene::KukaReachability reach(p);
    for (const core::Object& obj : p.objects) {
      for (const core::Pose& pose : {obj.start, obj.goal}) {
        CHECK(reach.grasp(0, pose, obj.size).has_value());
        CHECK(reach.grasp(1, pose, obj.size).has_value());
      }
    }
  }
}

TEST_CASE("kuka reachability layout with the real hooks: no single-arm plan exists",
          "[scene][generator][kuka]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    core::KukaGeneratorOptions o;
    o.objects = 8;
    o.seed = seed;
    o.layout = core::KukaLayout::kReachability;
    o.home_tool_point = scene::homeToolPoint;
    o.pose_reachable = scene::kukaReachabilityHook();
    const core::Problem p = core::parseProblem(core::formatProblem(core::generateKuka(o)), "gen");
    REQUIRE_NOTHROW(scene::validateProblemGeometry(p, "gen"));
    const scene::KukaReachability reach(p);
    // For each arm an object whose start that arm cannot grasp (inverse kinematics finds
    // nothing), so neither arm alone can move every object.
    for (int k = 0; k < 2; ++k) {
      bool some_unreachable = false;
      for (const core::Object& obj : p.objects) {
        if (!reach.grasp(k, obj.start, obj.size).has_value()) some_unreachable = true;
        CHECK(reach.grasp(k, obj.goal, obj.size).has_value());  // the middle table: both arms
      }
      CHECK(some_unreachable);
    }
    for (const core::Object& obj : p.objects) {
      // Each start is grasped by exactly one arm.
      CHECK(reach.grasp(0, obj.start, obj.size).has_value() !=
            reach.grasp(1, obj.start, obj.size).has_value());
    }
  }
}
