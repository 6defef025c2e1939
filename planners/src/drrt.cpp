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

DrrtResult DrrtPlanner::plan(const std::array<int, 2>& start, const std::array<int, 2>& goal, const DrrtOptions& options,
                             const duet::Termination& term) {
  if (!(options.time_limit_s > 0.0) && options.max_iterations <= 0)
    throw duet::InputError("dRRT*: needs a time limit > 0 or max_iterations > 0");
  if (!(options.stay_probability >= 0.0 && options.stay_probability <= 1.0))
    throw duet::InputError("dRRT*: stay_probability must be in [0, 1]");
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

std::array<std::vector<core::Waypoint>, 2> timedPaths(const Roadmap& arm0, const Roadmap& arm1,
                                                      const std::vector<std::array<int, 2>>& path, double speed) {
  if (!(speed > 0.0)) throw duet::InputError("timedPaths: speed must be > 0");
  const std::array<const Roadmap*, 2> rm{&arm0, &arm1};
  std::array<std::vector<core::Waypoint>, 2> out;
  const auto toVector = [](const State& s) { return std::vector<double>(s.data(), s.data() + s.size()); };
  double t = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      double longest = 0.0;
      for (std::size_t k = 0; k < 2; ++k)
        longest = std::max(longest, rm[k]->space().distance(rm[k]->state(path[i - 1][k]), rm[k]->state(path[i][k])));
      t += longest / speed;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      auto& w = out[k];
      // Drop the previous waypoint when the arm rested through it (same position on both sides).
      if (w.size() >= 2 && path[i][k] == path[i - 1][k] && i >= 2 && path[i - 1][k] == path[i - 2][k]) w.pop_back();
      w.push_back({t, toVector(rm[k]->state(path[i][k]))});
    }
  }
  return out;
}

}  // namespace duet::planners
