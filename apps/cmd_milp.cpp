// duet milp FILE.mps: solve a mixed-integer (or linear) programme with duet's
// branch-and-cut (milp/include/duet/milp/mip_solver.h).
// Exit 0 when the run ended normally (any status, including infeasible and
// time limit: the status is the answer), 130 when it was interrupted (Ctrl-C:
// status "interrupted", no --write-solution file), 2 for an unreadable file.
// The search ends at --time-limit or at the first Ctrl-C (duet::Termination
// with duet::interruptFlag()).
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "duet/base/termination.h"
#include "duet/core/io.h"
#include "duet/milp/mip_solver.h"
#include "duet/milp/mps.h"

namespace duet::app {
namespace {

struct MilpCommandOptions {
  std::string file;
  double time_limit_s = 1e30;
  double gap = 1e-6;
  std::string solution_file;
  bool json = false;
  std::int64_t node_limit = std::numeric_limits<std::int64_t>::max();
  bool most_fractional = false;
  bool no_cuts = false;
  bool no_presolve = false;
  bool no_rens = false;
  bool probing = false;
  int rins_frequency = milp::MipSolver::Options{}.rins_frequency;
  int diving_frequency = milp::MipSolver::Options{}.diving_frequency;
  bool lp_keep_etas = false;
};

/// JSON cannot hold infinities: they become null.
nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

int runMilp(const MilpCommandOptions& o) {
  duet::installInterruptHandler();
  milp::MpsReadOptions ro;
  ro.on_warning = [](const std::string& w) { spdlog::warn("{}", w); };
  const milp::LpModel model = milp::readMps(o.file, ro);
  milp::MipSolver::Options opt;
  opt.time_limit_s = o.time_limit_s;
  opt.termination = duet::Termination::after(o.time_limit_s, &duet::interruptFlag());
  opt.relative_gap = o.gap;
  opt.node_limit = o.node_limit;
  if (o.most_fractional) opt.branching = milp::BranchingRule::kMostFractional;
  if (o.no_cuts) {
    opt.gomory_cuts = false;
    opt.knapsack_cover_cuts = false;
  }
  opt.presolve = !o.no_presolve;
  opt.rens = !o.no_rens;
  opt.probing = o.probing;
  opt.rins_frequency = o.rins_frequency;
  opt.diving_frequency = o.diving_frequency;
  opt.lp.keep_factor_updates = o.lp_keep_etas;
  // The progress table goes to stderr unless --quiet (stdout stays for the answer / JSON).
  if (spdlog::should_log(spdlog::level::warn))
    opt.log = [](std::string_view line) { fmt::print(stderr, "{}\n", line); };
  milp::MipSolver solver(opt);
  const milp::MipResult r = solver.solve(model);
  const bool interrupted = r.status == milp::MipStatus::kInterrupted;
  const int exit_code = interrupted ? kExitInterrupted : kExitOk;

  if (!o.solution_file.empty() && !interrupted) {
    std::string text = fmt::format("# duet milp solution of {}\nstatus {}\nobjective {}\ncolumns {}\n",
                                   o.file, duet::toString(r.status),
                                   r.has_solution ? fmt::format("{:.17g}", r.objective) : std::string("none"),
                                   r.has_solution ? model.numCols() : 0);
    if (r.has_solution)
      for (int j = 0; j < model.numCols(); ++j) text += fmt::format("{} {:.17g}\n", model.colName(j), r.x[j]);
    core::writeFileAtomic(o.solution_file, text);
  }
  if (o.json) {
    nlohmann::ordered_json out;
    out["file"] = o.file;
    out["status"] = std::string(duet::toString(r.status));
    out["objective"] = r.has_solution ? number(r.objective) : nlohmann::ordered_json();
    out["bound"] = number(r.bound);
    out["gap"] = number(r.gap);
    out["nodes"] = r.nodes;
    out["lp_iterations"] = r.lp_iterations;
    out["cuts"] = r.cuts_added;
    out["time_s"] = r.time_s;
    fmt::print("{}\n", out.dump());
    return exit_code;
  }
  fmt::print("status    {}\nobjective {}\nbound     {}\ngap       {}\nnodes     {}\ntime_s    {:.3f}\n",
             duet::toString(r.status),
             r.has_solution ? fmt::format("{:.12g}", r.objective) : std::string("-"),
             fmt::format("{:.12g}", r.bound),
             std::isfinite(r.gap) ? fmt::format("{:.3g}%", 100 * r.gap) : "-", r.nodes, r.time_s);
  return exit_code;
}

}  // namespace

void addMilpCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<MilpCommandOptions>();
  CLI::App* sub = app.add_subcommand("milp", "Solve an MPS model (MILP or LP) by branch-and-cut");
  sub->add_option("file", opts->file, "Model file (fixed or free MPS)")->required();
  sub->add_option("--time-limit", opts->time_limit_s, "Wall-clock limit, seconds")
      ->check(timeLimitValidator());
  sub->add_option("--gap", opts->gap, "Relative gap at which to stop (default 1e-6)")
      ->check(finiteNumberValidator(false));
  sub->add_option("--node-limit", opts->node_limit, "Node limit")->check(CLI::NonNegativeNumber);
  sub->add_option("--write-solution", opts->solution_file,
                  "Write status, objective and column values to this file");
  sub->add_flag("--json", opts->json,
                "Print one JSON object {status, objective, bound, gap, nodes, time_s, ...}");
  sub->add_flag("--most-fractional", opts->most_fractional,
                "Branch on the most fractional column (default: reliability)");
  sub->add_flag("--no-cuts", opts->no_cuts, "No Gomory or cover cuts");
  sub->add_flag("--no-presolve", opts->no_presolve, "Skip the MIP presolve");
  sub->add_flag("--no-rens", opts->no_rens, "No RENS sub-MIP at the root");
  sub->add_flag("--probing", opts->probing,
                "Probing on the binaries at the root: fixings and implied bound cuts (off by default)");
  sub->add_option("--rins-frequency", opts->rins_frequency,
                  fmt::format("RINS sub-MIP every N nodes, -1: never (default {})", opts->rins_frequency));
  sub->add_option(
      "--diving-frequency", opts->diving_frequency,
      fmt::format("A dive every N nodes, 0: root only, -1: never (default {})", opts->diving_frequency));
  sub->add_flag("--lp-keep-etas", opts->lp_keep_etas,
                "The LP keeps its LU with eta updates across node LPs and in its final check while a "
                "residual check passes (default: it refactorises an LU that has etas)");
  commands.add(sub, [opts] { return runMilp(*opts); });
}

}  // namespace duet::app
