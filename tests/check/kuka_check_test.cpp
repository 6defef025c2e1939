// The plan checker on Kuka plans: a plan built here from inverse-kinematics grasps
// (valid) and four broken copies of it (each names the rule, the operation and the arm).
// The problem is the two-cube scene of tests/scene/kuka_two_cubes.h.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "duet/check/plan_checker.h"
#include "duet/core/io.h"
#include "duet/core/solution.h"
#include "duet/geometry/kuka_arm.h"
#include "duet/scene/kuka_scene.h"
#include "kuka_two_cubes.h"

using namespace duet;
using test::twoCubes;

namespace {

// A top-down configuration of arm k with the tool `lift` metres above the grasp point
// of the cuboid at `pose`, seeded at `seed`.
Eigen::VectorXd ik(const core::Problem& p, int k, const core::Pose& pose, double lift,
                   const Eigen::VectorXd& seed) {
  const core::Object& o = p.objects[static_cast<std::size_t>(k)];
  const core::Point3 g = core::kukaGraspPoint(pose, o.size);
  const geometry::KukaArm arm = scene::kukaArm(p.arms[static_cast<std::size_t>(k)]);
  const auto q = geometry::topDownIk(arm, Eigen::Vector3d(g.x, g.y, g.z + lift), *pose.yaw, seed);
  REQUIRE(q.has_value());
  return *q;
}

std::vector<double> toStd(const Eigen::VectorXd& q) {
  return std::vector<double>(q.data(), q.data() + q.size());
}

// A path through the configurations at unit joint speed (t = cumulative joint distance).
std::vector<core::Waypoint> pathThrough(const std::vector<Eigen::VectorXd>& qs) {
  std::vector<core::Waypoint> path;
  double t = 0.0;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    if (i > 0) t += (qs[i] - qs[i - 1]).norm();
    path.push_back({t, toStd(qs[i])});
  }
  return path;
}

// Recomputes every operation's cost and the total (paper Eq. 4) after an edit.
void recost(const core::Problem& p, core::Solution& s) {
  double total = 0.0;
  for (core::Operation& op : s.operations) {
    double worst = 0.0;
    for (const core::ArmMotion& m : op.arms) {
      const int picks = op.kind == core::OperationKind::kTransfer && m.object != core::kIdle ? 1 : 0;
      worst = std::max(worst, core::armOperationCost(p.cost, core::arcLength(m.path), picks));
    }
    op.cost = worst;
    total += worst;
  }
  s.cost = total;
}

// Transit to the cubes, one transfer carrying both (lifted 0.15 m on the way), transit home.
struct HandPlan {
  core::Solution solution;
  std::array<std::vector<Eigen::VectorXd>, 2> transfer;  // the configurations of each arm's transfer
};

HandPlan handPlan(const core::Problem& p) {
  HandPlan h;
  h.solution.method = "hand";
  h.solution.space = core::PlanSpace::kPaired;
  core::Operation go, carry, back;
  go.kind = back.kind = core::OperationKind::kTransit;
  carry.kind = core::OperationKind::kTransfer;
  for (int k = 0; k < 2; ++k) {
    const core::Object& o = p.objects[static_cast<std::size_t>(k)];
    const Eigen::VectorXd home = scene::jointVector(p.arms[static_cast<std::size_t>(k)].home_joints);
    const Eigen::VectorXd above_start = ik(p, k, o.start, 0.15, home);
    const Eigen::VectorXd grasp_start = ik(p, k, o.start, 0.0, above_start);
    const Eigen::VectorXd above_goal = ik(p, k, o.goal, 0.15, above_start);
    const Eigen::VectorXd grasp_goal = ik(p, k, o.goal, 0.0, above_goal);
    const auto ku = static_cast<std::size_t>(k);
    go.arms[ku].path = pathThrough({home, above_start, grasp_start});
    h.transfer[ku] = {grasp_start, above_start, above_goal, grasp_goal};
    carry.arms[ku].object = k;
    carry.arms[ku].path = pathThrough(h.transfer[ku]);
    back.arms[ku].path = pathThrough({grasp_goal, above_goal, home});
  }
  h.solution.operations = {go, carry, back};
  recost(p, h.solution);
  return h;
}

std::string listed(const check::CheckReport& r) {
  std::string s;
  for (const check::Violation& v : r.violations)
    s += "op " + std::to_string(v.operation) + " [" + v.rule + "] " + v.message + "\n";
  return s;
}

// Whether the report holds a violation of `rule` in operation `op` whose message names `part`.
bool reports(const check::CheckReport& r, const std::string& rule, int op, const std::string& part) {
  for (const check::Violation& v : r.violations) {
    if (v.rule == rule && v.operation == op && v.message.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("kuka check: a plan built from IK grasps passes", "[check][kuka]") {
  const core::Problem p = twoCubes();
  const HandPlan h = handPlan(p);
  const check::CheckReport r = check::checkSolution(p, h.solution);
  INFO(listed(r));
  CHECK(r.valid());
  // The file round trip keeps it valid (7-joint waypoints).
  const core::Solution back = core::parseSolution(core::formatSolution(h.solution, p), p);
  CHECK(check::checkSolution(p, back).valid());
}

TEST_CASE("kuka check: broken plans name the rule, the operation and the arm", "[check][kuka]") {
  const core::Problem p = twoCubes();
  const HandPlan h = handPlan(p);
  SECTION("a waypoint beyond a joint limit") {
    core::Solution s = h.solution;
    s.operations[0].arms[0].path[1].q[1] = 2.2;  // joint 2: limit 120 deg = 2.094 rad
    recost(p, s);
    const check::CheckReport r = check::checkSolution(p, s);
    INFO(listed(r));
    CHECK(reports(r, "joint-limits", 0, "'left'"));
  }
  SECTION("a transfer that does not end at the goal's grasp") {
    core::Solution s = h.solution;
    auto& path = s.operations[1].arms[1].path;
    path.back().q = path[path.size() - 2].q;  // stops 0.15 m above the goal
    path.back().t += 0.0;
    recost(p, s);
    const check::CheckReport r = check::checkSolution(p, s);
    INFO(listed(r));
    CHECK(reports(r, "path-endpoints", 1, "'right'"));
    CHECK(reports(r, "path-endpoints", 1, "grasp of object 'b' at its goal"));
  }
  SECTION("a path through a block") {
    core::Problem with_block = p;
    // A block around the left arm's tool halfway along its lifted carry.
    const Eigen::VectorXd mid = 0.5 * (h.transfer[0][1] + h.transfer[0][2]);
    const Eigen::Vector3d c = scene::kukaArm(p.arms[0]).tool(mid).translation();
    core::Block b;
    b.centre = core::Pose{c.x(), c.y(), c.z(), 0.0};
    b.size = {0.08, 0.08, 0.08};
    with_block.blocks.push_back(b);
    const check::CheckReport r = check::checkSolution(with_block, h.solution);
    INFO(listed(r));
    CHECK(reports(r, "obstacle-collision", 1, "'left'"));
    CHECK_FALSE(reports(r, "obstacle-collision", 1, "'right'"));
  }
  SECTION("the two arms collide") {
    core::Solution s = h.solution;
    // Halfway through its carry the right arm reaches for the point where the left
    // arm's tool is at that moment.
    auto& left = s.operations[1].arms[0].path;
    auto& right = s.operations[1].arms[1].path;
    const double t = 0.5 * (left[1].t + left[2].t);
    const Eigen::VectorXd left_q = 0.5 * (h.transfer[0][1] + h.transfer[0][2]);
    REQUIRE(left[2].t > left[1].t);
    const Eigen::Vector3d c = scene::kukaArm(p.arms[0]).tool(left_q).translation();
    const auto reach_over =
        geometry::topDownIk(scene::kukaArm(p.arms[1]), c, 0.0, scene::jointVector(right[1].q));
    REQUIRE(reach_over.has_value());
    // Right arm's path: grasp, lift, the reach-over at time t, then the rest, later.
    std::vector<core::Waypoint> changed{right[0], right[1]};
    changed.push_back({std::max(t, right[1].t), toStd(*reach_over)});
    for (std::size_t j = 2; j < right.size(); ++j) {
      changed.push_back(
          {changed.back().t + (scene::jointVector(right[j].q) - scene::jointVector(changed.back().q)).norm(),
           right[j].q});
    }
    right = changed;
    recost(p, s);
    const check::CheckReport r = check::checkSolution(p, s);
    INFO(listed(r));
    CHECK(reports(r, "arm-collision", 1, "'left' and 'right'"));
  }
}
