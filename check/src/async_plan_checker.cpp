// The asynchronous-schedule rules of the plan checker (plan_checker.h, "Asynchronous
// schedules"). Independent of the smoother that writes schedules (planners/smoothing.h):
// it uses the problem model, core's time model (core/duration.h) and the scene only.
#include "async_plan_checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "duet/core/duration.h"
#include "duet/geometry/closest_approach.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/obstacles.h"

namespace duet::check::detail {
namespace {

using core::kIdle;
using core::kNumArms;
using core::OperationKind;
using core::Waypoint;
using Q = std::vector<double>;

double dist(const Q& a, const Q& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size() && d < b.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}
Q lerp(const Q& a, const Q& b, double u) {
  Q q(a.size());
  for (std::size_t d = 0; d < q.size(); ++d) q[d] = a[d] + u * (b[d] - a[d]);
  return q;
}

// One piece of an arm's whole timeline: linear from q0 at t0 to q1 at t1, holding `held`.
struct Span {
  double t0 = 0.0, t1 = 0.0;
  Q q0, q1;
  int held = kIdle;
};

class ScheduleChecker {
 public:
  ScheduleChecker(const core::Problem& pb, const core::Solution& sol, const CheckOptions& opt,
                  std::vector<Violation>& out, std::vector<std::string>& notes)
      : pb_(pb), sol_(sol), sch_(*sol.schedule), opt_(opt), out_(out), notes_(notes) {}

  void run() {
    if (!checkShape()) return;
    bool timed = true;
    for (int k = 0; k < kNumArms; ++k) timed = checkTiming(k) && timed;
    for (int k = 0; k < kNumArms; ++k) checkPaths(k);
    if (!timed) return;
    for (int k = 0; k < kNumArms; ++k) {
      checkVelocity(k);
      buildSpans(k);
    }
    if (pb_.domain == core::Domain::kPicker) {
      checkDiscs();
      checkObstacles();
    } else {
      checkKuka();
    }
    notes_.push_back(
        fmt::format("asynchronous schedule: duration {:.6g} s (the synchronous plan at full speed: {:.6g} s)",
                    sch_.duration(), core::synchronousDuration(pb_, sol_)));
  }

 private:
  void add(const char* rule, int op, std::string msg) { out_.push_back({rule, op, std::move(msg)}); }
  const std::string& armName(int k) const { return pb_.arms[static_cast<std::size_t>(k)].name; }
  int numOps() const { return static_cast<int>(sol_.operations.size()); }
  const std::vector<Waypoint>& timed(int k, int i) const {
    return sch_.arms[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  }
  const core::ArmMotion& motion(int k, int i) const {
    return sol_.operations[static_cast<std::size_t>(i)].arms[static_cast<std::size_t>(k)];
  }
  int carried(int k, int i) const {
    return sol_.operations[static_cast<std::size_t>(i)].kind == OperationKind::kTransfer ? motion(k, i).object
                                                                                         : kIdle;
  }

  // [schedule-shape]: one non-empty path per operation and arm, configurations of the domain's size.
  bool checkShape() {
    const std::size_t dim =
        pb_.domain == core::Domain::kKuka ? static_cast<std::size_t>(core::kKukaJoints) : 2;
    bool ok = true;
    for (int k = 0; k < kNumArms; ++k) {
      const auto& arm = sch_.arms[static_cast<std::size_t>(k)];
      if (arm.size() != sol_.operations.size()) {
        add("schedule-shape", -1,
            fmt::format("arm '{}' has {} scheduled paths for {} operations", armName(k), arm.size(),
                        sol_.operations.size()));
        ok = false;
        continue;
      }
      for (int i = 0; i < numOps(); ++i) {
        if (timed(k, i).empty()) {
          add("schedule-shape", i, fmt::format("arm '{}' has an empty scheduled path", armName(k)));
          ok = false;
        }
        for (const Waypoint& w : timed(k, i)) {
          if (w.q.size() != dim) {
            add("schedule-shape", i,
                fmt::format("arm '{}' has a scheduled waypoint of {} values, not {}", armName(k), w.q.size(),
                            dim));
            ok = false;
            break;
          }
        }
        for (const Waypoint& w : motion(k, i).path) {
          if (w.q.size() != dim) ok = false;
        }
      }
    }
    return ok;
  }

  // [schedule-timing] times start at >= 0, never decrease (within and across operations),
  // no jumps; [dwell] the arm rests at least the dwell time at each pick and drop.
  bool checkTiming(int k) {
    bool ok = true;
    double last = 0.0;
    for (int i = 0; i < numOps(); ++i) {
      const auto& p = timed(k, i);
      if (p.front().t < last) {
        add("schedule-timing", i,
            fmt::format("arm '{}' starts operation {} at t = {:.9g} s, before {:.9g} s (the end of the "
                        "previous one, or 0)",
                        armName(k), i, p.front().t, last));
        ok = false;
      }
      // A pick before a transfer in which the arm carries an object, a drop after it.
      const bool pick = i > 0 && carried(k, i) != kIdle;
      const bool drop = i > 0 && carried(k, i - 1) != kIdle;
      if ((pick || drop) && p.front().t - last < pb_.timing.dwell - 1e-9) {
        add("dwell", i,
            fmt::format(
                "arm '{}' rests {:.9g} s at its {} before operation {}, less than the dwell time {:.9g} s",
                armName(k), p.front().t - last, pick ? "pick" : "drop", i, pb_.timing.dwell));
      }
      for (std::size_t j = 1; j < p.size(); ++j) {
        if (p[j].t < p[j - 1].t) {
          add("schedule-timing", i,
              fmt::format("arm '{}': scheduled waypoint {} has t = {:.9g} < {:.9g}", armName(k), j, p[j].t,
                          p[j - 1].t));
          ok = false;
        } else if (p[j].t == p[j - 1].t && dist(p[j].q, p[j - 1].q) > opt_.position_tol) {
          add("schedule-timing", i,
              fmt::format("arm '{}': scheduled waypoints {} and {} jump at t = {:.9g}", armName(k), j - 1, j,
                          p[j].t));
          ok = false;
        }
      }
      last = std::max(last, p.back().t);
    }
    // The final drop: the arm rests after its last transfer (always followed by a transit).
    return ok;
  }

  // [schedule-path]: the scheduled path of each operation runs along the operation's path:
  // it starts at its first and ends at its last waypoint and passes every vertex in order;
  // every scheduled waypoint lies on the segment being run (within position_tol), never
  // behind the previous one.
  void checkPaths(int k) {
    for (int i = 0; i < numOps(); ++i) {
      std::vector<Q> v;
      for (const Waypoint& w : motion(k, i).path) {
        if (v.empty() || dist(v.back(), w.q) > 0.0) v.push_back(w.q);
      }
      const auto& p = timed(k, i);
      const double tol = opt_.position_tol;
      auto fail = [&](std::size_t j, const std::string& why) {
        add("schedule-path", i, fmt::format("arm '{}': scheduled waypoint {} {}", armName(k), j, why));
      };
      if (dist(p.front().q, v.front()) > tol) {
        fail(0, "is not where the operation's path starts");
        continue;
      }
      std::size_t seg = 0;  // on [v[seg], v[seg+1]]
      double u = 0.0;       // arc position on it
      bool ok = true;
      for (std::size_t j = 1; j < p.size() && ok; ++j) {
        for (;;) {
          if (seg + 1 >= v.size()) {
            if (dist(p[j].q, v.back()) > tol) {
              fail(j, "lies beyond the end of the operation's path");
              ok = false;
            }
            break;
          }
          const Q& a = v[seg];
          const Q& b = v[seg + 1];
          const double len = dist(a, b);
          double proj = 0.0;
          for (std::size_t d = 0; d < a.size(); ++d) proj += (p[j].q[d] - a[d]) * (b[d] - a[d]);
          proj /= len;
          const double off = dist(p[j].q, lerp(a, b, std::clamp(proj / len, 0.0, 1.0)));
          if (off <= tol && proj >= u - tol && proj <= len + tol) {
            u = std::min(proj, len);
            break;
          }
          if (len - u <= tol) {  // at the segment's end: go on to the next one
            ++seg;
            u = 0.0;
            continue;
          }
          fail(j, fmt::format("leaves the operation's path (it skips vertex {} or goes back)", seg + 1));
          ok = false;
          break;
        }
      }
      if (!ok) continue;
      const bool at_end = seg + 1 >= v.size() || (seg + 2 == v.size() && dist(v[seg], v[seg + 1]) - u <= tol);
      if (!at_end || dist(p.back().q, v.back()) > tol)
        fail(p.size() - 1, "is not where the operation's path ends");
    }
  }

  // [velocity]: every scheduled piece within the arm's speed limits (core/duration.h).
  void checkVelocity(int k) {
    for (int i = 0; i < numOps(); ++i) {
      const auto& p = timed(k, i);
      for (std::size_t j = 1; j < p.size(); ++j) {
        const double need = core::armMotionTime(pb_, k, p[j - 1].q, p[j].q);
        const double have = p[j].t - p[j - 1].t;
        if (need > have * (1.0 + 1e-9) + 1e-12) {
          add("velocity", i,
              fmt::format("arm '{}' moves from scheduled waypoint {} to {} in {:.9g} s; its speed limits "
                          "need {:.9g} s",
                          armName(k), j - 1, j, have, need));
          break;
        }
      }
    }
  }

  // Arm k's whole timeline: rests between operations (holding the object of an adjacent
  // transfer, conservatively), runs each scheduled path, rests after the last one.
  void buildSpans(int k) {
    auto& s = spans_[static_cast<std::size_t>(k)];
    double t = 0.0;
    Q at = timed(k, 0).front().q;
    for (int i = 0; i < numOps(); ++i) {
      const auto& p = timed(k, i);
      const int held_gap = carried(k, i) != kIdle ? carried(k, i) : (i > 0 ? carried(k, i - 1) : kIdle);
      if (p.front().t > t) s.push_back({t, p.front().t, at, at, held_gap});
      for (std::size_t j = 1; j < p.size(); ++j) {
        if (p[j].t > p[j - 1].t) s.push_back({p[j - 1].t, p[j].t, p[j - 1].q, p[j].q, carried(k, i)});
      }
      t = std::max(t, p.back().t);
      at = p.back().q;
    }
    end_ = std::max(end_, t);
    last_q_[static_cast<std::size_t>(k)] = at;
  }

  // Linear motion of arm k over [lo, hi] (inside one span, or resting after the last).
  std::pair<std::pair<Q, Q>, int> over(int k, double lo, double hi) const {
    const auto& s = spans_[static_cast<std::size_t>(k)];
    const double mid = 0.5 * (lo + hi);
    const auto it =
        std::upper_bound(s.begin(), s.end(), mid, [](double v, const Span& sp) { return v < sp.t1; });
    if (it == s.end() || mid < it->t0) {
      const Q q = it == s.end() ? last_q_[static_cast<std::size_t>(k)] : it->q0;
      return {{q, q}, it == s.end() ? kIdle : it->held};
    }
    const double u0 = (lo - it->t0) / (it->t1 - it->t0), u1 = (hi - it->t0) / (it->t1 - it->t0);
    return {{lerp(it->q0, it->q1, u0), lerp(it->q0, it->q1, u1)}, it->held};
  }

  std::vector<double> breakpoints() const {
    std::vector<double> times{0.0, end_};
    for (const auto& s : spans_) {
      for (const Span& sp : s) {
        times.push_back(sp.t0);
        times.push_back(sp.t1);
      }
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
  }

  int opAt(int k, double t) const {
    for (int i = 0; i < numOps(); ++i) {
      if (t <= timed(k, i).back().t) return i;
    }
    return numOps() - 1;
  }

  // [arm-collision], picker: exact closest approach on every piece of the merged timelines.
  void checkDiscs() {
    const double need = pb_.arms[0].radius + pb_.arms[1].radius - opt_.clearance_tol;
    const std::vector<double> times = breakpoints();
    for (std::size_t s = 0; s + 1 < times.size(); ++s) {
      const auto m0 = over(0, times[s], times[s + 1]).first;
      const auto m1 = over(1, times[s], times[s + 1]).first;
      const geometry::LinearMotion a{
          {m0.first[0], m0.first[1]}, {m0.second[0], m0.second[1]}, times[s], times[s + 1]};
      const geometry::LinearMotion b{
          {m1.first[0], m1.first[1]}, {m1.second[0], m1.second[1]}, times[s], times[s + 1]};
      const geometry::TimedApproach c = geometry::closestApproach(a, b);
      if (c.distance < need) {
        add("arm-collision", opAt(0, c.time),
            fmt::format("scheduled arms '{}' and '{}' come within {:.9g} of each other at t = {:.9g} s (sum "
                        "of radii {:.9g})",
                        armName(0), armName(1), c.distance, c.time, need + opt_.clearance_tol));
        return;
      }
    }
  }

  // [obstacle-collision], picker: each scheduled segment against each obstacle polygon.
  void checkObstacles() {
    const std::vector<geometry::Polygon> polygons = scene::obstaclePolygons(pb_);
    for (int k = 0; k < kNumArms; ++k) {
      const double r = pb_.arms[static_cast<std::size_t>(k)].radius;
      for (const Span& sp : spans_[static_cast<std::size_t>(k)]) {
        for (std::size_t o = 0; o < polygons.size(); ++o) {
          const auto a =
              geometry::segmentPolygonDistance({sp.q0[0], sp.q0[1]}, {sp.q1[0], sp.q1[1]}, polygons[o]);
          if (a.distance < r - opt_.clearance_tol || (r == 0.0 && a.distance == 0.0)) {
            add("obstacle-collision", opAt(k, sp.t0),
                fmt::format("scheduled arm '{}' comes within {:.9g} of obstacle {} at t = {:.9g} s",
                            armName(k), a.distance, o, sp.t0 + a.u * (sp.t1 - sp.t0)));
            return;
          }
        }
      }
    }
  }

  // Kuka: [joint-limits] on every scheduled waypoint; [arm-collision] by
  // ArmCollisionWorld::pairFree at the merged breakpoints and every joint_step radians
  // between them, each arm with the box it holds.
  void checkKuka() {
    for (int k = 0; k < kNumArms; ++k) {
      for (int i = 0; i < numOps(); ++i) {
        for (const Waypoint& w : timed(k, i)) {
          for (int j = 0; j < core::kKukaJoints; ++j) {
            if (std::abs(w.q[static_cast<std::size_t>(j)]) > core::kukaJointLimit(j)) {
              add("joint-limits", i,
                  fmt::format("scheduled arm '{}': joint {} = {:.9g} rad beyond its limit", armName(k), j + 1,
                              w.q[static_cast<std::size_t>(j)]));
              return;
            }
          }
        }
      }
    }
    const geometry::ArmCollisionWorld world = scene::kukaCollisionWorld(pb_);
    auto box = [&](int held) -> std::optional<geometry::Box3> {
      if (held == kIdle) return std::nullopt;
      return scene::heldBox(pb_.objects[static_cast<std::size_t>(held)].size);
    };
    const std::vector<double> times = breakpoints();
    for (std::size_t s = 0; s + 1 < times.size(); ++s) {
      const auto [m0, h0] = over(0, times[s], times[s + 1]);
      const auto [m1, h1] = over(1, times[s], times[s + 1]);
      double widest = 0.0;
      for (std::size_t d = 0; d < m0.first.size(); ++d) {
        widest =
            std::max({widest, std::abs(m0.second[d] - m0.first[d]), std::abs(m1.second[d] - m1.first[d])});
      }
      const int steps = std::max(1, static_cast<int>(std::ceil(widest / opt_.joint_step)));
      for (int j = 0; j <= steps; ++j) {
        const double u = static_cast<double>(j) / steps;
        const Q q0 = lerp(m0.first, m0.second, u), q1 = lerp(m1.first, m1.second, u);
        if (!world.pairFree(scene::jointVector(q0), scene::jointVector(q1), box(h0), box(h1))) {
          const double t = times[s] + u * (times[s + 1] - times[s]);
          add("arm-collision", opAt(0, t),
              fmt::format("scheduled arms '{}' and '{}' collide at t = {:.6g} s", armName(0), armName(1), t));
          return;
        }
      }
    }
  }

  const core::Problem& pb_;
  const core::Solution& sol_;
  const core::Schedule& sch_;
  const CheckOptions& opt_;
  std::vector<Violation>& out_;
  std::vector<std::string>& notes_;
  std::array<std::vector<Span>, kNumArms> spans_;
  std::array<Q, kNumArms> last_q_;
  double end_ = 0.0;
};

}  // namespace

void checkSchedule(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options,
                   std::vector<Violation>& out, std::vector<std::string>& notes) {
  if (!solution.schedule) return;
  ScheduleChecker(problem, solution, options, out, notes).run();
}

}  // namespace duet::check::detail
