// `duet lp` end to end: JSON summary, solution file, exit codes 0 / 1 / 2, a
// parse error naming file, line and token, and silence under --quiet.
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using duet_cli_test::Run;
using duet_cli_test::slurp;
using Dir = duet_cli_test::Scratch;

// min x + 2y  s.t.  x + y >= 3,  0 <= x <= 2,  y >= 0:  optimum x = 2, y = 1, objective 4.
const char* kLp =
    "NAME small\nROWS\n N cost\n G c1\nCOLUMNS\n x cost 1 c1 1\n y cost 2 c1 1\nRHS\n RHS c1 3\n"
    "BOUNDS\n UP BND x 2\nENDATA\n";

}  // namespace

TEST_CASE("duet lp: JSON summary and solution file", "[apps][lp]") {
  Dir d;
  const auto f = d.write("small.mps", kLp);
  for (const char* presolve : {"on", "off"}) {
    const Run r = d.duet("lp '" + f.string() + "' --json --presolve " + presolve + " --write-solution '" +
                         d.path("sol.json").string() + "'");
    INFO(r.err);
    REQUIRE(r.code == 0);
    const Json j = Json::parse(r.out);
    CHECK(j["status"] == "optimal");
    CHECK(std::fabs(j["objective"].get<double>() - 4.0) < 1e-9);
    CHECK(j["iterations"].is_number_integer());
    CHECK(j["time_s"].is_number());
    const Json s = Json::parse(slurp(d.path("sol.json")));
    CHECK(s["format"] == "duet.lp-solution/1");
    REQUIRE(s["columns"].size() == 2);
    const double x = s["columns"][0]["value"], y = s["columns"][1]["value"];
    CHECK(std::fabs(x - 2.0) < 1e-9);
    CHECK(std::fabs(y - 1.0) < 1e-9);
    // Dual of c1 is 2 (y basic), reduced cost of x is 1 - 2 = -1 at its upper bound.
    CHECK(std::fabs(s["rows"][0]["dual"].get<double>() - 2.0) < 1e-9);
    CHECK(std::fabs(s["columns"][0]["reduced_cost"].get<double>() + 1.0) < 1e-9);
  }
}

TEST_CASE("duet lp: exit codes for infeasible and malformed input", "[apps][lp]") {
  Dir d;
  const auto inf = d.write("inf.mps",
                           "NAME inf\nROWS\n N cost\n G c1\nCOLUMNS\n x cost 1 c1 1\nRHS\n RHS c1 3\n"
                           "BOUNDS\n UP BND x 2\nENDATA\n");
  const Run r1 = d.duet("lp '" + inf.string() + "' --json");
  CHECK(r1.code == 1);
  CHECK(Json::parse(r1.out)["status"] == "infeasible");

  const auto bad = d.write("bad.mps", "NAME bad\nROWS\n N cost\n G c1\nCOLUMNS\n x cost 1 c1 abc\nENDATA\n");
  const Run r2 = d.duet("lp '" + bad.string() + "' --write-solution '" + d.path("sol.json").string() + "'");
  CHECK(r2.code == 2);
  CHECK_THAT(r2.err, Catch::Contains("bad.mps:6:") && Catch::Contains("'abc'"));
  CHECK(r2.out.empty());
  CHECK(!fs::exists(d.path("sol.json")));

  const Run r3 = d.duet("lp '" + d.path("missing.mps").string() + "'");
  CHECK(r3.code == 2);
}

TEST_CASE("duet lp: --quiet prints nothing on stderr", "[apps][lp]") {
  Dir d;
  const auto f = d.write("small.mps", kLp);
  const Run r = d.duet("--quiet lp '" + f.string() + "'");
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::Contains("optimal"));
}
