#include "duet/check/plan_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "duet/core/io.h"
#include "duet/geometry/closest_approach.h"
#include "duet/scene/obstacles.h"
#include "async_plan_checker.h"
#include "kuka_plan_checker.h"

namespace duet::check {
namespace {

using core::kIdle;
using core::kNumArms;
using core::OperationKind;
using geometry::Vec2;

Vec2 toVec(const std::vector<double>& q) { return q.size() >= 2 ? Vec2(q[0], q[1]) : Vec2::Zero(); }
// Euclidean distance of two configurations (any dimension; the picker's is 2).
double qDistance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size() && d < b.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}
Vec2 toVec(const core::Pose& p) { return Vec2(p.x, p.y); }
std::string show(const Vec2& v) { return fmt::format("({:.9g}, {:.9g})", v.x(), v.y()); }

// Position of a piecewise-linear path at time t, for t inside piece `j` = [t_j, t_{j+1}].
// Queries must come in increasing time order (the cursor only moves forward), so a
// sweep over all pieces costs O(waypoints) in total.
struct PathCursor {
  const std::vector<core::Waypoint>* path;
  std::size_t hint = 0;
  // Linear motion of the path over [lo, hi] (lo < hi), holding the last position after its end.
  geometry::LinearMotion over(double lo, double hi) {
    const auto& p = *path;
    const double mid = 0.5 * (lo + hi);
    for (std::size_t& j = hint; j + 1 < p.size(); ++j) {
      if (p[j].t <= mid && mid <= p[j + 1].t && p[j + 1].t > p[j].t) {
        const geometry::LinearMotion seg{toVec(p[j].q), toVec(p[j + 1].q), p[j].t, p[j + 1].t};
        return {seg.at(lo), seg.at(hi), lo, hi};
      }
    }
    const Vec2 last = mid >= p.back().t ? toVec(p.back().q) : toVec(p.front().q);
    return {last, last, lo, hi};
  }
};

class Checker {
 public:
  Checker(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options)
      : pb_(problem), sol_(solution), opt_(options) {}

  CheckReport run() {
    // A plan comes with the status solved, or with time_limit / interrupted when the
    // search was stopped after it had found one (its best plan so far).
    const bool stopped_with_plan = (sol_.status == core::SolveStatus::kTimeLimit ||
                                    sol_.status == core::SolveStatus::kInterrupted) &&
                                   !sol_.operations.empty();
    if (sol_.status != core::SolveStatus::kSolved && !stopped_with_plan) {
      add("status", -1, fmt::format("the solution's status is '{}': there is no plan to check",
                                    duet::toString(sol_.status)));
      return std::move(report_);
    }
    const bool structured = checkAlternation();
    checkObjects();
    checkTiming();
    const bool picker = pb_.domain == core::Domain::kPicker;
    if (picker && structured) checkEndpoints();
    checkCosts();
    if (picker) {
      checkArmCollisions();
      checkObstacles();
    } else {
      detail::checkKukaPlan(pb_, sol_, opt_, structured, report_.violations);
    }
    // The asynchronous schedule, when there is one (async_plan_checker.cpp); the rules
    // above have checked its paths as a synchronous plan.
    if (sol_.schedule && structured) detail::checkSchedule(pb_, sol_, opt_, report_.violations, report_.notes);
    std::stable_sort(report_.violations.begin(), report_.violations.end(),
                     [](const Violation& a, const Violation& b) { return a.operation < b.operation; });
    return std::move(report_);
  }

 private:
  void add(const char* rule, int op, std::string message) { report_.violations.push_back({rule, op, std::move(message)}); }
  const std::string& armName(int arm) const { return pb_.arms[static_cast<std::size_t>(arm)].name; }
  const std::string& objName(int o) const { return pb_.objects[static_cast<std::size_t>(o)].name; }
  int numOps() const { return static_cast<int>(sol_.operations.size()); }
  const core::Operation& op(int i) const { return sol_.operations[static_cast<std::size_t>(i)]; }

  bool checkAlternation() {
    bool ok = true;
    if (numOps() == 0) return pb_.numObjects() == 0;
    if (numOps() % 2 == 0) {
      add("alternation", -1,
          fmt::format("{} operations: a plan has an odd number (transit, transfer, ..., transfer, transit)", numOps()));
      ok = false;
    }
    for (int i = 0; i < numOps(); ++i) {
      const OperationKind want = core::operationKindAt(i);
      if (op(i).kind != want) {
        add("alternation", i,
            fmt::format("operation {} is a {}, expected a {}", i, duet::toString(op(i).kind),
                        duet::toString(want)));
        ok = false;
      }
    }
    if (numOps() == 1 && pb_.numObjects() > 0) ok = false;
    return ok;
  }

  void checkObjects() {
    std::vector<int> moved(static_cast<std::size_t>(pb_.numObjects()), -1);
    for (int i = 0; i < numOps(); ++i) {
      if (op(i).kind != OperationKind::kTransfer) continue;
      int idle = 0;
      for (int arm = 0; arm < kNumArms; ++arm) {
        const int o = op(i).arms[static_cast<std::size_t>(arm)].object;
        if (o == kIdle) {
          ++idle;
          continue;
        }
        int& when = moved[static_cast<std::size_t>(o)];
        if (when >= 0) {
          add("object-once", i, fmt::format("object '{}' is transferred again (first in operation {})", objName(o), when));
        } else {
          when = i;
        }
        if (!pb_.reaches(arm, o)) {
          add("reach", i, fmt::format("arm '{}' transfers object '{}', which it does not reach", armName(arm), objName(o)));
        }
      }
      if (idle == kNumArms) add("space", i, "a transfer with both arms idle");
      if (idle == 1) ++half_idle_;
    }
    for (int o = 0; o < pb_.numObjects(); ++o) {
      if (moved[static_cast<std::size_t>(o)] < 0) add("object-once", -1, fmt::format("object '{}' is never transferred", objName(o)));
    }
    if (sol_.space == core::PlanSpace::kPaired && half_idle_ > pb_.numObjects() % 2) {
      add("space", -1,
          fmt::format("the paired space allows {} transfer(s) with an idle arm for {} objects; the plan has {}",
                      pb_.numObjects() % 2, pb_.numObjects(), half_idle_));
    }
  }

  void checkTiming() {
    for (int i = 0; i < numOps(); ++i) {
      for (int arm = 0; arm < kNumArms; ++arm) {
        const auto& path = op(i).arms[static_cast<std::size_t>(arm)].path;
        if (path.front().t != 0.0) {
          add("timing", i, fmt::format("arm '{}': the first waypoint has t = {:.9g}, not 0", armName(arm), path.front().t));
        }
        for (std::size_t j = 1; j < path.size(); ++j) {
          if (path[j].t < path[j - 1].t) {
            add("timing", i, fmt::format("arm '{}': waypoint {} has t = {:.9g} < {:.9g} of waypoint {}", armName(arm), j,
                                         path[j].t, path[j - 1].t, j - 1));
          } else if (path[j].t == path[j - 1].t && qDistance(path[j].q, path[j - 1].q) > opt_.position_tol) {
            add("timing", i, fmt::format("arm '{}': waypoints {} and {} have the same time {:.9g} but different positions "
                                         "(a jump)", armName(arm), j - 1, j, path[j].t));
          }
        }
      }
    }
  }

  void checkEndpoints() {
    const core::Plan plan = core::planOf(sol_);
    for (int i = 0; i < numOps(); ++i) {
      for (int arm = 0; arm < kNumArms; ++arm) {
        const auto& path = op(i).arms[static_cast<std::size_t>(arm)].path;
        const core::Pose& home = pb_.arms[static_cast<std::size_t>(arm)].home;
        // A lone transit (no objects) must keep the arm at home.
        const core::ArmEndpoints e = plan.transfers.empty() ? core::ArmEndpoints{home, home}
                                                            : core::armEndpoints(pb_, plan, i, arm);
        const bool idle_transfer = op(i).kind == OperationKind::kTransfer && op(i).arms[static_cast<std::size_t>(arm)].object == kIdle;
        if (idle_transfer) {
          for (std::size_t j = 0; j < path.size(); ++j) {
            if ((toVec(path[j].q) - toVec(home)).norm() > opt_.position_tol) {
              add("idle-at-home", i, fmt::format("idle arm '{}' is at {} (waypoint {}), not at its home {}", armName(arm),
                                                 show(toVec(path[j].q)), j, show(toVec(home))));
              break;
            }
          }
          continue;
        }
        const Vec2 from = toVec(e.from), to = toVec(e.to);
        if ((toVec(path.front().q) - from).norm() > opt_.position_tol) {
          add("path-endpoints", i, fmt::format("arm '{}' path starts at {}, the arm is at {}", armName(arm),
                                               show(toVec(path.front().q)), show(from)));
        }
        if ((toVec(path.back().q) - to).norm() > opt_.position_tol) {
          add("path-endpoints", i, fmt::format("arm '{}' path ends at {}, it must end at {}", armName(arm),
                                               show(toVec(path.back().q)), show(to)));
        }
      }
    }
  }

  bool costEqual(double a, double b) const {
    return std::abs(a - b) <= opt_.cost_rel_tol * std::max(std::abs(a), std::abs(b)) + 1e-12;
  }

  void checkCosts() {
    double total = 0.0;
    for (int i = 0; i < numOps(); ++i) {
      double worst = 0.0;
      for (int arm = 0; arm < kNumArms; ++arm) {
        const core::ArmMotion& m = op(i).arms[static_cast<std::size_t>(arm)];
        const int picks = op(i).kind == OperationKind::kTransfer && m.object != kIdle ? 1 : 0;
        worst = std::max(worst, core::armOperationCost(pb_.cost, core::arcLength(m.path), picks));
      }
      total += worst;
      if (!costEqual(op(i).cost, worst)) {
        add("cost", i, fmt::format("recorded cost {:.17g} differs from the recomputed {:.17g}", op(i).cost, worst));
      }
    }
    const double recorded = sol_.cost.value_or(0.0);
    if (!costEqual(recorded, total)) {
      add("cost", -1, fmt::format("recorded total cost {:.17g} differs from the recomputed {:.17g}", recorded, total));
    }
  }

  void checkArmCollisions() {
    const double need = pb_.arms[0].radius + pb_.arms[1].radius - opt_.clearance_tol;
    for (int i = 0; i < numOps(); ++i) {
      const auto& p0 = op(i).arms[0].path;
      const auto& p1 = op(i).arms[1].path;
      std::vector<double> times;
      for (const auto* p : {&p0, &p1}) {
        for (const core::Waypoint& w : *p) times.push_back(w.t);
      }
      std::sort(times.begin(), times.end());
      times.erase(std::unique(times.begin(), times.end()), times.end());
      geometry::TimedApproach worst{std::numeric_limits<double>::infinity(), 0.0};
      if (times.size() == 1) {
        worst = {(toVec(p0.front().q) - toVec(p1.front().q)).norm(), times[0]};
      }
      PathCursor c0{&p0}, c1{&p1};
      for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const geometry::TimedApproach a = geometry::closestApproach(c0.over(times[k], times[k + 1]),
                                                                    c1.over(times[k], times[k + 1]));
        if (a.distance < worst.distance) worst = a;
      }
      if (worst.distance < need) {
        add("arm-collision", i,
            fmt::format("arms '{}' and '{}' come within {:.9g} of each other at t = {:.9g} s (sum of radii {:.9g})",
                        armName(0), armName(1), worst.distance, worst.time, need + opt_.clearance_tol));
      }
    }
  }

  void checkObstacles() {
    const std::vector<geometry::Polygon> polygons = scene::obstaclePolygons(pb_);
    for (int i = 0; i < numOps(); ++i) {
      for (int arm = 0; arm < kNumArms; ++arm) {
        const auto& path = op(i).arms[static_cast<std::size_t>(arm)].path;
        const double r = pb_.arms[static_cast<std::size_t>(arm)].radius;
        for (std::size_t k = 0; k < polygons.size(); ++k) {
          for (std::size_t j = 0; j < path.size(); ++j) {
            const std::size_t j1 = std::min(j + 1, path.size() - 1);
            if (j1 == j && j > 0) break;  // the single point of a one-waypoint path only
            const geometry::SegmentApproach a = geometry::segmentPolygonDistance(toVec(path[j].q), toVec(path[j1].q), polygons[k]);
            if (a.distance < r - opt_.clearance_tol || (r == 0.0 && a.distance == 0.0)) {
              const double t = path[j].t + a.u * (path[j1].t - path[j].t);
              add("obstacle-collision", i,
                  fmt::format("arm '{}' (radius {:.9g}) comes within {:.9g} of obstacle {} at t = {:.9g} s", armName(arm), r,
                              a.distance, k, t));
              break;
            }
          }
        }
      }
    }
  }

  const core::Problem& pb_;
  const core::Solution& sol_;
  const CheckOptions& opt_;
  CheckReport report_;
  int half_idle_ = 0;
};

}  // namespace

CheckReport checkSolution(const core::Problem& problem, const core::Solution& solution, const CheckOptions& options) {
  CheckReport report = Checker(problem, solution, options).run();
  if (!solution.problem_sha256.empty() && solution.problem_sha256 != core::problemDigest(problem)) {
    report.notes.push_back("the solution records problem digest " + solution.problem_sha256.substr(0, 12) +
                           "..., but the problem given has " + core::problemDigest(problem).substr(0, 12) +
                           "...: it was made for another problem (or the problem was edited since)");
  }
  return report;
}

}  // namespace duet::check
