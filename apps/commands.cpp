#include "commands.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "duet/base/error.h"

namespace duet::app {
namespace {
GlobalOptions g_global;
}  // namespace

const GlobalOptions& globalOptions() { return g_global; }

void addPlannerOptions(CLI::App& sub, std::string& planner, PlannerSettings& settings, std::string& tour) {
  sub.add_option("--planner", planner, "Motion planner: " + plannerHelp())
      ->capture_default_str()
      ->check(CLI::IsMember(plannerNames()));
  sub.add_option("--roadmap-vertices", settings.roadmap_vertices,
                 "PRM* vertices per arm of the sampling planners (0: the planner's default, 1000 for kuka)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--query-time", settings.query_time_s,
                 "dRRT* wall time per motion query, seconds (0: the default, the paper's 3 s)")
      ->check(finiteNumberValidator(false));
  sub.add_option("--query-iterations", settings.query_iterations,
                 "dRRT* iterations per motion query instead of a wall-clock limit (0: none); the result "
                 "then does not depend on the machine's load. With --query-time too, the first limit ends "
                 "the query")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--drrt-mode", settings.drrt_mode, "dRRT* mode: paper (default) or sweep (docs/drrt.md)")
      ->check(CLI::IsMember(std::vector<std::string>{"paper", "sweep"}));
  sub.add_option("--planner-seed", settings.seed,
                 "Seed of the roadmaps (arm k uses seed + k; 0: the default)");
  sub.add_option("--threads", settings.threads,
                 "Worker threads for the eager methods' motion queries (0: the machine's hardware threads; "
                 "results do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--tour", tour, std::string(tourHelp()))
      ->capture_default_str()
      ->check(CLI::IsMember(duet::enumNameList<core::TourMethod>()));
}

void requireValid(const check::CheckReport& report, const std::string& what) {
  if (report.valid()) return;
  const check::Violation& v = report.violations.front();
  throw duet::InternalError(
      fmt::format("{} fails the checker: operation {}: [{}] {}", what, v.operation, v.rule, v.message));
}

nlohmann::ordered_json smoothingJson(const SmoothReport& r) {
  nlohmann::ordered_json j;
  j["status"] = r.status;
  j["synchronous_duration_s"] = r.synchronous_duration;
  j["diagram_duration_s"] = r.diagram_duration;
  j["refined_duration_s"] = r.refined_duration;
  j["duration_s"] = r.duration;
  j["lower_bound_s"] = r.lower_bound;
  j["improvement"] = r.improvement();
  j["refined_accepted"] = r.refined_accepted;
  j["diagram_time_s"] = r.diagram_time_s;
  j["refine_time_s"] = r.refine_time_s;
  j["time_s"] = r.time_s;
  return j;
}

CLI::Validator timeLimitValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(begin, &end);
        const bool parsed = end != begin && *end == '\0' && errno != ERANGE;
        if (!parsed || !std::isfinite(v) || !(v > 0.0)) {
          return "must be a positive finite number of seconds, got '" + text + "'";
        }
        return {};
      },
      "SECONDS > 0");
}

CLI::Validator finiteNumberValidator(bool positive) {
  return CLI::Validator(
      [positive](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(begin, &end);
        const bool parsed = end != begin && *end == '\0' && errno != ERANGE;
        if (!parsed || !std::isfinite(v) || (positive ? !(v > 0.0) : !(v >= 0.0))) {
          return std::string("must be a ") + (positive ? "positive" : "non-negative") +
                 " finite number, got '" + text + "'";
        }
        return {};
      },
      positive ? "NUMBER > 0" : "NUMBER >= 0");
}

void setupLogging(const GlobalOptions& global) {
  g_global = global;
  auto logger = spdlog::stderr_color_mt("duet");
  logger->set_pattern("[%l] %v");
  spdlog::level::level_enum level = spdlog::level::warn;
  if (global.quiet) {
    level = spdlog::level::err;
  } else if (global.verbosity == 1) {
    level = spdlog::level::info;
  } else if (global.verbosity == 2) {
    level = spdlog::level::debug;
  } else if (global.verbosity >= 3) {
    level = spdlog::level::trace;
  }
  logger->set_level(level);
  spdlog::set_default_logger(logger);
}

int Commands::runParsed() const {
  for (const Entry& e : entries_) {
    if (!e.sub->parsed()) continue;
    try {
      return e.run();
    } catch (const duet::InputError& err) {  // every module's input error (core, milp, geometry, ...)
      std::fprintf(stderr, "duet: %s\n", err.what());
      return kExitBadInput;
    } catch (const duet::Error& err) {  // duet::InternalError: a broken invariant
      std::fprintf(stderr, "duet: internal error: %s\n", err.what());
      return kExitInternal;
    } catch (const std::exception& err) {  // std::bad_alloc, a library's exception
      std::fprintf(stderr, "duet: internal error: %s\n", err.what());
      return kExitInternal;
    }
  }
  std::fprintf(stderr, "duet: no command given (see duet --help)\n");
  return kExitBadInput;
}

}  // namespace duet::app
