// Shared body of the MPS fuzz targets: readMpsString must either return a model or
// throw duet::InputError (ParseError / ModelError); anything else (another exception,
// a crash, a sanitizer report, a hang, unbounded memory) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "duet/base/error.h"
#include "duet/milp/mps.h"

namespace duet::fuzz {

inline int fuzzMps(const std::uint8_t* data, std::size_t size, milp::MpsFormat format) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  milp::MpsReadOptions options;
  options.format = format;
  options.on_warning = [](const std::string&) {};
  try {
    const milp::LpModel model = milp::readMpsString(text, options, "<fuzz>");
    // Writing the model back must succeed or throw an input error too.
    try {
      (void)milp::writeMpsString(model);
    } catch (const duet::InputError&) {
    }
  } catch (const duet::InputError&) {
  }
  return 0;
}

}  // namespace duet::fuzz
