#pragma once
// The Kuka domain's MotionOracle (paper Section VIII-B): core's query interface
// (core/motion_oracle.h) answered by two 7-DOF arms (geometry/kuka_arm.h) over a table
// with box obstacles (geometry/arm_collision.h, kuka_space.h).
//
// Configurations. Arm k waits at its home joints (core::Arm::home_joints). An object is
// grasped top-down, once per pose: the grasp configuration of arm k at the object's
// start (goal) is topDownIk with the tool point at the centre of the object's top face
// (core::kukaGraspPoint) and yaw = the pose's yaw, seeded from the arm's home
// joints (so the grasps of one arm are all "the same elbow"). They are computed once,
// in the constructor. An object is unreachable for an arm when either grasp has no IK
// solution, or the arm is in collision there with or without the object in hand;
// every motion that needs such a grasp fails (kFailed, never an exception), and
// unreachable(k, o) / lastFailure() say why.
//
// Lengths and costs. Every arm's length is its configuration-space arc length, the sum
// of the joint-space Euclidean distances between consecutive waypoints (radians);
// the Eq. 4 cost follows (core::operationCost).
//
// Planners (Options::planner).
//   kDrrt (default)  one PRM* per arm (roadmap.h) over KukaArmSpace, special vertices
//                    the home and every grasp configuration of that arm, `prm.vertices`
//                    random vertices, lazily checked edges; transfers and transits by
//                    dRRT* over the two roadmaps (drrt.h; 3 s per query by default, an
//                    iteration limit for deterministic runs). In a transfer an idle arm
//                    is fixed at home. With straight_first (default) the straight motion
//                    below is tried first and returned when it is valid: no motion is
//                    shorter for either arm (each length is the joint-space distance of
//                    the endpoints), so it is optimal for the Eq. 4 cost, and dRRT* is
//                    only run when it fails.
//   kStraight        both arms move on the joint-space straight segment between the
//                    endpoints, synchronously (same start and end time); the motion
//                    fails when a segment is not valid (KukaArmSpace::edgeValid with the
//                    held box) or the arms collide on it (KukaPairSpace). Fast, no
//                    roadmap; lengths are the endpoint distances.
//
// Scene. scene/kuka_scene.h builds the collision world (arms with the default arm
// model, table, blocks) and the held boxes, as `duet check` does; only the clearance
// differs (Options::world).
//
// Held objects. An arm carrying object o has the box scene::heldBox(o.size) rigidly in its tool
// frame for the whole transfer. The roadmaps keep one set of vertices per arm (built
// once, for the empty hand), but edge validity is a property of the holding state: for
// every object o an arm carries, the oracle keeps a copy of the arm's roadmap (same
// vertices, same edges) over a KukaArmSpace holding o, whose edge checks are cached
// separately. Copies start from the empty-hand roadmap's knowledge: an edge found
// invalid there is invalid with a box in hand too (the held box only adds shape); all
// other edges start unknown. Vertices invalid only with the box are caught by the edge
// checks (checkedEdge tests both endpoints), and the carrying arm's endpoints (its
// grasps) are tested with the box in the constructor. The dRRT* planner (and its
// pair space with both held boxes) is kept per pair of holding states. So a returned
// path is checked, at the resolution, with exactly the shapes that move along it.
//
// Estimates (admissible: never above a length the planner returns).
//   kStraight, and kDrrt with straight_first: the endpoint distance |b - a| (the
//              planned length of a straight motion, a lower bound on any other).
//   kDrrt without straight_first: max(|b - a|, d_R(a, b)), d_R the Dijkstra distance in the arm's
//              empty-hand roadmap over the edges not known to be invalid. A dRRT*
//              path is a roadmap walk over edges valid for the holding state it used,
//              hence valid for the empty hand, hence not known invalid: its length is
//              >= d_R; and any path from a to b is >= |b - a|. The first estimate
//              builds the roadmaps. For an arm whose grasp is missing the estimate
//              is 0 (the motion fails anyway).
//
// Paths. transferPaths / transitPaths give 7-D timed waypoints (t from 0, q = the
// joints, radians); both arms share the time stamps per composite edge (drrt.h,
// timedPaths), each edge lasting max(l0, l1) / max_joint_speed: no arm's joint-space
// speed (hence no joint's speed) exceeds max_joint_speed (rad/s). Their arc lengths
// equal the reported lengths.
//
// Termination. Queries poll the oracle's termination() (core/motion_oracle.h) in the
// roadmap construction (a cut construction keeps nothing) and in dRRT* (whose budget is
// termination().within(drrt.time_limit_s), polled per iteration and before every
// composite edge check); a query cut short returns MotionStatus::kStopped (not a
// failure, not cached). The lazy edge checks it made stay known to the roadmaps, as
// those of any other query do. Estimates never stop (without roadmaps they are the
// endpoint distances).
//
// Not thread-safe. Deterministic for the same problem and options when the dRRT* time
// limit is off (iteration limit only).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duet/core/motion_oracle.h"
#include "duet/geometry/arm_collision.h"
#include "duet/geometry/kuka_arm.h"
#include "duet/planners/drrt.h"
#include "duet/planners/kuka_space.h"
#include "duet/planners/roadmap.h"

namespace duet::planners {

class KukaOracle : public core::MotionOracle {
 public:
  struct Options {
    enum class Planner { kDrrt, kStraight };
    Planner planner = Planner::kDrrt;
    /// kDrrt: try the straight motion first and return it when it is valid. false:
    /// dRRT* plans every motion, as in the paper (straightQueries() stays 0).
    bool straight_first = true;
    double resolution = kDefaultKukaResolution;  ///< edge checks, radians (joint-space norm), > 0
    double max_joint_speed = 1.0;                ///< rad/s (joint-space norm), > 0
    /// Roadmaps: prm.vertices random vertices per arm (1000), arm k's seed prm.seed + k
    /// (the planner seed); edges always lazy.
    PrmOptions prm = defaultPrm();
    /// dRRT* per query: drrt.time_limit_s (3 s, the paper's), or drrt.max_iterations with
    /// the time limit 0 for deterministic runs.
    /// Fixed roadmaps: the estimates are their shortest-path lengths, admissible only then.
    DrrtOptions drrt = DrrtOptions::withFixedRoadmaps();
    /// Clearance, contact slack, table. The clearance defaults to a safety margin of
    /// 5 mm (the checker, `duet check`, asks for 0): edges are tested at samples, and
    /// the checker samples elsewhere along the same path (see docs/kuka.md).
    geometry::ArmCollisionWorld::Options world = defaultWorld();
    geometry::IkOptions ik;  ///< grasp IK
    static geometry::ArmCollisionWorld::Options defaultWorld() {
      geometry::ArmCollisionWorld::Options w;
      w.clearance = 0.005;
      return w;
    }
    static PrmOptions defaultPrm() {
      PrmOptions p;
      p.vertices = 1000;
      return p;
    }
  };

  /// `problem` must outlive the oracle. Throws core::ModelError (naming the field) when
  /// the problem is not a Kuka problem, an arm's home_joints do not have 7 entries or
  /// are outside the limits, an object has a non-positive extent, or an option is bad.
  KukaOracle(const core::Problem& problem, const Options& options);
  explicit KukaOracle(const core::Problem& problem) : KukaOracle(problem, Options{}) {}
  ~KukaOracle() override;

  const Options& options() const { return options_; }
  const geometry::ArmCollisionWorld& world() const { return *world_; }

  /// Arm k's home joints.
  const State& home(int arm) const { return home_[static_cast<std::size_t>(arm)]; }
  /// Arm k's grasp of object o at its start (`at_goal` false) or goal, or nullptr when
  /// the object is unreachable for the arm.
  const State* grasp(int arm, int object, bool at_goal) const;
  /// Why object o is unreachable for arm k ("" when it is reachable).
  const std::string& unreachable(int arm, int object) const;

  /// Why the last failed query failed ("" before any failure).
  const std::string& lastFailure() const { return last_failure_; }
  /// dRRT* queries made and how many found a path.
  int drrtQueries() const { return drrt_queries_; }
  int drrtSuccesses() const { return drrt_successes_; }
  /// Motions answered by the straight segment (kStraight, or straight_first).
  int straightSuccesses() const { return straight_successes_; }
  /// Failed motion queries by cause: a grasp is missing (no IK solution, or the arm
  /// collides at it), dRRT*'s start or goal composite state is invalid (the arms
  /// collide at the endpoints), an arm's roadmap does not connect its endpoints, no
  /// path within the dRRT* limits (time-out), the straight motion collides (kStraight).
  struct FailureCounts {
    int ik = 0, endpoint = 0, disconnected = 0, timeout = 0, straight = 0;
    int total() const { return ik + endpoint + disconnected + timeout + straight; }
  };
  const FailureCounts& failureCounts() const { return failures_; }
  /// Straight motions tried (answered or not): 0 with kDrrt and straight_first false.
  int straightQueries() const { return straight_queries_; }
  const DrrtResult& lastDrrt() const { return last_drrt_; }
  /// The empty-hand roadmap of arm k (built on first call; kDrrt only).
  const Roadmap& roadmap(int arm);
  /// Wall time spent building the two empty-hand roadmaps (0 before), seconds.
  double roadmapBuildTime() const { return roadmap_time_s_; }

 protected:
  core::MotionResult computeTransfer(const core::Transfer& t) override;
  core::MotionResult computeTransit(const core::Transfer& from, const core::Transfer& to) override;
  core::OperationLengths computeTransferEstimate(const core::Transfer& t) override;
  core::OperationLengths computeTransitEstimate(const core::Transfer& from,
                                                const core::Transfer& to) override;
  core::OperationPaths computeTransferPaths(const core::Transfer& t) override;
  core::OperationPaths computeTransitPaths(const core::Transfer& from, const core::Transfer& to) override;

 private:
  using Key = std::array<int, 4>;
  /// One arm's part of a query: its configurations (nullptr: grasp missing), their
  /// special-vertex indices in the arm's roadmap, what it holds (object or kIdle) and
  /// whether it must stay.
  struct ArmQuery {
    const State* from = nullptr;
    const State* to = nullptr;
    int from_special = -1;
    int to_special = -1;
    int held = core::kIdle;
    bool fixed = false;
    std::string missing;  ///< why a configuration is missing
  };
  using Query = std::array<ArmQuery, 2>;
  /// The dRRT* planner (and its pair space) for one pair of holding states.
  struct PairPlanner {
    std::unique_ptr<KukaPairSpace> space;
    std::unique_ptr<DrrtPlanner> drrt;
  };

  Query transferQuery(const core::Transfer& t) const;
  Query transitQuery(const core::Transfer& from, const core::Transfer& to) const;
  /// Where arm `arm` stands before / after transfer t, into q.from (`from`) or q.to.
  void standAtJoints(const core::Transfer& t, int arm, bool before, ArmQuery& q, bool from) const;
  core::OperationLengths estimate(const Query& q);
  core::MotionResult plan(const Key& key, const Query& q, const std::string& what);
  core::MotionResult planStraight(const Key& key, const Query& q, const std::string& what);
  core::MotionResult planDrrt(const Key& key, const Query& q, const std::string& what);
  core::OperationPaths pathsOf(const Key& key) const;
  /// Builds the empty-hand roadmaps on first use. False when `term` stopped the
  /// construction: then nothing is kept (the next call builds them again).
  bool ensureRoadmaps(const duet::Termination& term);
  /// Arm k's roadmap for holding `object` (kIdle: the empty-hand roadmap itself).
  Roadmap& heldRoadmap(int arm, int object);
  /// Arm k's space holding `object` (kIdle: empty hand), made on first use.
  KukaArmSpace& heldSpace(int arm, int object);
  PairPlanner& pairPlanner(int held0, int held1);

  Options options_;
  std::unique_ptr<geometry::ArmCollisionWorld> world_;
  std::array<State, 2> home_;
  /// grasps_[k][o][0 = start, 1 = goal]; empty States when unreachable.
  std::array<std::vector<std::array<State, 2>>, 2> grasps_;
  std::array<std::vector<std::string>, 2> unreachable_;
  /// Index of grasps_[k][o][e] among the special states of arm k's roadmap (-1 when
  /// unreachable); the home is special state 0.
  std::array<std::vector<std::array<int, 2>>, 2> grasp_special_;
  std::array<std::map<int, std::unique_ptr<KukaArmSpace>>, 2> spaces_;
  std::array<std::unique_ptr<Roadmap>, 2> roadmaps_;  ///< empty-hand roadmaps
  std::array<std::map<int, std::unique_ptr<Roadmap>>, 2> held_roadmaps_;
  std::map<std::pair<int, int>, PairPlanner> planners_;
  std::map<Key, core::OperationPaths> paths_;  ///< planned queries only
  std::string last_failure_;
  int drrt_queries_ = 0;
  int drrt_successes_ = 0;
  int straight_successes_ = 0;
  int straight_queries_ = 0;
  FailureCounts failures_;
  DrrtResult last_drrt_;
  double roadmap_time_s_ = 0.0;
};

}  // namespace duet::planners
