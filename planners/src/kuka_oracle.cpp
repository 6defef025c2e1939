#include "duet/planners/kuka_oracle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "duet/core/errors.h"
#include "duet/scene/kuka_scene.h"

namespace duet::planners {
namespace {

constexpr int kNotATransit = std::numeric_limits<int>::min();
// Special vertices of an arm's roadmap: 0 is the home, then the reachable grasps.
constexpr int kHomeSpecial = 0;

std::vector<double> toVector(const State& s) { return std::vector<double>(s.data(), s.data() + s.size()); }

std::string armName(int k) { return "arm " + std::to_string(k); }

}  // namespace

KukaOracle::KukaOracle(const core::Problem& problem, const Options& options)
    : core::MotionOracle(problem), options_(options) {
  if (!(options.resolution > 0.0) || !std::isfinite(options.resolution))
    throw core::ModelError("KukaOracle: resolution must be > 0 radians");
  if (!(options.max_joint_speed > 0.0) || !std::isfinite(options.max_joint_speed))
    throw core::ModelError("KukaOracle: max_joint_speed must be > 0 rad/s");
  if (problem.domain != core::Domain::kKuka) {
    throw core::ModelError(std::string("KukaOracle: domain must be kuka, got '") +
                           std::string(duet::toString(problem.domain)) + "'");
  }
  if (problem.arms.size() != static_cast<std::size_t>(core::kNumArms))
    throw core::ModelError("KukaOracle: arms: expected 2 arms, got " + std::to_string(problem.arms.size()));
  try {
    world_ = std::make_unique<geometry::ArmCollisionWorld>(scene::kukaCollisionWorld(problem, options.world));
  } catch (const geometry::GeometryError& e) {  // a bad base or block
    throw core::ModelError(std::string("KukaOracle: ") + e.what());
  }
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const core::Arm& arm = problem.arms[kk];
    const std::string field = "arms/" + std::to_string(k) + "/home_joints";
    if (arm.home_joints.size() != static_cast<std::size_t>(geometry::kKukaDof)) {
      throw core::ModelError("KukaOracle: " + field + ": expected 7 joint angles, got " +
                             std::to_string(arm.home_joints.size()));
    }
    home_[kk] = scene::jointVector(arm.home_joints);
    if (!geometry::KukaArm::withinLimits(home_[kk]))
      throw core::ModelError("KukaOracle: " + field + ": outside the joint limits");
    if (!heldSpace(k, core::kIdle).stateValid(home_[kk]))
      throw core::ModelError("KukaOracle: " + field + ": the arm is in collision at its home");
  }
  if (!world_->pairFree(home_[0], home_[1]))
    throw core::ModelError("KukaOracle: arms: the two arms collide at their homes");
  for (int o = 0; o < problem.numObjects(); ++o) {
    const core::Object& obj = problem.objects[static_cast<std::size_t>(o)];
    if (!(obj.size[0] > 0.0 && obj.size[1] > 0.0 && obj.size[2] > 0.0))
      throw core::ModelError("KukaOracle: objects/" + std::to_string(o) + "/size: extents must be > 0");
  }
  // Grasps: one top-down IK per arm, object and end, seeded from the home joints.
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    grasps_[kk].assign(problem.objects.size(), {State(), State()});
    unreachable_[kk].assign(problem.objects.size(), std::string());
    grasp_special_[kk].assign(problem.objects.size(), {-1, -1});
    int next_special = kHomeSpecial + 1;
    for (int o = 0; o < problem.numObjects(); ++o) {
      const auto oo = static_cast<std::size_t>(o);
      const core::Object& obj = problem.objects[oo];
      std::string why;
      std::array<State, 2> q;
      for (int e = 0; e < 2 && why.empty(); ++e) {
        const core::Pose& pose = e == 0 ? obj.start : obj.goal;
        const char* end = e == 0 ? "start" : "goal";
        const core::Point3 g = core::kukaGraspPoint(pose, obj.size);
        const std::optional<State> sol = geometry::topDownIk(world_->arm(k), Eigen::Vector3d(g.x, g.y, g.z),
                                                             pose.yaw.value_or(0.0), home_[kk], options_.ik);
        if (!sol) {
          why = std::string("no top-down IK solution at the ") + end;
        } else if (!heldSpace(k, core::kIdle).stateValid(*sol)) {
          why = std::string("the grasp at the ") + end + " is in collision";
        } else if (!heldSpace(k, o).stateValid(*sol)) {
          why = std::string("the grasp at the ") + end + " is in collision with the object in hand";
        } else {
          q[static_cast<std::size_t>(e)] = *sol;
        }
      }
      if (!why.empty()) {
        unreachable_[kk][oo] =
            armName(k) + " cannot grasp object " + std::to_string(o) + " ('" + obj.name + "'): " + why;
        continue;
      }
      grasps_[kk][oo] = q;
      grasp_special_[kk][oo] = {next_special, next_special + 1};
      next_special += 2;
    }
  }
}

KukaOracle::~KukaOracle() = default;

const State* KukaOracle::grasp(int arm, int object, bool at_goal) const {
  const State& q = grasps_[static_cast<std::size_t>(arm)][static_cast<std::size_t>(object)][at_goal ? 1 : 0];
  return q.size() == 0 ? nullptr : &q;
}

const std::string& KukaOracle::unreachable(int arm, int object) const {
  return unreachable_[static_cast<std::size_t>(arm)][static_cast<std::size_t>(object)];
}

KukaArmSpace& KukaOracle::heldSpace(int arm, int object) {
  auto& slot = spaces_[static_cast<std::size_t>(arm)][object];
  if (!slot) {
    std::optional<geometry::Box3> held;
    if (object != core::kIdle)
      held = scene::heldBox(problem().objects[static_cast<std::size_t>(object)].size);
    slot = std::make_unique<KukaArmSpace>(*world_, arm, held, options_.resolution);
  }
  return *slot;
}

bool KukaOracle::ensureRoadmaps(const duet::Termination& term) {
  if (roadmaps_[0] && roadmaps_[1]) return true;
  if (term.stop()) return false;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    std::vector<State> special{home_[kk]};
    for (std::size_t o = 0; o < grasps_[kk].size(); ++o) {
      if (grasp_special_[kk][o][0] < 0) continue;
      special.push_back(grasps_[kk][o][0]);
      special.push_back(grasps_[kk][o][1]);
    }
    PrmOptions prm = options_.prm;
    prm.seed = options_.prm.seed + static_cast<std::uint64_t>(k);
    prm.lazy = true;
    roadmaps_[kk] = std::make_unique<Roadmap>(buildPrm(heldSpace(k, core::kIdle), special, prm, term));
    if (roadmaps_[kk]->stopped()) {
      roadmaps_ = {};
      return false;
    }
  }
  roadmap_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

const Roadmap& KukaOracle::roadmap(int arm) {
  ensureRoadmaps(duet::Termination());
  return *roadmaps_[static_cast<std::size_t>(arm)];
}

Roadmap& KukaOracle::heldRoadmap(int arm, int object) {
  ensureRoadmaps(duet::Termination());  // a no-op when the query built them
  const auto kk = static_cast<std::size_t>(arm);
  Roadmap& base = *roadmaps_[kk];
  if (object == core::kIdle) return base;
  auto& slot = held_roadmaps_[kk][object];
  if (!slot) {
    // Same vertices and edges as the empty-hand roadmap, over the space holding the
    // object; what is invalid with an empty hand stays invalid, the rest is unknown.
    slot = std::make_unique<Roadmap>(heldSpace(arm, object));
    for (int v = 0; v < base.vertexCount(); ++v) slot->addVertex(base.state(v), base.vertexValid(v));
    for (int v = 0; v < base.vertexCount(); ++v) {
      for (const Roadmap::Arc& a : base.arcs(v)) {
        if (a.to <= v) continue;
        slot->addEdge(
            v, a.to,
            base.edgeStatus(a.edge) == EdgeStatus::kInvalid ? EdgeStatus::kInvalid : EdgeStatus::kUnknown);
      }
    }
    std::vector<int> special;
    for (std::size_t i = 0; i < base.specialCount(); ++i) special.push_back(base.specialVertex(i));
    slot->setSpecial(std::move(special));
    slot->setConnectionK(base.connectionK());
  }
  return *slot;
}

KukaOracle::PairPlanner& KukaOracle::pairPlanner(int held0, int held1) {
  PairPlanner& p = planners_[{held0, held1}];
  if (!p.drrt) {
    p.space = std::make_unique<KukaPairSpace>(heldSpace(0, held0), heldSpace(1, held1));
    p.drrt = std::make_unique<DrrtPlanner>(heldRoadmap(0, held0), heldRoadmap(1, held1), *p.space);
  }
  return p;
}

void KukaOracle::standAtJoints(const core::Transfer& t, int arm, bool before, ArmQuery& q, bool from) const {
  const auto kk = static_cast<std::size_t>(arm);
  const int o = t.object[kk];
  const State** state = from ? &q.from : &q.to;
  int* special = from ? &q.from_special : &q.to_special;
  if (o == core::kIdle) {
    *state = &home_[kk];
    *special = kHomeSpecial;
    return;
  }
  const auto oo = static_cast<std::size_t>(o);
  if (grasp_special_[kk][oo][0] < 0) {
    *state = nullptr;
    *special = -1;
    q.missing = unreachable_[kk][oo];
    return;
  }
  const int e = before ? 0 : 1;
  *state = &grasps_[kk][oo][static_cast<std::size_t>(e)];
  *special = grasp_special_[kk][oo][static_cast<std::size_t>(e)];
}

KukaOracle::Query KukaOracle::transferQuery(const core::Transfer& t) const {
  Query q;
  for (int k = 0; k < core::kNumArms; ++k) {
    ArmQuery& a = q[static_cast<std::size_t>(k)];
    standAtJoints(t, k, true, a, true);
    standAtJoints(t, k, false, a, false);
    a.held = t.object[static_cast<std::size_t>(k)];
    a.fixed = a.held == core::kIdle;
  }
  return q;
}

KukaOracle::Query KukaOracle::transitQuery(const core::Transfer& from, const core::Transfer& to) const {
  Query q;
  for (int k = 0; k < core::kNumArms; ++k) {
    ArmQuery& a = q[static_cast<std::size_t>(k)];
    standAtJoints(from, k, false, a, true);
    standAtJoints(to, k, true, a, false);
  }
  return q;
}

core::OperationLengths KukaOracle::estimate(const Query& q) {
  core::OperationLengths out{0.0, 0.0};
  for (int k = 0; k < core::kNumArms; ++k) {
    const ArmQuery& a = q[static_cast<std::size_t>(k)];
    if (!a.from || !a.to) continue;  // the motion fails: any value is admissible
    double d = (*a.to - *a.from).norm();
    if (options_.planner == Options::Planner::kDrrt && !options_.straight_first &&
        a.from_special != a.to_special && ensureRoadmaps(termination())) {
      const Roadmap& rm = *roadmaps_[static_cast<std::size_t>(k)];
      DrrtPlanner& empty_hand = *pairPlanner(core::kIdle, core::kIdle).drrt;
      const ShortestPathTable& table =
          empty_hand.table(k, rm.specialVertex(static_cast<std::size_t>(a.to_special)));
      const double walk =
          table.dist[static_cast<std::size_t>(rm.specialVertex(static_cast<std::size_t>(a.from_special)))];
      if (walk < kUnreachable) d = std::max(d, walk);
    }
    out[static_cast<std::size_t>(k)] = d;
  }
  return out;
}

core::MotionResult KukaOracle::plan(const Key& key, const Query& q, const std::string& what) {
  for (const ArmQuery& a : q) {
    if (!a.from || !a.to) {
      last_failure_ = what + ": " + a.missing;
      ++failures_.ik;
      return {core::MotionStatus::kFailed, {0.0, 0.0}};
    }
  }
  if (options_.planner == Options::Planner::kStraight) {
    const core::MotionResult r = planStraight(key, q, what);
    if (!r.planned()) ++failures_.straight;
    return r;
  }
  if (options_.straight_first) {
    const core::MotionResult r = planStraight(key, q, what);
    if (r.planned()) return r;
  }
  return planDrrt(key, q, what);
}

core::MotionResult KukaOracle::planStraight(const Key& key, const Query& q, const std::string& what) {
  ++straight_queries_;
  core::OperationLengths len{0.0, 0.0};
  for (int k = 0; k < core::kNumArms; ++k) {
    const ArmQuery& a = q[static_cast<std::size_t>(k)];
    const KukaArmSpace& space = heldSpace(k, a.held);
    len[static_cast<std::size_t>(k)] = (*a.to - *a.from).norm();
    const bool ok = *a.to == *a.from ? space.stateValid(*a.from) : space.edgeValid(*a.from, *a.to);
    if (!ok) {
      last_failure_ = what + ": straight: " + armName(k) + " collides on its segment";
      return {core::MotionStatus::kFailed, {0.0, 0.0}};
    }
  }
  const KukaPairSpace pair(heldSpace(0, q[0].held), heldSpace(1, q[1].held));
  if (!pair.pairEdgeValid(*q[0].from, *q[0].to, *q[1].from, *q[1].to)) {
    last_failure_ = what + ": straight: the arms collide";
    return {core::MotionStatus::kFailed, {0.0, 0.0}};
  }
  const double duration = std::max(len[0], len[1]) / options_.max_joint_speed;
  core::OperationPaths paths;
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    paths[kk].push_back({0.0, toVector(*q[kk].from)});
    if (len[kk] > 0.0) paths[kk].push_back({duration, toVector(*q[kk].to)});
  }
  paths_[key] = std::move(paths);
  ++straight_successes_;
  return {core::MotionStatus::kPlanned, len};
}

core::MotionResult KukaOracle::planDrrt(const Key& key, const Query& q, const std::string& what) {
  if (!ensureRoadmaps(termination())) return {core::MotionStatus::kStopped, {0.0, 0.0}};
  std::array<int, 2> start{}, goal{};
  DrrtOptions opt = options_.drrt;
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const Roadmap& rm = *roadmaps_[kk];
    start[kk] = rm.specialVertex(static_cast<std::size_t>(q[kk].from_special));
    goal[kk] = rm.specialVertex(static_cast<std::size_t>(q[kk].to_special));
    opt.fixed[kk] = q[kk].fixed;
  }
  PairPlanner& planner = pairPlanner(q[0].held, q[1].held);
  last_drrt_ = planner.drrt->plan(start, goal, opt, termination());
  const DrrtResult& r = last_drrt_;
  if (r.stopped) return {core::MotionStatus::kStopped, {0.0, 0.0}};  // undecided: not counted
  ++drrt_queries_;
  if (r.status != DrrtStatus::kFound) {
    last_failure_ = what + ": drrt " + std::string(duet::toString(r.status));
    if (r.status == DrrtStatus::kInvalidEndpoint) {
      ++failures_.endpoint;
    } else if (r.status == DrrtStatus::kUnreachable) {
      ++failures_.disconnected;
    } else {
      ++failures_.timeout;
    }
    return {core::MotionStatus::kFailed, {0.0, 0.0}};
  }
  ++drrt_successes_;
  paths_[key] = planner.drrt->timedPaths(r, options_.max_joint_speed);
  return {core::MotionStatus::kPlanned, {r.lengths[0], r.lengths[1]}};
}

core::OperationPaths KukaOracle::pathsOf(const Key& key) const {
  const auto it = paths_.find(key);
  if (it == paths_.end()) throw core::ModelError("KukaOracle: paths of a motion that was not planned");
  return it->second;
}

core::MotionResult KukaOracle::computeTransfer(const core::Transfer& t) {
  return plan({t.object[0], t.object[1], kNotATransit, kNotATransit}, transferQuery(t),
              "transfer (" + std::to_string(t.object[0]) + ", " + std::to_string(t.object[1]) + ")");
}

core::MotionResult KukaOracle::computeTransit(const core::Transfer& from, const core::Transfer& to) {
  return plan({from.object[0], from.object[1], to.object[0], to.object[1]}, transitQuery(from, to),
              "transit (" + std::to_string(from.object[0]) + ", " + std::to_string(from.object[1]) +
                  ") -> (" + std::to_string(to.object[0]) + ", " + std::to_string(to.object[1]) + ")");
}

core::OperationLengths KukaOracle::computeTransferEstimate(const core::Transfer& t) {
  return estimate(transferQuery(t));
}

core::OperationLengths KukaOracle::computeTransitEstimate(const core::Transfer& from,
                                                          const core::Transfer& to) {
  return estimate(transitQuery(from, to));
}

core::OperationPaths KukaOracle::computeTransferPaths(const core::Transfer& t) {
  return pathsOf({t.object[0], t.object[1], kNotATransit, kNotATransit});
}

core::OperationPaths KukaOracle::computeTransitPaths(const core::Transfer& from, const core::Transfer& to) {
  return pathsOf({from.object[0], from.object[1], to.object[0], to.object[1]});
}

}  // namespace duet::planners
