// Kuka geometry benchmark (docs/benchmarks.md, "Kuka geometry"): top-down IK success
// and cost over the paper's reach annulus, and collision-query throughput.
//
//   duet_bench_kuka_geometry [--targets N] [--queries M] [--seed S]
//
// IK: N targets per arm base (the paper's two arms 1.1 m apart facing each other),
// uniform in the annulus 0.40-0.70 m around the base, heights 0.02-0.25 m, uniform
// yaw; four variants: seed q = 0 or an elbow-up reaching seed, closed-form starts on
// or off. Every solution is certified by forward kinematics (worst position and angle
// errors are printed); `elbow-reach` counts the targets whose wrist centre is within
// the shoulder distances the elbow allows (a necessary condition for a solution).
// Collision: M configuration pairs per workload (uniform within the limits, or arms
// leaning towards each other; a held box on every second one) for pairFree and
// armFree (table and three box obstacles). CPU seconds (std::clock): the machine is
// shared.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "duet/geometry/arm_collision.h"
#include "duet/geometry/kuka_arm.h"

using namespace duet::geometry;

namespace {

constexpr double kPi = std::numbers::pi;

// splitmix64: the benchmark's own seeded stream (geometry has no random module).
struct Stream {
  std::uint64_t s;
  double uniform(double lo, double hi) {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * (static_cast<double>(z >> 11) * 0x1.0p-53);
  }
};

Eigen::Isometry3d planarBase(double x, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

double seconds(std::clock_t from) { return static_cast<double>(std::clock() - from) / CLOCKS_PER_SEC; }

int usage(const char* message) {
  std::fprintf(stderr,
               "duet_bench_kuka_geometry: %s\nusage: duet_bench_kuka_geometry [--targets N] [--queries M] "
               "[--seed S]\n",
               message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int targets = 1000, queries = 20000;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf(
          "duet_bench_kuka_geometry [--targets N] [--queries M] [--seed S]\n"
          "  IK over the reach annulus (N targets per arm, default 1000) and collision-query\n"
          "  throughput (M random configuration pairs, default 20000); seed S (default 1).\n");
      return 0;
    }
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    try {
      if (a == "--targets") {
        targets = std::stoi(v);
      } else if (a == "--queries") {
        queries = std::stoi(v);
      } else if (a == "--seed") {
        seed = std::stoull(v);
      } else {
        return usage(("unknown option " + a).c_str());
      }
    } catch (const std::exception&) {
      return usage(("bad value for " + a + ": " + v).c_str());
    }
  }
  if (targets <= 0 || queries <= 0) return usage("--targets and --queries must be > 0");

  const std::array<KukaArm, 2> arms = {KukaArm(planarBase(0.0, 0.0)), KukaArm(planarBase(1.1, kPi))};
  Eigen::VectorXd ready(7);
  ready << 0.0, 0.6, 0.0, 1.4, 0.0, 1.14, 0.0;

  std::printf("IK: %d targets per arm, annulus 0.40-0.70 m, heights 0.02-0.25 m, seed %llu\n", targets,
              static_cast<unsigned long long>(seed));
  std::printf("%-10s %-12s %9s %12s %9s %12s %14s %14s\n", "seed_q", "closed-form", "solved", "elbow-reach",
              "of", "CPU ms/call", "max pos err m", "max angle rad");
  for (const bool closed_form : {true, false}) {
    for (const bool from_ready : {false, true}) {
      IkOptions options;
      options.closed_form_starts = closed_form;
      Stream rng{seed};
      int solved = 0, total = 0, elbow_reach = 0;
      double worst_position = 0.0, worst_angle = 0.0;
      const std::clock_t start = std::clock();
      for (const KukaArm& arm : arms) {
        for (int t = 0; t < targets; ++t) {
          const double r = rng.uniform(0.40, 0.70), a = rng.uniform(-kPi, kPi);
          const Eigen::Vector3d p = arm.base() * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0) +
                                    Eigen::Vector3d(0, 0, rng.uniform(0.02, 0.25));
          const double yaw = rng.uniform(-kPi, kPi);
          const Eigen::VectorXd seed_q = from_ready ? ready : Eigen::VectorXd(Eigen::VectorXd::Zero(7));
          const std::optional<Eigen::VectorXd> q = topDownIk(arm, p, yaw, seed_q, options);
          ++total;
          // A necessary condition: the shoulder-to-wrist-centre distance is within
          // what the elbow allows (|q4| <= 120 deg): [sqrt(a^2 + b^2 - ab), a + b].
          const Eigen::Vector3d wrist =
              p + Eigen::Vector3d(0, 0, arm.options().tool_length + kKukaWristToFlange);
          const double d = (arm.base().inverse() * wrist - Eigen::Vector3d(0, 0, kKukaBaseToShoulder)).norm();
          const double a2 = kKukaShoulderToElbow, b2 = kKukaElbowToWrist;
          if (d >= std::sqrt(a2 * a2 + b2 * b2 - a2 * b2) && d <= a2 + b2) ++elbow_reach;
          if (!q) continue;
          ++solved;
          const Eigen::Isometry3d tool = arm.tool(*q);
          Eigen::Matrix3d target;
          target << std::cos(yaw), std::sin(yaw), 0, std::sin(yaw), -std::cos(yaw), 0, 0, 0, -1;
          worst_position = std::max(worst_position, (tool.translation() - p).norm());
          worst_angle = std::max(worst_angle, Eigen::AngleAxisd(target.transpose() * tool.linear()).angle());
        }
      }
      const double cpu = seconds(start);
      std::printf("%-10s %-12s %9d %12d %9d %12.3f %14.2e %14.2e\n", from_ready ? "ready" : "zero",
                  closed_form ? "on" : "off", solved, elbow_reach, total, 1e3 * cpu / total, worst_position,
                  worst_angle);
    }
  }

  // Collision queries.
  Stream rng{seed + 1};
  std::vector<Box3> obstacles;
  for (int o = 0; o < 3; ++o) {
    Box3 box;
    box.pose = Eigen::Isometry3d::Identity();
    box.pose.translate(
        Eigen::Vector3d(rng.uniform(0.3, 0.8), rng.uniform(-0.4, 0.4), rng.uniform(0.05, 0.4)));
    box.pose.rotate(Eigen::AngleAxisd(rng.uniform(-kPi, kPi), Eigen::Vector3d::UnitZ()));
    box.half_extents =
        Eigen::Vector3d(rng.uniform(0.03, 0.1), rng.uniform(0.03, 0.1), rng.uniform(0.03, 0.1));
    obstacles.push_back(box);
  }
  const ArmCollisionWorld world(arms, Eigen::Vector2d(0.15, -0.6), Eigen::Vector2d(0.95, 0.6), obstacles, {});
  const Eigen::VectorXd lo = KukaArm::lowerLimits(), hi = KukaArm::upperLimits();
  auto randomQ = [&]() {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(lo[i], hi[i]);
    return q;
  };
  Box3 held;
  held.half_extents = Eigen::Vector3d(0.03, 0.04, 0.025);
  held.pose = Eigen::Isometry3d::Identity();
  held.pose.translation() = Eigen::Vector3d(0, 0, 0.025);
  std::printf("\ncollision: %d configuration pairs per workload (held box on every second)\n", queries);
  std::printf("%-10s %-9s %9s %12s %16s\n", "query", "workload", "free", "CPU us/call", "GJK tests/call");
  for (const bool leaning : {false, true}) {
    // uniform: every joint uniform within its limits; leaning: joint 1 within
    // +-0.4 rad of facing the other arm, joint 2 tilting forward 0.4-1.6 rad, joints
    // 4 and 6 within +-0.6 rad (the arms reach towards each other).
    std::vector<Eigen::VectorXd> q0(queries), q1(queries);
    for (int s = 0; s < queries; ++s) {
      for (Eigen::VectorXd* q : {&q0[s], &q1[s]}) {
        *q = randomQ();
        if (leaning) {
          (*q)[0] = rng.uniform(-0.4, 0.4);
          (*q)[1] = rng.uniform(0.4, 1.6);
          (*q)[3] = rng.uniform(-0.6, 0.6);
          (*q)[5] = rng.uniform(-0.6, 0.6);
        }
      }
    }
    for (const bool pair : {true, false}) {
      const std::int64_t before = world.shapeTests();
      int free = 0;
      const std::clock_t start = std::clock();
      for (int s = 0; s < queries; ++s) {
        const std::optional<Box3> h = s % 2 ? std::optional<Box3>(held) : std::nullopt;
        free += (pair ? world.pairFree(q0[s], q1[s], h) : world.armFree(s % 2, q0[s], h)) ? 1 : 0;
      }
      const double cpu = seconds(start);
      std::printf("%-10s %-9s %9d %12.2f %16.2f\n", pair ? "pairFree" : "armFree",
                  leaning ? "leaning" : "uniform", free, 1e6 * cpu / queries,
                  static_cast<double>(world.shapeTests() - before) / queries);
    }
  }
  return 0;
}
