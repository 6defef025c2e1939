#include <cstdio>

#include <CLI/CLI.hpp>

#include "commands.h"

namespace duet::core {
const char* version();
}

int main(int argc, char** argv) {
  CLI::App app{"duet: fast, high-quality two-arm tabletop rearrangement planning"};
  app.set_version_flag("--version", std::string("duet ") + duet::core::version());
  duet::app::GlobalOptions global;
  app.add_flag("-v,--verbose", global.verbosity, "More log output (repeat for more)");
  app.add_flag("--quiet", global.quiet, "Only errors on stderr");
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
