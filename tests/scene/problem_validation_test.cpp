// The one obstacle conversion (scene/obstacles.h) and the complete reader
// (scene::readProblemFile): the polygons keep the file's vertices and order, and the
// complete reader accepts the bundled examples exactly as core's parser reads them,
// but rejects what only geometry can see (an object on an obstacle, a Kuka home that
// is not the tool point of its home joints), which core::parseProblemFile lets through.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/geometry/polygon.h"
#include "duet/scene/obstacles.h"
#include "duet/scene/problem_validation.h"

using namespace duet;

namespace {

const std::string kExamples = DUET_EXAMPLES_DIR;

// A file in the temporary directory holding `doc`; removed when the object dies.
class TempFile {
 public:
  TempFile(const std::string& name, const nlohmann::json& doc)
      : path_(std::filesystem::temp_directory_path() / ("duet-scene-test-" + name + ".json")) {
    core::writeFileAtomic(path_, doc.dump(2));
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

nlohmann::json example(const std::string& name) {
  return nlohmann::json::parse(core::readTextFile(kExamples + "/" + name));
}

}  // namespace

TEST_CASE("obstacles: the polygons keep the file's vertices and their order", "[scene][obstacles]") {
  // Clockwise on purpose: the conversion must not reorient (normalizedPolygon does that).
  const core::Obstacle cw{{{0.1, 0.1}, {0.1, 0.4}, {0.3, 0.4}, {0.3, 0.1}}};
  const geometry::Polygon poly = scene::obstaclePolygon(cw);
  REQUIRE(poly.size() == cw.polygon.size());
  for (std::size_t i = 0; i < poly.size(); ++i) {
    CHECK(poly[i].x() == cw.polygon[i].x);
    CHECK(poly[i].y() == cw.polygon[i].y);
  }
  CHECK(geometry::signedArea(poly) == Approx(-0.2 * 0.3));

  core::Problem p;
  CHECK(scene::obstaclePolygons(p).empty());
  const core::Obstacle tri{{{0.5, 0.5}, {0.7, 0.5}, {0.6, 0.8}}};
  p.obstacles = {tri, cw, tri};
  const std::vector<geometry::Polygon> all = scene::obstaclePolygons(p);
  REQUIRE(all.size() == 3);
  CHECK(all[0] == scene::obstaclePolygon(tri));
  CHECK(all[1] == poly);
  CHECK(all[2].size() == 3);
}

TEST_CASE("readProblemFile: the bundled examples read as core's parser reads them", "[scene][io]") {
  for (const char* name :
       {"picker-6.json", "picker-12-obstacles.json", "picker-10-polygons.json", "kuka-4.json"}) {
    INFO(name);
    const std::filesystem::path path = kExamples + "/" + name;
    const core::Problem full = scene::readProblemFile(path);
    CHECK(core::formatProblem(full) == core::formatProblem(core::parseProblemFile(path)));
  }
}

TEST_CASE("readProblemFile: an object on an obstacle is refused, core's parser lets it through",
          "[scene][io]") {
  nlohmann::json doc = example("picker-12-obstacles.json");
  // The centre of obstacle 0 (a rectangle): no object lies within 0.1 of it in the file.
  const auto& v = doc["obstacles"][0]["polygon"];
  const double cx = 0.5 * (v[0][0].get<double>() + v[2][0].get<double>());
  const double cy = 0.5 * (v[0][1].get<double>() + v[2][1].get<double>());
  doc["objects"][3]["start"] = {cx, cy};
  const TempFile file("object-on-obstacle", doc);
  REQUIRE_NOTHROW(core::parseProblemFile(file.path()));
  try {
    scene::readProblemFile(file.path());
    FAIL("no error");
  } catch (const core::InputError& e) {
    CHECK(e.file() == file.path().string());
    CHECK(e.pointer() == "/objects/3/start");
    CHECK(std::string(e.what()).find("obstacle 0") != std::string::npos);
  }
}

TEST_CASE("readProblemFile: a Kuka home off the kinematics is refused, core's parser lets it through",
          "[scene][io][kuka]") {
  nlohmann::json doc = example("kuka-4.json");
  doc["arms"][1]["home"][2] = doc["arms"][1]["home"][2].get<double>() - 0.01;
  const TempFile file("kuka-home", doc);
  REQUIRE_NOTHROW(core::parseProblemFile(file.path()));
  try {
    scene::readProblemFile(file.path());
    FAIL("no error");
  } catch (const core::InputError& e) {
    CHECK(e.pointer() == "/arms/1/home");
  }
}

TEST_CASE("readProblemFile: a missing file is an input error naming it", "[scene][io]") {
  const std::filesystem::path missing =
      std::filesystem::temp_directory_path() / "duet-scene-test-no-such-file.json";
  std::filesystem::remove(missing);
  try {
    scene::readProblemFile(missing);
    FAIL("no error");
  } catch (const core::InputError& e) {
    CHECK(std::string(e.what()).find(missing.string()) != std::string::npos);
  }
}
