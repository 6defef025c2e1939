// Running the `duet` binary from a test: a scratch directory per test case (removed
// afterwards) in which the command's stdout and stderr are captured, and a few file
// helpers. Shared by the end-to-end tests of tests/apps.
#pragma once

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace duet_cli_test {

namespace fs = std::filesystem;

/// One finished `duet` process: its exit code (-1 when it did not exit normally) and output.
struct Run {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A single-quoted path for the shell command line.
inline std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

class Scratch {
 public:
  Scratch() {
    std::string tmpl = (fs::temp_directory_path() / "duet-cli-test-XXXXXX").string();
    REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
    dir_ = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  fs::path path(const std::string& name) const { return dir_ / name; }
  fs::path operator/(const std::string& name) const { return path(name); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }

  /// Runs `duet ARGS` (ARGS already shell-quoted as needed).
  Run duet(const std::string& args) const {
    const fs::path out = path(".stdout"), err = path(".stderr");
    const std::string cmd = q(DUET_BINARY) + " " + args + " >" + q(out) + " 2>" + q(err);
    const int status = std::system(cmd.c_str());
    Run r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

 private:
  fs::path dir_;
};

}  // namespace duet_cli_test
