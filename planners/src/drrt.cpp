#include "duet/planners/drrt.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "drrt_search.h"
#include "duet/base/error.h"
#include "duet/base/termination.h"

namespace duet::planners {

DrrtPlanner::DrrtPlanner(Roadmap& arm0, Roadmap& arm1, const ArmPairSpace& space)
    : roadmaps_{&arm0, &arm1}, space_(space) {}

const ShortestPathTable& DrrtPlanner::table(int arm, int v) {
  const auto k = static_cast<std::size_t>(arm);
  Roadmap& rm = *roadmaps_[k];
  auto it = tables_[k].find(v);
  if (it == tables_[k].end() || table_checks_[k][v] != rm.invalidEdges()) {
    ShortestPathTable t = dijkstra(rm, v);
    table_checks_[k][v] = rm.invalidEdges();
    it = tables_[k].insert_or_assign(v, std::move(t)).first;
  }
  return it->second;
}

DrrtResult DrrtPlanner::plan(const std::array<int, 2>& start, const std::array<int, 2>& goal,
                             const DrrtOptions& options) {
  return plan(start, goal, options, duet::Termination());
}

DrrtResult DrrtPlanner::plan(const std::array<int, 2>& start, const std::array<int, 2>& goal,
                             const DrrtOptions& options, const duet::Termination& term) {
  if (!(options.time_limit_s > 0.0) && options.max_iterations <= 0)
    throw duet::InputError("dRRT*: needs a time limit > 0 or max_iterations > 0");
  if (!(options.stay_probability >= 0.0 && options.stay_probability <= 1.0))
    throw duet::InputError("dRRT*: stay_probability must be in [0, 1]");
  if (options.patience < 0 || options.densify_every < 0 || options.densify_batch < 0)
    throw duet::InputError("dRRT*: patience, densify_every and densify_batch must be >= 0");
  for (std::size_t k = 0; k < 2; ++k) {
    const int n = roadmaps_[k]->vertexCount();
    for (int v : {start[k], goal[k]})
      if (v < 0 || v >= n)
        throw duet::InputError("dRRT*: arm " + std::to_string(k) + ": vertex " + std::to_string(v) +
                               " out of range (roadmap has " + std::to_string(n) + ")");
    if (options.fixed[k] && start[k] != goal[k])
      throw duet::InputError("dRRT*: arm " + std::to_string(k) + " is fixed but its start is not its goal");
  }
  return detail::DrrtSearch(*this, space_, start, goal, options, term).run();
}

namespace {

// The waypoints of a composite path given by its states (see drrt.h, timedPaths).
std::array<std::vector<core::Waypoint>, 2> timedStates(const std::array<const ArmSpace*, 2>& space,
                                                       const std::array<std::vector<State>, 2>& states,
                                                       double speed) {
  if (!(speed > 0.0)) throw duet::InputError("timedPaths: speed must be > 0");
  std::array<std::vector<core::Waypoint>, 2> out;
  const auto toVector = [](const State& s) { return std::vector<double>(s.data(), s.data() + s.size()); };
  const std::size_t n = states[0].size();
  double t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      double longest = 0.0;
      for (std::size_t k = 0; k < 2; ++k)
        longest = std::max(longest, space[k]->distance(states[k][i - 1], states[k][i]));
      t += longest / speed;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      auto& w = out[k];
      const auto& st = states[k];
      // Drop the previous waypoint when the arm rested through it (same position on both sides).
      if (w.size() >= 2 && i >= 2 && st[i] == st[i - 1] && st[i - 1] == st[i - 2]) w.pop_back();
      w.push_back({t, toVector(st[i])});
    }
  }
  return out;
}

}  // namespace

std::array<std::vector<core::Waypoint>, 2> DrrtPlanner::timedPaths(const DrrtResult& result,
                                                                   double speed) const {
  if (result.states[0].size() != result.path.size() || result.states[1].size() != result.path.size())
    throw duet::InputError("timedPaths: the result's states do not match its path");
  return timedStates({&roadmaps_[0]->space(), &roadmaps_[1]->space()}, result.states, speed);
}

std::array<std::vector<core::Waypoint>, 2> timedPaths(const Roadmap& arm0, const Roadmap& arm1,
                                                      const std::vector<std::array<int, 2>>& path,
                                                      double speed) {
  const std::array<const Roadmap*, 2> rm{&arm0, &arm1};
  std::array<std::vector<State>, 2> states;
  for (std::size_t k = 0; k < 2; ++k)
    for (const auto& q : path) {
      if (q[k] < 0 || q[k] >= rm[k]->vertexCount())
        throw duet::InputError(
            "timedPaths: a path vertex is not in the roadmap (use DrrtPlanner::timedPaths)");
      states[k].push_back(rm[k]->state(q[k]));
    }
  return timedStates({&arm0.space(), &arm1.space()}, states, speed);
}

}  // namespace duet::planners
