// The Kuka MotionOracle (planners/kuka_oracle.h): grasps, straight and dRRT* motions,
// estimates, and whole plans of the task-level methods, each re-checked here
// independently of the planner: endpoints by forward kinematics, arc lengths from the
// waypoints, and collisions sampled along the timed paths at a quarter of the
// planner's resolution with a collision world built by the test itself; whole plans
// also by the plan checker of `duet check`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "duet/check/plan_checker.h"
#include "duet/core/kuka_generator.h"
#include "duet/core/random.h"
#include "duet/core/rearrangement.h"
#include "duet/geometry/arm_collision.h"
#include "duet/geometry/kuka_arm.h"
#include "duet/planners/kuka_oracle.h"
#include "duet/planners/kuka_space.h"
#include "duet/scene/kuka_scene.h"

using namespace duet;

namespace {

using Vec = Eigen::VectorXd;

Eigen::Isometry3d frameOf(double x, double y, double z, double yaw) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.translate(Eigen::Vector3d(x, y, z));
  f.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return f;
}

core::Pose pose(double x, double y, double yaw) {
  core::Pose p = core::Pose::onTable(x, y);
  p.yaw = yaw;
  return p;
}

std::vector<double> toStd(const Vec& q) { return std::vector<double>(q.data(), q.data() + q.size()); }
Vec toVec(const std::vector<double>& q) {
  return Eigen::Map<const Vec>(q.data(), static_cast<Eigen::Index>(q.size()));
}

constexpr double kSide = 0.05;    // object footprint, metres
constexpr double kHeight = 0.08;  // object height, metres

// Two arms 1.1 m apart facing each other across a table; the home of each arm is a
// top-down pose of its tool 0.3 m in front of its base at 0.4 m height (computed by
// the IK, so it is valid for whatever joint conventions the kinematics use).
// Objects lie 0.4-0.7 m from both bases (the paper's common reach). With `wall`, a
// wall 0.7 m tall stands on arm 0's side of object kWalled's start.
constexpr int kWalled = 3;
core::Problem handMade(int objects, bool wall) {
  core::Problem p;
  p.domain = core::Domain::kKuka;
  p.table = {{0.15, -0.45}, {0.95, 0.45}};
  p.cost.per_unit = 1.0;
  p.cost.pick_drop = 0.1;
  const double base_yaw[2] = {0.0, std::numbers::pi};
  const double base_x[2] = {0.0, 1.1};
  for (int k = 0; k < 2; ++k) {
    core::Arm a;
    a.name = k == 0 ? "left" : "right";
    a.base = pose(base_x[k], 0.0, base_yaw[k]);
    const geometry::KukaArm arm(frameOf(base_x[k], 0.0, 0.0, base_yaw[k]));
    const Eigen::Vector3d front = frameOf(base_x[k], 0.0, 0.0, base_yaw[k]) * Eigen::Vector3d(0.3, 0.0, 0.4);
    const auto home = geometry::topDownIk(arm, front, base_yaw[k], Vec::Zero(7));
    REQUIRE(home);
    a.home_joints = toStd(*home);
    const Eigen::Vector3d tool = arm.tool(*home).translation();
    a.home.x = tool.x();
    a.home.y = tool.y();
    a.home.z = tool.z();
    p.arms.push_back(a);
  }
  const struct {
    double sx, sy, syaw, gx, gy, gyaw;
  } spots[] = {{0.45, -0.25, 0.0, 0.62, 0.05, 0.0},
               {0.55, -0.05, 0.3, 0.45, 0.0, 0.3},
               {0.65, -0.25, -0.4, 0.55, -0.15, 0.2},
               {0.50, 0.30, 0.0, 0.68, -0.08, 0.0}};
  for (int o = 0; o < objects; ++o) {
    core::Object ob;
    ob.name = std::string(1, static_cast<char>('a' + o));
    ob.start = pose(spots[o].sx, spots[o].sy, spots[o].syaw);
    ob.goal = pose(spots[o].gx, spots[o].gy, spots[o].gyaw);
    ob.size = {kSide, kSide, kHeight};
    ob.radius = kSide * std::sqrt(0.5);
    p.objects.push_back(ob);
  }
  if (wall) {
    // 0.12 m from the start toward arm 0's base, across that direction: arm 0's forearm
    // would pass through it; arm 1 reaches the object from the other side.
    REQUIRE(objects > kWalled);
    const core::Pose& s = p.objects[kWalled].start;
    const double bearing = std::atan2(s.y - p.arms[0].base.y, s.x - p.arms[0].base.x);
    core::Block b;
    b.centre.x = s.x - 0.12 * std::cos(bearing);
    b.centre.y = s.y - 0.12 * std::sin(bearing);
    b.centre.z = 0.35;
    b.centre.yaw = bearing;
    b.size = {0.04, 0.16, 0.7};
    p.blocks.push_back(b);
  }
  return p;
}

// The test's own collision world and held boxes (not the planner's helpers).
struct Scene {
  explicit Scene(const core::Problem& p)
      : world({geometry::KukaArm(frameOf(p.arms[0].base.x, p.arms[0].base.y, p.arms[0].base.z,
                                         p.arms[0].base.yaw.value_or(0.0))),
               geometry::KukaArm(frameOf(p.arms[1].base.x, p.arms[1].base.y, p.arms[1].base.z,
                                         p.arms[1].base.yaw.value_or(0.0)))},
              Eigen::Vector2d(p.table.min.x, p.table.min.y), Eigen::Vector2d(p.table.max.x, p.table.max.y),
              blocks(p), geometry::ArmCollisionWorld::Options{}),
        problem(p) {}
  static std::vector<geometry::Box3> blocks(const core::Problem& p) {
    std::vector<geometry::Box3> out;
    for (const core::Block& b : p.blocks) {
      geometry::Box3 box;
      box.pose = frameOf(b.centre.x, b.centre.y, b.centre.z, b.centre.yaw.value_or(0.0));
      box.half_extents = Eigen::Vector3d(b.size[0], b.size[1], b.size[2]) / 2;
      out.push_back(box);
    }
    return out;
  }
  // The carried object hangs below the tool point: its top face centre is the tool point.
  std::optional<geometry::Box3> held(int object) const {
    if (object == core::kIdle) return std::nullopt;
    const core::Object& o = problem.objects[static_cast<std::size_t>(object)];
    geometry::Box3 box;
    box.half_extents = Eigen::Vector3d(o.size[0], o.size[1], o.size[2]) / 2;
    box.pose = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, o.size[2] / 2));
    return box;
  }
  geometry::ArmCollisionWorld world;
  const core::Problem& problem;
};

double pathLength(const std::vector<core::Waypoint>& path) {
  double s = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) s += (toVec(path[i].q) - toVec(path[i - 1].q)).norm();
  return s;
}

Vec at(const std::vector<core::Waypoint>& path, double t) {
  if (t <= path.front().t) return toVec(path.front().q);
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (t <= path[i].t) {
      const double span = path[i].t - path[i - 1].t;
      const double u = span > 0.0 ? (t - path[i - 1].t) / span : 1.0;
      return toVec(path[i - 1].q) + u * (toVec(path[i].q) - toVec(path[i - 1].q));
    }
  }
  return toVec(path.back().q);
}

// Both arms' timed paths of one operation sampled at joint steps <= `step`, every sample
// collision-free for the arms (holding `held`) and between them; joint speeds within
// `speed`. Returns "" or what failed.
std::string recheck(const Scene& scene, const core::OperationPaths& paths, std::array<int, 2> held,
                    double step, double speed) {
  std::vector<double> times;
  for (const auto& p : paths)
    for (const core::Waypoint& w : p) times.push_back(w.t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  for (const auto& p : paths) {
    for (std::size_t i = 1; i < p.size(); ++i) {
      const double dt = p[i].t - p[i - 1].t;
      const double dq = (toVec(p[i].q) - toVec(p[i - 1].q)).norm();
      if (dq > 0.0 && !(dq <= speed * dt * (1 + 1e-9) + 1e-12)) return "joint speed above the limit";
    }
  }
  const std::optional<geometry::Box3> h0 = scene.held(held[0]), h1 = scene.held(held[1]);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t0 = times[i], t1 = i + 1 < times.size() ? times[i + 1] : times[i];
    const Vec a0 = at(paths[0], t0), b0 = at(paths[0], t1), a1 = at(paths[1], t0), b1 = at(paths[1], t1);
    const auto n = static_cast<int>(std::ceil(std::max((b0 - a0).norm(), (b1 - a1).norm()) / step));
    for (int j = 0; j <= n; ++j) {
      const double u = n == 0 ? 0.0 : static_cast<double>(j) / n;
      const Vec q0 = a0 + u * (b0 - a0), q1 = a1 + u * (b1 - a1);
      if (!scene.world.armFree(0, q0, h0))
        return "arm 0 collides at t = " + std::to_string(t0 + u * (t1 - t0));
      if (!scene.world.armFree(1, q1, h1))
        return "arm 1 collides at t = " + std::to_string(t0 + u * (t1 - t0));
      if (!scene.world.pairFree(q0, q1, h0, h1))
        return "the arms collide at t = " + std::to_string(t0 + u * (t1 - t0));
    }
  }
  return "";
}

// The tool point of arm k at q is at the grasp of object o at its start / goal,
// pointing down.
bool graspsObject(const Scene& scene, int k, const Vec& q, int o, bool goal) {
  const core::Object& ob = scene.problem.objects[static_cast<std::size_t>(o)];
  const core::Pose& p = goal ? ob.goal : ob.start;
  const Eigen::Isometry3d tool = scene.world.arm(k).tool(q);
  const Eigen::Vector3d target(p.x, p.y, p.z + ob.size[2]);
  return (tool.translation() - target).norm() < 1e-3 &&
         tool.linear().col(2).dot(-Eigen::Vector3d::UnitZ()) > 1 - 1e-4;
}

Vec homeOf(const core::Problem& p, int k) { return toVec(p.arms[static_cast<std::size_t>(k)].home_joints); }

// Every operation of a solved plan: joins up, starts / ends where the objects and
// homes are, lengths from the waypoints give the recorded Eq. 4 costs, and re-checks.
void requireValidPlan(const core::Problem& problem, const core::Solution& s, double resolution,
                      double speed) {
  const Scene scene(problem);
  REQUIRE(s.status == core::SolveStatus::kSolved);
  REQUIRE(s.operations.size() % 2 == 1);
  std::array<Vec, 2> where{homeOf(problem, 0), homeOf(problem, 1)};
  double total = 0.0;
  for (std::size_t i = 0; i < s.operations.size(); ++i) {
    const core::Operation& op = s.operations[i];
    INFO("operation " << i);
    std::array<int, 2> held{core::kIdle, core::kIdle};
    std::array<int, 2> picks{0, 0};
    std::array<double, 2> len{};
    for (int k = 0; k < 2; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const auto& path = op.arms[kk].path;
      REQUIRE(!path.empty());
      CHECK(path.front().t == 0.0);
      CHECK(toVec(path.front().q) == where[kk]);  // exact: the paths join up
      len[kk] = pathLength(path);
      if (op.kind == core::OperationKind::kTransfer) {
        const int o = op.arms[kk].object;
        held[kk] = o;
        if (o == core::kIdle) {
          for (const core::Waypoint& w : path) CHECK(toVec(w.q) == homeOf(problem, k));
        } else {
          picks[kk] = 1;
          CHECK(graspsObject(scene, k, toVec(path.front().q), o, false));
          CHECK(graspsObject(scene, k, toVec(path.back().q), o, true));
        }
      }
      where[kk] = toVec(path.back().q);
    }
    const double cost = std::max(problem.cost.per_unit * len[0] + problem.cost.pick_drop * picks[0],
                                 problem.cost.per_unit * len[1] + problem.cost.pick_drop * picks[1]);
    CHECK(op.cost == Approx(cost).margin(1e-9));
    total += cost;
    const std::string why = recheck(scene, {op.arms[0].path, op.arms[1].path}, held, resolution / 4, speed);
    CHECK(why == "");
  }
  CHECK(where[0] == homeOf(problem, 0));
  CHECK(where[1] == homeOf(problem, 1));
  CHECK(s.cost == Approx(total).margin(1e-9));
  // And the independent plan checker of `duet check` (its own sampling, clearance 0).
  const check::CheckReport report = check::checkSolution(problem, s);
  INFO((report.violations.empty()
            ? std::string()
            : report.violations.front().rule + ": " + report.violations.front().message));
  CHECK(report.valid());
}

// dRRT* for every motion (no straight shortcut), deterministic.
planners::KukaOracle::Options drrtOptions(int vertices, long iterations) {
  planners::KukaOracle::Options o;
  o.straight_first = false;
  o.prm.vertices = vertices;
  o.drrt.time_limit_s = 0.0;  // iteration limit only: deterministic
  o.drrt.max_iterations = iterations;
  return o;
}

// The default planner (straight motion first, else dRRT*) on small roadmaps, deterministic.
planners::KukaOracle::Options defaultOptions(int vertices, long iterations) {
  planners::KukaOracle::Options o = drrtOptions(vertices, iterations);
  o.straight_first = true;
  return o;
}

planners::KukaOracle::Options straightOptions() {
  planners::KukaOracle::Options o;
  o.planner = planners::KukaOracle::Options::Planner::kStraight;
  return o;
}

// All transfers with at least one arm busy, and the transits between them and home.
std::vector<core::Transfer> allTransfers(int n) {
  std::vector<core::Transfer> out;
  for (int a = core::kIdle; a < n; ++a)
    for (int b = core::kIdle; b < n; ++b)
      if (a != b) out.push_back(core::Transfer{{a, b}});
  return out;
}

}  // namespace

TEST_CASE("kuka oracle: grasps are top-down at the objects' top faces and collision-free",
          "[planners][kuka]") {
  const core::Problem p = handMade(4, false);
  const planners::KukaOracle oracle(p, straightOptions());
  const Scene scene(p);
  int swivels = 0;
  for (int k = 0; k < 2; ++k) {
    for (int o = 0; o < p.numObjects(); ++o) {
      INFO("arm " << k << ", object " << o << ": " << oracle.unreachable(k, o));
      REQUIRE(oracle.grasp(k, o, false) != nullptr);
      for (bool goal : {false, true}) {
        // The primary grasp first, then the swivel grasps: the same tool frame (yaw
        // too), all free, no two closer than the separation.
        const std::vector<Vec>& all = oracle.grasps(k, o, goal);
        REQUIRE(!all.empty());
        CHECK(all.front() == *oracle.grasp(k, o, goal));
        const core::Pose& pose =
            goal ? p.objects[static_cast<std::size_t>(o)].goal : p.objects[static_cast<std::size_t>(o)].start;
        const double yaw = pose.yaw.value_or(0.0);
        for (std::size_t v = 0; v < all.size(); ++v) {
          const Vec& q = all[v];
          CHECK(geometry::KukaArm::withinLimits(q));
          CHECK(graspsObject(scene, k, q, o, goal));
          CHECK(scene.world.arm(k).tool(q).linear().col(0).dot(
                    Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)) > 1 - 1e-4);
          CHECK(scene.world.armFree(k, q));
          CHECK(scene.world.armFree(k, q, scene.held(o)));
          for (std::size_t w = 0; w < v; ++w)
            CHECK((q - all[w]).norm() >= oracle.options().swivel_separation);
        }
        swivels += static_cast<int>(all.size()) - 1;
      }
    }
  }
  CHECK(swivels >= 2 * 4 * 2);  // at least two swivel grasps per arm, object and end
  // Without swivel grasps: the primary grasp only.
  planners::KukaOracle::Options one = straightOptions();
  one.swivel_grasps = 0;
  const planners::KukaOracle primary(p, one);
  for (int k = 0; k < 2; ++k)
    for (int o = 0; o < p.numObjects(); ++o)
      for (bool goal : {false, true}) {
        CHECK(primary.grasps(k, o, goal).size() == 1);
        CHECK(primary.grasps(k, o, goal).front() == oracle.grasps(k, o, goal).front());
      }
}

TEST_CASE(
    "kuka oracle: swivel grasps free paired transfers whose primary grasps collide, no choice worse than the "
    "primary one (generated n = 8)",
    "[planners][kuka]") {
  core::KukaGeneratorOptions g;
  g.objects = 8;
  g.seed = 3;
  g.home_tool_point = scene::homeToolPoint;
  g.pose_reachable = scene::kukaReachabilityHook();
  const core::Problem p = core::generateKuka(g);
  planners::KukaOracle::Options one = straightOptions();
  one.swivel_grasps = 0;
  planners::KukaOracle primary(p, one);
  planners::KukaOracle oracle(p, straightOptions());
  geometry::ArmCollisionWorld::Options wo;
  wo.clearance = oracle.options().world.clearance;
  const Scene scene(p);
  const geometry::ArmCollisionWorld world(
      {scene.world.arm(0), scene.world.arm(1)}, Eigen::Vector2d(p.table.min.x, p.table.min.y),
      Eigen::Vector2d(p.table.max.x, p.table.max.y), Scene::blocks(p), wo);
  int free_primary = 0, free_swivel = 0;
  const double w = oracle.options().swivel_weight;
  // The choice's criterion (kuka_oracle.h): the longest straight length plus w times
  // the grasps' distances from the homes.
  auto criterion = [&](const core::Transfer& t, const std::array<std::array<Vec, 2>, 2>& ends) {
    double longest = 0.0, charge = 0.0;
    for (int k = 0; k < 2; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      longest = std::max(longest, (ends[kk][1] - ends[kk][0]).norm());
      if (t.object[kk] != core::kIdle)
        charge += (ends[kk][0] - homeOf(p, k)).norm() + (ends[kk][1] - homeOf(p, k)).norm();
    }
    return longest + w * charge;
  };
  for (const core::Transfer& t : allTransfers(p.numObjects())) {
    const int i = t.object[0], j = t.object[1];
    const bool a = primary.transferEndsFree(t), b = oracle.transferEndsFree(t);
    INFO("transfer (" << i << ", " << j << ")");
    CHECK((!a || b));  // the primary grasps are among the candidates
    if (i != core::kIdle && j != core::kIdle) {
      free_primary += a;
      free_swivel += b;
    }
    // The ends the oracle uses, checked here: grasps of the objects (or the homes),
    // apart at the planner's clearance exactly when transferEndsFree says so, and no
    // worse by the criterion than the primary grasps when those are apart.
    std::array<std::array<Vec, 2>, 2> ends, primaries;
    for (int k = 0; k < 2; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const int o = t.object[kk];
      for (bool goal : {false, true}) {
        ends[kk][goal] = *oracle.transferEnd(t, k, goal);
        primaries[kk][goal] = *primary.transferEnd(t, k, goal);
        if (o == core::kIdle) {
          CHECK(ends[kk][goal] == homeOf(p, k));
        } else {
          CHECK(graspsObject(scene, k, ends[kk][goal], o, goal));
          CHECK(primaries[kk][goal] == *oracle.grasp(k, o, goal));
        }
      }
    }
    for (bool goal : {false, true}) {
      if (b) CHECK(world.pairFree(ends[0][goal], ends[1][goal], scene.held(i), scene.held(j)));
    }
    if (a) CHECK(criterion(t, ends) <= criterion(t, primaries) + 1e-9);
  }
  INFO(free_primary << " ordered pairs free with the primary grasps, " << free_swivel
                    << " with swivel grasps");
  CHECK(free_swivel > free_primary);
}

namespace {

// Where arm k stands before (`before`) or after transfer t: the grasp of its object at
// the start / goal the transfer uses (checked to be a grasp of the object), or its home.
Vec standAt(planners::KukaOracle& oracle, const core::Problem& p, const core::Transfer& t, int k,
            bool before) {
  const int o = t.object[static_cast<std::size_t>(k)];
  if (o == core::kIdle) return homeOf(p, k);
  const Vec* q = oracle.transferEnd(t, k, !before);
  REQUIRE(q != nullptr);
  const auto& grasps = oracle.grasps(k, o, !before);
  CHECK(std::find(grasps.begin(), grasps.end(), *q) != grasps.end());
  return *q;
}

// Plans the transfer (`from` only) or the transit from -> to; when it plans, checks the
// estimate (at most the length), the arc lengths, the endpoints, an idle arm at home,
// and re-checks the paths at a quarter of the resolution. Returns whether it planned.
bool checkMotion(planners::KukaOracle& oracle, const core::Problem& p, const Scene& scene,
                 const core::Transfer& from, const std::optional<core::Transfer>& to) {
  const bool transfer = !to;
  const core::OperationLengths est =
      transfer ? oracle.estimateTransfer(from) : oracle.estimateTransit(from, *to);
  const core::MotionResult r = transfer ? oracle.transfer(from) : oracle.transit(from, *to);
  if (!r.planned()) return false;
  const core::OperationPaths paths = transfer ? oracle.transferPaths(from) : oracle.transitPaths(from, *to);
  for (int k = 0; k < 2; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    CHECK(est[kk] <= r.length[kk] + 1e-9);
    CHECK(pathLength(paths[kk]) == Approx(r.length[kk]).margin(1e-9));
    CHECK(toVec(paths[kk].front().q) ==
          (transfer ? standAt(oracle, p, from, k, true) : standAt(oracle, p, from, k, false)));
    CHECK(toVec(paths[kk].back().q) ==
          (transfer ? standAt(oracle, p, from, k, false) : standAt(oracle, p, *to, k, true)));
    if (transfer && from.object[kk] == core::kIdle)
      for (const core::Waypoint& w : paths[kk]) CHECK(toVec(w.q) == homeOf(p, k));
  }
  const std::array<int, 2> held = transfer ? from.object : std::array<int, 2>{core::kIdle, core::kIdle};
  CHECK(recheck(scene, paths, held, oracle.options().resolution / 4, oracle.options().max_joint_speed) == "");
  return true;
}

}  // namespace

TEST_CASE("kuka oracle: straight motions start and end right, lengths match, re-checked finer",
          "[planners][kuka]") {
  const core::Problem p = handMade(4, false);
  planners::KukaOracle oracle(p, straightOptions());
  const Scene scene(p);
  int planned = 0, failed = 0;
  for (const core::Transfer& t : allTransfers(p.numObjects())) {
    INFO("transfer (" << t.object[0] << ", " << t.object[1] << ")");
    // The transfer and the transits from home to it and back.
    ++(checkMotion(oracle, p, scene, t, std::nullopt) ? planned : failed);
    ++(checkMotion(oracle, p, scene, core::kHome, t) ? planned : failed);
    ++(checkMotion(oracle, p, scene, t, core::kHome) ? planned : failed);
  }
  INFO(planned << " planned, " << failed << " failed");
  CHECK(planned > 0);
}

TEST_CASE("kuka oracle: dRRT* motions: endpoints, arc lengths, admissible estimates, finer re-check",
          "[planners][kuka]") {
  const core::Problem p = handMade(3, false);
  planners::KukaOracle oracle(p, drrtOptions(300, 3000));
  const Scene scene(p);
  const std::vector<core::Transfer> transfers{{{0, 1}}, {{2, core::kIdle}}, {{core::kIdle, 2}}, {{1, 0}}};
  int planned = 0;
  for (const core::Transfer& t : transfers) {
    INFO("transfer (" << t.object[0] << ", " << t.object[1] << "): " << oracle.lastFailure());
    planned += checkMotion(oracle, p, scene, t, std::nullopt);
    planned += checkMotion(oracle, p, scene, core::kHome, t);
    planned += checkMotion(oracle, p, scene, t, core::kHome);
  }
  planned += checkMotion(oracle, p, scene, transfers[0], transfers[1]);
  planned += checkMotion(oracle, p, scene, transfers[1], transfers[3]);
  CHECK(planned >= 6);
  // Estimates asked again after the planning (more edges known invalid) stay admissible.
  for (const core::Transfer& t : transfers) {
    const core::MotionResult* r = oracle.cachedTransfer(t);
    REQUIRE(r);
    if (!r->planned()) continue;
    const core::OperationLengths est = oracle.estimateTransfer(t);
    CHECK(est[0] <= r->length[0] + 1e-9);
    CHECK(est[1] <= r->length[1] + 1e-9);
  }
}

TEST_CASE("kuka oracle: shortcuts never lengthen a dRRT* path and keep it valid", "[planners][kuka]") {
  const core::Problem p = handMade(3, false);
  const Scene scene(p);
  planners::KukaOracle::Options on = defaultOptions(1000, 3000);
  on.lift_heights.clear();  // more motions for dRRT*: no fast paths, primary grasps only
  on.staggered = false;
  on.swivel_grasps = 0;
  planners::KukaOracle::Options off = on;
  off.shortcut = false;
  planners::KukaOracle with(p, on);  // same roadmaps, same dRRT* runs
  planners::KukaOracle without(p, off);
  int shorter = 0, drrt = 0;
  for (const core::Transfer& t : allTransfers(p.numObjects())) {
    INFO("transfer (" << t.object[0] << ", " << t.object[1] << ")");
    const int before = with.drrtQueries();
    const bool planned = checkMotion(with, p, scene, t, std::nullopt);  // endpoints, lengths, finer re-check
    const core::MotionResult b = without.transfer(t);
    REQUIRE(planned == b.planned());
    if (!planned || with.drrtQueries() == before) continue;  // failed, or the straight motion
    ++drrt;
    const core::MotionResult a = *with.cachedTransfer(t);
    CHECK(a.length[0] <= b.length[0] + 1e-9);
    CHECK(a.length[1] <= b.length[1] + 1e-9);
    shorter += std::max(a.length[0], a.length[1]) < std::max(b.length[0], b.length[1]) - 1e-6;
  }
  INFO(drrt << " transfers planned by dRRT*, " << shorter << " shortened");
  CHECK(drrt > 0);
  CHECK(shorter > 0);
  // Without straight_first there is no shortcut (the roadmap estimates stay admissible).
  planners::KukaOracle paper(p, drrtOptions(300, 3000));
  planners::KukaOracle::Options paper_off = drrtOptions(300, 3000);
  paper_off.shortcut = false;
  planners::KukaOracle paper_without(p, paper_off);
  for (const core::Transfer& t : {core::Transfer{{0, 1}}, core::Transfer{{2, core::kIdle}}}) {
    const core::MotionResult a = paper.transfer(t), b = paper_without.transfer(t);
    CHECK(a.planned() == b.planned());
    CHECK(a.length == b.length);
  }
}

TEST_CASE("kuka oracle: lifted and staggered motions start and end right, lengths match, re-checked finer",
          "[planners][kuka]") {
  const core::Problem p = handMade(4, false);
  const Scene scene(p);
  planners::KukaOracle fast(p, defaultOptions(300, 3000));
  planners::KukaOracle::Options none = defaultOptions(300, 3000);
  none.lift_heights.clear();
  none.staggered = false;
  planners::KukaOracle slow(p, none);
  int planned = 0;
  for (const core::Transfer& t : allTransfers(p.numObjects())) {
    INFO("transfer (" << t.object[0] << ", " << t.object[1] << ")");
    planned += checkMotion(fast, p, scene, t, std::nullopt);  // endpoints, lengths, estimates, finer re-check
    planned += checkMotion(fast, p, scene, core::kHome, t);
    slow.transfer(t);
    slow.transit(core::kHome, t);
  }
  INFO(planned << " planned; lifted " << fast.liftedSuccesses() << ", staggered "
               << fast.staggeredSuccesses());
  CHECK(fast.liftedSuccesses() > 0);
  CHECK(slow.liftedSuccesses() == 0);
  CHECK(slow.staggeredSuccesses() == 0);
  // The motions a fast path answers are not given to dRRT*.
  CHECK(fast.drrtQueries() < slow.drrtQueries());
  CHECK(fast.straightSuccesses() == slow.straightSuccesses());
}

TEST_CASE("kuka oracle: without straight_first dRRT* plans every motion, the options reach the planner",
          "[planners][kuka]") {
  const core::Problem p = handMade(3, false);
  const std::vector<core::Transfer> transfers{{{0, 1}}, {{2, core::kIdle}}, {{core::kIdle, 2}}, {{1, 0}}};
  planners::KukaOracle drrt(p, drrtOptions(200, 2000));
  planners::KukaOracle dflt(p, defaultOptions(200, 2000));
  for (planners::KukaOracle* o : {&drrt, &dflt}) {
    for (const core::Transfer& t : transfers) {
      o->transfer(t);
      o->transit(core::kHome, t);
    }
  }
  CHECK(drrt.straightQueries() == 0);
  CHECK(drrt.straightSuccesses() == 0);
  CHECK(drrt.drrtQueries() == 2 * static_cast<int>(transfers.size()));  // every motion
  // Every motion is tried straight first, except those whose start or goal composite
  // state collides: dRRT* reports them as invalid endpoints at once.
  CHECK(dflt.straightQueries() + dflt.failureCounts().endpoint == 2 * static_cast<int>(transfers.size()));
  // Roadmap size, iteration budget and planner seed reach the planner.
  for (int k = 0; k < 2; ++k) {
    const planners::Roadmap& rm = drrt.roadmap(k);
    CHECK(rm.vertexCount() == 200 + static_cast<int>(rm.specialCount()));
  }
  CHECK(drrt.lastDrrt().iterations <= 2000);
  planners::KukaOracle::Options other = drrtOptions(200, 2000);
  other.prm.seed = 99;
  planners::KukaOracle reseeded(p, other);
  const planners::Roadmap& a = drrt.roadmap(0);
  const planners::Roadmap& b = reseeded.roadmap(0);
  const int v = static_cast<int>(a.specialCount());  // the first random vertex
  CHECK((a.state(v) - b.state(v)).norm() > 1e-6);
}

TEST_CASE("kuka oracle: TOM, lazy TOM, MILP, exhaustive, random and single arm give valid plans",
          "[planners][kuka]") {
  const core::Problem p = handMade(3, false);
  std::map<std::string, double> cost;  // "[lazy ]method" -> cost of its plan
  for (const bool lazy : {false, true}) {
    for (const std::string method : {"tom", "milp", "exhaustive", "random", "single"}) {
      INFO((lazy ? "lazy " : "") << method);
      planners::KukaOracle oracle(p, defaultOptions(300, 2000));
      auto m = core::makeMethod(method, 1);
      REQUIRE(m);
      const core::SolveResult r =
          core::solveRearrangement(oracle, *m,
                                   {.space = core::PlanSpace::kGeneral,
                                    .evaluation = lazy ? core::Evaluation::kLazy : core::Evaluation::kEager,
                                    .time_limit_s = 60.0});
      INFO(r.message);
      if (r.status != core::SolveStatus::kSolved) {
        // Only the random split may commit to an assignment whose motions fail.
        CHECK(method == "random");
        continue;
      }
      const core::Solution s = core::toSolution(oracle, r);
      requireValidPlan(p, s, oracle.options().resolution, oracle.options().max_joint_speed);
      // The plan's cost is the sum of the Eq. 4 costs of its operations (planCost).
      const auto lengths = core::plannedLengths(oracle, r.plan);
      REQUIRE(lengths);
      CHECK(r.cost == Approx(core::planCost(p.cost, r.plan, *lengths).total).margin(1e-9));
      cost[(lazy ? "lazy " : "") + method] = r.cost;
    }
  }
  // The exact methods agree on the optimum of the general space (the planner is
  // deterministic, so every oracle sees the same motions), lazily or eagerly; every
  // other method's plan lies in that space and costs at least as much.
  REQUIRE(cost.count("exhaustive") == 1);
  REQUIRE(cost.count("milp") == 1);
  REQUIRE(cost.count("lazy exhaustive") == 1);
  REQUIRE(cost.count("lazy milp") == 1);
  const double optimum = cost.at("exhaustive");
  const double tol = 1e-9 * std::max(1.0, optimum);
  CHECK(cost.at("milp") == Approx(optimum).margin(tol));
  CHECK(cost.at("lazy exhaustive") == Approx(optimum).margin(tol));
  CHECK(cost.at("lazy milp") == Approx(optimum).margin(tol));
  REQUIRE(cost.count("tom") == 1);
  REQUIRE(cost.count("lazy tom") == 1);
  for (const auto& [name, c] : cost) {
    INFO(name << " " << c << " against the optimum " << optimum);
    CHECK(c >= optimum - tol);
  }
}

TEST_CASE("kuka oracle: lazy TOM with dRRT* gives a valid plan", "[planners][kuka]") {
  const core::Problem p = handMade(3, false);
  planners::KukaOracle oracle(p, drrtOptions(300, 3000));
  auto m = core::makeMethod("tom", 1);
  const core::SolveResult r = core::solveRearrangement(
      oracle, *m,
      {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 60.0});
  INFO(r.message << " / " << oracle.lastFailure());
  REQUIRE(r.status == core::SolveStatus::kSolved);
  requireValidPlan(p, core::toSolution(oracle, r), oracle.options().resolution,
                   oracle.options().max_joint_speed);
}

TEST_CASE("kuka oracle: lazy TOM keeps searching where its matchings run out (generated n = 8, seed 1)",
          "[planners][kuka]") {
  // `duet generate kuka -n 8 --seed 1`: lazy TOM used to end with no plan after its
  // temporary pair blocks left no matching, although eager TOM finds one.
  core::KukaGeneratorOptions g;
  g.objects = 8;
  g.seed = 1;
  g.home_tool_point = scene::homeToolPoint;
  g.pose_reachable = scene::kukaReachabilityHook();
  const core::Problem p = core::generateKuka(g);
  planners::KukaOracle::Options o;
  o.drrt.time_limit_s = 0.0;  // deterministic: iteration limit only
  o.drrt.max_iterations = 3000;
  planners::KukaOracle oracle(p, o);
  auto m = core::makeMethod("tom", 1);
  const core::SolveResult r = core::solveRearrangement(
      oracle, *m,
      {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 300.0});
  INFO(r.message << " / rounds " << r.rounds << " / " << oracle.lastFailure());
  CHECK(r.failed_queries > 0);  // the instance does make lazy TOM retry
  REQUIRE(r.status == core::SolveStatus::kSolved);
  const check::CheckReport report = check::checkSolution(p, core::toSolution(oracle, r));
  CHECK(report.valid());
}

TEST_CASE(
    "kuka oracle: a block walling off an object from one arm fails its motions, lazy TOM routes around it",
    "[planners][kuka]") {
  const core::Problem open = handMade(4, false);
  const core::Problem walled = handMade(4, true);
  planners::KukaOracle free_oracle(open, straightOptions());
  planners::KukaOracle oracle(walled, defaultOptions(300, 2000));
  // Without the block arm 0 grasps the object; with it, it cannot, and arm 1 still can.
  REQUIRE(free_oracle.grasp(0, kWalled, false) != nullptr);
  INFO(oracle.unreachable(0, kWalled));
  CHECK(oracle.grasp(0, kWalled, false) == nullptr);
  CHECK(!oracle.unreachable(0, kWalled).empty());
  REQUIRE(oracle.grasp(1, kWalled, false) != nullptr);
  // Every motion of arm 0 with the object fails; arm 1 alone can carry it.
  CHECK(!oracle.transfer(core::Transfer{{kWalled, core::kIdle}}).planned());
  CHECK(!oracle.transit(core::kHome, core::Transfer{{kWalled, core::kIdle}}).planned());
  CHECK(oracle.transfer(core::Transfer{{core::kIdle, kWalled}}).planned());

  auto m = core::makeMethod("tom", 1);
  const core::SolveResult r = core::solveRearrangement(
      oracle, *m,
      {.space = core::PlanSpace::kGeneral, .evaluation = core::Evaluation::kLazy, .time_limit_s = 60.0});
  INFO(r.message);
  REQUIRE(r.status == core::SolveStatus::kSolved);
  for (const core::Transfer& t : r.plan.transfers) CHECK(t.object[0] != kWalled);
  requireValidPlan(walled, core::toSolution(oracle, r), oracle.options().resolution,
                   oracle.options().max_joint_speed);
}

TEST_CASE("kuka oracle: bad problems are refused with the field named", "[planners][kuka]") {
  core::Problem p = handMade(2, false);
  p.arms[1].home_joints.pop_back();
  CHECK_THROWS_WITH(planners::KukaOracle(p), Catch::Contains("arms/1/home_joints"));
  p = handMade(2, false);
  p.objects[1].size[2] = 0.0;
  CHECK_THROWS_WITH(planners::KukaOracle(p), Catch::Contains("objects/1/size"));
  p = handMade(2, false);
  p.domain = core::Domain::kPicker;
  CHECK_THROWS_WITH(planners::KukaOracle(p), Catch::Contains("domain must be kuka"));
}

TEST_CASE("kuka spaces: the pair tests answer as testing every sample with Bullet does", "[planners][kuka]") {
  const core::Problem p = handMade(2, false);
  const Scene scene(p);
  const geometry::ArmCollisionWorld world = scene::kukaCollisionWorld(p);
  for (const bool holding : {false, true}) {
    INFO((holding ? "holding objects 0 and 1" : "empty hands"));
    const std::optional<geometry::Box3> h0 = holding ? scene.held(0) : std::nullopt;
    const std::optional<geometry::Box3> h1 = holding ? scene.held(1) : std::nullopt;
    const planners::KukaArmSpace s0(world, 0, h0), s1(world, 1, h1);
    const planners::KukaPairSpace pair(s0, s1);
    core::Xoshiro256 rng(holding ? 11 : 7);
    int colliding_edges = 0, free_edges = 0, colliding_states = 0;
    for (int i = 0; i < 400; ++i) {
      // Both arms turned and tilted towards each other (q2 > 0 leans towards the
      // base's +x, the other arm), so
      // that a fair share of the states and edges collide.
      Vec a0 = s0.sample(rng), a1 = s1.sample(rng);
      a0[0] = rng.uniform(-0.6, 0.6);
      a1[0] = rng.uniform(-0.6, 0.6);
      a0[1] = rng.uniform(0.3, 1.8);
      a1[1] = rng.uniform(0.3, 1.8);
      // Edges of 0.1 to 1 rad in random directions.
      const Vec d0 = s0.sample(rng) - a0, d1 = s1.sample(rng) - a1;
      const Vec b0 = a0 + rng.uniform(0.1, 1.0) * d0.normalized(),
                b1 = a1 + rng.uniform(0.1, 1.0) * d1.normalized();
      const auto steps = static_cast<int>(
          std::ceil(std::max((b0 - a0).norm(), (b1 - a1).norm()) / planners::kDefaultKukaResolution));
      bool every = true;
      for (int j = 0; j <= steps && every; ++j) {
        const double u = static_cast<double>(j) / steps;
        every = world.pairFree(a0 + u * (b0 - a0), a1 + u * (b1 - a1), h0, h1);
      }
      CHECK(pair.pairEdgeValid(a0, b0, a1, b1) == every);
      ++(every ? free_edges : colliding_edges);
      const bool state_free = world.pairFree(a0, a1, h0, h1);
      CHECK(pair.pairStateValid(a0, a1) == state_free);
      if (!state_free) ++colliding_states;
    }
    INFO(colliding_edges << " colliding edges, " << free_edges << " free, " << colliding_states
                         << " colliding states");
    CHECK(colliding_edges > 10);
    CHECK(free_edges > 10);
    CHECK(colliding_states > 0);
  }
}
