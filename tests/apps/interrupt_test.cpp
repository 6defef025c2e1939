// Ctrl-C during a long solve: `duet milp` and `duet lp` are started as child
// processes (fork + exec, no shell in between, so the signal reaches duet
// itself), get SIGINT after 0.5 s, and must then exit within 2 s with a
// non-zero code, print status "interrupted" (--json) and write no solution file.
// The models come from the shared data (skipped when it is absent): markshare1
// (MIPLIB 3), which duet does not solve in 60 s, and dfl001 (Netlib), about
// 25 s for duet's simplex.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/shared_data.h"
#include "cli_harness.h"

using duet_cli_test::Scratch;
using duet_cli_test::slurp;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

struct Interrupted {
  bool exited = false;        // exited by itself (not killed by a signal, not by the test)
  int code = -1;              // its exit code when exited
  double after_signal_s = 0;  // seconds from SIGINT to its exit
  std::string out, err;
};

// Runs `duet args...` with stdout / stderr into files of `dir`, sends SIGINT after
// `delay_s`, waits up to `wait_s` for the exit (then SIGKILL).
Interrupted runAndInterrupt(const Scratch& dir, const std::vector<std::string>& args, double delay_s,
                            double wait_s) {
  const std::string out = dir.path(".stdout").string(), err = dir.path(".stderr").string();
  std::vector<std::string> argv_s{DUET_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0 || ::dup2(fo, 1) < 0 || ::dup2(fe, 2) < 0) ::_exit(127);
    ::signal(SIGINT, SIG_DFL);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  Interrupted r;
  int status = 0;
  // Still running at the signal (a solve that ended before it would prove nothing).
  REQUIRE(::waitpid(pid, &status, WNOHANG) == 0);
  REQUIRE(::kill(pid, SIGINT) == 0);
  const auto t0 = Clock::now();
  pid_t done = 0;
  while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 &&
         std::chrono::duration<double>(Clock::now() - t0).count() < wait_s)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  r.after_signal_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (done == 0) {  // did not stop: kill it so that the test does not leave it running
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  } else {
    r.exited = WIFEXITED(status);
    r.code = r.exited ? WEXITSTATUS(status) : -1;
  }
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

fs::path dataFile(const std::string& rel) { return fs::path(DUET_DATA_DIR) / rel; }

void checkInterrupted(const Interrupted& r, const fs::path& solution) {
  INFO("exit code " << r.code << " after " << r.after_signal_s << " s; stdout: " << r.out
                    << "; stderr: " << r.err);
  REQUIRE(r.exited);
  CHECK(r.after_signal_s < 2.0);
  CHECK(r.code == 130);  // 128 + SIGINT, as every duet command exits on Ctrl-C
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("status") == "interrupted");
  CHECK_FALSE(fs::exists(solution));
}

}  // namespace

TEST_CASE("duet milp: SIGINT ends the search with status interrupted, exit 130, no solution file",
          "[apps][interrupt]") {
  const fs::path model = dataFile("miplib/markshare1.mps");
  if (!duet::testing::haveSharedData(model)) return;
  Scratch d;
  const fs::path sol = d.path("sol.txt");
  const auto r = runAndInterrupt(
      d,
      {"--quiet", "milp", model.string(), "--time-limit", "60", "--json", "--write-solution", sol.string()},
      0.5, 2.0);
  checkInterrupted(r, sol);
}

TEST_CASE("duet lp: SIGINT ends the simplex with status interrupted, exit 130, no solution file",
          "[apps][interrupt]") {
  const fs::path model = dataFile("netlib/dfl001.mps");
  if (!duet::testing::haveSharedData(model)) return;
  Scratch d;
  const fs::path sol = d.path("sol.json");
  const auto r = runAndInterrupt(
      d, {"--quiet", "lp", model.string(), "--time-limit", "60", "--json", "--write-solution", sol.string()},
      0.5, 2.0);
  checkInterrupted(r, sol);
  CHECK(r.code == 130);
}
