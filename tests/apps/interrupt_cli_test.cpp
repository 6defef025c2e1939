// `duet solve` / `duet compare` and the termination condition end to end: Ctrl-C
// (SIGINT to a child process) ends a long solve with exit 130 within 2 s, status
// interrupted and no --out file; a time limit that keeps a plan writes it with the status
// time_limit and exits 0; --time-limit values that are not positive finite numbers are
// refused with the option and the value named; compare --json.
#include <catch2/catch.hpp>

#include "cli_harness.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace fs = std::filesystem;
using duet_cli_test::q;
using duet_cli_test::Run;
using duet_cli_test::Scratch;
using duet_cli_test::slurp;
using Json = nlohmann::json;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
std::string example(const char* name) { return (fs::path(DUET_EXAMPLES_DIR) / name).string(); }

// Starts `duet ARGS` with stdout and stderr in files, sends SIGINT after `delay_s`,
// waits for it (at most 30 s) and returns its exit code and the seconds it took to exit
// after the signal.
struct Interrupted {
  int code = -1;
  double exit_after_s = INFINITY;
};

Interrupted runAndInterrupt(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
                            double delay_s) {
  std::vector<std::string> argv_s{DUET_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, DUET_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  REQUIRE(::kill(pid, SIGINT) == 0);
  const auto t0 = std::chrono::steady_clock::now();
  Interrupted r;
  int status = 0;
  while (true) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (w == pid) {
      r.exit_after_s = waited;
      r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      return r;
    }
    if (waited > 30.0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

TEST_CASE("duet solve: Ctrl-C exits 130, says interrupted and writes nothing", "[apps][solve][termination]") {
  Scratch s;
  const fs::path sol = s / "plan.json";
  // Eager exhaustive search on 12 objects with dRRT* for every query: hours of work.
  const Interrupted r =
      runAndInterrupt({"solve", example("picker-12-obstacles.json"), "--method", "exhaustive", "--planner",
                       "drrt-only", "--json", "--out", sol.string()},
                      s / "out", s / "err", 0.5);
  INFO(slurp(s / "err"));
  CHECK(r.code == 130);
  CHECK(r.exit_after_s <= 2.0);
  const Json j = Json::parse(slurp(s / "out"));
  CHECK(j["status"] == "interrupted");
  CHECK(j["cost"].is_null());
  CHECK_FALSE(fs::exists(sol));
}

TEST_CASE("duet compare: Ctrl-C stops the method, skips the rest, writes no CSV",
          "[apps][compare][termination]") {
  Scratch s;
  const fs::path csv = s / "t.csv";
  const Interrupted r =
      runAndInterrupt({"compare", example("picker-12-obstacles.json"), "--methods", "exhaustive,tom,single",
                       "--planner", "drrt-only", "--csv", csv.string()},
                      s / "out", s / "err", 0.5);
  INFO(slurp(s / "err"));
  CHECK(r.code == 130);
  CHECK(r.exit_after_s <= 2.0);
  const std::string out = slurp(s / "out");
  INFO(out);
  CHECK(has(out, "interrupted"));
  CHECK(has(out, "not run"));
  CHECK_FALSE(fs::exists(csv));
}

TEST_CASE("duet solve/compare --time-limit: a positive finite number", "[apps][solve][termination]") {
  Scratch s;
  for (const char* bad : {"-1", "0", "nan", "1e400", "inf", "-0.5", "x"}) {
    INFO(bad);
    for (const char* cmd : {"solve", "compare"}) {
      const Run r = s.duet(std::string(cmd) + " " + example("picker-6.json") + " --time-limit " + bad);
      CHECK(r.code == 2);
      CHECK(has(r.err, "--time-limit"));
      CHECK(has(r.err, std::string("'") + bad + "'"));
      CHECK(r.err.size() < 300);  // one short message, not a 300-digit number
    }
  }
  CHECK(s.duet("solve " + example("picker-6.json") + " --time-limit 0.5 --json").code == 0);
}

TEST_CASE("duet solve at the time limit: a kept plan is checked and written", "[apps][solve][termination]") {
  Scratch s;
  REQUIRE(s.duet("generate kuka -n 6 -s 3 --out " + q(s / "k.json")).code == 0);
  const fs::path sol = s / "plan.json";
  const Run r =
      s.duet("solve " + q(s / "k.json") + " --method exhaustive --time-limit 6 --json --out " + q(sol));
  INFO(r.err);
  const Json j = Json::parse(r.out);
  REQUIRE(j["status"] == "time_limit");
  if (j["cost"].is_null()) {
    CHECK(r.code == 1);
    CHECK_FALSE(fs::exists(sol));
  } else {
    CHECK(r.code == 0);
    REQUIRE(fs::exists(sol));
    CHECK(Json::parse(slurp(sol))["status"] == "time_limit");
    const Run c = s.duet("check " + q(s / "k.json") + " " + q(sol) + " --brief");
    CHECK(c.code == 0);
  }
}

TEST_CASE("duet compare --json: one object with the rows and the best cost", "[apps][compare]") {
  Scratch s;
  const Run r = s.duet("compare " + example("picker-6.json") + " --methods tom,exhaustive,single --json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j["rows"].size() == 3);
  double least = INFINITY;
  for (const Json& row : j["rows"]) {
    CHECK(row["status"] == "solved");
    CHECK(row["check"] == "ok");
    least = std::min(least, row["cost"].get<double>());
  }
  CHECK(j["best_cost"].get<double>() == least);
  CHECK(j["rows"][1]["method"] == "exhaustive");
  CHECK(j["rows"][1]["ratio"].get<double>() == Approx(1.0));
  CHECK(j["interrupted"] == false);
}

TEST_CASE("duet solve: the status line on stderr follows -v and --quiet", "[apps][solve][status-line]") {
  Scratch s;
  // stderr is a file here, not a terminal: one line per report with -v, else nothing.
  const Run plain = s.duet("solve " + example("picker-6.json") + " --method exhaustive --space paired");
  REQUIRE(plain.code == 0);
  CHECK(plain.err.empty());
  const Run verbose = s.duet("solve " + example("picker-6.json") + " --method exhaustive --space paired -v");
  REQUIRE(verbose.code == 0);
  INFO(verbose.err);
  // The final report: the exact Eq. 6 count for n = 6 (450) of 450, and no carriage return.
  CHECK(has(verbose.err, "exhaustive: 450/450 queries"));
  CHECK_FALSE(has(verbose.err, "\r"));
  const Run quiet =
      s.duet("solve " + example("picker-6.json") + " --method exhaustive --space paired -v --quiet");
  REQUIRE(quiet.code == 0);
  CHECK_FALSE(has(quiet.err, "queries"));
  CHECK(has(quiet.out, "exhaustive (paired space): solved"));
}
