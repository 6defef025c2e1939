// duet tests — tests that need the shared benchmark data (Netlib, MIPLIB, TSPLIB under
// DUET_DATA_DIR, i.e. ../shared/data) must not pass without it.
//
// haveSharedData(path) is true when `path` exists. When it does not:
//   - under CI (environment CI=true) the test fails: CI must have the data;
//   - under ctest (the entries set DUET_TEST_SKIP_CODE, and SKIP_RETURN_CODE to the same
//     value) the process ends with that code, which ctest reports as "Skipped";
//   - run by hand (neither set) it warns and returns false, and the caller returns.
#pragma once

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace duet::testing {

inline bool haveSharedData(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) return true;
  const char* ci = std::getenv("CI");
  if (ci != nullptr && std::string(ci) == "true") {
    FAIL("shared data missing under CI: " << path.string());
  }
  if (const char* code = std::getenv("DUET_TEST_SKIP_CODE"); code != nullptr && *code != '\0') {
    std::fprintf(stderr, "skipped: %s not found (shared data absent)\n", path.string().c_str());
    std::fflush(nullptr);
    std::_Exit(std::atoi(code));
  }
  WARN("skipped: " << path.string() << " not found (shared data absent)");
  return false;
}

}  // namespace duet::testing
