// duet smooth PROBLEM SOLUTION --out S: re-time a synchronous plan so that each arm runs
// its own timeline (duet/facade/smooth.h; docs/smoothing.md). The paths and the Eq. 4
// cost stay; the duration shrinks. The schedule is checked by the independent checker
// before it is written.
// Exit 0 with a schedule written or printed, 2 bad input, 130 interrupted (nothing written).
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "duet/duet.h"

namespace duet::app {
namespace {

struct SmoothCommandOptions {
  std::string problem;
  std::string solution;
  std::string out;
  double time_limit_s = 60.0;
  bool no_refine = false;
  bool json = false;
};

int runSmooth(const SmoothCommandOptions& o) {
  const core::Problem problem = readProblem(o.problem);
  const core::Solution solution = readSolution(o.solution, problem);
  SmoothRequest request;
  request.time_limit_s = o.time_limit_s;
  request.termination = Termination::onCancel(&interruptFlag());
  request.refine = !o.no_refine;
  const SmoothReport r = smooth(problem, solution, request);
  requireValid(r.check, "the smoothed schedule");
  const bool interrupted = r.status == "interrupted";
  if (!o.out.empty() && !interrupted) {
    writeSolution(o.out, r.solution, problem);
    spdlog::info("wrote {}", o.out);
  }
  if (o.json) {
    fmt::print("{}\n", smoothingJson(r).dump());
  } else {
    fmt::print("smoothing: {}\n", r.status);
    fmt::print(
        "  duration {:.6f} s, synchronous {:.6f} s: {:.2f} % shorter (no schedule is below {:.6f} s)\n",
        r.duration, r.synchronous_duration, 100.0 * r.improvement(), r.lower_bound);
    fmt::print("  coordination diagram {:.6f} s in {:.3f} s; refinement {:.6f} s in {:.3f} s{}\n",
               r.diagram_duration, r.diagram_time_s, r.refined_duration, r.refine_time_s,
               r.refined_accepted ? " (accepted)" : "");
  }
  return interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace

void addSmoothCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<SmoothCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "smooth", "Re-time a plan so that each arm runs its own timeline (shorter duration, same cost)");
  sub->add_option("problem", opts->problem, "Problem file (duet.problem/1)")->required();
  sub->add_option("solution", opts->solution, "Solution file with a plan (duet.solution/1)")->required();
  sub->add_option("--out,-o", opts->out, "Write the solution with its schedule atomically to this file");
  sub->add_option("--time-limit", opts->time_limit_s,
                  "Wall-time limit, seconds (the best schedule so far is kept)")
      ->capture_default_str()
      ->check(timeLimitValidator());
  sub->add_flag("--no-refine", opts->no_refine, "Coordination diagram only, no Ipopt refinement");
  sub->add_flag("--json", opts->json, "Print one JSON object: status, durations, improvement, times");
  sub->footer("Exit code: 0 schedule made, 2 bad input, 130 interrupted (Ctrl-C; nothing written).");
  commands.add(sub, [opts] { return runSmooth(*opts); });
}

}  // namespace duet::app
