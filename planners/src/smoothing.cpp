// Smoothing of synchronous plans (planners/smoothing.h): the arms' timelines, the
// synchronous schedule, the coordination diagram (stage 1), the final tests, the output
// schedule. The refinement (stage 2) is in smoothing_ipopt.cpp.
#include "duet/planners/smoothing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "duet/core/duration.h"
#include "duet/core/errors.h"
#include "duet/geometry/closest_approach.h"
#include "duet/scene/kuka_scene.h"
#include "segment_distance.h"
#include "smoothing_model.h"

namespace duet::planners {
namespace detail {

std::vector<double> Piece::at(double tau) const {
  if (tau <= t0) return a;
  if (tau >= t1) return b;
  const double u = (tau - t0) / (t1 - t0);
  std::vector<double> q(a.size());
  for (std::size_t d = 0; d < q.size(); ++d) q[d] = a[d] + u * (b[d] - a[d]);
  return q;
}

int ArmTimeline::pieceFor(double lo, double hi) const {
  if (pieces.empty()) return -1;
  // First piece whose end is beyond lo (or reaches hi when lo == hi at the end).
  const auto it =
      std::upper_bound(pieces.begin(), pieces.end(), lo, [](double v, const Piece& p) { return v < p.t1; });
  std::size_t i = it == pieces.end() ? pieces.size() - 1 : static_cast<std::size_t>(it - pieces.begin());
  if (hi > pieces[i].t1 && i + 1 < pieces.size()) ++i;  // only when lo sits on a boundary
  return static_cast<int>(i);
}

std::vector<double> ArmTimeline::at(double tau) const {
  const int p = pieceFor(tau, tau);
  return p < 0 ? start_q : pieces[static_cast<std::size_t>(p)].at(tau);
}

}  // namespace detail

namespace {

using core::kIdle;
using core::kNumArms;
using core::OperationKind;
using detail::ArmTimeline;
using detail::Knot;
using detail::NearPairs;
using detail::Piece;
using detail::SchedulePath;
using detail::Timelines;
using Clock = std::chrono::steady_clock;

using detail::segmentDistance3;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// The object arm k carries in operation op (kIdle in transits and idle transfers).
int carried(const core::Operation& op, int k) {
  return op.kind == OperationKind::kTransfer ? op.arms[static_cast<std::size_t>(k)].object : kIdle;
}

Timelines buildTimelines(const core::Problem& pb, const core::Solution& sol) {
  Timelines tl;
  const double dwell = pb.timing.dwell;
  for (int k = 0; k < kNumArms; ++k) {
    ArmTimeline& a = tl.arm[static_cast<std::size_t>(k)];
    double tau = 0.0;
    a.start_q = sol.operations.front().arms[static_cast<std::size_t>(k)].path.front().q;
    for (int i = 0; i < static_cast<int>(sol.operations.size()); ++i) {
      const core::Operation& op = sol.operations[static_cast<std::size_t>(i)];
      const auto& path = op.arms[static_cast<std::size_t>(k)].path;
      const int held = carried(op, k);
      if (held != kIdle && dwell > 0.0) {
        a.pieces.push_back({tau, tau + dwell, path.front().q, path.front().q, i, held, true});
        tau += dwell;
      }
      a.op_start.push_back(tau);
      for (std::size_t j = 1; j < path.size(); ++j) {
        const double dt = core::armMotionTime(pb, k, path[j - 1].q, path[j].q);
        if (!(dt > 0.0)) continue;  // a recorded wait: no motion
        a.pieces.push_back({tau, tau + dt, path[j - 1].q, path[j].q, i, held, false});
        tau += dt;
      }
      a.op_end.push_back(tau);
      if (held != kIdle && dwell > 0.0) {
        a.pieces.push_back({tau, tau + dwell, path.back().q, path.back().q, i, held, true});
        tau += dwell;
      }
    }
    a.total = tau;
  }
  return tl;
}

// The synchronous plan at full speed (core/duration.h) as a schedule: per operation the
// recorded coordination, each piece between waypoint times lasting the slower arm's
// time; both arms dwell together at every pick and drop.
SchedulePath synchronousPath(const core::Problem& pb, const core::Solution& sol, const Timelines& tl) {
  SchedulePath path{Knot{}};
  std::array<double, kNumArms> tau{0.0, 0.0};
  double t = 0.0;
  auto dwellStep = [&](const core::Operation& op) {
    if (pb.timing.dwell <= 0.0 || op.kind != OperationKind::kTransfer) return;
    for (int k = 0; k < kNumArms; ++k) {
      if (carried(op, k) != kIdle) tau[static_cast<std::size_t>(k)] += pb.timing.dwell;
    }
    t += pb.timing.dwell;
    path.push_back({t, tau});
  };
  for (int i = 0; i < static_cast<int>(sol.operations.size()); ++i) {
    const core::Operation& op = sol.operations[static_cast<std::size_t>(i)];
    dwellStep(op);
    for (int k = 0; k < kNumArms; ++k)
      tau[static_cast<std::size_t>(k)] =
          tl.arm[static_cast<std::size_t>(k)].op_start[static_cast<std::size_t>(i)];
    std::vector<double> times;
    for (const auto& m : op.arms) {
      for (const auto& w : m.path) times.push_back(w.t);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    auto configAt = [](const std::vector<core::Waypoint>& p, double at) {
      if (at <= p.front().t) return p.front().q;
      if (at >= p.back().t) return p.back().q;
      const auto it =
          std::upper_bound(p.begin(), p.end(), at, [](double v, const core::Waypoint& w) { return v < w.t; });
      const auto& b = *it;
      const auto& a = *(it - 1);
      std::vector<double> q(a.q.size());
      const double u = (at - a.t) / (b.t - a.t);
      for (std::size_t d = 0; d < q.size(); ++d) q[d] = a.q[d] + u * (b.q[d] - a.q[d]);
      return q;
    };
    for (std::size_t s = 0; s + 1 < times.size(); ++s) {
      double piece = 0.0;
      std::array<double, kNumArms> step{0.0, 0.0};
      for (int k = 0; k < kNumArms; ++k) {
        const auto& p = op.arms[static_cast<std::size_t>(k)].path;
        step[static_cast<std::size_t>(k)] =
            core::armMotionTime(pb, k, configAt(p, times[s]), configAt(p, times[s + 1]));
        piece = std::max(piece, step[static_cast<std::size_t>(k)]);
      }
      if (!(piece > 0.0)) continue;
      for (int k = 0; k < kNumArms; ++k)
        tau[static_cast<std::size_t>(k)] += step[static_cast<std::size_t>(k)];
      t += piece;
      path.push_back({t, tau});
    }
    // Land exactly on the operation's end (the sums above may differ in the last bits).
    for (int k = 0; k < kNumArms; ++k) {
      tau[static_cast<std::size_t>(k)] =
          tl.arm[static_cast<std::size_t>(k)].op_end[static_cast<std::size_t>(i)];
    }
    path.back().tau = tau;
    dwellStep(op);
  }
  path.back().tau = {tl.arm[0].total, tl.arm[1].total};
  return path;
}

double pathDuration(const SchedulePath& p) { return p.empty() ? 0.0 : p.back().t; }

// ---------------------------------------------------------------------------------------
// Collision tests shared by the stages.

class Collider {
 public:
  Collider(const core::Problem& pb, const Timelines& tl, const SmoothingOptions& opt)
      : pb_(pb), tl_(tl), opt_(opt) {
    picker_ = pb.domain == core::Domain::kPicker;
    if (picker_) {
      radius_sum_ = pb.arms[0].radius + pb.arms[1].radius;
    } else {
      geometry::ArmCollisionWorld::Options f;
      f.clearance = opt.kuka_final_clearance;
      world_.emplace(scene::kukaCollisionWorld(pb, f));
      geometry::ArmCollisionWorld::Options w;
      w.clearance = opt.kuka_grid_clearance;
      grid_world_.emplace(scene::kukaCollisionWorld(pb, w));
      for (int k = 0; k < kNumArms; ++k)
        arms_.push_back(scene::kukaArm(pb.arms[static_cast<std::size_t>(k)]));
    }
  }
  bool picker() const { return picker_; }
  double radiusSum() const { return radius_sum_; }

  // Picker: the discs stay >= r_0 + r_1 apart while arm k moves a_k -> b_k linearly
  // over a common interval (exact).
  bool discMoveFree(const std::vector<double>& a0, const std::vector<double>& b0,
                    const std::vector<double>& a1, const std::vector<double>& b1) const {
    const geometry::LinearMotion m0{geometry::Vec2(a0[0], a0[1]), geometry::Vec2(b0[0], b0[1]), 0.0, 1.0};
    const geometry::LinearMotion m1{geometry::Vec2(a1[0], a1[1]), geometry::Vec2(b1[0], b1[1]), 0.0, 1.0};
    return !(geometry::closestApproach(m0, m1).distance < radius_sum_);
  }

  std::optional<geometry::Box3> heldBox(int held) const {
    if (held == kIdle) return std::nullopt;
    return scene::heldBox(pb_.objects[static_cast<std::size_t>(held)].size);
  }
  // Kuka: the pair test, with the stage-1 clearance (`grid`) or none (the final test).
  // Stage 1 first compares the link capsules directly (the arm model's links are exactly
  // capsules, kuka_arm.h): overlapping links decide a collision; with no held box,
  // separated links decide freedom; a held box is first bounded by its circumscribed
  // sphere. ArmCollisionWorld::pairFree (Bullet) decides what remains, and always in the
  // final test.
  bool kukaPairFree(const std::vector<double>& q0, const std::vector<double>& q1, int held0, int held1,
                    bool grid) const {
    const auto& w = grid ? *grid_world_ : *world_;
    const Eigen::VectorXd v0 = scene::jointVector(q0), v1 = scene::jointVector(q1);
    if (grid) {
      const double clearance = opt_.kuka_grid_clearance;
      const auto f0 = arms_[0].frames(v0), f1 = arms_[1].frames(v1);
      const auto c0 = arms_[0].linkCapsules(f0), c1 = arms_[1].linkCapsules(f1);
      for (const auto& a : c0) {
        for (const auto& b : c1) {
          if (segmentDistance3(a.a, a.b, b.a, b.b) < a.radius + b.radius + clearance) return false;
        }
      }
      std::vector<geometry::Capsule> s0, s1;
      auto sphere = [&](int held, const Eigen::Isometry3d& tool, std::vector<geometry::Capsule>& out) {
        if (held == kIdle) return;
        const geometry::Box3 box = *heldBox(held);
        const Eigen::Vector3d centre = tool * box.pose.translation();
        out.push_back({centre, centre, box.half_extents.norm()});
      };
      sphere(held0, f0[8], s0);
      sphere(held1, f1[8], s1);
      if (s0.empty() && s1.empty()) return true;
      bool separated = true;
      auto test = [&](const std::vector<geometry::Capsule>& xs, const std::vector<geometry::Capsule>& ys) {
        for (const auto& a : xs) {
          for (const auto& b : ys) {
            if (segmentDistance3(a.a, a.b, b.a, b.b) < a.radius + b.radius + clearance) separated = false;
          }
        }
      };
      test(s0, c1);
      test(c0, s1);
      test(s0, s1);
      if (separated) return true;
    }
    return w.pairFree(v0, v1, heldBox(held0), heldBox(held1));
  }
  // Kuka: an axis-aligned box holding arm k (links, held box) at q, grown by `grow`.
  std::array<double, 6> kukaBounds(int k, const std::vector<double>& q, int held, double grow) const {
    const auto& arm = arms_[static_cast<std::size_t>(k)];
    const Eigen::VectorXd v = scene::jointVector(q);
    std::array<double, 6> b{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    auto add = [&](const Eigen::Vector3d& p, double r) {
      for (int d = 0; d < 3; ++d) {
        b[static_cast<std::size_t>(d)] = std::min(b[static_cast<std::size_t>(d)], p[d] - r - grow);
        b[static_cast<std::size_t>(d + 3)] = std::max(b[static_cast<std::size_t>(d + 3)], p[d] + r + grow);
      }
    };
    const auto frames = arm.frames(v);
    for (const auto& c : arm.linkCapsules(frames)) {
      add(c.a, c.radius);
      add(c.b, c.radius);
    }
    if (held != kIdle) {
      const auto& s = pb_.objects[static_cast<std::size_t>(held)].size;
      add(frames[8].translation(), 0.5 * s[2] + 0.5 * std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]));
    }
    return b;
  }

  // Kuka, stage 1's standard: arm k moves a_k -> b_k linearly over a common interval;
  // samples every kuka_tick_joint radians, pairFree with the stage-1 clearance where the
  // bounding boxes meet.
  bool kukaMoveFree(const std::vector<double>& a0, const std::vector<double>& b0, int held0,
                    const std::vector<double>& a1, const std::vector<double>& b1, int held1) const {
    double widest = 0.0;
    for (std::size_t d = 0; d < a0.size(); ++d)
      widest = std::max({widest, std::abs(b0[d] - a0[d]), std::abs(b1[d] - a1[d])});
    const int steps = std::max(1, static_cast<int>(std::ceil(widest / opt_.kuka_tick_joint)));
    std::vector<double> q0(a0.size()), q1(a1.size());
    for (int s = 0; s <= steps; ++s) {
      const double u = static_cast<double>(s) / steps;
      for (std::size_t d = 0; d < q0.size(); ++d)
        q0[d] = a0[d] + u * (b0[d] - a0[d]), q1[d] = a1[d] + u * (b1[d] - a1[d]);
      const auto x = kukaBounds(0, q0, held0, opt_.kuka_grid_clearance);
      const auto y = kukaBounds(1, q1, held1, opt_.kuka_grid_clearance);
      bool overlap = true;
      for (int d = 0; d < 3; ++d) {
        if (x[static_cast<std::size_t>(d + 3)] < y[static_cast<std::size_t>(d)] ||
            y[static_cast<std::size_t>(d + 3)] < x[static_cast<std::size_t>(d)])
          overlap = false;
      }
      if (overlap && !kukaPairFree(q0, q1, held0, held1, true)) return false;
    }
    return true;
  }

  // Whether interval [A, B] of a schedule (inside one piece per arm) is free: exact for
  // discs, kukaMoveFree for the Kuka arms.
  bool intervalFree(const Knot& A, const Knot& B) const {
    std::array<std::vector<double>, kNumArms> a, b;
    std::array<int, kNumArms> held{kIdle, kIdle};
    for (int k = 0; k < kNumArms; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const ArmTimeline& t = tl_.arm[ku];
      const int p = t.pieceFor(A.tau[ku], B.tau[ku]);
      if (p < 0) {
        a[ku] = b[ku] = t.start_q;
        continue;
      }
      const Piece& pc = t.pieces[static_cast<std::size_t>(p)];
      a[ku] = pc.at(A.tau[ku]);
      b[ku] = pc.at(B.tau[ku]);
      held[ku] = holding(t, p, A.tau[ku], B.tau[ku]);
    }
    return picker_ ? discMoveFree(a[0], b[0], a[1], b[1])
                   : kukaMoveFree(a[0], b[0], held[0], a[1], b[1], held[1]);
  }

  // Tests a schedule like the checker does: exact for discs, pairFree every joint_step
  // for the Kuka arms. Returns the index of the first failing interval, or -1.
  int firstCollision(const SchedulePath& path, const duet::Termination& term) const {
    for (std::size_t n = 0; n + 1 < path.size(); ++n) {
      if (n % 64 == 0 && term.stop()) return -2;
      std::array<std::vector<double>, kNumArms> a, b;
      std::array<int, kNumArms> held{kIdle, kIdle};
      for (int k = 0; k < kNumArms; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        const ArmTimeline& t = tl_.arm[ku];
        const double lo = path[n].tau[ku], hi = path[n + 1].tau[ku];
        const int p = t.pieceFor(lo, hi);
        if (p < 0) {
          a[ku] = b[ku] = t.start_q;
          continue;
        }
        const Piece& pc = t.pieces[static_cast<std::size_t>(p)];
        a[ku] = pc.at(lo);
        b[ku] = pc.at(hi);
        held[ku] = holding(t, p, lo, hi);
      }
      if (picker_) {
        if (!discMoveFree(a[0], b[0], a[1], b[1])) return static_cast<int>(n);
        continue;
      }
      double widest = 0.0;
      for (int k = 0; k < kNumArms; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        for (std::size_t d = 0; d < a[ku].size(); ++d)
          widest = std::max(widest, std::abs(b[ku][d] - a[ku][d]));
      }
      const int steps = std::max(1, static_cast<int>(std::ceil(widest / opt_.joint_step)));
      for (int s = 0; s <= steps; ++s) {
        const double u = static_cast<double>(s) / steps;
        std::array<std::vector<double>, kNumArms> q;
        for (int k = 0; k < kNumArms; ++k) {
          const auto ku = static_cast<std::size_t>(k);
          q[ku].resize(a[ku].size());
          for (std::size_t d = 0; d < q[ku].size(); ++d) q[ku][d] = a[ku][d] + u * (b[ku][d] - a[ku][d]);
        }
        if (!kukaPairFree(q[0], q[1], held[0], held[1], false)) return static_cast<int>(n);
      }
    }
    return -1;
  }

  // The object arm k holds over [lo, hi] of piece p; an arm resting on a boundary holds
  // the object of either neighbouring piece (the checker's conservative rule).
  static int holding(const ArmTimeline& t, int p, double lo, double hi) {
    const Piece& pc = t.pieces[static_cast<std::size_t>(p)];
    if (lo != hi || pc.held != kIdle) return pc.held;
    if (lo == pc.t0 && p > 0) return t.pieces[static_cast<std::size_t>(p - 1)].held;
    if (lo == pc.t1 && p + 1 < static_cast<int>(t.pieces.size()))
      return t.pieces[static_cast<std::size_t>(p + 1)].held;
    return kIdle;
  }

 private:
  const core::Problem& pb_;
  const Timelines& tl_;
  const SmoothingOptions& opt_;
  bool picker_ = true;
  double radius_sum_ = 0.0;
  std::optional<geometry::ArmCollisionWorld> world_, grid_world_;
  std::vector<geometry::KukaArm> arms_;
};

// ---------------------------------------------------------------------------------------
// Stage 1: the coordination diagram.

struct Axis {
  std::vector<double> tick;            // tau values, increasing, from 0 to T
  std::vector<int> piece;              // piece of [tick[i], tick[i+1]] (size ticks - 1)
  std::vector<char> boundary;          // tick i is a piece boundary
  std::vector<std::vector<double>> q;  // configuration at each tick
  std::vector<int> held;               // object held at the tick (either neighbouring piece)
};

Axis makeAxis(const ArmTimeline& t, double h, double joint_tick) {
  Axis ax;
  ax.tick.push_back(0.0);
  ax.boundary.push_back(1);
  for (int p = 0; p < static_cast<int>(t.pieces.size()); ++p) {
    const Piece& pc = t.pieces[static_cast<std::size_t>(p)];
    int steps = std::max(1, static_cast<int>(std::ceil((pc.t1 - pc.t0) / h)));
    if (joint_tick > 0.0) {
      double widest = 0.0;
      for (std::size_t d = 0; d < pc.a.size(); ++d) widest = std::max(widest, std::abs(pc.b[d] - pc.a[d]));
      steps = std::max(steps, static_cast<int>(std::ceil(widest / joint_tick)));
    }
    for (int s = 1; s <= steps; ++s) {
      ax.tick.push_back(s == steps ? pc.t1 : pc.t0 + (pc.t1 - pc.t0) * s / steps);
      ax.piece.push_back(p);
      ax.boundary.push_back(s == steps ? 1 : 0);
    }
  }
  for (std::size_t i = 0; i < ax.tick.size(); ++i) {
    const int p = i < ax.piece.size() ? ax.piece[i] : (ax.piece.empty() ? -1 : ax.piece.back());
    ax.q.push_back(p < 0 ? t.start_q : t.pieces[static_cast<std::size_t>(p)].at(ax.tick[i]));
    int held = p < 0 ? kIdle : t.pieces[static_cast<std::size_t>(p)].held;
    if (held == kIdle && i > 0 && i - 1 < ax.piece.size())
      held = t.pieces[static_cast<std::size_t>(ax.piece[i - 1])].held;
    ax.held.push_back(held);
  }
  return ax;
}

// The piece a tick lies on (for a resting arm): the piece after it, or before it at the end.
int tickPiece(const Axis& ax, std::size_t i) {
  if (ax.piece.empty()) return -1;
  return i < ax.piece.size() ? ax.piece[i] : ax.piece.back();
}

NearPairs nearPairs(const Timelines& tl, const Collider& col, double extra,
                    const std::vector<std::array<double, 6>>* bounds0 = nullptr,
                    const std::vector<std::array<double, 6>>* bounds1 = nullptr) {
  NearPairs np;
  const auto& P0 = tl.arm[0].pieces;
  const auto& P1 = tl.arm[1].pieces;
  np.p1 = static_cast<int>(P1.size());
  np.near.assign(P0.size() * P1.size(), 0);
  for (std::size_t a = 0; a < P0.size(); ++a) {
    for (std::size_t b = 0; b < P1.size(); ++b) {
      bool near = false;
      if (col.picker()) {
        const auto d = geometry::segmentDistance(
            geometry::Vec2(P0[a].a[0], P0[a].a[1]), geometry::Vec2(P0[a].b[0], P0[a].b[1]),
            geometry::Vec2(P1[b].a[0], P1[b].a[1]), geometry::Vec2(P1[b].b[0], P1[b].b[1]));
        near = d.distance < col.radiusSum() + extra;
      } else {
        const auto& x = (*bounds0)[a];
        const auto& y = (*bounds1)[b];
        near = true;
        for (int d = 0; d < 3; ++d) {
          if (x[static_cast<std::size_t>(d + 3)] < y[static_cast<std::size_t>(d)] ||
              y[static_cast<std::size_t>(d + 3)] < x[static_cast<std::size_t>(d)]) {
            near = false;
          }
        }
      }
      np.near[a * P1.size() + b] = near ? 1 : 0;
    }
  }
  return np;
}

bool boxesOverlap(const std::array<double, 6>& x, const std::array<double, 6>& y) {
  for (int d = 0; d < 3; ++d) {
    if (x[static_cast<std::size_t>(d + 3)] < y[static_cast<std::size_t>(d)] ||
        y[static_cast<std::size_t>(d + 3)] < x[static_cast<std::size_t>(d)]) {
      return false;
    }
  }
  return true;
}

class Diagram {
 public:
  Diagram(const core::Problem& pb, const Timelines& tl, const Collider& col, const SmoothingOptions& opt)
      : pb_(pb), tl_(tl), col_(col), opt_(opt) {
    const double longest = std::max(tl.arm[0].total, tl.arm[1].total);
    const int ticks = col.picker() ? opt.max_ticks : opt.kuka_max_ticks;
    double h = opt.grid_step > 0.0 ? opt.grid_step : longest / std::max(1, ticks);
    if (!(h > 0.0)) h = 1.0;
    const double joint_tick = col.picker() ? 0.0 : opt.kuka_tick_joint;
    for (int k = 0; k < kNumArms; ++k)
      ax_[static_cast<std::size_t>(k)] = makeAxis(tl.arm[static_cast<std::size_t>(k)], h, joint_tick);
    n0_ = ax_[0].tick.size();
    n1_ = ax_[1].tick.size();
    if (!col.picker()) {
      for (int k = 0; k < kNumArms; ++k) {
        const Axis& ax = ax_[static_cast<std::size_t>(k)];
        auto& bounds = tick_bounds_[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < ax.tick.size(); ++i)
          bounds.push_back(col.kukaBounds(k, ax.q[i], ax.held[i], opt.kuka_grid_clearance));
        auto& pb_bounds = piece_bounds_[static_cast<std::size_t>(k)];
        pb_bounds.assign(tl.arm[static_cast<std::size_t>(k)].pieces.size(),
                         std::array<double, 6>{1e300, 1e300, 1e300, -1e300, -1e300, -1e300});
        for (std::size_t i = 0; i + 1 < ax.tick.size(); ++i) {
          auto& b = pb_bounds[static_cast<std::size_t>(ax.piece[i])];
          for (const auto* t : {&bounds[i], &bounds[i + 1]}) {
            for (int d = 0; d < 3; ++d) {
              b[static_cast<std::size_t>(d)] =
                  std::min(b[static_cast<std::size_t>(d)], (*t)[static_cast<std::size_t>(d)]);
              b[static_cast<std::size_t>(d + 3)] =
                  std::max(b[static_cast<std::size_t>(d + 3)], (*t)[static_cast<std::size_t>(d + 3)]);
            }
          }
        }
      }
      near_ = nearPairs(tl, col, 0.0, &piece_bounds_[0], &piece_bounds_[1]);
    } else {
      near_ = nearPairs(tl, col, 0.0);
    }
  }

  const NearPairs& near() const { return near_; }
  std::size_t nodes() const { return n0_ * n1_; }
  std::int64_t collisionTests() const { return tests_; }
  int rounds() const { return rounds_; }

  // The shortest schedule, or nullopt (no monotone free path, or stopped).
  std::optional<SchedulePath> solve(const duet::Termination& term) {
    if (n0_ * n1_ > 60'000'000) return std::nullopt;  // beyond memory; keep the synchronous schedule
    if (col_.picker()) {
      markPickerMoves(term);
      if (term.stop()) return std::nullopt;
      return dynamicProgram(term);
    }
    state_.assign(n0_ * n1_, 0);
    for (int round = 0; round < 200; ++round) {
      rounds_ = round + 1;
      auto path = dynamicProgram(term);
      if (!path || term.stop()) return std::nullopt;
      // Test the candidate's unknown nodes; flood the blocked regions found.
      bool blocked_any = false;
      for (const auto& [i, j] : last_nodes_) {
        if (state_[id(i, j)] == 0 && !testNode(i, j)) {
          flood(i, j, term);
          blocked_any = true;
        }
        if (term.stop()) return std::nullopt;
      }
      if (blocked_any) continue;
      const int bad = col_.firstCollision(*path, term);
      if (bad == -2) return std::nullopt;
      if (bad < 0) return path;
      // The final test failed between two nodes: block the nodes around it and retry.
      blockAround((*path)[static_cast<std::size_t>(bad)], (*path)[static_cast<std::size_t>(bad) + 1]);
    }
    return std::nullopt;
  }

 private:
  std::size_t id(std::size_t i, std::size_t j) const { return i * n1_ + j; }

  // Picker: for every node inside a near piece pair, which incoming moves are free
  // (bit 1: from (i-1, j), bit 2: from (i, j-1), bit 4: from (i-1, j-1)); elsewhere all.
  void markPickerMoves(const duet::Termination& term) {
    moves_.assign(n0_ * n1_, 7);
    const Axis& A = ax_[0];
    const Axis& B = ax_[1];
    TerminationPoll poll(term, 4096);
    for (std::size_t i = 0; i < n0_; ++i) {
      for (std::size_t j = 0; j < n1_; ++j) {
        if (poll.stop()) return;
        unsigned char bits = 0;
        if (i > 0) {
          const int pa = A.piece[i - 1];
          if (!near_.at(pa, tickPiece(B, j)) && !(j > 0 && near_.at(pa, B.piece[j - 1]))) {
            bits |= 1;
          } else if (test(A.q[i - 1], A.q[i], B.q[j], B.q[j])) {
            bits |= 1;
          }
        }
        if (j > 0) {
          const int pb = B.piece[j - 1];
          if (!near_.at(tickPiece(A, i), pb) && !(i > 0 && near_.at(A.piece[i - 1], pb))) {
            bits |= 2;
          } else if (test(A.q[i], A.q[i], B.q[j - 1], B.q[j])) {
            bits |= 2;
          }
        }
        if (i > 0 && j > 0) {
          if (!near_.at(A.piece[i - 1], B.piece[j - 1]) || test(A.q[i - 1], A.q[i], B.q[j - 1], B.q[j]))
            bits |= 4;
        }
        moves_[id(i, j)] = bits;
      }
    }
  }
  bool test(const std::vector<double>& a0, const std::vector<double>& b0, const std::vector<double>& a1,
            const std::vector<double>& b1) {
    ++tests_;
    return col_.discMoveFree(a0, b0, a1, b1);
  }

  // Kuka node test (0 unknown, 1 free, 2 blocked).
  bool testNode(std::size_t i, std::size_t j) {
    unsigned char& s = state_[id(i, j)];
    if (s != 0) return s == 1;
    const Axis& A = ax_[0];
    const Axis& B = ax_[1];
    bool free = true;
    if (boxesOverlap(tick_bounds_[0][i], tick_bounds_[1][j])) {
      ++tests_;
      free = col_.kukaPairFree(A.q[i], B.q[j], A.held[i], B.held[j], true);
    }
    s = free ? 1 : 2;
    return free;
  }
  void flood(std::size_t i0, std::size_t j0, const duet::Termination& term) {
    std::deque<std::pair<std::size_t, std::size_t>> queue{{i0, j0}};
    TerminationPoll poll(term, 256);
    while (!queue.empty() && !poll.stop()) {
      const auto [i, j] = queue.front();
      queue.pop_front();
      for (int di = -1; di <= 1; ++di) {
        for (int dj = -1; dj <= 1; ++dj) {
          const auto ii = static_cast<std::ptrdiff_t>(i) + di, jj = static_cast<std::ptrdiff_t>(j) + dj;
          if (ii < 0 || jj < 0 || ii >= static_cast<std::ptrdiff_t>(n0_) ||
              jj >= static_cast<std::ptrdiff_t>(n1_))
            continue;
          const auto iu = static_cast<std::size_t>(ii), ju = static_cast<std::size_t>(jj);
          if (state_[id(iu, ju)] != 0) continue;
          if (!testNode(iu, ju)) queue.emplace_back(iu, ju);
        }
      }
    }
  }
  void blockAround(const Knot& a, const Knot& b) {
    auto index = [](const Axis& ax, double tau) {
      return static_cast<std::size_t>(std::lower_bound(ax.tick.begin(), ax.tick.end(), tau) -
                                      ax.tick.begin());
    };
    const std::size_t i0 = index(ax_[0], a.tau[0]), i1 = index(ax_[0], b.tau[0]);
    const std::size_t j0 = index(ax_[1], a.tau[1]), j1 = index(ax_[1], b.tau[1]);
    for (std::size_t i = i0 > 0 ? i0 - 1 : 0; i <= std::min(i1 + 1, n0_ - 1); ++i) {
      for (std::size_t j = j0 > 0 ? j0 - 1 : 0; j <= std::min(j1 + 1, n1_ - 1); ++j) {
        if ((i == 0 && j == 0) || (i == n0_ - 1 && j == n1_ - 1)) continue;
        state_[id(i, j)] = 2;
      }
    }
  }

  bool moveAllowed(std::size_t i, std::size_t j, unsigned char bit) const {
    if (col_.picker()) return (moves_[id(i, j)] & bit) != 0;
    const std::size_t pi = bit == 2 ? i : i - 1, pj = bit == 1 ? j : j - 1;
    return state_[id(i, j)] != 2 && state_[id(pi, pj)] != 2;
  }

  std::optional<SchedulePath> dynamicProgram(const duet::Termination& term) {
    const Axis& A = ax_[0];
    const Axis& B = ax_[1];
    constexpr double kInf = std::numeric_limits<double>::infinity();
    cost_.assign(n0_ * n1_, kInf);
    pred_.assign(n0_ * n1_, 0);
    cost_[0] = 0.0;
    TerminationPoll poll(term, 8192);
    for (std::size_t i = 0; i < n0_; ++i) {
      for (std::size_t j = 0; j < n1_; ++j) {
        if (poll.stop()) return std::nullopt;
        if (i == 0 && j == 0) continue;
        double best = kInf;
        unsigned char from = 0;
        // Diagonal first: ties go to moving both arms.
        if (i > 0 && j > 0 && moveAllowed(i, j, 4)) {
          const double c =
              cost_[id(i - 1, j - 1)] + std::max(A.tick[i] - A.tick[i - 1], B.tick[j] - B.tick[j - 1]);
          if (c < best) best = c, from = 4;
        }
        if (i > 0 && moveAllowed(i, j, 1)) {
          const double c = cost_[id(i - 1, j)] + (A.tick[i] - A.tick[i - 1]);
          if (c < best - 1e-12) best = c, from = 1;
        }
        if (j > 0 && moveAllowed(i, j, 2)) {
          const double c = cost_[id(i, j - 1)] + (B.tick[j] - B.tick[j - 1]);
          if (c < best - 1e-12) best = c, from = 2;
        }
        cost_[id(i, j)] = best;
        pred_[id(i, j)] = from;
      }
    }
    if (!std::isfinite(cost_[id(n0_ - 1, n1_ - 1)])) return std::nullopt;
    // Back-track; knots where the direction changes or an arm crosses a piece boundary.
    last_nodes_.clear();
    std::size_t i = n0_ - 1, j = n1_ - 1;
    std::vector<unsigned char> dirs;
    last_nodes_.emplace_back(i, j);
    while (i > 0 || j > 0) {
      const unsigned char d = pred_[id(i, j)];
      dirs.push_back(d);
      if (d == 4) {
        --i, --j;
      } else if (d == 1) {
        --i;
      } else {
        --j;
      }
      last_nodes_.emplace_back(i, j);
    }
    std::reverse(last_nodes_.begin(), last_nodes_.end());
    std::reverse(dirs.begin(), dirs.end());
    SchedulePath path{Knot{}};
    double t = 0.0;
    for (std::size_t s = 1; s < last_nodes_.size(); ++s) {
      const auto [pi, pj] = last_nodes_[s - 1];
      const auto [ci, cj] = last_nodes_[s];
      t += std::max(A.tick[ci] - A.tick[pi], B.tick[cj] - B.tick[pj]);
      const bool last = s + 1 == last_nodes_.size();
      const bool keep = last || dirs[s] != dirs[s - 1] || A.boundary[ci] || B.boundary[cj];
      if (keep) path.push_back({t, {A.tick[ci], B.tick[cj]}});
    }
    return path;
  }

  const core::Problem& pb_;
  const Timelines& tl_;
  const Collider& col_;
  const SmoothingOptions& opt_;
  std::array<Axis, kNumArms> ax_;
  std::size_t n0_ = 0, n1_ = 0;
  NearPairs near_;
  std::array<std::vector<std::array<double, 6>>, kNumArms> tick_bounds_, piece_bounds_;
  std::vector<unsigned char> moves_, state_, pred_;
  std::vector<double> cost_;
  std::vector<std::pair<std::size_t, std::size_t>> last_nodes_;
  std::int64_t tests_ = 0;
  int rounds_ = 1;
};

// The straight segment A -> B in the diagram as knots (after A, up to B): a knot wherever
// either arm crosses a piece boundary, times at the L-infinity length.
SchedulePath straightKnots(const Timelines& tl, const Knot& A, const Knot& B) {
  std::vector<double> cuts;
  for (int k = 0; k < kNumArms; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const double lo = A.tau[ku], hi = B.tau[ku];
    if (!(hi > lo)) continue;
    for (const Piece& pc : tl.arm[ku].pieces) {
      if (pc.t1 > lo && pc.t1 < hi) cuts.push_back((pc.t1 - lo) / (hi - lo));
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.push_back(1.0);
  SchedulePath out;
  const double span = std::max(B.tau[0] - A.tau[0], B.tau[1] - A.tau[1]);
  for (double u : cuts) {
    if (!out.empty() && u <= 0.0) continue;
    Knot k;
    for (int a = 0; a < kNumArms; ++a) {
      const auto au = static_cast<std::size_t>(a);
      k.tau[au] = u >= 1.0 ? B.tau[au] : A.tau[au] + u * (B.tau[au] - A.tau[au]);
    }
    // Exactly on the boundary that was crossed (the sum above may miss it in the last bit).
    for (int a = 0; a < kNumArms; ++a) {
      const auto au = static_cast<std::size_t>(a);
      for (const Piece& pc : tl.arm[au].pieces) {
        if (std::abs(pc.t1 - k.tau[au]) <= 1e-12 * std::max(1.0, pc.t1) && pc.t1 > A.tau[au] &&
            pc.t1 <= B.tau[au])
          k.tau[au] = pc.t1;
      }
    }
    k.t = A.t + u * span;
    out.push_back(k);
  }
  return out;
}

// Greedy shortcuts: from each knot, the farthest later knot reachable by a straight free
// segment (exponential, then binary search). A straight monotone segment is never longer
// in the L-infinity norm than any monotone path between its ends, so this never
// lengthens the schedule.
// Full speed or at rest: each interval A -> B in which one arm advances less than the
// other (so moves slower than full speed) becomes A -> C -> B with both arms at full speed
// to C = A + (m, m), m the smaller advance, and the other arm alone after it (that arm
// waits at B for the other to pass); or, when that collides, the wait first and both at
// full speed after. The interval's duration is unchanged; each variant is kept only when
// its moves are free (Collider::intervalFree); otherwise the interval stays as it is.
SchedulePath fullSpeedOrRest(const Collider& col, const SchedulePath& path, const duet::Termination& term) {
  SchedulePath out{path.front()};
  for (std::size_t n = 1; n < path.size(); ++n) {
    const Knot& A = path[n - 1];
    const Knot& B = path[n];
    const double d0 = B.tau[0] - A.tau[0], d1 = B.tau[1] - A.tau[1], m = std::min(d0, d1);
    if (!(m > 0.0) || d0 == d1 || term.stop()) {
      out.push_back(B);
      continue;
    }
    const double span = std::max(d0, d1);
    Knot first{A.t + m, {A.tau[0] + m, A.tau[1] + m}};           // both run, then one alone
    Knot later{A.t + (span - m), {B.tau[0] - m, B.tau[1] - m}};  // one alone, then both
    Knot end = B;
    end.t = A.t + span;
    if (col.intervalFree(A, first) && col.intervalFree(first, end)) {
      out.push_back(first);
    } else if (col.intervalFree(A, later) && col.intervalFree(later, end)) {
      out.push_back(later);
    }
    out.push_back(end);
  }
  return out;
}

SchedulePath shortcut(const Timelines& tl, const Collider& col, const SchedulePath& path,
                      const duet::Termination& term) {
  auto free = [&](std::size_t a, std::size_t b) {
    const SchedulePath seg = straightKnots(tl, path[a], path[b]);
    const Knot* prev = &path[a];
    for (const Knot& k : seg) {
      if (!col.intervalFree(*prev, k)) return false;
      prev = &k;
    }
    return true;
  };
  SchedulePath out{path.front()};
  const std::size_t last = path.size() - 1;
  std::size_t a = 0;
  while (a < last) {
    if (term.stop()) return path;
    std::size_t good = a + 1, bad = last + 1;
    for (std::size_t step = 2; a + step <= last; step *= 2) {
      if (free(a, a + step)) {
        good = a + step;
      } else {
        bad = a + step;
        break;
      }
    }
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      if (mid <= last && free(a, mid)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    Knot from = out.back();
    Knot to = path[good];
    to.t = from.t + std::max(to.tau[0] - from.tau[0], to.tau[1] - from.tau[1]);
    for (const Knot& k : straightKnots(tl, from, to)) out.push_back(k);
    a = good;
  }
  return out;
}

// Velocity limits and monotonicity of a schedule (tau rates within [0, 1]), exact but
// for a relative 1e-12.
bool wellTimed(const SchedulePath& p, const Timelines& tl) {
  if (p.empty() || p.front().t != 0.0 || p.front().tau[0] != 0.0 || p.front().tau[1] != 0.0) return false;
  for (int k = 0; k < kNumArms; ++k) {
    if (p.back().tau[static_cast<std::size_t>(k)] != tl.arm[static_cast<std::size_t>(k)].total) return false;
  }
  for (std::size_t n = 1; n < p.size(); ++n) {
    const double dt = p[n].t - p[n - 1].t;
    if (dt < 0.0) return false;
    for (int k = 0; k < kNumArms; ++k) {
      const double d = p[n].tau[static_cast<std::size_t>(k)] - p[n - 1].tau[static_cast<std::size_t>(k)];
      if (d < 0.0 || d > dt * (1.0 + 1e-12) + 1e-15) return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Output: per arm, per operation, the re-timed path (core::Schedule).

core::Schedule toSchedule(const core::Solution& sol, const Timelines& tl, const SchedulePath& path) {
  core::Schedule out;
  const std::size_t ops = sol.operations.size();
  for (int k = 0; k < kNumArms; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const ArmTimeline& t = tl.arm[ku];
    auto arrive = [&](double x) {
      for (std::size_t n = 0; n < path.size(); ++n) {
        if (path[n].tau[ku] >= x) return n;
      }
      return path.size() - 1;
    };
    auto leave = [&](double x) {
      for (std::size_t n = path.size(); n-- > 0;) {
        if (path[n].tau[ku] <= x) return n;
      }
      return std::size_t{0};
    };
    // Strictly inside one piece (not on a boundary), and the piece.
    auto interior = [&](double tau) {
      const int p = t.pieceFor(tau, tau);
      if (p < 0) return -1;
      const Piece& pc = t.pieces[static_cast<std::size_t>(p)];
      return pc.t0 < tau && tau < pc.t1 ? p : -1;
    };
    for (std::size_t i = 0; i < ops; ++i) {
      const auto& orig = sol.operations[i].arms[ku].path;
      const double s = t.op_start[i], e = t.op_end[i];
      std::vector<core::Waypoint> w;
      std::vector<double> taus;
      if (!(s < e)) {
        w.push_back({path[arrive(s)].t, orig.front().q});
      } else {
        const std::size_t n0 = leave(s), n1 = arrive(e);
        for (std::size_t n = n0; n <= n1; ++n) {
          const double tau = std::clamp(path[n].tau[ku], s, e);
          std::vector<double> q = n == n0 ? orig.front().q : n == n1 ? orig.back().q : t.at(tau);
          // Drop the previous waypoint when the arm moves through it at one rate inside one piece.
          if (w.size() >= 2) {
            const double ta = w[w.size() - 2].t, tb = w.back().t, tc = path[n].t;
            const double ua = taus[taus.size() - 2], ub = taus.back();
            const int p = interior(ub);
            if (p >= 0 && tb > ta && tc > tb) {
              const Piece& pc = t.pieces[static_cast<std::size_t>(p)];
              const double r1 = (ub - ua) / (tb - ta), r2 = (tau - ub) / (tc - tb);
              if (ua >= pc.t0 && tau <= pc.t1 && std::abs(r1 - r2) <= 1e-12) {
                w.pop_back();
                taus.pop_back();
              }
            }
          }
          w.push_back({path[n].t, std::move(q)});
          taus.push_back(tau);
        }
      }
      out.arms[ku].push_back(std::move(w));
    }
  }
  return out;
}

}  // namespace

const char* smoothingStatusName(SmoothingStatus status) {
  switch (status) {
    case SmoothingStatus::kSmoothed:
      return "smoothed";
    case SmoothingStatus::kUnchanged:
      return "unchanged";
    case SmoothingStatus::kTimeLimit:
      return "time_limit";
    case SmoothingStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

SmoothingResult smoothSolution(const core::Problem& problem, const core::Solution& solution,
                               const SmoothingOptions& options, const duet::Termination& term) {
  if (solution.operations.empty())
    throw core::InputError("<solution>", "/operations", "smoothing needs a plan (no operations)");
  const std::size_t dim =
      problem.domain == core::Domain::kKuka ? static_cast<std::size_t>(core::kKukaJoints) : 2;
  for (int k = 0; k < kNumArms; ++k) {
    if (problem.arms[static_cast<std::size_t>(k)].max_accel && problem.domain == core::Domain::kPicker) {
      throw core::InputError(
          "<problem>", "/arms/" + std::to_string(k) + "/max_accel",
          "smoothing handles velocity limits only (acceleration limits are not supported yet)");
    }
  }
  for (const auto& op : solution.operations) {
    for (const auto& m : op.arms) {
      if (m.path.empty()) throw core::InputError("<solution>", "/operations", "an empty path");
      for (const auto& w : m.path) {
        if (w.q.size() != dim)
          throw core::InputError("<solution>", "/operations", "a waypoint of the wrong dimension");
      }
    }
  }
  const auto t0 = Clock::now();
  SmoothingResult r;
  r.solution = solution;
  r.solution.schedule.reset();
  const Timelines tl = buildTimelines(problem, solution);
  const SchedulePath sync = synchronousPath(problem, solution, tl);
  r.synchronous_duration = core::synchronousDuration(problem, solution);
  r.lower_bound = std::max(tl.arm[0].total, tl.arm[1].total);
  SchedulePath best = sync;

  const auto t1 = Clock::now();
  const Collider col(problem, tl, options);
  Diagram diagram(problem, tl, col, options);
  std::optional<SchedulePath> found = diagram.solve(term);
  if (found && !term.stop()) {
    SchedulePath cut = shortcut(tl, col, *found, term);
    if (wellTimed(cut, tl) && pathDuration(cut) <= pathDuration(*found) &&
        col.firstCollision(cut, term) == -1)
      found = cut;
  }
  if (!found) {
    r.diagram_status = term.stop() ? "stopped" : "no schedule";
  } else if (!wellTimed(*found, tl) || (col.picker() && col.firstCollision(*found, term) != -1)) {
    r.diagram_status = "rejected by the final test";
  } else if (!(pathDuration(*found) < pathDuration(best))) {
    r.diagram_status = "not shorter";
  } else {
    r.diagram_status = "shorter";
    best = *found;
  }
  r.diagram_nodes = diagram.nodes();
  r.collision_tests = diagram.collisionTests();
  r.diagram_rounds = diagram.rounds();
  r.diagram_duration = pathDuration(best);
  r.diagram_time_s = seconds(t1);

  r.refined_duration = r.diagram_duration;
  r.refine_status = "not run";
  // A schedule at the lower bound max_k T_k cannot be shortened: no refinement then.
  const bool at_bound = pathDuration(best) <= r.lower_bound * (1.0 + 1e-12);
  if (options.refine && at_bound) r.refine_status = "not needed (at the lower bound)";
  if (options.refine && !at_bound && !term.stop() && best.size() > 1) {
    const auto t2 = Clock::now();
    const detail::RefineSettings settings{.picker = col.picker(),
                                          .separation = col.radiusSum() + options.margin,
                                          .max_iterations = options.refine_max_iterations};
    const NearPairs near = col.picker() ? nearPairs(tl, col, options.margin + 1e-9) : diagram.near();
    const detail::RefineOutcome out = detail::refineSchedule(tl, near, best, settings, term);
    r.refine_status = out.status;
    if (out.solved) {
      const double d = pathDuration(out.path);
      if (!wellTimed(out.path, tl)) {
        r.refine_status += "; rejected: limits";
      } else if (!(d < pathDuration(best) - 1e-9)) {
        r.refine_status += "; not shorter";
      } else if (col.firstCollision(out.path, term) != -1) {
        r.refine_status += "; rejected: collision test";
      } else {
        best = out.path;
        r.refined_accepted = true;
        r.refined_duration = d;
      }
    }
    r.refine_time_s = seconds(t2);
  }

  if (!term.stop()) {
    SchedulePath shaped = fullSpeedOrRest(col, best, term);
    if (wellTimed(shaped, tl) && pathDuration(shaped) <= pathDuration(best) &&
        col.firstCollision(shaped, term) == -1) {
      best = std::move(shaped);
    }
  }
  r.solution.schedule = toSchedule(solution, tl, best);
  r.total_time_s = seconds(t0);
  const double dur = r.solution.schedule->duration();
  if (term.reason() == StopReason::kInterrupted) {
    r.status = SmoothingStatus::kInterrupted;
  } else if (term.reason() == StopReason::kTimeLimit) {
    r.status = SmoothingStatus::kTimeLimit;
  } else {
    r.status = dur < r.synchronous_duration - 1e-9 ? SmoothingStatus::kSmoothed : SmoothingStatus::kUnchanged;
  }
  auto& st = r.solution.stats;
  st.emplace_back("synchronous_duration_s", r.synchronous_duration);
  st.emplace_back("diagram_duration_s", r.diagram_duration);
  st.emplace_back("diagram_time_s", r.diagram_time_s);
  st.emplace_back("refined_duration_s", r.refined_duration);
  st.emplace_back("refine_time_s", r.refine_time_s);
  st.emplace_back("duration_s", dur);
  st.emplace_back("smoothing_time_s", r.total_time_s);
  return r;
}

}  // namespace duet::planners
