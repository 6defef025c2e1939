// duet compare PROBLEM: duet::compare (duet/facade/solve.h) — several task-level methods
// on the same problem, each with a fresh oracle, one table row per method: status,
// cost, ratio to the best cost, planner queries, combinatorial time and planning time.
// Every plan is checked by the independent plan checker. A method name with the prefix
// "lazy-" runs that method with lazy evaluation.
// Exit 0 when at least one method found a plan, 1 otherwise, 2 bad input, 130 when
// Ctrl-C interrupted it (the running method stops, the rest are not run, no --csv).
// A plan the checker rejects is shown with status "invalid" (no ratio, never the best)
// and makes the exit 1; a method's internal error is shown as "error" and makes it 3.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/duet.h"
#include "status_line.h"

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
  bool paper_tom = false;
  std::string csv;
  bool json = false;
  PlannerSettings planner_settings;
};

// JSON has no NaN: numbers that are not finite are written as null.
nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

int runCompare(const CompareCommandOptions& o) {
  const core::Problem problem = readProblem(o.problem);
  const auto space = duet::parseEnum<core::PlanSpace>(o.space);
  if (!space) throw core::InputError("duet compare", "", "--space must be paired or general", o.space);
  CompareRequest request;
  request.methods = o.methods;
  request.space = *space;
  request.time_limit_s = o.time_limit_s;
  request.seed = o.seed;
  request.planner = o.planner;
  request.planner_settings = o.planner_settings;
  request.tour = duet::parseEnum<core::TourMethod>(o.tour).value_or(core::TourMethod::kAuto);
  request.paper_tom = o.paper_tom;
  request.termination = Termination::onCancel(&interruptFlag());
  StatusLine line(stderr, StatusLine::forStderr(globalOptions().quiet, globalOptions().verbosity));
  if (line.mode() != StatusLine::Mode::kOff)
    request.progress = [&line](const Progress& p) { line.update(p); };
  const CompareReport report = compare(problem, request);
  line.clear();
  for (const CompareRow& r : report.rows) spdlog::info("{}: {} in {:.3f} s", r.method, r.status, r.time_s);

  const auto cell = [](double v, const char* f) {
    return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("-");
  };
  if (o.json) {
    nlohmann::ordered_json j;
    j["problem"] = o.problem;
    j["objects"] = problem.numObjects();
    j["space"] = duet::toString(*space);
    j["planner"] = report.planner;
    j["time_limit_s"] = o.time_limit_s;
    j["seed"] = o.seed;
    j["interrupted"] = report.interrupted;
    j["best_cost"] = num(report.best_cost);
    j["rows"] = nlohmann::ordered_json::array();
    for (const CompareRow& r : report.rows) {
      nlohmann::ordered_json row;
      row["method"] = r.method;
      row["status"] = r.status;
      row["cost"] = num(r.cost);
      row["ratio"] = num(r.ratio);
      row["planner_queries"] = r.queries;
      row["time_s"] = r.time_s;
      row["combinatorial_time_s"] = r.combinatorial_s;
      row["planning_time_s"] = r.planning_s;
      row["check"] = r.check;
      if (!r.note.empty()) row["note"] = r.note;
      j["rows"].push_back(row);
    }
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("problem {}: {} objects, {} space, time limit {} s per method\n\n", o.problem,
               problem.numObjects(), duet::toString(*space), o.time_limit_s);
    fmt::print("{:<16} {:<11} {:>12} {:>8} {:>10} {:>12} {:>12}  {}\n", "method", "status", "cost", "ratio",
               "queries", "comb. [s]", "planning [s]", "check");
    for (const CompareRow& r : report.rows) {
      fmt::print("{:<16} {:<11} {:>12} {:>8} {:>10} {:>12.4f} {:>12.4f}  {}{}\n", r.method, r.status,
                 cell(r.cost, "{:.6f}"), cell(r.ratio, "{:.4f}"), r.queries, r.combinatorial_s, r.planning_s,
                 r.check, r.note.empty() ? "" : "  (" + r.note + ")");
    }
  }
  if (report.interrupted) {
    if (!o.csv.empty()) spdlog::info("{} not written: interrupted", o.csv);
    return kExitInterrupted;
  }
  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv << "# duet " << core::version() << " compare " << o.problem << " space=" << duet::toString(*space)
        << " time_limit_s=" << o.time_limit_s << " seed=" << o.seed << "\n";
    csv << "method,status,cost,ratio,planner_queries,combinatorial_time_s,planning_time_s,check\n";
    for (const CompareRow& r : report.rows) {
      csv << r.method << ',' << r.status << ','
          << (std::isfinite(r.cost) ? fmt::format("{:.17g}", r.cost) : "") << ','
          << (std::isfinite(r.ratio) ? fmt::format("{:.17g}", r.ratio) : "") << ',' << r.queries << ','
          << fmt::format("{:.6g}", r.combinatorial_s) << ',' << fmt::format("{:.6g}", r.planning_s) << ','
          << r.check << '\n';
    }
    core::writeFileAtomic(o.csv, csv.str());
  }
  // A method's internal error, then a plan the checker rejected, outrank any result.
  if (report.errors > 0) {
    spdlog::error("{} method(s) failed with an internal error", report.errors);
    return kExitInternal;
  }
  if (report.invalid > 0) {
    spdlog::error("{} method(s) returned a plan the checker rejects", report.invalid);
    return kExitNegative;
  }
  return std::isfinite(report.best_cost) ? kExitOk : kExitNegative;
}

}  // namespace

void addCompareCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<CompareCommandOptions>();
  CLI::App* sub =
      app.add_subcommand("compare", "Run several methods on one problem and tabulate cost, queries and time");
  sub->add_option("problem", opts->problem, "Problem file (duet.problem/1)")->required();
  std::string names;
  for (const std::string& m : methodNames()) names += (names.empty() ? "" : ", ") + m;
  sub->add_option(
         "--methods", opts->methods,
         "Comma-separated methods (" + names +
             "; prefix lazy- for lazy evaluation). Default: tom, lazy-tom, exhaustive and lazy-exhaustive "
             "(up to " +
             std::to_string(kCompareExhaustiveMaxObjects) + " objects), random, lazy-random, single")
      ->delimiter(',');
  sub->add_option("--space", opts->space, "Plan space: paired or general")
      ->capture_default_str()
      ->check(CLI::IsMember(duet::enumNameList<core::PlanSpace>()));
  sub->add_option("--time-limit", opts->time_limit_s, "Wall-time limit per method, seconds")
      ->capture_default_str()
      ->check(timeLimitValidator());
  addPlannerOptions(*sub, opts->planner, opts->planner_settings, opts->tour);
  sub->add_flag("--paper-tom", opts->paper_tom,
                "TOM as in the paper: each matched pair keeps the orientation the matching chose (default: "
                "TOM chooses the orientations with the tour when that is cheaper)");
  sub->add_option("--seed", opts->seed, "Seed of the random split")->capture_default_str();
  sub->add_option("--csv", opts->csv,
                  "Also write the table as CSV to this file (atomically; not when interrupted)");
  sub->add_flag("--json", opts->json,
                "Print one JSON object {problem, ..., best_cost, rows: [...]} instead of the table");
  commands.add(sub, [opts] { return runCompare(*opts); });
}

}  // namespace duet::app
