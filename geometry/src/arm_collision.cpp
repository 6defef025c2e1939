// Collision tests of two Kuka arms over a table (arm_collision.h). The only
// translation unit of duet that sees Bullet headers (double precision build).
#include "duet/geometry/arm_collision.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <LinearMath/btTransform.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "detail/rigid_transform.h"
#include "duet/geometry/polygon.h"  // GeometryError

static_assert(sizeof(btScalar) == sizeof(double),
              "duet needs Bullet's double-precision build (bullet-float64)");

namespace duet::geometry {

namespace {

constexpr int kLinks = 5;  // capsules per arm (kuka_arm.h)

// Axis-aligned bounding box, world frame.
struct Aabb {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  // True unless the boxes are more than `gap` apart along some axis (then the
  // shapes inside are more than `gap` apart too).
  bool near(const Aabb& other, double gap) const {
    return (lo.array() - gap <= other.hi.array()).all() && (other.lo.array() - gap <= hi.array()).all();
  }
  void grow(const Aabb& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
};

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  const Eigen::Vector3d p = t.translation();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(p.x(), p.y(), p.z()));
}

Aabb boxAabb(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) {
  const Eigen::Vector3d extent = pose.linear().cwiseAbs() * half;
  return {pose.translation() - extent, pose.translation() + extent};
}

// A convex shape placed in the world.
struct Placed {
  const btConvexShape* shape = nullptr;
  btTransform pose;
  Aabb box;
};

// A box shape with margin 0: the shape is exactly the box of the given half extents.
std::unique_ptr<btBoxShape> makeBox(const Eigen::Vector3d& half) {
  auto box = std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
  box->setMargin(0.0);
  return box;
}

void checkBox(const Box3& box, const std::string& what) {
  if (!detail::isRigidTransform(box.pose)) {
    throw GeometryError("geometry: " + what + ": the pose must be finite and rigid (orthonormal rotation)");
  }
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(box.half_extents[i]) && box.half_extents[i] >= 0.0)) {
      std::ostringstream os;
      os << "geometry: " << what << ": half_extents[" << i << "] must be finite and >= 0 (value "
         << box.half_extents[i] << ")";
      throw GeometryError(os.str());
    }
  }
}

// Receives the closest points of one GJK query: the signed distance (negative when
// the shapes overlap).
struct DistanceResult : btDiscreteCollisionDetectorInterface::Result {
  bool found = false;
  double distance = std::numeric_limits<double>::infinity();
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
    found = true;
    distance = std::min(distance, static_cast<double>(depth));
  }
};

}  // namespace

struct ArmCollisionWorld::Impl {
  std::array<KukaArm, 2> arms;
  Options options;
  // Capsule shapes of each arm's links (rigid: their lengths do not depend on q).
  std::array<std::array<std::unique_ptr<btCapsuleShapeZ>, kLinks>, 2> links;
  std::unique_ptr<btBoxShape> slab;
  btTransform slab_pose;          // top face at z = 0
  btTransform lowered_slab_pose;  // top face at z = -contact_slack (for held boxes)
  Aabb slab_box;
  Aabb lowered_slab_box;
  std::vector<std::unique_ptr<btBoxShape>> obstacle_shapes;
  std::vector<Placed> obstacles;
  Aabb obstacles_box;  // union of the obstacles' boxes (valid when there are obstacles)
  mutable btVoronoiSimplexSolver simplex;
  mutable btGjkEpaPenetrationDepthSolver penetration;
  mutable std::int64_t tests = 0;

  Impl(std::array<KukaArm, 2> a, const Options& o) : arms(std::move(a)), options(o) {}

  // One arm placed at q: its five capsules, its held box (if any) and their union box.
  struct Placement {
    std::array<Placed, kLinks> links;
    std::unique_ptr<btBoxShape> held_shape;
    Placed held;
    bool has_held = false;
    Aabb all;
  };

  Placement place(int k, const Eigen::VectorXd& q, const std::optional<Box3>& held) const {
    Placement out;
    const std::array<Eigen::Isometry3d, 9> f = arms[k].frames(q);
    const std::vector<Capsule> capsules = arms[k].linkCapsules(f);
    for (int i = 0; i < kLinks; ++i) {
      const Capsule& c = capsules[i];
      const Eigen::Vector3d axis = c.b - c.a;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = 0.5 * (c.a + c.b);
      if (axis.norm() > 0.0) {
        pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
      }
      Placed& p = out.links[i];
      p.shape = links[k][i].get();
      p.pose = toBullet(pose);
      p.box = {(c.a.cwiseMin(c.b).array() - c.radius).matrix(),
               (c.a.cwiseMax(c.b).array() + c.radius).matrix()};
      if (i == 0) {
        out.all = p.box;
      } else {
        out.all.grow(p.box);
      }
    }
    if (held) {
      checkBox(*held, "held box of arm " + std::to_string(k));
      const Eigen::Isometry3d pose = f[8] * held->pose;
      out.held_shape = makeBox(held->half_extents);
      out.held = {out.held_shape.get(), toBullet(pose), boxAabb(pose, held->half_extents)};
      out.has_held = true;
      out.all.grow(out.held.box);
    }
    return out;
  }

  // Signed distance of two placed shapes by Bullet's GJK (EPA when the cores
  // overlap). No answer from Bullet counts as an overlap (conservative).
  double distance(const Placed& a, const Placed& b) const {
    ++tests;
    btGjkPairDetector gjk(a.shape, b.shape, &simplex, &penetration);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = a.pose;
    input.m_transformB = b.pose;
    DistanceResult result;
    gjk.getClosestPoints(input, result, nullptr);
    return result.found ? result.distance : -std::numeric_limits<double>::infinity();
  }

  // Closer than `gap` (strictly): a collision.
  bool overlap(const Placed& a, const Placed& b, double gap) const {
    if (!a.box.near(b.box, gap)) return false;
    return distance(a, b) < gap;
  }

  void checkArm(int k) const {
    if (k != 0 && k != 1) {
      throw GeometryError("geometry: ArmCollisionWorld: arm index must be 0 or 1 (value " +
                          std::to_string(k) + ")");
    }
  }
};

ArmCollisionWorld::ArmCollisionWorld(std::array<KukaArm, 2> arms, Eigen::Vector2d table_min,
                                     Eigen::Vector2d table_max, std::vector<Box3> obstacles,
                                     const Options& options)
    : impl_(std::make_unique<Impl>(std::move(arms), options)) {
  auto bad_option = [](const char* field, double value, const char* need) {
    std::ostringstream os;
    os << "geometry: ArmCollisionWorld: options." << field << " must be " << need << " (value " << value
       << ")";
    throw GeometryError(os.str());
  };
  if (!(std::isfinite(options.clearance) && options.clearance >= 0.0)) {
    bad_option("clearance", options.clearance, "finite and >= 0");
  }
  if (!(std::isfinite(options.contact_slack) && options.contact_slack >= 0.0)) {
    bad_option("contact_slack", options.contact_slack, "finite and >= 0");
  }
  if (!(std::isfinite(options.table_thickness) && options.table_thickness > 0.0)) {
    bad_option("table_thickness", options.table_thickness, "finite and > 0");
  }
  if (!(std::isfinite(options.table_margin) && options.table_margin >= 0.0)) {
    bad_option("table_margin", options.table_margin, "finite and >= 0");
  }
  if (!table_min.allFinite() || !table_max.allFinite() || table_min.x() > table_max.x() ||
      table_min.y() > table_max.y()) {
    std::ostringstream os;
    os << "geometry: ArmCollisionWorld: the table needs finite corners with min <= max, got min = ("
       << table_min.x() << ", " << table_min.y() << "), max = (" << table_max.x() << ", " << table_max.y()
       << ")";
    throw GeometryError(os.str());
  }
  Impl& w = *impl_;

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kKukaDof);
  for (int k = 0; k < 2; ++k) {
    const std::vector<Capsule> capsules = w.arms[k].linkCapsules(zero);
    for (int i = 0; i < kLinks; ++i) {
      const Capsule& c = capsules[i];
      w.links[k][i] = std::make_unique<btCapsuleShapeZ>(c.radius, (c.b - c.a).norm());
    }
  }

  const Eigen::Vector2d centre = 0.5 * (table_min + table_max);
  const Eigen::Vector3d slab_half(0.5 * (table_max.x() - table_min.x()) + options.table_margin,
                                  0.5 * (table_max.y() - table_min.y()) + options.table_margin,
                                  0.5 * options.table_thickness);
  w.slab = makeBox(slab_half);
  Eigen::Isometry3d slab = Eigen::Isometry3d::Identity();
  slab.translation() = Eigen::Vector3d(centre.x(), centre.y(), -0.5 * options.table_thickness);
  w.slab_pose = toBullet(slab);
  w.slab_box = boxAabb(slab, slab_half);
  slab.translation().z() -= options.contact_slack;
  w.lowered_slab_pose = toBullet(slab);
  w.lowered_slab_box = boxAabb(slab, slab_half);

  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Box3& box = obstacles[i];
    checkBox(box, "ArmCollisionWorld: obstacles[" + std::to_string(i) + "]");
    w.obstacle_shapes.push_back(makeBox(box.half_extents));
    w.obstacles.push_back(
        {w.obstacle_shapes.back().get(), toBullet(box.pose), boxAabb(box.pose, box.half_extents)});
    if (i == 0) {
      w.obstacles_box = w.obstacles.back().box;
    } else {
      w.obstacles_box.grow(w.obstacles.back().box);
    }
  }
}

ArmCollisionWorld::~ArmCollisionWorld() = default;
ArmCollisionWorld::ArmCollisionWorld(ArmCollisionWorld&&) noexcept = default;
ArmCollisionWorld& ArmCollisionWorld::operator=(ArmCollisionWorld&&) noexcept = default;

const ArmCollisionWorld::Options& ArmCollisionWorld::options() const { return impl_->options; }

const KukaArm& ArmCollisionWorld::arm(int k) const {
  impl_->checkArm(k);
  return impl_->arms[k];
}

bool ArmCollisionWorld::armFree(int k, const Eigen::VectorXd& q, const std::optional<Box3>& held) const {
  const Impl& w = *impl_;
  w.checkArm(k);
  const Impl::Placement arm = w.place(k, q, held);
  const double gap = w.options.clearance;

  // The table: every link but the base column (which stands on it), with the
  // clearance; the held box only below z = -contact_slack.
  const Placed slab{w.slab.get(), w.slab_pose, w.slab_box};
  for (int i = 1; i < kLinks; ++i) {
    if (w.overlap(arm.links[i], slab, gap)) return false;
  }
  if (arm.has_held) {
    const Placed lowered{w.slab.get(), w.lowered_slab_pose, w.lowered_slab_box};
    if (w.overlap(arm.held, lowered, 0.0)) return false;
  }

  // Obstacles.
  if (!w.obstacles.empty() && arm.all.near(w.obstacles_box, gap)) {
    for (const Placed& obstacle : w.obstacles) {
      if (!arm.all.near(obstacle.box, gap)) continue;
      for (const Placed& link : arm.links) {
        if (w.overlap(link, obstacle, gap)) return false;
      }
      if (arm.has_held && w.overlap(arm.held, obstacle, gap)) return false;
    }
  }

  // Self-collision (pairs of arm_collision.h).
  static constexpr std::array<std::pair<int, int>, 5> kSelfPairs = {{{0, 2}, {0, 3}, {0, 4}, {1, 3}, {1, 4}}};
  for (const auto& [i, j] : kSelfPairs) {
    if (w.overlap(arm.links[i], arm.links[j], gap)) return false;
  }
  if (arm.has_held) {
    for (int i = 0; i <= 2; ++i) {
      if (w.overlap(arm.held, arm.links[i], gap)) return false;
    }
  }
  return true;
}

bool ArmCollisionWorld::pairFree(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                 const std::optional<Box3>& held0, const std::optional<Box3>& held1) const {
  const Impl& w = *impl_;
  const Impl::Placement a = w.place(0, q0, held0);
  const Impl::Placement b = w.place(1, q1, held1);
  const double gap = w.options.clearance;
  if (!a.all.near(b.all, gap)) return true;
  auto shapes = [](const Impl::Placement& p) {
    std::vector<const Placed*> out;
    for (const Placed& link : p.links) out.push_back(&link);
    if (p.has_held) out.push_back(&p.held);
    return out;
  };
  const std::vector<const Placed*> sa = shapes(a);
  const std::vector<const Placed*> sb = shapes(b);
  for (const Placed* x : sa) {
    if (!x->box.near(b.all, gap)) continue;
    for (const Placed* y : sb) {
      if (w.overlap(*x, *y, gap)) return false;
    }
  }
  return true;
}

std::int64_t ArmCollisionWorld::shapeTests() const { return impl_->tests; }

}  // namespace duet::geometry
