// Hostile and huge inputs end in a clear error (exit 2) with bounded memory: garbage,
// nesting far deeper than any format needs, files larger than the readers' limits, and
// TSPLIB headers that would make the readers allocate without bound. The inputs are
// generated in the test's scratch directory; the oversized files are sparse (no disk
// blocks), and the readers refuse them by size before reading a byte. The 1 GB garbage
// file is measured by hand (docs/reliability.md).
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using duet_cli_test::q;
using duet_cli_test::Scratch;

namespace {

std::string example(const std::string& name) { return q(fs::path(DUET_EXAMPLES_DIR) / name); }

// `bytes` pseudo-random bytes (a fixed seed).
fs::path garbage(const Scratch& s, const std::string& name, std::size_t bytes) {
  std::mt19937_64 rng(20261218);
  std::string text(bytes, '\0');
  for (std::size_t i = 0; i < bytes; i += 8) {
    const std::uint64_t v = rng();
    for (std::size_t k = 0; k < 8 && i + k < bytes; ++k)
      text[i + k] = static_cast<char>((v >> (8 * k)) & 0xff);
  }
  std::ofstream(s / name, std::ios::binary) << text;
  return s / name;
}

// A sparse file of `bytes` zero bytes.
fs::path sparse(const Scratch& s, const std::string& name, std::uintmax_t bytes) {
  std::ofstream(s / name).close();
  fs::resize_file(s / name, bytes);
  return s / name;
}

// The largest resident set of any child process waited for so far, bytes.
long maxChildRssBytes() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss * 1024L;
}

}  // namespace

TEST_CASE("hostile inputs: garbage is refused by every reader with a clear error", "[apps][hostile]") {
  Scratch s;
  const fs::path g = garbage(s, "garbage.bin", std::size_t{8} << 20);
  const auto solve = s.duet("solve " + q(g));
  CHECK(solve.code == 2);
  CHECK(solve.err.find("malformed JSON") != std::string::npos);
  const auto check = s.duet("check " + example("picker-6.json") + " " + q(g));
  CHECK(check.code == 2);
  CHECK(check.err.find("malformed JSON") != std::string::npos);
  const auto lp = s.duet("lp " + q(g));
  CHECK(lp.code == 2);
  CHECK_FALSE(lp.err.empty());
  const auto milp = s.duet("milp " + q(g));
  CHECK(milp.code == 2);
  const auto tsp = s.duet("tsp " + q(g));
  CHECK(tsp.code == 2);
  CHECK_FALSE(tsp.err.empty());
  // Far below the 8 MiB of input times any blow-up factor worth worrying about.
  CHECK(maxChildRssBytes() < (long{512} << 20));
}

TEST_CASE("hostile inputs: JSON nested a million levels deep is refused before parsing", "[apps][hostile]") {
  Scratch s;
  const std::size_t depth = 1000000;
  s.write("deep.json", std::string(depth, '['));
  s.write("deep-field.json", R"({"format": "duet.problem/1", "objects": )" + std::string(depth, '[') +
                                 std::string(depth, ']') + "}");
  for (const std::string name : {"deep.json", "deep-field.json"}) {
    INFO(name);
    const auto solve = s.duet("solve " + q(s / name));
    CHECK(solve.code == 2);
    CHECK(solve.err.find("nested deeper than") != std::string::npos);
    const auto check = s.duet("check " + example("picker-6.json") + " " + q(s / name));
    CHECK(check.code == 2);
    CHECK(check.err.find("nested deeper than") != std::string::npos);
  }
  // Brackets inside strings do not count.
  s.write("strings.json", R"({"format": "duet.problem/1", "x": ")" + std::string(1000, '[') + "\"}");
  const auto strings = s.duet("solve " + q(s / "strings.json"));
  CHECK(strings.code == 2);
  CHECK(strings.err.find("nested deeper than") == std::string::npos);
}

TEST_CASE("hostile inputs: files above the readers' size limits are refused unread", "[apps][hostile]") {
  Scratch s;
  const fs::path json = sparse(s, "big.json", (std::uintmax_t{256} << 20) + 1);
  const auto solve = s.duet("solve " + q(json));
  CHECK(solve.code == 2);
  CHECK(solve.err.find("larger than") != std::string::npos);
  const auto check = s.duet("check " + example("picker-6.json") + " " + q(json));
  CHECK(check.code == 2);
  CHECK(check.err.find("larger than") != std::string::npos);
  const fs::path mps = sparse(s, "big.mps", (std::uintmax_t{512} << 20) + 1);
  const auto lp = s.duet("lp " + q(mps));
  CHECK(lp.code == 2);
  CHECK(lp.err.find("larger than") != std::string::npos);
  // Nothing was read: no child came near the size of the files.
  CHECK(maxChildRssBytes() < (long{200} << 20));
}

TEST_CASE("hostile inputs: TSPLIB headers cannot make the reader allocate without bound", "[apps][hostile]") {
  Scratch s;
  s.write("huge.tsp",
          "NAME: x\nTYPE: TSP\nDIMENSION: 2000000000\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n");
  const auto huge = s.duet("tsp " + q(s / "huge.tsp"));
  CHECK(huge.code == 2);
  CHECK(huge.err.find("DIMENSION above") != std::string::npos);
  // One line of 20 MB without a newline.
  s.write("long.tsp", "NAME: " + std::string(std::size_t{20} << 20, 'x'));
  const auto line = s.duet("tsp " + q(s / "long.tsp"));
  CHECK(line.code == 2);
  CHECK(line.err.find("line longer than") != std::string::npos);
  // Twenty million empty lines: read one at a time, not kept.
  s.write("blank.tsp", std::string(std::size_t{20} << 20, '\n'));
  const auto blank = s.duet("tsp " + q(s / "blank.tsp"));
  CHECK(blank.code == 2);
  CHECK(maxChildRssBytes() < (long{400} << 20));
}
