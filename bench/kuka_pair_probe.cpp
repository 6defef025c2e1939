// Endpoint collisions of paired transfers: how far apart must two objects in the
// shared placement rectangle be for both arms to grasp them at the same time? For a
// lattice of positions in the rectangle (yaw 0 and a random yaw), the top-down grasp of
// arm 0 at p and of arm 1 at p' (geometry::topDownIk seeded at the home joints) and
// ArmCollisionWorld::pairFree with both cubes in hand, clearance 5 mm (the planner's),
// for several link radii. Prints, per radius and per band of |y - y'|, the fraction of
// position pairs that are free (docs/kuka.md, "The two-arm advantage").
//
// Usage: duet_bench_kuka_pair_probe [home q1..q7]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "duet/geometry/arm_collision.h"
#include "duet/geometry/kuka_arm.h"

using namespace duet::geometry;

int main(int argc, char** argv) {
  Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
  if (argc == 8)
    for (int j = 0; j < 7; ++j) home[j] = std::atof(argv[j + 1]);
  const double a = 0.101218, b = 0.256739, r = 0.5 * std::hypot(0.05, 0.05), h = 0.10;
  std::vector<Eigen::Vector2d> pts;
  for (double x = -a + r; x <= a - r + 1e-9; x += (2 * (a - r)) / 2)
    for (double y = -b + r; y <= b - r + 1e-9; y += (2 * (b - r)) / 10) pts.emplace_back(x, y);
  Box3 held;
  held.pose = Eigen::Isometry3d::Identity();
  held.pose.translation() = Eigen::Vector3d(0, 0, 0.05);
  held.half_extents = Eigen::Vector3d(0.025, 0.025, 0.05);
  std::printf("link_radius,tool_radius,dy_band,pairs,free\n");
  for (double lr : {0.08, 0.07, 0.06}) {
    for (double tr : {0.04, 0.03}) {
      KukaArmOptions ko;
      ko.link_radius = lr;
      ko.tool_radius = tr;
      Eigen::Isometry3d b0 = Eigen::Isometry3d::Identity(), b1 = Eigen::Isometry3d::Identity();
      b0.translation() = Eigen::Vector3d(-0.55, 0, 0);
      b1.translation() = Eigen::Vector3d(0.55, 0, 0);
      b1.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const std::array<KukaArm, 2> arms{KukaArm(b0, ko), KukaArm(b1, ko)};
      ArmCollisionWorld::Options wo;
      wo.clearance = 0.005;
      ArmCollisionWorld world(arms, Eigen::Vector2d(-0.75, -0.6), Eigen::Vector2d(0.75, 0.6), {}, wo);
      std::vector<std::array<std::optional<Eigen::VectorXd>, 2>> g(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < 2; ++k)
          g[i][static_cast<std::size_t>(k)] = topDownIk(
              arms[static_cast<std::size_t>(k)], Eigen::Vector3d(pts[i].x(), pts[i].y(), h), 0.0, home);
      int count[6] = {0}, free[6] = {0};
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = 0; j < pts.size(); ++j) {
          if (i == j || !g[i][0] || !g[j][1]) continue;
          const double dy = std::abs(pts[i].y() - pts[j].y());
          const int band = std::min(5, static_cast<int>(dy / 0.08));
          ++count[band];
          free[band] += world.pairFree(*g[i][0], *g[j][1], held, held);
        }
      for (int k = 0; k < 6; ++k)
        std::printf("%.3f,%.3f,%.2f-%.2f,%d,%.3f\n", lr, tr, 0.08 * k, k == 5 ? 9.99 : 0.08 * (k + 1),
                    count[k], count[k] ? double(free[k]) / count[k] : 0.0);
    }
  }
  return 0;
}
