// duet's Python module: solve, compare, check and the registry (facade/solve.h,
// facade/registry.h).
#include <cmath>
#include <limits>

#include "bindings.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"

namespace duet::python {

py::list planTransfers(const core::Plan& plan);  // model.cpp

namespace {

core::PlanSpace toSpace(const std::string& name) {
  const auto s = duet::parseEnum<core::PlanSpace>(name);
  if (!s) throw core::InputError("solve", "", "space must be paired or general", name);
  return *s;
}

core::TourMethod toTour(const std::string& name) {
  const auto t = duet::parseEnum<core::TourMethod>(name);
  if (!t) throw core::InputError("solve", "", "tour must be auto, exact or heuristic", name);
  return *t;
}

double toTimeLimit(std::optional<double> seconds) {
  return seconds ? *seconds : std::numeric_limits<double>::infinity();
}

// A problem argument: a Problem (validated like a file) or a path to a problem file.
core::Problem toProblem(const py::handle& h) {
  if (py::isinstance<core::Problem>(h)) return duet::validateProblem(h.cast<const core::Problem&>());
  return duet::readProblem(toFsPath(h));
}

}  // namespace

void bindSolve(py::module_& m) {
  py::class_<SolveReport>(
      m, "SolveResult",
      "What solve() returns: the method's outcome, the plan, the solution with its paths, and "
      "the plan checker's verdict.")
      .def_property_readonly(
          "status", [](const SolveReport& r) { return statusName(r.result.status); },
          "solved, no_plan, time_limit, infeasible or interrupted")
      .def_property_readonly("has_plan", [](const SolveReport& r) { return r.result.has_plan; })
      .def_property_readonly(
          "cost", [](const SolveReport& r) { return floatOrNone(r.result.has_plan, r.result.cost); },
          "Eq. 4 cost of the plan (None without one)")
      .def_property_readonly("method", [](const SolveReport& r) { return r.result.method; })
      .def_property_readonly(
          "evaluation", [](const SolveReport& r) { return std::string(duet::toString(r.result.evaluation)); })
      .def_property_readonly("space",
                             [](const SolveReport& r) { return std::string(duet::toString(r.result.space)); })
      .def_property_readonly("planner", [](const SolveReport& r) { return r.planner; })
      .def_property_readonly(
          "queries", [](const SolveReport& r) { return r.result.planner_queries; },
          "distinct motion-planner queries")
      .def_property_readonly("failed_queries", [](const SolveReport& r) { return r.result.failed_queries; })
      .def_property_readonly("rounds", [](const SolveReport& r) { return r.result.rounds; })
      .def_property_readonly("time_s", [](const SolveReport& r) { return r.result.time_s; })
      .def_property_readonly("planning_time_s", [](const SolveReport& r) { return r.result.planning_time_s; })
      .def_property_readonly("combinatorial_time_s",
                             [](const SolveReport& r) { return r.result.combinatorialTime(); })
      .def_property_readonly("tour_optimal", [](const SolveReport& r) { return r.result.tour_optimal; })
      .def_property_readonly("tour_method", [](const SolveReport& r) { return r.result.tour_method; })
      .def_property_readonly(
          "bound", [](const SolveReport& r) { return floatOrNone(!std::isnan(r.bound), r.bound); },
          "With solve(..., bound=True): a lower bound on the optimum of the space (None: none)")
      .def_property_readonly(
          "gap", [](const SolveReport& r) { return floatOrNone(!std::isnan(r.gap), r.gap); },
          "With solve(..., bound=True): the certified gap (cost - bound) / bound (None: none)")
      .def_property_readonly("message", [](const SolveReport& r) { return r.result.message; })
      .def_property_readonly(
          "transfers", [](const SolveReport& r) { return planTransfers(r.result.plan); },
          "The plan: one (left object, right object) per transfer (indices, None for an idle arm).")
      .def_readonly("solution", &SolveReport::solution, "The solution (operations with their paths).")
      .def_readonly("check", &SolveReport::check,
                    "The plan checker's verdict (run whenever there is a plan).")
      .def_readonly("checked", &SolveReport::checked)
      .def_property_readonly(
          "valid", [](const SolveReport& r) { return r.checked && r.check.valid(); },
          "There is a plan and the checker accepts it.")
      .def("__repr__", [](const SolveReport& r) {
        std::string s = "SolveResult(" + r.result.method + ", " + statusName(r.result.status);
        if (r.result.has_plan) s += ", cost " + std::to_string(r.result.cost);
        return s + ")";
      });

  m.def(
      "solve",
      [](py::handle problem_arg, const std::string& method, bool lazy, const std::string& space,
         const std::string& planner, std::optional<double> time_limit, std::uint64_t seed,
         const std::string& tour, bool bound, std::optional<double> query_time,
         std::optional<long> query_iterations, const std::string& drrt_mode, bool paper_tom) {
        const core::Problem problem = toProblem(problem_arg);
        SolveRequest request;
        if (query_time) {
          if (!(*query_time > 0) || !std::isfinite(*query_time))
            throw core::InputError("solve", "", "query_time must be a positive number of seconds", "");
          request.planner_settings.query_time_s = *query_time;
        }
        if (query_iterations) {
          if (*query_iterations <= 0)
            throw core::InputError("solve", "", "query_iterations must be a positive number", "");
          request.planner_settings.query_iterations = *query_iterations;
        }
        request.planner_settings.drrt_mode = drrt_mode;
        request.method = method;
        request.evaluation = lazy ? core::Evaluation::kLazy : core::Evaluation::kEager;
        request.space = toSpace(space);
        request.planner = planner;
        request.time_limit_s = toTimeLimit(time_limit);
        request.seed = seed;
        request.tour = toTour(tour);
        request.bound = bound;
        request.paper_tom = paper_tom;
        return runInterruptible<SolveReport>([&](const Termination& term) {
          request.termination = term;
          return duet::solve(problem, request);
        });
      },
      py::arg("problem"), py::arg("method") = "tom", py::kw_only(), py::arg("lazy") = false,
      py::arg("space") = "general", py::arg("planner") = "auto", py::arg("time_limit") = 300.0,
      py::arg("seed") = 1, py::arg("tour") = "auto", py::arg("bound") = false,
      py::arg("query_time") = std::nullopt, py::arg("query_iterations") = std::nullopt,
      py::arg("drrt_mode") = "", py::arg("paper_tom") = false,
      "Plan `problem` (a Problem or a file path) with one task-level method (`duet solve`). time_limit in "
      "seconds (None: none). query_time: dRRT*'s wall time per motion query (None: 3 s). "
      "query_iterations: dRRT*'s iterations per motion query instead (None: none; with it the result does "
      "not "
      "depend on the machine's load). drrt_mode: \"paper\" or \"sweep\" (\"\": the default, paper). "
      "paper_tom=True: TOM as in the paper (each matched pair keeps the matching's orientation). "
      "bound=True also "
      "certifies the plan (result.bound, result.gap). Ctrl-C stops the "
      "solve and raises KeyboardInterrupt (its .result the partial "
      "result).");

  py::class_<CompareRow>(m, "CompareRow",
                         "One method of compare(): status, cost, ratio to the best, times, check.")
      .def_readonly("method", &CompareRow::method)
      .def_readonly("status", &CompareRow::status)
      .def_readonly("has_plan", &CompareRow::has_plan)
      .def_property_readonly("cost", [](const CompareRow& r) { return floatOrNone(r.has_plan, r.cost); })
      .def_property_readonly(
          "ratio",
          [](const CompareRow& r) { return floatOrNone(r.has_plan && !std::isnan(r.ratio), r.ratio); })
      .def_readonly("queries", &CompareRow::queries)
      .def_readonly("time_s", &CompareRow::time_s)
      .def_readonly("combinatorial_time_s", &CompareRow::combinatorial_s)
      .def_readonly("planning_time_s", &CompareRow::planning_s)
      .def_readonly("check", &CompareRow::check)
      .def_readonly("note", &CompareRow::note)
      .def("__repr__", [](const CompareRow& r) {
        return "CompareRow(" + r.method + ", " + r.status +
               (r.has_plan ? ", cost " + std::to_string(r.cost) : "") + ")";
      });
  py::class_<CompareReport>(m, "CompareResult",
                            "What compare() returns: rows, best_cost, interrupted, planner.")
      .def_readonly("rows", &CompareReport::rows)
      .def_property_readonly(
          "best_cost",
          [](const CompareReport& r) { return floatOrNone(!std::isnan(r.best_cost), r.best_cost); })
      .def_readonly("interrupted", &CompareReport::interrupted)
      .def_readonly("planner", &CompareReport::planner)
      .def_readonly("invalid", &CompareReport::invalid, "Rows whose plan the checker rejected")
      .def_readonly("errors", &CompareReport::errors, "Rows whose method failed with an internal error")
      .def(
          "__getitem__",
          [](const CompareReport& r, const std::string& method) -> const CompareRow& {
            for (const CompareRow& row : r.rows)
              if (row.method == method) return row;
            throw py::key_error(method);
          },
          py::return_value_policy::reference_internal)
      .def(
          "__iter__", [](const CompareReport& r) { return py::make_iterator(r.rows.begin(), r.rows.end()); },
          py::keep_alive<0, 1>())
      .def("__len__", [](const CompareReport& r) { return r.rows.size(); });

  m.def(
      "compare",
      [](py::handle problem_arg, std::optional<std::vector<std::string>> methods, const std::string& space,
         const std::string& planner, std::optional<double> time_limit, std::uint64_t seed,
         const std::string& tour, bool paper_tom) {
        const core::Problem problem = toProblem(problem_arg);
        CompareRequest request;
        request.paper_tom = paper_tom;
        if (methods) request.methods = *methods;
        request.space = toSpace(space);
        request.planner = planner;
        request.time_limit_s = toTimeLimit(time_limit);
        request.seed = seed;
        request.tour = toTour(tour);
        return runInterruptible<CompareReport>([&](const Termination& term) {
          request.termination = term;
          return duet::compare(problem, request);
        });
      },
      py::arg("problem"), py::arg("methods") = py::none(), py::kw_only(), py::arg("space") = "general",
      py::arg("planner") = "auto", py::arg("time_limit") = 60.0, py::arg("seed") = 1,
      py::arg("tour") = "auto", py::arg("paper_tom") = false,
      "Run several methods (names, optionally 'lazy-'; None: the default list) side by side (`duet "
      "compare`). "
      "time_limit is per method.");

  m.def(
      "check",
      [](py::handle problem_arg, const core::Solution& solution) {
        const core::Problem problem = toProblem(problem_arg);
        // The solution may have been built or edited in Python: its structure is
        // validated as a file's would be before the checker sees it.
        const core::Solution parsed = core::parseSolution(core::formatSolution(solution, problem), problem);
        py::gil_scoped_release release;
        return duet::checkSolution(problem, parsed);
      },
      py::arg("problem"), py::arg("solution"),
      "The independent plan checker (`duet check`): a CheckReport with valid, violations and notes.");

  m.def(
      "methods",
      [] {
        py::list out;
        for (const MethodInfo& i : methodRegistry()) {
          py::dict d;
          d["name"] = std::string(i.name);
          d["summary"] = std::string(i.summary);
          d["exact"] = i.exact;
          out.append(d);
        }
        return out;
      },
      "The task-level methods: a dict per method (name, summary, exact).");
  m.def(
      "planners",
      [] {
        py::list out;
        for (const PlannerInfo& i : plannerRegistry()) {
          py::dict d;
          d["name"] = std::string(i.name);
          d["summary"] = std::string(i.summary);
          d["picker"] = i.picker;
          d["kuka"] = i.kuka;
          out.append(d);
        }
        return out;
      },
      "The motion planners: a dict per planner (name, summary, domains).");
}

}  // namespace duet::python
