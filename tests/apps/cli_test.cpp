// The `duet` command end to end: reader errors (exit 2, one message naming the field
// or object, nothing written), `duet check` on the hand-made example and one mutant
// per checker rule (exit 1, the rule named), and `duet generate` determinism.
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

using duet_cli_test::q;
using duet_cli_test::Run;
using duet_cli_test::slurp;

// The scratch directory, with JSON documents written as files too.
class Scratch : public duet_cli_test::Scratch {
 public:
  using duet_cli_test::Scratch::write;
  fs::path write(const std::string& name, const Json& j) const { return write(name, j.dump(1)); }
};

Json example(const std::string& name) { return Json::parse(slurp(fs::path(DUET_EXAMPLES_DIR) / name)); }

// `duet check` of a (possibly mutated) problem against the hand-made solution.
Run checkProblem(const Scratch& s, const Json& problem) {
  const fs::path pf = s.write("problem.json", problem);
  const fs::path sf = s.write("solution.json", example("picker-6.solution.json"));
  return s.duet("check " + q(pf) + " " + q(sf));
}

Run checkSolution(const Scratch& s, const Json& solution, const Json& problem = example("picker-6.json")) {
  const fs::path pf = s.write("problem.json", problem);
  const fs::path sf = s.write("solution.json", solution);
  return s.duet("check --brief " + q(pf) + " " + q(sf));
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Exactly one line on stderr, exit 2, nothing on stdout.
void requireBadInput(const Run& r) {
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("cli: --version and --help of every subcommand", "[apps][cli]") {
  Scratch s;
  Run v = s.duet("--version");
  CHECK(v.code == 0);
  CHECK(has(v.out, "duet "));
  for (const char* sub : {"check", "generate", "generate picker", "generate kuka", "render"}) {
    Run h = s.duet(std::string(sub) + " --help");
    INFO(sub);
    CHECK(h.code == 0);
    CHECK(has(h.out, "Usage"));
  }
  CHECK(s.duet("").code == 2);  // a subcommand is required
  CHECK(s.duet("frobnicate").code == 2);
}

TEST_CASE("cli: duet check accepts the hand-made plan (idle transfers, pick_drop > 0)", "[apps][check]") {
  Scratch s;
  const Json problem = example("picker-6.json");
  const Json solution = example("picker-6.solution.json");
  REQUIRE(problem["cost"]["pick_drop"].get<double>() > 0);
  bool idle = false;
  for (const auto& op : solution["operations"]) {
    for (const auto& arm : op["arms"]) idle = idle || (arm.contains("object") && arm["object"].is_null());
  }
  REQUIRE(idle);
  const Run r = s.duet("check " + q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.json") + " " +
                       q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json"));
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK(has(r.out, "\nOK\n"));
  const Run j = checkSolution(s, solution);
  CHECK(j.code == 0);
  const Run js = s.duet("check --json " + q(s.path("problem.json")) + " " + q(s.path("solution.json")));
  CHECK(Json::parse(js.out)["valid"] == true);
}

// --- duet check: one mutant of the hand-made plan per rule ------------------------

namespace {

// Mutate the hand-made solution (and optionally the problem), run duet check, expect
// exit 1 and the rule named in the output.
template <typename Mutate>
void expectRule(const std::string& rule, Mutate mutate, const Json& problem = example("picker-6.json")) {
  Scratch s;
  Json m = example("picker-6.solution.json");
  mutate(m);
  const Run r = checkSolution(s, m, problem);
  INFO("rule " << rule << "\n" << r.out << r.err);
  CHECK(r.code == 1);
  CHECK(has(r.out, "[" + rule + "]"));
  CHECK(has(r.out, "INVALID"));
}

}  // namespace

TEST_CASE("check mutant: [object-once] e carried twice, f never", "[apps][check]") {
  expectRule("object-once", [](Json& m) { m["operations"][7]["arms"][1]["object"] = "e"; });
}
TEST_CASE("check mutant: [alternation] the final transit home is missing", "[apps][check]") {
  expectRule("alternation", [](Json& m) { m["operations"].erase(8); });
}
TEST_CASE("check mutant: [idle-at-home] the idle right arm is not at home", "[apps][check]") {
  expectRule("idle-at-home",
             [](Json& m) { m["operations"][5]["arms"][1]["path"] = Json::parse("[[0, 1.05, 0.5]]"); });
}
TEST_CASE("check mutant: [path-endpoints] transit 0 stops next to a's start", "[apps][check]") {
  expectRule("path-endpoints", [](Json& m) { m["operations"][0]["arms"][0]["path"][1][1] = 0.12; });
}
TEST_CASE("check mutant: [cost] an operation cost and the total are off by 0.01", "[apps][check]") {
  expectRule("cost", [](Json& m) {
    m["operations"][3]["cost"] = m["operations"][3]["cost"].get<double>() + 0.01;
    m["cost"] = m["cost"].get<double>() + 0.01;
  });
}
TEST_CASE("check mutant: [cost] the total alone is off by a relative 1e-6", "[apps][check]") {
  expectRule("cost", [](Json& m) { m["cost"] = m["cost"].get<double>() * (1 + 1e-6); });
}
TEST_CASE("check mutant: [arm-collision] the right arm detours past the waiting left arm", "[apps][check]") {
  // The left arm reaches a's goal (0.3, 0.3) at t = 0.22 and stays; the right arm passes
  // (0.32, 0.3) at t = 0.4: centre distance 0.02 < 0.04.
  expectRule("arm-collision", [](Json& m) {
    m["operations"][1]["arms"][1]["path"] = Json::parse("[[0, 0.9, 0.2], [0.4, 0.32, 0.3], [0.8, 0.7, 0.3]]");
  });
}
TEST_CASE("check mutant: [obstacle-collision] the detour of transit 2 crosses the obstacle",
          "[apps][check]") {
  expectRule("obstacle-collision",
             [](Json& m) { m["operations"][2]["arms"][0]["path"][1] = Json::parse("[0.3, 0.5, 0.5]"); });
}
TEST_CASE("check mutant: [timing] time goes backwards", "[apps][check]") {
  expectRule("timing", [](Json& m) { m["operations"][1]["arms"][1]["path"][1][0] = -1.0; });
}
TEST_CASE("check mutant: [space] two half-idle transfers are not paired for even n", "[apps][check]") {
  expectRule("space", [](Json& m) { m["space"] = "paired"; });
}
TEST_CASE("check mutant: [status] a no_plan or empty time_limit solution has no plan to check",
          "[apps][check]") {
  expectRule("status", [](Json& m) { m["status"] = "no_plan"; });
  expectRule("status", [](Json& m) {
    m["status"] = "time_limit";
    m["operations"] = Json::array();
  });
  expectRule("status", [](Json& m) {
    m["status"] = "interrupted";
    m["operations"] = Json::array();
  });
}
TEST_CASE("check: a solution that records another problem's digest gets a note, not a violation",
          "[apps][check]") {
  Scratch s;
  Json m = example("picker-6.solution.json");
  m["problem_sha256"] = std::string(64, '0');
  const Run r = checkSolution(s, m, example("picker-6.json"));
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK(has(r.out, "note: the solution records problem digest 000000000000"));
}
TEST_CASE("check: a time_limit solution with its best plan so far is checked as a plan", "[apps][check]") {
  Scratch s;
  Json m = example("picker-6.solution.json");
  m["status"] = "time_limit";
  const Run ok = checkSolution(s, m, example("picker-6.json"));
  INFO(ok.out << ok.err);
  CHECK(ok.code == 0);
  // ... with the same rules: a broken copy still fails, naming the rule.
  expectRule("object-once", [](Json& b) {
    b["status"] = "time_limit";
    b["operations"][7]["arms"][1]["object"] = "e";
  });
}
TEST_CASE("check mutant: [reach] the left arm no longer reaches a", "[apps][check]") {
  // x <= 0.15 is outside the left arm's reach; the right arm still reaches every object,
  // so the problem itself is valid.
  Json limited = example("picker-6.json");
  limited["arms"][0]["reach"] = Json::parse(R"({"min": [0.15, 0], "max": [1, 1]})");
  expectRule(
      "reach", [](Json&) {}, limited);
}

TEST_CASE("cli: a lone arm collision is found exactly, not by sampling", "[apps][check]") {
  // The right arm detours below the line the left arm crawls along; the closest moment
  // is not a waypoint time of either path, so only an exact computation sees it.
  Scratch s;
  const Json problem =
      Json::parse(R"({"format": "duet.problem/1", "domain": "picker", "table": {"min": [0, 0], "max": [1, 1]},
    "arms": [{"name": "l", "home": [-0.1, 0.5], "radius": 0.01}, {"name": "r", "home": [1.1, 0.5], "radius": 0.01}],
    "objects": [{"name": "x", "start": [0.2, 0.5], "goal": [0.3, 0.5]}, {"name": "y", "start": [0.8, 0.5], "goal": [0.7, 0.5]}]})");
  auto solution = [](double y_offset) {
    Json s = Json::parse(
        R"({"format": "duet.solution/1", "method": "hand", "space": "paired", "status": "solved", "cost": 0,
      "operations": [
       {"kind": "transit", "cost": 0, "arms": [{"path": [[0, -0.1, 0.5], [1, 0.2, 0.5]]}, {"path": [[0, 1.1, 0.5], [1, 0.8, 0.5]]}]},
       {"kind": "transfer", "cost": 0, "arms": [{"object": "x", "path": [[0, 0.2, 0.5], [3, 0.3, 0.5]]},
                                                {"object": "y", "path": [[0, 0.8, 0.5], [1, 0.8, 0.4], [2, 0.2, 0.4], [3, 0.7, 0.5]]}]},
       {"kind": "transit", "cost": 0, "arms": [{"path": [[0, 0.3, 0.5], [1, -0.1, 0.5]]}, {"path": [[0, 0.7, 0.5], [1, 1.1, 0.5]]}]}]})");
    s["operations"][1]["arms"][1]["path"][1][2] = 0.5 - y_offset;
    s["operations"][1]["arms"][1]["path"][2][2] = 0.5 - y_offset;
    return s;
  };
  // With the detour 0.015 below the line the right arm passes the left one at t in (1, 2)
  // at distance 0.015 < 0.02; at 0.025 it clears. Costs are not what is tested here.
  const Run close = checkSolution(s, solution(0.015), problem);
  CHECK(close.code == 1);
  CHECK(has(close.out, "[arm-collision]"));
  const Run clear = checkSolution(s, solution(0.025), problem);
  CHECK_FALSE(has(clear.out, "[arm-collision]"));
}

// --- reader errors: exit 2, one message naming the field or object -----------------

namespace {

template <typename Mutate>
void expectProblemError(std::initializer_list<std::string> parts, Mutate mutate) {
  Scratch s;
  Json m = example("picker-6.json");
  mutate(m);
  const Run r = checkProblem(s, m);
  INFO(r.err);
  requireBadInput(r);
  CHECK(has(r.err, "problem.json"));
  for (const std::string& part : parts) CHECK(has(r.err, part));
}

// Replace `from` by `to` in the text of the hand-made problem and run duet check on it.
Run checkProblemText(const Scratch& s, const std::string& from, const std::string& to) {
  std::string text = example("picker-6.json").dump(1);
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const fs::path pf = s.write("text.json", text);
  return s.duet("check " + q(pf) + " " + q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json"));
}

template <typename Mutate>
void expectSolutionError(std::initializer_list<std::string> parts, Mutate mutate) {
  Scratch s;
  Json m = example("picker-6.solution.json");
  mutate(m);
  const Run r = checkSolution(s, m);
  INFO(r.err);
  requireBadInput(r);
  CHECK(has(r.err, "solution.json"));
  for (const std::string& part : parts) CHECK(has(r.err, part));
}

}  // namespace

TEST_CASE("reader: malformed JSON names line and column", "[apps][reader]") {
  Scratch s;
  const fs::path pf = s.write(
      "broken.json", std::string("{\n  \"format\": \"duet.problem/1\",\n  \"domain\" \"picker\"\n}\n"));
  const Run r = s.duet("check " + q(pf) + " " + q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json"));
  requireBadInput(r);
  CHECK(has(r.err, "broken.json"));
  CHECK(has(r.err, "line 3"));
  CHECK(has(r.err, "column"));
}
TEST_CASE("reader: unknown format version", "[apps][reader]") {
  expectProblemError({"/format", "duet.problem/2", "version"},
                     [](Json& m) { m["format"] = "duet.problem/2"; });
}
TEST_CASE("reader: missing field", "[apps][reader]") {
  expectProblemError({"/arms/0/radius", "missing"}, [](Json& m) { m["arms"][0].erase("radius"); });
  expectProblemError({"/objects", "missing"}, [](Json& m) { m.erase("objects"); });
}
TEST_CASE("reader: extra field", "[apps][reader]") {
  expectProblemError({"/objects/0/colour", "unknown field"},
                     [](Json& m) { m["objects"][0]["colour"] = "red"; });
}
TEST_CASE("reader: mistyped field", "[apps][reader]") {
  expectProblemError({"/objects/1/radius", "expected a number", "\"big\""},
                     [](Json& m) { m["objects"][1]["radius"] = "big"; });
  expectProblemError({"/obstacles/0/polygon", "3 vertices"},
                     [](Json& m) { m["obstacles"][0]["polygon"] = Json::parse("[[0, 0], [1, 1]]"); });
}
TEST_CASE("reader: non-finite number", "[apps][reader]") {
  // JSON has no NaN/Inf literals, but 1e999 overflows a double to infinity.
  Scratch s;
  const Run r = checkProblemText(s, "\"per_unit\": 1.0", "\"per_unit\": 1e999");
  requireBadInput(r);
  CHECK(has(r.err, "/cost/per_unit"));
  CHECK(has(r.err, "not finite"));
  CHECK(has(r.err, "1e999"));
}
TEST_CASE("reader: negative radius", "[apps][reader]") {
  expectProblemError({"/objects/2/radius", "negative", "-0.01"},
                     [](Json& m) { m["objects"][2]["radius"] = -0.01; });
}
TEST_CASE("reader: duplicate names", "[apps][reader]") {
  expectProblemError({"/objects/3/name", "duplicate", "\"a\""},
                     [](Json& m) { m["objects"][3]["name"] = "a"; });
  expectProblemError({"/arms/1/name", "duplicate"}, [](Json& m) { m["arms"][1]["name"] = "left"; });
}
TEST_CASE("reader: object outside the table", "[apps][reader]") {
  expectProblemError({"/objects/0/start", "'a'", "not inside the table"}, [](Json& m) {
    m["objects"][0]["start"] = Json::array({1.5, 0.2});
  });
  // Centre on the table, footprint (r = 0.02) not.
  expectProblemError({"/objects/0/start", "'a'", "table"}, [](Json& m) {
    m["objects"][0]["start"] = Json::array({0.005, 0.2});
  });
}
TEST_CASE("reader: object inside an obstacle", "[apps][reader]") {
  expectProblemError({"/objects/0/goal", "'a'", "obstacle"}, [](Json& m) {
    m["objects"][0]["goal"] = Json::array({0.5, 0.5});
  });
  // Centre outside, footprint overlapping the obstacle's edge x = 0.45.
  expectProblemError({"/objects/0/goal", "'a'", "obstacle"}, [](Json& m) {
    m["objects"][0]["goal"] = Json::array({0.44, 0.5});
  });
}
TEST_CASE("reader: overlapping footprints (not monotone) name both objects", "[apps][reader]") {
  expectProblemError({"/objects/1/start", "'a'", "'b'", "monotone"}, [](Json& m) {
    m["objects"][1]["start"] = Json::array({0.12, 0.21});
  });  // b's start on a's start
  expectProblemError({"/objects/4/goal", "'e'", "'c'", "goal footprint"}, [](Json& m) {
    m["objects"][4]["goal"] = Json::array({0.31, 0.69});
  });  // e's goal on c's goal
}
TEST_CASE("reader: an object that no arm reaches is named", "[apps][reader]") {
  expectProblemError({"/objects/4", "'e'", "no arm"}, [](Json& m) {
    m["arms"][0]["reach"] = Json::parse(R"({"min": [0, 0], "max": [0.5, 1]})");
    m["arms"][1]["reach"] = Json::parse(R"({"min": [0.5, 0], "max": [1, 1]})");
    m["objects"][4]["goal"] = Json::array({0.6, 0.9});  // e goes from the left half to the right half
  });
}
TEST_CASE("reader: a picker file declared kuka, or an unknown domain", "[apps][reader]") {
  // The kuka domain has blocks, not polygon obstacles (and its own arm and object fields).
  expectProblemError({"/obstacles", "kuka", "blocks"}, [](Json& m) { m["domain"] = "kuka"; });
  expectProblemError({"/arms/0/radius", "unknown field"}, [](Json& m) {
    m["domain"] = "kuka";
    m.erase("obstacles");
  });
  expectProblemError({"/domain", "unknown"}, [](Json& m) { m["domain"] = "mars"; });
}
TEST_CASE("reader: unreadable file", "[apps][reader]") {
  Scratch s;
  const Run r = s.duet("check " + q(s.path("nope.json")) + " " + q(s.path("nope2.json")));
  requireBadInput(r);
  CHECK(has(r.err, "nope.json"));
}
TEST_CASE("reader: solution naming an unknown object", "[apps][reader]") {
  expectSolutionError({"/operations/1/arms/0/object", "unknown object 'zz'"},
                      [](Json& m) { m["operations"][1]["arms"][0]["object"] = "zz"; });
}
TEST_CASE("reader: solution format version, waypoint shape, object fields, space", "[apps][reader]") {
  expectSolutionError({"/format", "version"}, [](Json& m) { m["format"] = "duet.solution/9"; });
  expectSolutionError({"/operations/0/arms/0/path/1", "[t, x, y]"},
                      [](Json& m) { m["operations"][0]["arms"][0]["path"][1] = Json::parse("[0.3, 0.1]"); });
  expectSolutionError({"/operations/1/arms/1/object", "missing"},
                      [](Json& m) { m["operations"][1]["arms"][1].erase("object"); });
  expectSolutionError({"/operations/0/arms/0/object", "unknown field"},
                      [](Json& m) { m["operations"][0]["arms"][0]["object"] = "a"; });
  expectSolutionError({"/space"}, [](Json& m) { m["space"] = "anything"; });
  expectSolutionError({"/cost", "solved"}, [](Json& m) { m.erase("cost"); });
}

TEST_CASE("cli: zero objects is valid (the plan is empty)", "[apps][check]") {
  Scratch s;
  Json problem = example("picker-6.json");
  problem["objects"] = Json::array();
  const Json solution = Json::parse(R"({"format": "duet.solution/1", "method": "none", "space": "paired",
                                        "status": "solved", "cost": 0, "operations": []})");
  const Run r = checkSolution(s, solution, problem);
  INFO(r.out << r.err);
  CHECK(r.code == 0);
  CHECK(has(r.out, "OK"));
}

TEST_CASE("cli: duet generate is deterministic and writes atomically", "[apps][generate]") {
  Scratch s;
  const Run a =
      s.duet("generate picker --objects 8 --seed 2026 --obstacles 2 --pick-drop 0.05 --split-reach");
  REQUIRE(a.code == 0);
  CHECK(a.out == slurp(fs::path(DUET_TEST_DATA_DIR) / "picker-n8-s2026.json"));  // golden
  const Run b = s.duet("generate picker -n 8 -s 2026 --obstacles 2 --pick-drop 0.05 --split-reach --out " +
                       q(s.path("g.json")));
  REQUIRE(b.code == 0);
  CHECK(b.out.empty());
  CHECK(slurp(s.path("g.json")) == a.out);
  // Too crowded: exit 2, one message, and no file written.
  const Run c =
      s.duet("generate picker -n 5000 -s 1 --object-radius 0.05 --out " + q(s.path("crowded.json")));
  requireBadInput(c);
  CHECK(has(c.err, "too crowded"));
  CHECK_FALSE(fs::exists(s.path("crowded.json")));
  for (const auto& e : fs::directory_iterator(s.path("")))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  // Bad option values are rejected by the command line parser with exit 2.
  CHECK(s.duet("generate picker -n -3 -s 1").code == 2);
}

TEST_CASE("cli: duet render writes both files, and nothing on bad input", "[apps][render]") {
  Scratch s;
  const std::string prob = q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.json");
  const std::string sol = q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json");
  const Run ok = s.duet("render " + prob + " " + sol + " --svg " + q(s.path("a.svg")) + " --html " +
                        q(s.path("a.html")));
  INFO(ok.err);
  REQUIRE(ok.code == 0);
  CHECK(has(slurp(s.path("a.svg")), "<svg"));
  CHECK(has(slurp(s.path("a.html")), "<script>"));
  // Nothing requested: exit 2.
  requireBadInput(s.duet("render " + prob + " " + sol));
  // A solution that does not belong to the problem (unknown object names): exit 2, no file.
  const Run bad = s.duet("render " + q(fs::path(DUET_EXAMPLES_DIR) / "picker-24.json") + " " + sol +
                         " --svg " + q(s.path("b.svg")));
  requireBadInput(bad);
  CHECK_FALSE(fs::exists(s.path("b.svg")));
  // A waypoint that is not a planar configuration: exit 2 naming the operation, no file.
  Json broken = example("picker-6.solution.json");
  broken["operations"][1]["arms"][0]["path"][0] = Json::array({0.0, 0.1});
  const Run wp =
      s.duet("render " + prob + " " + q(s.write("broken.json", broken)) + " --svg " + q(s.path("c.svg")));
  requireBadInput(wp);
  CHECK_FALSE(fs::exists(s.path("c.svg")));
  CHECK(s.duet("render " + prob + " " + q(s.path("missing.json")) + " --svg " + q(s.path("d.svg"))).code ==
        2);
}

TEST_CASE("cli: bundled examples are valid problems", "[apps][examples]") {
  Scratch s;
  for (const auto& entry : fs::directory_iterator(DUET_EXAMPLES_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".solution.") != std::string::npos || entry.path().extension() != ".json") continue;
    // Check the problem against an empty "time_limit" solution: exit 1 ([status]) means the problem read
    // fine.
    const fs::path sf = s.write(
        "none.json", std::string(R"({"format": "duet.solution/1", "method": "none", "space": "general",
                                                               "status": "time_limit", "operations": []})"));
    const Run r = s.duet("check --brief " + q(entry.path()) + " " + q(sf));
    INFO(name << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(has(r.out, "[status]"));
  }
}
