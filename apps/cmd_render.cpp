// duet render PROBLEM SOLUTION --svg F --html F: pictures of a picker or Kuka plan
// (duet/facade/render.h). Reads both files as duet check does, writes each requested
// file atomically after both documents are made. Exit 0, or 2 for bad input (nothing
// written).
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "commands.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/duet.h"

namespace duet::app {
namespace {

struct RenderCommandOptions {
  std::string problem;
  std::string solution;
  std::string svg;
  std::string html;
  double width = 900.0;
  std::string title;
};

int runRender(const RenderCommandOptions& o) {
  if (o.svg.empty() && o.html.empty()) {
    throw core::InputError("render", "", "nothing to write: give --svg FILE and/or --html FILE");
  }
  const core::Problem problem = readProblem(o.problem);
  const core::Solution solution = readSolution(o.solution, problem);
  RenderOptions options;
  options.width_px = o.width;
  options.title = o.title.empty() ? o.solution : o.title;
  options.solution_file = o.solution;
  // Make both documents before writing either, so that an error leaves nothing behind.
  const std::string svg = o.svg.empty() ? std::string() : renderPlanSvg(problem, solution, options);
  const std::string html = o.html.empty() ? std::string() : renderPlanHtml(problem, solution, options);
  if (!o.svg.empty()) {
    core::writeFileAtomic(o.svg, svg);
    spdlog::info("wrote {} ({} operations)", o.svg, solution.operations.size());
  }
  if (!o.html.empty()) {
    core::writeFileAtomic(o.html, html);
    spdlog::info("wrote {}", o.html);
  }
  return kExitOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand("render",
                                     "Draw a plan: SVG picture (picker: table, obstacles and their grown "
                                     "outlines, starts, goals, each operation's paths numbered in order; "
                                     "kuka: top view) and/or a self-contained HTML animation (kuka: 3-D)");
  sub->add_option("problem", opts->problem, "Problem file (duet.problem/1, picker or kuka domain)")
      ->required();
  sub->add_option("solution", opts->solution, "Solution file (duet.solution/1, with paths)")->required();
  sub->add_option("--svg", opts->svg, "Write the SVG picture to this file (atomically)");
  sub->add_option("--html", opts->html,
                  "Write the HTML animation (SVG + player, no external assets) to this file");
  sub->add_option("--width", opts->width, "Picture width, pixels")
      ->capture_default_str()
      ->check(finiteNumberValidator(true));
  sub->add_option("--title", opts->title, "Title shown in the picture (default: the solution file name)");
  commands.add(sub, [opts] { return runRender(*opts); });
}

}  // namespace duet::app
