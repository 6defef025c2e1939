// Readers and writers: round trips and the parts of validation that are easier to
// state on documents than through the command line (see tests/apps for exit codes).
#include <catch2/catch.hpp>

#include <string>

#include "duet/core/errors.h"
#include "duet/core/io.h"

using namespace duet::core;

namespace {
const char* kFormatExample = R"({"format": "duet.problem/1", "domain": "picker",
 "table": {"min": [0, 0], "max": [1, 1]},
 "arms": [{"name": "left",  "home": [-0.1, 0.5], "radius": 0.02, "reach": {"min": [0, 0], "max": [0.65, 1]}},
          {"name": "right", "home": [1.1, 0.5],  "radius": 0.02}],
 "objects": [{"name": "o0", "start": [0.1, 0.2], "goal": [0.7, 0.3], "radius": 0.01}],
 "obstacles": [{"polygon": [[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]]}],
 "cost": {"per_unit": 1.0, "pick_drop": 0.0}})";
}

TEST_CASE("io: the format's example problem reads with all fields", "[core][io]") {
  const Problem p = parseProblem(kFormatExample, "example");
  REQUIRE(p.arms.size() == 2);
  CHECK(p.arms[0].name == "left");
  CHECK(p.arms[0].reach.box.has_value());
  CHECK_FALSE(p.arms[1].reach.box.has_value());
  REQUIRE(p.numObjects() == 1);
  CHECK(p.objects[0].goal.x == 0.7);
  CHECK(p.obstacles.at(0).polygon.size() == 4);
  // o0's goal x = 0.7 is beyond the left arm's reach: only the right arm reaches it.
  CHECK_FALSE(p.reaches(0, 0));
  CHECK(p.reaches(1, 0));
  // Canonical text reads back to the same canonical text.
  CHECK(formatProblem(parseProblem(formatProblem(p))) == formatProblem(p));
}

TEST_CASE("io: defaults and optional yaw", "[core][io]") {
  const Problem p = parseProblem(R"({"format": "duet.problem/1", "domain": "picker",
    "table": {"min": [0, 0], "max": [2, 1]},
    "arms": [{"name": "a", "home": [-0.1, 0.5], "radius": 0}, {"name": "b", "home": [2.1, 0.5, 3.14], "radius": 0}],
    "objects": [{"name": "x", "start": [0.5, 0.5, 1.57], "goal": [1.5, 0.5]}]})");
  CHECK(p.cost.per_unit == 1.0);
  CHECK(p.cost.pick_drop == 0.0);
  CHECK(p.objects[0].radius == 0.0);
  CHECK(p.objects[0].start.yaw == 1.57);
  CHECK_FALSE(p.objects[0].goal.yaw.has_value());
  CHECK(p.obstacles.empty());
}

TEST_CASE("io: errors carry file, pointer and value", "[core][io]") {
  try {
    parseProblem(R"({"format": "duet.problem/1", "domain": "picker", "table": {"min": [0, 0], "max": [1, 1]},
      "arms": [{"name": "a", "home": [0, 0], "radius": 0}, {"name": "b", "home": [1, 1], "radius": -0.5}],
      "objects": []})", "f.json");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.file() == "f.json");
    CHECK(e.pointer() == "/arms/1/radius");
    CHECK(e.value() == "-0.5");
    CHECK(std::string(e.what()).find("f.json: /arms/1/radius") == 0);
  }
}

TEST_CASE("io: zero objects is a valid problem with an empty plan", "[core][io]") {
  const Problem p = parseProblem(R"({"format": "duet.problem/1", "domain": "picker", "table": {"min": [0, 0], "max": [1, 1]},
      "arms": [{"name": "a", "home": [0, 0], "radius": 0}, {"name": "b", "home": [1, 1], "radius": 0}], "objects": []})");
  CHECK(p.numObjects() == 0);
  const Solution s = parseSolution(R"({"format": "duet.solution/1", "method": "none", "space": "paired",
      "status": "solved", "cost": 0, "operations": []})", p);
  CHECK(s.operations.empty());
  CHECK(planOf(s).numOperations() == 0);
}

TEST_CASE("io: solution round trip", "[core][io]") {
  const Problem p = parseProblem(kFormatExample);
  const char* text = R"({"format": "duet.solution/1", "method": "tom", "space": "paired", "status": "solved", "cost": 3.52,
    "operations": [
      {"kind": "transit",  "cost": 0.61, "arms": [{"path": [[0, -0.1, 0.5], [0.61, 0.1, 0.2]]}, {"path": [[0, 1.1, 0.5], [0.4, 0.8, 0.7]]}]},
      {"kind": "transfer", "cost": 0.63, "arms": [{"object": "o0", "path": [[0, 0.1, 0.2], [0.63, 0.7, 0.3]]}, {"object": null, "path": [[0, 1.1, 0.5]]}]}],
    "stats": {"time_s": 0.01, "planner_queries": 12}})";
  const Solution s = parseSolution(text, p);
  REQUIRE(s.operations.size() == 2);
  CHECK(s.operations[1].arms[0].object == 0);
  CHECK(s.operations[1].arms[1].object == kIdle);
  CHECK(s.stats.size() == 2);
  CHECK(s.stats[1].first == "planner_queries");
  const std::string canon = formatSolution(s, p);
  CHECK(formatSolution(parseSolution(canon, p), p) == canon);
  // The written file names its problem and the duet that wrote it.
  const Solution back = parseSolution(canon, p);
  CHECK(back.problem_sha256 == problemDigest(p));
  CHECK(back.problem_sha256.size() == 64);
  CHECK(back.duet_version.rfind("duet ", 0) == 0);
}

TEST_CASE("io: the problem digest follows the content, not the layout", "[core][io]") {
  const Problem p = parseProblem(kFormatExample);
  const Problem same = parseProblem(formatProblem(p));
  CHECK(problemDigest(p) == problemDigest(same));
  Problem other = p;
  other.cost.pick_drop += 0.01;
  CHECK(problemDigest(other) != problemDigest(p));
}

TEST_CASE("io: a malformed problem_sha256 is refused with its pointer", "[core][io]") {
  const Problem p = parseProblem(kFormatExample);
  const char* text = R"({"format": "duet.solution/1", "problem_sha256": "xyz", "method": "tom", "space": "paired",
    "status": "no_plan", "operations": []})";
  try {
    (void)parseSolution(text, p);
    FAIL("accepted a bad digest");
  } catch (const InputError& e) {
    CHECK(e.pointer() == "/problem_sha256");
  }
}
