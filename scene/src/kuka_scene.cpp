#include "duet/scene/kuka_scene.h"

#include <memory>
#include <utility>

#include "duet/core/errors.h"

namespace duet::scene {

Eigen::Isometry3d poseTransform(const core::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, pose.z);
  t.linear() = Eigen::AngleAxisd(pose.yaw.value_or(0.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

geometry::KukaArm kukaArm(const core::Arm& arm) { return geometry::KukaArm(poseTransform(arm.base)); }

geometry::Box3 blockBox(const core::Block& block) {
  geometry::Box3 box;
  box.pose = poseTransform(block.centre);
  box.half_extents = 0.5 * Eigen::Vector3d(block.size[0], block.size[1], block.size[2]);
  return box;
}

geometry::ArmCollisionWorld kukaCollisionWorld(const core::Problem& problem,
                                               const geometry::ArmCollisionWorld::Options& options) {
  if (problem.domain != core::Domain::kKuka ||
      problem.arms.size() != static_cast<std::size_t>(core::kNumArms)) {
    throw core::ModelError("kukaCollisionWorld: a kuka problem with two arms is required");
  }
  std::vector<geometry::Box3> boxes;
  for (const core::Block& b : problem.blocks) boxes.push_back(blockBox(b));
  return geometry::ArmCollisionWorld({kukaArm(problem.arms[0]), kukaArm(problem.arms[1])},
                                     Eigen::Vector2d(problem.table.min.x, problem.table.min.y),
                                     Eigen::Vector2d(problem.table.max.x, problem.table.max.y),
                                     std::move(boxes), options);
}

Eigen::Isometry3d graspFrame(const core::Pose& pose, const std::array<double, 3>& size) {
  const core::Point3 g = core::kukaGraspPoint(pose, size);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(g.x, g.y, g.z);
  // Tool z straight down, tool x at the yaw: Rz(yaw) * Rx(pi).
  t.linear() = Eigen::AngleAxisd(pose.yaw.value_or(0.0), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(EIGEN_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return t;
}

geometry::Box3 heldBox(const std::array<double, 3>& size) {
  geometry::Box3 box;
  box.pose = Eigen::Isometry3d::Identity();
  box.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 * size[2]);
  box.half_extents = 0.5 * Eigen::Vector3d(size[0], size[1], size[2]);
  return box;
}

Eigen::VectorXd jointVector(const std::vector<double>& q) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) v[static_cast<Eigen::Index>(i)] = q[i];
  return v;
}

core::Point3 homeToolPoint(const core::Problem& problem, int arm) {
  const core::Arm& a = problem.arms.at(static_cast<std::size_t>(arm));
  const Eigen::Vector3d p = kukaArm(a).tool(jointVector(a.home_joints)).translation();
  return {p.x(), p.y(), p.z()};
}

KukaReachability::KukaReachability(const core::Problem& problem, const geometry::IkOptions& ik)
    : arms_(problem.arms), world_(kukaCollisionWorld(problem)), ik_(ik) {}

std::optional<Eigen::VectorXd> KukaReachability::grasp(int arm, const core::Pose& pose,
                                                       const std::array<double, 3>& size) const {
  const core::Point3 g = core::kukaGraspPoint(pose, size);
  const geometry::KukaArm& model = world_.arm(arm);
  const auto q = geometry::topDownIk(model, Eigen::Vector3d(g.x, g.y, g.z), pose.yaw.value_or(0.0),
                                     jointVector(arms_.at(static_cast<std::size_t>(arm)).home_joints), ik_);
  if (!q || !world_.armFree(arm, *q, heldBox(size))) return std::nullopt;
  return q;
}

bool KukaReachability::reachable(const core::Pose& pose, const std::array<double, 3>& size) const {
  bool any = false;
  for (int k = 0; k < core::kNumArms; ++k) {
    if (!arms_[static_cast<std::size_t>(k)].reach.contains(pose.planar())) continue;
    any = true;
    if (!grasp(k, pose, size)) return false;
  }
  return any;
}

std::function<bool(const core::Problem&, const core::Pose&, const std::array<double, 3>&)>
kukaReachabilityHook(const geometry::IkOptions& ik) {
  auto state = std::make_shared<std::unique_ptr<KukaReachability>>();
  return
      [state, ik](const core::Problem& problem, const core::Pose& pose, const std::array<double, 3>& size) {
        if (!*state) *state = std::make_unique<KukaReachability>(problem, ik);
        return (*state)->reachable(pose, size);
      };
}

}  // namespace duet::scene
