// libFuzzer target: the problem reader with its full validation, as scene::readProblemFile
// runs it (core::parseProblem, then scene::validateProblemGeometry). A valid problem is
// also written back and must parse to the same canonical text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "duet/base/error.h"
#include "duet/core/io.h"
#include "duet/scene/problem_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const duet::core::Problem problem = duet::core::parseProblem(text, "<fuzz>");
    duet::scene::validateProblemGeometry(problem, "<fuzz>");
    const std::string canonical = duet::core::formatProblem(problem);
    if (duet::core::formatProblem(duet::core::parseProblem(canonical, "<canonical>")) != canonical) {
      std::abort();  // the canonical form does not read back to itself
    }
  } catch (const duet::InputError&) {
  }
  return 0;
}
