// Registration of the `duet` subcommands. Each cmd_*.cpp defines one
// add*Command() that adds its subcommand (with --help) to the app and sets the
// callback. A callback reports its outcome through the exit code it stores in
// `exit_code`: 0 success, 1 a negative answer (e.g. an invalid plan), 2 bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace duet::app {

struct GlobalOptions {
  int verbosity = 0;   ///< -v increments
  bool quiet = false;  ///< --quiet
};

}  // namespace duet::app
