// duet — the rearrangement problem model (DESIGN §1, paper Section III, Def. 1).
//
// A Problem holds a table, two arms (arm 0, arm 1 in this fixed order), the objects
// with their start and goal poses, static obstacles, and the cost coefficients of
// paper Eq. 4. Units: lengths in metres (or any consistent length unit; the picker
// examples use a unit table), angles in radians, costs in the user's cost unit.
//
// Frames and domains. The picker domain is planar: every pose lives in the table's
// frame, an x-y plane, with an optional yaw about the table normal. The Kuka domain
// (two 7-DOF arms, paper Section VIII-B) needs 3-D poses; Pose therefore carries a z
// coordinate (0 for planar poses) and the Domain tag says how to interpret the
// problem. A planar domain never reads or writes z. Fields marked "Kuka" below are
// unused (and stay at their defaults) in the picker domain.
//
// The model is plain data; readers (io.h) validate it. core knows no geometry
// beyond the arithmetic on axis-aligned boxes and discs that validation needs.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duet/base/enum_names.h"

namespace duet::core {

/// Which robot / workspace model a problem is for. Only appended to.
enum class Domain {
  kPicker,  ///< planar disc pickers over a rectangular table (paper Section VIII-A)
  kKuka,    ///< two 7-DOF arms (paper Section VIII-B)
};
/// Names in files and on the command line (duet::toString, duet::parseEnum).
constexpr auto enumNames(Domain) {
  return duet::EnumNames<Domain, 2>{{{Domain::kPicker, "picker"}, {Domain::kKuka, "kuka"}}};
}

/// A point in the plane (table frame), metres.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

/// Euclidean distance |a - b|.
double distance(Point2 a, Point2 b);

/// An object or arm pose. Planar domains use x, y and an optional yaw; z stays 0.
struct Pose {
  double x = 0.0;              ///< metres, table frame
  double y = 0.0;              ///< metres, table frame
  double z = 0.0;              ///< metres above the table; 0 in planar domains
  std::optional<double> yaw;   ///< radians about the table normal, when given

  Point2 planar() const { return {x, y}; }
  /// A pose on the table plane (z = 0, no yaw), for planar domains and tests.
  static Pose onTable(double x, double y) {
    Pose p;
    p.x = x;
    p.y = y;
    return p;
  }
  friend bool operator==(const Pose&, const Pose&) = default;
};

/// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y] (closed), metres.
struct Box2 {
  Point2 min;
  Point2 max;
  bool contains(Point2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  /// True when the closed disc of centre c and radius r lies inside the box.
  bool containsDisc(Point2 c, double r) const {
    return c.x - r >= min.x && c.x + r <= max.x && c.y - r >= min.y && c.y + r <= max.y;
  }
};

/// The region an arm can pick from and place into. Everywhere by default; a
/// rectangle now, room for a polygon later (append a member and a kind).
struct Reach {
  std::optional<Box2> box;  ///< no box: the arm reaches every pose
  bool contains(Point2 p) const { return !box || box->contains(p); }
};

/// One arm. In the picker domain the arm is a disc of `radius` whose centre is the
/// arm's configuration; its home (q_safe of the paper) is usually off the table.
/// In the Kuka domain the arm is a 7-DOF LBR iiwa (geometry/kuka_arm.h) mounted at
/// `base` (x, y, z metres in the table frame, yaw radians about z, 0 when absent);
/// its home is the joint vector `home_joints` (7 angles, radians, within the joint
/// limits) and `home` is the tool point at those joints (x, y, z; written by the
/// generator; duet_scene's problem validation checks it against the kinematics).
/// `radius` is unused (0) in the Kuka domain.
struct Arm {
  std::string name;
  Pose home;
  double radius = 0.0;  ///< metres, >= 0
  Reach reach;
  Pose base;                        ///< Kuka: the arm's base frame; unused in the picker domain
  std::vector<double> home_joints;  ///< Kuka: q_safe, 7 radians; empty in the picker domain
  /// Time model (docs/problem-format.md, "Time model"; core/duration.h). Picker: the
  /// disc centre's speed is at most `max_speed` (m/s, > 0; default kDefaultPickerMaxSpeed)
  /// and, when given, its rate of change along the path at most `max_accel` (m/s^2, > 0).
  /// Kuka: joint j turns at most `joint_speed[j]` rad/s (> 0; default the iiwa14's
  /// limits, kKukaJointSpeedLimitsDeg). The fields of the other domain are unused.
  double max_speed = 1.0;
  std::optional<double> max_accel;
  std::array<double, 7> joint_speed = kukaDefaultJointSpeeds();
  /// The iiwa14 joint speed limits in rad/s (kKukaJointSpeedLimitsDeg converted).
  static std::array<double, 7> kukaDefaultJointSpeeds();

  /// A picker arm (disc of `radius` homed at `home`, reaching everywhere).
  static Arm picker(std::string name, Pose home, double radius) {
    Arm a;
    a.name = std::move(name);
    a.home = home;
    a.radius = radius;
    return a;
  }
};

/// One object to be moved once from `start` to `goal`. `radius` is the radius of the
/// circular footprint on the table (metres, >= 0). In the Kuka domain objects are
/// cuboids of extents `size` (x, y, z in the object's frame, metres), resting on the
/// table: pose z is the height of the object's bottom face (0 on the table), pose yaw
/// its rotation about z; `radius` is then the radius of the footprint's circumscribed
/// circle (what monotonicity checks use).
struct Object {
  std::string name;
  Pose start;
  Pose goal;
  double radius = 0.0;
  std::array<double, 3> size{0.0, 0.0, 0.0};  ///< Kuka: cuboid extents, metres; unused in the picker domain

  /// A picker object (circular footprint of `radius`).
  static Object picker(std::string name, Pose start, Pose goal, double radius) {
    Object o;
    o.name = std::move(name);
    o.start = start;
    o.goal = goal;
    o.radius = radius;
    return o;
  }
};

/// A static obstacle: a simple polygon in the table plane (vertices in order,
/// either orientation, not closed: the last vertex connects to the first).
struct Obstacle {
  std::vector<Point2> polygon;
};

/// A point in space (table frame, metres; z up, the table top at z = 0).
struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Point3&, const Point3&) = default;
};

/// A static obstacle of the Kuka domain: a cuboid of extents `size` (metres) whose
/// centre is at `centre` (table frame, metres; z above the table top) rotated by
/// `centre.yaw` about z.
struct Block {
  Pose centre;
  std::array<double, 3> size{0.0, 0.0, 0.0};
};

/// Cost coefficients of paper Eq. 4 (DESIGN §1): an arm's cost in an operation is
/// `per_unit * arc length + pick_drop * (objects it transfers in the operation)`.
struct Costs {
  double per_unit = 1.0;   ///< cost per metre of configuration-space arc length, >= 0
  double pick_drop = 0.0;  ///< cost of one pick-and-drop of one object, >= 0
};

inline constexpr int kNumArms = 2;

/// Kuka domain: the LBR iiwa has 7 joints; joint j (0-based) may turn within
/// [-kukaJointLimit(j), +kukaJointLimit(j)] (170, 120, 170, 120, 170, 120, 175 degrees,
/// the manufacturer's limits; geometry::KukaArm uses the same). Throws ModelError for j
/// outside 0..6.
inline constexpr int kKukaJoints = 7;
inline constexpr std::array<double, kKukaJoints> kKukaJointLimitsDeg{170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 175.0};
double kukaJointLimit(int j);

/// Radius of the circle circumscribing a cuboid's footprint: 0.5 * sqrt(sx^2 + sy^2)
/// (the Kuka domain's object footprint radius, Object::radius). Evaluated the same way
/// by the reader and the generator, so their overlap tests agree exactly.
double cuboidFootprintRadius(const std::array<double, 3>& size);

/// True when the discs (a, ra) and (b, rb) overlap: |a - b|^2 < (ra + rb)^2 in plain
/// double arithmetic (touching is not overlapping). The test of the readers'
/// monotonicity rule and of the generators.
bool footprintsOverlap(Point2 a, double ra, Point2 b, double rb);

/// Kuka domain: the grasp point of a cuboid of extents `size` resting at `pose` (pose
/// z = its bottom face): the centre of its top face, (x, y, z + size[2]). The tool
/// point is there with the tool pointing straight down and the tool x axis at the
/// pose's yaw (0 when absent): the one top-down grasp per pose of paper Section VIII-B.
Point3 kukaGraspPoint(const Pose& pose, const std::array<double, 3>& size);

/// Kuka domain: the LBR iiwa 14 R820's maximum joint speeds (manufacturer's data sheet),
/// degrees per second, joints 1..7: the default of Arm::joint_speed.
inline constexpr std::array<double, 7> kKukaJointSpeedLimitsDeg{85.0, 85.0, 100.0, 75.0, 130.0, 135.0, 135.0};
/// Picker domain: the default of Arm::max_speed, metres per second.
inline constexpr double kDefaultPickerMaxSpeed = 1.0;

/// Time model shared by both arms (docs/problem-format.md, "Time model").
struct Timing {
  /// Seconds an arm rests at a pick (before a transfer it carries an object in) and
  /// at a drop (after it), >= 0. Default 0.
  double dwell = 0.0;
};

/// A two-arm rearrangement problem (one file of format duet.problem/1).
struct Problem {
  Domain domain = Domain::kPicker;
  Box2 table{{0.0, 0.0}, {1.0, 1.0}};
  std::vector<Arm> arms;  ///< exactly kNumArms after reading: arm 0, arm 1
  std::vector<Object> objects;
  std::vector<Obstacle> obstacles;  ///< picker domain
  std::vector<Block> blocks;        ///< Kuka domain
  Costs cost;
  Timing timing;

  int numObjects() const { return static_cast<int>(objects.size()); }
  /// Index of the object named `name`, or -1.
  int objectIndex(const std::string& name) const;
  /// An arm reaches an object when it reaches both the object's start and goal.
  bool reaches(int arm, int object) const;
};

}  // namespace duet::core
