// `duet solve` and `duet compare` end to end on the bundled examples: the JSON summary,
// the written solution passing `duet check` (a separate process reading the file), the
// statuses for a space with no plan and for the MILP that is not there yet, and the
// compare table / CSV.
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using duet_cli_test::Scratch;
using duet_cli_test::slurp;
using Result = duet_cli_test::Run;

std::string example(const std::string& name) {
  return std::string("'") + DUET_EXAMPLES_DIR + "/" + name + "'";
}

}  // namespace

TEST_CASE("duet solve writes solutions that duet check accepts", "[apps][solve]") {
  Scratch s;
  for (const std::string ex :
       {"picker-6.json", "picker-7-odd.json", "picker-10-split-reach.json", "picker-12-obstacles.json"}) {
    for (const std::string method : {"tom", "random", "single", "exhaustive"}) {
      if (method == "exhaustive" && ex == "picker-12-obstacles.json") continue;  // keep CI short
      for (const std::string lazy : {"", " --lazy"}) {
        INFO(ex << " " << method << lazy);
        const fs::path sol = s / "out.solution.json";
        fs::remove(sol);
        const Result r = s.duet("solve " + example(ex) + " --method " + method + lazy + " --json --out '" +
                                sol.string() + "'");
        const Json j = Json::parse(r.out);
        for (const char* key : {"status", "method", "space", "cost", "planner_queries", "time_s"})
          CHECK(j.contains(key));
        CHECK(j["method"] == method);
        // Every run has a plan except the single arm on the split-reach instance, where
        // each arm reaches only its side of the table, by construction.
        const bool expect_plan = !(method == "single" && ex == "picker-10-split-reach.json");
        CHECK((j["status"] == "solved") == expect_plan);
        if (j["status"] == "solved") {
          CHECK(r.code == 0);
          CHECK(j["cost"].is_number());
          CHECK(j["planner_queries"].get<long>() > 0);
          const Result c = s.duet("check " + example(ex) + " '" + sol.string() + "' --brief");
          CHECK(c.code == 0);
          CHECK(c.out.find("OK") != std::string::npos);
        } else {
          // No plan (e.g. the single arm with split reach, or every candidate collides):
          // a negative answer with a reason, never a crash.
          CHECK(r.code == 1);
          CHECK(j["message"].is_string());
          CHECK(j["cost"].is_null());
        }
      }
    }
  }
}

TEST_CASE("duet solve statuses and errors", "[apps][solve]") {
  Scratch s;
  // The MILP and exhaustive search are both exact over the space: equal costs; the
  // exported MTZ model is readable MPS.
  const std::string mps = (s / "m.mps").string();
  const Result milp =
      s.duet("solve " + example("picker-6.json") + " --method milp --json --export-mps '" + mps + "'");
  const Result exh = s.duet("solve " + example("picker-6.json") + " --method exhaustive --json");
  REQUIRE(milp.code == 0);
  REQUIRE(exh.code == 0);
  {
    const Json jm = Json::parse(milp.out), je = Json::parse(exh.out);
    CHECK(std::abs(jm["cost"].get<double>() - je["cost"].get<double>()) <=
          1e-9 * std::max(1.0, je["cost"].get<double>()));
    CHECK(jm["tour_optimal"].get<bool>());
  }
  CHECK(slurp(s / "m.mps").find("ROWS") != std::string::npos);
  const Result not_milp =
      s.duet("solve " + example("picker-6.json") + " --method tom --export-mps '" + mps + "'");
  CHECK(not_milp.code == 2);
  const Result bad = s.duet("solve " + example("picker-6.json") + " --method nope");
  CHECK(bad.code == 2);
  // Unbalanced reach in the paired space: a clear status, nothing written.
  const Result gen =
      s.duet("generate picker -n 4 --seed 2 --radius 0 --out '" + (s / "p.json").string() + "'");
  REQUIRE(gen.code == 0);
  Json p = Json::parse(slurp(s / "p.json"));
  // Arm 1 reaches only a corner that no object uses: arm 0 must carry all 4 objects.
  p["arms"][1]["reach"] = Json{{"min", {0.0, 0.0}}, {"max", {0.001, 0.001}}};
  std::ofstream(s / "q.json") << p.dump(1);
  const Result r = s.duet("solve '" + (s / "q.json").string() + "' --space paired --json");
  INFO(r.err);
  REQUIRE(r.code == 1);  // the edited problem is valid (not 2) and has no paired plan
  const Json j = Json::parse(r.out);
  CHECK(j["status"] == "infeasible");
  CHECK(j["cost"].is_null());
  const Result g = s.duet("solve '" + (s / "q.json").string() + "' --space general --json");
  CHECK(g.code == 0);
}

TEST_CASE("duet compare prints a table and a CSV", "[apps][compare]") {
  Scratch s;
  const Result r = s.duet("compare " + example("picker-6.json") + " --csv '" + (s / "t.csv").string() + "'");
  CHECK(r.code == 0);
  for (const char* m : {"tom", "lazy-tom", "exhaustive", "random", "single"})
    CHECK(r.out.find(m) != std::string::npos);
  const std::string csv = slurp(s / "t.csv");
  CHECK(csv.find("method,status,cost,ratio,planner_queries,combinatorial_time_s,planning_time_s,check") !=
        std::string::npos);
  CHECK(csv.find("\nexhaustive,solved,") != std::string::npos);
  CHECK(csv.find("INVALID") == std::string::npos);
}

TEST_CASE("duet compare reports methods that refuse an instance as skipped", "[apps][compare]") {
  Scratch s;
  const Result r = s.duet("compare " + example("picker-24.json") + " --methods tom,exhaustive,milp --csv '" +
                          (s / "t.csv").string() + "'");
  CHECK(r.code == 0);
  const std::string csv = slurp(s / "t.csv");
  CHECK(csv.find("\ntom,solved,") != std::string::npos);
  CHECK(csv.find("\nexhaustive,skipped,") != std::string::npos);
  CHECK(csv.find("\nmilp,skipped,") != std::string::npos);
  CHECK(s.duet("compare " + example("picker-6.json") + " --methods tom,nope").code == 2);
}

TEST_CASE("duet solve --planner fast|fast-only|drrt|straight: written plans pass duet check",
          "[apps][solve][planner]") {
  Scratch s;
  const fs::path pb = s / "gen.problem.json";
  for (const std::string seed : {"5", "6"}) {
    REQUIRE(
        s.duet("generate picker -n 6 --obstacles 2 --radius 0.02 -s " + seed + " -o '" + pb.string() + "'")
            .code == 0);
    for (const std::string planner : {"fast", "fast-only", "drrt", "straight"}) {
      INFO("seed " << seed << ", planner " << planner);
      const fs::path sol = s / "gen.solution.json";
      fs::remove(sol);
      const Result r = s.duet("solve '" + pb.string() + "' --lazy --planner " + planner + " --json -o '" +
                              sol.string() + "'");
      REQUIRE((r.code == 0 || r.code == 1));
      if (r.code == 1) {
        // The straight-line planner may find no plan among obstacles; the others must.
        CHECK(planner == "straight");
        continue;
      }
      const Result c = s.duet("check '" + pb.string() + "' '" + sol.string() + "'");
      INFO(c.out << c.err);
      CHECK(c.code == 0);
    }
  }
  CHECK(s.duet("solve '" + pb.string() + "' --planner nosuch").code == 2);
}

TEST_CASE("duet solve --tour auto|exact|heuristic: the exact tour is never longer", "[apps][solve][tour]") {
  Scratch s;
  const fs::path pb = s / "tour.problem.json";
  // 40 objects: about 20 matched transfers, past Held-Karp's 15 tour vertices.
  REQUIRE(s.duet("generate picker -n 40 --radius 0 -s 3 -o '" + pb.string() + "'").code == 0);
  Json by[3];
  const std::string names[3] = {"auto", "exact", "heuristic"};
  for (int k = 0; k < 3; ++k) {
    INFO("--tour " << names[k]);
    const fs::path sol = s / "tour.solution.json";
    fs::remove(sol);
    const Result r = s.duet("solve '" + pb.string() + "' --method tom --planner straight --tour " + names[k] +
                            " --json -o '" + sol.string() + "'");
    REQUIRE(r.code == 0);
    by[k] = Json::parse(r.out);
    REQUIRE(by[k].contains("tour_method"));
    CHECK(s.duet("check '" + pb.string() + "' '" + sol.string() + "' --brief").code == 0);
  }
  const std::string exact_method = by[1]["tour_method"].get<std::string>();
  CHECK((exact_method == "branch-and-cut" || exact_method == "heuristic+ap-bound"));
  CHECK(by[1]["tour_optimal"].get<bool>());
  CHECK(by[0]["tour_optimal"].get<bool>());  // auto: exact at this size
  CHECK(std::abs(by[0]["cost"].get<double>() - by[1]["cost"].get<double>()) <=
        1e-9 * by[1]["cost"].get<double>());
  const std::string heuristic_method = by[2]["tour_method"].get<std::string>();
  CHECK((heuristic_method == "heuristic" || heuristic_method == "heuristic+ap-bound"));
  CHECK(by[2]["cost"].get<double>() >= by[1]["cost"].get<double>() - 1e-9 * by[1]["cost"].get<double>());
  CHECK(s.duet("solve '" + pb.string() + "' --tour nosuch").code == 2);
  CHECK(s.duet("compare '" + pb.string() + "' --methods tom --planner straight --tour heuristic").code == 0);
}

TEST_CASE("duet solve on a kuka problem: the methods write plans that duet check accepts",
          "[apps][solve][kuka]") {
  Scratch s;
  const fs::path pb = s / "kuka.problem.json";
  REQUIRE(s.duet("generate kuka -n 3 -s 2 --blocks 1 -o '" + pb.string() + "'").code == 0);
  // Eager MILP and exhaustive search plan every motion (tens of dRRT* queries): the
  // planner tests run them on a smaller roadmap; here their lazy variants.
  for (const std::string run :
       {"tom", "tom --lazy", "milp --lazy", "exhaustive --lazy", "random-redraw", "single --lazy"}) {
    INFO(run);
    const fs::path sol = s / "kuka.solution.json";
    fs::remove(sol);
    const Result r =
        s.duet("solve '" + pb.string() + "' --method " + run + " --json -o '" + sol.string() + "'");
    INFO(r.out << r.err);
    // Every method has a plan here, the redrawn random split too (its seed is fixed: a
    // draw of seed 1's sequence has plannable motions on this instance; the single draw
    // of `random` does not).
    REQUIRE(r.code == 0);
    const Json j = Json::parse(r.out);
    CHECK(j["status"] == "solved");
    CHECK(j["planner_queries"].get<long>() > 0);
    const Result c = s.duet("check '" + pb.string() + "' '" + sol.string() + "'");
    INFO(c.out << c.err);
    CHECK(c.code == 0);
  }
  // The straight planner: a plan or a clean "no plan" (transfers that drag the held
  // object along the table fail), never an error.
  const Result st = s.duet("solve '" + pb.string() + "' --planner straight --json");
  CHECK((st.code == 0 || st.code == 1));
  // Picker planners are refused for a kuka problem, with a message.
  const Result bad = s.duet("solve '" + pb.string() + "' --planner fast");
  CHECK(bad.code == 2);
  CHECK(bad.err.find("kuka") != std::string::npos);
}
