// Every enum with a name table (duet/base/enum_names.h): each enumerator has exactly one
// name, names are distinct, and parseEnum(toString(e)) == e. The enumerators of an enum
// are found without the table: a template instantiated with a named enumerator prints
// that name in __PRETTY_FUNCTION__ (GCC and Clang), a value without one prints as a cast
// "(E)5". This is the technique of the magic_enum library (github.com/Neargye/magic_enum).
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "duet/base/enum_names.h"
#include "duet/base/termination.h"
#include "duet/core/model.h"
#include "duet/core/plan.h"
#include "duet/core/rearrangement.h"
#include "duet/core/solution.h"
#include "duet/core/tour_solver.h"
#include "duet/geometry/free_space.h"
#include "duet/milp/lp_solution.h"
#include "duet/milp/mip_solver.h"
#include "duet/milp/presolve.h"
#include "duet/milp/tsp/atsp_solver.h"
#include "duet/planners/disc_pair_motion.h"
#include "duet/planners/drrt.h"
#include "duet/planners/two_disc_coordination.h"

namespace {

constexpr int kProbeRange = 64;  // every tabled enum has its enumerators in [0, 64)

template <class E, E V>
bool isEnumerator() {
#if defined(__GNUC__) || defined(__clang__)
  const std::string_view f = __PRETTY_FUNCTION__;
  const std::size_t at = f.rfind("V = ");
  return at != std::string_view::npos && f[at + 4] != '(';
#else
#error "enum_names_test needs __PRETTY_FUNCTION__"
#endif
}

/// The values in [0, kProbeRange) that are enumerators of E.
template <class E, int... I>
std::set<int> enumeratorsOf(std::integer_sequence<int, I...>) {
  std::set<int> out;
  ((isEnumerator<E, static_cast<E>(I)>() ? void(out.insert(I)) : void()), ...);
  return out;
}
template <class E>
std::set<int> enumeratorsOf() {
  return enumeratorsOf<E>(std::make_integer_sequence<int, kProbeRange>{});
}

enum class Probe { kA = 0, kB = 2 };

}  // namespace

TEST_CASE("the enumerator probe tells named values from others", "[enum]") {
  CHECK(enumeratorsOf<Probe>() == std::set<int>{0, 2});
}

TEMPLATE_TEST_CASE("an enum's name table covers it and round-trips", "[enum]", duet::StopReason,
                   duet::milp::LpStatus, duet::milp::VarStatus, duet::milp::PresolveStatus,
                   duet::milp::MipStatus, duet::milp::tsp::TspStatus, duet::milp::tsp::TspModel,
                   duet::geometry::PathStatus, duet::planners::DiscPairStatus,
                   duet::planners::CoordinationStatus, duet::planners::NoScheduleReason,
                   duet::planners::DrrtStatus, duet::planners::DrrtMode, duet::core::Domain,
                   duet::core::PlanSpace, duet::core::OperationKind, duet::core::SolveStatus,
                   duet::core::Evaluation, duet::core::TourStatus, duet::core::TourMethod) {
  using E = TestType;
  const auto table = duet::enumTable<E>();
  const std::set<int> enumerators = enumeratorsOf<E>();
  REQUIRE(!enumerators.empty());
  CHECK(table.size() == enumerators.size());
  std::set<int> listed;
  std::set<std::string_view> names;
  for (const auto& row : table) {
    listed.insert(static_cast<int>(row.value));
    names.insert(row.name);
    CHECK(!row.name.empty());
    CHECK(row.name != "unknown");
  }
  CHECK(listed == enumerators);         // every enumerator has a row, no row names a non-enumerator
  CHECK(names.size() == table.size());  // names are distinct
  for (int v : enumerators) {
    const E e = static_cast<E>(v);
    INFO("value " << v << " name " << duet::toString(e));
    const auto back = duet::parseEnum<E>(duet::toString(e));
    REQUIRE(back.has_value());
    CHECK(*back == e);
  }
  CHECK(!duet::parseEnum<E>("no-such-name").has_value());
  CHECK(!duet::parseEnum<E>("").has_value());
}

TEST_CASE("names are the external spelling", "[enum]") {
  // Spot checks against the strings files and the command line use (docs/problem-format.md,
  // docs/methods.md): renaming an enumerator must not change these.
  CHECK(duet::toString(duet::milp::LpStatus::kTimeLimit) == "time_limit");
  CHECK(duet::toString(duet::milp::VarStatus::kAtLower) == "at_lower");
  CHECK(duet::toString(duet::milp::tsp::TspModel::kAsymmetric) == "atsp");
  CHECK(duet::toString(duet::core::SolveStatus::kNoPlan) == "no_plan");
  CHECK(duet::toString(duet::core::TourStatus::kNotFound) == "not_found");
  CHECK(duet::parseEnum<duet::core::PlanSpace>("general") == duet::core::PlanSpace::kGeneral);
  CHECK(duet::parseEnum<duet::core::PlanSpace>("General") == std::nullopt);  // case-sensitive
  CHECK(duet::toString(static_cast<duet::core::PlanSpace>(40)) == "unknown");
  CHECK(duet::enumNameJoined<duet::core::OperationKind>() == "transit, transfer");
  CHECK(duet::enumNameList<duet::core::TourMethod>() ==
        std::vector<std::string>{"auto", "exact", "heuristic"});
}
