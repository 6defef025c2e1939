// `duet generate kuka` and `duet check` on Kuka files end to end: determinism and the
// bundled example, bad options (exit 2, one message), and a problem whose home does not
// match the kinematics (exit 2, the field named).
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using duet_cli_test::q;
using duet_cli_test::Run;
using duet_cli_test::Scratch;
using duet_cli_test::slurp;

namespace {
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("kuka cli: generate is deterministic and the bundled example is its output",
          "[apps][generate][kuka]") {
  Scratch s;
  const Run a = s.duet("generate kuka -n 4 --seed 1");
  INFO(a.err);
  REQUIRE(a.code == 0);
  // examples/kuka-4.json is this command's output (regenerate it with the same command
  // when the generator or the arm model changes on purpose).
  CHECK(a.out == slurp(fs::path(DUET_EXAMPLES_DIR) / "kuka-4.json"));
  const Run b = s.duet("generate kuka --objects 4 -s 1 --out " + q(s.path("k.json")));
  REQUIRE(b.code == 0);
  CHECK(b.out.empty());
  CHECK(slurp(s.path("k.json")) == a.out);
  const Run c = s.duet("generate kuka -n 4 --seed 2 --blocks 2 --pick-drop 0.1");
  REQUIRE(c.code == 0);
  CHECK(c.out != a.out);
  const auto doc = nlohmann::json::parse(c.out);
  CHECK(doc["domain"] == "kuka");
  CHECK(doc["blocks"].size() == 2);
  CHECK(doc["objects"].size() == 4);
  CHECK(doc["cost"]["pick_drop"] == 0.1);
}

TEST_CASE("kuka cli: bad generator options are reported once", "[apps][generate][kuka]") {
  Scratch s;
  const Run crowded = s.duet("generate kuka -n 60 -s 1 --max-attempts 30 --out " + q(s.path("x.json")));
  CHECK(crowded.code == 2);
  CHECK(has(crowded.err, "could not place"));
  CHECK_FALSE(fs::exists(s.path("x.json")));
  const Run apart = s.duet("generate kuka -n 2 -s 1 --base-distance 2.0");
  CHECK(apart.code == 2);
  CHECK(has(apart.err, "annuli"));
  CHECK(s.duet("generate kuka -n 2 -s 1 --size 0.05 0 0.1").code == 2);
  CHECK(s.duet("generate kuka --help").code == 0);
}

TEST_CASE("kuka cli: a home that is not the tool point at the home joints is refused",
          "[apps][check][kuka]") {
  Scratch s;
  auto doc = nlohmann::ordered_json::parse(slurp(fs::path(DUET_EXAMPLES_DIR) / "kuka-4.json"));
  doc["arms"][1]["home"][2] = doc["arms"][1]["home"][2].get<double>() - 0.05;
  const fs::path pf = s.write("p.json", doc.dump(1));
  const fs::path sf = s.write("s.json", R"({"format": "duet.solution/1", "method": "none", "space": "paired",
                                           "status": "no_plan", "operations": []})");
  const Run r = s.duet("check " + q(pf) + " " + q(sf));
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(has(r.err, "/arms/1/home"));
  CHECK(has(r.err, "kinematics"));
}
