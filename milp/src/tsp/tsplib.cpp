#include "duet/milp/tsp/tsplib.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "duet/milp/errors.h"

namespace duet::milp::tsp {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

/// Line-aware tokenizer: whole lines for the header, a stream of blank-separated
/// tokens for the data sections. Reads its input one line at a time (only the current
/// line is held), and refuses a line longer than kMaxLineBytes, so that memory stays
/// bounded whatever the input.
class Lexer {
 public:
  static constexpr std::size_t kMaxLineBytes = std::size_t{16} << 20;

  Lexer(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  /// The rest of the current line, or the next line. False at end of input.
  bool nextLine(std::string& out, int& line_number) {
    if (!fetch()) return false;
    out = line_.substr(std::min(pos_, line_.size()));
    line_number = lines_read_;
    have_line_ = false;
    pos_ = 0;
    return true;
  }

  /// Next blank-separated token across lines. False at end of input.
  bool nextToken(std::string& tok, int& line_number) {
    while (fetch()) {
      const std::string& l = line_;
      while (pos_ < l.size() && isBlank(l[pos_])) ++pos_;
      if (pos_ >= l.size()) {
        have_line_ = false;
        pos_ = 0;
        continue;
      }
      const std::size_t b = pos_;
      while (pos_ < l.size() && !isBlank(l[pos_])) ++pos_;
      tok = l.substr(b, pos_ - b);
      line_number = lines_read_;
      return true;
    }
    return false;
  }

  /// Line number for "unexpected end of file" messages (the lines read so far).
  [[nodiscard]] int lastLine() const { return lines_read_; }
  [[nodiscard]] const std::string& source() const { return source_; }

  [[noreturn]] void fail(int line, const std::string& what, const std::string& token) const {
    throw ParseError(source_ + ":" + std::to_string(line) + ": " + what + " '" + token + "'");
  }

  std::string requireToken(int& line_number, const std::string& what) {
    std::string tok;
    if (!nextToken(tok, line_number)) fail(lastLine(), "unexpected end of file, expected " + what, "EOF");
    return tok;
  }

  double requireNumber(const std::string& what) {
    int ln = 0;
    const std::string tok = requireToken(ln, what);
    double v = 0.0;
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    if (first != last && *first == '+') ++first;
    auto [p, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || p != last || !std::isfinite(v)) fail(ln, "expected " + what + ", got", tok);
    return v;
  }

  long long requireInteger(const std::string& what, int& ln) {
    const std::string tok = requireToken(ln, what);
    long long v = 0;
    const char* first = tok.data();
    const char* last = tok.data() + tok.size();
    if (first != last && *first == '+') ++first;
    auto [p, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || p != last) fail(ln, "expected " + what + ", got", tok);
    return v;
  }

 private:
  static bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }
  // Makes the next line current unless one is; false at end of input.
  bool fetch() {
    if (have_line_) return true;
    if (at_end_) return false;
    line_.clear();
    std::streambuf* buf = in_.rdbuf();
    bool any = false;
    for (int c = buf->sbumpc(); c != std::char_traits<char>::eof(); c = buf->sbumpc()) {
      any = true;
      if (c == '\n') break;
      if (line_.size() >= kMaxLineBytes)
        fail(lines_read_ + 1, "line longer than " + std::to_string(kMaxLineBytes) + " bytes",
             line_.substr(0, 20));
      line_.push_back(static_cast<char>(c));
    }
    if (!any) {
      at_end_ = true;
      return false;
    }
    ++lines_read_;
    have_line_ = true;
    pos_ = 0;
    return true;
  }

  std::istream& in_;
  std::string source_;
  std::string line_;        ///< the current line
  bool have_line_ = false;  ///< line_ holds an unconsumed line
  bool at_end_ = false;
  int lines_read_ = 0;
  std::size_t pos_ = 0;
};

/// Splits "KEY : VALUE", "KEY: VALUE", "KEY :VALUE" or a bare "KEY".
void splitKeyword(const std::string& line, std::string& key, std::string& value) {
  const auto colon = line.find(':');
  if (colon == std::string::npos) {
    const std::string t = trim(line);
    const auto blank = t.find_first_of(" \t");
    key = upper(trim(t.substr(0, blank)));
    value = blank == std::string::npos ? std::string() : trim(t.substr(blank));
  } else {
    key = upper(trim(line.substr(0, colon)));
    value = trim(line.substr(colon + 1));
  }
}

int parseDimension(const Lexer& lex, int line, const std::string& value) {
  int d = 0;
  auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), d);
  if (ec != std::errc() || p != value.data() + value.size() || d <= 0)
    lex.fail(line, "DIMENSION must be a positive integer, got", value);
  if (d > kMaxTsplibDimension)
    lex.fail(line,
             "DIMENSION above " + std::to_string(kMaxTsplibDimension) + " (the cost matrix is dense), got",
             value);
  return d;
}

constexpr double kGeoPi = 3.141592;
constexpr double kGeoRadius = 6378.388;

double geoRadians(double v) {
  // Truncation toward zero (TSPLIB reference code); std::trunc, not a cast to an integer
  // type, which is undefined for coordinates beyond its range.
  const double deg = std::trunc(v);
  const double min = v - deg;
  return kGeoPi * (deg + 5.0 * min / 3.0) / 180.0;
}

// The reference code's (int)(v + 0.5) for the distances v >= 0 it is applied to, without
// the cast's undefined behaviour for values beyond an integer type's range.
double nint(double v) { return std::floor(v + 0.5); }

}  // namespace

double tsplibEuc2d(std::array<double, 2> a, std::array<double, 2> b) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  return nint(std::sqrt(dx * dx + dy * dy));
}

double tsplibCeil2d(std::array<double, 2> a, std::array<double, 2> b) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  return std::ceil(std::sqrt(dx * dx + dy * dy));
}

double tsplibAtt(std::array<double, 2> a, std::array<double, 2> b) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
  const double t = nint(r);
  return t < r ? t + 1.0 : t;
}

double tsplibGeo(std::array<double, 2> a, std::array<double, 2> b) {
  const double lat_a = geoRadians(a[0]);
  const double lon_a = geoRadians(a[1]);
  const double lat_b = geoRadians(b[0]);
  const double lon_b = geoRadians(b[1]);
  const double q1 = std::cos(lon_a - lon_b);
  const double q2 = std::cos(lat_a - lat_b);
  const double q3 = std::cos(lat_a + lat_b);
  // (int)(... + 1.0) of the reference code; std::trunc keeps a NaN (an acos argument
  // just outside [-1, 1]) a NaN, which the reader then refuses, instead of a cast of it.
  return std::trunc(kGeoRadius * std::acos(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3)) + 1.0);
}

TsplibProblem parseTsplib(std::istream& in, const std::string& source_name) {
  Lexer lex(in, source_name);
  TsplibProblem p;
  std::vector<double> weights;  // EDGE_WEIGHT_SECTION in file order
  bool have_weights = false;
  bool have_coords = false;
  int weights_line = 0;
  int type_line = 0;
  int ewt_line = 0;
  int ewf_line = 0;

  std::string line;
  int ln = 0;
  auto requireDimension = [&](int at, const std::string& section) {
    if (p.dimension <= 0) lex.fail(at, "section before DIMENSION", section);
  };

  while (lex.nextLine(line, ln)) {
    if (trim(line).empty()) continue;
    std::string key;
    std::string value;
    splitKeyword(line, key, value);
    if (key == "EOF") break;
    if (key == "NAME") {
      p.name = value;
    } else if (key == "TYPE") {
      p.type = upper(value);
      type_line = ln;
    } else if (key == "COMMENT") {
      p.comment += p.comment.empty() ? value : "\n" + value;
    } else if (key == "DIMENSION") {
      // Once only: the sections read so far were sized by the first one.
      if (p.dimension > 0) lex.fail(ln, "DIMENSION given twice, again as", value);
      p.dimension = parseDimension(lex, ln, value);
    } else if (key == "EDGE_WEIGHT_TYPE") {
      p.edge_weight_type = upper(value);
      ewt_line = ln;
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      p.edge_weight_format = upper(value);
      ewf_line = ln;
    } else if (key == "NODE_COORD_TYPE") {
      const std::string v = upper(value);
      if (v != "TWOD_COORDS" && v != "NO_COORDS") lex.fail(ln, "unsupported NODE_COORD_TYPE", value);
    } else if (key == "DISPLAY_DATA_TYPE" || key == "CAPACITY") {
      // not needed for distances
    } else if (key == "EDGE_DATA_FORMAT") {
      lex.fail(ln, "unsupported keyword (edge lists are not read)", key);
    } else if (key == "NODE_COORD_SECTION") {
      requireDimension(ln, key);
      p.coords.assign(static_cast<std::size_t>(p.dimension), {0.0, 0.0});
      std::vector<char> seen(static_cast<std::size_t>(p.dimension), 0);
      for (int k = 0; k < p.dimension; ++k) {
        int id_line = 0;
        const long long id = lex.requireInteger("node id", id_line);
        if (id < 1 || id > p.dimension || seen[static_cast<std::size_t>(id - 1)])
          lex.fail(id_line, "node id out of range 1..DIMENSION or repeated", std::to_string(id));
        seen[static_cast<std::size_t>(id - 1)] = 1;
        const double x = lex.requireNumber("x coordinate");
        const double y = lex.requireNumber("y coordinate");
        p.coords[static_cast<std::size_t>(id - 1)] = {x, y};
      }
      have_coords = true;
    } else if (key == "DISPLAY_DATA_SECTION") {
      requireDimension(ln, key);
      for (int k = 0; k < p.dimension; ++k) {
        int id_line = 0;
        (void)lex.requireInteger("node id", id_line);
        (void)lex.requireNumber("x display coordinate");
        (void)lex.requireNumber("y display coordinate");
      }
    } else if (key == "FIXED_EDGES_SECTION") {
      for (;;) {
        int id_line = 0;
        if (lex.requireInteger("node id or -1", id_line) == -1) break;
      }
    } else if (key == "EDGE_WEIGHT_SECTION") {
      requireDimension(ln, key);
      weights_line = ln;
      const long long n = p.dimension;
      const std::string f = p.edge_weight_format;
      long long count = 0;
      if (f == "FULL_MATRIX")
        count = n * n;
      else if (f == "UPPER_ROW" || f == "LOWER_ROW" || f == "UPPER_COL" || f == "LOWER_COL")
        count = n * (n - 1) / 2;
      else if (f == "UPPER_DIAG_ROW" || f == "LOWER_DIAG_ROW" || f == "UPPER_DIAG_COL" ||
               f == "LOWER_DIAG_COL")
        count = n * (n + 1) / 2;
      else
        lex.fail(ln, "EDGE_WEIGHT_SECTION needs a supported EDGE_WEIGHT_FORMAT before it, got",
                 f.empty() ? "(none)" : f);
      weights.resize(static_cast<std::size_t>(count));
      for (auto& w : weights) w = lex.requireNumber("edge weight");
      have_weights = true;
    } else if (key.size() > 8 && key.ends_with("_SECTION")) {
      lex.fail(ln, "unsupported section", key);
    } else {
      lex.fail(ln, "unknown keyword", key);
    }
  }

  if (p.type != "TSP" && p.type != "ATSP")
    lex.fail(type_line ? type_line : 1, "TYPE must be TSP or ATSP, got", p.type.empty() ? "(none)" : p.type);
  if (p.dimension <= 0) lex.fail(lex.lastLine(), "missing DIMENSION", "EOF");
  const int n = p.dimension;
  p.cost = CostMatrix(n, 0.0);
  const std::string& t = p.edge_weight_type;
  if (t == "EXPLICIT") {
    if (!have_weights)
      lex.fail(lex.lastLine(), "EDGE_WEIGHT_TYPE EXPLICIT without EDGE_WEIGHT_SECTION", "EOF");
    const std::string& f = p.edge_weight_format;
    std::size_t k = 0;
    auto put = [&](int i, int j) {
      const double w = weights[k++];
      if (i == j) return;
      p.cost(i, j) = w;
      if (f != "FULL_MATRIX") p.cost(j, i) = w;
    };
    // Row-wise triangles; the column-wise ones are the transposed order of the
    // opposite triangle (UPPER_COL == LOWER_ROW sequence, and so on).
    if (f == "FULL_MATRIX") {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) put(i, j);
    } else if (f == "UPPER_ROW" || f == "LOWER_COL") {
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) put(i, j);
    } else if (f == "LOWER_ROW" || f == "UPPER_COL") {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < i; ++j) put(i, j);
    } else if (f == "UPPER_DIAG_ROW" || f == "LOWER_DIAG_COL") {
      for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) put(i, j);
    } else {  // LOWER_DIAG_ROW, UPPER_DIAG_COL
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) put(i, j);
    }
    (void)weights_line;
  } else {
    std::function<double(std::array<double, 2>, std::array<double, 2>)> dist;
    if (t == "EUC_2D")
      dist = tsplibEuc2d;
    else if (t == "CEIL_2D")
      dist = tsplibCeil2d;
    else if (t == "ATT")
      dist = tsplibAtt;
    else if (t == "GEO")
      dist = tsplibGeo;
    else
      lex.fail(ewt_line ? ewt_line : lex.lastLine(), "unsupported EDGE_WEIGHT_TYPE",
               t.empty() ? "(none)" : t);
    if (!have_coords)
      lex.fail(lex.lastLine(), "EDGE_WEIGHT_TYPE " + t + " without NODE_COORD_SECTION", "EOF");
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j) {
          p.cost(i, j) = dist(p.coords[static_cast<std::size_t>(i)], p.coords[static_cast<std::size_t>(j)]);
          if (!std::isfinite(p.cost(i, j)))
            lex.fail(lex.lastLine(), "coordinates so large that a distance overflows, nodes",
                     std::to_string(i + 1) + " and " + std::to_string(j + 1));
        }
  }
  (void)ewf_line;
  return p;
}

TsplibProblem readTsplib(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path + ":0: cannot open file '" + path + "'");
  return parseTsplib(in, path);
}

Tour parseTsplibTour(std::istream& in, const std::string& source_name, int expected_dimension) {
  Lexer lex(in, source_name);
  int dimension = expected_dimension;
  std::string line;
  int ln = 0;
  Tour tour;
  bool have_section = false;
  while (lex.nextLine(line, ln)) {
    if (trim(line).empty()) continue;
    std::string key;
    std::string value;
    splitKeyword(line, key, value);
    if (key == "EOF") break;
    if (key == "NAME" || key == "COMMENT") continue;
    if (key == "TYPE") {
      if (upper(value) != "TOUR") lex.fail(ln, "TYPE of a tour file must be TOUR, got", value);
    } else if (key == "DIMENSION") {
      if (dimension > 0 && dimension != expected_dimension)
        lex.fail(ln, "DIMENSION given twice, again as", value);
      const int d = parseDimension(lex, ln, value);
      if (expected_dimension > 0 && d != expected_dimension)
        lex.fail(ln, "DIMENSION differs from the problem's " + std::to_string(expected_dimension) + ":",
                 value);
      dimension = d;
    } else if (key == "TOUR_SECTION") {
      if (dimension <= 0) lex.fail(ln, "section before DIMENSION", key);
      std::vector<char> seen(static_cast<std::size_t>(dimension), 0);
      for (;;) {
        int id_line = 0;
        std::string tok;
        if (!lex.nextToken(tok, id_line)) break;  // some files end without -1 / EOF
        if (upper(tok) == "EOF") break;
        long long id = 0;
        auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), id);
        if (ec != std::errc() || p != tok.data() + tok.size())
          lex.fail(id_line, "expected node id, got", tok);
        if (id == -1) break;
        if (id < 1 || id > dimension || seen[static_cast<std::size_t>(id - 1)])
          lex.fail(id_line, "tour node out of range 1..DIMENSION or repeated", tok);
        seen[static_cast<std::size_t>(id - 1)] = 1;
        tour.push_back(static_cast<int>(id - 1));
      }
      if (static_cast<int>(tour.size()) != dimension)
        lex.fail(lex.lastLine(), "tour has " + std::to_string(tour.size()) + " nodes, DIMENSION is",
                 std::to_string(dimension));
      have_section = true;
    } else {
      lex.fail(ln, "unknown keyword in tour file", key);
    }
  }
  if (!have_section) lex.fail(lex.lastLine(), "missing TOUR_SECTION", "EOF");
  return tour;
}

Tour readTsplibTour(const std::string& path, int expected_dimension) {
  std::ifstream in(path);
  if (!in) throw ParseError(path + ":0: cannot open file '" + path + "'");
  return parseTsplibTour(in, path, expected_dimension);
}

}  // namespace duet::milp::tsp
