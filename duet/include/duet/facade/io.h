// duet — files, the plan checker and the instance generators behind one header.
//
// Readers validate: readProblem runs the schema / semantic checks of core/io.h and the
// geometric checks (objects clear of obstacles, Kuka homes at the kinematics' tool
// point); readSolution checks the solution against its problem's objects. Both throw
// core::InputError naming the file, the JSON pointer and the value. Writers are atomic
// (a temporary file renamed over the target): a reader never sees half a file.
#pragma once

#include <filesystem>
#include <string>

#include "duet/check/plan_checker.h"
#include "duet/core/kuka_generator.h"
#include "duet/core/model.h"
#include "duet/core/picker_generator.h"
#include "duet/core/solution.h"

namespace duet {

/// A problem file (duet.problem/1), fully validated.
core::Problem readProblem(const std::filesystem::path& path);
/// A solution file (duet.solution/1) of `problem`.
core::Solution readSolution(const std::filesystem::path& path, const core::Problem& problem);
/// Write `solution` (with its paths) atomically.
void writeSolution(const std::filesystem::path& path, const core::Solution& solution,
                   const core::Problem& problem);
/// Write `problem` atomically.
void writeProblem(const std::filesystem::path& path, const core::Problem& problem);

/// `problem` (built in code) validated as readProblem validates a file: the canonical
/// text of the problem (core::formatProblem) parsed back and checked geometrically.
/// Returns the parsed problem (what readProblem of a file holding it would return);
/// throws core::InputError naming `name` and the JSON pointer of the bad field.
core::Problem validateProblem(const core::Problem& problem, const std::string& name = "<problem>");

/// Is `solution` a valid plan for `problem`? The independent checker (`duet check`).
/// (Named checkSolution: `duet::check` is the checker's namespace.)
check::CheckReport checkSolution(const core::Problem& problem, const core::Solution& solution);

/// core::generatePicker with, when options.pose_reachable is empty, the picker
/// reachability hook (every pose connected to the homes of the arms that reach it in
/// the free space of the arm disc). The result reads back through every validation.
/// Throws core::InputError for bad options or an overcrowded instance.
core::Problem generatePicker(const core::PickerGeneratorOptions& options);
/// core::generateKuka with, when empty, the Kuka scene's home tool point and grasp
/// reachability hooks. Same guarantees and errors as generatePicker.
core::Problem generateKuka(const core::KukaGeneratorOptions& options);

}  // namespace duet
