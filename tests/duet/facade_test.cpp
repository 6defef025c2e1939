// The facade against the command it replaces: duet::solve on examples/picker-6.json
// gives what `duet solve --json` printed before the command was built on it (cost,
// distinct planner queries, transfers per method), compare's rows and best cost, the
// registry and its documentation, progress reports, and bad requests.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "duet/core/errors.h"
#include "duet/duet.h"
#include "duet/planners/kuka_oracle.h"
#include "duet/planners/picker_oracle.h"

namespace fs = std::filesystem;

namespace {

const fs::path kExamples = DUET_EXAMPLES_DIR;

const duet::core::Problem& picker6() {
  static const duet::core::Problem p = duet::readProblem(kExamples / "picker-6.json");
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("facade solve on picker-6 equals the command's earlier output", "[duet][solve]") {
  struct Expected {
    const char* method;
    duet::core::Evaluation evaluation;
    double cost;
    std::int64_t queries;
    std::size_t transfers;
  };
  // `duet solve examples/picker-6.json -m METHOD [--lazy] --json` before the facade.
  const Expected expected[] = {
      {"tom", duet::core::Evaluation::kEager, 2.7491719177152776, 54, 3},
      {"tom", duet::core::Evaluation::kLazy, 2.7491719177152776, 7, 3},
      {"milp", duet::core::Evaluation::kEager, 2.3250475439188962, 1086, 3},
      {"exhaustive", duet::core::Evaluation::kEager, 2.3250475439188962, 1086, 3},
      {"random", duet::core::Evaluation::kEager, 5.644230679299792, 11, 5},
      {"single", duet::core::Evaluation::kEager, 4.740361371839479, 96, 6},
  };
  for (const Expected& e : expected) {
    INFO(e.method << " " << duet::toString(e.evaluation));
    duet::SolveRequest request;
    request.method = e.method;
    request.evaluation = e.evaluation;
    request.paper_tom = true;  // the output above is the paper's TOM's
    const duet::SolveReport report = duet::solve(picker6(), request);
    const duet::core::SolveResult& r = report.result;
    REQUIRE(r.status == duet::core::SolveStatus::kSolved);
    REQUIRE(r.has_plan);
    CHECK(r.cost == Approx(e.cost).epsilon(1e-12));
    CHECK(r.planner_queries == e.queries);
    CHECK(r.plan.transfers.size() == e.transfers);
    CHECK(report.planner == "fast");
    CHECK(report.checked);
    CHECK(report.check.valid());
    // The solution is what --out writes: it reads back and passes the checker.
    REQUIRE(report.solution.cost.has_value());
    CHECK(*report.solution.cost == Approx(r.cost));
    CHECK(report.solution.operations.size() == 2 * e.transfers + 1);
  }
}

TEST_CASE("facade writeSolution / readSolution / checkSolution round trip", "[duet][io]") {
  const duet::SolveReport report = duet::solve(picker6(), duet::SolveRequest{});
  const fs::path dir = fs::temp_directory_path() / ("duet-facade-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "plan.json";
  duet::writeSolution(file, report.solution, picker6());
  const duet::core::Solution back = duet::readSolution(file, picker6());
  CHECK(back.operations.size() == report.solution.operations.size());
  CHECK(duet::checkSolution(picker6(), back).valid());
  duet::writeProblem(dir / "p.json", picker6());
  CHECK(duet::readProblem(dir / "p.json").numObjects() == picker6().numObjects());
  fs::remove_all(dir);
}

TEST_CASE("facade validateProblem: a problem built in code is validated as a file is", "[duet][io]") {
  const duet::core::Problem same = duet::validateProblem(picker6());
  CHECK(same.numObjects() == picker6().numObjects());
  duet::core::Problem bad = picker6();
  bad.objects[3].radius = -0.01;
  try {
    (void)duet::validateProblem(bad, "in-code");
    FAIL("a negative radius was accepted");
  } catch (const duet::core::InputError& e) {
    CHECK(e.file() == "in-code");
    CHECK(e.pointer() == "/objects/3/radius");
  }
  duet::core::Problem blocked = picker6();  // object a's start inside the obstacle: a geometric check
  blocked.objects[0].start = duet::core::Pose::onTable(0.5, 0.5);
  CHECK_THROWS_AS(duet::validateProblem(blocked), duet::InputError);
}

TEST_CASE("facade compare: rows, best cost and ratios", "[duet][compare]") {
  duet::CompareRequest request;
  const duet::CompareReport report = duet::compare(picker6(), request);
  const std::vector<std::string> names = duet::defaultCompareMethods(picker6());
  REQUIRE(report.rows.size() == names.size());
  CHECK_FALSE(report.interrupted);
  double least = INFINITY;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const duet::CompareRow& row = report.rows[k];
    INFO(row.method);
    CHECK(row.method == names[k]);
    CHECK(row.status == "solved");
    CHECK(row.check == "ok");
    least = std::min(least, row.cost);
    CHECK(row.ratio == Approx(row.cost / report.best_cost));
    CHECK(row.ratio >= 1.0 - 1e-12);
  }
  CHECK(report.best_cost == least);
  // Exhaustive search is exact over the space: its row has the best cost.
  const auto exhaustive = std::find_if(report.rows.begin(), report.rows.end(),
                                       [](const duet::CompareRow& r) { return r.method == "exhaustive"; });
  REQUIRE(exhaustive != report.rows.end());
  CHECK(exhaustive->ratio == Approx(1.0));

  // A method that refuses the instance is a row "skipped"; an unknown one is an error.
  request.methods = {"tom", "exhaustive"};
  const duet::core::Problem big = duet::readProblem(kExamples / "picker-24.json");
  const duet::CompareReport skipped = duet::compare(big, request);
  REQUIRE(skipped.rows.size() == 2);
  CHECK(skipped.rows[0].status == "solved");
  CHECK(skipped.rows[1].status == "skipped");
  CHECK_FALSE(skipped.rows[1].note.empty());
  request.methods = {"tom", "lazy-nope"};
  CHECK_THROWS_AS(duet::compare(picker6(), request), duet::InputError);
}

TEST_CASE("facade compare: a plan the checker rejects is invalid, never the best, an error is error",
          "[duet][compare]") {
  duet::SolveRequest request;
  request.method = "tom";
  const duet::SolveReport good = duet::solve(picker6(), request);
  REQUIRE(good.result.has_plan);
  REQUIRE(good.checked);
  REQUIRE(good.check.valid());
  const duet::CompareRow ok = duet::compareRow("tom", good);
  CHECK(ok.status == "solved");
  CHECK(ok.check == "ok");
  CHECK(ok.validPlan());

  // The same run with a cheaper cost that the checker rejected: shown invalid.
  duet::SolveReport bad = good;
  bad.result.cost = good.result.cost / 2;
  bad.check.violations.push_back({"cost", -1, "recorded cost differs from the plan's"});
  const duet::CompareRow invalid = duet::compareRow("lazy-tom", bad);
  CHECK(invalid.status == "invalid");
  CHECK(invalid.check == "INVALID [cost]");
  CHECK_FALSE(invalid.validPlan());
  CHECK(invalid.note == "recorded cost differs from the plan's");
  // A plan that was never checked is not a result either.
  duet::SolveReport unchecked = good;
  unchecked.checked = false;
  unchecked.check = {};
  CHECK(duet::compareRow("x", unchecked).status == "invalid");

  duet::CompareReport report;
  report.rows = {ok, invalid};
  duet::CompareRow error;
  error.method = "milp";
  error.status = "error";
  error.note = "internal";
  report.rows.push_back(error);
  duet::rankCompareRows(report);
  CHECK(report.best_cost == good.result.cost);  // not the invalid row's half cost
  CHECK(report.rows[0].ratio == Approx(1.0));
  CHECK(std::isnan(report.rows[1].ratio));
  CHECK(std::isnan(report.rows[2].ratio));
  CHECK(report.invalid == 1);
  CHECK(report.errors == 1);

  // Only invalid rows: no best cost at all.
  duet::CompareReport only_invalid;
  only_invalid.rows = {invalid};
  duet::rankCompareRows(only_invalid);
  CHECK(std::isnan(only_invalid.best_cost));
}

TEST_CASE("facade compare stops at a cancel: the rest are not run", "[duet][compare][termination]") {
  duet::CancelFlag cancel;
  cancel.request();
  duet::CompareRequest request;
  request.methods = {"tom", "exhaustive", "single"};
  request.termination = duet::Termination::onCancel(&cancel);
  const duet::CompareReport report = duet::compare(picker6(), request);
  CHECK(report.interrupted);
  REQUIRE(report.rows.size() == 3);
  for (const duet::CompareRow& row : report.rows) CHECK(row.status == "interrupted");
  CHECK(report.rows[1].note == "not run");
  CHECK(std::isnan(report.best_cost));
}

TEST_CASE("registry: names, domains, and every name documented", "[duet][registry]") {
  const std::vector<std::string> methods = duet::methodNames();
  CHECK(methods == std::vector<std::string>{"tom", "milp", "exhaustive", "random", "single", "exact",
                                            "exhaustive-tree", "random-redraw"});
  const std::vector<std::string> planners = duet::plannerNames();
  CHECK(planners == std::vector<std::string>{"auto", "fast", "fast-only", "drrt", "straight", "drrt-only"});
  for (const std::string& m : methods) {
    REQUIRE(duet::findMethod(m) != nullptr);
    CHECK(duet::methodHelp().find(m + " (") != std::string::npos);
  }
  CHECK(duet::findMethod("nope") == nullptr);
  CHECK(duet::findPlanner("nope") == nullptr);
  // Every method the registry names is one core can build, and the other way round.
  for (const std::string& m : methods) CHECK(duet::core::makeMethod(m, 1) != nullptr);

  const std::string docs = slurp(fs::path(DUET_DOCS_DIR) / "methods.md");
  REQUIRE_FALSE(docs.empty());
  for (const std::string& name : methods) {
    INFO(name);
    CHECK(docs.find("`" + name + "`") != std::string::npos);
  }
  for (const std::string& name : planners) {
    INFO(name);
    CHECK(docs.find("`" + name + "`") != std::string::npos);
  }

  // auto means fast on a picker problem, drrt on a Kuka problem; picker-only planners
  // are refused on a Kuka problem.
  CHECK(duet::effectivePlanner(picker6(), "auto") == "fast");
  const duet::core::Problem kuka = duet::readProblem(kExamples / "kuka-4.json");
  CHECK(duet::effectivePlanner(kuka, "auto") == "drrt");
  for (const duet::PlannerInfo& p : duet::plannerRegistry()) {
    INFO(p.name);
    CHECK(p.picker);  // every planner serves picker problems today
    if (p.kuka) {
      CHECK_NOTHROW(duet::effectivePlanner(kuka, p.name));
    } else {
      CHECK_THROWS_AS(duet::effectivePlanner(kuka, p.name), duet::InputError);
    }
  }
  CHECK_THROWS_AS(duet::makeOracle(picker6(), "nope"), duet::InputError);
  CHECK(duet::makeOracle(picker6(), "straight") != nullptr);
}

TEST_CASE("facade solve refuses bad requests", "[duet][solve]") {
  duet::SolveRequest request;
  request.method = "nope";
  CHECK_THROWS_AS(duet::solve(picker6(), request), duet::InputError);
  request = {};
  request.planner = "nope";
  CHECK_THROWS_AS(duet::solve(picker6(), request), duet::InputError);
  for (const double t : {0.0, -1.0, std::nan("")}) {
    request = {};
    request.time_limit_s = t;
    CHECK_THROWS_AS(duet::solve(picker6(), request), duet::InputError);
  }
  // Exhaustive search beyond its size limit refuses the instance.
  request = {};
  request.method = "exhaustive";
  CHECK_THROWS_AS(duet::solve(duet::readProblem(kExamples / "picker-24.json"), request), duet::InputError);
}

TEST_CASE("facade progress: paced reports, one final report with the exact query count", "[duet][progress]") {
  for (const auto& [method, paper_tom] :
       {std::pair{"tom", true}, std::pair{"tom", false}, std::pair{"exhaustive", false}}) {
    INFO(method << (paper_tom ? " (paper)" : ""));
    std::vector<duet::Progress> seen;
    duet::SolveRequest request;
    request.method = method;
    request.space = duet::core::PlanSpace::kPaired;
    request.paper_tom = paper_tom;
    request.progress_interval_s = 0.0;  // every cost read that moved the query count
    request.progress = [&seen](const duet::Progress& p) { seen.push_back(p); };
    const duet::SolveReport report = duet::solve(picker6(), request);
    REQUIRE(report.result.status == duet::core::SolveStatus::kSolved);
    REQUIRE(seen.size() >= 2);
    CHECK(seen.back().final);
    CHECK(std::count_if(seen.begin(), seen.end(), [](const duet::Progress& p) { return p.final; }) == 1);
    for (std::size_t k = 1; k < seen.size(); ++k) {
      CHECK(seen[k].queries >= seen[k - 1].queries);
      CHECK(seen[k].elapsed_s >= seen[k - 1].elapsed_s);
    }
    // Eager, paired space, even n, full reach: Eq. 12's denominator (the paper's tom),
    // the transits between both orientations of the n/2 pairs and home (tom), and Eq. 6
    // (exhaustive) count the queries exactly.
    const std::int64_t n = picker6().numObjects();
    const std::int64_t formula = std::string(method) == "tom"
                                     ? n * (n - 1) + (paper_tom ? (n / 2 + 1) * (n / 2) : n * n)
                                     : n * (n - 1) * (1 + (n - 2) * (n - 3) + 2);
    CHECK(seen.back().queries_expected == formula);
    CHECK(seen.back().queries == report.result.planner_queries);
    CHECK(report.result.planner_queries == formula);
    CHECK(seen.back().method == method);
    CHECK(seen.back().incumbent == Approx(report.result.cost));
    CHECK(std::isnan(seen.front().incumbent));
  }
  // The general space has no closed form: -1. A paced solve reports rarely.
  int calls = 0;
  duet::SolveRequest request;
  request.progress = [&calls](const duet::Progress& p) {
    ++calls;
    CHECK(p.queries_expected == -1);
  };
  duet::solve(picker6(), request);
  CHECK(calls >= 1);
  CHECK(calls <=
        3);  // a solve of a few hundredths of a second: the final report and at most a paced one or two
}

TEST_CASE("facade progress of the eager MILP: the branch-and-cut's bound and incumbent",
          "[duet][progress][milp]") {
  std::vector<duet::Progress> seen;
  duet::SolveRequest request;
  request.method = "milp";
  request.progress = [&seen](const duet::Progress& p) { seen.push_back(p); };
  const duet::SolveReport report = duet::solve(picker6(), request);
  REQUIRE(report.result.status == duet::core::SolveStatus::kSolved);
  REQUIRE_FALSE(seen.empty());
  REQUIRE(seen.back().final);
  // The root row of the branch-and-cut always reports a dual bound; it never exceeds the
  // optimum, and an incumbent never lies below the bound.
  bool bounded = false;
  for (const duet::Progress& p : seen) {
    if (p.final || std::isnan(p.bound)) continue;
    bounded = true;
    CHECK(p.bound <= report.result.cost + 1e-6);
    if (!std::isnan(p.incumbent)) CHECK(p.incumbent >= p.bound - 1e-6);
  }
  CHECK(bounded);
  // Proven optimal: the final bound is the cost.
  CHECK(seen.back().bound == Approx(report.result.cost));
  CHECK(seen.back().incumbent == Approx(report.result.cost));
}

TEST_CASE(
    "facade: --planner drrt and drrt-only on kuka have no straight shortcut, auto keeps it, settings reach "
    "the planner",
    "[duet][registry]") {
  const duet::core::Problem p = duet::readProblem(std::string(DUET_EXAMPLES_DIR) + "/kuka-4.json");
  const duet::PlannerSettings settings{.roadmap_vertices = 321, .query_time_s = 0.7, .seed = 42};
  const auto only = duet::makeOracle(p, "drrt-only", settings);
  const auto* o = dynamic_cast<const duet::planners::KukaOracle*>(only.get());
  REQUIRE(o != nullptr);
  CHECK_FALSE(o->options().straight_first);
  CHECK(o->options().prm.vertices == 321);
  const auto drrt = duet::makeOracle(p, "drrt", settings);
  const auto* k = dynamic_cast<const duet::planners::KukaOracle*>(drrt.get());
  REQUIRE(k != nullptr);
  CHECK_FALSE(k->options().straight_first);
  CHECK(k->options().prm.vertices == 321);
  CHECK(k->options().drrt.time_limit_s == 0.7);
  CHECK(k->options().prm.seed == 42);
  const auto automatic = duet::makeOracle(p, "auto");
  const auto* a = dynamic_cast<const duet::planners::KukaOracle*>(automatic.get());
  REQUIRE(a != nullptr);
  CHECK(a->options().straight_first);
  CHECK_THROWS_AS(duet::makeOracle(p, "drrt", {.roadmap_vertices = -1}), duet::InputError);
  CHECK_THROWS_AS(duet::makeOracle(p, "drrt", {.query_iterations = -1}), duet::InputError);
  // An iteration budget replaces the wall-clock limit, unless both are given.
  const auto iter = duet::makeOracle(p, "drrt", {.query_iterations = 77});
  const auto* ki = dynamic_cast<const duet::planners::KukaOracle*>(iter.get());
  REQUIRE(ki != nullptr);
  CHECK(ki->options().drrt.max_iterations == 77);
  CHECK(ki->options().drrt.time_limit_s == 0.0);
  const auto both = duet::makeOracle(p, "drrt", {.query_time_s = 0.5, .query_iterations = 77});
  const auto* kb = dynamic_cast<const duet::planners::KukaOracle*>(both.get());
  REQUIRE(kb != nullptr);
  CHECK(kb->options().drrt.max_iterations == 77);
  CHECK(kb->options().drrt.time_limit_s == 0.5);
  // The picker's dRRT* and the fast planner's dRRT* fallback take it too.
  const duet::core::Problem picker = duet::readProblem(std::string(DUET_EXAMPLES_DIR) + "/picker-6.json");
  for (const char* planner : {"drrt", "fast"}) {
    INFO(planner);
    const auto po = duet::makeOracle(picker, planner, {.query_iterations = 55});
    const auto* pk = dynamic_cast<const duet::planners::PickerOracle*>(po.get());
    REQUIRE(pk != nullptr);
    CHECK(pk->options().drrt.max_iterations == 55);
    CHECK(pk->options().drrt.time_limit_s == 0.0);
  }
  // The dRRT* mode: paper by default, sweep when named, an unknown name refused.
  CHECK(k->options().drrt.mode == duet::planners::DrrtMode::kPaper);
  const auto sweep = duet::makeOracle(p, "drrt", {.drrt_mode = "sweep"});
  const auto* s = dynamic_cast<const duet::planners::KukaOracle*>(sweep.get());
  REQUIRE(s != nullptr);
  CHECK(s->options().drrt.mode == duet::planners::DrrtMode::kSweep);
  CHECK_THROWS_AS(duet::makeOracle(p, "drrt", {.drrt_mode = "fast"}), duet::InputError);
}

TEST_CASE("facade solve with bound: certified gaps of tom and exact", "[duet][solve][bound]") {
  for (const char* space : {"paired", "general"}) {
    INFO(space);
    duet::SolveRequest request;
    request.space = *duet::parseEnum<duet::core::PlanSpace>(space);
    request.planner = "straight";
    request.method = "exhaustive";
    const duet::SolveReport ex = duet::solve(picker6(), request);
    REQUIRE(ex.result.status == duet::core::SolveStatus::kSolved);
    CHECK(std::isnan(ex.bound));  // not asked for
    request.bound = true;
    request.method = "tom";
    const duet::SolveReport tom = duet::solve(picker6(), request);
    REQUIRE(tom.result.has_plan);
    REQUIRE(std::isfinite(tom.bound));
    CHECK(tom.bound <= ex.result.cost + 1e-9);
    CHECK(tom.gap >= 0.0);
    CHECK(tom.gap >= tom.result.cost / ex.result.cost - 1.0 - 1e-9);  // the gap bounds the true gap
    request.method = "exact";
    const duet::SolveReport exact = duet::solve(picker6(), request);
    REQUIRE(exact.result.status == duet::core::SolveStatus::kSolved);
    CHECK(exact.checked);
    CHECK(exact.check.valid());
    CHECK(std::abs(exact.result.cost - ex.result.cost) <= 1e-9 * std::max(1.0, ex.result.cost));
    CHECK(exact.bound <= exact.result.cost);
    CHECK(exact.gap == 0.0);
  }
}
