// duet generate picker: random monotone picker instances (core/picker_generator.h),
// identical for the same options on every machine. Writes to stdout or --out.
// Poses are kept reachable from the arms' homes in the free space of the arm disc
// (planners/picker_reachability.h, passed to core as the pose_reachable hook).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "commands.h"
#include "duet/check/problem_validation.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/core/picker_generator.h"
#include "duet/planners/picker_reachability.h"

namespace duet::app {
namespace {

struct GeneratePickerCommandOptions {
  core::PickerGeneratorOptions gen;
  std::vector<double> table{1.0, 1.0};
  std::string out;
};

int runGeneratePicker(const GeneratePickerCommandOptions& o) {
  core::PickerGeneratorOptions gen = o.gen;
  gen.table_width = o.table[0];
  gen.table_height = o.table[1];
  // Every pose must be connected to the homes of the arms that reach it (planners/picker_reachability.h).
  gen.pose_reachable = planners::pickerReachabilityHook();
  core::Problem problem;
  try {
    problem = core::generatePicker(gen);
  } catch (const core::ModelError& e) {
    std::string what = e.what();
    if (what.rfind("generatePicker: ", 0) == 0) what = what.substr(16);
    throw core::InputError("generate picker", "", what);
  }
  const std::string text = core::formatProblem(problem);
  // Self-test: what we write must read back (monotone, reachable, clear of obstacles).
  check::validateProblemGeometry(core::parseProblem(text, "<generated>"), "<generated>");
  if (o.out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    core::writeFileAtomic(o.out, text);
    spdlog::info("wrote {} objects to {}", problem.numObjects(), o.out);
  }
  return kExitOk;
}

}  // namespace

void addGenerateCommand(CLI::App& app, Commands& commands) {
  CLI::App* gen = app.add_subcommand("generate", "Generate random problem instances");
  gen->require_subcommand(1);
  auto opts = std::make_shared<GeneratePickerCommandOptions>();
  CLI::App* sub = gen->add_subcommand("picker", "Random monotone picker instance (paper Section VIII-A)");
  auto& g = opts->gen;
  sub->add_option("--objects,-n", g.objects, "Number of objects")->required()->check(CLI::NonNegativeNumber);
  sub->add_option("--seed,-s", g.seed, "Random seed (64-bit)")->required();
  sub->add_option("--radius", g.arm_radius, "Arm disc radius, metres")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--object-radius", g.object_radius, "Object footprint radius, metres")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--obstacles", g.obstacles, "Number of random polygonal obstacles (convex and non-convex)")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--table", opts->table, "Table width and height, metres")->expected(2)->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--per-unit", g.per_unit, "Cost per metre of arm motion")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--pick-drop", g.pick_drop, "Cost of one pick-and-drop")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_flag("--split-reach", g.split_reach, "Left arm reaches x <= 0.65 W, right arm x >= 0.35 W");
  sub->add_option("--out,-o", opts->out, "Output file (written atomically); default stdout");
  commands.add(sub, [opts] { return runGeneratePicker(*opts); });
}

}  // namespace duet::app
