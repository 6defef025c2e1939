// The Kuka domain in core: problem and solution files (fields, canonical text, every
// validation error naming file, pointer and value), the placement rectangle against a
// brute-force search, and the generator (golden file, validity of many instances,
// the hooks, errors).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/core/kuka_generator.h"

#include <nlohmann/json.hpp>

using namespace duet::core;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A hand-written two-object instance (numbers chosen by hand, not generated).
const char* kKukaExample = R"({"format": "duet.problem/1", "domain": "kuka",
 "table": {"min": [-0.75, -0.6], "max": [0.75, 0.6]},
 "arms": [{"name": "left", "base": {"x": -0.55, "y": 0, "z": 0, "yaw": 0},
           "home_joints": [0, 0, 0, 0, 0, 0, 0], "home": [-0.55, 0, 1.456],
           "reach": {"min": [-0.1, -0.25], "max": [0.1, 0.25]}},
          {"name": "right", "base": {"x": 0.55, "y": 0, "yaw": 3.141592653589793},
           "home_joints": [0.5, -1.0, 0, 1.2, 0, -0.3, 3.0], "home": [0.5, 0.1, 1.2]}],
 "objects": [{"name": "a", "start": {"x": -0.05, "y": -0.1, "z": 0, "yaw": 0.3}, "goal": {"x": 0.05, "y": 0.1}, "size": [0.05, 0.05, 0.1]},
             {"name": "b", "start": {"x": 0.05, "y": -0.1, "yaw": -1}, "goal": {"x": -0.05, "y": 0.1}, "size": [0.04, 0.06, 0.08]}],
 "blocks": [{"centre": {"x": 0, "y": 0.4, "z": 0.1, "yaw": 0.5}, "size": [0.1, 0.1, 0.2]}],
 "cost": {"per_unit": 1.0, "pick_drop": 0.1}})";

nlohmann::ordered_json exampleJson() { return nlohmann::ordered_json::parse(kKukaExample); }

// The InputError of parsing `doc` (FAIL when there is none).
InputError errorOf(const nlohmann::ordered_json& doc) {
  try {
    parseProblem(doc.dump(), "k.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << doc.dump());
  throw;  // not reached
}

void expectError(const nlohmann::ordered_json& doc, const std::string& pointer, const std::string& part) {
  const InputError e = errorOf(doc);
  INFO(e.what());
  CHECK(e.file() == "k.json");
  CHECK(e.pointer() == pointer);
  CHECK(std::string(e.what()).find(part) != std::string::npos);
}

// The tool point of an arm standing straight up (q = 0): the flange 1.306 m above the
// base, the tool 0.15 m further (geometry/kuka_arm.h). Only for q = 0.
Point3 straightUpTool(const Problem& p, int arm) {
  const Pose& b = p.arms[static_cast<std::size_t>(arm)].base;
  return {b.x, b.y, b.z + 1.306 + 0.15};
}

KukaGeneratorOptions options(int n, std::uint64_t seed) {
  KukaGeneratorOptions o;
  o.objects = n;
  o.seed = seed;
  o.home_tool_point = straightUpTool;
  o.home_joints = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // what the stand-in hook computes
  return o;
}

}  // namespace

TEST_CASE("kuka io: the hand-written example reads with all fields", "[core][io][kuka]") {
  const Problem p = parseProblem(kKukaExample, "example");
  CHECK(p.domain == Domain::kKuka);
  REQUIRE(p.arms.size() == 2);
  CHECK(p.arms[0].base.x == -0.55);
  CHECK(p.arms[1].base.yaw == 3.141592653589793);
  CHECK(p.arms[1].base.z == 0.0);  // absent z
  REQUIRE(p.arms[1].home_joints.size() == 7);
  CHECK(p.arms[1].home_joints[6] == 3.0);
  CHECK(p.arms[0].home == Pose{-0.55, 0.0, 1.456, std::nullopt});
  CHECK(p.arms[0].reach.box.has_value());
  REQUIRE(p.numObjects() == 2);
  CHECK(p.objects[0].start.yaw == 0.3);
  CHECK(p.objects[0].goal.yaw == 0.0);  // absent yaw reads as 0
  CHECK(p.objects[1].size == std::array<double, 3>{0.04, 0.06, 0.08});
  // The footprint radius is the circumscribed circle of the base rectangle.
  CHECK(p.objects[1].radius == Approx(0.5 * std::hypot(0.04, 0.06)).epsilon(1e-15));
  REQUIRE(p.blocks.size() == 1);
  CHECK(p.blocks[0].centre.z == 0.1);
  CHECK(p.blocks[0].size[2] == 0.2);
  CHECK(p.obstacles.empty());
  CHECK(p.cost.pick_drop == 0.1);
  // Canonical text: reads back to itself, and keeps the Kuka fields.
  const std::string text = formatProblem(p);
  CHECK(formatProblem(parseProblem(text)) == text);
  CHECK(text.find("\"home_joints\":[0.5,-1.0,0.0,1.2,0.0,-0.3,3.0]") != std::string::npos);
  CHECK(text.find("\"blocks\"") != std::string::npos);
  CHECK(text.find("\"obstacles\"") == std::string::npos);
  CHECK(text.find("\"radius\"") == std::string::npos);
}

TEST_CASE("kuka io: grasp point and joint limits", "[core][kuka]") {
  const Point3 g = kukaGraspPoint(Pose{0.1, -0.2, 0.05, 1.0}, {0.05, 0.05, 0.1});
  CHECK(g == Point3{0.1, -0.2, 0.05 + 0.1});
  CHECK(kukaJointLimit(0) == Approx(170.0 * kPi / 180.0));
  CHECK(kukaJointLimit(6) == Approx(175.0 * kPi / 180.0));
  CHECK_THROWS_AS(kukaJointLimit(7), ModelError);
}

TEST_CASE("kuka io: validation errors name the pointer and the value", "[core][io][kuka]") {
  using J = nlohmann::ordered_json;
  {
    J d = exampleJson();
    d["arms"][0]["home_joints"][3] = 2.2;  // joint 4: limit 120 deg = 2.0944 rad
    const InputError e = errorOf(d);
    CHECK(e.pointer() == "/arms/0/home_joints/3");
    CHECK(e.value() == "2.2");
    CHECK(std::string(e.what()).find("joint 4") != std::string::npos);
  }
  {
    J d = exampleJson();
    d["arms"][1]["home_joints"][6] = -3.06;  // joint 7: limit 175 deg = 3.0543 rad
    expectError(d, "/arms/1/home_joints/6", "175 deg");
  }
  {
    J d = exampleJson();
    d["arms"][0]["home_joints"] = J::array({0, 0, 0});
    expectError(d, "/arms/0/home_joints", "7 joint angles");
  }
  {
    J d = exampleJson();
    d["arms"][0].erase("base");
    expectError(d, "/arms/0/base", "missing");
  }
  {
    J d = exampleJson();
    d["arms"][0]["base"] = J::array({0, 0, 0});
    expectError(d, "/arms/0/base", "expected a pose");
  }
  {
    J d = exampleJson();
    d["arms"][0]["home"] = J::array({0, 0});
    expectError(d, "/arms/0/home", "[x, y, z]");
  }
  {
    J d = exampleJson();
    d["arms"][0]["radius"] = 0.1;  // a picker field
    expectError(d, "/arms/0/radius", "unknown field");
  }
  {
    J d = exampleJson();
    d["objects"][1]["size"][2] = 0.0;
    expectError(d, "/objects/1/size/2", "must be > 0");
  }
  {
    J d = exampleJson();
    d["objects"][1].erase("size");
    expectError(d, "/objects/1/size", "missing");
  }
  {
    J d = exampleJson();
    d["objects"][0]["goal"]["z"] = -0.01;
    expectError(d, "/objects/0/goal/z", "below the table");
  }
  {
    J d = exampleJson();
    d["objects"][0]["goal"]["w"] = 1;
    expectError(d, "/objects/0/goal/w", "unknown field");
  }
  {
    J d = exampleJson();
    d["blocks"][0]["size"] = J::array({0.1, -0.1, 0.2});
    expectError(d, "/blocks/0/size/1", "must be > 0");
  }
  {
    J d = exampleJson();
    d["obstacles"] = J::array();
    expectError(d, "/obstacles", "blocks");
  }
  {
    // A picker file has no blocks.
    J d =
        J::parse(R"({"format": "duet.problem/1", "domain": "picker", "table": {"min": [0, 0], "max": [1, 1]},
      "arms": [{"name": "a", "home": [0, 0], "radius": 0}, {"name": "b", "home": [1, 1], "radius": 0}],
      "objects": [], "blocks": []})");
    expectError(d, "/blocks", "unknown field");
  }
  {
    // Object footprints: b's start is 0.06 from a's start; the radii sum to
    // 0.5 hypot(0.05, 0.05) + 0.5 hypot(0.04, 0.06) = 0.0714 > 0.06: not monotone.
    J d = exampleJson();
    d["objects"][1]["start"] = J::parse(R"({"x": 0.01, "y": -0.1})");
    expectError(d, "/objects/1/start", "not monotone");
  }
  {
    J d = exampleJson();
    d["objects"][0]["start"]["x"] = 0.74;  // footprint radius 0.035 beyond the table edge 0.75
    expectError(d, "/objects/0/start", "not inside the table");
  }
}

TEST_CASE("kuka io: 7-joint waypoints in solutions", "[core][io][kuka]") {
  const Problem p = parseProblem(kKukaExample);
  const char* text =
      R"({"format": "duet.solution/1", "method": "hand", "space": "general", "status": "solved", "cost": 1,
    "operations": [{"kind": "transit", "cost": 1, "arms": [
      {"path": [[0, 0, 0, 0, 0, 0, 0, 0], [1, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]]},
      {"path": [[0, 0.5, -1.0, 0, 1.2, 0, -0.3, 3.0]]}]}]})";
  const Solution s = parseSolution(text, p);
  REQUIRE(s.operations.size() == 1);
  REQUIRE(s.operations[0].arms[0].path.size() == 2);
  CHECK(s.operations[0].arms[0].path[1].q.size() == 7);
  CHECK(s.operations[0].arms[0].path[1].q[6] == 0.7);
  CHECK(arcLength(s.operations[0].arms[0].path) ==
        Approx(std::sqrt(0.01 + 0.04 + 0.09 + 0.16 + 0.25 + 0.36 + 0.49)));
  const std::string canon = formatSolution(s, p);
  CHECK(formatSolution(parseSolution(canon, p), p) == canon);
  // A picker-shaped waypoint is refused with the Kuka shape named.
  std::string bad = text;
  const std::string home_waypoint = "[0, 0.5, -1.0, 0, 1.2, 0, -0.3, 3.0]";
  bad.replace(bad.find(home_waypoint), home_waypoint.size(), "[0, 0.5, -1.0]");
  try {
    parseSolution(bad, p, "s.json");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.pointer() == "/operations/0/arms/1/path/0");
    CHECK(std::string(e.what()).find("q1, ..., q7") != std::string::npos);
  }
}

// --- the placement rectangle ------------------------------------------------------------

namespace {

// Is the centred rectangle [-a, a] x [-b, b] inside both annuli? Checked on 400 points
// of its boundary: the outer discs are convex (corners suffice, and are sampled), and an
// inner disc, centred outside the rectangle, meets it only by crossing its boundary.
bool rectangleInside(double a, double b, double h, double inner, double outer) {
  const int k = 100;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i <= k; ++i) {
      const double u = -1.0 + 2.0 * i / k;
      const double x = side < 2 ? u * a : (side == 2 ? -a : a);
      const double y = side < 2 ? (side == 0 ? -b : b) : u * b;
      for (double bx : {-h, h}) {
        const double d = std::hypot(x - bx, y);
        if (d < inner - 1e-12 || d > outer + 1e-12) return false;
      }
    }
  }
  return true;
}

}  // namespace

TEST_CASE("kuka generator: the placement rectangle is the largest centred one (brute force)",
          "[core][generator][kuka]") {
  struct Case {
    double d, inner, outer;
  };
  // The paper's setup, then one where the inner circles cap the width.
  for (const Case c : {Case{1.1, 0.40, 0.70}, Case{1.0, 0.45, 0.80}}) {
    const Box2 r = kukaPlacementRectangle(c.d, c.inner, c.outer);
    const double a = r.max.x, b = r.max.y, h = 0.5 * c.d;
    CHECK(r.min.x == -a);
    CHECK(r.min.y == -b);
    CHECK(rectangleInside(a, b, h, c.inner, c.outer));
    // Brute force: for each half width on a grid, the largest feasible half height by
    // bisection; the best area must not beat ours by more than the grid's resolution.
    double best = 0.0;
    for (double ta = 0.0005; ta < h; ta += 0.0005) {
      if (!rectangleInside(ta, 1e-9, h, c.inner, c.outer)) continue;
      double lo = 0.0, hi = c.outer;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (rectangleInside(ta, mid, h, c.inner, c.outer) ? lo : hi) = mid;
      }
      best = std::max(best, 4.0 * ta * lo);
    }
    INFO("d " << c.d << ": ours " << 4 * a * b << ", brute force " << best);
    CHECK(4.0 * a * b >= best * (1.0 - 1e-3));
    CHECK(4.0 * a * b <= best * (1.0 + 1e-3));
  }
  CHECK_THROWS_AS(kukaPlacementRectangle(1.1, 0.6, 0.7), ModelError);  // inner >= d/2
  CHECK_THROWS_AS(kukaPlacementRectangle(1.1, 0.2, 0.5), ModelError);  // outer <= d/2
  CHECK_THROWS_AS(kukaPlacementRectangle(-1.0, 0.2, 0.5), ModelError);
}

// --- the generator ----------------------------------------------------------------------

TEST_CASE("kuka generator: golden file for one seed", "[core][generator][kuka]") {
  KukaGeneratorOptions o = options(4, 2026);
  o.blocks = 2;
  o.pick_drop = 0.05;
  const std::string path = std::string(DUET_TEST_DATA_DIR) + "/kuka-n4-s2026.json";
  const std::string text = formatProblem(generateKuka(o));
  if (std::getenv("DUET_WRITE_GOLDEN") != nullptr) std::ofstream(path) << text;  // regenerate on purpose only
  CHECK(text == readTextFile(path));
  o.seed = 2027;
  CHECK(formatProblem(generateKuka(o)) != text);
}

TEST_CASE("kuka generator: instances pass the reader, lie in the rectangle, keep off blocks",
          "[core][generator][kuka]") {
  const Box2 rect = kukaPlacementRectangle(1.1, 0.40, 0.70);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    KukaGeneratorOptions o = options(static_cast<int>(seed % 5), seed);
    o.blocks = static_cast<int>(seed % 4);
    if (seed % 5 == 3) o.object_size = {0.03, 0.06, 0.12};
    const Problem p = generateKuka(o);
    REQUIRE(p.numObjects() == o.objects);
    REQUIRE(static_cast<int>(p.blocks.size()) == o.blocks);
    CHECK(p.arms[0].base == Pose{-0.55, 0.0, 0.0, 0.0});
    CHECK(p.arms[1].base.x == 0.55);
    CHECK(p.arms[1].base.yaw == Approx(kPi));
    for (const Object& obj : p.objects) {
      for (const Pose& q : {obj.start, obj.goal}) {
        CHECK(rect.containsDisc(q.planar(), obj.radius));
        CHECK(q.z == 0.0);
        REQUIRE(q.yaw.has_value());
        CHECK(std::abs(*q.yaw) <= kPi + 1e-6);
        for (const Block& b : p.blocks) {
          // Independent of the generator's own test: centre distance vs both radii.
          const double d = std::hypot(q.x - b.centre.x, q.y - b.centre.y);
          CHECK(d >= obj.radius + 0.5 * std::hypot(b.size[0], b.size[1]));
        }
      }
    }
    for (const Block& b : p.blocks) {
      CHECK(b.centre.z == 0.5 * b.size[2]);  // standing on the table
      // Off the placement rectangle: the rectangle's nearest point is outside the footprint circle.
      const double nx = std::clamp(b.centre.x, rect.min.x, rect.max.x),
                   ny = std::clamp(b.centre.y, rect.min.y, rect.max.y);
      CHECK(std::hypot(b.centre.x - nx, b.centre.y - ny) >= 0.5 * std::hypot(b.size[0], b.size[1]));
    }
    const std::string text = formatProblem(p);
    Problem back;
    REQUIRE_NOTHROW(back = parseProblem(text, "seed " + std::to_string(seed)));  // monotone, reached
    CHECK(formatProblem(back) == text);
  }
}

TEST_CASE("kuka generator: the reachability hook is asked and obeyed", "[core][generator][kuka]") {
  KukaGeneratorOptions o = options(4, 7);
  int asked = 0;
  // Refuses every pose whose yaw exceeds 1: the generator must resample those.
  o.pose_reachable = [&](const Problem& p, const Pose& q, const std::array<double, 3>& size) {
    ++asked;
    CHECK(p.arms.size() == 2);
    CHECK(size == o.object_size);
    return *q.yaw <= 1.0;
  };
  const Problem p = generateKuka(o);
  CHECK(asked >= 2 * o.objects);
  for (const Object& obj : p.objects) {
    CHECK(*obj.start.yaw <= 1.0);
    CHECK(*obj.goal.yaw <= 1.0);
  }
  // A hook that refuses everything ends in an error, not a loop.
  o.pose_reachable = [](const Problem&, const Pose&, const std::array<double, 3>&) { return false; };
  o.max_attempts = 50;
  CHECK_THROWS_AS(generateKuka(o), ModelError);
}

TEST_CASE("kuka generator: the footprint lattice is a packing in the region", "[core][generator][kuka]") {
  const Box2 rect = kukaPlacementRectangle(1.1, 0.40, 0.70);
  for (const std::array<double, 3>& size :
       {std::array<double, 3>{0.05, 0.05, 0.10}, {0.03, 0.06, 0.12}, {0.02, 0.02, 0.05}}) {
    const double r = cuboidFootprintRadius(size);
    const std::vector<Point2> pts = kukaFootprintLattice(rect, r);
    // At least the square grid of pitch 2r fits.
    const auto across = [&](double w) {
      return static_cast<std::size_t>(std::floor((w - 2.0 * r - 2e-5) / (2.0 * r + 1e-5))) + 1;
    };
    CHECK(pts.size() >= across(rect.max.x - rect.min.x) * across(rect.max.y - rect.min.y));
    for (std::size_t a = 0; a < pts.size(); ++a) {
      CHECK(rect.containsDisc(pts[a], r));
      for (std::size_t b = a + 1; b < pts.size(); ++b)
        CHECK(std::hypot(pts[a].x - pts[b].x, pts[a].y - pts[b].y) >= 2.0 * r);
    }
  }
  // The paper's rectangle and 0.05 m cubes: 20 slots (3 staggered columns, 7 + 6 + 7).
  CHECK(kukaFootprintLattice(rect, cuboidFootprintRadius({0.05, 0.05, 0.10})).size() >= 20);
}

TEST_CASE("kuka generator: n = 12 is placed for every seed 1..20", "[core][generator][kuka]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Problem p = generateKuka(options(12, seed));
    REQUIRE(p.numObjects() == 12);
    Problem back;
    REQUIRE_NOTHROW(back = parseProblem(formatProblem(p), "seed " + std::to_string(seed)));  // monotone
    int in_place = 0;
    for (const Object& obj : p.objects) in_place += obj.start.x == obj.goal.x && obj.start.y == obj.goal.y;
    // 24 footprints do not fit in 20 slots: at least 4 objects turn in place; no more are needed.
    CHECK(in_place <= 4);
    CHECK(generateKuka(options(12, seed)).objects.size() == 12);
    CHECK(formatProblem(generateKuka(options(12, seed))) == formatProblem(p));  // deterministic
  }
}

TEST_CASE("kuka generator: reachability layout, every object reached by one arm only",
          "[core][generator][kuka]") {
  const Box2 rect = kukaPlacementRectangle(1.1, 0.40, 0.70);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    KukaGeneratorOptions o = options(static_cast<int>(2 + seed % 11), seed);
    o.layout = KukaLayout::kReachability;
    o.blocks = static_cast<int>(seed % 3);
    const Problem p = parseProblem(formatProblem(generateKuka(o)), "seed " + std::to_string(seed));
    REQUIRE(p.numObjects() == o.objects);
    std::array<int, 2> only{0, 0};
    for (int i = 0; i < p.numObjects(); ++i) {
      const Object& obj = p.objects[static_cast<std::size_t>(i)];
      CHECK(rect.containsDisc(obj.goal.planar(), obj.radius));  // the middle table
      // The start is within the annulus of one base and beyond the outer radius of the other.
      const double d0 = std::hypot(obj.start.x + 0.55, obj.start.y),
                   d1 = std::hypot(obj.start.x - 0.55, obj.start.y);
      CHECK(std::min(d0, d1) >= 0.40);
      CHECK(std::min(d0, d1) <= 0.70);
      CHECK(std::max(d0, d1) > 0.70);
      CHECK(p.reaches(0, i) != p.reaches(1, i));
      ++only[p.reaches(0, i) ? 0 : 1];
    }
    // No single-arm plan: each arm misses some object.
    CHECK(only[0] >= 1);
    CHECK(only[1] >= 1);
  }
  KukaGeneratorOptions o = options(1, 1);
  o.layout = KukaLayout::kReachability;
  CHECK_THROWS_AS(generateKuka(o), ModelError);  // one object cannot be on both side tables
}

TEST_CASE("kuka generator: errors for bad options and crowded rectangles", "[core][generator][kuka]") {
  KukaGeneratorOptions o = options(40, 1);  // 80 footprints of radius 0.035 cannot fit 0.2 x 0.5 m
  o.max_attempts = 200;
  CHECK_THROWS_AS(generateKuka(o), ModelError);
  o = options(2, 1);
  o.home_tool_point = nullptr;
  CHECK_THROWS_AS(generateKuka(o), ModelError);
  o = options(2, 1);
  o.home_joints[1] = 2.2;  // beyond 120 deg
  CHECK_THROWS_AS(generateKuka(o), ModelError);
  o = options(2, 1);
  o.object_size = {0.05, 0.0, 0.1};
  CHECK_THROWS_AS(generateKuka(o), ModelError);
  o = options(-1, 1);
  CHECK_THROWS_AS(generateKuka(o), ModelError);
}
