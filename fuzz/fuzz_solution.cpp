// libFuzzer target: the solution reader and the plan checker against one fixed problem
// (examples/picker-10-polygons.json, read once). parseSolution must return or throw
// duet::InputError, and the checker must return a report for whatever it accepted.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "duet/base/error.h"
#include "duet/check/plan_checker.h"
#include "duet/core/io.h"
#include "duet/scene/problem_validation.h"

namespace {
const duet::core::Problem& fuzzProblem() {
  static const duet::core::Problem problem = duet::scene::readProblemFile(DUET_FUZZ_PROBLEM);
  return problem;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const duet::core::Problem& problem = fuzzProblem();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const duet::core::Solution solution = duet::core::parseSolution(text, problem, "<fuzz>");
    (void)duet::check::checkSolution(problem, solution);
  } catch (const duet::InputError&) {
  }
  return 0;
}
