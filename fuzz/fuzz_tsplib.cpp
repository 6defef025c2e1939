// libFuzzer target: the TSPLIB problem and tour readers (milp/tsp/tsplib.h). Each must
// return or throw duet::InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "duet/base/error.h"
#include "duet/milp/tsp/tsplib.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::istringstream in(text);
    (void)duet::milp::tsp::parseTsplib(in, "<fuzz>");
  } catch (const duet::InputError&) {
  }
  try {
    std::istringstream in(text);
    (void)duet::milp::tsp::parseTsplibTour(in, "<fuzz>");
  } catch (const duet::InputError&) {
  }
  return 0;
}
