#include "duet/planners/picker_oracle.h"

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "duet/core/errors.h"
#include "duet/geometry/polygon.h"

namespace duet::planners {
namespace {

constexpr int kNotATransit = std::numeric_limits<int>::min();

std::vector<geometry::Polygon> obstaclesOf(const core::Problem& problem) {
  std::vector<geometry::Polygon> out;
  out.reserve(problem.obstacles.size());
  for (const core::Obstacle& o : problem.obstacles) {
    geometry::Polygon poly;
    for (const core::Point2& v : o.polygon) poly.emplace_back(v.x, v.y);
    out.push_back(std::move(poly));
  }
  return out;
}

Point2 planar(const core::Pose& p) { return Point2(p.x, p.y); }

std::vector<core::Waypoint> toWaypoints(const TimedPath& path) {
  std::vector<core::Waypoint> out;
  out.reserve(path.size());
  for (const TimedPoint& w : path) out.push_back({w.t, {w.p.x(), w.p.y()}});
  return out;
}

std::string describe(const DiscPairMotion& m) {
  std::string s = toString(m.status);
  if (m.status == DiscPairStatus::kNoPath) {
    for (int a = 0; a < 2; ++a) {
      if (m.paths[a].status != geometry::PathStatus::kFound) {
        s += " (arm " + std::to_string(a) + ": " + geometry::toString(m.paths[a].status) + ")";
        break;
      }
    }
  } else if (m.status == DiscPairStatus::kNoSchedule) {
    s += std::string(" (") + toString(m.coordination.reason) + ")";
  }
  return s;
}

}  // namespace

PickerOracle::PickerOracle(const core::Problem& problem, const Options& options)
    : core::MotionOracle(problem),
      options_(options),
      planner_(obstaclesOf(problem), options.free_space),
      coordinator_(options.coordination) {
  if (problem.domain != core::Domain::kPicker) {
    throw core::ModelError(std::string("PickerOracle: domain must be picker, got '") + core::domainName(problem.domain) +
                           "'");
  }
  if (problem.arms.size() != static_cast<std::size_t>(core::kNumArms)) {
    throw core::ModelError("PickerOracle: arms: expected 2 arms, got " + std::to_string(problem.arms.size()));
  }
  // Build both free spaces now so that bad obstacles are reported here, not mid-solve.
  for (int a = 0; a < core::kNumArms; ++a) {
    try {
      planner_.freeSpace(problem.arms[static_cast<std::size_t>(a)].radius);
    } catch (const geometry::GeometryError& e) {
      throw core::ModelError(std::string("PickerOracle: arms[") + std::to_string(a) + "]: " + e.what());
    }
  }
}

PickerOracle::Key PickerOracle::transferKey(const core::Transfer& t) {
  return {t.object[0], t.object[1], kNotATransit, kNotATransit};
}

PickerOracle::Key PickerOracle::transitKey(const core::Transfer& from, const core::Transfer& to) {
  return {from.object[0], from.object[1], to.object[0], to.object[1]};
}

const geometry::DiscPath& PickerOracle::armPath(int arm, const core::Pose& from, const core::Pose& to) {
  const auto key = std::make_tuple(arm, from.x, from.y, to.x, to.y);
  auto it = arm_paths_.find(key);
  if (it == arm_paths_.end()) {
    const double r = problem().arms[static_cast<std::size_t>(arm)].radius;
    it = arm_paths_.emplace(key, planner_.shortestPath(r, planar(from), planar(to))).first;
  }
  return it->second;
}

core::OperationLengths PickerOracle::estimate(const Endpoints& from, const Endpoints& to) {
  core::OperationLengths out{0.0, 0.0};
  for (int a = 0; a < core::kNumArms; ++a) {
    const auto k = static_cast<std::size_t>(a);
    const geometry::DiscPath& p = armPath(a, *from[k], *to[k]);
    out[k] = p.status == geometry::PathStatus::kFound ? p.length
                                                      : core::distance(from[k]->planar(), to[k]->planar());
  }
  return out;
}

core::MotionResult PickerOracle::plan(const Key& key, const Endpoints& from, const Endpoints& to,
                                      const std::string& what) {
  const std::array<Point2, 2> starts{planar(*from[0]), planar(*from[1])};
  const std::array<Point2, 2> goals{planar(*to[0]), planar(*to[1])};
  const std::array<double, 2> radii{problem().arms[0].radius, problem().arms[1].radius};
  const DiscPairMotion m = planDiscPairMotion(planner_, starts, goals, radii, coordinator_);
  if (m.status != DiscPairStatus::kFound) {
    last_failure_ = what + ": " + describe(m);
    return {core::MotionStatus::kFailed, {0.0, 0.0}};
  }
  paths_[key] = {toWaypoints(m.coordination.paths[0]), toWaypoints(m.coordination.paths[1])};
  return {core::MotionStatus::kPlanned, {m.paths[0].length, m.paths[1].length}};
}

core::OperationPaths PickerOracle::pathsOf(const Key& key) const {
  const auto it = paths_.find(key);
  if (it == paths_.end()) throw core::ModelError("PickerOracle: paths of a motion that was not planned");
  return it->second;
}

core::MotionResult PickerOracle::computeTransfer(const core::Transfer& t) {
  const Endpoints from{&standAt(t, 0, true), &standAt(t, 1, true)};
  const Endpoints to{&standAt(t, 0, false), &standAt(t, 1, false)};
  return plan(transferKey(t), from, to,
              "transfer (" + std::to_string(t.object[0]) + ", " + std::to_string(t.object[1]) + ")");
}

core::MotionResult PickerOracle::computeTransit(const core::Transfer& from, const core::Transfer& to) {
  const Endpoints a{&standAt(from, 0, false), &standAt(from, 1, false)};
  const Endpoints b{&standAt(to, 0, true), &standAt(to, 1, true)};
  return plan(transitKey(from, to), a, b,
              "transit (" + std::to_string(from.object[0]) + ", " + std::to_string(from.object[1]) + ") -> (" +
                  std::to_string(to.object[0]) + ", " + std::to_string(to.object[1]) + ")");
}

core::OperationLengths PickerOracle::computeTransferEstimate(const core::Transfer& t) {
  return estimate({&standAt(t, 0, true), &standAt(t, 1, true)}, {&standAt(t, 0, false), &standAt(t, 1, false)});
}

core::OperationLengths PickerOracle::computeTransitEstimate(const core::Transfer& from, const core::Transfer& to) {
  return estimate({&standAt(from, 0, false), &standAt(from, 1, false)}, {&standAt(to, 0, true), &standAt(to, 1, true)});
}

core::OperationPaths PickerOracle::computeTransferPaths(const core::Transfer& t) { return pathsOf(transferKey(t)); }

core::OperationPaths PickerOracle::computeTransitPaths(const core::Transfer& from, const core::Transfer& to) {
  return pathsOf(transitKey(from, to));
}

}  // namespace duet::planners
