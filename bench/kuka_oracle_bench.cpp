// The Kuka MotionOracle on one problem file (docs/benchmarks.md, "Kuka oracle"):
// roadmap build time per vertex count, then every transfer and the transits from and
// to home planned once, with straight motions first (the default) and with dRRT* for
// every query; per setting: queries planned / failed (and why: a grasp missing, the
// arms colliding at an endpoint, no roadmap connection, no path within the limit), how
// many were straight motions, total and largest query time, CPU seconds.
//
//   duet_bench_kuka_oracle PROBLEM [--vertices 500,1000,2000] [--time-limit S]
//                          [--iterations N]   (N > 0: iteration limit, no time limit)
//                          [--csv FILE]       one row per query (no timings: with
//                                             --iterations the file is deterministic)
//                          [--modes]          dRRT* for every query (no straight motions
//                                             first), once per dRRT* variant: sweep, paper
//                                             (fixed roadmaps, the oracle's default) and
//                                             paper-densify (grown roadmaps); the CSV then
//                                             has the query time and the first solution's
//                                             time (docs/drrt.md)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "duet/core/io.h"
#include "duet/planners/kuka_oracle.h"

using namespace duet;

namespace {

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::vector<int> parseList(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::printf(
        "usage: duet_bench_kuka_oracle PROBLEM [--vertices 500,1000,2000] [--time-limit S] [--iterations N]\n"
        "                              [--csv FILE]\n");
    return argc < 2 ? 2 : 0;
  }
  const std::string file = argv[1];
  std::vector<int> vertices{500, 1000, 2000};
  double time_limit = 3.0;
  long iterations = 0;
  std::string csv;
  bool modes = false;
  for (int i = 2; i < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--modes") {
      modes = true;
      --i;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "option %s needs a value\n", a.c_str());
      return 2;
    }
    if (a == "--vertices")
      vertices = parseList(argv[i + 1]);
    else if (a == "--time-limit")
      time_limit = std::stod(argv[i + 1]);
    else if (a == "--iterations")
      iterations = std::stol(argv[i + 1]);
    else if (a == "--csv")
      csv = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const core::Problem problem = core::parseProblemFile(file);
  std::ofstream rows;
  if (!csv.empty()) {
    rows.open(csv);
    if (!rows) {
      std::fprintf(stderr, "cannot write %s\n", csv.c_str());
      return 2;
    }
    rows << "vertices,straight_first,query,status,length0,length1,drrt_status,iterations,converged,tree_"
            "size,variant,time_s,first_solution_s,lower_bound,informed,random,best_first\n";
  }
  const int n = problem.numObjects();
  std::vector<core::Transfer> transfers;
  for (int a = core::kIdle; a < n; ++a)
    for (int b = core::kIdle; b < n; ++b)
      if (a != b) transfers.push_back(core::Transfer{{a, b}});
  std::printf("%s: %d objects, %zu blocks, %zu transfers; dRRT* %s\n", file.c_str(), n, problem.blocks.size(),
              transfers.size(),
              iterations > 0 ? ("iteration limit " + std::to_string(iterations)).c_str()
                             : ("time limit " + std::to_string(time_limit) + " s").c_str());
  std::printf("%8s %9s %10s %8s %8s %9s %10s %10s %8s\n", "vertices", "straight1", "roadmap_s", "planned",
              "failed", "straight", "total_s", "max_q_s", "cpu_s");
  struct Variant {
    const char* name;
    planners::DrrtMode mode;
    bool densify;
  };
  const std::vector<Variant> variants =
      modes ? std::vector<Variant>{{"sweep", planners::DrrtMode::kSweep, false},
                                   {"paper", planners::DrrtMode::kPaper, false},
                                   {"paper-densify", planners::DrrtMode::kPaper, true}}
            : std::vector<Variant>{{"default", planners::DrrtMode::kPaper, false}};
  for (const int v : vertices) {
    for (const bool straight_first : {true, false}) {
      if (modes && straight_first) continue;
      for (const Variant& var : variants) {
        planners::KukaOracle::Options o;
        o.prm.vertices = v;
        o.straight_first = straight_first;
        if (modes) {
          o.drrt.mode = var.mode;
          if (var.densify) o.drrt.densify_every = planners::DrrtOptions{}.densify_every;
        }
        o.drrt.time_limit_s = iterations > 0 ? 0.0 : time_limit;
        o.drrt.max_iterations = iterations;
        const double cpu0 = cpuSeconds();
        planners::KukaOracle oracle(problem, o);
        oracle.roadmap(0);  // builds both
        int planned = 0, failed = 0;
        std::map<std::string, int> reasons;
        double total = 0.0, largest = 0.0;
        const auto timed = [&](auto&& query, const std::string& name) {
          const int drrt_before = oracle.drrtQueries();
          const auto t0 = std::chrono::steady_clock::now();
          const core::MotionResult r = query();
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          total += s;
          largest = std::max(largest, s);
          ++(r.planned() ? planned : failed);
          if (rows.is_open()) {
            const bool drrt = oracle.drrtQueries() > drrt_before;
            const planners::DrrtResult& d = oracle.lastDrrt();
            char line[512];
            std::snprintf(
                line, sizeof line, "%d,%d,%s,%s,%.12g,%.12g,%s,%ld,%d,%zu,%s,%.4f,%.6f,%.12g,%ld,%ld,%ld", v,
                straight_first ? 1 : 0, name.c_str(),
                r.planned()   ? "planned"
                : r.stopped() ? "stopped"
                              : "failed",
                r.length[0], r.length[1], drrt ? duet::toString(d.status).data() : "-",
                drrt ? d.iterations : 0L, drrt && d.converged ? 1 : 0, drrt ? d.tree_size : std::size_t{0},
                var.name, s, drrt && !d.improvement_times_s.empty() ? d.improvement_times_s.front() : -1.0,
                drrt ? d.lower_bound : 0.0, drrt ? d.informed_expansions : 0L,
                drrt ? d.random_expansions : 0L, drrt ? d.best_first_expansions : 0L);
            rows << line << "\n";
          }
          if (!r.planned()) {
            const std::string& why = oracle.lastFailure();
            for (const char* c : {"cannot grasp", "invalid_endpoint", "unreachable", "not_found"})
              if (why.find(c) != std::string::npos) ++reasons[c];
          }
        };
        for (const core::Transfer& t : transfers) {
          const std::string w = "(" + std::to_string(t.object[0]) + " " + std::to_string(t.object[1]) + ")";
          timed([&] { return oracle.transfer(t); }, "transfer " + w);
          timed([&] { return oracle.transit(core::kHome, t); }, "transit home->" + w);
          timed([&] { return oracle.transit(t, core::kHome); }, "transit " + w + "->home");
        }
        std::printf("%8d %9s %10.3f %8d %8d %9d %10.2f %10.3f %8.2f %s\n", v, straight_first ? "yes" : "no",
                    oracle.roadmapBuildTime(), planned, failed, oracle.straightSuccesses(), total, largest,
                    cpuSeconds() - cpu0, var.name);
        std::printf("         failures:");
        for (const auto& [why, count] : reasons) std::printf(" %s %d;", why.c_str(), count);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
