// Readers and writers of duet.problem/1 and duet.solution/1 (see io.h and
// docs/problem-format.md).
#include "duet/core/io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include "duet/base/sha256.h"
#include "duet/base/version.h"

namespace duet::core {
namespace {

using Json = nlohmann::ordered_json;  // keeps the order of stats
using OrderedJson = nlohmann::ordered_json;

// Short JSON rendering of a value for messages.
std::string render(const Json& j) {
  std::string s = j.dump();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

std::string typeName(const Json& j) {
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  if (j.is_array()) return "an array";
  return "an object";
}

// Walks a parsed document, throwing InputError with the file and JSON pointer.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& ptr, const std::string& what,
                         const std::string& value = {}) const {
    throw InputError(file_, ptr, what, value);
  }
  [[noreturn]] void failValue(const std::string& ptr, const std::string& what, const Json& j) const {
    fail(ptr, what, render(j));
  }

  // JSON has no literal for infinity, but a number like 1e999 overflows a double;
  // nlohmann then throws without a position. Such a literal is replaced by a marker
  // string and reported by number() with its JSON pointer.
  static constexpr std::string_view kOverflowMarker = "__duet_overflow__";

  Json parse(std::string_view original) const {
    try {
      return parseOnce(original);  // the common case: no copy of the text
    } catch (const Json::out_of_range& e) {
      if (e.id != 406) throw InputError(file_, "", std::string("malformed JSON: ") + e.what());
    }
    std::string text(original);
    for (int round = 0; round < 1000; ++round) {
      try {
        return parseOnce(text);
      } catch (const Json::out_of_range& e) {
        const std::string msg = e.what();
        const auto q0 = msg.find('\''), q1 = msg.rfind('\'');
        if (e.id != 406 || q0 == std::string::npos || q1 <= q0)
          throw InputError(file_, "", "malformed JSON: " + msg);
        const std::string literal = msg.substr(q0 + 1, q1 - q0 - 1);
        const std::size_t at = findNumberToken(text, literal);
        if (at == std::string::npos) throw InputError(file_, "", "number " + literal + " is not finite");
        text.replace(at, literal.size(), "\"" + std::string(kOverflowMarker) + literal + "\"");
      }
    }
    throw InputError(file_, "", "too many non-finite numbers");
  }

  // Position of `literal` as a whole token in `text`, or npos.
  static std::size_t findNumberToken(const std::string& text, const std::string& literal) {
    auto boundary = [](char c) {
      return c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}' ||
             std::isspace(static_cast<unsigned char>(c));
    };
    for (std::size_t at = text.find(literal); at != std::string::npos; at = text.find(literal, at + 1)) {
      const bool left = at == 0 || boundary(text[at - 1]);
      const bool right = at + literal.size() == text.size() || boundary(text[at + literal.size()]);
      if (left && right) return at;
    }
    return std::string::npos;
  }

  Json parseOnce(std::string_view text) const {
    try {
      // A document nested deeper than kMaxJsonDepth (arrays and objects) is refused
      // as the parser reaches that depth: the formats need 6, and a deep nesting would
      // otherwise cost memory and, in anything that walks the tree recursively, the stack.
      const auto limit_depth = [this](int depth, Json::parse_event_t, Json&) {
        if (depth > kMaxJsonDepth) {
          throw InputError(file_, "", "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        }
        return true;
      };
      return Json::parse(text.begin(), text.end(), limit_depth);
    } catch (const Json::parse_error& e) {
      // Translate the byte offset into line and column (1-based).
      std::size_t line = 1, col = 1;
      const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
      for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
          ++line;
          col = 1;
        } else {
          ++col;
        }
      }
      std::string msg = e.what();
      if (auto p = msg.find(": "); p != std::string::npos)
        msg = msg.substr(p + 2);  // drop "[json.exception...] parse error at line..."
      if (auto p = msg.find(": "); msg.rfind("syntax error", 0) != 0 && p != std::string::npos)
        msg = msg.substr(p + 2);
      throw InputError(
          file_, "",
          "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + msg);
    }
  }

  void expectObject(const Json& j, const std::string& ptr) const {
    if (!j.is_object()) failValue(ptr, "expected an object, got " + typeName(j), j);
  }
  // Reject fields other than `allowed` (an object is expected).
  void onlyFields(const Json& j, const std::string& ptr, std::initializer_list<const char*> allowed) const {
    expectObject(j, ptr);
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        failValue(ptr + "/" + it.key(), "unknown field '" + it.key() + "' (allowed: " + list + ")",
                  it.value());
      }
    }
  }
  const Json& required(const Json& j, const std::string& ptr, const char* key) const {
    auto it = j.find(key);
    if (it == j.end()) fail(ptr + "/" + key, std::string("missing required field '") + key + "'");
    return *it;
  }
  const Json* optional(const Json& j, const char* key) const {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  double number(const Json& j, const std::string& ptr) const {
    if (j.is_string() && j.get_ref<const std::string&>().rfind(kOverflowMarker, 0) == 0) {
      fail(ptr, "number is not finite (it overflows a double)",
           j.get<std::string>().substr(kOverflowMarker.size()));
    }
    if (!j.is_number()) failValue(ptr, "expected a number, got " + typeName(j), j);
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(ptr, "number is not finite", j.dump());
    return v;
  }
  double positive(const Json& j, const std::string& ptr, const char* what) const {
    const double v = number(j, ptr);
    if (!(v > 0.0)) failValue(ptr, std::string(what) + " must be > 0", j);
    return v;
  }
  double nonNegative(const Json& j, const std::string& ptr, const char* what) const {
    const double v = number(j, ptr);
    if (v < 0.0) failValue(ptr, std::string("negative ") + what + " (must be >= 0)", j);
    return v;
  }
  std::string string(const Json& j, const std::string& ptr) const {
    if (!j.is_string()) failValue(ptr, "expected a string, got " + typeName(j), j);
    return j.get<std::string>();
  }
  const Json& array(const Json& j, const std::string& ptr) const {
    if (!j.is_array()) failValue(ptr, "expected an array, got " + typeName(j), j);
    return j;
  }
  Point2 point(const Json& j, const std::string& ptr) const {
    if (!j.is_array() || j.size() != 2) failValue(ptr, "expected a point [x, y]", j);
    return {number(j[0], ptr + "/0"), number(j[1], ptr + "/1")};
  }
  // Planar pose [x, y] or [x, y, yaw].
  Pose pose(const Json& j, const std::string& ptr) const {
    if (!j.is_array() || j.size() < 2 || j.size() > 3)
      failValue(ptr, "expected a pose [x, y] or [x, y, yaw]", j);
    Pose p;
    p.x = number(j[0], ptr + "/0");
    p.y = number(j[1], ptr + "/1");
    if (j.size() == 3) p.yaw = number(j[2], ptr + "/2");
    return p;
  }
  // Kuka pose {"x", "y", "z", "yaw"}: x and y required, z and yaw default 0 (yaw is
  // always set, so that the canonical text writes it).
  Pose pose3(const Json& j, const std::string& ptr) const {
    if (!j.is_object()) failValue(ptr, "expected a pose {\"x\": .., \"y\": .., \"z\": .., \"yaw\": ..}", j);
    onlyFields(j, ptr, {"x", "y", "z", "yaw"});
    Pose p;
    p.x = number(required(j, ptr, "x"), ptr + "/x");
    p.y = number(required(j, ptr, "y"), ptr + "/y");
    if (const Json* z = optional(j, "z")) p.z = number(*z, ptr + "/z");
    p.yaw = 0.0;
    if (const Json* yaw = optional(j, "yaw")) p.yaw = number(*yaw, ptr + "/yaw");
    return p;
  }
  // A point [x, y, z].
  Point3 point3(const Json& j, const std::string& ptr) const {
    if (!j.is_array() || j.size() != 3) failValue(ptr, "expected a point [x, y, z]", j);
    return {number(j[0], ptr + "/0"), number(j[1], ptr + "/1"), number(j[2], ptr + "/2")};
  }
  // Cuboid extents [sx, sy, sz], each > 0.
  std::array<double, 3> size3(const Json& j, const std::string& ptr, const char* what) const {
    if (!j.is_array() || j.size() != 3)
      failValue(ptr, std::string("expected the ") + what + " size [sx, sy, sz]", j);
    std::array<double, 3> s{};
    for (std::size_t k = 0; k < 3; ++k) {
      s[k] = number(j[k], idxPtr(ptr, k));
      if (!(s[k] > 0.0)) failValue(idxPtr(ptr, k), std::string(what) + " extent must be > 0", j[k]);
    }
    return s;
  }
  // Seven joint angles (radians) within the LBR iiwa limits.
  std::vector<double> joints(const Json& j, const std::string& ptr) const {
    if (!j.is_array() || j.size() != static_cast<std::size_t>(kKukaJoints)) {
      failValue(ptr, "expected 7 joint angles [q1, ..., q7] (radians)", j);
    }
    std::vector<double> q;
    for (std::size_t k = 0; k < j.size(); ++k) {
      const double v = number(j[k], idxPtr(ptr, k));
      const double limit = kukaJointLimit(static_cast<int>(k));
      if (v < -limit || v > limit) {
        failValue(idxPtr(ptr, k),
                  "joint " + std::to_string(k + 1) + " angle outside the iiwa limit +-" +
                      std::to_string(static_cast<int>(kKukaJointLimitsDeg[k])) + " deg (+-" +
                      std::to_string(limit) + " rad)",
                  j[k]);
      }
      q.push_back(v);
    }
    return q;
  }
  static std::string idxPtr(const std::string& base, std::size_t i) { return base + "/" + std::to_string(i); }
  Box2 box(const Json& j, const std::string& ptr, const char* what) const {
    onlyFields(j, ptr, {"min", "max"});
    Box2 b{point(required(j, ptr, "min"), ptr + "/min"), point(required(j, ptr, "max"), ptr + "/max")};
    if (b.min.x > b.max.x || b.min.y > b.max.y) failValue(ptr, std::string(what) + " has min > max", j);
    return b;
  }
  void format(const Json& doc, const char* expected) const {
    const Json& f = required(doc, "", "format");
    const std::string s = string(f, "/format");
    if (s != expected) {
      const std::string family = std::string(expected).substr(0, std::string(expected).find('/'));
      if (s.rfind(family + "/", 0) == 0) {
        failValue("/format", "unsupported format version (this duet reads " + std::string(expected) + ")", f);
      }
      failValue("/format", std::string("not a ") + expected + " file", f);
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

std::string idx(const std::string& base, std::size_t i) { return base + "/" + std::to_string(i); }

// Picker arm: name, home pose [x, y(, yaw)], disc radius, optional reach.
Arm pickerArm(const Json& a, const std::string& ptr, const Reader& rd) {
  rd.onlyFields(a, ptr, {"name", "home", "radius", "reach", "max_speed", "max_accel"});
  Arm arm;
  arm.name = rd.string(rd.required(a, ptr, "name"), ptr + "/name");
  if (arm.name.empty()) rd.fail(ptr + "/name", "empty name", "\"\"");
  arm.home = rd.pose(rd.required(a, ptr, "home"), ptr + "/home");
  arm.radius = rd.nonNegative(rd.required(a, ptr, "radius"), ptr + "/radius", "radius");
  if (const Json* r = rd.optional(a, "reach")) arm.reach.box = rd.box(*r, ptr + "/reach", "reach");
  if (const Json* v = rd.optional(a, "max_speed"))
    arm.max_speed = rd.positive(*v, ptr + "/max_speed", "speed");
  if (const Json* v = rd.optional(a, "max_accel"))
    arm.max_accel = rd.positive(*v, ptr + "/max_accel", "acceleration");
  return arm;
}

// Kuka arm: name, base pose, home joints, home tool point, optional reach.
Arm kukaArm(const Json& a, const std::string& ptr, const Reader& rd) {
  rd.onlyFields(a, ptr, {"name", "base", "home_joints", "home", "reach", "joint_speed"});
  Arm arm;
  arm.name = rd.string(rd.required(a, ptr, "name"), ptr + "/name");
  if (arm.name.empty()) rd.fail(ptr + "/name", "empty name", "\"\"");
  arm.base = rd.pose3(rd.required(a, ptr, "base"), ptr + "/base");
  arm.home_joints = rd.joints(rd.required(a, ptr, "home_joints"), ptr + "/home_joints");
  const Point3 home = rd.point3(rd.required(a, ptr, "home"), ptr + "/home");
  arm.home = Pose{home.x, home.y, home.z, std::nullopt};
  if (const Json* r = rd.optional(a, "reach")) arm.reach.box = rd.box(*r, ptr + "/reach", "reach");
  if (const Json* v = rd.optional(a, "joint_speed")) {
    const std::string vptr = ptr + "/joint_speed";
    if (!v->is_array() || v->size() != static_cast<std::size_t>(kKukaJoints)) {
      rd.failValue(vptr, "expected 7 joint speed limits (rad/s)", *v);
    }
    for (std::size_t k = 0; k < v->size(); ++k)
      arm.joint_speed[k] = rd.positive((*v)[k], idx(vptr, k), "joint speed");
  }
  return arm;
}

Problem problemFromJson(const Json& doc, const Reader& rd) {
  rd.expectObject(doc, "");
  rd.format(doc, kProblemFormat);
  const Json* dom_field = rd.optional(doc, "domain");
  const bool kuka = dom_field && dom_field->is_string() && dom_field->get<std::string>() == "kuka";
  if (kuka && rd.optional(doc, "obstacles")) {
    rd.failValue("/obstacles", "the kuka domain has no polygon obstacles (its obstacles are 'blocks')",
                 doc["obstacles"]);
  }
  if (kuka) {
    rd.onlyFields(doc, "",
                  {"format", "comment", "domain", "table", "arms", "objects", "blocks", "cost", "timing"});
  } else {
    rd.onlyFields(doc, "",
                  {"format", "comment", "domain", "table", "arms", "objects", "obstacles", "cost", "timing"});
  }
  if (const Json* c = rd.optional(doc, "comment")) rd.string(*c, "/comment");
  Problem p;
  const Json& dom = rd.required(doc, "", "domain");
  const std::string d = rd.string(dom, "/domain");
  const std::optional<Domain> domain = duet::parseEnum<Domain>(d);
  if (!domain) rd.failValue("/domain", "unknown domain (known: " + duet::enumNameJoined<Domain>() + ")", dom);
  p.domain = *domain;

  p.table = rd.box(rd.required(doc, "", "table"), "/table", "table");
  if (!(p.table.min.x < p.table.max.x && p.table.min.y < p.table.max.y)) {
    rd.failValue("/table", "table has zero area", doc["table"]);
  }

  const Json& arms = rd.array(rd.required(doc, "", "arms"), "/arms");
  if (arms.size() != kNumArms) rd.failValue("/arms", "expected exactly 2 arms", arms);
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const std::string ptr = idx("/arms", i);
    p.arms.push_back(kuka ? kukaArm(arms[i], ptr, rd) : pickerArm(arms[i], ptr, rd));
  }
  if (p.arms[0].name == p.arms[1].name)
    rd.fail("/arms/1/name", "duplicate arm name", "\"" + p.arms[1].name + "\"");

  const Json& objs = rd.array(rd.required(doc, "", "objects"), "/objects");
  std::set<std::string> names;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const std::string ptr = idx("/objects", i);
    const Json& o = objs[i];
    if (kuka) {
      rd.onlyFields(o, ptr, {"name", "start", "goal", "size"});
    } else {
      rd.onlyFields(o, ptr, {"name", "start", "goal", "radius"});
    }
    Object obj;
    obj.name = rd.string(rd.required(o, ptr, "name"), ptr + "/name");
    if (obj.name.empty()) rd.fail(ptr + "/name", "empty name", "\"\"");
    if (!names.insert(obj.name).second)
      rd.fail(ptr + "/name", "duplicate object name", "\"" + obj.name + "\"");
    if (kuka) {
      obj.start = rd.pose3(rd.required(o, ptr, "start"), ptr + "/start");
      obj.goal = rd.pose3(rd.required(o, ptr, "goal"), ptr + "/goal");
      obj.size = rd.size3(rd.required(o, ptr, "size"), ptr + "/size", "object");
      obj.radius = cuboidFootprintRadius(obj.size);
      for (const char* which : {"start", "goal"}) {
        const Pose& q = std::string(which) == "start" ? obj.start : obj.goal;
        if (q.z < 0.0) {
          rd.failValue(ptr + "/" + which + "/z",
                       "object '" + obj.name + "' " + which + " is below the table top (z < 0)",
                       o[which]["z"]);
        }
      }
    } else {
      obj.start = rd.pose(rd.required(o, ptr, "start"), ptr + "/start");
      obj.goal = rd.pose(rd.required(o, ptr, "goal"), ptr + "/goal");
      if (const Json* r = rd.optional(o, "radius"))
        obj.radius = rd.nonNegative(*r, ptr + "/radius", "radius");
    }
    for (const char* which : {"start", "goal"}) {
      const Pose& q = std::string(which) == "start" ? obj.start : obj.goal;
      if (!p.table.containsDisc(q.planar(), obj.radius)) {
        rd.failValue(ptr + "/" + which,
                     "object '" + obj.name + "' " + which + " footprint is not inside the table", o[which]);
      }
    }
    p.objects.push_back(std::move(obj));
  }

  if (const Json* obs = rd.optional(doc, "obstacles")) {
    rd.array(*obs, "/obstacles");
    for (std::size_t i = 0; i < obs->size(); ++i) {
      const std::string ptr = idx("/obstacles", i);
      const Json& ob = (*obs)[i];
      rd.onlyFields(ob, ptr, {"polygon"});
      const Json& poly = rd.array(rd.required(ob, ptr, "polygon"), ptr + "/polygon");
      if (poly.size() < 3) rd.failValue(ptr + "/polygon", "a polygon needs at least 3 vertices", poly);
      Obstacle obstacle;
      for (std::size_t k = 0; k < poly.size(); ++k)
        obstacle.polygon.push_back(rd.point(poly[k], idx(ptr + "/polygon", k)));
      p.obstacles.push_back(std::move(obstacle));
    }
  }
  if (const Json* blocks = rd.optional(doc, "blocks")) {
    rd.array(*blocks, "/blocks");
    for (std::size_t i = 0; i < blocks->size(); ++i) {
      const std::string ptr = idx("/blocks", i);
      const Json& b = (*blocks)[i];
      rd.onlyFields(b, ptr, {"centre", "size"});
      Block block;
      block.centre = rd.pose3(rd.required(b, ptr, "centre"), ptr + "/centre");
      block.size = rd.size3(rd.required(b, ptr, "size"), ptr + "/size", "block");
      p.blocks.push_back(block);
    }
  }

  if (const Json* c = rd.optional(doc, "cost")) {
    rd.onlyFields(*c, "/cost", {"per_unit", "pick_drop"});
    if (const Json* v = rd.optional(*c, "per_unit"))
      p.cost.per_unit = rd.nonNegative(*v, "/cost/per_unit", "cost");
    if (const Json* v = rd.optional(*c, "pick_drop"))
      p.cost.pick_drop = rd.nonNegative(*v, "/cost/pick_drop", "cost");
  }

  if (const Json* t = rd.optional(doc, "timing")) {
    rd.onlyFields(*t, "/timing", {"dwell"});
    if (const Json* v = rd.optional(*t, "dwell"))
      p.timing.dwell = rd.nonNegative(*v, "/timing/dwell", "dwell time");
  }

  // Monotonicity: footprints of different objects (starts and goals) must not overlap.
  // Touching (distance == sum of radii) is allowed. O(n^2). In the Kuka domain the
  // footprint is the circle around the cuboid's base (cuboidFootprintRadius).
  for (std::size_t i = 0; i < p.objects.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const Object& a = p.objects[i];
      const Object& b = p.objects[j];
      for (int wa = 0; wa < 2; ++wa) {
        for (int wb = 0; wb < 2; ++wb) {
          const Pose& pa = wa == 0 ? a.start : a.goal;
          const Pose& pb = wb == 0 ? b.start : b.goal;
          // Plain arithmetic (footprintsOverlap), so the generators' test agrees exactly.
          if (footprintsOverlap(pa.planar(), a.radius, pb.planar(), b.radius)) {
            const double dx = pa.x - pb.x, dy = pa.y - pb.y;
            const double dist = std::sqrt(dx * dx + dy * dy);
            const char* na = wa == 0 ? "start" : "goal";
            const char* nb = wb == 0 ? "start" : "goal";
            rd.failValue(idx("/objects", i) + "/" + na,
                         "the " + std::string(na) + " footprint of object '" + a.name + "' overlaps the " +
                             nb + " footprint of object '" + b.name + "' (centre distance " +
                             std::to_string(dist) + " < " + std::to_string(a.radius + b.radius) +
                             "): the instance is not monotone",
                         doc["objects"][i][na]);
          }
        }
      }
    }
  }
  for (int i = 0; i < p.numObjects(); ++i) {
    if (!p.reaches(0, i) && !p.reaches(1, i)) {
      rd.fail(idx("/objects", static_cast<std::size_t>(i)),
              "object '" + p.objects[static_cast<std::size_t>(i)].name +
                  "' is reached by no arm (an arm must reach both its start and its goal)");
    }
  }
  return p;
}

Solution solutionFromJson(const Json& doc, const Problem& problem, const Reader& rd) {
  rd.expectObject(doc, "");
  rd.format(doc, kSolutionFormat);
  rd.onlyFields(doc, "",
                {"format", "problem_sha256", "duet_version", "comment", "method", "space", "status", "cost",
                 "operations", "schedule", "stats"});
  if (const Json* c = rd.optional(doc, "comment")) rd.string(*c, "/comment");
  Solution s;
  if (const Json* d = rd.optional(doc, "problem_sha256")) {
    s.problem_sha256 = rd.string(*d, "/problem_sha256");
    const bool hex = s.problem_sha256.size() == 64 &&
                     s.problem_sha256.find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!hex) rd.failValue("/problem_sha256", "expected 64 lower-case hexadecimal digits (SHA-256)", *d);
  }
  if (const Json* v = rd.optional(doc, "duet_version")) s.duet_version = rd.string(*v, "/duet_version");
  s.method = rd.string(rd.required(doc, "", "method"), "/method");
  const Json& sp = rd.required(doc, "", "space");
  auto space = duet::parseEnum<core::PlanSpace>(rd.string(sp, "/space"));
  if (!space) rd.failValue("/space", "unknown plan space (" + duet::enumNameJoined<PlanSpace>() + ")", sp);
  s.space = *space;
  const Json& st = rd.required(doc, "", "status");
  auto status = duet::parseEnum<core::SolveStatus>(rd.string(st, "/status"));
  if (!status) rd.failValue("/status", "unknown status (" + duet::enumNameJoined<SolveStatus>() + ")", st);
  s.status = *status;
  if (const Json* c = rd.optional(doc, "cost"); c && !c->is_null()) s.cost = rd.number(*c, "/cost");
  if (s.status == SolveStatus::kSolved && !s.cost) rd.fail("/cost", "a solved solution needs a cost");
  // A stopped search (time_limit, interrupted) may carry its best plan; the other
  // statuses carry none.

  const Json& ops = rd.array(rd.required(doc, "", "operations"), "/operations");
  // Configurations: picker (x, y) of the disc centre; Kuka the 7 joint angles.
  const bool kuka = problem.domain == Domain::kKuka;
  const std::size_t dim = kuka ? static_cast<std::size_t>(kKukaJoints) : 2;
  const char* waypoint_shape = kuka ? "expected a waypoint [t, q1, ..., q7] (time and 7 joint angles)"
                                    : "expected a waypoint [t, x, y]";
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const std::string ptr = idx("/operations", i);
    const Json& o = ops[i];
    rd.onlyFields(o, ptr, {"kind", "cost", "arms"});
    Operation op;
    const Json& kind = rd.required(o, ptr, "kind");
    const std::optional<OperationKind> k = duet::parseEnum<OperationKind>(rd.string(kind, ptr + "/kind"));
    if (!k)
      rd.failValue(ptr + "/kind", "unknown operation kind (" + duet::enumNameJoined<OperationKind>() + ")",
                   kind);
    op.kind = *k;
    op.cost = rd.number(rd.required(o, ptr, "cost"), ptr + "/cost");
    const Json& arms = rd.array(rd.required(o, ptr, "arms"), ptr + "/arms");
    if (arms.size() != kNumArms) rd.failValue(ptr + "/arms", "expected exactly 2 arms", arms);
    for (std::size_t a = 0; a < kNumArms; ++a) {
      const std::string aptr = idx(ptr + "/arms", a);
      const Json& am = arms[a];
      if (op.kind == OperationKind::kTransfer) {
        rd.onlyFields(am, aptr, {"object", "path"});
        const Json& obj = rd.required(am, aptr, "object");
        if (!obj.is_null()) {
          const std::string name = rd.string(obj, aptr + "/object");
          const int index = problem.objectIndex(name);
          if (index < 0) rd.failValue(aptr + "/object", "unknown object '" + name + "'", obj);
          op.arms[a].object = index;
        }
      } else {
        rd.onlyFields(am, aptr, {"path"});
      }
      const Json& path = rd.array(rd.required(am, aptr, "path"), aptr + "/path");
      if (path.empty()) rd.failValue(aptr + "/path", "a path needs at least one waypoint", path);
      for (std::size_t w = 0; w < path.size(); ++w) {
        const std::string wptr = idx(aptr + "/path", w);
        const Json& wp = path[w];
        if (!wp.is_array() || wp.size() != dim + 1) rd.failValue(wptr, waypoint_shape, wp);
        Waypoint waypoint;
        waypoint.t = rd.number(wp[0], wptr + "/0");
        for (std::size_t d = 0; d < dim; ++d) waypoint.q.push_back(rd.number(wp[d + 1], idx(wptr, d + 1)));
        op.arms[a].path.push_back(std::move(waypoint));
      }
    }
    s.operations.push_back(std::move(op));
  }
  if (const Json* sch = rd.optional(doc, "schedule")) {
    rd.onlyFields(*sch, "/schedule", {"arms"});
    const Json& sarms = rd.array(rd.required(*sch, "/schedule", "arms"), "/schedule/arms");
    if (sarms.size() != kNumArms) rd.failValue("/schedule/arms", "expected exactly 2 arms", sarms);
    Schedule schedule;
    for (std::size_t a = 0; a < kNumArms; ++a) {
      const std::string aptr = idx("/schedule/arms", a);
      const Json& paths = rd.array(sarms[a], aptr);
      if (paths.size() != s.operations.size()) {
        rd.failValue(aptr, "expected one path per operation (" + std::to_string(s.operations.size()) + ")",
                     paths);
      }
      for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string pptr = idx(aptr, i);
        const Json& path = rd.array(paths[i], pptr);
        if (path.empty()) rd.failValue(pptr, "a path needs at least one waypoint", path);
        std::vector<Waypoint> timed;
        for (std::size_t w = 0; w < path.size(); ++w) {
          const std::string wptr = idx(pptr, w);
          const Json& wp = path[w];
          if (!wp.is_array() || wp.size() != dim + 1) rd.failValue(wptr, waypoint_shape, wp);
          Waypoint waypoint;
          waypoint.t = rd.number(wp[0], wptr + "/0");
          for (std::size_t d = 0; d < dim; ++d) waypoint.q.push_back(rd.number(wp[d + 1], idx(wptr, d + 1)));
          timed.push_back(std::move(waypoint));
        }
        schedule.arms[a].push_back(std::move(timed));
      }
    }
    s.schedule = std::move(schedule);
  }
  if (const Json* stats = rd.optional(doc, "stats")) {
    rd.expectObject(*stats, "/stats");
    for (auto it = stats->begin(); it != stats->end(); ++it) {
      s.stats.emplace_back(it.key(), rd.number(it.value(), "/stats/" + it.key()));
    }
  }
  return s;
}

// Canonical layout: containers nested less than `expand_depth` deep are written one
// member per line; deeper ones compactly on one line.
void layout(const OrderedJson& j, int depth, int expand_depth, std::string& out) {
  const bool container = j.is_object() || j.is_array();
  if (!container || depth >= expand_depth || j.empty()) {
    out += j.dump();
    return;
  }
  const std::string indent(static_cast<std::size_t>(2 * (depth + 1)), ' ');
  out += j.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) out += ",\n";
    first = false;
    out += indent;
    if (j.is_object()) out += OrderedJson(it.key()).dump() + ": ";
    layout(it.value(), depth + 1, expand_depth, out);
  }
  out += "\n" + std::string(static_cast<std::size_t>(2 * depth), ' ') + (j.is_object() ? "}" : "]");
}

OrderedJson poseJson(const Pose& p) {
  OrderedJson a = OrderedJson::array({p.x, p.y});
  if (p.yaw) a.push_back(*p.yaw);
  return a;
}
OrderedJson pointJson(Point2 p) { return OrderedJson::array({p.x, p.y}); }
OrderedJson pose3Json(const Pose& p) {
  return OrderedJson{{"x", p.x}, {"y", p.y}, {"z", p.z}, {"yaw", p.yaw.value_or(0.0)}};
}
OrderedJson sizeJson(const std::array<double, 3>& s) { return OrderedJson::array({s[0], s[1], s[2]}); }
OrderedJson pathJson(const std::vector<Waypoint>& p) {
  OrderedJson path = OrderedJson::array();
  for (const Waypoint& w : p) {
    OrderedJson wp = OrderedJson::array({w.t});
    for (double q : w.q) wp.push_back(q);
    path.push_back(std::move(wp));
  }
  return path;
}
OrderedJson boxJson(const Box2& b) {
  return OrderedJson{{"min", pointJson(b.min)}, {"max", pointJson(b.max)}};
}

}  // namespace

std::string readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the file for reading");
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxDocumentBytes) {
      throw InputError(path.string(), "",
                       "file of " + std::to_string(size) + " bytes, larger than the " +
                           std::to_string(kMaxDocumentBytes >> 20) + " MiB a duet document may have");
    }
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "", "error while reading the file");
  return ss.str();
}

Problem parseProblem(std::string_view text, const std::string& file) {
  Reader rd(file);
  return problemFromJson(rd.parse(text), rd);
}

Problem parseProblemFile(const std::filesystem::path& path) {
  return parseProblem(readTextFile(path), path.string());
}

Solution parseSolution(std::string_view text, const Problem& problem, const std::string& file) {
  Reader rd(file);
  return solutionFromJson(rd.parse(text), problem, rd);
}

Solution readSolutionFile(const std::filesystem::path& path, const Problem& problem) {
  return parseSolution(readTextFile(path), problem, path.string());
}

namespace {

// The arms, objects and blocks of a Kuka problem (docs/problem-format.md, "The kuka domain").
void addKukaParts(const Problem& p, OrderedJson& doc) {
  OrderedJson arms = OrderedJson::array();
  for (const Arm& a : p.arms) {
    OrderedJson joints = OrderedJson::array();
    for (double q : a.home_joints) joints.push_back(q);
    OrderedJson j{{"name", a.name},
                  {"base", pose3Json(a.base)},
                  {"home_joints", std::move(joints)},
                  {"home", OrderedJson::array({a.home.x, a.home.y, a.home.z})}};
    if (a.reach.box) j["reach"] = boxJson(*a.reach.box);
    // Optional time-model fields are written only when they differ from the defaults,
    // so that files without them keep their canonical text (and digest).
    if (a.joint_speed != Arm::kukaDefaultJointSpeeds()) {
      OrderedJson v = OrderedJson::array();
      for (double s : a.joint_speed) v.push_back(s);
      j["joint_speed"] = std::move(v);
    }
    arms.push_back(std::move(j));
  }
  doc["arms"] = std::move(arms);
  OrderedJson objs = OrderedJson::array();
  for (const Object& o : p.objects) {
    objs.push_back(OrderedJson{{"name", o.name},
                               {"start", pose3Json(o.start)},
                               {"goal", pose3Json(o.goal)},
                               {"size", sizeJson(o.size)}});
  }
  doc["objects"] = std::move(objs);
  OrderedJson blocks = OrderedJson::array();
  for (const Block& b : p.blocks)
    blocks.push_back(OrderedJson{{"centre", pose3Json(b.centre)}, {"size", sizeJson(b.size)}});
  doc["blocks"] = std::move(blocks);
}

// The arms, objects and obstacles of a picker problem.
void addPickerParts(const Problem& p, OrderedJson& doc) {
  OrderedJson arms = OrderedJson::array();
  for (const Arm& a : p.arms) {
    OrderedJson j{{"name", a.name}, {"home", poseJson(a.home)}, {"radius", a.radius}};
    if (a.reach.box) j["reach"] = boxJson(*a.reach.box);
    if (a.max_speed != kDefaultPickerMaxSpeed) j["max_speed"] = a.max_speed;
    if (a.max_accel) j["max_accel"] = *a.max_accel;
    arms.push_back(std::move(j));
  }
  doc["arms"] = std::move(arms);
  OrderedJson objs = OrderedJson::array();
  for (const Object& o : p.objects) {
    objs.push_back(OrderedJson{
        {"name", o.name}, {"start", poseJson(o.start)}, {"goal", poseJson(o.goal)}, {"radius", o.radius}});
  }
  doc["objects"] = std::move(objs);
  OrderedJson obs = OrderedJson::array();
  for (const Obstacle& o : p.obstacles) {
    OrderedJson poly = OrderedJson::array();
    for (Point2 v : o.polygon) poly.push_back(pointJson(v));
    obs.push_back(OrderedJson{{"polygon", std::move(poly)}});
  }
  doc["obstacles"] = std::move(obs);
}

}  // namespace

std::string formatProblem(const Problem& p) {
  OrderedJson doc;
  doc["format"] = kProblemFormat;
  doc["domain"] = duet::toString(p.domain);
  doc["table"] = boxJson(p.table);
  if (p.domain == Domain::kKuka) {
    addKukaParts(p, doc);
  } else {
    addPickerParts(p, doc);
  }
  doc["cost"] = OrderedJson{{"per_unit", p.cost.per_unit}, {"pick_drop", p.cost.pick_drop}};
  if (p.timing.dwell != Timing{}.dwell) doc["timing"] = OrderedJson{{"dwell", p.timing.dwell}};
  std::string out;
  layout(doc, 0, 2, out);
  return out + "\n";
}

std::string formatSolution(const Solution& s, const Problem& problem) {
  OrderedJson doc;
  doc["format"] = kSolutionFormat;
  doc["problem_sha256"] = problemDigest(problem);
  doc["duet_version"] = duet::versionLine();
  doc["method"] = s.method;
  doc["space"] = duet::toString(s.space);
  doc["status"] = duet::toString(s.status);
  doc["cost"] = s.cost ? OrderedJson(*s.cost) : OrderedJson(nullptr);
  OrderedJson ops = OrderedJson::array();
  for (const Operation& op : s.operations) {
    OrderedJson arms = OrderedJson::array();
    for (const ArmMotion& m : op.arms) {
      OrderedJson path = pathJson(m.path);
      OrderedJson arm;
      if (op.kind == OperationKind::kTransfer) {
        if (m.object == kIdle) {
          arm["object"] = nullptr;
        } else if (m.object >= 0 && m.object < problem.numObjects()) {
          arm["object"] = problem.objects[static_cast<std::size_t>(m.object)].name;
        } else {
          throw ModelError("formatSolution: object index " + std::to_string(m.object) + " out of range");
        }
      }
      arm["path"] = std::move(path);
      arms.push_back(std::move(arm));
    }
    ops.push_back(
        OrderedJson{{"kind", duet::toString(op.kind)}, {"cost", op.cost}, {"arms", std::move(arms)}});
  }
  doc["operations"] = std::move(ops);
  if (s.schedule) {
    OrderedJson sarms = OrderedJson::array();
    for (const auto& arm : s.schedule->arms) {
      OrderedJson paths = OrderedJson::array();
      for (const auto& p : arm) paths.push_back(pathJson(p));
      sarms.push_back(std::move(paths));
    }
    doc["schedule"] = OrderedJson{{"arms", std::move(sarms)}};
  }
  OrderedJson stats = OrderedJson::object();
  for (const auto& [k, v] : s.stats) stats[k] = v;
  doc["stats"] = std::move(stats);
  std::string out;
  layout(doc, 0, 4, out);
  return out + "\n";
}

std::string problemDigest(const Problem& problem) { return duet::sha256Hex(formatProblem(problem)); }

void writeFileAtomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw InputError(path.string(), "", "cannot create a temporary file beside it");
  ::fchmod(fd, 0644);  // mkstemp creates 0600; output files are ordinary readable files
  std::size_t done = 0;
  bool ok = true;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w <= 0) {
      ok = false;
      break;
    }
    done += static_cast<std::size_t>(w);
  }
  ok = ::close(fd) == 0 && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmpl, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmpl, ec);
    throw InputError(path.string(), "", "cannot write the file");
  }
}

}  // namespace duet::core
