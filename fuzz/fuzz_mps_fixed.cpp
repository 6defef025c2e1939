// libFuzzer target: the fixed-format MPS reader (milp/mps.h) and the writer on what it read.
#include "fuzz_mps_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return duet::fuzz::fuzzMps(data, size, duet::milp::MpsFormat::kFixed);
}
