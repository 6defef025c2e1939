// Benchmark of the ATSP/TSP heuristic (assignment + patching + iterated local
// search) on the TSPLIB instances with published optima.
//
//   duet_bench_tsp_heuristic [--data DIR] [--time-limit S] [--seed N]
//                            [--max-nodes N] [--csv FILE]
//
// For every instance in DIR/tsplib-atsp/optima.tsv and DIR/tsplib-tsp/optima.tsv
// with at most --max-nodes nodes (default 200 for TSP, all ATSP) it prints and
// writes: name, nodes, optimum, AP bound, patched length, final length, gap to
// the optimum in percent, kicks and time.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "duet/milp/tsp/heuristic.h"
#include "duet/milp/tsp/tsplib.h"

using namespace duet::milp::tsp;

int main(int argc, char** argv) {
  std::string data = DUET_DATA_DIR;
  double time_limit = 1.0;
  std::uint64_t seed = 1;
  int max_tsp_nodes = 200;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const std::string v = argv[i + 1];
    if (a == "--data")
      data = v;
    else if (a == "--time-limit")
      time_limit = std::stod(v);
    else if (a == "--seed")
      seed = std::stoull(v);
    else if (a == "--max-nodes")
      max_tsp_nodes = std::stoi(v);
    else if (a == "--csv")
      csv = v;
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "# duet " << DUET_BENCH_VERSION << " host " << host << " seed " << seed << " time_limit_s "
        << time_limit << "\n";
    out << "set,name,nodes,optimum,ap_bound,patched,length,gap_percent,kicks,best_time_s,time_s\n";
  }
  std::printf("%-6s %-10s %5s %9s %9s %9s %9s %7s %8s %7s %7s\n", "set", "name", "n", "optimum", "AP",
              "patched", "length", "gap%", "kicks", "t_best", "time");
  double sum_time = 0.0;
  for (const auto& [set, ext] : {std::pair<std::string, std::string>{"atsp", ".atsp"}, {"tsp", ".tsp"}}) {
    std::ifstream tsv(data + "/tsplib-" + set + "/optima.tsv");
    if (!tsv) {
      std::cerr << "no data at " << data << "\n";
      return 2;
    }
    std::string line;
    std::getline(tsv, line);
    while (std::getline(tsv, line)) {
      std::istringstream ls(line);
      std::string name;
      int nodes = 0;
      double opt = 0;
      ls >> name >> nodes >> opt;
      if (set == "tsp" && nodes > max_tsp_nodes) continue;
      const TsplibProblem p = readTsplib(data + "/tsplib-" + set + "/" + name + ext);
      const auto r =
          AtspHeuristic::solve(p.cost, {.time_limit_s = time_limit, .max_kicks = 1000000000, .seed = seed});
      const double gap = 100.0 * (r.length - opt) / opt;
      sum_time += r.time_s;
      std::printf("%-6s %-10s %5d %9.0f %9.0f %9.0f %9.0f %7.2f %8lld %7.3f %7.3f\n", set.c_str(),
                  name.c_str(), nodes, opt, r.ap_bound, r.patched_length, r.length, gap,
                  static_cast<long long>(r.kicks), r.best_time_s, r.time_s);
      if (out) {
        out << set << ',' << name << ',' << nodes << ',' << opt << ',' << r.ap_bound << ','
            << r.patched_length << ',' << r.length << ',' << gap << ',' << r.kicks << ',' << r.best_time_s
            << ',' << r.time_s << "\n";
      }
    }
  }
  std::printf("total time %.2f s\n", sum_time);
  return 0;
}
