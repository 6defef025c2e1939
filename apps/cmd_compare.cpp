// duet compare PROBLEM: run several task-level methods on the same problem (each with a
// fresh oracle, so that query counts are per method) and print one table row per
// method: status, cost, ratio to the best cost, planner queries, combinatorial time and
// planning time. Every plan is checked by the independent plan checker.
// A method name with the prefix "lazy-" runs that method with lazy evaluation.
// Exit 0 when at least one method found a plan, 1 otherwise, 2 bad input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "collision_checked_oracle.h"
#include "commands.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/scene/problem_validation.h"
#include "method_run.h"

namespace duet::core {
const char* version();
}

namespace duet::app {
namespace {

struct CompareCommandOptions {
  std::string problem;
  std::vector<std::string> methods;
  std::string space = "general";
  double time_limit_s = 60.0;
  std::uint64_t seed = 1;
  std::string planner = "auto";
  std::string tour = "auto";
  std::string csv;
};

// Exhaustive search is in the default list only up to this many objects.
constexpr int kDefaultExhaustiveMaxObjects = 10;

struct Row {
  std::string method;
  std::string status;
  double cost = NAN;
  std::int64_t queries = 0;
  double combinatorial_s = 0.0;
  double planning_s = 0.0;
  std::string check;
  std::string note;
};

int runCompare(const CompareCommandOptions& o) {
  const core::Problem problem = scene::readProblemFile(o.problem);
  const auto space = core::parsePlanSpace(o.space);
  if (!space) throw core::InputError("duet compare", "", "--space must be paired or general", o.space);
  std::vector<std::string> methods = o.methods;
  if (methods.empty()) {
    methods = {"tom", "lazy-tom"};
    if (problem.numObjects() <= kDefaultExhaustiveMaxObjects) methods.insert(methods.end(), {"exhaustive", "lazy-exhaustive"});
    methods.insert(methods.end(), {"random", "lazy-random", "single"});
  }
  std::vector<Row> rows;
  for (const std::string& name : methods) {
    MethodRequest request;
    request.method = name;
    if (name.rfind("lazy-", 0) == 0) {
      request.method = name.substr(5);
      request.evaluation = core::Evaluation::kLazy;
    }
    request.space = *space;
    request.time_limit_s = o.time_limit_s;
    request.seed = o.seed;
    request.planner = o.planner;
    request.tour = core::parseTourMethod(o.tour).value_or(core::TourMethod::kAuto);
    if (!core::makeMethod(request.method, request.seed)) {
      throw core::InputError("duet compare --methods", "", "unknown method (expected tom, milp, exhaustive, random or single, optionally prefixed lazy-)", name);
    }
    Row row;
    row.method = name;
    MethodRun run;
    try {
      run = runMethod(problem, request, "duet compare --methods");
    } catch (const core::InputError& e) {
      // The method refuses this instance (e.g. exhaustive search beyond its size
      // limit): a row saying so, not an abort.
      row.status = "skipped";
      row.check = "-";
      row.note = e.reason();
      rows.push_back(row);
      continue;
    }
    const core::SolveResult& r = run.result;
    row.status = core::solveStatusName(r.status);
    if (r.status == core::SolveStatus::kSolved) {
      row.cost = r.cost;
      row.check = run.check.valid() ? "ok" : "INVALID [" + run.check.violations.front().rule + "]";
    } else {
      row.check = "-";
      row.note = r.message;
    }
    row.queries = r.planner_queries;
    row.combinatorial_s = r.combinatorialTime();
    row.planning_s = r.planning_time_s;
    rows.push_back(row);
    spdlog::info("{}: {} in {:.3f} s", name, row.status, r.time_s);
  }
  double best = INFINITY;
  for (const Row& r : rows) {
    if (std::isfinite(r.cost)) best = std::min(best, r.cost);
  }
  const auto ratio = [&](const Row& r) { return std::isfinite(r.cost) && best > 0.0 ? r.cost / best : (std::isfinite(r.cost) ? 1.0 : NAN); };
  fmt::print("problem {}: {} objects, {} space, time limit {} s per method\n\n", o.problem, problem.numObjects(),
             core::planSpaceName(*space), o.time_limit_s);
  fmt::print("{:<16} {:<11} {:>12} {:>8} {:>10} {:>12} {:>12}  {}\n", "method", "status", "cost", "ratio", "queries",
             "comb. [s]", "planning [s]", "check");
  for (const Row& r : rows) {
    fmt::print("{:<16} {:<11} {:>12} {:>8} {:>10} {:>12.4f} {:>12.4f}  {}{}\n", r.method, r.status,
               std::isfinite(r.cost) ? fmt::format("{:.6f}", r.cost) : std::string("-"),
               std::isfinite(r.cost) ? fmt::format("{:.4f}", ratio(r)) : std::string("-"), r.queries, r.combinatorial_s,
               r.planning_s, r.check, r.note.empty() ? "" : "  (" + r.note + ")");
  }
  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv << "# duet " << core::version() << " compare " << o.problem << " space=" << core::planSpaceName(*space)
        << " time_limit_s=" << o.time_limit_s << " seed=" << o.seed << "\n";
    csv << "method,status,cost,ratio,planner_queries,combinatorial_time_s,planning_time_s,check\n";
    for (const Row& r : rows) {
      csv << r.method << ',' << r.status << ',' << (std::isfinite(r.cost) ? fmt::format("{:.17g}", r.cost) : "")
          << ',' << (std::isfinite(r.cost) ? fmt::format("{:.17g}", ratio(r)) : "") << ',' << r.queries << ','
          << fmt::format("{:.6g}", r.combinatorial_s) << ',' << fmt::format("{:.6g}", r.planning_s) << ',' << r.check
          << '\n';
    }
    core::writeFileAtomic(o.csv, csv.str());
  }
  return std::isfinite(best) ? kExitOk : kExitNegative;
}

}  // namespace

void addCompareCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<CompareCommandOptions>();
  CLI::App* sub = app.add_subcommand("compare", "Run several methods on one problem and tabulate cost, queries and time");
  sub->add_option("problem", opts->problem, "Problem file (duet.problem/1)")->required();
  sub->add_option("--methods", opts->methods,
                  "Comma-separated methods (tom, exhaustive, random, single; prefix lazy- for lazy evaluation). "
                  "Default: tom, lazy-tom, exhaustive and lazy-exhaustive (up to 10 objects), random, lazy-random, single")
      ->delimiter(',');
  sub->add_option("--space", opts->space, "Plan space: paired or general")->capture_default_str()->check(CLI::IsMember({"paired", "general"}));
  sub->add_option("--time-limit", opts->time_limit_s, "Wall-time limit per method, seconds")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--planner", opts->planner, kPlannerHelp)
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "fast", "fast-only", "drrt", "straight"}));
  sub->add_option("--tour", opts->tour, kTourOptionHelp)->capture_default_str()->check(CLI::IsMember({"auto", "exact", "heuristic"}));
  sub->add_option("--seed", opts->seed, "Seed of the random split")->capture_default_str();
  sub->add_option("--csv", opts->csv, "Also write the table as CSV to this file (atomically)");
  commands.add(sub, [opts] { return runCompare(*opts); });
}

}  // namespace duet::app
