// duet — the one registry of the task-level methods and the motion planners.
//
// Every name the facade accepts (SolveRequest::method, SolveRequest::planner) is an
// entry of one of the two tables below; the `duet` command builds its --method and
// --planner choices and their help texts from them, and docs/methods.md describes every
// entry (a test checks that each name appears there).
//
// Methods (core/rearrangement.h, docs/methods.md):
//   tom, milp, exhaustive, random, single.
// Planners (the motion oracle of a problem's domain):
//   auto       fast for a picker problem, drrt for a Kuka problem;
//   fast       picker: shortest paths among the grown obstacles, coordinated in time,
//              dRRT* where that coordination fails (planners::PickerOracle);
//   fast-only  picker: fast without the dRRT* fallback;
//   drrt       picker: dRRT* (planners::PickerOracle, exact_first) except where the
//              straight motion or the fast motion is provably no costlier; kuka: dRRT*
//              over one PRM* per arm (planners::KukaOracle) for every operation;
//              3 s per query;
//   straight   picker: straight segments with exact collision checks
//              (planners::StraightPickerOracle); kuka: joint-space straight segments,
//              colliding motions fail;
//   drrt-only  dRRT* for every operation, no shortcut (the paper's planner).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "duet/core/model.h"
#include "duet/core/motion_oracle.h"

namespace duet {

/// One task-level method.
struct MethodInfo {
  std::string_view name;     ///< what SolveRequest::method takes
  std::string_view summary;  ///< one line, for --help
  bool exact = false;        ///< exact over its space when run eagerly to its end
  bool uses_tour = false;    ///< SolveRequest::tour configures it
  bool uses_seed = false;    ///< SolveRequest::seed configures it
};

/// One motion planner (a way to build the motion oracle of a problem).
struct PlannerInfo {
  std::string_view name;     ///< what SolveRequest::planner takes
  std::string_view summary;  ///< one line, for --help
  bool picker = false;       ///< serves picker problems
  bool kuka = false;         ///< serves Kuka problems
};

/// The tables, in the order the help texts list them.
std::span<const MethodInfo> methodRegistry();
std::span<const PlannerInfo> plannerRegistry();
/// The entry named `name`, or nullptr.
const MethodInfo* findMethod(std::string_view name);
const PlannerInfo* findPlanner(std::string_view name);
/// The names, in table order (for a command line parser's choices).
std::vector<std::string> methodNames();
std::vector<std::string> plannerNames();
/// "name (summary) | name (summary) | ..." help texts of the tables.
std::string methodHelp();
std::string plannerHelp();
/// The help text of the tour stage choice (core::TourMethod: auto, exact, heuristic).
std::string_view tourHelp();

/// The planner `planner` stands for on `problem`: "auto" becomes "fast" (picker) or
/// "drrt" (Kuka); other names are returned as given. Throws core::InputError for an
/// unknown name or a planner that does not serve the problem's domain.
std::string effectivePlanner(const core::Problem& problem, std::string_view planner);

/// The motion oracle of `planner` for `problem` (which must outlive it). Throws
/// core::InputError for an unknown name, a planner of another domain, or a problem the
/// planner cannot take (e.g. invalid obstacle polygons, a Kuka arm in collision at its
/// home).
/// Roadmap and dRRT* settings of the sampling planners (drrt, the fast planner's dRRT*
/// fallback, and the Kuka planners); 0 keeps each planner's default.
struct PlannerSettings {
  int roadmap_vertices = 0;  ///< PRM* vertices per arm (default 1000 for kuka; see the oracles)
  double query_time_s = 0;   ///< dRRT* wall time per motion query, seconds (default 3, the paper's)
  /// dRRT* iterations per motion query; > 0 makes the query's limit an iteration count
  /// instead of wall time, so that its result does not depend on the machine's load
  /// (with query_time_s also > 0, both limits apply and the first reached ends the query).
  long query_iterations = 0;
  std::uint64_t seed = 0;   ///< roadmap seed (arm k samples with seed + k)
  std::string drrt_mode{};  ///< dRRT* mode, "paper" or "sweep" (planners/drrt.h); "": the default
  /// Worker threads of the oracle's parallel evaluation (core::MotionOracle::prefetch);
  /// 0: the machine's hardware threads. Results do not depend on it.
  int threads = 0;
};
std::unique_ptr<core::MotionOracle> makeOracle(const core::Problem& problem, std::string_view planner,
                                               const PlannerSettings& settings = {});

}  // namespace duet
