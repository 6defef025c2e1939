// duet::renderPlanSvg / renderPlanHtml on a Kuka plan (duet/facade/render.h): the top
// view's motion paths, the link points the page embeds against geometry's forward
// kinematics, no external asset, bad waypoints refused. The picture in a real browser
// is tested by tests/apps/check_kuka_render.py (ctest -L browser).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "duet/core/errors.h"
#include "duet/duet.h"
#include "duet/geometry/kuka_arm.h"

namespace fs = std::filesystem;

namespace {

const fs::path kExamples = DUET_EXAMPLES_DIR;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t k = text.find(what); k != std::string::npos; k = text.find(what, k + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("kuka render: top view paths, embedded kinematics, no external asset", "[duet][render][kuka]") {
  const duet::core::Problem p = duet::readProblem(kExamples / "kuka-4.json");
  const duet::core::Solution s = duet::readSolution(kExamples / "kuka-4.solution.json", p);
  const std::string svg = duet::renderPlanSvg(p, s, {});
  const int ops = static_cast<int>(s.operations.size());
  CHECK(count(svg, "class=\"motion arm-0") == ops);
  CHECK(count(svg, "class=\"motion arm-1") == ops);
  const std::string html = duet::renderPlanHtml(p, s, {});
  CHECK(html.find("<canvas id=\"view\"") != std::string::npos);
  CHECK(count(html, "http") == count(html, "http://www.w3.org/2000/svg"));
  CHECK(html.find("<link") == std::string::npos);
  // The page's link points at t = 0 are arm k's frames at its first waypoint.
  const std::size_t a = html.find("const DATA = ");
  REQUIRE(a != std::string::npos);
  const std::size_t b = html.find(";\n", a);
  const nlohmann::json data = nlohmann::json::parse(html.substr(a + 13, b - a - 13));
  REQUIRE(data["times"][0].get<double>() == 0.0);
  for (int k = 0; k < 2; ++k) {
    const duet::core::Arm& arm = p.arms[static_cast<std::size_t>(k)];
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(arm.base.x, arm.base.y, arm.base.z);
    base.linear() =
        Eigen::AngleAxisd(arm.base.yaw.value_or(0.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const duet::geometry::KukaArm fk(base);
    const std::vector<double>& q0 = s.operations.front().arms[static_cast<std::size_t>(k)].path.front().q;
    const auto f = fk.frames(Eigen::Map<const Eigen::VectorXd>(q0.data(), 7));
    const nlohmann::json& got = data["frames"][k][0];
    REQUIRE(got.size() == 24);
    int j = 0;
    for (int i : {0, 1, 3, 5, 7, 8})
      for (int c = 0; c < 3; ++c) CHECK(std::abs(got[j++].get<double>() - f[i].translation()[c]) < 1e-4);
  }
}

TEST_CASE("kuka render: a waypoint that is not 7 joint angles is refused", "[duet][render][kuka]") {
  const duet::core::Problem p = duet::readProblem(kExamples / "kuka-4.json");
  duet::core::Solution s = duet::readSolution(kExamples / "kuka-4.solution.json", p);
  s.operations.front().arms[0].path.front().q.pop_back();
  CHECK_THROWS_AS(duet::renderPlanHtml(p, s, {}), duet::core::InputError);
  CHECK_THROWS_AS(duet::renderPlanSvg(p, s, {}), duet::core::InputError);
  s.operations.front().arms[0].path.front().q.push_back(std::nan(""));
  CHECK_THROWS_AS(duet::renderPlanHtml(p, s, {}), duet::core::InputError);
}
