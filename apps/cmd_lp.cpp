// `duet lp FILE.mps`: solve an LP with duet's dual simplex (milp/lp_solve.h).
//
// Output: a short text summary on stdout, or with --json exactly one object
//   {"file", "status", "objective", "iterations", "time_s", "presolve",
//    "rows", "cols", "reduced_rows", "reduced_cols", "primal_infeasibility",
//    "dual_infeasibility"}
// Progress lines (iterations, objective, primal / dual infeasibility, time)
// go to stderr about every second on long solves, never under --json or
// --quiet. Exit code 0 when the LP is solved to optimality, 1 for any other
// solver outcome (infeasible, unbounded, limits, numerical trouble, interrupted
// by Ctrl-C: status "interrupted"); bad input (unreadable or malformed MPS,
// inconsistent bounds) exits 2. The solve ends at --time-limit or at the first
// Ctrl-C (duet::Termination with duet::interruptFlag()).
//
// --write-solution F writes, after the solve, a JSON file
//   {"format": "duet.lp-solution/1", "file", "status", "objective",
//    "columns": [{"name", "value", "reduced_cost", "basis"}],
//    "rows":    [{"name", "activity", "dual", "basis"}]}
// with the model's sign conventions (lp_solution.h: d = c - A^T y) and the
// basis status of each variable (basic, at_lower, at_upper, at_zero, fixed).
// It is not written when the solve was interrupted.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "duet/base/termination.h"
#include "duet/core/io.h"
#include "duet/milp/errors.h"
#include "duet/milp/lp_solve.h"
#include "duet/milp/mps.h"

namespace duet::app {
namespace {

struct LpCommandOptions {
  std::string file;
  double time_limit_s = std::numeric_limits<double>::infinity();  ///< seconds, all steps together
  std::string presolve = "on";
  std::string write_solution;
  bool json = false;
};

// JSON has no infinities; non-finite numbers are written as null.
nlohmann::ordered_json num(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;
}

int runLp(const LpCommandOptions& o, bool quiet) {
  duet::installInterruptHandler();
  milp::MpsReadOptions ropt;
  const bool progress = !quiet && !o.json;
  ropt.on_warning = [&](const std::string& w) {
    if (!quiet) std::fprintf(stderr, "duet: warning: %s\n", w.c_str());
  };
  const milp::LpModel model = milp::readMps(o.file, ropt);
  try {
    model.validate();
  } catch (const milp::ModelError& e) {
    throw milp::ParseError(fmt::format("{}: {}", o.file, e.what()));
  }

  milp::LpSolveOptions sopt;
  sopt.presolve = o.presolve == "on";
  if (std::isfinite(o.time_limit_s)) sopt.simplex.time_limit_s = o.time_limit_s;
  sopt.simplex.termination = duet::Termination::after(o.time_limit_s, &duet::interruptFlag());
  if (progress) {
    sopt.simplex.log = [header = true](const milp::LpProgress& p) mutable {
      if (header)
        std::fprintf(stderr, "%10s %22s %12s %12s %8s  %s\n", "iter", "objective", "primal_inf", "dual_inf",
                     "time_s", "phase");
      header = false;
      std::fprintf(stderr, "%10lld %22.12g %12.4g %12.4g %8.1f  %.*s\n", static_cast<long long>(p.iterations),
                   p.objective, p.primal_infeasibility, p.dual_infeasibility, p.time_s,
                   static_cast<int>(p.phase.size()), p.phase.data());
    };
  }
  const milp::LpSolveResult r = milp::solveLp(model, sopt);
  const auto& lp = r.lp;
  const bool optimal = lp.status == milp::LpStatus::kOptimal;
  const int reduced_rows = model.numRows() - r.presolve.rows_removed;
  const int reduced_cols = model.numCols() - r.presolve.cols_removed;

  const bool interrupted = lp.status == milp::LpStatus::kInterrupted;
  if (!o.write_solution.empty() && !interrupted) {
    nlohmann::ordered_json s;
    s["format"] = "duet.lp-solution/1";
    s["file"] = o.file;
    s["status"] = std::string(duet::toString(lp.status));
    s["objective"] = optimal ? num(lp.objective) : nlohmann::ordered_json(nullptr);
    const auto& sol = lp.solution;
    const bool have = static_cast<int>(sol.x.size()) == model.numCols();
    const bool have_basis = static_cast<int>(sol.basis.col_status.size()) == model.numCols();
    s["columns"] = nlohmann::ordered_json::array();
    s["rows"] = nlohmann::ordered_json::array();
    if (have) {
      for (int j = 0; j < model.numCols(); ++j) {
        nlohmann::ordered_json c;
        c["name"] = model.colName(j);
        c["value"] = num(sol.x[j]);
        c["reduced_cost"] = j < static_cast<int>(sol.col_dual.size()) ? num(sol.col_dual[j]) : nullptr;
        if (have_basis) c["basis"] = std::string(duet::toString(sol.basis.col_status[j]));
        s["columns"].push_back(std::move(c));
      }
      for (int i = 0; i < model.numRows(); ++i) {
        nlohmann::ordered_json row;
        row["name"] = model.rowName(i);
        row["activity"] = i < static_cast<int>(sol.row_activity.size()) ? num(sol.row_activity[i]) : nullptr;
        row["dual"] = i < static_cast<int>(sol.row_dual.size()) ? num(sol.row_dual[i]) : nullptr;
        if (have_basis) row["basis"] = std::string(duet::toString(sol.basis.row_status[i]));
        s["rows"].push_back(std::move(row));
      }
    }
    core::writeFileAtomic(o.write_solution, s.dump(1) + "\n");
  }

  if (o.json) {
    nlohmann::ordered_json out;
    out["file"] = o.file;
    out["status"] = std::string(duet::toString(lp.status));
    out["objective"] = optimal ? num(lp.objective) : nlohmann::ordered_json(nullptr);
    out["iterations"] = lp.iterations;
    out["time_s"] = lp.time_s;
    out["presolve"] = o.presolve;
    out["rows"] = model.numRows();
    out["cols"] = model.numCols();
    out["reduced_rows"] = reduced_rows;
    out["reduced_cols"] = reduced_cols;
    out["primal_infeasibility"] = num(lp.max_primal_infeasibility);
    out["dual_infeasibility"] = num(lp.max_dual_infeasibility);
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::printf("%s: %s", o.file.c_str(), std::string(duet::toString(lp.status)).c_str());
    if (optimal) std::printf(", objective %.12g", lp.objective);
    std::printf("\n  %lld iterations, %.3f s; %d rows, %d columns", static_cast<long long>(lp.iterations),
                lp.time_s, model.numRows(), model.numCols());
    if (sopt.presolve) std::printf(" (after presolve %d rows, %d columns)", reduced_rows, reduced_cols);
    std::printf("\n");
  }
  if (interrupted) return kExitInterrupted;
  return optimal ? kExitOk : kExitNegative;
}

}  // namespace

void addLpCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<LpCommandOptions>();
  CLI::App* sub =
      app.add_subcommand("lp", "Solve a linear program given as an MPS file (fixed or free format)");
  sub->add_option("file", opts->file, "MPS file")->required();
  sub->add_option("--time-limit", opts->time_limit_s,
                  "Wall-clock limit in seconds (presolve and simplex together)")
      ->check(timeLimitValidator());
  sub->add_option("--presolve", opts->presolve, "Presolve before the simplex: on or off (default on)")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_option("--write-solution", opts->write_solution,
                  "Write primal values, duals, reduced costs and basis as JSON (duet.lp-solution/1)");
  sub->add_flag("--json", opts->json, "Print one JSON object {status, objective, iterations, time_s, ...}");
  sub->footer(
      "Exit code: 0 optimal, 1 infeasible / unbounded / limit reached / numerical error, 2 bad input, 130 "
      "interrupted (Ctrl-C; nothing written).");
  CLI::App* root = &app;
  commands.add(sub, [opts, root] {
    const auto* q = root->get_option_no_throw("--quiet");
    return runLp(*opts, q != nullptr && q->count() > 0);
  });
}

}  // namespace duet::app
