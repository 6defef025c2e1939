// apps/status_line.h: the text of a progress report, the mode chosen from --quiet, -v
// and the terminal, and what each mode writes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "status_line.h"

using duet::app::StatusLine;

namespace {

// What `write` sends to a StatusLine in `mode` (through a temporary FILE).
template <typename Write>
std::string written(StatusLine::Mode mode, Write write) {
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  {
    StatusLine line(f, mode);
    write(line);
  }
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text.push_back(static_cast<char>(c));
  std::fclose(f);
  return text;
}

}  // namespace

TEST_CASE("status line: the text of a report", "[apps][status-line]") {
  duet::Progress p;
  p.method = "tom";
  p.queries = 12;
  p.elapsed_s = 0.25;
  CHECK(StatusLine::format(p) == "tom: 12 queries, 0.2 s");
  p.queries = 1;
  CHECK(StatusLine::format(p) == "tom: 1 query, 0.2 s");
  p.method = "lazy-exhaustive";
  p.queries = 232;
  p.queries_expected = 450;
  p.failed_queries = 3;
  p.rounds = 4;
  p.incumbent = 2.3250475439188962;
  p.bound = 2.0;
  p.elapsed_s = 12.34;
  p.method_index = 1;
  p.method_count = 7;
  CHECK(StatusLine::format(p) ==
        "[2/7] lazy-exhaustive: 232/450 queries (3 failed), round 4, incumbent 2.325048, bound 2.000000, "
        "12.3 s");
  p.incumbent = NAN;
  p.bound = NAN;
  p.method_count = 1;
  p.rounds = 1;
  p.failed_queries = 0;
  CHECK(StatusLine::format(p) == "lazy-exhaustive: 232/450 queries, 12.3 s");
}

TEST_CASE("status line: modes", "[apps][status-line]") {
  CHECK(StatusLine::chooseMode(true, 3, true) == StatusLine::Mode::kOff);
  CHECK(StatusLine::chooseMode(false, 0, true) == StatusLine::Mode::kInPlace);
  CHECK(StatusLine::chooseMode(false, 0, false) == StatusLine::Mode::kOff);
  CHECK(StatusLine::chooseMode(false, 1, false) == StatusLine::Mode::kLines);

  const auto two = [](StatusLine& line) {
    line.show("first");
    line.show("second");
  };
  // In place: each text after a carriage return, the rest of the line erased; erased
  // again at the end so that the command's own output starts on a clean line.
  CHECK(written(StatusLine::Mode::kInPlace, two) == "\rfirst\x1b[K\rsecond\x1b[K\r\x1b[K");
  CHECK(written(StatusLine::Mode::kLines, two) == "first\nsecond\n");
  CHECK(written(StatusLine::Mode::kOff, two).empty());
  // Nothing shown, nothing erased.
  CHECK(written(StatusLine::Mode::kInPlace, [](StatusLine&) {}).empty());
}
