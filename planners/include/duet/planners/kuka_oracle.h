#pragma once
// The Kuka domain's MotionOracle (paper Section VIII-B): core's query interface
// (core/motion_oracle.h) answered by two 7-DOF arms (geometry/kuka_arm.h) over a table
// with box obstacles (geometry/arm_collision.h, kuka_space.h).
//
// Configurations. Arm k waits at its home joints (core::Arm::home_joints). An object is
// grasped top-down: the primary grasp configuration of arm k at the object's start
// (goal) is topDownIk with the tool point at the centre of the object's top face
// (core::kukaGraspPoint) and yaw = the pose's yaw, seeded from the arm's home
// joints (so the grasps of one arm are all "the same elbow"). An object is unreachable
// for an arm when either primary grasp has no IK solution, or the arm is in collision
// there with or without the object in hand; every motion that needs such a grasp fails
// (kFailed, never an exception), and unreachable(k, o) / lastFailure() say why.
//
// Swivel grasps (Options::swivel_grasps > 0). The 7-DOF arm holds the same tool frame
// along a one-parameter self-motion (the elbow turning about the shoulder-wrist line,
// geometry::topDownIkSwivel). For a reachable pose the oracle also keeps the
// configurations at `swivel_grasps` swivel angles evenly spaced over the circle (per
// angle the branch nearest the primary), each free with an empty hand and with the
// object in hand, and at least `swivel_separation` rad (joint-space norm) from every
// grasp kept before it. They are the same grasp for `duet check` (same tool frame).
// Every transfer (o0, o1), one-arm or paired, takes, among the combinations of each busy
// arm's grasps at the start and at the goal (an idle arm at its home) whose start pair
// and goal pair are free (KukaPairSpace, with what the arms hold), the one of least
//     max_k |g_k - s_k| + swivel_weight * sum over its grasps of |grasp - home_k|,
// the transfer's straight length plus a charge for the transits into and out of it
// (each bounded through the home by the triangle inequality), and the primary grasps
// when none is free. The primary grasps of one pose pair can lie on different IK
// branches (q7 or the elbow turned far), so that the straight length between them is
// several radians where a pair of swivel grasps is a fraction of one. The choice is a
// function of (o0, o1), made on first use and kept, so every transit into or out of the
// transfer meets it at the same configurations (transferEnd). All grasps are special
// vertices of the roadmaps.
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
// Staggered straight motions (Options::staggered, with kDrrt and straight_first). When
// both arms move, each arm's straight segment is valid with what it holds, and only the
// two arms meet on the synchronous straight motion, the oracle tries the two staggered
// ones: arm k moves along its segment while the other waits at its start, then the
// other moves along its own while arm k waits at its end (first k = 0, then k = 1). The
// arms are checked apart along both legs (KukaPairSpace::pairEdgeValid, one arm
// resting). Eq. 4 charges each arm its arc length, not its time, so a staggered motion
// costs max(|b0 - a0|, |b1 - a1|) like the synchronous one: no motion is cheaper, and
// the joint-space estimate stays admissible. Its paths: the mover's two waypoints and
// the waiting arm's rest (two waypoints at one configuration).
//
// Lifted motions (Options::lift_heights, with kDrrt and straight_first). Between two
// grasps at table height the joint-space segment often carries the object or the tool
// through the table. Before dRRT*, for each height h in turn, every arm at a grasp is
// first lifted: its waypoints are the grasp, the top-down IK solution with the tool h
// higher (seeded at the grasp, valid with what the arm holds), the same above its goal
// grasp, the goal grasp (an end at home is not lifted; an arm that does not move
// rests). The composite motion is tried synchronously, segment by segment, then
// sequentially (one arm's whole motion while the other rests at its start, then the
// other's, either order), every segment checked as a straight motion is (each moving
// arm's edge with what it holds, the arms apart along it). The first valid one is
// returned. Its lengths are the sums of the segments' joint-space distances, at least
// |b - a| (the estimate stays admissible). A query whose start or goal composite state
// is in collision skips all fast paths (dRRT* reports the invalid endpoint).
//
// Shortcuts (Options::shortcut, with kDrrt and straight_first). A dRRT* path is a walk
// over roadmap edges, and in 7-D a roadmap of 1000 vertices zigzags. Each found path's
// composite states s_0..s_m are shortened greedily: from s_i the farthest s_j (j > i + 1,
// tried in increasing j while they pass) whose straight composite segment s_i -> s_j is
// valid (each moving arm's edge with what it holds, KukaArmSpace::edgeValid, and the two
// arms apart along it, KukaPairSpace::pairEdgeValid) replaces s_i..s_j; passes repeat
// until nothing changes (at most 3). By the triangle inequality no arm's arc length
// grows, so neither does the Eq. 4 cost, and every segment returned was checked with the
// shapes that move along it. An arm fixed at its start stays there.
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
#include <tuple>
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
    /// Swivel grasps (above): swivel angles sampled per pose (0: the primary grasp only),
    /// the least joint-space distance between two kept grasps of a pose (rad), and the
    /// weight of a grasp's distance from the arm's home in a transfer's choice.
    int swivel_grasps = 12;
    /// kDrrt with straight_first: shorten every dRRT* path by shortcuts (below). Off
    /// without straight_first, whose roadmap-distance estimates a shortcut could undercut.
    bool shortcut = true;
    /// kDrrt with straight_first: when the straight motion fails only because the arms
    /// meet, try the staggered straight motions (below) before dRRT*.
    bool staggered = true;
    /// kDrrt with straight_first: then try the lifted motions (below) at these heights
    /// of the tool above each grasp (metres), before dRRT*; empty: none.
    std::vector<double> lift_heights{0.1, 0.2};
    double swivel_separation = 0.25;
    double swivel_weight = 0.5;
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
  /// All grasps of object o by arm k at its start or goal, the primary first (empty when
  /// unreachable).
  const std::vector<State>& grasps(int arm, int object, bool at_goal) const;
  /// Where arm k stands at the start (`at_goal` false) or end of transfer t: its home
  /// when idle, else the grasp of its object the transfer uses (above), nullptr when
  /// that grasp is missing. Transits into and out of t start and end there.
  const State* transferEnd(const core::Transfer& t, int arm, bool at_goal);
  /// Whether the arms are apart (KukaPairSpace, with what they hold) at both ends of
  /// transfer t, with the grasps transferEnd gives: false when a grasp is missing.
  bool transferEndsFree(const core::Transfer& t);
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
  /// Motions answered by a staggered straight motion (straight_first and staggered).
  int staggeredSuccesses() const { return staggered_successes_; }
  /// Motions answered by a lifted motion (straight_first and lift_heights).
  int liftedSuccesses() const { return lifted_successes_; }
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

  Query transferQuery(const core::Transfer& t);
  Query transitQuery(const core::Transfer& from, const core::Transfer& to);
  /// Where arm `arm` stands before / after transfer t, into q.from (`from`) or q.to.
  void standAtJoints(const core::Transfer& t, int arm, bool before, ArmQuery& q, bool from);
  /// Computes the swivel grasps of every reachable pose (constructor).
  void addSwivelGrasps();
  /// The grasp indices transfer t uses: [arm][0 = start, 1 = goal] into grasps_.
  using GraspChoice = std::array<std::array<int, 2>, 2>;
  const GraspChoice& graspChoice(const core::Transfer& t);
  core::OperationLengths estimate(const Query& q);
  core::MotionResult plan(const Key& key, const Query& q, const std::string& what);
  core::MotionResult planStraight(const Key& key, const Query& q, const std::string& what);
  core::MotionResult planDrrt(const Key& key, const Query& q, const std::string& what);
  /// Staggered straight motions (above); kFailed when neither order is valid.
  core::MotionResult planStaggered(const Key& key, const Query& q);
  /// Lifted motions (above); kFailed when none is valid.
  core::MotionResult planLifted(const Key& key, const Query& q);
  /// The configuration `height` above the grasp that is special vertex `special` of arm
  /// k's roadmap, valid with `held` in hand; nullptr when there is none (home, no IK,
  /// collision). Cached.
  const State* liftedGrasp(int arm, int special, int held, double height);
  core::OperationPaths pathsOf(const Key& key) const;
  /// Shortcuts (above) of a composite state sequence, in place.
  void shortcut(const Query& q, std::vector<std::array<State, 2>>& states);
  /// Timed paths of a composite state sequence (each segment max(l0, l1) / speed long).
  core::OperationPaths timedStatePaths(const std::vector<std::array<State, 2>>& states) const;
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
  /// grasps_[k][o][0 = start, 1 = goal]: the primary grasp, then the swivel grasps;
  /// empty when unreachable.
  std::array<std::vector<std::array<std::vector<State>, 2>>, 2> grasps_;
  std::array<std::vector<std::string>, 2> unreachable_;
  /// Index of grasps_[k][o][e][v] among the special states of arm k's roadmap (empty
  /// when unreachable); the home is special state 0.
  std::array<std::vector<std::array<std::vector<int>, 2>>, 2> grasp_special_;
  std::map<std::pair<int, int>, GraspChoice> choices_;  ///< paired transfers, on first use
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
  int staggered_successes_ = 0;
  int lifted_successes_ = 0;
  /// special_pose_[k][s]: (object, 0 = start / 1 = goal) of arm k's special vertex s
  /// ({-1, -1} for the home).
  std::array<std::vector<std::array<int, 2>>, 2> special_pose_;
  std::map<std::tuple<int, int, int, double>, std::optional<State>> lifted_;
  bool straight_arms_met_ = false;  ///< the last straight motion failed only by the arms meeting
  FailureCounts failures_;
  DrrtResult last_drrt_;
  double roadmap_time_s_ = 0.0;
};

}  // namespace duet::planners
