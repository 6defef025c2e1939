// Plan cost (paper Eq. 4 with home moves and pick/drop) against hand computations,
// plan endpoints, plan spaces.
#include <catch2/catch.hpp>

#include <cmath>

#include "duet/core/errors.h"
#include "duet/core/plan.h"
#include "duet/core/solution.h"

using namespace duet::core;

namespace {

Pose at(double x, double y) { return Pose{x, y, 0.0, std::nullopt}; }

// Table [0,10]^2; left home (0,0), right home (10,0). Objects with integer geometry:
//   A (0,3) -> (4,3)   B (10,4) -> (10,1)   C (6,8) -> (6,0)
Problem handProblem(double pick_drop) {
  Problem p;
  p.table = {{0, 0}, {10, 10}};
  p.arms = {Arm::picker("left", at(0, 0), 0.0), Arm::picker("right", at(10, 0), 0.0)};
  p.objects = {Object::picker("A", at(0, 3), at(4, 3), 0.0), Object::picker("B", at(10, 4), at(10, 1), 0.0),
               Object::picker("C", at(6, 8), at(6, 0), 0.0)};
  p.cost = {1.0, pick_drop};
  return p;
}

}  // namespace

TEST_CASE("cost: 2-object plan equals the hand computation", "[core][cost]") {
  Problem p = handProblem(0.0);
  p.objects.pop_back();  // A and B only
  const Plan plan{{Transfer{{0, 1}}}};
  REQUIRE(plan.numOperations() == 3);
  // transit 0: left |(0,0)-(0,3)| = 3, right |(10,0)-(10,4)| = 4      -> 4
  // transfer 1: left A 4, right B 3                                    -> 4
  // transit 2: left |(4,3)-(0,0)| = 5, right |(10,1)-(10,0)| = 1       -> 5
  const PlanCost c = planCost(p.cost, plan, straightLineLengths(p, plan));
  REQUIRE(c.operation.size() == 3);
  CHECK(c.operation[0] == Approx(4.0));
  CHECK(c.operation[1] == Approx(4.0));
  CHECK(c.operation[2] == Approx(5.0));
  CHECK(c.total == Approx(13.0));
  // per_unit scales every arc length.
  p.cost.per_unit = 2.0;
  CHECK(planCost(p.cost, plan, straightLineLengths(p, plan)).total == Approx(26.0));
}

TEST_CASE("cost: 3-object plan with an idle transfer equals the hand computation", "[core][cost]") {
  const Problem p = handProblem(0.0);
  const Plan plan{{Transfer{{0, 1}}, Transfer{{2, kIdle}}}};
  REQUIRE(plan.numOperations() == 5);
  // op 0: 4; op 1: 4;
  // op 2: left (4,3) -> C start (6,8) = sqrt(29), right (10,1) -> home (10,0) = 1 -> sqrt(29)
  // op 3: left C (6,8) -> (6,0) = 8, right idle at home = 0                     -> 8
  // op 4: left (6,0) -> home (0,0) = 6, right stays home = 0                    -> 6
  const PlanCost c = planCost(p.cost, plan, straightLineLengths(p, plan));
  CHECK(c.operation[2] == Approx(std::sqrt(29.0)));
  CHECK(c.operation[3] == Approx(8.0));
  CHECK(c.operation[4] == Approx(6.0));
  CHECK(c.total == Approx(22.0 + std::sqrt(29.0)));
  // The idle arm waits at home: its endpoints in the idle transfer are its home.
  const ArmEndpoints e = armEndpoints(p, plan, 3, 1);
  CHECK(e.from == p.arms[1].home);
  CHECK(e.to == p.arms[1].home);
}

TEST_CASE("cost: pick_drop is added per object an arm carries, before the max", "[core][cost]") {
  const Problem p = handProblem(1.0);
  const Plan plan{{Transfer{{0, 1}}, Transfer{{2, kIdle}}}};
  const PlanCost c = planCost(p.cost, plan, straightLineLengths(p, plan));
  // op 1: max(4 + 1, 3 + 1) = 5; op 3: max(8 + 1, 0) = 9; transits carry nothing.
  CHECK(c.operation[0] == Approx(4.0));
  CHECK(c.operation[1] == Approx(5.0));
  CHECK(c.operation[3] == Approx(9.0));
  CHECK(c.total == Approx(24.0 + std::sqrt(29.0)));
  // The max is taken after adding pick_drop: an idle arm never pays it. With lengths
  // given by a planner (left 1, right 1.5 in the transfer), cost = max(1 + 1, 1.5 + 1).
  const Plan one{{Transfer{{0, kIdle}}}};
  const std::vector<OperationLengths> lengths{{0.5, 0.0}, {1.0, 1.5}, {0.5, 0.0}};
  CHECK(planCost(p.cost, one, lengths).operation[1] == Approx(2.0));  // right is idle: 1.5 + 0
  const Plan two{{Transfer{{0, 1}}}};
  CHECK(planCost(p.cost, two, lengths).operation[1] == Approx(2.5));
  CHECK_THROWS_AS(planCost(p.cost, two, {{0.0, 0.0}}), ModelError);
}

TEST_CASE("plan: endpoints of transits join the transfers", "[core][plan]") {
  const Problem p = handProblem(0.0);
  const Plan plan{{Transfer{{0, 1}}, Transfer{{kIdle, 2}}}};
  // Transit 2 (op 2): left goes from A's goal home (idle next), right from B's goal to C's start.
  CHECK(armEndpoints(p, plan, 2, 0).from == p.objects[0].goal);
  CHECK(armEndpoints(p, plan, 2, 0).to == p.arms[0].home);
  CHECK(armEndpoints(p, plan, 2, 1).from == p.objects[1].goal);
  CHECK(armEndpoints(p, plan, 2, 1).to == p.objects[2].start);
  CHECK(armEndpoints(p, plan, 4, 1).to == p.arms[1].home);
  CHECK_THROWS_AS(armEndpoints(p, plan, 5, 0), ModelError);
  CHECK(Plan{}.numOperations() == 0);
}

TEST_CASE("plan: spaces and defects", "[core][plan]") {
  const Problem p = handProblem(0.0);
  CHECK_FALSE(planDefect(p, Plan{{Transfer{{0, 1}}, Transfer{{2, kIdle}}}}, PlanSpace::kPaired));
  // Two half-idle transfers are not paired (n = 3 allows one), but are general.
  const Plan general{{Transfer{{0, kIdle}}, Transfer{{kIdle, 1}}, Transfer{{2, kIdle}}}};
  CHECK(planDefect(p, general, PlanSpace::kPaired));
  CHECK_FALSE(planDefect(p, general, PlanSpace::kGeneral));
  CHECK(planDefect(p, Plan{{Transfer{{0, 1}}}}, PlanSpace::kGeneral)->find("'C'") != std::string::npos);
  CHECK(planDefect(p, Plan{{Transfer{{0, 1}}, Transfer{{0, 2}}}}, PlanSpace::kGeneral)->find("twice") !=
        std::string::npos);
  CHECK(planDefect(p, Plan{{Transfer{{0, 1}}, Transfer{{2, kIdle}}, Transfer{}}}, PlanSpace::kGeneral)
            ->find("both arms idle") != std::string::npos);
  Problem limited = p;
  limited.arms[0].reach.box = Box2{{0, 0}, {5, 10}};  // left cannot reach C (x = 6)
  CHECK(planDefect(limited, Plan{{Transfer{{0, 1}}, Transfer{{2, kIdle}}}}, PlanSpace::kPaired)
            ->find("does not reach") != std::string::npos);
  CHECK_FALSE(planDefect(limited, Plan{{Transfer{{0, 1}}, Transfer{{kIdle, 2}}}}, PlanSpace::kPaired));
  CHECK_THROWS_AS(planDefect(p, Plan{{Transfer{{7, 1}}}}, PlanSpace::kGeneral), ModelError);
}

TEST_CASE("straight-line solution: paths, arc lengths and cost agree", "[core][solution]") {
  const Problem p = handProblem(0.5);
  const Plan plan{{Transfer{{0, 1}}, Transfer{{2, kIdle}}}};
  const Solution s = straightLineSolution(p, plan, PlanSpace::kPaired, "test");
  REQUIRE(s.operations.size() == 5);
  CHECK(planOf(s).transfers == plan.transfers);
  CHECK(*s.cost == Approx(23.0 + std::sqrt(29.0)));
  CHECK(arcLength(s.operations[2].arms[0].path) == Approx(std::sqrt(29.0)));
  CHECK(s.operations[3].arms[1].path.size() == 1);  // idle arm waits: one waypoint at home
  CHECK_THROWS_AS(straightLineSolution(p, Plan{{Transfer{{0, 1}}}}, PlanSpace::kPaired, "x"), ModelError);
}
