// One status line on stderr for long commands (`duet solve`, `duet compare`), fed by the
// facade's progress reports (duet::Progress).
//
// Modes:
//   kInPlace  stderr is a terminal: the line is rewritten in place ("\r" + text + the
//             ANSI "erase to end of line"), and erased again by clear() / the destructor,
//             so that the command's own output starts on a clean line;
//   kLines    stderr is not a terminal but -v was given: one line per report;
//   kOff      otherwise, and always under --quiet: nothing.
// No external library: a progress bar package is not part of the dependencies.
#pragma once

#include <cstdio>
#include <string>

#include "duet/facade/solve.h"

namespace duet::app {

class StatusLine {
 public:
  enum class Mode { kOff, kInPlace, kLines };

  /// The mode for a command: `quiet` wins, then a terminal, then -v.
  static Mode chooseMode(bool quiet, int verbosity, bool is_terminal);
  /// chooseMode for stderr (isatty) and the given flags.
  static Mode forStderr(bool quiet, int verbosity);

  /// The text of one report, e.g.
  ///   "[2/7] lazy-tom: 54/450 queries (1 failed), round 3, incumbent 2.749172, bound 2.7, 12.3 s"
  /// ("[i/n] " only when method_count > 1; "/expected" only when known; "(k failed)"
  /// only when k > 0; "round r" only when r > 1; incumbent and bound only when known).
  static std::string format(const Progress& progress);

  /// Writes to `out` (not owned; must outlive this object).
  StatusLine(std::FILE* out, Mode mode) : out_(out), mode_(mode) {}
  ~StatusLine() { clear(); }
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  Mode mode() const { return mode_; }
  /// Show `text` (see the modes).
  void show(const std::string& text);
  /// Show format(progress).
  void update(const Progress& progress) { show(format(progress)); }
  /// Erase an in-place line (no-op otherwise or when nothing is shown).
  void clear();

 private:
  std::FILE* out_;
  Mode mode_;
  bool shown_ = false;
};

}  // namespace duet::app
