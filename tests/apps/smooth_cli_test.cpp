// duet smooth and duet solve --smooth: the written schedule passes duet check's schedule
// rules, is never longer than the synchronous plan, keeps the Eq. 4 cost, and nothing is
// written for bad input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using duet_cli_test::Scratch;
using Result = duet_cli_test::Run;

std::string example(const std::string& name) {
  return std::string("'") + DUET_EXAMPLES_DIR + "/" + name + "'";
}

}  // namespace

TEST_CASE("duet solve --smooth writes a checked schedule no longer than the synchronous plan",
          "[apps][smooth]") {
  Scratch s;
  for (const std::string ex : {"picker-6.json", "picker-12-obstacles.json"}) {
    INFO(ex);
    const fs::path sol = s / "smoothed.json";
    fs::remove(sol);
    const Result r =
        s.duet("solve " + example(ex) + " --method tom --smooth --json --out '" + sol.string() + "'");
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    const Json j = Json::parse(r.out);
    const Json& sm = j["smoothing"];
    CHECK(sm["duration_s"].get<double>() <= sm["synchronous_duration_s"].get<double>() + 1e-9);
    CHECK(sm["synchronous_duration_s"].get<double>() == Approx(j["duration_s"].get<double>()));
    REQUIRE(fs::exists(sol));
    const Json file = Json::parse(duet_cli_test::slurp(sol));
    CHECK(file.contains("schedule"));
    CHECK(file["cost"].get<double>() == Approx(j["cost"].get<double>()));
    const Result c = s.duet("check " + example(ex) + " '" + sol.string() + "' --json");
    INFO(c.out);
    CHECK(c.code == 0);
    const Json cj = Json::parse(c.out);
    CHECK(cj["valid"] == true);
    CHECK(cj["duration_s"].get<double>() == Approx(sm["duration_s"].get<double>()).epsilon(1e-9));
  }
}

TEST_CASE("duet smooth re-times a solution file, bad input writes nothing", "[apps][smooth]") {
  Scratch s;
  const fs::path out = s / "s.json";
  const Result r = s.duet("smooth " + example("picker-6.json") + " " + example("picker-6.solution.json") +
                          " --json --out '" + out.string() + "'");
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["duration_s"].get<double>() <= j["synchronous_duration_s"].get<double>() + 1e-9);
  CHECK(j["duration_s"].get<double>() >= j["lower_bound_s"].get<double>() - 1e-9);
  const Result c = s.duet("check " + example("picker-6.json") + " '" + out.string() + "' --brief");
  CHECK(c.code == 0);
  // A solution without a plan is refused with exit 2 and nothing is written.
  const fs::path empty = s.write(
      "empty.json",
      R"({"format": "duet.solution/1", "method": "x", "space": "general", "status": "no_plan", "operations": []})");
  const fs::path none = s / "none.json";
  const Result bad = s.duet("smooth " + example("picker-6.json") + " '" + empty.string() + "' --out '" +
                            none.string() + "'");
  CHECK(bad.code == 2);
  CHECK_FALSE(fs::exists(none));
  CHECK(s.duet("smooth --help").code == 0);
}
