#include "commands.h"

#include <cstdio>
#include <exception>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "duet/core/errors.h"
#include "duet/milp/errors.h"

namespace duet::app {

void setupLogging(const GlobalOptions& global) {
  auto logger = spdlog::stderr_color_mt("duet");
  logger->set_pattern("[%l] %v");
  spdlog::level::level_enum level = spdlog::level::warn;
  if (global.quiet) {
    level = spdlog::level::err;
  } else if (global.verbosity == 1) {
    level = spdlog::level::info;
  } else if (global.verbosity == 2) {
    level = spdlog::level::debug;
  } else if (global.verbosity >= 3) {
    level = spdlog::level::trace;
  }
  logger->set_level(level);
  spdlog::set_default_logger(logger);
}

int Commands::runParsed() const {
  for (const Entry& e : entries_) {
    if (!e.sub->parsed()) continue;
    try {
      return e.run();
    } catch (const core::InputError& err) {
      std::fprintf(stderr, "duet: %s\n", err.what());
      return kExitBadInput;
    } catch (const milp::ParseError& err) {
      std::fprintf(stderr, "duet: %s\n", err.what());
      return kExitBadInput;
    } catch (const std::exception& err) {
      std::fprintf(stderr, "duet: internal error: %s\n", err.what());
      return kExitInternal;
    }
  }
  std::fprintf(stderr, "duet: no command given (see duet --help)\n");
  return kExitBadInput;
}

}  // namespace duet::app
