// The `duet` command end to end: reader errors (exit 2, one message naming the field
// or object, nothing written), `duet check` on the hand-made example and one mutant
// per checker rule (exit 1, the rule named), and `duet generate` determinism.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

struct Run {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A scratch directory for one test case, removed afterwards.
class Scratch {
 public:
  Scratch() {
    std::string tmpl = (fs::temp_directory_path() / "duet-cli-test-XXXXXX").string();
    REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
    dir_ = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path path(const std::string& name) const { return dir_ / name; }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  fs::path write(const std::string& name, const Json& j) const { return write(name, j.dump(1)); }

  Run duet(const std::string& args) const {
    const std::string cmd = std::string("'") + DUET_BINARY + "' " + args + " >'" + path("stdout").string() + "' 2>'" +
                            path("stderr").string() + "'";
    const int status = std::system(cmd.c_str());
    Run r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(path("stdout"));
    r.err = slurp(path("stderr"));
    return r;
  }

 private:
  fs::path dir_;
};

Json example(const std::string& name) { return Json::parse(slurp(fs::path(DUET_EXAMPLES_DIR) / name)); }

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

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
  for (const char* sub : {"check", "generate", "generate picker"}) {
    Run h = s.duet(std::string(sub) + " --help");
    INFO(sub);
    CHECK(h.code == 0);
    CHECK(has(h.out, "Usage"));
  }
  CHECK(s.duet("").code == 2);           // a subcommand is required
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

TEST_CASE("cli: duet check rejects one mutant per rule, naming the rule", "[apps][check]") {
  Scratch s;
  const Json good = example("picker-6.solution.json");
  auto expectRule = [&](const Json& solution, const std::string& rule, const Json& problem = example("picker-6.json")) {
    const Run r = checkSolution(s, solution, problem);
    INFO("rule " << rule << "\n" << r.out << r.err);
    CHECK(r.code == 1);
    CHECK(has(r.out, "[" + rule + "]"));
    CHECK(has(r.out, "INVALID"));
  };
  Json m;

  m = good;  // object f is carried instead of... e twice, f never
  m["operations"][7]["arms"][1]["object"] = "e";
  expectRule(m, "object-once");

  m = good;  // the final transit home is missing
  m["operations"].erase(8);
  expectRule(m, "alternation");

  m = good;  // the idle right arm in operation 5 is not at home
  m["operations"][5]["arms"][1]["path"] = Json::parse("[[0, 1.05, 0.5]]");
  expectRule(m, "idle-at-home");

  m = good;  // transit 0 brings the left arm next to a's start, not onto it
  m["operations"][0]["arms"][0]["path"][1][1] = 0.12;
  expectRule(m, "path-endpoints");

  m = good;  // a recorded operation cost (and the total) is off by 0.01
  m["operations"][3]["cost"] = m["operations"][3]["cost"].get<double>() + 0.01;
  m["cost"] = m["cost"].get<double>() + 0.01;
  expectRule(m, "cost");

  m = good;  // total alone wrong by a relative 1e-6
  m["cost"] = m["cost"].get<double>() * (1 + 1e-6);
  expectRule(m, "cost");

  m = good;  // the right arm detours past the left arm's position while the left waits at a's goal
  m["operations"][1]["arms"][1]["path"] = Json::parse("[[0, 0.9, 0.2], [0.4, 0.32, 0.3], [0.8, 0.7, 0.3]]");
  expectRule(m, "arm-collision");

  m = good;  // the left arm's detour in transit 2 goes through the obstacle
  m["operations"][2]["arms"][0]["path"][1] = Json::parse("[0.3, 0.5, 0.5]");
  expectRule(m, "obstacle-collision");

  m = good;  // times go backwards
  m["operations"][1]["arms"][1]["path"][1][0] = -1.0;
  expectRule(m, "timing");

  m = good;  // two transfers with an idle arm are not in the paired space (n = 6 is even)
  m["space"] = "paired";
  expectRule(m, "space");

  m = good;
  m["status"] = "time_limit";
  expectRule(m, "status");

  // [reach]: the left arm may not reach object a (x <= 0.15 is outside its reach); the
  // right arm still reaches every object, so the problem itself is valid.
  Json limited = example("picker-6.json");
  limited["arms"][0]["reach"] = Json::parse(R"({"min": [0.15, 0], "max": [1, 1]})");
  expectRule(good, "reach", limited);
}

TEST_CASE("cli: a lone arm collision is found exactly, not by sampling", "[apps][check]") {
  // Two arms swap sides along the same horizontal line; the crossing instant is not a
  // waypoint time of either path, so only an exact computation sees it.
  Scratch s;
  const Json problem = Json::parse(R"({"format": "duet.problem/1", "domain": "picker", "table": {"min": [0, 0], "max": [1, 1]},
    "arms": [{"name": "l", "home": [-0.1, 0.5], "radius": 0.01}, {"name": "r", "home": [1.1, 0.5], "radius": 0.01}],
    "objects": [{"name": "x", "start": [0.2, 0.5], "goal": [0.3, 0.5]}, {"name": "y", "start": [0.8, 0.5], "goal": [0.7, 0.5]}]})");
  auto solution = [](double y_offset) {
    Json s = Json::parse(R"({"format": "duet.solution/1", "method": "hand", "space": "paired", "status": "solved", "cost": 0,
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

TEST_CASE("cli: reader errors exit 2 with one message naming the field or object", "[apps][reader]") {
  Scratch s;
  const Json good = example("picker-6.json");
  auto expectProblemError = [&](const Json& problem, std::initializer_list<std::string> parts) {
    const Run r = checkProblem(s, problem);
    INFO(r.err);
    requireBadInput(r);
    for (const std::string& part : parts) CHECK(has(r.err, part));
  };
  Json m;

  {  // malformed JSON: line and column
    const fs::path pf = s.write("broken.json", std::string("{\n  \"format\": \"duet.problem/1\",\n  \"domain\" \"picker\"\n}\n"));
    const Run r = s.duet("check " + q(pf) + " " + q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json"));
    requireBadInput(r);
    CHECK(has(r.err, "broken.json"));
    CHECK(has(r.err, "line 3"));
    CHECK(has(r.err, "column"));
  }
  m = good;
  m["format"] = "duet.problem/2";
  expectProblemError(m, {"/format", "duet.problem/2", "version"});
  m = good;
  m["arms"][0].erase("radius");
  expectProblemError(m, {"problem.json", "/arms/0/radius", "missing"});
  m = good;
  m["objects"][0]["colour"] = "red";
  expectProblemError(m, {"/objects/0/colour", "unknown field"});
  m = good;
  m["objects"][1]["radius"] = "big";
  expectProblemError(m, {"/objects/1/radius", "expected a number", "\"big\""});
  {  // non-finite number: JSON has no NaN/Inf literals, but 1e999 overflows to infinity
    std::string text = good.dump(1);
    const std::string from = "\"per_unit\": 1.0";
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "\"per_unit\": 1e999");
    const fs::path pf = s.write("inf.json", text);
    const Run r = s.duet("check " + q(pf) + " " + q(fs::path(DUET_EXAMPLES_DIR) / "picker-6.solution.json"));
    requireBadInput(r);
    CHECK(has(r.err, "/cost/per_unit"));
    CHECK(has(r.err, "not finite"));
  }
  m = good;
  m["objects"][2]["radius"] = -0.01;
  expectProblemError(m, {"/objects/2/radius", "negative", "-0.01"});
  m = good;
  m["objects"][3]["name"] = "a";
  expectProblemError(m, {"/objects/3/name", "duplicate", "\"a\""});
  m = good;
  m["arms"][1]["name"] = "left";
  expectProblemError(m, {"/arms/1/name", "duplicate"});
  m = good;
  m["objects"][0]["start"] = Json::array({1.5, 0.2});
  expectProblemError(m, {"/objects/0/start", "'a'", "not inside the table"});
  m = good;
  m["objects"][0]["start"] = Json::array({0.005, 0.2});  // centre inside, footprint (r = 0.02) not
  expectProblemError(m, {"/objects/0/start", "'a'", "table"});
  m = good;
  m["objects"][0]["goal"] = Json::array({0.5, 0.5});
  expectProblemError(m, {"/objects/0/goal", "'a'", "obstacle"});
  m = good;
  m["objects"][0]["goal"] = Json::array({0.44, 0.5});  // centre outside, footprint overlaps the obstacle
  expectProblemError(m, {"/objects/0/goal", "'a'", "obstacle"});
  m = good;
  m["objects"][1]["start"] = Json::array({0.12, 0.21});  // b's start overlaps a's start
  expectProblemError(m, {"/objects/1/start", "'a'", "'b'", "monotone"});
  m = good;
  m["objects"][4]["goal"] = Json::array({0.31, 0.69});  // e's goal overlaps c's goal
  expectProblemError(m, {"/objects/4/goal", "'e'", "'c'", "goal footprint"});
  m = good;
  m["arms"][0]["reach"] = Json::parse(R"({"min": [0, 0], "max": [0.5, 1]})");
  m["arms"][1]["reach"] = Json::parse(R"({"min": [0.5, 0], "max": [1, 1]})");
  m["objects"][4]["goal"] = Json::array({0.6, 0.9});  // e goes from the left half to the right half
  expectProblemError(m, {"/objects/4", "'e'", "no arm"});
  m = good;
  m["obstacles"][0]["polygon"] = Json::parse("[[0, 0], [1, 1]]");
  expectProblemError(m, {"/obstacles/0/polygon", "3 vertices"});
  m = good;
  m["domain"] = "kuka";
  expectProblemError(m, {"/domain", "kuka"});
  m = good;
  m.erase("objects");
  expectProblemError(m, {"/objects", "missing"});

  {  // unreadable file
    const Run r = s.duet("check " + q(s.path("nope.json")) + " " + q(s.path("nope2.json")));
    requireBadInput(r);
    CHECK(has(r.err, "nope.json"));
  }
}

TEST_CASE("cli: solution reader errors exit 2 naming the field", "[apps][reader]") {
  Scratch s;
  const Json good = example("picker-6.solution.json");
  auto expectSolutionError = [&](const Json& solution, std::initializer_list<std::string> parts) {
    const Run r = checkSolution(s, solution);
    INFO(r.err);
    requireBadInput(r);
    for (const std::string& part : parts) CHECK(has(r.err, part));
  };
  Json m = good;
  m["operations"][1]["arms"][0]["object"] = "zz";
  expectSolutionError(m, {"solution.json", "/operations/1/arms/0/object", "unknown object 'zz'"});
  m = good;
  m["format"] = "duet.solution/9";
  expectSolutionError(m, {"/format", "version"});
  m = good;
  m["operations"][0]["arms"][0]["path"][1] = Json::parse("[0.3, 0.1]");
  expectSolutionError(m, {"/operations/0/arms/0/path/1", "[t, x, y]"});
  m = good;
  m["operations"][1]["arms"][1].erase("object");
  expectSolutionError(m, {"/operations/1/arms/1/object", "missing"});
  m = good;
  m["operations"][0]["arms"][0]["object"] = "a";
  expectSolutionError(m, {"/operations/0/arms/0/object", "unknown field"});
  m = good;
  m["space"] = "anything";
  expectSolutionError(m, {"/space"});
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
  const Run a = s.duet("generate picker --objects 8 --seed 2026 --obstacles 2 --pick-drop 0.05 --split-reach");
  REQUIRE(a.code == 0);
  CHECK(a.out == slurp(fs::path(DUET_TEST_DATA_DIR) / "picker-n8-s2026.json"));  // golden
  const Run b = s.duet("generate picker -n 8 -s 2026 --obstacles 2 --pick-drop 0.05 --split-reach --out " +
                       q(s.path("g.json")));
  REQUIRE(b.code == 0);
  CHECK(b.out.empty());
  CHECK(slurp(s.path("g.json")) == a.out);
  // Too crowded: exit 2, one message, and no file written.
  const Run c = s.duet("generate picker -n 5000 -s 1 --object-radius 0.05 --out " + q(s.path("crowded.json")));
  requireBadInput(c);
  CHECK(has(c.err, "too crowded"));
  CHECK_FALSE(fs::exists(s.path("crowded.json")));
  for (const auto& e : fs::directory_iterator(s.path(""))) CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  // Bad option values are rejected by the command line parser with exit 2.
  CHECK(s.duet("generate picker -n -3 -s 1").code == 2);
}

TEST_CASE("cli: bundled examples are valid problems", "[apps][examples]") {
  Scratch s;
  for (const auto& entry : fs::directory_iterator(DUET_EXAMPLES_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".solution.") != std::string::npos || entry.path().extension() != ".json") continue;
    // Check the problem against an empty "time_limit" solution: exit 1 ([status]) means the problem read fine.
    const fs::path sf = s.write("none.json", std::string(R"({"format": "duet.solution/1", "method": "none", "space": "general",
                                                               "status": "time_limit", "operations": []})"));
    const Run r = s.duet("check --brief " + q(entry.path()) + " " + q(sf));
    INFO(name << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(has(r.out, "[status]"));
  }
}
