// Registration of the `duet` subcommands.
//
// Each subcommand lives in its own cmd_<name>.cpp, which defines one
//     void add<Name>Command(CLI::App& app, Commands& commands);
// that adds the subcommand (its options, its --help text) to `app` and registers the
// function that runs it. main.cpp calls every add*Command once (one line each), parses
// the command line, sets up logging, and then runs the registered function of the
// subcommand that was given. Options live in a std::shared_ptr captured by the runner.
//
// The commands are a thin layer over the library facade (duet/duet.h): they parse
// arguments, call it, and print.
//
// Exit codes: the runner returns 0 for success, 1 for a negative answer (e.g. an
// invalid plan) and 130 when Ctrl-C interrupted a solve (nothing written then). Bad
// input is reported by throwing duet::InputError (core::InputError, milp::ParseError,
// ...): main prints its message once on stderr and exits with 2, and a
// command must then have written nothing (write --out files with
// core::writeFileAtomic, after all work is done). Anything else thrown is an internal
// error (exit 3). Solver subcommands accept --json and then print exactly one JSON
// object on stdout. Logging goes through spdlog's default logger (stderr).
#pragma once

#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include "duet/duet.h"

namespace duet::app {

struct GlobalOptions {
  int verbosity = 0;   ///< -v increments: 0 warnings, 1 info, 2 debug, 3+ trace
  bool quiet = false;  ///< --quiet: errors only
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitNegative = 1;  ///< the command ran; its answer is "no" (e.g. invalid plan)
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;
inline constexpr int kExitInterrupted = 130;  ///< 128 + SIGINT, as shells report a Ctrl-C

/// The global options as main parsed them (set by setupLogging).
const GlobalOptions& globalOptions();

/// A CLI11 check for a time limit in seconds: a positive, finite number. Its error
/// names the value as given (e.g. "--time-limit: must be a positive finite number of
/// seconds, got '1e400'").
CLI::Validator timeLimitValidator();
/// A real-valued option that must be finite and > 0 (positive) or >= 0: rejects nan,
/// inf, values out of double range (1e400) and trailing text, with the value named.
CLI::Validator finiteNumberValidator(bool positive);

/// --planner, --roadmap-vertices, --query-time, --planner-seed and --tour (solve and compare).
void addPlannerOptions(CLI::App& sub, std::string& planner, PlannerSettings& settings, std::string& tour);

/// Our own plan or schedule failed the independent checker: a bug, never written out.
/// Throws duet::InternalError naming `what` and the first violation; returns otherwise.
void requireValid(const check::CheckReport& report, const std::string& what);

/// The JSON object of a smoothing (status, durations, improvement, times): duet smooth
/// prints it, duet solve --smooth nests it under "smoothing".
nlohmann::ordered_json smoothingJson(const SmoothReport& report);

/// The subcommands known to main and the function that runs each.
class Commands {
 public:
  using Runner = std::function<int()>;
  /// Register `run` for subcommand `sub` (a leaf: a subcommand without its own subcommands).
  void add(CLI::App* sub, Runner run) { entries_.push_back({sub, std::move(run)}); }
  /// Run the parsed leaf subcommand, mapping exceptions to exit codes (see above).
  int runParsed() const;

 private:
  struct Entry {
    CLI::App* sub;
    Runner run;
  };
  std::vector<Entry> entries_;
};

void setupLogging(const GlobalOptions& global);

// One line per subcommand file.
void addCheckCommand(CLI::App& app, Commands& commands);
void addGenerateCommand(CLI::App& app, Commands& commands);
void addMilpCommand(CLI::App& app, Commands& commands);
void addLpCommand(CLI::App& app, Commands& commands);
void addSolveCommand(CLI::App& app, Commands& commands);
void addCompareCommand(CLI::App& app, Commands& commands);
void addTspCommand(CLI::App& app, Commands& commands);
void addRenderCommand(CLI::App& app, Commands& commands);
void addSmoothCommand(CLI::App& app, Commands& commands);
void addBenchCommand(CLI::App& app, Commands& commands);

}  // namespace duet::app
