// MPS reader: see duet/milp/mps.h for the rules it follows.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "duet/milp/errors.h"
#include "duet/milp/mps.h"

namespace duet::milp {
namespace {

enum class Section { kNone, kName, kObjsense, kObjname, kRows, kColumns, kRhs, kRanges, kBounds, kEndata };

// 0-based [begin, end) of the six fixed-format fields.
constexpr std::array<std::pair<std::size_t, std::size_t>, 6> kFixedFields{
    {{1, 3}, {4, 12}, {14, 22}, {24, 36}, {39, 47}, {49, 61}}};
// Columns that must be blank in a fixed-format data line.
constexpr std::array<std::size_t, 11> kFixedGaps{0, 3, 12, 13, 22, 23, 36, 37, 38, 47, 48};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitBlanks(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isBlank(s[i])) ++i;
    const std::size_t b = i;
    while (i < s.size() && !isBlank(s[i])) ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

bool fitsFixed(std::string_view line) {
  if (line.find('\t') != std::string_view::npos) return false;
  for (std::size_t g : kFixedGaps)
    if (g < line.size() && line[g] != ' ') return false;
  for (std::size_t i = 61; i < line.size(); ++i)
    if (!isBlank(line[i])) return false;
  return true;
}

std::array<std::string_view, 6> fixedFields(std::string_view line) {
  std::array<std::string_view, 6> f{};
  for (std::size_t k = 0; k < 6; ++k) {
    const auto [b, e] = kFixedFields[k];
    if (b >= line.size()) break;
    f[k] = trim(line.substr(b, std::min(e, line.size()) - b));
  }
  return f;
}

std::optional<Section> sectionOf(std::string_view keyword) {
  const std::string k = upper(keyword);
  if (k == "NAME") return Section::kName;
  if (k == "OBJSENSE" || k == "OBJSENCE") return Section::kObjsense;
  if (k == "OBJNAME") return Section::kObjname;
  if (k == "ROWS") return Section::kRows;
  if (k == "COLUMNS") return Section::kColumns;
  if (k == "RHS") return Section::kRhs;
  if (k == "RANGES") return Section::kRanges;
  if (k == "BOUNDS") return Section::kBounds;
  if (k == "ENDATA") return Section::kEndata;
  return std::nullopt;
}

bool isUnsupportedSection(std::string_view keyword) {
  const std::string k = upper(keyword);
  return k == "QUADOBJ" || k == "QMATRIX" || k == "QSECTION" || k == "QCMATRIX" || k == "SOS" ||
         k == "CSECTION" || k == "INDICATORS" || k == "GENCONS" || k == "PWLOBJ" || k == "PWLNAM" ||
         k == "SETS" || k == "MARKERS";
}

bool isDataSection(Section s) {
  return s == Section::kRows || s == Section::kColumns || s == Section::kRhs || s == Section::kRanges ||
         s == Section::kBounds;
}

// Where a row name points: a constraint row (>= 0), the objective, or a
// dropped N row.
constexpr int kObjectiveRow = -1;
constexpr int kDroppedRow = -2;

enum class RowType : char { kE = 'E', kL = 'L', kG = 'G', kN = 'N' };

class Reader {
 public:
  Reader(std::string_view text, const MpsReadOptions& options, std::string_view source, bool fixed)
      : text_(text), options_(options), source_(source), fixed_(fixed) {}

  LpModel run();
  int line_no_ = 0;  // line of the last error (for choosing between formats)

 private:
  [[noreturn]] void fail(const std::string& what, std::string_view token) const {
    throw ParseError(fmt::format("{}:{}: {} ('{}')", source_, line_no_, what, token));
  }
  void warn(const std::string& what) const {
    if (options_.on_warning) options_.on_warning(fmt::format("{}:{}: {}", source_, line_no_, what));
  }
  double number(std::string_view tok) const;
  double boundValue(std::string_view tok) const {
    const double v = number(tok);
    if (v >= options_.infinity) return kInf;
    if (v <= -options_.infinity) return -kInf;
    return v;
  }
  int rowIndex(std::string_view name) const {
    auto it = row_index_.find(std::string(name));
    if (it == row_index_.end()) fail("unknown row", name);
    return it->second;
  }
  int colIndex(std::string_view name) const {
    auto it = col_index_.find(std::string(name));
    if (it == col_index_.end()) fail("unknown column", name);
    return it->second;
  }
  bool acceptSet(std::string_view set, std::optional<std::string>& active, const char* section);

  void header(std::string_view line);
  void dataLine(std::string_view line);
  void rowsLine(const std::array<std::string_view, 6>& f);
  void columnsLine(const std::array<std::string_view, 6>& f, std::string_view line);
  void rhsLine(const std::array<std::string_view, 6>& f, bool ranges);
  void boundsLine(const std::array<std::string_view, 6>& f);
  void endColumn();
  void finish();

  std::string_view text_;
  const MpsReadOptions& options_;
  std::string_view source_;
  bool fixed_;

  LpModel m_;
  Section section_ = Section::kNone;
  bool seen_endata_ = false;
  bool have_objective_ = false;
  std::string objname_;  // from OBJNAME
  std::unordered_map<std::string, int> row_index_;
  std::unordered_map<std::string, int> col_index_;
  std::vector<RowType> row_type_;
  std::vector<double> rhs_;
  std::vector<double> range_;  // NaN: no range
  std::vector<char> bound_given_;
  std::vector<char> lower_given_;
  std::vector<int> row_stamp_;  // column that last used row i
  bool objective_stamp_ = false;
  bool in_integer_ = false;
  int current_col_ = -1;
  std::optional<std::string> rhs_set_, range_set_, bound_set_;
  std::vector<std::string> warned_sets_;
  int dropped_n_rows_ = 0;
};

double Reader::number(std::string_view tok) const {
  std::string_view s = tok;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty()) return v;
  // Fortran exponents: 1.5D+02.
  std::string t(s);
  std::replace_if(
      t.begin(), t.end(), [](char c) { return c == 'D' || c == 'd'; }, 'e');
  r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec == std::errc() && r.ptr == t.data() + t.size() && !t.empty()) return v;
  if (r.ec == std::errc::result_out_of_range) fail("number out of range", tok);
  fail("not a number", tok.empty() ? std::string_view("<missing>") : tok);
}

bool Reader::acceptSet(std::string_view set, std::optional<std::string>& active, const char* section) {
  if (!active) {
    active = std::string(set);
    return true;
  }
  if (*active == set) return true;
  const std::string key = std::string(section) + "/" + std::string(set);
  if (std::find(warned_sets_.begin(), warned_sets_.end(), key) == warned_sets_.end()) {
    warned_sets_.push_back(key);
    warn(fmt::format("{} set '{}' ignored (only the first set, '{}', is used)", section, set, *active));
  }
  return false;
}

void Reader::header(std::string_view line) {
  const auto tok = splitBlanks(line);
  const auto sec = sectionOf(tok[0]);
  if (!sec) {
    if (isUnsupportedSection(tok[0]))
      fail("section " + upper(tok[0]) + " is not supported (LP and MILP models only)", tok[0]);
    fail("unknown section", tok[0]);
  }
  if (section_ == Section::kColumns) endColumn();
  section_ = *sec;
  switch (section_) {
    case Section::kName: {
      const auto rest = trim(line.substr(std::min(line.size(), std::size_t{4})));
      m_.name = std::string(rest);
      break;
    }
    case Section::kObjsense:
      if (tok.size() > 1) {
        const std::string s = upper(tok[1]);
        if (s == "MAX" || s == "MAXIMIZE" || s == "MAXIMISE")
          m_.sense = ObjSense::kMaximize;
        else if (s == "MIN" || s == "MINIMIZE" || s == "MINIMISE")
          m_.sense = ObjSense::kMinimize;
        else
          fail("unknown objective sense", tok[1]);
      }
      break;
    case Section::kObjname:
      if (tok.size() > 1) objname_ = std::string(tok[1]);
      break;
    case Section::kEndata:
      seen_endata_ = true;
      break;
    default:
      if (tok.size() > 1 && section_ != Section::kRows && section_ != Section::kColumns)
        warn(fmt::format("text after section name ignored: '{}'", tok[1]));
      break;
  }
}

void Reader::rowsLine(const std::array<std::string_view, 6>& f) {
  const std::string type = upper(f[0]);
  const std::string_view name = f[1];
  if (type.empty()) fail("missing row type", name);
  if (name.empty()) fail("missing row name", type);
  if (row_index_.count(std::string(name))) fail("duplicate row name", name);
  if (type == "N") {
    const bool is_objective = objname_.empty() ? !have_objective_ : name == objname_;
    if (is_objective) {
      have_objective_ = true;
      m_.objective_name = std::string(name);
      row_index_.emplace(name, kObjectiveRow);
    } else if (options_.keep_free_rows) {
      row_index_.emplace(name, m_.numRows());
      row_type_.push_back(RowType::kN);
      m_.row_names.emplace_back(name);
      m_.row_lower.push_back(-kInf);
      m_.row_upper.push_back(kInf);
    } else {
      ++dropped_n_rows_;
      if (dropped_n_rows_ == 1)
        warn(fmt::format("free row '{}' dropped (the objective is '{}')", name,
                         have_objective_ ? m_.objective_name : objname_));
      row_index_.emplace(name, kDroppedRow);
    }
    return;
  }
  RowType t;
  if (type == "E")
    t = RowType::kE;
  else if (type == "L")
    t = RowType::kL;
  else if (type == "G")
    t = RowType::kG;
  else
    fail("unknown row type", f[0]);
  row_index_.emplace(name, m_.numRows());
  row_type_.push_back(t);
  m_.row_names.emplace_back(name);
  m_.row_lower.push_back(0.0);
  m_.row_upper.push_back(0.0);
}

void Reader::endColumn() {
  if (current_col_ < 0) return;
  m_.a.start.push_back(static_cast<int>(m_.a.index.size()));
  current_col_ = -1;
}

void Reader::columnsLine(const std::array<std::string_view, 6>& f, std::string_view line) {
  // MARKER lines: name 'MARKER' 'INTORG' | 'INTEND'.
  if (f[2] == "'MARKER'" || upper(f[2]) == "'MARKER'") {
    std::string_view kind;
    for (std::size_t k = 3; k < 6; ++k)
      if (!f[k].empty()) {
        kind = f[k];
        break;
      }
    if (kind.empty()) {
      // Fixed layouts put the keyword in column 40; be tolerant of others.
      const auto tok = splitBlanks(line);
      if (tok.size() >= 3) kind = tok[2];
    }
    const std::string k = upper(kind);
    if (k == "'INTORG'")
      in_integer_ = true;
    else if (k == "'INTEND'")
      in_integer_ = false;
    else
      fail("unknown MARKER keyword", kind);
    return;
  }
  const std::string_view col = f[1];
  if (col.empty()) fail("missing column name", f[2]);
  if (current_col_ < 0 || m_.col_names[current_col_] != col) {
    endColumn();
    if (col_index_.count(std::string(col))) fail("column appears in two separate places", col);
    current_col_ = m_.numCols();
    col_index_.emplace(col, current_col_);
    m_.col_names.emplace_back(col);
    m_.cost.push_back(0.0);
    m_.col_lower.push_back(0.0);
    m_.col_upper.push_back(kInf);
    m_.is_integer.push_back(in_integer_ ? 1 : 0);
    bound_given_.push_back(0);
    lower_given_.push_back(0);
    objective_stamp_ = false;
  }
  if (f[2].empty()) fail("missing row name", col);
  for (std::size_t k = 2; k + 1 < 6; k += 2) {
    if (f[k].empty()) {
      if (!f[k + 1].empty()) fail("value without a row name", f[k + 1]);
      continue;
    }
    if (f[k + 1].empty()) fail("missing value", f[k]);
    const int r = rowIndex(f[k]);
    const double v = number(f[k + 1]);
    if (r == kDroppedRow) continue;
    if (r == kObjectiveRow) {
      if (objective_stamp_) fail("objective coefficient given twice", f[k]);
      objective_stamp_ = true;
      m_.cost[current_col_] = v;
      continue;
    }
    if (row_stamp_[r] == current_col_) fail("entry given twice", f[k]);
    row_stamp_[r] = current_col_;
    if (v != 0.0) {
      m_.a.index.push_back(r);
      m_.a.value.push_back(v);
    }
  }
}

void Reader::rhsLine(const std::array<std::string_view, 6>& f, bool ranges) {
  if (!acceptSet(f[1], ranges ? range_set_ : rhs_set_, ranges ? "RANGES" : "RHS")) return;
  if (f[2].empty()) fail("missing row name", f[1]);
  for (std::size_t k = 2; k + 1 < 6; k += 2) {
    if (f[k].empty()) {
      if (!f[k + 1].empty()) fail("value without a row name", f[k + 1]);
      continue;
    }
    if (f[k + 1].empty()) fail("missing value", f[k]);
    const int r = rowIndex(f[k]);
    const double v = boundValue(f[k + 1]);
    if (r == kDroppedRow) continue;
    if (ranges) {
      if (r == kObjectiveRow || row_type_[r] == RowType::kN) {
        warn(fmt::format("range on free row '{}' ignored", f[k]));
        continue;
      }
      if (!std::isnan(range_[r])) fail("range given twice", f[k]);
      range_[r] = v;
    } else {
      if (r == kObjectiveRow) {
        m_.offset = -v;
        continue;
      }
      if (!std::isnan(rhs_[r])) fail("right-hand side given twice", f[k]);
      rhs_[r] = v;
    }
  }
}

void Reader::boundsLine(const std::array<std::string_view, 6>& f) {
  const std::string type = upper(f[0]);
  if (type.empty()) fail("missing bound type", f[2]);
  if (!acceptSet(f[1], bound_set_, "BOUNDS")) return;
  if (f[2].empty()) fail("missing column name", type);
  const int j = colIndex(f[2]);
  auto value = [&]() {
    if (f[3].empty()) fail(fmt::format("bound {} needs a value", type), f[2]);
    return boundValue(f[3]);
  };
  double& lo = m_.col_lower[j];
  double& up = m_.col_upper[j];
  auto setUpper = [&](double u) {
    up = u;
    if (u < 0.0 && lo == 0.0 && !lower_given_[j]) {
      lo = -kInf;
      warn(fmt::format("negative upper bound {} on column '{}' with no lower bound: lower bound set to -inf",
                       u, f[2]));
    }
  };
  if (type == "UP") {
    setUpper(value());
  } else if (type == "LO") {
    lo = value();
    lower_given_[j] = 1;
  } else if (type == "FX") {
    lo = up = value();
    lower_given_[j] = 1;
  } else if (type == "FR") {
    lo = -kInf;
    up = kInf;
    lower_given_[j] = 1;
  } else if (type == "MI") {
    lo = -kInf;
    lower_given_[j] = 1;
  } else if (type == "PL") {
    up = kInf;
  } else if (type == "BV") {
    m_.is_integer[j] = 1;
    lo = 0.0;
    up = 1.0;
    lower_given_[j] = 1;
  } else if (type == "LI") {
    m_.is_integer[j] = 1;
    lo = value();
    lower_given_[j] = 1;
  } else if (type == "UI") {
    m_.is_integer[j] = 1;
    setUpper(value());
  } else if (type == "SC") {
    fail("bound type SC (semi-continuous) is not supported", f[0]);
  } else {
    fail("unknown bound type", f[0]);
  }
  bound_given_[j] = 1;
}

void Reader::dataLine(std::string_view line) {
  std::array<std::string_view, 6> f{};
  if (fixed_) {
    f = fixedFields(line);
  } else {
    const auto tok = splitBlanks(line);
    auto put = [&](std::size_t first_field, std::size_t first_tok) {
      for (std::size_t t = first_tok, k = first_field; t < tok.size(); ++t, ++k) {
        if (k >= 6) fail("too many fields", tok[t]);
        f[k] = tok[t];
      }
    };
    switch (section_) {
      case Section::kRows:
        put(0, 0);
        break;
      case Section::kColumns:
        put(1, 0);
        break;
      case Section::kRhs:
      case Section::kRanges:
        // An even number of fields means the set name is blank.
        if (tok.size() % 2 == 0)
          put(2, 0);
        else
          put(1, 0);
        break;
      case Section::kBounds: {
        const std::string type = tok.empty() ? std::string() : upper(tok[0]);
        const bool valueless = type == "FR" || type == "MI" || type == "PL" || type == "BV";
        bool has_set = tok.size() >= 4;
        if (tok.size() == 3) {
          if (!valueless)
            has_set = false;
          else {
            // "BV set col" or "BV col value": the latter when tok[1] is a
            // column and tok[2] is not.
            const bool t1_col = col_index_.count(std::string(tok[1])) > 0;
            const bool t2_col = col_index_.count(std::string(tok[2])) > 0;
            has_set = !(t1_col && !t2_col);
          }
        }
        f[0] = tok.empty() ? std::string_view() : tok[0];
        if (has_set)
          put(1, 1);
        else
          put(2, 1);
        break;
      }
      default:
        break;
    }
  }
  switch (section_) {
    case Section::kRows:
      rowsLine(f);
      break;
    case Section::kColumns:
      columnsLine(f, line);
      break;
    case Section::kRhs:
      rhsLine(f, false);
      break;
    case Section::kRanges:
      rhsLine(f, true);
      break;
    case Section::kBounds:
      boundsLine(f);
      break;
    default:
      break;
  }
}

void Reader::finish() {
  const int m = m_.numRows();
  for (int i = 0; i < m; ++i) {
    const double b = std::isnan(rhs_[i]) ? 0.0 : rhs_[i];
    const double r = range_[i];
    double lo = 0.0, up = 0.0;
    switch (row_type_[i]) {
      case RowType::kN:
        lo = -kInf;
        up = kInf;
        break;
      case RowType::kE:
        lo = up = b;
        if (!std::isnan(r)) {
          if (r > 0)
            up = b + r;
          else if (r < 0)
            lo = b + r;
        }
        break;
      case RowType::kL:
        lo = std::isnan(r) ? -kInf : b - std::fabs(r);
        up = b;
        break;
      case RowType::kG:
        lo = b;
        up = std::isnan(r) ? kInf : b + std::fabs(r);
        break;
    }
    m_.row_lower[i] = lo;
    m_.row_upper[i] = up;
  }
  for (int j = 0; j < m_.numCols(); ++j) {
    if (m_.is_integer[j] && !bound_given_[j]) {
      m_.col_lower[j] = 0.0;
      m_.col_upper[j] = 1.0;
    }
  }
  m_.a.rows = m;
  m_.a.cols = m_.numCols();
  if (dropped_n_rows_ > 1) warn(fmt::format("{} free rows dropped in all", dropped_n_rows_));
}

LpModel Reader::run() {
  std::size_t pos = 0;
  while (pos <= text_.size() && !seen_endata_) {
    if (pos == text_.size()) break;
    std::size_t eol = text_.find('\n', pos);
    if (eol == std::string_view::npos) eol = text_.size();
    std::string_view line = text_.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '*') continue;
    if (trim(line).empty()) continue;
    const bool at_col1 = !isBlank(line.front());
    if (at_col1 && (sectionOf(splitBlanks(line)[0]) || isUnsupportedSection(splitBlanks(line)[0]))) {
      header(line);
      continue;
    }
    if (at_col1 && !isDataSection(section_) && section_ != Section::kObjsense &&
        section_ != Section::kObjname) {
      header(line);  // reports the unknown section
      continue;
    }
    switch (section_) {
      case Section::kNone:
        fail("data before the first section", trim(line));
      case Section::kName:
        fail("unexpected data in NAME section", trim(line));
      case Section::kObjsense: {
        const std::string s = upper(trim(line));
        if (s == "MAX" || s == "MAXIMIZE" || s == "MAXIMISE")
          m_.sense = ObjSense::kMaximize;
        else if (s == "MIN" || s == "MINIMIZE" || s == "MINIMISE")
          m_.sense = ObjSense::kMinimize;
        else
          fail("unknown objective sense", trim(line));
        break;
      }
      case Section::kObjname:
        objname_ = std::string(trim(line));
        break;
      case Section::kColumns:
        if (row_stamp_.size() != static_cast<std::size_t>(m_.numRows())) {
          row_stamp_.assign(static_cast<std::size_t>(m_.numRows()), -1);
          rhs_.assign(static_cast<std::size_t>(m_.numRows()), std::nan(""));
          range_.assign(static_cast<std::size_t>(m_.numRows()), std::nan(""));
        }
        dataLine(line);
        break;
      case Section::kRhs:
      case Section::kRanges:
      case Section::kBounds:
        if (rhs_.size() != static_cast<std::size_t>(m_.numRows())) {
          rhs_.assign(static_cast<std::size_t>(m_.numRows()), std::nan(""));
          range_.assign(static_cast<std::size_t>(m_.numRows()), std::nan(""));
        }
        dataLine(line);
        break;
      default:
        dataLine(line);
        break;
    }
  }
  if (!seen_endata_) {
    ++line_no_;
    fail("missing ENDATA", "<end of file>");
  }
  if (section_ == Section::kColumns) endColumn();
  if (rhs_.size() != static_cast<std::size_t>(m_.numRows())) {
    rhs_.assign(static_cast<std::size_t>(m_.numRows()), std::nan(""));
    range_.assign(static_cast<std::size_t>(m_.numRows()), std::nan(""));
  }
  if (!objname_.empty() && !have_objective_) fail("OBJNAME row not found among the N rows", objname_);
  finish();
  return std::move(m_);
}

// Whether the file needs the fixed layout: every data line fits it and some
// field holds an embedded blank.
struct FixedScan {
  bool all_fit = true;
  bool embedded_blank = false;
};

FixedScan scanFixed(std::string_view text) {
  FixedScan s;
  Section sec = Section::kNone;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '*' || trim(line).empty()) continue;
    if (!isBlank(line.front())) {
      if (auto k = sectionOf(splitBlanks(line)[0])) {
        sec = *k;
        if (sec == Section::kEndata) break;
        continue;
      }
    }
    if (!isDataSection(sec)) continue;
    if (!fitsFixed(line)) {
      s.all_fit = false;
      return s;
    }
    for (auto f : fixedFields(line))
      if (f.find(' ') != std::string_view::npos) s.embedded_blank = true;
  }
  return s;
}

}  // namespace

LpModel readMpsString(std::string_view text, const MpsReadOptions& options, std::string_view source) {
  auto parse = [&](bool fixed) {
    Reader r(text, options, source, fixed);
    return r.run();
  };
  switch (options.format) {
    case MpsFormat::kFixed:
      return parse(true);
    case MpsFormat::kFree:
      return parse(false);
    case MpsFormat::kAutomatic:
      break;
  }
  const FixedScan scan = scanFixed(text);
  if (!(scan.all_fit && scan.embedded_blank)) return parse(false);
  // Warnings of a failed attempt would be misleading: collect them and pass
  // on those of the attempt that succeeds.
  std::vector<std::string> warnings;
  MpsReadOptions quiet = options;
  quiet.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  auto attempt = [&](bool fixed, std::optional<ParseError>& error, int& line) -> std::optional<LpModel> {
    warnings.clear();
    Reader r(text, quiet, source, fixed);
    try {
      return r.run();
    } catch (const ParseError& e) {
      error = e;
      line = r.line_no_;
      return std::nullopt;
    }
  };
  std::optional<ParseError> fixed_error, free_error;
  int fixed_line = 0, free_line = 0;
  auto model = attempt(true, fixed_error, fixed_line);
  if (!model) model = attempt(false, free_error, free_line);
  if (!model) throw(free_line > fixed_line ? *free_error : *fixed_error);
  if (options.on_warning)
    for (const auto& w : warnings) options.on_warning(w);
  return std::move(*model);
}

LpModel readMps(const std::filesystem::path& file, const MpsReadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParseError(fmt::format("{}: cannot open file", file.string()));
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && size > kMaxMpsBytes) {
      throw ParseError(fmt::format("{}: file of {} bytes, larger than the {} MiB the MPS reader takes",
                                   file.string(), size, kMaxMpsBytes >> 20));
    }
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = std::move(ss).str();
  return readMpsString(text, options, file.string());
}

}  // namespace duet::milp
