#include "duet/facade/bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "duet/base/enum_names.h"
#include "duet/base/error.h"
#include "duet/base/version.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"
#include "duet/core/matching.h"
#include "duet/facade/io.h"
#include "duet/facade/registry.h"
#include "duet/facade/smooth.h"
#include "duet/facade/solve.h"

namespace duet::bench {
namespace {

const std::vector<std::string> kColumns{"figure",
                                        "domain",
                                        "n",
                                        "seed",
                                        "method",
                                        "evaluation",
                                        "space",
                                        "planner",
                                        "time_limit_s",
                                        "query_time_s",
                                        "query_iterations",
                                        "status",
                                        "success",
                                        "has_plan",
                                        "cost",
                                        "best_cost",
                                        "ratio",
                                        "time_s",
                                        "planning_time_s",
                                        "queries",
                                        "failed_queries",
                                        "rounds",
                                        "duration_s",
                                        "smooth_status",
                                        "smoothed_duration_s",
                                        "smooth_improvement_pct",
                                        "smooth_time_s",
                                        "check",
                                        "note",
                                        "version",
                                        "host",
                                        "date"};

const std::set<std::string> kTimingColumns{"time_s", "planning_time_s", "smooth_time_s", "host", "date"};

std::string num(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.9g}", v);
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string evaluationName(core::Evaluation e) {
  return e == core::Evaluation::kEager ? "single-shot" : "lazy";
}

bool usesPlanner(int figure) { return figure != 5; }

void requireFigure(int figure) {
  if (figure != 5 && figure != 7 && figure != 8 && figure != 9 && figure != 10) {
    throw InputError("--figure: expected 5, 7, 8, 9 or 10, got " + std::to_string(figure));
  }
}

std::vector<std::string> figureDomains(int figure) {
  switch (figure) {
    case 5:
      return {"unit-square"};
    case 7:
      return {"picker"};
    case 8:
      return {"kuka"};
    case 9:
      return {"picker", "kuka"};
    default:
      return {"kuka-reachability"};
  }
}

// CSV: a field is quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return q + "\"";
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string headerLine() {
  std::string s;
  for (const std::string& c : kColumns) s += (s.empty() ? "" : ",") + c;
  return s;
}

std::string rowLine(const BenchRow& row) {
  std::string s;
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i > 0) s += ',';
    const auto it = row.find(kColumns[i]);
    if (it != row.end()) s += csvField(it->second);
  }
  return s;
}

// Parse `text` (a whole file). Complete lines only: a last line without '\n' is not
// returned and `partial` is set. Lines with the wrong field count are dropped too.
std::vector<BenchRow> parseCsv(const std::string& text, const std::string& path, bool& partial,
                               std::size_t& good_bytes, int& dropped) {
  std::vector<BenchRow> rows;
  partial = false;
  good_bytes = 0;
  dropped = 0;
  std::size_t pos = 0;
  bool header = true;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      partial = true;
      ++dropped;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (header) {
      if (line != headerLine()) {
        throw InputError(path + ": not a duet bench CSV (expected the header '" + headerLine() + "')");
      }
      header = false;
      good_bytes = pos;
      continue;
    }
    const std::vector<std::string> f = splitCsvLine(line);
    if (f.size() != kColumns.size()) {
      ++dropped;
      continue;
    }
    BenchRow row;
    for (std::size_t i = 0; i < f.size(); ++i) row[kColumns[i]] = f[i];
    rows.push_back(std::move(row));
    good_bytes = pos;
  }
  return rows;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string instanceKey(const BenchRow& r) {
  const auto get = [&r](const char* c) {
    const auto it = r.find(c);
    return it == r.end() ? std::string() : it->second;
  };
  return get("figure") + "|" + get("domain") + "|" + get("n") + "|" + get("seed") + "|" + get("space") + "|" +
         get("planner");
}

double parseNum(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    return std::stod(s);
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

bool successRow(const BenchRow& r) {
  const auto it = r.find("success");
  return it != r.end() && it->second == "1";
}

// ---- generation ---------------------------------------------------------------------

core::Problem generateInstance(const std::string& domain, int n, std::uint64_t seed) {
  if (domain == "picker") {
    core::PickerGeneratorOptions o;
    o.objects = n;
    o.seed = seed;
    return duet::generatePicker(o);
  }
  if (domain == "unit-square") {
    core::PickerGeneratorOptions o;
    o.objects = n;
    o.seed = seed;
    o.arm_radius = 0.0;
    o.object_radius = 0.0;
    o.pick_drop = 0.0;
    return duet::generatePicker(o);
  }
  core::KukaGeneratorOptions o;
  o.objects = n;
  o.seed = seed;
  if (domain == "kuka-reachability") o.layout = core::KukaLayout::kReachability;
  return duet::generateKuka(o);
}

// The last instance generated (runs of one instance are consecutive in the grid).
struct InstanceCache {
  std::string key;
  std::shared_ptr<const core::Problem> problem;
};
thread_local InstanceCache cache;

std::shared_ptr<const core::Problem> instance(const BenchRun& run) {
  const std::string key = run.domain + "|" + std::to_string(run.n) + "|" + std::to_string(run.seed);
  if (cache.key != key || !cache.problem) {
    cache.problem = std::make_shared<const core::Problem>(generateInstance(run.domain, run.n, run.seed));
    cache.key = key;
  }
  return cache.problem;
}

BenchRow baseRow(const BenchOptions& o, const BenchRun& run) {
  BenchRow row;
  row["figure"] = std::to_string(run.figure);
  row["domain"] = run.domain;
  row["n"] = std::to_string(run.n);
  row["seed"] = std::to_string(run.seed);
  row["method"] = run.method;
  row["evaluation"] = run.evaluation;
  row["space"] = run.space;
  row["planner"] = run.planner;
  row["time_limit_s"] = usesPlanner(run.figure) ? num(o.time_limit_s) : "";
  row["query_time_s"] = usesPlanner(run.figure) ? num(o.query_time_s) : "";
  row["query_iterations"] = usesPlanner(run.figure) ? std::to_string(queryIterations(o, run.domain)) : "";
  row["version"] = versionLine();
  row["host"] = hostName();
  return row;
}

// Fig. 5: the ratio of synchronous pairs to one arm on the transfers alone.
void runPairing(const core::Problem& p, const BenchRun& run, BenchRow& row) {
  const int n = p.numObjects();
  std::vector<double> l(static_cast<std::size_t>(n));
  double single = 0.0;
  for (int i = 0; i < n; ++i) {
    const core::Object& o = p.objects[static_cast<std::size_t>(i)];
    l[static_cast<std::size_t>(i)] = std::hypot(o.goal.x - o.start.x, o.goal.y - o.start.y);
    single += l[static_cast<std::size_t>(i)];
  }
  double cost = 0.0;
  if (run.method == "random-pairing") {
    for (int i = 0; i + 1 < n; i += 2)
      cost += std::max(l[static_cast<std::size_t>(i)], l[static_cast<std::size_t>(i + 1)]);
    if (n % 2 == 1) cost += l.back();
  } else {
    if (n % 2 == 1) throw InputError("figure 5: tom-pairing needs an even number of transfers");
    std::vector<double> c(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        c[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] =
            std::max(l[static_cast<std::size_t>(i)], l[static_cast<std::size_t>(j)]);
      }
    }
    cost = core::MinWeightPerfectMatching::solve(n, c).cost;
  }
  row["status"] = "solved";
  row["success"] = "1";
  row["has_plan"] = "0";
  row["cost"] = num(cost);
  row["ratio"] = num(single > 0 ? cost / single : std::nan(""));
  row["check"] = "-";
  row["note"] = "single-arm transfer cost " + num(single);
}

}  // namespace

// ---- options and grid ----------------------------------------------------------------

std::vector<int> figureObjectCounts(int figure, bool quick) {
  requireFigure(figure);
  switch (figure) {
    case 5:
      return quick ? std::vector<int>{2, 4, 8, 16, 32, 64} : std::vector<int>{2, 4, 8, 16, 32, 64, 128, 256};
    case 7:
      return quick ? std::vector<int>{2, 4, 6} : std::vector<int>{2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24};
    case 9:
      return quick ? std::vector<int>{2, 4} : std::vector<int>{2, 4, 6, 8, 10, 12};
    default:
      return quick ? std::vector<int>{2, 4} : std::vector<int>{2, 4, 6, 8, 10, 12};
  }
}

std::vector<std::string> defaultMethods(int figure) {
  if (figure == 5) return {"random-pairing", "tom-pairing"};
  return {"exhaustive", "milp", "tom", "random", "single"};
}

long queryIterations(const BenchOptions& o, const std::string& domain) {
  if (o.query_iterations >= 0) return o.query_iterations;
  if (o.query_time_s > 0) return 0;
  return domain == "kuka" ? kKukaQueryIterations : kPickerQueryIterations;
}

BenchOptions quickDefaults(int figure) {
  requireFigure(figure);
  BenchOptions o;
  o.figure = figure;
  o.quick = true;
  o.n = figureObjectCounts(figure, true);
  // dRRT* keeps the full protocol's budget per query (the iterations of about 3 s): with
  // less, simple motions fail for want of time and the figure shows the planner's budget.
  o.time_limit_s = 20.0;
  o.smooth_time_limit_s = 10.0;
  switch (figure) {
    case 5:
      o.instances = 50;
      break;
    case 7:
      o.instances = 2;
      break;
    case 9:
      o.instances = 1;
      o.methods = {"tom", "exhaustive", "random", "single"};
      break;
    default:
      o.instances = 2;
      break;
  }
  return o;
}

std::string BenchRun::key() const {
  return std::to_string(figure) + "|" + domain + "|" + std::to_string(n) + "|" + std::to_string(seed) + "|" +
         method + "|" + evaluation + "|" + space + "|" + planner;
}

std::string rowKey(const BenchRow& row) {
  const auto get = [&row](const char* c) {
    const auto it = row.find(c);
    return it == row.end() ? std::string() : it->second;
  };
  return get("figure") + "|" + get("domain") + "|" + get("n") + "|" + get("seed") + "|" + get("method") +
         "|" + get("evaluation") + "|" + get("space") + "|" + get("planner");
}

std::vector<BenchRun> benchGrid(const BenchOptions& o) {
  requireFigure(o.figure);
  if (o.instances < 1) throw InputError("--instances: must be >= 1");
  if (!(o.time_limit_s > 0)) throw InputError("--time-limit: must be > 0");
  if (!(o.query_time_s >= 0) || std::isinf(o.query_time_s)) throw InputError("--query-time: must be >= 0");
  if (o.query_iterations < -1) throw InputError("--query-iterations: must be >= 0");
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count) {
    throw InputError("--shard: expected i/k with 1 <= i <= k");
  }
  const std::vector<int> ns = o.n.empty() ? figureObjectCounts(o.figure, o.quick) : o.n;
  for (int n : ns) {
    if (n < 0 || n > 1000)
      throw InputError("--n: object counts must be in 0..1000, got " + std::to_string(n));
  }
  const std::vector<std::string> methods = o.methods.empty() ? defaultMethods(o.figure) : o.methods;
  for (const std::string& m : methods) {
    if (o.figure == 5) {
      if (m != "random-pairing" && m != "tom-pairing") {
        throw InputError("--methods: figure 5 takes random-pairing and tom-pairing, got '" + m + "'");
      }
    } else if (findMethod(m) == nullptr) {
      throw InputError("--methods: unknown method '" + m + "'");
    }
  }
  if (o.figure != 5 && findPlanner(o.planner) == nullptr)
    throw InputError("--planner: unknown planner '" + o.planner + "'");
  if (o.evaluations.empty()) throw InputError("--evaluation: none given");
  std::vector<BenchRun> grid;
  const std::string space(duet::toString(o.space));
  for (const std::string& domain : figureDomains(o.figure)) {
    for (int n : ns) {
      for (int s = 1; s <= o.instances; ++s) {
        for (const std::string& m : methods) {
          if (o.figure == 5) {
            grid.push_back({5, domain, n, static_cast<std::uint64_t>(s), m, "-", "paired", "-"});
            continue;
          }
          for (core::Evaluation e : o.evaluations) {
            grid.push_back(
                {o.figure, domain, n, static_cast<std::uint64_t>(s), m, evaluationName(e), space, o.planner});
          }
        }
      }
    }
  }
  return grid;
}

std::vector<BenchRun> benchShard(const BenchOptions& o) {
  const std::vector<BenchRun> grid = benchGrid(o);
  // Group index: (domain, n, seed, method) in grid order; the evaluations of one group
  // stay together on one shard (so that shards mix slow single-shot and fast lazy runs).
  std::vector<BenchRun> part;
  std::size_t group = 0;
  for (std::size_t j = 0; j < grid.size(); ++j) {
    if (j > 0) {
      const BenchRun& a = grid[j - 1];
      const BenchRun& b = grid[j];
      if (a.domain != b.domain || a.n != b.n || a.seed != b.seed || a.method != b.method) ++group;
    }
    if (static_cast<int>(group % static_cast<std::size_t>(o.shard_count)) + 1 == o.shard_index) {
      part.push_back(grid[j]);
    }
  }
  return part;
}

const std::vector<std::string>& benchColumns() { return kColumns; }
bool isTimingColumn(const std::string& column) { return kTimingColumns.count(column) > 0; }

// ---- one run ----------------------------------------------------------------------------

BenchRow runBench(const BenchOptions& o, const BenchRun& run, const Termination& termination) {
  BenchRow row = baseRow(o, run);
  const auto started = std::chrono::steady_clock::now();
  const auto finish = [&row, started] {
    if (row["time_s"].empty()) {
      row["time_s"] = num(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }
    row["date"] = utcNow();
    if (row["success"].empty()) row["success"] = "0";
    if (row["has_plan"].empty()) row["has_plan"] = "0";
    if (row["check"].empty()) row["check"] = "-";
    for (const std::string& c : kColumns) row[c];  // every column present (empty when unknown)
  };
  std::shared_ptr<const core::Problem> problem;
  try {
    problem = instance(run);
  } catch (const std::exception& e) {
    row["status"] = "generate_error";
    row["note"] = e.what();
    finish();
    return row;
  }
  if (run.figure == 5) {
    runPairing(*problem, run, row);
    finish();
    return row;
  }
  SolveRequest req;
  req.method = run.method;
  req.evaluation = run.evaluation == "lazy" ? core::Evaluation::kLazy : core::Evaluation::kEager;
  req.space = o.space;
  req.time_limit_s = o.time_limit_s;
  req.seed = run.seed;
  req.planner = o.planner;
  req.planner_settings.query_time_s = o.query_time_s;
  req.planner_settings.query_iterations = queryIterations(o, run.domain);
  req.paper_tom = true;  // the figures reproduce the paper's TOM
  req.termination = termination;
  SolveReport rep;
  try {
    rep = solve(*problem, req);
  } catch (const InputError& e) {
    row["status"] = "skipped";
    row["note"] = e.what();
    finish();
    return row;
  } catch (const std::exception& e) {
    row["status"] = "error";
    row["note"] = e.what();
    finish();
    return row;
  }
  const core::SolveResult& r = rep.result;
  row["status"] = std::string(duet::toString(r.status));
  row["has_plan"] = r.has_plan ? "1" : "0";
  row["queries"] = std::to_string(r.planner_queries);
  row["failed_queries"] = std::to_string(r.failed_queries);
  row["rounds"] = std::to_string(r.rounds);
  row["time_s"] = num(r.time_s);
  row["planning_time_s"] = num(r.planning_time_s);
  row["note"] = r.message;
  if (r.has_plan) {
    row["cost"] = num(r.cost);
    if (!rep.checked) {
      row["check"] = "unchecked";
    } else if (rep.check.valid()) {
      row["check"] = "ok";
    } else {
      const check::Violation& v = rep.check.violations.front();
      row["check"] = "invalid: [" + v.rule + "] " + v.message;
    }
    const bool ok = rep.checked && rep.check.valid();
    row["success"] = ok && r.status == core::SolveStatus::kSolved ? "1" : "0";
    if (ok) {
      try {
        row["duration_s"] = num(solutionDuration(*problem, rep.solution));
      } catch (const std::exception&) {
      }
    }
    if (ok && o.figure == 9) {
      SmoothRequest sr;
      sr.time_limit_s = o.smooth_time_limit_s;
      sr.termination = termination;
      try {
        const SmoothReport s = smooth(*problem, rep.solution, sr);
        row["smooth_status"] = s.check.valid() ? s.status : "invalid";
        row["smoothed_duration_s"] = num(s.duration);
        row["smooth_improvement_pct"] = num(100.0 * s.improvement());
        row["smooth_time_s"] = num(s.time_s);
      } catch (const std::exception& e) {
        row["smooth_status"] = "error";
        row["note"] += (row["note"].empty() ? "" : "; ") + std::string("smoothing: ") + e.what();
      }
    }
  }
  finish();
  return row;
}

// ---- CSV files -----------------------------------------------------------------------------

BenchCsv::BenchCsv(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  if (fs::exists(path_) && fs::file_size(path_) > 0) {
    const std::string text = readAll(path_);
    bool partial = false;
    std::size_t good = 0;
    rows_ = parseCsv(text, path_, partial, good, dropped_);
    if (good < text.size()) {
      // Rewrite without the partial or broken lines (atomically).
      std::string clean = headerLine() + "\n";
      for (const BenchRow& r : rows_) clean += rowLine(r) + "\n";
      core::writeFileAtomic(path_, clean);
    }
  } else {
    if (!fs::path(path_).parent_path().empty()) fs::create_directories(fs::path(path_).parent_path());
    core::writeFileAtomic(path_, headerLine() + "\n");
  }
  for (std::size_t i = 0; i < rows_.size(); ++i) keys_[rowKey(rows_[i])] = static_cast<int>(i);
}

bool BenchCsv::has(const std::string& key) const { return keys_.count(key) > 0; }

void BenchCsv::append(BenchRow row) {
  double best = successRow(row) ? parseNum(row["cost"]) : std::numeric_limits<double>::infinity();
  const std::string inst = instanceKey(row);
  for (const BenchRow& r : rows_) {
    if (successRow(r) && instanceKey(r) == inst) best = std::min(best, parseNum(r.at("cost")));
  }
  row["best_cost"] = std::isfinite(best) ? num(best) : "";
  const std::string line = rowLine(row) + "\n";
  std::FILE* f = std::fopen(path_.c_str(), "ab");
  if (f == nullptr) throw InputError(path_ + ": cannot append");
  const bool ok = std::fwrite(line.data(), 1, line.size(), f) == line.size() && std::fflush(f) == 0;
  std::fclose(f);
  if (!ok) throw InputError(path_ + ": write failed");
  keys_[rowKey(row)] = static_cast<int>(rows_.size());
  rows_.push_back(std::move(row));
}

std::vector<BenchRow> readBenchCsv(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such file");
  bool partial = false;
  std::size_t good = 0;
  int dropped = 0;
  return parseCsv(readAll(path), path, partial, good, dropped);
}

void writeBenchCsv(const std::string& path, const std::vector<BenchRow>& rows) {
  std::string text = headerLine() + "\n";
  for (const BenchRow& r : rows) text += rowLine(r) + "\n";
  core::writeFileAtomic(path, text);
}

std::vector<BenchRow> mergeBench(const std::vector<BenchRow>& rows) {
  std::vector<BenchRow> out;
  std::set<std::string> seen;
  for (const BenchRow& r : rows) {
    if (seen.insert(rowKey(r)).second) out.push_back(r);
  }
  const auto sortKey = [](const BenchRow& r) {
    const auto get = [&r](const char* c) {
      const auto it = r.find(c);
      return it == r.end() ? std::string() : it->second;
    };
    return std::make_tuple(std::atoi(get("figure").c_str()), get("domain"), std::atoi(get("n").c_str()),
                           std::atoll(get("seed").c_str()), get("method"), get("evaluation"), get("space"),
                           get("planner"));
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const BenchRow& a, const BenchRow& b) { return sortKey(a) < sortKey(b); });
  std::map<std::string, double> best;
  for (const BenchRow& r : out) {
    if (!successRow(r)) continue;
    const double c = parseNum(r.at("cost"));
    if (std::isnan(c) || r.at("figure") == "5") continue;
    auto [it, fresh] = best.emplace(instanceKey(r), c);
    if (!fresh) it->second = std::min(it->second, c);
  }
  for (BenchRow& r : out) {
    if (r["figure"] == "5") {
      r["best_cost"] = "";
      continue;
    }
    const auto it = best.find(instanceKey(r));
    r["best_cost"] = it == best.end() ? "" : num(it->second);
  }
  return out;
}

std::string benchCsvPath(const std::string& dir, const BenchOptions& o) {
  const std::string name =
      o.shard_count == 1 ? fmt::format("fig{}.csv", o.figure)
                         : fmt::format("fig{}.shard-{}-of-{}.csv", o.figure, o.shard_index, o.shard_count);
  return (std::filesystem::path(dir) / name).string();
}

BenchSummary runBenchmark(const BenchOptions& o, const std::string& out_dir, const Termination& termination,
                          const std::function<void(const BenchProgress&)>& progress) {
  const std::vector<BenchRun> runs = benchShard(o);
  BenchCsv csv(benchCsvPath(out_dir, o));
  BenchSummary summary;
  summary.csv = csv.path();
  std::vector<const BenchRun*> todo;
  for (const BenchRun& r : runs) {
    if (csv.has(r.key())) {
      ++summary.present;
    } else {
      todo.push_back(&r);
    }
  }
  const auto started = std::chrono::steady_clock::now();
  BenchProgress p;
  p.total = static_cast<int>(todo.size());
  p.present = summary.present;
  if (progress) progress(p);
  for (const BenchRun* r : todo) {
    if (termination.stop()) {
      summary.interrupted = true;
      break;
    }
    BenchRow row = runBench(o, *r, termination);
    // A run cut by the caller's termination condition (cancel flag, deadline) is not a
    // result: it is redone next time.
    if (termination.stop()) {
      summary.interrupted = true;
      break;
    }
    csv.append(std::move(row));
    const BenchRow& written = csv.rows().back();
    ++summary.runs;
    if (!successRow(written)) ++summary.failures;
    p.done = summary.runs;
    p.failures = summary.failures;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    p.row = &written;
    if (progress) progress(p);
  }
  return summary;
}

}  // namespace duet::bench
