// ArmCollisionWorld against independent references written here: the exact
// segment-segment distance (closed form), the segment-box distance (golden-section
// search of the point-box distance, a convex function along the segment) and the
// separating-axis test for box-box pairs; plus placements known from kinematics.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "duet/geometry/arm_collision.h"
#include "duet/geometry/polygon.h"  // GeometryError
#include "kuka_test_support.h"

using namespace duet::geometry;
using duet::geometry::test::deg;
using duet::geometry::test::kPi;
using duet::geometry::test::planarBase;
using duet::geometry::test::randomJoints;
using duet::geometry::test::Rng;
using V3 = Eigen::Vector3d;

namespace {

// --- references -------------------------------------------------------------------

double pointSegment(const V3& p, const V3& a, const V3& b) {
  const V3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// min over s, t in [0, 1] of |a0 + s (a1 - a0) - b0 - t (b1 - b0)|: the squared
// distance is a convex quadratic, so its minimum is the interior stationary point
// when that lies in the unit square, otherwise on an edge of the square, i.e. an
// endpoint of one segment against the other segment.
double segmentSegment(const V3& a0, const V3& a1, const V3& b0, const V3& b1) {
  double best = std::min({pointSegment(a0, b0, b1), pointSegment(a1, b0, b1), pointSegment(b0, a0, a1),
                          pointSegment(b1, a0, a1)});
  const V3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.dot(d1), e = d2.dot(d2), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
  const double denom = a * e - b * b;
  if (denom > 1e-14 * a * e && denom > 0.0) {
    const double s = (b * f - c * e) / denom;
    const double t = (a * f - b * c) / denom;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0)
      best = std::min(best, (a0 + s * d1 - b0 - t * d2).norm());
  }
  return best;
}

double pointBox(const V3& p, const Box3& box) {
  const V3 local = box.pose.inverse() * p;
  return (local.cwiseAbs() - box.half_extents).cwiseMax(0.0).norm();
}

double segmentBox(const V3& a, const V3& b, const Box3& box) {
  auto f = [&](double t) { return pointBox(a + t * (b - a), box); };
  double lo = 0.0, hi = 1.0;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 120; ++i) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    if (f(m1) <= f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

// Separating-axis test of two boxes: the largest gap over the 15 candidate axes
// (> 0: disjoint, <= 0: they meet; for overlapping boxes minus the penetration depth).
double boxBoxGap(const Box3& p, const Box3& q) {
  const Eigen::Matrix3d ra = p.pose.linear(), rb = q.pose.linear();
  const V3 d = q.pose.translation() - p.pose.translation();
  std::vector<V3> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(ra.col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(rb.col(i));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const V3 c = ra.col(i).cross(rb.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  double best = -std::numeric_limits<double>::infinity();
  for (const V3& n : axes) {
    double radius = 0.0;
    for (int i = 0; i < 3; ++i) {
      radius +=
          p.half_extents[i] * std::abs(n.dot(ra.col(i))) + q.half_extents[i] * std::abs(n.dot(rb.col(i)));
    }
    best = std::max(best, std::abs(n.dot(d)) - radius);
  }
  return best;
}

Box3 worldBox(const Eigen::Isometry3d& pose, const V3& half) {
  Box3 b;
  b.pose = pose;
  b.half_extents = half;
  return b;
}

// The scene of the tests: the table slab written out again.
struct Scene {
  Eigen::Vector2d table_min{0.15, -0.6};
  Eigen::Vector2d table_max{0.95, 0.6};
  ArmCollisionWorld::Options options;
  std::vector<Box3> obstacles;

  Box3 slab(double drop = 0.0) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    const Eigen::Vector2d c = 0.5 * (table_min + table_max);
    pose.translation() = V3(c.x(), c.y(), -0.5 * options.table_thickness - drop);
    return worldBox(pose, V3(0.5 * (table_max.x() - table_min.x()) + options.table_margin,
                             0.5 * (table_max.y() - table_min.y()) + options.table_margin,
                             0.5 * options.table_thickness));
  }
};

std::array<KukaArm, 2> facingArms() {
  return {KukaArm(planarBase(0.0, 0.0, 0.0)), KukaArm(planarBase(1.1, 0.0, kPi))};
}

// Reference margin of an arm alone: the smallest (distance - required distance)
// over every test arm_collision.h lists; free iff >= 0. Box-box pairs use the
// separating-axis gap, so callers use clearance 0 when a held box is present.
double armMargin(const KukaArm& arm, const Eigen::VectorXd& q, const std::optional<Box3>& held,
                 const Scene& s) {
  const double gap = s.options.clearance;
  const std::vector<Capsule> c = arm.linkCapsules(q);
  double m = std::numeric_limits<double>::infinity();
  const Box3 slab = s.slab();
  for (int i = 1; i < 5; ++i) m = std::min(m, segmentBox(c[i].a, c[i].b, slab) - c[i].radius - gap);
  for (const Box3& o : s.obstacles) {
    for (const Capsule& link : c) m = std::min(m, segmentBox(link.a, link.b, o) - link.radius - gap);
  }
  const std::pair<int, int> self[5] = {{0, 2}, {0, 3}, {0, 4}, {1, 3}, {1, 4}};
  for (const auto& [i, j] : self) {
    m = std::min(m, segmentSegment(c[i].a, c[i].b, c[j].a, c[j].b) - c[i].radius - c[j].radius - gap);
  }
  if (held) {
    const Box3 h = worldBox(arm.tool(q) * held->pose, held->half_extents);
    m = std::min(m, boxBoxGap(h, s.slab(s.options.contact_slack)));
    for (const Box3& o : s.obstacles) m = std::min(m, boxBoxGap(h, o) - gap);
    for (int i = 0; i < 3; ++i) m = std::min(m, segmentBox(c[i].a, c[i].b, h) - c[i].radius - gap);
  }
  return m;
}

// Reference margin between the two arms. The box-box pair (both arms holding) uses
// the separating-axis gap, so callers give arm 1 a box only at clearance 0.
double pairMargin(const std::array<KukaArm, 2>& arms, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                  const std::optional<Box3>& held0, const std::optional<Box3>& held1, double gap) {
  const std::vector<Capsule> a = arms[0].linkCapsules(q0);
  const std::vector<Capsule> b = arms[1].linkCapsules(q1);
  double m = std::numeric_limits<double>::infinity();
  for (const Capsule& x : a) {
    for (const Capsule& y : b)
      m = std::min(m, segmentSegment(x.a, x.b, y.a, y.b) - x.radius - y.radius - gap);
  }
  std::optional<Box3> h0, h1;
  if (held0) h0 = worldBox(arms[0].tool(q0) * held0->pose, held0->half_extents);
  if (held1) h1 = worldBox(arms[1].tool(q1) * held1->pose, held1->half_extents);
  if (h0) {
    for (const Capsule& y : b) m = std::min(m, segmentBox(y.a, y.b, *h0) - y.radius - gap);
  }
  if (h1) {
    for (const Capsule& x : a) m = std::min(m, segmentBox(x.a, x.b, *h1) - x.radius - gap);
  }
  if (h0 && h1) m = std::min(m, boxBoxGap(*h0, *h1) - gap);
  return m;
}

Box3 randomHeld(Rng& rng) {
  const V3 half(rng.uniform(0.02, 0.06), rng.uniform(0.02, 0.06), rng.uniform(0.015, 0.05));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(
      V3(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), half.z()));  // top face at the tool point
  pose.rotate(Eigen::AngleAxisd(rng.uniform(-kPi, kPi), V3::UnitZ()));
  return worldBox(pose, half);
}

constexpr double kBand = 1e-6;  // the boundary band where either answer is right

// An arm leaning towards the other one (joint 1 within +-0.8 rad of facing it, joint
// 2 tilting forward), the other joints anywhere within their limits: two such arms
// 1.1 m apart often meet.
Eigen::VectorXd leaningJoints(Rng& rng) {
  Eigen::VectorXd q = randomJoints(rng);
  q[0] = rng.uniform(-0.4, 0.4);
  q[1] = rng.uniform(0.4, 1.6);
  q[3] = rng.uniform(-0.6, 0.6);
  q[5] = rng.uniform(-0.6, 0.6);
  return q;
}

// A folded arm: joints 4 and 6 bent by 80-120 degrees either way, so that the wrist
// and the tool come back towards the upper arm and the base column.
Eigen::VectorXd foldedJoints(Rng& rng) {
  Eigen::VectorXd q = randomJoints(rng);
  const double side = rng.uniform(0, 1) < 0.5 ? -1.0 : 1.0;
  q[2] = rng.uniform(-0.4, 0.4);
  q[4] = rng.uniform(-0.4, 0.4);
  for (const int i : {3, 5}) q[i] = side * rng.uniform(deg(80), deg(120));
  return q;
}

}  // namespace

// --- the references themselves --------------------------------------------------

TEST_CASE("collision references: closed-form cases", "[kuka][geometry][collision]") {
  // Skew perpendicular segments 0.5 apart.
  CHECK(segmentSegment(V3(-1, 0, 0), V3(1, 0, 0), V3(0, -1, 0.5), V3(0, 1, 0.5)) ==
        Approx(0.5).margin(1e-15));
  // Parallel overlapping segments 0.3 apart; parallel disjoint ones: endpoint distance.
  CHECK(segmentSegment(V3(0, 0, 0), V3(1, 0, 0), V3(0.5, 0.3, 0), V3(2, 0.3, 0)) ==
        Approx(0.3).margin(1e-15));
  CHECK(segmentSegment(V3(0, 0, 0), V3(1, 0, 0), V3(2, 0.3, 0), V3(3, 0.3, 0)) ==
        Approx(std::hypot(1.0, 0.3)).margin(1e-15));
  // A unit cube at the origin, a segment above a corner edge.
  const Box3 cube = worldBox(Eigen::Isometry3d::Identity(), V3(0.5, 0.5, 0.5));
  CHECK(segmentBox(V3(-2, 0.8, 0.9), V3(2, 0.8, 0.9), cube) == Approx(std::hypot(0.3, 0.4)).margin(1e-12));
  CHECK(segmentBox(V3(-2, 0, 0), V3(2, 0, 0), cube) == 0.0);
  Eigen::Isometry3d shifted = Eigen::Isometry3d::Identity();
  shifted.translation() = V3(1.2, 0, 0);
  CHECK(boxBoxGap(cube, worldBox(shifted, V3(0.5, 0.5, 0.5))) == Approx(0.2).margin(1e-15));
  shifted.translation() = V3(0.9, 0, 0);
  CHECK(boxBoxGap(cube, worldBox(shifted, V3(0.5, 0.5, 0.5))) == Approx(-0.1).margin(1e-15));
}

// --- random configurations against the references ----------------------------------

TEST_CASE("pairFree equals the exact reference on random configurations", "[kuka][geometry][collision]") {
  const std::array<KukaArm, 2> arms = facingArms();
  for (const double clearance : {0.0, 0.03}) {
    Scene scene;
    scene.options.clearance = clearance;
    const ArmCollisionWorld world(arms, scene.table_min, scene.table_max, {}, scene.options);
    Rng rng(clearance == 0.0 ? 31 : 32);
    int free = 0, blocked = 0, boundary = 0;
    for (int s = 0; s < 500; ++s) {
      const Eigen::VectorXd q0 = s % 4 == 0 ? randomJoints(rng) : leaningJoints(rng);
      const Eigen::VectorXd q1 = s % 4 == 0 ? randomJoints(rng) : leaningJoints(rng);
      std::optional<Box3> held, held1;
      if (s % 2 == 1) held = randomHeld(rng);
      if (clearance == 0.0 && s % 3 == 1) held1 = randomHeld(rng);
      const double margin = pairMargin(arms, q0, q1, held, held1, clearance);
      const bool answer = world.pairFree(q0, q1, held, held1);
      if (std::abs(margin) < kBand) {
        ++boundary;
        continue;
      }
      INFO("sample " << s << " clearance " << clearance << " reference margin " << margin);
      CHECK(answer == (margin >= 0.0));
      (margin >= 0.0 ? free : blocked) += 1;
    }
    CHECK(boundary <= 2);
    CHECK(free >= 50);
    CHECK(blocked >= 50);
  }
}

TEST_CASE("armFree equals the exact reference on random scenes", "[kuka][geometry][collision]") {
  const std::array<KukaArm, 2> arms = facingArms();
  for (const double clearance : {0.0, 0.02}) {
    Rng rng(clearance == 0.0 ? 41 : 42);
    int free = 0, blocked = 0, boundary = 0;
    for (int s = 0; s < 500; ++s) {
      Scene scene;
      scene.options.clearance = clearance;
      for (int o = 0; o < 3; ++o) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translate(V3(rng.uniform(0.2, 0.9), rng.uniform(-0.5, 0.5), rng.uniform(0.05, 0.6)));
        pose.rotate(Eigen::AngleAxisd(rng.uniform(-kPi, kPi),
                                      V3(rng.uniform(-1, 1), rng.uniform(-1, 1), 1).normalized()));
        scene.obstacles.push_back(
            worldBox(pose, V3(rng.uniform(0.03, 0.12), rng.uniform(0.03, 0.12), rng.uniform(0.03, 0.12))));
      }
      const ArmCollisionWorld world(arms, scene.table_min, scene.table_max, scene.obstacles, scene.options);
      const int k = s % 2;
      const Eigen::VectorXd q = randomJoints(rng);
      // Held boxes only at clearance 0 (the box-box reference is the separating-axis gap).
      std::optional<Box3> held;
      if (clearance == 0.0 && s % 3 != 0) held = randomHeld(rng);
      const double margin = armMargin(arms[k], q, held, scene);
      const bool answer = world.armFree(k, q, held);
      if (std::abs(margin) < kBand) {
        ++boundary;
        continue;
      }
      INFO("sample " << s << " arm " << k << " clearance " << clearance << " reference margin " << margin);
      CHECK(answer == (margin >= 0.0));
      (margin >= 0.0 ? free : blocked) += 1;
    }
    CHECK(boundary <= 2);
    CHECK(free >= 50);
    CHECK(blocked >= 50);
  }
}

TEST_CASE("armFree finds self-collisions the reference finds", "[kuka][geometry][collision]") {
  // No table under the arm and no obstacles: only self-collision remains.
  const std::array<KukaArm, 2> arms = facingArms();
  Scene scene;
  scene.table_min = Eigen::Vector2d(5.0, 5.0);
  scene.table_max = Eigen::Vector2d(6.0, 6.0);
  const ArmCollisionWorld world(arms, scene.table_min, scene.table_max, {}, scene.options);
  Rng rng(43);
  int self = 0;
  for (int s = 0; s < 2000; ++s) {
    const Eigen::VectorXd q = foldedJoints(rng);
    const double margin = armMargin(arms[0], q, std::nullopt, scene);
    if (std::abs(margin) < kBand) continue;
    INFO("sample " << s << " reference margin " << margin);
    CHECK(world.armFree(0, q) == (margin >= 0.0));
    if (margin < 0.0) ++self;
  }
  CHECK(self >= 20);
}

// --- placements known from kinematics --------------------------------------------

TEST_CASE("a box around the forearm blocks the arm, moved away it does not", "[kuka][geometry][collision]") {
  const std::array<KukaArm, 2> arms = facingArms();
  Scene scene;
  Eigen::VectorXd q(7);
  q << 0.3, 0.5, 0.0, -1.2, 0.0, 0.0, 0.0;  // q3 = q5 = 0: every link in one vertical plane
  const auto f = arms[0].frames(q);
  const V3 elbow = f[3].translation(), wrist = f[5].translation();
  const V3 mid = 0.5 * (elbow + wrist);
  const V3 along = (wrist - elbow).normalized();
  const V3 normal(-std::sin(0.3), std::cos(0.3), 0.0);  // normal of the arm's plane
  REQUIRE(std::abs(normal.dot(along)) < 1e-12);
  auto worldWith = [&](const Box3& box, double clearance) {
    ArmCollisionWorld::Options options;
    options.clearance = clearance;
    return ArmCollisionWorld(arms, scene.table_min, scene.table_max, {box}, options);
  };
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = normal;
  pose.linear().col(1) = along;
  pose.linear().col(2) = normal.cross(along);
  const V3 half(0.05, 0.05, 0.05);
  REQUIRE(ArmCollisionWorld(arms, scene.table_min, scene.table_max, {}, {}).armFree(0, q));

  pose.translation() = mid;
  CHECK_FALSE(worldWith(worldBox(pose, half), 0.0).armFree(0, q));
  pose.translation() = mid + V3(0.0, 2.0, 0.0);
  CHECK(worldWith(worldBox(pose, half), 0.0).armFree(0, q));
  // Beside the forearm, its face 0.01 m from the capsule surface (radius 0.08).
  pose.translation() = mid + (0.08 + 0.01 + 0.05) * normal;
  CHECK(worldWith(worldBox(pose, half), 0.0).armFree(0, q));
  CHECK(worldWith(worldBox(pose, half), 0.005).armFree(0, q));
  CHECK_FALSE(worldWith(worldBox(pose, half), 0.02).armFree(0, q));
  // The other arm is not affected by arm 0's obstacle test, and pairFree ignores obstacles.
  pose.translation() = mid;
  const ArmCollisionWorld blocked = worldWith(worldBox(pose, half), 0.0);
  CHECK(blocked.pairFree(q, Eigen::VectorXd::Zero(7)));
  const std::int64_t before = blocked.shapeTests();
  CHECK_FALSE(blocked.armFree(0, q));
  CHECK(blocked.shapeTests() > before);
}

TEST_CASE("the arm bent down into the table is not free", "[kuka][geometry][collision]") {
  const std::array<KukaArm, 2> arms = facingArms();
  Scene scene;
  scene.table_max = Eigen::Vector2d(1.2, 0.6);
  const ArmCollisionWorld world(arms, scene.table_min, scene.table_max, {}, scene.options);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[1] = deg(110);
  REQUIRE(arms[0].tool(q).translation().z() < 0.0);
  CHECK_FALSE(world.armFree(0, q));
  q[1] = deg(30);
  CHECK(world.armFree(0, q));
  // The same for arm 1, bent towards arm 0 (its base +x is world -x).
  q[1] = deg(110);
  REQUIRE(arms[1].tool(q).translation().z() < 0.0);
  CHECK_FALSE(world.armFree(1, q));
}

TEST_CASE("a held box may rest on the table but not sink into it", "[kuka][geometry][collision]") {
  const std::array<KukaArm, 2> arms = facingArms();
  Scene scene;  // contact_slack 1 mm
  const ArmCollisionWorld world(arms, scene.table_min, scene.table_max, {}, scene.options);
  const V3 half(0.03, 0.04, 0.025);
  Box3 held;
  held.half_extents = half;
  held.pose = Eigen::Isometry3d::Identity();
  held.pose.translation() = V3(0, 0, half.z());  // top face at the tool point, the box below it
  auto atHeight = [&](double bottom) {
    const V3 point(0.55, 0.1, bottom + 2.0 * half.z());
    // Seeded with an elbow-up reaching pose (leaning forward, forearm down, flange down).
    Eigen::VectorXd seed(7);
    seed << 0.0, 0.6, 0.0, 1.4, 0.0, 1.14, 0.0;
    const auto q = topDownIk(arms[0], point, 0.3, seed);
    REQUIRE(q.has_value());
    REQUIRE(world.armFree(0, *q));  // the arm itself is free
    // The box's lowest corner, from kinematics.
    const Eigen::Isometry3d box = arms[0].tool(*q) * held.pose;
    double lowest = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 8; ++c) {
      const V3 corner((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(), (c & 4 ? 1 : -1) * half.z());
      lowest = std::min(lowest, (box * corner).z());
    }
    CHECK(lowest == Approx(bottom).margin(2e-4));
    return world.armFree(0, *q, held);
  };
  CHECK(atHeight(0.0));
  CHECK(atHeight(-0.0005));  // within contact_slack
  CHECK_FALSE(atHeight(-0.005));
  CHECK(atHeight(0.01));
  // No clearance applies between the held box and the table: with a 2 cm clearance
  // the resting box is still free, and the sunk one still is not.
  ArmCollisionWorld::Options wide = scene.options;
  wide.clearance = 0.02;
  const ArmCollisionWorld spaced(arms, scene.table_min, scene.table_max, {}, wide);
  Eigen::VectorXd seed(7);
  seed << 0.0, 0.6, 0.0, 1.4, 0.0, 1.14, 0.0;
  for (const double bottom : {0.0, -0.005}) {
    const auto q = topDownIk(arms[0], V3(0.55, 0.1, bottom + 2.0 * half.z()), 0.3, seed);
    REQUIRE(q.has_value());
    REQUIRE(spaced.armFree(0, *q));
    CHECK(spaced.armFree(0, *q, held) == (bottom == 0.0));
  }
}

TEST_CASE("arm collision world rejects bad input", "[kuka][geometry][collision]") {
  const std::array<KukaArm, 2> arms = facingArms();
  const Eigen::Vector2d lo(0.15, -0.6), hi(0.95, 0.6);
  ArmCollisionWorld::Options bad;
  bad.clearance = -0.01;
  CHECK_THROWS_AS(ArmCollisionWorld(arms, lo, hi, {}, bad), GeometryError);
  bad = {};
  bad.table_thickness = 0.0;
  CHECK_THROWS_AS(ArmCollisionWorld(arms, lo, hi, {}, bad), GeometryError);
  CHECK_THROWS_AS(ArmCollisionWorld(arms, hi, lo, {}, {}), GeometryError);
  Box3 negative;
  negative.half_extents = V3(0.1, -0.1, 0.1);
  CHECK_THROWS_AS(ArmCollisionWorld(arms, lo, hi, {negative}, {}), GeometryError);
  const ArmCollisionWorld world(arms, lo, hi, {}, {});
  CHECK_THROWS_AS(world.armFree(2, Eigen::VectorXd::Zero(7)), GeometryError);
  CHECK_THROWS_AS(world.armFree(0, Eigen::VectorXd::Zero(6)), GeometryError);
  CHECK_THROWS_AS(world.arm(-1), GeometryError);
  Box3 held;
  held.half_extents = V3(0.02, 0.02, std::nan(""));
  CHECK_THROWS_AS(world.pairFree(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7), held), GeometryError);
}
