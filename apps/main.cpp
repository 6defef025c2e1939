// The `duet` command: parses the command line, sets up logging and runs one
// subcommand (see commands.h for how subcommands are added).
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "duet/duet.h"

namespace duet::core {
const char* version();
}

int main(int argc, char** argv) {
  // Ctrl-C sets duet::interruptFlag(); solve and compare stop at their next check and
  // report the status interrupted (a second Ctrl-C kills the process).
  duet::installInterruptHandler();
  CLI::App app{"duet: fast, high-quality two-arm tabletop rearrangement planning"};
  app.set_version_flag("--version", std::string("duet ") + duet::core::version());
  duet::app::GlobalOptions global;
  app.add_flag("-v,--verbose", global.verbosity, "More log output on stderr (repeat for more)");
  app.add_flag("--quiet", global.quiet, "Only errors on stderr");
  app.require_subcommand(1);
  app.fallthrough();  // global flags also after the subcommand

  duet::app::Commands commands;
  duet::app::addCheckCommand(app, commands);
  duet::app::addGenerateCommand(app, commands);
  duet::app::addMilpCommand(app, commands);
  duet::app::addLpCommand(app, commands);
  duet::app::addSolveCommand(app, commands);
  duet::app::addCompareCommand(app, commands);
  duet::app::addTspCommand(app, commands);
  duet::app::addRenderCommand(app, commands);
  duet::app::addSmoothCommand(app, commands);
  duet::app::addBenchCommand(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : duet::app::kExitBadInput;
  }
  duet::app::setupLogging(global);
  return commands.runParsed();
}
