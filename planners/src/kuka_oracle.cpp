#include "duet/planners/kuka_oracle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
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
  if (options.swivel_grasps < 0) throw core::ModelError("KukaOracle: swivel_grasps must be >= 0");
  if (!(options.swivel_separation >= 0.0) || !std::isfinite(options.swivel_separation))
    throw core::ModelError("KukaOracle: swivel_separation must be >= 0 radians");
  if (!(options.swivel_weight >= 0.0) || !std::isfinite(options.swivel_weight))
    throw core::ModelError("KukaOracle: swivel_weight must be >= 0");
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
    grasps_[kk].assign(problem.objects.size(), {});
    unreachable_[kk].assign(problem.objects.size(), std::string());
    grasp_special_[kk].assign(problem.objects.size(), {});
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
      grasps_[kk][oo] = {std::vector<State>{q[0]}, std::vector<State>{q[1]}};
    }
  }
  addSwivelGrasps();
  // Special vertices: the home, then per reachable object its start grasps and its goal
  // grasps (primary first).
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    int next_special = kHomeSpecial + 1;
    special_pose_[kk] = {{-1, -1}};
    for (std::size_t o = 0; o < grasps_[kk].size(); ++o)
      for (std::size_t e = 0; e < 2; ++e)
        for (std::size_t v = 0; v < grasps_[kk][o][e].size(); ++v) {
          grasp_special_[kk][o][e].push_back(next_special++);
          special_pose_[kk].push_back({static_cast<int>(o), static_cast<int>(e)});
        }
  }
}

void KukaOracle::addSwivelGrasps() {
  if (options_.swivel_grasps == 0) return;
  constexpr double kTwoPi = 6.283185307179586;
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    for (int o = 0; o < problem().numObjects(); ++o) {
      const auto oo = static_cast<std::size_t>(o);
      if (grasps_[kk][oo][0].empty()) continue;
      const core::Object& obj = problem().objects[oo];
      for (int e = 0; e < 2; ++e) {
        std::vector<State>& kept = grasps_[kk][oo][static_cast<std::size_t>(e)];
        const State primary = kept.front();
        const core::Pose& pose = e == 0 ? obj.start : obj.goal;
        const core::Point3 g = core::kukaGraspPoint(pose, obj.size);
        for (int i = 0; i < options_.swivel_grasps; ++i) {
          const double swivel = -0.5 * kTwoPi + kTwoPi * i / options_.swivel_grasps;
          for (const State& q :
               geometry::topDownIkSwivel(world_->arm(k), Eigen::Vector3d(g.x, g.y, g.z),
                                         pose.yaw.value_or(0.0), swivel, primary, options_.ik)) {
            bool distinct = true;
            for (const State& other : kept)
              distinct = distinct && (q - other).norm() >= options_.swivel_separation;
            if (!distinct) break;  // the nearest branch to the primary is taken or none
            if (heldSpace(k, core::kIdle).stateValid(q) && heldSpace(k, o).stateValid(q)) {
              kept.push_back(q);
              break;
            }
          }
        }
      }
    }
  }
}

const std::vector<State>& KukaOracle::grasps(int arm, int object, bool at_goal) const {
  return grasps_[static_cast<std::size_t>(arm)][static_cast<std::size_t>(object)][at_goal ? 1 : 0];
}

const KukaOracle::GraspChoice& KukaOracle::graspChoice(const core::Transfer& t) {
  static const GraspChoice kPrimary{{{0, 0}, {0, 0}}};
  const int o0 = t.object[0], o1 = t.object[1];
  const auto it = choices_.find({o0, o1});
  if (it != choices_.end()) return it->second;
  GraspChoice& choice = choices_[{o0, o1}];
  choice = kPrimary;
  // Each arm's candidates at the start and the goal: its grasps, or its home when idle.
  std::array<std::array<std::vector<State>, 2>, 2> cand;
  for (int k = 0; k < core::kNumArms; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const int o = t.object[kk];
    for (int e = 0; e < 2; ++e) {
      auto& c = cand[kk][static_cast<std::size_t>(e)];
      c = o == core::kIdle ? std::vector<State>{home_[kk]} : grasps(k, o, e == 1);
      if (c.empty()) return choice;  // unreachable: the motion fails anyway
    }
  }
  const KukaPairSpace pair(heldSpace(0, o0), heldSpace(1, o1));
  // The free pairs of candidates at one end (both arms as they stand there).
  auto freePairs = [&](std::size_t e) {
    std::vector<std::array<std::size_t, 2>> out;
    for (std::size_t i = 0; i < cand[0][e].size(); ++i)
      for (std::size_t j = 0; j < cand[1][e].size(); ++j)
        if (pair.pairStateValid(cand[0][e][i], cand[1][e][j])) out.push_back({i, j});
    return out;
  };
  const std::vector<std::array<std::size_t, 2>> at_start = freePairs(0);
  if (at_start.empty()) return choice;
  const std::vector<std::array<std::size_t, 2>> at_goal = freePairs(1);
  const double w = options_.swivel_weight;
  auto charge = [&](std::size_t k, const State& q) { return w * (q - home_[k]).norm(); };
  double best = std::numeric_limits<double>::infinity();
  for (const auto& a : at_start) {
    const double c_start = charge(0, cand[0][0][a[0]]) + charge(1, cand[1][0][a[1]]);
    for (const auto& b : at_goal) {
      double longest = 0.0;
      for (std::size_t k = 0; k < 2; ++k)
        longest = std::max(longest, (cand[k][1][b[k]] - cand[k][0][a[k]]).norm());
      const double c = longest + c_start + charge(0, cand[0][1][b[0]]) + charge(1, cand[1][1][b[1]]);
      if (c < best) {
        best = c;
        choice = {{{static_cast<int>(a[0]), static_cast<int>(b[0])},
                   {static_cast<int>(a[1]), static_cast<int>(b[1])}}};
      }
    }
  }
  return choice;
}

const State* KukaOracle::transferEnd(const core::Transfer& t, int arm, bool at_goal) {
  ArmQuery q;
  standAtJoints(t, arm, !at_goal, q, true);
  return q.from;
}

bool KukaOracle::transferEndsFree(const core::Transfer& t) {
  const Query q = transferQuery(t);
  if (!q[0].from || !q[0].to || !q[1].from || !q[1].to) return false;
  const KukaPairSpace pair(heldSpace(0, q[0].held), heldSpace(1, q[1].held));
  return pair.pairStateValid(*q[0].from, *q[1].from) && pair.pairStateValid(*q[0].to, *q[1].to);
}

KukaOracle::~KukaOracle() = default;

const State* KukaOracle::grasp(int arm, int object, bool at_goal) const {
  const std::vector<State>& q = grasps(arm, object, at_goal);
  return q.empty() ? nullptr : &q.front();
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
    for (std::size_t o = 0; o < grasps_[kk].size(); ++o)
      for (std::size_t e = 0; e < 2; ++e)
        for (const State& g : grasps_[kk][o][e]) special.push_back(g);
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

void KukaOracle::standAtJoints(const core::Transfer& t, int arm, bool before, ArmQuery& q, bool from) {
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
  if (grasps_[kk][oo][0].empty()) {
    *state = nullptr;
    *special = -1;
    q.missing = unreachable_[kk][oo];
    return;
  }
  const auto e = static_cast<std::size_t>(before ? 0 : 1);
  const auto v = static_cast<std::size_t>(graspChoice(t)[kk][e]);
  *state = &grasps_[kk][oo][e][v];
  *special = grasp_special_[kk][oo][e][v];
}

KukaOracle::Query KukaOracle::transferQuery(const core::Transfer& t) {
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

KukaOracle::Query KukaOracle::transitQuery(const core::Transfer& from, const core::Transfer& to) {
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
    const KukaPairSpace pair(heldSpace(0, q[0].held), heldSpace(1, q[1].held));
    if (pair.pairStateValid(*q[0].from, *q[1].from) && pair.pairStateValid(*q[0].to, *q[1].to)) {
      const core::MotionResult r = planStraight(key, q, what);
      if (r.planned()) return r;
      if (options_.staggered && straight_arms_met_) {
        const core::MotionResult s = planStaggered(key, q);
        if (s.planned()) return s;
      }
      if (!options_.lift_heights.empty()) {
        const core::MotionResult s = planLifted(key, q);
        if (s.planned()) return s;
      }
    }
  }
  return planDrrt(key, q, what);
}

core::MotionResult KukaOracle::planStraight(const Key& key, const Query& q, const std::string& what) {
  ++straight_queries_;
  straight_arms_met_ = false;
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
    straight_arms_met_ = true;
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

core::MotionResult KukaOracle::planStaggered(const Key& key, const Query& q) {
  const State& a0 = *q[0].from;
  const State& b0 = *q[0].to;
  const State& a1 = *q[1].from;
  const State& b1 = *q[1].to;
  if (a0 == b0 || a1 == b1) return {core::MotionStatus::kFailed, {0.0, 0.0}};  // already straight
  const KukaPairSpace pair(heldSpace(0, q[0].held), heldSpace(1, q[1].held));
  const core::OperationLengths len{(b0 - a0).norm(), (b1 - a1).norm()};
  for (int first = 0; first < core::kNumArms; ++first) {
    // Leg 1: arm `first` moves, the other rests at its start; leg 2 the reverse, at the ends.
    const bool ok = first == 0 ? pair.pairEdgeValid(a0, b0, a1, a1) && pair.pairEdgeValid(b0, b0, a1, b1)
                               : pair.pairEdgeValid(a0, a0, a1, b1) && pair.pairEdgeValid(a0, b0, b1, b1);
    if (!ok) continue;
    const auto f = static_cast<std::size_t>(first), o = 1 - f;
    const double t1 = len[f] / options_.max_joint_speed;
    const double t2 = t1 + len[o] / options_.max_joint_speed;
    core::OperationPaths paths;
    paths[f] = {{0.0, toVector(*q[f].from)}, {t1, toVector(*q[f].to)}, {t2, toVector(*q[f].to)}};
    paths[o] = {{0.0, toVector(*q[o].from)}, {t1, toVector(*q[o].from)}, {t2, toVector(*q[o].to)}};
    paths_[key] = std::move(paths);
    ++staggered_successes_;
    return {core::MotionStatus::kPlanned, len};
  }
  return {core::MotionStatus::kFailed, {0.0, 0.0}};
}

const State* KukaOracle::liftedGrasp(int arm, int special, int held, double height) {
  const auto kk = static_cast<std::size_t>(arm);
  if (special <= kHomeSpecial) return nullptr;
  auto [it, fresh] = lifted_.try_emplace({arm, special, held, height});
  if (fresh) {
    const std::array<int, 2> where = special_pose_[kk][static_cast<std::size_t>(special)];
    const auto oo = static_cast<std::size_t>(where[0]);
    const auto e = static_cast<std::size_t>(where[1]);
    const core::Object& obj = problem().objects[oo];
    const core::Pose& pose = e == 0 ? obj.start : obj.goal;
    const core::Point3 g = core::kukaGraspPoint(pose, obj.size);
    const auto v = static_cast<std::size_t>(special - grasp_special_[kk][oo][e].front());
    const State& grasp = grasps_[kk][oo][e][v];
    std::optional<State> up = geometry::topDownIk(world_->arm(arm), Eigen::Vector3d(g.x, g.y, g.z + height),
                                                  pose.yaw.value_or(0.0), grasp, options_.ik);
    if (up && heldSpace(arm, held).stateValid(*up)) it->second = std::move(up);
  }
  return it->second ? &*it->second : nullptr;
}

core::MotionResult KukaOracle::planLifted(const Key& key, const Query& q) {
  const KukaPairSpace pair(heldSpace(0, q[0].held), heldSpace(1, q[1].held));
  using Leg = std::array<State, 2>;
  // Whether the composite segments between consecutive states are valid.
  auto valid = [&](const std::vector<Leg>& states) {
    for (std::size_t i = 1; i < states.size(); ++i) {
      const Leg& a = states[i - 1];
      const Leg& b = states[i];
      for (int k = 0; k < core::kNumArms; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        if (a[kk] != b[kk] && !heldSpace(k, q[kk].held).edgeValid(a[kk], b[kk])) return false;
      }
      if (!pair.pairEdgeValid(a[0], b[0], a[1], b[1])) return false;
    }
    return true;
  };
  for (const double h : options_.lift_heights) {
    // Each arm's four waypoints: its start, above it, above its goal, its goal.
    std::array<std::array<State, 4>, 2> w;
    bool ok = true, lifts = false;
    for (int k = 0; k < core::kNumArms && ok; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const ArmQuery& a = q[kk];
      w[kk] = {*a.from, *a.from, *a.to, *a.to};
      if (*a.from == *a.to) {
        w[kk][2] = *a.from;
        continue;
      }
      const State* up_from = liftedGrasp(k, a.from_special, a.held, h);
      const State* up_to = liftedGrasp(k, a.to_special, a.held, h);
      if ((a.from_special > kHomeSpecial && !up_from) || (a.to_special > kHomeSpecial && !up_to)) ok = false;
      if (up_from) w[kk][1] = *up_from;
      if (up_to) w[kk][2] = *up_to;
      lifts = lifts || up_from || up_to;
    }
    if (!ok || !lifts) continue;
    std::vector<std::vector<Leg>> tries;
    tries.push_back({{w[0][0], w[1][0]}, {w[0][1], w[1][1]}, {w[0][2], w[1][2]}, {w[0][3], w[1][3]}});
    for (int first = 0; first < core::kNumArms; ++first) {
      const auto f = static_cast<std::size_t>(first), o = 1 - f;
      std::vector<Leg> seq;
      for (std::size_t i = 0; i < 4; ++i) {
        Leg s;
        s[f] = w[f][i];
        s[o] = w[o][0];
        seq.push_back(s);
      }
      for (std::size_t i = 1; i < 4; ++i) {
        Leg s;
        s[f] = w[f][3];
        s[o] = w[o][i];
        seq.push_back(s);
      }
      tries.push_back(std::move(seq));
    }
    for (std::vector<Leg>& states : tries) {
      // Drop repeated composite states (an arm's missing lift, or both resting).
      states.erase(std::unique(states.begin(), states.end()), states.end());
      if (!valid(states)) continue;
      core::OperationLengths len{0.0, 0.0};
      for (std::size_t i = 1; i < states.size(); ++i)
        for (std::size_t k = 0; k < 2; ++k) len[k] += (states[i][k] - states[i - 1][k]).norm();
      paths_[key] = timedStatePaths(states);
      ++lifted_successes_;
      return {core::MotionStatus::kPlanned, len};
    }
  }
  return {core::MotionStatus::kFailed, {0.0, 0.0}};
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
  if (!(options_.shortcut && options_.straight_first)) {
    paths_[key] = planner.drrt->timedPaths(r, options_.max_joint_speed);
    return {core::MotionStatus::kPlanned, {r.lengths[0], r.lengths[1]}};
  }
  std::vector<std::array<State, 2>> states;
  for (std::size_t i = 0; i < r.path.size(); ++i) states.push_back({r.states[0][i], r.states[1][i]});
  shortcut(q, states);
  core::OperationLengths len{0.0, 0.0};
  for (std::size_t i = 1; i < states.size(); ++i)
    for (std::size_t k = 0; k < 2; ++k) len[k] += (states[i][k] - states[i - 1][k]).norm();
  paths_[key] = timedStatePaths(states);
  return {core::MotionStatus::kPlanned, len};
}

void KukaOracle::shortcut(const Query& q, std::vector<std::array<State, 2>>& states) {
  const KukaPairSpace pair(heldSpace(0, q[0].held), heldSpace(1, q[1].held));
  auto segmentValid = [&](const std::array<State, 2>& a, const std::array<State, 2>& b) {
    for (int k = 0; k < core::kNumArms; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (a[kk] != b[kk] && !heldSpace(k, q[kk].held).edgeValid(a[kk], b[kk])) return false;
    }
    return pair.pairEdgeValid(a[0], b[0], a[1], b[1]);
  };
  for (int pass = 0; pass < 3 && states.size() > 2; ++pass) {
    std::vector<std::array<State, 2>> out{states.front()};
    std::size_t i = 0;
    bool changed = false;
    while (i + 1 < states.size()) {
      std::size_t j = i + 1;  // the next state is reached by a checked roadmap edge
      while (j + 1 < states.size() && segmentValid(states[i], states[j + 1])) ++j;
      changed = changed || j > i + 1;
      out.push_back(states[j]);
      i = j;
    }
    states = std::move(out);
    if (!changed) break;
  }
}

core::OperationPaths KukaOracle::timedStatePaths(const std::vector<std::array<State, 2>>& states) const {
  core::OperationPaths out;
  double t = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (i > 0) {
      const double longest =
          std::max((states[i][0] - states[i - 1][0]).norm(), (states[i][1] - states[i - 1][1]).norm());
      t += longest / options_.max_joint_speed;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      auto& w = out[k];
      // As timedPaths: an arm resting through a state keeps only the rest's first and last waypoints.
      if (w.size() >= 2 && i >= 2 && states[i][k] == states[i - 1][k] && states[i - 1][k] == states[i - 2][k])
        w.pop_back();
      w.push_back({t, toVector(states[i][k])});
    }
  }
  return out;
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
