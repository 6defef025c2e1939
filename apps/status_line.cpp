#include "status_line.h"

#include <unistd.h>
#include <cmath>

#include <fmt/format.h>

namespace duet::app {

StatusLine::Mode StatusLine::chooseMode(bool quiet, int verbosity, bool is_terminal) {
  if (quiet) return Mode::kOff;
  if (is_terminal) return Mode::kInPlace;
  return verbosity >= 1 ? Mode::kLines : Mode::kOff;
}

StatusLine::Mode StatusLine::forStderr(bool quiet, int verbosity) {
  return chooseMode(quiet, verbosity, ::isatty(STDERR_FILENO) == 1);
}

std::string StatusLine::format(const Progress& p) {
  std::string s;
  if (p.method_count > 1) s += fmt::format("[{}/{}] ", p.method_index + 1, p.method_count);
  s += p.method + ": " + std::to_string(p.queries);
  if (p.queries_expected >= 0) s += "/" + std::to_string(p.queries_expected);
  s += p.queries == 1 && p.queries_expected < 0 ? " query" : " queries";
  if (p.failed_queries > 0) s += fmt::format(" ({} failed)", p.failed_queries);
  if (p.rounds > 1) s += fmt::format(", round {}", p.rounds);
  if (std::isfinite(p.incumbent)) s += fmt::format(", incumbent {:.6f}", p.incumbent);
  if (std::isfinite(p.bound)) s += fmt::format(", bound {:.6f}", p.bound);
  s += fmt::format(", {:.1f} s", p.elapsed_s);
  return s;
}

void StatusLine::show(const std::string& text) {
  switch (mode_) {
    case Mode::kOff:
      return;
    case Mode::kInPlace:
      std::fprintf(out_, "\r%s\x1b[K", text.c_str());
      shown_ = true;
      break;
    case Mode::kLines:
      std::fprintf(out_, "%s\n", text.c_str());
      break;
  }
  std::fflush(out_);
}

void StatusLine::clear() {
  if (mode_ != Mode::kInPlace || !shown_) return;
  std::fprintf(out_, "\r\x1b[K");
  std::fflush(out_);
  shown_ = false;
}

}  // namespace duet::app
