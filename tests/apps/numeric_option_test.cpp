// Every real-valued option of the command line refuses values that are not finite
// numbers in its range (negative or zero where it must be positive, nan, inf, 1e400,
// trailing text) with exit 2 and a message naming the option, before any work.
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using duet_cli_test::q;
using duet_cli_test::Scratch;

TEST_CASE("numeric options: -1, 0, nan, inf, 1e400 and 3x give a clear error and exit 2", "[apps][options]") {
  Scratch s;
  const std::string picker = q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.json");
  const std::string solution = q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json");
  s.write("m.mps", "NAME m\nROWS\n N obj\nCOLUMNS\n x obj 1\nBOUNDS\n UP BND x 1\nENDATA\n");
  s.write("t.tsp",
          "NAME: t\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 0\n3 0 "
          "1\nEOF\n");
  const std::string mps = q(s / "m.mps"), tsp = q(s / "t.tsp");
  struct Case {
    std::string command;  // the command before the option
    std::string option;
    bool zero_ok;  // 0 is a valid value (a non-negative option)
  };
  const std::vector<Case> cases = {
      {"solve " + picker, "--time-limit", false},
      {"compare " + picker + " --methods tom", "--time-limit", false},
      {"smooth " + picker + " " + solution, "--time-limit", false},
      {"lp " + mps, "--time-limit", false},
      {"milp " + mps, "--time-limit", false},
      {"milp " + mps, "--gap", true},
      {"tsp " + tsp, "--time-limit", false},
      {"tsp " + tsp, "--heuristic-time", true},
      {"solve " + picker, "--query-time", true},
      {"generate picker -n 3 -s 1", "--radius", true},
      {"generate picker -n 3 -s 1", "--object-radius", true},
      {"generate picker -n 3 -s 1", "--per-unit", true},
      {"generate picker -n 3 -s 1", "--pick-drop", true},
      {"generate kuka -n 2 -s 1", "--base-distance", false},
      {"generate kuka -n 2 -s 1", "--per-unit", true},
      {"render " + picker + " " + solution + " --svg " + q(s / "x.svg"), "--width", false},
  };
  for (const Case& c : cases) {
    for (const std::string value : {"-1", "0", "nan", "inf", "1e400", "3x"}) {
      if (value == "0" && c.zero_ok) continue;
      INFO(c.command << " " << c.option << " " << value);
      const auto r = s.duet(c.command + " " + c.option + " " + value);
      CHECK(r.code == 2);
      CHECK(r.err.find(c.option) != std::string::npos);
      CHECK(r.err.size() < 400);  // a message, not a 300-digit number
    }
  }
  // The vector options too.
  for (const std::string v : {"nan 1", "1 inf", "1e400 1"}) {
    INFO("--table " << v);
    CHECK(s.duet("generate picker -n 3 -s 1 --table " + v).code == 2);
  }
}
