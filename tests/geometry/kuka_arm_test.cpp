// Kuka LBR iiwa kinematics and top-down IK: checked against closed-form facts of the
// chain (link lengths, the planar case, rigid-motion invariances) and, for the IK,
// against forward kinematics (a certificate), never against the solver's residual.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "duet/geometry/kuka_arm.h"
#include "duet/geometry/polygon.h"  // GeometryError
#include "kuka_test_support.h"

using namespace duet::geometry;
using duet::geometry::test::deg;
using duet::geometry::test::kPi;
using duet::geometry::test::planarBase;
using duet::geometry::test::randomJoints;
using duet::geometry::test::randomRigid;
using duet::geometry::test::Rng;

namespace {

Eigen::Isometry3d someBase() {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translate(Eigen::Vector3d(0.3, -0.2, 0.05));
  b.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  b.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  return b;
}

double gap(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).norm();
}

// Angle between two rotations, from the trace (independent of the library's code).
double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

// The top-down target rotation written out: x = (cos yaw, sin yaw, 0), z = -world z.
Eigen::Matrix3d topDown(double yaw) {
  Eigen::Matrix3d r;
  r << std::cos(yaw), std::sin(yaw), 0.0,  //
      std::sin(yaw), -std::cos(yaw), 0.0,  //
      0.0, 0.0, -1.0;
  return r;
}

}  // namespace

TEST_CASE("kuka fk: q = 0 stands straight up", "[kuka][geometry]") {
  const Eigen::Isometry3d base = someBase();
  KukaArm::Options options;
  options.tool_length = 0.17;
  const KukaArm arm(base, options);
  const auto f = arm.frames(Eigen::VectorXd::Zero(7));
  CHECK((f[7].translation() - base * Eigen::Vector3d(0, 0, 1.306)).norm() < 1e-12);
  CHECK((f[8].translation() - base * Eigen::Vector3d(0, 0, 1.306 + 0.17)).norm() < 1e-12);
  CHECK((f[7].linear().col(2) - base.linear().col(2)).norm() < 1e-12);
  CHECK(gap(arm.tool(Eigen::VectorXd::Zero(7)), f[8]) < 1e-15);
  // Joint 1 sits at the base origin, joints 2-3 at the shoulder, 4-5 at the elbow, 6-7 at the wrist.
  const double height[7] = {0.0, 0.36, 0.36, 0.78, 0.78, 1.18, 1.18};
  for (int i = 0; i < 7; ++i) {
    CHECK((f[i].translation() - base * Eigen::Vector3d(0, 0, height[i])).norm() < 1e-12);
  }
}

TEST_CASE("kuka fk: link lengths hold at random configurations", "[kuka][geometry]") {
  Rng rng(11);
  const KukaArm arm(someBase());
  for (int s = 0; s < 200; ++s) {
    const auto f = arm.frames(randomJoints(rng));
    const auto at = [&](int i) { return f[i].translation(); };
    CHECK((at(1) - at(0)).norm() == Approx(0.36).margin(1e-12));
    CHECK((at(3) - at(1)).norm() == Approx(0.42).margin(1e-12));  // joint 2 - joint 4
    CHECK((at(5) - at(3)).norm() == Approx(0.40).margin(1e-12));  // joint 4 - joint 6
    CHECK((at(7) - at(5)).norm() == Approx(0.126).margin(1e-12));
    CHECK((at(8) - at(7)).norm() == Approx(0.15).margin(1e-12));
    CHECK((at(2) - at(1)).norm() < 1e-12);
    CHECK((at(4) - at(3)).norm() < 1e-12);
    CHECK((at(6) - at(5)).norm() < 1e-12);
    for (const auto& frame : f) {
      const Eigen::Matrix3d r = frame.linear();
      CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    }
  }
}

TEST_CASE("kuka fk: a bent joint 2 tilts the arm within the base x-z plane", "[kuka][geometry]") {
  const Eigen::Isometry3d base = someBase();
  const KukaArm arm(base);
  for (const double theta : {0.3, -0.8, 1.2, deg(110)}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q[1] = theta;
    const auto f = arm.frames(q);
    for (const auto& frame : f) CHECK(std::abs((base.inverse() * frame.translation()).y()) < 1e-12);
    const Eigen::Vector3d flange = base.inverse() * f[7].translation();
    const Eigen::Vector3d expected =
        Eigen::Vector3d(0, 0, 0.36) + 0.946 * Eigen::Vector3d(std::sin(theta), 0, std::cos(theta));
    CHECK((flange - expected).norm() < 1e-12);
    CHECK((flange.x() > 0) == (theta > 0));
  }
}

TEST_CASE("kuka fk: with q3 = q5 = 0 the arm is a planar 3R chain", "[kuka][geometry]") {
  Rng rng(12);
  const Eigen::Isometry3d base = someBase();
  const KukaArm arm(base);
  auto u = [](double t) { return Eigen::Vector3d(std::sin(t), 0.0, std::cos(t)); };
  for (int s = 0; s < 100; ++s) {
    const double a = rng.uniform(-2, 2), b = rng.uniform(-2, 2), c = rng.uniform(-2, 2);
    Eigen::VectorXd q(7);
    q << 0, a, 0, b, 0, c, 0;
    const Eigen::Vector3d expected =
        Eigen::Vector3d(0, 0, 0.36) + 0.42 * u(a) + 0.40 * u(a + b) + (0.126 + 0.15) * u(a + b + c);
    CHECK((base.inverse() * arm.tool(q).translation() - expected).norm() < 1e-12);
  }
}

TEST_CASE("kuka fk: joint 1 turns the whole arm about the base z axis", "[kuka][geometry]") {
  Rng rng(13);
  const Eigen::Isometry3d base = someBase();
  const KukaArm arm(base);
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = randomJoints(rng, 0.5);
    const double a = rng.uniform(-1, 1);
    Eigen::VectorXd turned = q;
    turned[0] += a;
    const Eigen::Isometry3d spin = base * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * base.inverse();
    const auto f = arm.frames(q);
    const auto g = arm.frames(turned);
    for (int i = 0; i < 9; ++i) CHECK(gap(g[i], spin * f[i]) < 1e-12);
  }
}

TEST_CASE("kuka fk: a base transform moves every frame rigidly", "[kuka][geometry]") {
  Rng rng(14);
  const KukaArm a(someBase());
  for (int s = 0; s < 50; ++s) {
    const Eigen::Isometry3d m = randomRigid(rng);
    const KukaArm b(m * someBase());
    const Eigen::VectorXd q = randomJoints(rng);
    const auto fa = a.frames(q);
    const auto fb = b.frames(q);
    for (int i = 0; i < 9; ++i) CHECK(gap(fb[i], m * fa[i]) < 1e-12);
  }
}

TEST_CASE("kuka fk: roll joints spin about their links", "[kuka][geometry]") {
  Rng rng(15);
  const KukaArm arm(someBase());
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = randomJoints(rng);
    const auto f = arm.frames(q);
    // Joint 3 does not move the elbow, joint 5 not the wrist centre, joint 7 not the tool point.
    for (const auto& [joint, frame] : {std::pair{2, 3}, std::pair{4, 5}, std::pair{6, 8}}) {
      Eigen::VectorXd r = q;
      r[joint] += rng.uniform(-1, 1);
      CHECK((arm.frames(r)[frame].translation() - f[frame].translation()).norm() < 1e-12);
    }
  }
}

TEST_CASE("kuka limits: values and withinLimits", "[kuka][geometry]") {
  const Eigen::VectorXd l = duet::geometry::test::limitsRadians();
  CHECK((KukaArm::upperLimits() - l).norm() < 1e-15);
  CHECK((KukaArm::lowerLimits() + l).norm() < 1e-15);
  Rng rng(16);
  for (int s = 0; s < 100; ++s) CHECK(KukaArm::withinLimits(randomJoints(rng)));
  CHECK(KukaArm::withinLimits(l));
  CHECK(KukaArm::withinLimits(-l));
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q[i] = l[i] + 1e-9;
    CHECK_FALSE(KukaArm::withinLimits(q));
    q[i] = -l[i] - 1e-9;
    CHECK_FALSE(KukaArm::withinLimits(q));
    q[i] = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(KukaArm::withinLimits(q));
  }
  CHECK_FALSE(KukaArm::withinLimits(Eigen::VectorXd::Zero(6)));
}

TEST_CASE("kuka capsules follow the frames, the tool capsule ends at the tool point", "[kuka][geometry]") {
  Rng rng(17);
  KukaArm::Options options;
  options.link_radius = 0.07;
  options.tool_radius = 0.03;
  options.tool_length = 0.12;
  const KukaArm arm(someBase(), options);
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = randomJoints(rng);
    const auto f = arm.frames(q);
    const auto c = arm.linkCapsules(q);
    REQUIRE(c.size() == 5);
    const int from[4] = {0, 1, 3, 5};
    const int to[4] = {1, 3, 5, 7};
    for (int i = 0; i < 4; ++i) {
      CHECK((c[i].a - f[from[i]].translation()).norm() < 1e-15);
      CHECK((c[i].b - f[to[i]].translation()).norm() < 1e-15);
      CHECK(c[i].radius == 0.07);
    }
    CHECK((c[4].a - f[7].translation()).norm() < 1e-15);
    CHECK(c[4].radius == 0.03);
    // The far end of the tool capsule, b + r * (tool axis), is the tool point.
    const Eigen::Vector3d axis = (f[8].translation() - f[7].translation()).normalized();
    CHECK((c[4].b + 0.03 * axis - f[8].translation()).norm() < 1e-12);
  }
}

TEST_CASE("kuka arm rejects bad input", "[kuka][geometry]") {
  Eigen::Isometry3d nan_base = Eigen::Isometry3d::Identity();
  nan_base.translation().x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(KukaArm(nan_base), GeometryError);
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.2;
  CHECK_THROWS_AS(KukaArm(sheared), GeometryError);
  KukaArm::Options bad;
  bad.tool_length = 0.0;
  CHECK_THROWS_AS(KukaArm(Eigen::Isometry3d::Identity(), bad), GeometryError);
  bad = {};
  bad.link_radius = -0.1;
  CHECK_THROWS_AS(KukaArm(Eigen::Isometry3d::Identity(), bad), GeometryError);
  const KukaArm arm(Eigen::Isometry3d::Identity());
  CHECK_THROWS_AS(arm.frames(Eigen::VectorXd::Zero(6)), GeometryError);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[3] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(arm.linkCapsules(q), GeometryError);
}

// ---------------------------------------------------------------------------------
// Inverse kinematics.

namespace {

struct IkCase {
  Eigen::Vector3d point;
  double yaw;
};

// Random targets in the annulus 0.45-0.65 m around the base, heights 0.02-0.25 m
// (world frame), random yaw.
std::vector<IkCase> annulusTargets(const Eigen::Isometry3d& base, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<IkCase> out;
  for (int i = 0; i < n; ++i) {
    const double r = rng.uniform(0.45, 0.65);
    const double a = rng.uniform(-kPi, kPi);
    const Eigen::Vector3d centre = base.translation();
    out.push_back(
        {Eigen::Vector3d(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a), rng.uniform(0.02, 0.25)),
         rng.uniform(-kPi, kPi)});
  }
  return out;
}

// The certificate: limits, and FK within the tolerances.
void checkSolution(const KukaArm& arm, const Eigen::VectorXd& q, const IkCase& target,
                   const IkOptions& options) {
  CHECK(KukaArm::withinLimits(q));
  const Eigen::Isometry3d tool = arm.tool(q);
  CHECK((tool.translation() - target.point).norm() <= options.position_tolerance);
  CHECK(rotationAngle(tool.linear(), topDown(target.yaw)) <= options.angle_tolerance);
}

}  // namespace

TEST_CASE("kuka ik: top-down grasps over the reach annulus", "[kuka][geometry][ik]") {
  // Two arms as in the paper, 1.1 m apart facing each other.
  const KukaArm left(planarBase(0.0, 0.0, 0.0));
  const KukaArm right(planarBase(1.1, 0.0, kPi));
  const IkOptions options;
  int solved = 0;
  for (const KukaArm* arm : {&left, &right}) {
    for (const IkCase& t : annulusTargets(arm->base(), 50, arm == &left ? 21 : 22)) {
      const std::optional<Eigen::VectorXd> q =
          topDownIk(*arm, t.point, t.yaw, Eigen::VectorXd::Zero(7), options);
      REQUIRE(q.has_value());
      checkSolution(*arm, *q, t, options);
      ++solved;
    }
  }
  CHECK(solved == 100);
}

TEST_CASE("kuka ik: the NLopt restarts alone also reach the annulus", "[kuka][geometry][ik]") {
  // Without the closed-form starts every solution comes from local solves (seed and
  // random starts); tighter tolerances than the defaults.
  const KukaArm arm(planarBase(0.0, 0.0, 0.3));
  IkOptions options;
  options.closed_form_starts = false;
  options.position_tolerance = 1e-5;
  options.angle_tolerance = 1e-4;
  Eigen::VectorXd seed(7);
  seed << 0.0, 0.5, 0.0, -1.2, 0.0, 0.9, 0.0;
  for (const IkCase& t : annulusTargets(arm.base(), 40, 23)) {
    const std::optional<Eigen::VectorXd> q = topDownIk(arm, t.point, t.yaw, seed, options);
    REQUIRE(q.has_value());
    checkSolution(arm, *q, t, options);
  }
}

TEST_CASE("kuka ik: out of reach gives nullopt", "[kuka][geometry][ik]") {
  const KukaArm arm(planarBase(0.2, 0.1, 0.0));
  CHECK_FALSE(topDownIk(arm, Eigen::Vector3d(1.7, 0.1, 0.1), 0.3, Eigen::VectorXd::Zero(7)).has_value());
  CHECK_FALSE(topDownIk(arm, Eigen::Vector3d(0.2, 1.6, 0.05), -1.0, Eigen::VectorXd::Zero(7)).has_value());
}

TEST_CASE("kuka ik: deterministic, and it keeps to the seed", "[kuka][geometry][ik]") {
  const KukaArm arm(planarBase(0.0, 0.0, 0.0));
  const Eigen::Vector3d p(0.5, 0.2, 0.1);
  const auto a = topDownIk(arm, p, 0.4, Eigen::VectorXd::Zero(7));
  const auto b = topDownIk(arm, p, 0.4, Eigen::VectorXd::Zero(7));
  REQUIRE(a.has_value());
  REQUIRE(b.has_value());
  CHECK(*a == *b);
  // A seed that already solves the target comes back unchanged.
  const auto same = topDownIk(arm, p, 0.4, *a);
  REQUIRE(same.has_value());
  CHECK(*same == *a);
  // A target 1 cm away, seeded with the first solution: a nearby solution.
  const IkCase moved{p + Eigen::Vector3d(0.01, 0.0, 0.0), 0.4};
  const auto near = topDownIk(arm, moved.point, moved.yaw, *a);
  REQUIRE(near.has_value());
  checkSolution(arm, *near, moved, IkOptions{});
  CHECK((*near - *a).cwiseAbs().maxCoeff() < 0.1);
}

TEST_CASE("kuka ik rejects bad input", "[kuka][geometry][ik]") {
  const KukaArm arm(Eigen::Isometry3d::Identity());
  const Eigen::Vector3d p(0.5, 0.0, 0.1);
  CHECK_THROWS_AS(topDownIk(arm, p, 0.0, Eigen::VectorXd::Zero(6)), GeometryError);
  CHECK_THROWS_AS(topDownIk(arm, Eigen::Vector3d(std::nan(""), 0, 0), 0.0, Eigen::VectorXd::Zero(7)),
                  GeometryError);
  CHECK_THROWS_AS(topDownIk(arm, p, std::numeric_limits<double>::infinity(), Eigen::VectorXd::Zero(7)),
                  GeometryError);
  IkOptions bad;
  bad.position_tolerance = 0.0;
  CHECK_THROWS_AS(topDownIk(arm, p, 0.0, Eigen::VectorXd::Zero(7), bad), GeometryError);
  bad = {};
  bad.restarts = -1;
  CHECK_THROWS_AS(topDownIk(arm, p, 0.0, Eigen::VectorXd::Zero(7), bad), GeometryError);
}

TEST_CASE("kuka ik swivel: every branch is a top-down grasp with its elbow on the swivel circle",
          "[kuka][geometry][ik]") {
  const KukaArm left(planarBase(0.0, 0.0, 0.0));
  const KukaArm right(planarBase(1.1, 0.0, kPi));
  const IkOptions options;
  int found = 0, swivels = 0;
  for (const KukaArm* arm : {&left, &right}) {
    for (const IkCase& t : annulusTargets(arm->base(), 20, arm == &left ? 31 : 32)) {
      // Shoulder and wrist centre written out from the chain (world frame).
      const Eigen::Vector3d shoulder = arm->base() * Eigen::Vector3d(0.0, 0.0, 0.360);
      const Eigen::Vector3d wrist = t.point + Eigen::Vector3d(0.0, 0.0, arm->options().tool_length + 0.126);
      for (int i = 0; i < 12; ++i) {
        const double swivel = -kPi + i * kPi / 6.0;
        const std::vector<Eigen::VectorXd> qs =
            topDownIkSwivel(*arm, t.point, t.yaw, swivel, Eigen::VectorXd::Zero(7), options);
        swivels += !qs.empty();
        std::vector<Eigen::Vector3d> elbows;
        for (std::size_t j = 0; j < qs.size(); ++j) {
          checkSolution(*arm, qs[j], t, options);
          const auto f = arm->frames(qs[j]);
          const Eigen::Vector3d elbow = f[3].translation();
          CHECK(std::abs((elbow - shoulder).norm() - 0.420) < 1e-9);
          CHECK(std::abs((wrist - elbow).norm() - 0.400) < 1e-6);
          CHECK((f[5].translation() - wrist).norm() < 1e-4);
          elbows.push_back(elbow);
          if (j > 0) CHECK(qs[j - 1].squaredNorm() <= qs[j].squaredNorm() + 1e-12);  // nearest to 0 first
          ++found;
        }
        // All branches of one swivel share the elbow.
        for (const Eigen::Vector3d& e : elbows) CHECK((e - elbows.front()).norm() < 1e-6);
      }
    }
  }
  CHECK(found > 0);
  CHECK(swivels >= 40 * 12 / 3);  // most swivels of the annulus targets have a branch in the limits
}

TEST_CASE("kuka ik swivel: swivel 0 holds the elbow highest and contains the planar solution",
          "[kuka][geometry][ik]") {
  const KukaArm arm(planarBase(0.0, 0.0, 0.0));
  const Eigen::Vector3d p(0.55, 0.1, 0.05);
  const Eigen::Vector3d shoulder(0.0, 0.0, 0.360);
  const Eigen::Vector3d wrist = p + Eigen::Vector3d(0.0, 0.0, 0.15 + 0.126);
  const Eigen::Vector3d axis = (wrist - shoulder).normalized();
  auto elbow_height = [&](double swivel) {
    const auto qs = topDownIkSwivel(arm, p, 0.3, swivel, Eigen::VectorXd::Zero(7));
    REQUIRE_FALSE(qs.empty());
    return arm.frames(qs.front())[3].translation();
  };
  const Eigen::Vector3d top = elbow_height(0.0);
  for (double s : {-2.0, -1.0, -0.3, 0.3, 1.0, 2.0}) CHECK(elbow_height(s).z() < top.z());
  // Swivel +-s mirror the elbow about the vertical plane through shoulder and wrist.
  const Eigen::Vector3d normal = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d a = elbow_height(0.8), b = elbow_height(-0.8);
  CHECK(std::abs((a - shoulder).dot(normal) + (b - shoulder).dot(normal)) < 1e-9);
  CHECK(std::abs((a - shoulder).dot(normal)) > 0.05);
  // The planar (q3 = q5 = 0) solution is a swivel-0 branch.
  const auto qs = topDownIkSwivel(arm, p, 0.3, 0.0, Eigen::VectorXd::Zero(7));
  bool planar = false;
  for (const Eigen::VectorXd& q : qs) planar = planar || (std::abs(q[2]) < 1e-9 && std::abs(q[4]) < 1e-9);
  CHECK(planar);
  // Out of reach: no branch; bad input throws.
  CHECK(topDownIkSwivel(arm, Eigen::Vector3d(1.7, 0.1, 0.1), 0.3, 0.0, Eigen::VectorXd::Zero(7)).empty());
  CHECK_THROWS_AS(topDownIkSwivel(arm, p, 0.3, std::nan(""), Eigen::VectorXd::Zero(7)), GeometryError);
  CHECK_THROWS_AS(topDownIkSwivel(arm, p, 0.3, 0.0, Eigen::VectorXd::Zero(6)), GeometryError);
}
