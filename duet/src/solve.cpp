#include "duet/facade/solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

#include "duet/core/errors.h"
#include "duet/core/rearrangement_bound.h"
#include "duet/core/rearrangement_milp.h"
#include "duet/facade/registry.h"
#include "duet/milp/mps.h"

namespace duet {
namespace {

constexpr const char* kWhat = "duet::solve";

std::string methodChoices() {
  std::string s;
  for (const MethodInfo& m : methodRegistry()) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

void validateTimeLimit(double seconds, const char* what) {
  if (std::isnan(seconds) || !(seconds > 0.0)) {
    throw core::InputError(what, "time_limit_s", "must be a positive number of seconds (+infinity: none)",
                           std::to_string(seconds));
  }
}

std::int64_t perm2(std::int64_t k) { return k * (k - 1); }

// The MILP's incumbent and dual bound while its branch-and-cut runs, read from the
// engine's progress table (milp/mip_solver.h: one line per log_interval_s whose last
// six columns are dual bound, incumbent or "-", gap, cuts, lazy rows, time). The MIP
// objective of core/rearrangement_milp.h is the plan's Eq. 4 cost.
struct MilpProgress {
  double incumbent = std::numeric_limits<double>::quiet_NaN();
  double bound = std::numeric_limits<double>::quiet_NaN();

  // Returns true when `line` was a table row.
  bool read(std::string_view line) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && line[i] == ' ') ++i;
      const std::size_t j = line.find(' ', i);
      const std::size_t end = j == std::string_view::npos ? line.size() : j;
      if (end > i) tokens.push_back(line.substr(i, end - i));
      i = end;
    }
    if (tokens.size() < 9 || tokens.back().empty() || tokens.back().back() != 's') return false;
    const auto number = [](std::string_view t, double& out) {
      char* end = nullptr;
      const std::string text(t);
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') return false;
      out = v;
      return true;
    };
    const std::size_t n = tokens.size();
    double b = 0.0, inc = 0.0, time = 0.0;
    if (!number(tokens[n - 1].substr(0, tokens[n - 1].size() - 1), time) || !number(tokens[n - 6], b))
      return false;
    if (std::isfinite(b)) bound = b;
    if (tokens[n - 5] != "-" && number(tokens[n - 5], inc)) incumbent = inc;
    return true;
  }
};

}  // namespace

std::int64_t expectedQueries(const core::Problem& problem, std::string_view method,
                             core::Evaluation evaluation, core::PlanSpace space, bool paper_tom) {
  const std::int64_t n = problem.numObjects();
  if (evaluation != core::Evaluation::kEager || space != core::PlanSpace::kPaired || n < 2 || n % 2 != 0)
    return -1;
  for (int arm = 0; arm < core::kNumArms; ++arm) {
    for (int o = 0; o < problem.numObjects(); ++o) {
      if (!problem.reaches(arm, o)) return -1;
    }
  }
  if (method == "tom") {
    // The oriented tour (core::TomMethod) asks every transit between the two
    // orientations of different pairs and home: 4 (n/2)^2 = n^2, the fixed ones among them.
    const bool oriented = !paper_tom && n + 1 <= core::TomMethod::Options{}.orientation_exact_max_nodes;
    return perm2(n) + (oriented ? n * n : perm2(n / 2 + 1));
  }
  if (method == "exhaustive") return perm2(n) + perm2(n) * perm2(n - 2) + 2 * perm2(n);
  return -1;
}

namespace {

// SolveRequest::bound: the method's own bound, else planLowerBound on the estimates
// within what is left of the time limit.
void certify(core::MotionOracle& oracle, const SolveRequest& request,
             std::chrono::steady_clock::time_point t0, SolveReport& report) {
  const core::SolveResult& r = report.result;
  double bound = r.bound;
  if (std::isnan(bound)) {
    const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double left = request.time_limit_s - used;
    if (left > 0.0 && !request.termination.stop()) {
      core::MotionCosts estimates(oracle, core::CostMode::kEstimated);
      core::BoundOptions options;
      if (r.has_plan) options.upper = r.cost;
      const core::PlanBound b =
          core::planLowerBound(estimates, r.space, request.termination.within(left), options);
      if (b.value > -std::numeric_limits<double>::infinity()) bound = b.value;
    }
  }
  report.bound = bound;
  if (r.has_plan) report.gap = core::certifiedGap(r.cost, bound);
}

}  // namespace

SolveReport solve(const core::Problem& problem, const SolveRequest& request) {
  if (findMethod(request.method) == nullptr) {
    throw core::InputError(kWhat, "method", "unknown method (expected " + methodChoices() + ")",
                           request.method);
  }
  validateTimeLimit(request.time_limit_s, kWhat);
  SolveReport report;
  report.planner = effectivePlanner(problem, request.planner);
  std::unique_ptr<core::RearrangementMethod> method;
  MilpProgress milp;
  const std::string label = (request.evaluation == core::Evaluation::kLazy ? "lazy-" : "") + request.method;
  const std::int64_t expected =
      expectedQueries(problem, request.method, request.evaluation, request.space, request.paper_tom);
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t queries_seen = 0;
  double last_milp_report = -INFINITY;
  bool bound_reported = false;
  if (request.method == "milp" && request.evaluation == core::Evaluation::kEager && request.progress) {
    // The branch-and-cut runs after every cost was read: its table rows are the reports.
    core::MilpMethod::Options mo;
    mo.solver.log_interval_s = std::max(request.progress_interval_s, 0.05);
    mo.solver.log = [&](std::string_view line) {
      if (!milp.read(line)) return;
      // Rows for new incumbents come unpaced: keep to the request's pace, except for the
      // first row with a bound (the root's).
      const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const bool first_bound = !bound_reported && !std::isnan(milp.bound);
      if (!first_bound && now - last_milp_report < request.progress_interval_s) return;
      last_milp_report = now;
      bound_reported = bound_reported || first_bound;
      Progress out;
      out.method = label;
      out.queries = queries_seen;
      out.queries_expected = expected;
      out.rounds = 1;
      out.incumbent = milp.incumbent;
      out.bound = milp.bound;
      out.elapsed_s = now;
      request.progress(out);
    };
    method = std::make_unique<core::MilpMethod>(std::move(mo));
  } else {
    method = core::makeMethod(request.method, request.seed, core::TourSolver::Options{.method = request.tour},
                              !request.paper_tom);
  }
  if (!method) throw core::InputError(kWhat, "method", "not available in this build", request.method);
  const std::unique_ptr<core::MotionOracle> oracle =
      makeOracle(problem, request.planner, request.planner_settings);

  core::SolveOptions options;
  options.space = request.space;
  options.evaluation = request.evaluation;
  options.time_limit_s = request.time_limit_s;
  options.termination = request.termination;
  if (request.progress) {
    options.progress_interval_s = request.progress_interval_s;
    options.progress = [&](const core::SolveProgress& p) {
      queries_seen = p.planner_queries;
      Progress out;
      out.method = label;
      out.queries = p.planner_queries;
      out.queries_expected = expected;
      out.failed_queries = p.failed_queries;
      out.rounds = p.rounds;
      out.incumbent = std::isnan(p.incumbent) ? milp.incumbent : p.incumbent;
      out.bound = std::isnan(p.bound) ? milp.bound : p.bound;
      out.elapsed_s = p.elapsed_s;
      out.final = p.final;
      request.progress(out);
    };
  }
  try {
    report.result = core::solveRearrangement(*oracle, *method, options);
  } catch (const core::ModelError& e) {
    // The method refuses the instance (e.g. exhaustive search beyond its size limit).
    throw core::InputError(kWhat, "method", e.what(), request.method);
  }
  report.solution = core::toSolution(*oracle, report.result);
  if (report.result.has_plan) {
    report.check = check::checkSolution(problem, report.solution);
    report.checked = true;
  }
  if (request.bound) certify(*oracle, request, t0, report);
  return report;
}

MpsExport exportRearrangementMps(const core::Problem& problem, const std::string& planner,
                                 core::PlanSpace space, const std::string& path) {
  const std::unique_ptr<core::MotionOracle> oracle = makeOracle(problem, planner);
  core::MotionCosts costs(*oracle, core::CostMode::kPlanned);
  const core::RearrangementMilp m =
      core::buildRearrangementMilp(costs, space, core::SubtourFormulation::kCompactMtz);
  MpsExport e;
  if (!m.infeasible.empty()) {
    e.message = m.infeasible;
    return e;
  }
  milp::writeMps(m.model, path, {.format = milp::MpsFormat::kFree});
  e.written = true;
  e.rows = m.model.numRows();
  e.columns = m.model.numCols();
  return e;
}

std::vector<std::string> defaultCompareMethods(const core::Problem& problem) {
  std::vector<std::string> methods = {"tom", "lazy-tom"};
  if (problem.numObjects() <= kCompareExhaustiveMaxObjects) {
    methods.insert(methods.end(), {"exhaustive", "lazy-exhaustive"});
  }
  methods.insert(methods.end(), {"random", "lazy-random", "single"});
  return methods;
}

CompareReport compare(const core::Problem& problem, const CompareRequest& request) {
  constexpr const char* what = "duet::compare";
  validateTimeLimit(request.time_limit_s, what);
  const std::vector<std::string> names =
      request.methods.empty() ? defaultCompareMethods(problem) : request.methods;
  // Every name is checked before anything runs.
  std::vector<SolveRequest> solves;
  for (const std::string& name : names) {
    SolveRequest s;
    s.method = name;
    if (name.rfind("lazy-", 0) == 0) {
      s.method = name.substr(5);
      s.evaluation = core::Evaluation::kLazy;
    }
    if (findMethod(s.method) == nullptr) {
      throw core::InputError(what, "methods",
                             "unknown method (expected " + methodChoices() + ", optionally prefixed lazy-)",
                             name);
    }
    s.space = request.space;
    s.time_limit_s = request.time_limit_s;
    s.seed = request.seed;
    s.planner = request.planner;
    s.planner_settings = request.planner_settings;
    s.tour = request.tour;
    s.paper_tom = request.paper_tom;
    s.termination = request.termination;
    s.progress_interval_s = request.progress_interval_s;
    solves.push_back(std::move(s));
  }
  CompareReport report;
  report.planner = effectivePlanner(problem, request.planner);
  for (std::size_t k = 0; k < solves.size(); ++k) {
    CompareRow row;
    row.method = names[k];
    if (report.interrupted) {
      row.status = duet::toString(core::SolveStatus::kInterrupted);
      row.note = "not run";
      report.rows.push_back(row);
      continue;
    }
    SolveRequest& s = solves[k];
    if (request.progress) {
      s.progress = [&request, k, count = static_cast<int>(solves.size())](const Progress& p) {
        Progress q = p;
        q.method_index = static_cast<int>(k);
        q.method_count = count;
        request.progress(q);
      };
    }
    SolveReport run;
    try {
      run = solve(problem, s);
    } catch (const core::InputError& e) {
      // The method refuses this instance: a row saying so, not an abort.
      row.status = "skipped";
      row.note = e.reason();
      report.rows.push_back(row);
      continue;
    } catch (const duet::InputError&) {
      throw;  // bad input of another kind: the whole comparison is refused, as before
    } catch (const std::exception& e) {
      // An internal error of this method: reported as such; the other methods still run.
      row.status = "error";
      row.note = e.what();
      report.rows.push_back(row);
      continue;
    }
    report.rows.push_back(compareRow(names[k], run));
    if (run.result.status == core::SolveStatus::kInterrupted || request.termination.interrupted())
      report.interrupted = true;
  }
  rankCompareRows(report);
  return report;
}

CompareRow compareRow(const std::string& method, const SolveReport& run) {
  CompareRow row;
  row.method = method;
  const core::SolveResult& r = run.result;
  row.status = duet::toString(r.status);
  row.has_plan = r.has_plan;
  if (r.has_plan) {
    row.cost = r.cost;
    if (!run.checked) {
      row.check = "INVALID [not checked]";
    } else if (!run.check.valid()) {
      row.check = "INVALID [" + run.check.violations.front().rule + "]";
    } else {
      row.check = "ok";
    }
    if (row.check != "ok") {
      row.status = "invalid";
      row.note = run.checked && !run.check.violations.empty() ? run.check.violations.front().message
                                                              : "the plan was not checked";
    }
  }
  if (r.status != core::SolveStatus::kSolved && row.note.empty()) row.note = r.message;
  row.queries = r.planner_queries;
  row.time_s = r.time_s;
  row.combinatorial_s = r.combinatorialTime();
  row.planning_s = r.planning_time_s;
  return row;
}

void rankCompareRows(CompareReport& report) {
  double best = INFINITY;
  report.invalid = 0;
  report.errors = 0;
  for (const CompareRow& row : report.rows) {
    if (row.validPlan()) best = std::min(best, row.cost);
    if (row.status == "invalid") ++report.invalid;
    if (row.status == "error") ++report.errors;
  }
  report.best_cost = std::isfinite(best) ? best : std::numeric_limits<double>::quiet_NaN();
  for (CompareRow& row : report.rows) {
    row.ratio = std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(best) && row.validPlan()) row.ratio = best > 0.0 ? row.cost / best : 1.0;
  }
}

}  // namespace duet
