#include "kuka_plan_checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "duet/scene/kuka_scene.h"

namespace duet::check::detail {
namespace {

using core::kIdle;
using core::kNumArms;
using core::OperationKind;
using core::Waypoint;

double qDistance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size() && d < b.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}

std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double u) {
  std::vector<double> q(a.size());
  for (std::size_t d = 0; d < a.size() && d < b.size(); ++d) q[d] = a[d] + u * (b[d] - a[d]);
  return q;
}

std::string showQ(const std::vector<double>& q) {
  std::string s = "(";
  for (std::size_t d = 0; d < q.size(); ++d) s += fmt::format("{}{:.6g}", d == 0 ? "" : ", ", q[d]);
  return s + ")";
}

// Times never decrease and equal times hold equal configurations (else the timing rule
// has reported the path and it is not sampled).
bool wellTimed(const std::vector<Waypoint>& p, double tol) {
  for (std::size_t j = 1; j < p.size(); ++j) {
    if (p[j].t < p[j - 1].t || (p[j].t == p[j - 1].t && qDistance(p[j].q, p[j - 1].q) > tol)) return false;
  }
  return true;
}

// The configuration of a well-timed path at time t (held before the first and after the
// last waypoint; linear in between).
std::vector<double> configAt(const std::vector<Waypoint>& p, double t) {
  if (t <= p.front().t) return p.front().q;
  if (t >= p.back().t) return p.back().q;
  const auto it =
      std::upper_bound(p.begin(), p.end(), t, [](double v, const Waypoint& w) { return v < w.t; });
  const std::size_t j1 = static_cast<std::size_t>(it - p.begin()), j0 = j1 - 1;
  return lerp(p[j0].q, p[j1].q, (t - p[j0].t) / (p[j1].t - p[j0].t));
}

// Where an arm is at an operation boundary: at its home (object kIdle), or at an
// object's start or goal.
struct Place {
  int object = kIdle;
  bool goal = false;
};

class KukaChecker {
 public:
  KukaChecker(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options,
              std::vector<Violation>& out)
      : pb_(problem), sol_(solution), opt_(options), out_(out), world_(scene::kukaCollisionWorld(problem)) {}

  void run(bool structured) {
    // The file reader guarantees 7 joints per waypoint; a solution built in code may not.
    for (int i = 0; i < numOps(); ++i) {
      for (int k = 0; k < kNumArms; ++k) {
        for (const Waypoint& w : op(i).arms[static_cast<std::size_t>(k)].path) {
          if (w.q.size() != static_cast<std::size_t>(core::kKukaJoints)) {
            add("joint-limits", i,
                fmt::format("arm '{}' has a waypoint of {} joint values, not 7", arm(k).name, w.q.size()));
            return;
          }
        }
      }
    }
    checkLimits();
    if (structured) checkEnds();
    for (int i = 0; i < numOps(); ++i) checkCollisions(i);
  }

 private:
  int numOps() const { return static_cast<int>(sol_.operations.size()); }
  const core::Operation& op(int i) const { return sol_.operations[static_cast<std::size_t>(i)]; }
  const core::Arm& arm(int k) const { return pb_.arms[static_cast<std::size_t>(k)]; }
  const core::Object& object(int o) const { return pb_.objects[static_cast<std::size_t>(o)]; }
  void add(const char* rule, int i, std::string message) { out_.push_back({rule, i, std::move(message)}); }

  // [joint-limits]: the first waypoint of each path with a joint beyond its limit.
  void checkLimits() {
    for (int i = 0; i < numOps(); ++i) {
      for (int k = 0; k < kNumArms; ++k) {
        const auto& path = op(i).arms[static_cast<std::size_t>(k)].path;
        bool reported = false;
        for (std::size_t w = 0; w < path.size() && !reported; ++w) {
          for (int j = 0; j < core::kKukaJoints && !reported; ++j) {
            const double q = path[w].q.at(static_cast<std::size_t>(j)), limit = core::kukaJointLimit(j);
            if (std::abs(q) > limit) {
              add("joint-limits", i,
                  fmt::format("arm '{}' waypoint {}: joint {} = {:.9g} rad is outside its limit +-{:.9g} rad "
                              "({} deg)",
                              arm(k).name, w, j + 1, q, limit,
                              core::kKukaJointLimitsDeg[static_cast<std::size_t>(j)]));
              reported = true;
            }
          }
        }
      }
    }
  }

  // Where arm k stands at the start and the end of operation i of `plan` (plan.h).
  static std::pair<Place, Place> places(const core::Plan& plan, int i, int k) {
    const auto m = static_cast<int>(plan.transfers.size());
    auto objectOf = [&](int t) {
      return plan.transfers[static_cast<std::size_t>(t)].object[static_cast<std::size_t>(k)];
    };
    if (i % 2 == 1) return {Place{objectOf(i / 2), false}, Place{objectOf(i / 2), true}};
    const int j = i / 2;
    const Place from = j == 0 ? Place{} : Place{objectOf(j - 1), true};
    const Place to = j == m ? Place{} : Place{objectOf(j), false};
    return {from, to};
  }

  std::string placeName(const Place& p) const {
    if (p.object == kIdle) return "its home joints";
    return fmt::format("the top-down grasp of object '{}' at its {}", object(p.object).name,
                       p.goal ? "goal" : "start");
  }

  // Why configuration q of arm k is not at place p, or nullopt when it is.
  std::optional<std::string> offPlace(int k, const std::vector<double>& q, const Place& p) const {
    if (p.object == kIdle) {
      const double d = qDistance(q, arm(k).home_joints);
      if (d <= opt_.joint_tol) return std::nullopt;
      return fmt::format("{} is {:.3g} rad from the home joints {}", showQ(q), d, showQ(arm(k).home_joints));
    }
    const core::Object& o = object(p.object);
    const Eigen::Isometry3d target = scene::graspFrame(p.goal ? o.goal : o.start, o.size);
    const Eigen::Isometry3d tool = world_.arm(k).tool(scene::jointVector(q));
    const double dp = (tool.translation() - target.translation()).norm();
    const double da = Eigen::AngleAxisd(tool.linear().transpose() * target.linear()).angle();
    if (dp <= opt_.grasp_position_tol && da <= opt_.grasp_angle_tol) return std::nullopt;
    return fmt::format(
        "{} puts the tool {:.4g} m and {:.3g} rad away from the grasp (tolerances {:.3g} m, {:.3g} rad)",
        showQ(q), dp, da, opt_.grasp_position_tol, opt_.grasp_angle_tol);
  }

  // [path-endpoints] and [idle-at-home]: each path starts where the previous operation
  // left the arm (the same joints; home joints before the first) and ends at the place
  // the operation leaves the arm (home joints or the grasp of the object's start or
  // goal); an idle arm keeps its home joints throughout.
  void checkEnds() {
    const core::Plan plan = core::planOf(sol_);
    for (int k = 0; k < kNumArms; ++k) {
      const std::vector<double>* left_at = &arm(k).home_joints;
      for (int i = 0; i < numOps(); ++i) {
        const core::ArmMotion& m = op(i).arms[static_cast<std::size_t>(k)];
        const auto [from, to] = plan.transfers.empty() ? std::pair<Place, Place>{} : places(plan, i, k);
        if (op(i).kind == OperationKind::kTransfer && m.object == kIdle) {
          for (std::size_t w = 0; w < m.path.size(); ++w) {
            if (qDistance(m.path[w].q, arm(k).home_joints) > opt_.joint_tol) {
              add("idle-at-home", i,
                  fmt::format("idle arm '{}' is at {} (waypoint {}), not at its home joints {}", arm(k).name,
                              showQ(m.path[w].q), w, showQ(arm(k).home_joints)));
              break;
            }
          }
        } else {
          if (auto why = offPlace(k, m.path.front().q, from)) {
            add("path-endpoints", i,
                fmt::format("arm '{}' path must start at {}: {}", arm(k).name, placeName(from), *why));
          } else if (qDistance(m.path.front().q, *left_at) > opt_.joint_tol) {
            add("path-endpoints", i,
                fmt::format("arm '{}' path starts at {}, but the previous operation left it at {}",
                            arm(k).name, showQ(m.path.front().q), showQ(*left_at)));
          }
          if (auto why = offPlace(k, m.path.back().q, to)) {
            add("path-endpoints", i,
                fmt::format("arm '{}' path must end at {}: {}", arm(k).name, placeName(to), *why));
          }
        }
        left_at = &m.path.back().q;
      }
    }
  }

  // [obstacle-collision] and [arm-collision] of operation i: both paths sampled at the
  // union of their waypoint times and, between those, at steps of at most joint_step in
  // every joint (linear interpolation in joint space). The first collision of each kind
  // per arm is reported.
  void checkCollisions(int i) {
    const auto& m0 = op(i).arms[0];
    const auto& m1 = op(i).arms[1];
    if (!wellTimed(m0.path, opt_.position_tol) || !wellTimed(m1.path, opt_.position_tol)) return;
    std::array<std::optional<geometry::Box3>, kNumArms> held;
    if (op(i).kind == OperationKind::kTransfer) {
      for (int k = 0; k < kNumArms; ++k) {
        const int o = op(i).arms[static_cast<std::size_t>(k)].object;
        if (o != kIdle) held[static_cast<std::size_t>(k)] = scene::heldBox(object(o).size);
      }
    }
    std::vector<double> times;
    for (const auto* p : {&m0.path, &m1.path}) {
      for (const Waypoint& w : *p) times.push_back(w.t);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::array<bool, kNumArms> scene_hit{false, false};
    bool pair_hit = false;
    auto test = [&](const std::vector<double>& q0, const std::vector<double>& q1, double t) {
      const std::array<const std::vector<double>*, kNumArms> q{&q0, &q1};
      for (int k = 0; k < kNumArms; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        if (scene_hit[ku] || world_.armFree(k, scene::jointVector(*q[ku]), held[ku])) continue;
        scene_hit[ku] = true;
        const int o = op(i).arms[ku].object;
        add("obstacle-collision", i,
            fmt::format("arm '{}'{} meets the table, a block or itself at t = {:.6g} s (joints {})",
                        arm(k).name, held[ku] ? fmt::format(" carrying '{}'", object(o).name) : std::string(),
                        t, showQ(*q[ku])));
      }
      if (!pair_hit && !world_.pairFree(scene::jointVector(q0), scene::jointVector(q1), held[0], held[1])) {
        pair_hit = true;
        add("arm-collision", i,
            fmt::format("arms '{}' and '{}' collide at t = {:.6g} s (joints {} and {})", arm(0).name,
                        arm(1).name, t, showQ(q0), showQ(q1)));
      }
      return scene_hit[0] && scene_hit[1] && pair_hit;
    };
    if (times.size() == 1) {
      test(m0.path.front().q, m1.path.front().q, times[0]);
      return;
    }
    for (std::size_t s = 0; s + 1 < times.size(); ++s) {
      const double ta = times[s], tb = times[s + 1];
      const std::vector<double> a0 = configAt(m0.path, ta), b0 = configAt(m0.path, tb);
      const std::vector<double> a1 = configAt(m1.path, ta), b1 = configAt(m1.path, tb);
      double widest = 0.0;
      for (std::size_t d = 0; d < a0.size(); ++d) widest = std::max(widest, std::abs(b0[d] - a0[d]));
      for (std::size_t d = 0; d < a1.size(); ++d) widest = std::max(widest, std::abs(b1[d] - a1[d]));
      const int steps = std::max(1, static_cast<int>(std::ceil(widest / opt_.joint_step)));
      for (int j = s == 0 ? 0 : 1; j <= steps; ++j) {
        const double u = static_cast<double>(j) / steps;
        if (test(lerp(a0, b0, u), lerp(a1, b1, u), ta + u * (tb - ta))) return;
      }
    }
  }

  const core::Problem& pb_;
  const core::Solution& sol_;
  const CheckOptions& opt_;
  std::vector<Violation>& out_;
  geometry::ArmCollisionWorld world_;
};

}  // namespace

void checkKukaPlan(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options,
                   bool structured, std::vector<Violation>& out) {
  KukaChecker(problem, solution, options, out).run(structured);
}

}  // namespace duet::check::detail
