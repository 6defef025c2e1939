// duet generate picker|kuka: random monotone instances (duet::generatePicker /
// duet::generateKuka of duet/facade/io.h over core's generators), identical for the
// same options on every machine. Writes to stdout or --out. Picker poses are kept
// reachable from the arms' homes in the free space of the arm disc; Kuka poses have a
// collision-free top-down grasp for both arms.
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "commands.h"
#include "duet/core/io.h"
#include "duet/duet.h"

namespace duet::app {
namespace {

struct GeneratePickerCommandOptions {
  core::PickerGeneratorOptions gen;
  std::vector<double> table{1.0, 1.0};
  std::string out;
};

// Writes the generated problem (already read back with every validation) to stdout or `out`.
int writeGenerated(const core::Problem& problem, const std::string& out) {
  if (out.empty()) {
    const std::string text = core::formatProblem(problem);
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    writeProblem(out, problem);
    spdlog::info("wrote {} objects to {}", problem.numObjects(), out);
  }
  return kExitOk;
}

struct GenerateKukaCommandOptions {
  core::KukaGeneratorOptions gen;
  std::vector<double> size{0.05, 0.05, 0.10};
  std::vector<double> reach{0.40, 0.70};
  std::string out;
};

int runGenerateKuka(const GenerateKukaCommandOptions& o) {
  core::KukaGeneratorOptions gen = o.gen;
  gen.object_size = {o.size[0], o.size[1], o.size[2]};
  gen.reach_inner = o.reach[0];
  gen.reach_outer = o.reach[1];
  return writeGenerated(duet::generateKuka(gen), o.out);
}

int runGeneratePicker(const GeneratePickerCommandOptions& o) {
  core::PickerGeneratorOptions gen = o.gen;
  gen.table_width = o.table[0];
  gen.table_height = o.table[1];
  return writeGenerated(duet::generatePicker(gen), o.out);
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
  sub->add_option("--radius", g.arm_radius, "Arm disc radius, metres")
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  sub->add_option("--object-radius", g.object_radius, "Object footprint radius, metres")
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  sub->add_option("--obstacles", g.obstacles, "Number of random polygonal obstacles (convex and non-convex)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--table", opts->table, "Table width and height, metres")
      ->expected(2)
      ->capture_default_str()
      ->check(finiteNumberValidator(true));
  sub->add_option("--per-unit", g.per_unit, "Cost per metre of arm motion")
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  sub->add_option("--pick-drop", g.pick_drop, "Cost of one pick-and-drop")
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  sub->add_flag("--split-reach", g.split_reach, "Left arm reaches x <= 0.65 W, right arm x >= 0.35 W");
  sub->add_option("--out,-o", opts->out, "Output file (written atomically); default stdout");
  commands.add(sub, [opts] { return runGeneratePicker(*opts); });

  auto kopts = std::make_shared<GenerateKukaCommandOptions>();
  CLI::App* kuka =
      gen->add_subcommand("kuka", "Random monotone instance for two KUKA iiwa arms (paper Section VIII-B)");
  auto& k = kopts->gen;
  kuka->add_option("--objects,-n", k.objects, "Number of objects")->required()->check(CLI::NonNegativeNumber);
  kuka->add_option("--seed,-s", k.seed, "Random seed (64-bit)")->required();
  kuka->add_option("--blocks", k.blocks, "Number of random cuboid obstacles between the arms")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  kuka->add_option("--size", kopts->size, "Object extents sx sy sz, metres")
      ->expected(3)
      ->capture_default_str()
      ->check(finiteNumberValidator(true));
  kuka->add_option("--base-distance", k.base_distance, "Distance between the two arm bases, metres")
      ->capture_default_str()
      ->check(finiteNumberValidator(true));
  kuka->add_option("--reach", kopts->reach,
                   "Top-down reach annulus about each base: inner and outer radius, metres")
      ->expected(2)
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  kuka->add_option("--per-unit", k.per_unit, "Cost per radian of joint-space motion")
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  kuka->add_option("--pick-drop", k.pick_drop, "Cost of one pick-and-drop")
      ->capture_default_str()
      ->check(finiteNumberValidator(false));
  kuka->add_option("--max-attempts", k.max_attempts,
                   "Rejection-sampling attempts per pose or block before giving up")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  kuka->add_option("--layout", k.layout,
                   "shared: starts and goals where both arms reach; reachability: starts on two side tables "
                   "each reached by one arm, goals on the middle table (paper Fig. 10)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, core::KukaLayout>{{"shared", core::KukaLayout::kShared},
                                                  {"reachability", core::KukaLayout::kReachability}},
          CLI::ignore_case))
      ->option_text("shared|reachability (default shared)");
  kuka->add_option("--out,-o", kopts->out, "Output file (written atomically); default stdout");
  commands.add(kuka, [kopts] { return runGenerateKuka(*kopts); });
}

}  // namespace duet::app
