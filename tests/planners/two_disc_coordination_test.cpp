#include "duet/planners/two_disc_coordination.h"

#include "duet/geometry/closest_approach.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace duet::planners;

namespace {

using Path = std::vector<Point2>;

double polylineLength(const Path& p) {
  double l = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) l += (p[k + 1] - p[k]).norm();
  return l;
}

double distanceToPolyline(const Path& p, const Point2& q) {
  if (p.size() == 1) return (q - p[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const Point2 ab = p[k + 1] - p[k];
    const double t = std::clamp((q - p[k]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q - (p[k] + t * ab)).norm());
  }
  return best;
}

Point2 sampleAt(const TimedPath& path, double t) {
  if (t <= path.front().t) return path.front().p;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (t <= path[k + 1].t) {
      const double span = path[k + 1].t - path[k].t;
      return span > 0 ? Point2(path[k].p + (path[k + 1].p - path[k].p) * ((t - path[k].t) / span))
                      : path[k + 1].p;
    }
  }
  return path.back().p;
}

// Exact least distance of the two timed paths, independent of the planner's own
// minSeparation: on every interval between consecutive waypoint times of either path
// both discs move linearly, and geometry::closestApproach (the routine duet check uses)
// gives the exact minimum there.
double exactMinSeparation(const TimedPath& a, const TimedPath& b, double duration) {
  std::vector<double> times{0.0, duration};
  for (const TimedPoint& w : a) times.push_back(w.t);
  for (const TimedPoint& w : b) times.push_back(w.t);
  std::sort(times.begin(), times.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double t0 = times[k], t1 = times[k + 1];
    const duet::geometry::LinearMotion ma{sampleAt(a, t0), sampleAt(a, t1), t0, t1};
    const duet::geometry::LinearMotion mb{sampleAt(b, t0), sampleAt(b, t1), t0, t1};
    best = std::min(best, duet::geometry::closestApproach(ma, mb).distance);
  }
  return best;
}

// Certificate of a found schedule, independent of the planner's own checks: end points,
// monotone time, speed limit, positions on the input paths in order, arc length kept,
// and separation by dense sampling in time.
void checkSchedule(const CoordinationResult& r, const std::array<Path, 2>& paths,
                   const std::array<double, 2>& radii, double speed = 1.0) {
  REQUIRE(r.status == CoordinationStatus::kFound);
  CHECK(r.reason == NoScheduleReason::kNone);
  const double d = radii[0] + radii[1];
  for (int a = 0; a < 2; ++a) {
    const TimedPath& tp = r.paths[a];
    REQUIRE(tp.size() >= 1);
    CHECK(tp.front().t == 0.0);
    CHECK(tp.back().t == Approx(r.duration).margin(1e-12));
    CHECK(tp.front().p == paths[a].front());
    CHECK(tp.back().p == paths[a].back());
    double travelled = 0.0;
    for (std::size_t k = 0; k + 1 < tp.size(); ++k) {
      const double dt = tp[k + 1].t - tp[k].t;
      const double dp = (tp[k + 1].p - tp[k].p).norm();
      CHECK(dt >= 0.0);
      CHECK(dp <= speed * dt + 1e-9);
      travelled += dp;
    }
    for (const TimedPoint& w : tp) CHECK(distanceToPolyline(paths[a], w.p) <= 1e-9);
    CHECK(travelled == Approx(polylineLength(paths[a])).margin(1e-9));  // arc length (Eq. 4 cost) unchanged
  }
  CHECK(r.duration >= std::max(polylineLength(paths[0]), polylineLength(paths[1])) / speed - 1e-9);
  CHECK(r.min_separation >= d);
  CHECK(minSeparation(r.paths[0], r.paths[1]) >= d);
  const int samples = 20000;
  double sampled = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= samples; ++k) {
    const double t = r.duration * k / samples;
    sampled = std::min(sampled, (sampleAt(r.paths[0], t) - sampleAt(r.paths[1], t)).norm());
  }
  CHECK(sampled >= d - 1e-12);
  CHECK(r.min_separation <= sampled + 1e-12);
  // Exact collision check, and the Eq. 4 motion cost: the longer arc length is the longer
  // of the two input (shortest) paths, whatever the waiting.
  const double exact = exactMinSeparation(r.paths[0], r.paths[1], r.duration);
  CHECK(exact >= d - 1e-12);
  CHECK(exact <= sampled + 1e-12);
  std::array<double, 2> arc{0.0, 0.0};
  for (int a = 0; a < 2; ++a)
    for (std::size_t k = 0; k + 1 < r.paths[a].size(); ++k)
      arc[a] += (r.paths[a][k + 1].p - r.paths[a][k].p).norm();
  CHECK(std::max(arc[0], arc[1]) ==
        Approx(std::max(polylineLength(paths[0]), polylineLength(paths[1]))).margin(1e-9));
}

}  // namespace

TEST_CASE("collision conic minima agree with dense sampling", "[planners]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Path p0 = {{u(rng), u(rng)}, {u(rng), u(rng)}};
    const Path p1 = {{u(rng), u(rng)}, {u(rng), u(rng)}};
    const double sep = 0.3 * u(rng);
    const CoordinationDiagram diagram(p0, p1, sep);
    const CollisionConic& q = diagram.conic(0, 0);
    const double l0 = diagram.length(0), l1 = diagram.length(1);
    // q equals |P0 - P1|^2 - sep^2 at random points.
    for (int k = 0; k < 10; ++k) {
      const double a = u(rng) * l0, b = u(rng) * l1;
      CHECK(
          q(a, b) ==
          Approx((diagram.position(0, a) - diagram.position(1, b)).squaredNorm() - sep * sep).margin(1e-12));
    }
    // Cell minimum: below every sample, close to the best.
    double sampled = std::numeric_limits<double>::infinity();
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) sampled = std::min(sampled, q(l0 * i / n, l1 * j / n));
    const double exact = q.minOnCell();
    CHECK(exact <= sampled + 1e-12);
    CHECK(exact >= sampled - 4.0 * (l0 + l1) / n * 2.0);
    CHECK(diagram.cellFree(0, 0) == (exact >= 0.0));
    // Segment minimum.
    const double a0 = u(rng) * l0, b0 = u(rng) * l1, a1 = u(rng) * l0, b1 = u(rng) * l1;
    double seg = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2000; ++k) {
      const double t = k / 2000.0;
      seg = std::min(seg, q(a0 + t * (a1 - a0), b0 + t * (b1 - b0)));
    }
    const double exact_seg = q.minOnSegment(a0, b0, a1, b1);
    CHECK(exact_seg <= seg + 1e-12);
    CHECK(exact_seg >= seg - 1e-5);
  }
}

TEST_CASE("swapping along a line: no schedule exists", "[planners]") {
  const std::array<Path, 2> paths = {Path{{0, 0}, {1, 0}}, Path{{1, 0}, {0, 0}}};
  const CoordinationResult r = TwoDiscCoordinator().solve(paths, {0.1, 0.1});
  CHECK(r.status == CoordinationStatus::kNoSchedule);
  CHECK(r.reason == NoScheduleReason::kBlocked);
}

TEST_CASE("swapping with a side pocket: one arm waits, duration max(L0, L1)", "[planners]") {
  // Arm 1 ducks into a pocket at x = 0.5 while arm 0 passes underneath.
  const std::array<Path, 2> paths = {Path{{0, 0}, {1, 0}},
                                     Path{{1, 0}, {0.5, 0}, {0.5, 0.5}, {0.5, 0}, {0, 0}}};
  const std::array<double, 2> radii{0.1, 0.1};
  const CoordinationResult r = TwoDiscCoordinator().solve(paths, radii);
  checkSchedule(r, paths, radii);
  CHECK(r.duration == Approx(2.0).margin(1e-9));  // L1 = 2 is a lower bound and is attained
  // Arm 0 (L0 = 1) cannot run at full speed from t = 0 (it would meet arm 1 at t = 0.4):
  // it is still short of its goal at t = 1.
  CHECK((sampleAt(r.paths[0], 1.0) - paths[0].back()).norm() > 0.1);
}

TEST_CASE("crossing paths: one arm yields, duration minimal within tolerance", "[planners]") {
  const std::array<Path, 2> paths = {Path{{-1, 0}, {1, 0}}, Path{{0, -1}, {0, 1}}};
  const std::array<double, 2> radii{0.1, 0.1};
  const CoordinationResult r = TwoDiscCoordinator().solve(paths, radii);
  checkSchedule(r, paths, radii);
  // Diagram obstacle: disc of radius 0.2 about (1, 1). A monotone curve must cross the
  // anti-diagonal s0 + s1 = 2 with |s0 - s1| >= 0.2 sqrt(2); its L-infinity length is at
  // least 2 + |s0 - s1| there. The bound is attained (lead by 0.2 sqrt(2), then diagonal).
  const double optimum = 2.0 + 0.2 * std::sqrt(2.0);
  CHECK(r.duration >= optimum - 1e-9);
  CHECK(r.duration <= optimum + 0.01);
}

TEST_CASE("crossing with bends and different radii", "[planners]") {
  const std::array<Path, 2> paths = {Path{{-1, 0.1}, {0, 0}, {1, 0.2}}, Path{{0.1, -1}, {0, 0.1}, {-0.2, 1}}};
  const std::array<double, 2> radii{0.05, 0.12};
  const CoordinationResult r = TwoDiscCoordinator().solve(paths, radii);
  checkSchedule(r, paths, radii);
  CHECK(r.duration > std::max(polylineLength(paths[0]), polylineLength(paths[1])));  // someone must yield
}

TEST_CASE("following each other: both at full speed", "[planners]") {
  const std::array<double, 2> radii{0.1, 0.1};
  const std::array<Path, 2> paths = {Path{{0, 0}, {1, 0}}, Path{{0.3, 0}, {1.5, 0}}};
  const CoordinationResult r = TwoDiscCoordinator().solve(paths, radii);
  checkSchedule(r, paths, radii);
  CHECK(r.duration == Approx(1.2).margin(1e-9));
  // The leader stops short of where the follower must go: passing is impossible.
  const std::array<Path, 2> blocked = {Path{{0, 0}, {1, 0}}, Path{{0.3, 0}, {0.8, 0}}};
  const CoordinationResult b = TwoDiscCoordinator().solve(blocked, radii);
  CHECK(b.status == CoordinationStatus::kNoSchedule);
  CHECK(b.reason == NoScheduleReason::kGoalsTooClose);
  // The follower is faster in path length but must not catch up: the leader goes first.
  const std::array<Path, 2> queue = {Path{{0, 0}, {1.0, 0}}, Path{{0.2, 0}, {1.25, 0}}};
  const CoordinationResult q = TwoDiscCoordinator().solve(queue, radii);
  checkSchedule(q, queue, radii);
  CHECK(q.duration == Approx(1.05).margin(1e-9));
}

TEST_CASE("an arm waiting at its position throughout", "[planners]") {
  const std::array<double, 2> radii{0.1, 0.1};
  const std::array<Path, 2> clear = {Path{{0, 0}, {1, 0}}, Path{{0.5, 0.25}}};
  const CoordinationResult r = TwoDiscCoordinator().solve(clear, radii);
  checkSchedule(r, clear, radii);
  CHECK(r.duration == Approx(1.0).margin(1e-9));
  for (const TimedPoint& w : r.paths[1]) CHECK(w.p == Point2(0.5, 0.25));  // repeats its position
  // In the way: no schedule.
  const std::array<Path, 2> in_way = {Path{{0, 0}, {1, 0}}, Path{{0.5, 0.15}}};
  CHECK(TwoDiscCoordinator().solve(in_way, radii).reason == NoScheduleReason::kBlocked);
  // Both still.
  const std::array<Path, 2> still = {Path{{0, 0}}, Path{{1, 0}}};
  const CoordinationResult s = TwoDiscCoordinator().solve(still, radii);
  checkSchedule(s, still, radii);
  CHECK(s.duration == 0.0);
  // Touching at the start is allowed (>= r0 + r1), overlapping is not.
  const std::array<Path, 2> touching = {Path{{0, 0}, {-1, 0}}, Path{{0.2, 0}}};
  checkSchedule(TwoDiscCoordinator().solve(touching, radii), touching, radii);
  const std::array<Path, 2> overlap = {Path{{0, 0}, {-1, 0}}, Path{{0.19, 0}}};
  CHECK(TwoDiscCoordinator().solve(overlap, radii).reason == NoScheduleReason::kStartsTooClose);
}

TEST_CASE("speed limit scales the duration", "[planners]") {
  const std::array<Path, 2> paths = {Path{{-1, 0}, {1, 0}}, Path{{0, -1}, {0, 1}}};
  const std::array<double, 2> radii{0.1, 0.1};
  const CoordinationResult r = TwoDiscCoordinator(CoordinationOptions{.max_speed = 0.5}).solve(paths, radii);
  checkSchedule(r, paths, radii, 0.5);
  CHECK(r.duration >= (2.0 + 0.2 * std::sqrt(2.0)) / 0.5 - 1e-9);
}

TEST_CASE("bad input throws CoordinationError", "[planners]") {
  const TwoDiscCoordinator c;
  CHECK_THROWS_AS(c.solve({Path{}, Path{{0, 0}}}, {0.1, 0.1}), CoordinationError);
  CHECK_THROWS_AS(c.solve({Path{{0, 0}}, Path{{1, 0}}}, {-0.1, 0.1}), CoordinationError);
  CHECK_THROWS_AS(c.solve({Path{{0, std::nan("")}}, Path{{1, 0}}}, {0.1, 0.1}), CoordinationError);
  CHECK_THROWS_AS(TwoDiscCoordinator(CoordinationOptions{.grid_step = 0.0}), CoordinationError);
}

TEST_CASE("random path pairs: every found schedule passes the certificate", "[planners]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0, none = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::array<Path, 2> paths;
    for (auto& p : paths) {
      const int n = 1 + static_cast<int>(u(rng) * 4);
      for (int k = 0; k < n; ++k) p.emplace_back(u(rng), u(rng));
    }
    const std::array<double, 2> radii{0.02 + 0.05 * u(rng), 0.02 + 0.05 * u(rng)};
    const CoordinationResult r = TwoDiscCoordinator().solve(paths, radii);
    if (r.status == CoordinationStatus::kFound) {
      ++found;
      checkSchedule(r, paths, radii);
    } else {
      ++none;
      CHECK(r.reason != NoScheduleReason::kVerificationFailed);
    }
  }
  CHECK(found >= 20);
}
