#include "duet/facade/io.h"

#include <string>

#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/scene/kuka_scene.h"
#include "duet/scene/picker_reachability.h"
#include "duet/scene/problem_validation.h"

namespace duet {
namespace {

// A generator's ModelError is the caller's bad option (or an overcrowded instance).
template <typename Generate>
core::Problem generateOrReport(const char* what, const char* prefix, Generate generate) {
  core::Problem problem;
  try {
    problem = generate();
  } catch (const core::ModelError& e) {
    std::string reason = e.what();
    if (reason.rfind(prefix, 0) == 0) reason = reason.substr(std::string(prefix).size());
    throw core::InputError(what, "", reason);
  }
  // Self-test: what is generated must read back (monotone, reachable, clear of obstacles).
  scene::validateProblemGeometry(core::parseProblem(core::formatProblem(problem), "<generated>"),
                                 "<generated>");
  return problem;
}

}  // namespace

core::Problem readProblem(const std::filesystem::path& path) { return scene::readProblemFile(path); }

core::Problem validateProblem(const core::Problem& problem, const std::string& name) {
  core::Problem parsed = core::parseProblem(core::formatProblem(problem), name);
  scene::validateProblemGeometry(parsed, name);
  return parsed;
}

core::Solution readSolution(const std::filesystem::path& path, const core::Problem& problem) {
  return core::readSolutionFile(path, problem);
}

void writeSolution(const std::filesystem::path& path, const core::Solution& solution,
                   const core::Problem& problem) {
  core::writeFileAtomic(path, core::formatSolution(solution, problem));
}

void writeProblem(const std::filesystem::path& path, const core::Problem& problem) {
  core::writeFileAtomic(path, core::formatProblem(problem));
}

check::CheckReport checkSolution(const core::Problem& problem, const core::Solution& solution) {
  return check::checkSolution(problem, solution);
}

core::Problem generatePicker(const core::PickerGeneratorOptions& options) {
  core::PickerGeneratorOptions gen = options;
  if (!gen.pose_reachable) gen.pose_reachable = scene::pickerReachabilityHook();
  return generateOrReport("generate picker", "generatePicker: ", [&] { return core::generatePicker(gen); });
}

core::Problem generateKuka(const core::KukaGeneratorOptions& options) {
  core::KukaGeneratorOptions gen = options;
  if (!gen.home_tool_point) gen.home_tool_point = scene::homeToolPoint;
  if (!gen.pose_reachable) gen.pose_reachable = scene::kukaReachabilityHook();
  return generateOrReport("generate kuka", "generateKuka: ", [&] { return core::generateKuka(gen); });
}

}  // namespace duet
