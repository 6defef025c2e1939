// duet bench run|merge|plot: the paper's evaluation (duet/facade/bench.h; docs/results.md).
//   run    a (shard of a) figure's grid into DIR/figF.csv, one row per run, resumable;
//   merge  join the CSVs of shards into one;
//   plot   the figures of a directory's CSVs as SVG and PNG (bench/plot_bench.py).
// Progress on stderr: a bar with the count, failures and an ETA on a terminal, one line
// per finished run otherwise; --quiet silences it.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "duet/duet.h"

#ifndef DUET_SOURCE_DIR
#define DUET_SOURCE_DIR "."
#endif

namespace duet::app {
namespace {

struct BenchRunOptions {
  int figure = 0;
  bool quick = false;
  int instances = 0;
  std::string n;
  double time_limit_s = 0;
  double query_time_s = -1;
  long query_iterations = -1;
  std::string methods;
  std::string evaluation = "both";
  std::string planner;
  std::string space;
  std::string shard = "1/1";
  std::string out;
  bool quiet = false;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string eta(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

bench::BenchOptions toOptions(const BenchRunOptions& c) {
  bench::BenchOptions o = c.quick ? bench::quickDefaults(c.figure) : bench::BenchOptions{};
  o.figure = c.figure;
  if (c.instances > 0) o.instances = c.instances;
  if (!c.n.empty()) {
    o.n.clear();
    for (const std::string& v : splitList(c.n)) {
      try {
        o.n.push_back(std::stoi(v));
      } catch (const std::exception&) {
        throw InputError("--n: not an integer list: '" + c.n + "'");
      }
    }
  }
  if (c.time_limit_s > 0) o.time_limit_s = c.time_limit_s;
  if (c.query_time_s >= 0) o.query_time_s = c.query_time_s;
  if (c.query_iterations >= 0) o.query_iterations = c.query_iterations;
  if (!c.methods.empty()) o.methods = splitList(c.methods);
  if (c.evaluation == "single-shot") {
    o.evaluations = {core::Evaluation::kEager};
  } else if (c.evaluation == "lazy") {
    o.evaluations = {core::Evaluation::kLazy};
  } else if (c.evaluation != "both") {
    throw InputError("--evaluation: expected single-shot, lazy or both, got '" + c.evaluation + "'");
  }
  if (!c.planner.empty()) o.planner = c.planner;
  if (!c.space.empty()) {
    const auto space = parseEnum<core::PlanSpace>(c.space);
    if (!space) throw InputError("--space: expected paired or general, got '" + c.space + "'");
    o.space = *space;
  }
  const auto slash = c.shard.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    o.shard_index = std::stoi(c.shard.substr(0, slash));
    o.shard_count = std::stoi(c.shard.substr(slash + 1));
  } catch (const std::exception&) {
    throw InputError("--shard: expected i/k, got '" + c.shard + "'");
  }
  return o;
}

int runBenchRun(const BenchRunOptions& c) {
  const bench::BenchOptions o = toOptions(c);
  const bool quiet = c.quiet || globalOptions().quiet;
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto progress = [&](const bench::BenchProgress& p) {
    if (quiet) return;
    if (p.row == nullptr) {
      std::fprintf(stderr, "duet bench: figure %d shard %d/%d: %d runs to do, %d present\n", o.figure,
                   o.shard_index, o.shard_count, p.total, p.present);
      return;
    }
    const double rate = p.done > 0 ? p.elapsed_s / p.done : 0.0;
    const double left = rate * (p.total - p.done);
    if (tty) {
      constexpr int kWidth = 30;
      const int filled = p.total > 0 ? kWidth * p.done / p.total : kWidth;
      std::fprintf(stderr, "\r[%s%s] %d/%d, %d failed, ETA %s\033[K", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), p.done, p.total, p.failures, eta(left).c_str());
      if (p.done == p.total) std::fputc('\n', stderr);
    } else {
      const bench::BenchRow& r = *p.row;
      std::fprintf(stderr, "[%d/%d] fig%s %s n=%s seed=%s %s %s: %s%s%s in %s s (%d failed, ETA %s)\n",
                   p.done, p.total, r.at("figure").c_str(), r.at("domain").c_str(), r.at("n").c_str(),
                   r.at("seed").c_str(), r.at("method").c_str(), r.at("evaluation").c_str(),
                   r.at("status").c_str(), r.at("cost").empty() ? "" : " cost ", r.at("cost").c_str(),
                   r.at("time_s").c_str(), p.failures, eta(left).c_str());
    }
    std::fflush(stderr);
  };
  const bench::BenchSummary s =
      bench::runBenchmark(o, c.out, Termination::onCancel(&interruptFlag()), progress);
  if (!quiet) {
    std::fprintf(stderr, "duet bench: %d runs written to %s (%d failed, %d were present)%s\n", s.runs,
                 s.csv.c_str(), s.failures, s.present, s.interrupted ? "; interrupted" : "");
  }
  return s.interrupted ? kExitInterrupted : kExitOk;
}

std::vector<bench::BenchRow> readAllCsv(const std::vector<std::string>& inputs, const std::string& skip) {
  namespace fs = std::filesystem;
  std::vector<bench::BenchRow> rows;
  for (const std::string& in : inputs) {
    std::vector<std::string> files;
    if (fs::is_directory(in)) {
      for (const auto& e : fs::directory_iterator(in)) {
        if (e.path().extension() == ".csv" && e.path().filename().string().rfind("fig", 0) == 0)
          files.push_back(e.path().string());
      }
      std::sort(files.begin(), files.end());
    } else {
      files.push_back(in);
    }
    for (const std::string& f : files) {
      if (!skip.empty() && fs::exists(skip) && fs::equivalent(f, skip)) continue;
      const std::vector<bench::BenchRow> part = bench::readBenchCsv(f);
      rows.insert(rows.end(), part.begin(), part.end());
    }
  }
  return rows;
}

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
};

int runBenchMerge(const MergeOptions& m) {
  const std::vector<bench::BenchRow> rows = bench::mergeBench(readAllCsv(m.inputs, m.out));
  bench::writeBenchCsv(m.out, rows);
  if (!globalOptions().quiet)
    std::fprintf(stderr, "duet bench merge: %zu rows written to %s\n", rows.size(), m.out.c_str());
  return kExitOk;
}

struct PlotOptions {
  std::string dir;
  std::string out;
  std::string script;
  std::string python = "/usr/bin/python3";
};

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int runBenchPlot(const PlotOptions& p) {
  namespace fs = std::filesystem;
  const std::string out = p.out.empty() ? p.dir : p.out;
  fs::create_directories(out);
  const std::string merged = (fs::path(out) / "merged.csv").string();
  const std::vector<bench::BenchRow> rows = bench::mergeBench(readAllCsv({p.dir}, merged));
  if (rows.empty()) throw InputError(p.dir + ": no bench rows (fig*.csv) to plot");
  bench::writeBenchCsv(merged, rows);
  std::string script = p.script;
  if (script.empty()) {
    const char* env = std::getenv("DUET_BENCH_PLOT");
    script = env != nullptr ? env : std::string(DUET_SOURCE_DIR) + "/bench/plot_bench.py";
  }
  if (!fs::exists(script)) throw InputError("--script: no plot script at " + script);
  const std::string cmd = shellQuote(p.python) + " " + shellQuote(script) + " " + shellQuote(merged) +
                          " --out " + shellQuote(out);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "duet bench plot: the plot script failed (%s)\n", cmd.c_str());
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, Commands& commands) {
  CLI::App* bench =
      app.add_subcommand("bench", "Reproduce the paper's evaluation (Figs. 5, 7-10): run, merge, plot");
  bench->require_subcommand(1);

  auto ro = std::make_shared<BenchRunOptions>();
  CLI::App* run = bench->add_subcommand(
      "run", "Run a figure's grid (or one shard of it), one CSV row per run appended to DIR/figF.csv");
  run->add_option("--figure", ro->figure,
                  "5 (pairing ratio), 7 (picker), 8 (kuka), 9 (smoothing), 10 (reachability)")
      ->required()
      ->check(CLI::IsMember({5, 7, 8, 9, 10}));
  run->add_flag("--quick", ro->quick, "The reduced grid of the figure (minutes on 2 cores; docs/results.md)");
  run->add_option("--instances", ro->instances, "Random instances per n (seeds 1..K; default 50)");
  run->add_option("--n", ro->n,
                  "Comma-separated object counts (default: the figure's, e.g. 2,4,..,24 for Fig. 7)");
  run->add_option("--time-limit", ro->time_limit_s, "Seconds per run (default 300)")
      ->check(timeLimitValidator());
  run->add_option("--query-time", ro->query_time_s,
                  "dRRT* wall seconds per motion query (default: none; the paper's form is --query-time 3 "
                  "with --query-iterations 0)");
  run->add_option("--query-iterations", ro->query_iterations,
                  "dRRT* iterations per motion query (default: about 3 s of one core, " +
                      std::to_string(bench::kPickerQueryIterations) + " for the picker and " +
                      std::to_string(bench::kKukaQueryIterations) +
                      " for kuka, unless --query-time is given; 0: none). Results then do not depend on "
                      "the machine's load")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--methods", ro->methods,
                  "Comma-separated registry methods (default exhaustive,milp,tom,random,single; Fig. 5: "
                  "random-pairing,tom-pairing)");
  run->add_option("--evaluation", ro->evaluation, "single-shot, lazy or both")->capture_default_str();
  run->add_option("--planner", ro->planner,
                  "Motion planner (default drrt, as in the paper; " + plannerHelp() + ")");
  run->add_option("--space", ro->space, "Plan space: paired (default, the paper's) or general");
  run->add_option("--shard", ro->shard,
                  "Run part i of k of the grid: the (n, seed, method) groups g with g mod k = i - 1")
      ->capture_default_str();
  run->add_option("--out", ro->out, "Output directory")->required();
  run->add_flag("--quiet", ro->quiet, "No progress on stderr");
  run->footer(
      "Re-running the same command skips the rows present (a partial last line is dropped). "
      "Exit code: 0 done, 2 bad input, 130 interrupted (the run in progress is not written).");
  commands.add(run, [ro] { return runBenchRun(*ro); });

  auto mo = std::make_shared<MergeOptions>();
  CLI::App* merge = bench->add_subcommand("merge", "Join the CSVs of shards (directories or files) into one");
  merge->add_option("inputs", mo->inputs, "Directories (their fig*.csv) or CSV files")->required();
  merge->add_option("--out", mo->out, "The merged CSV")->required();
  commands.add(merge, [mo] { return runBenchMerge(*mo); });

  auto po = std::make_shared<PlotOptions>();
  CLI::App* plot = bench->add_subcommand("plot",
                                         "Draw the figures of DIR's CSVs as SVG and PNG (success, cost, time "
                                         "against n; single-shot left, lazy right)");
  plot->add_option("dir", po->dir, "Directory with fig*.csv (shards are merged first)")->required();
  plot->add_option("--out", po->out,
                   "Output directory (default: DIR); writes merged.csv and figF.svg / figF.png");
  plot->add_option("--script", po->script,
                   "The plot script (default: bench/plot_bench.py of the source tree)");
  plot->add_option("--python", po->python, "Python interpreter with matplotlib")->capture_default_str();
  commands.add(plot, [po] { return runBenchPlot(*po); });
}

}  // namespace duet::app
