// MPS writer: see duet/milp/mps.h for the format chosen and the guarantees.
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "duet/milp/errors.h"
#include "duet/milp/mps.h"

namespace duet::milp {
namespace {

// Shortest decimal form that reads back to the same double.
std::string num(double v) {
  std::array<char, 64> buf{};
  auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

// One output line as up to six fields (fixed-format positions), or a raw line.
struct Record {
  std::array<std::string, 6> f;
  std::string raw;  // section headers and MARKER lines
};

constexpr std::array<std::size_t, 6> kFieldStart{1, 4, 14, 24, 39, 49};
constexpr std::array<std::size_t, 6> kFieldWidth{2, 8, 8, 12, 8, 12};

bool fixedName(const std::string& s) {
  if (s.empty() || s.size() > 8) return false;
  if (s.front() == ' ' || s.back() == ' ') return false;
  for (char c : s)
    if (c == '\t' || c == '\n' || c == '\r') return false;
  return true;
}

bool freeName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') return false;
  return true;
}

// A ranged row [lo, up]: rhs, range and type whose reading gives back exactly
// lo and up (see the RANGES rules in mps.h).
struct RangedRow {
  char type;
  double rhs;
  double range;
};

RangedRow rangedRow(double lo, double up) {
  const double r0 = up - lo;
  // Try r0, then its neighbours 1, 2, ... ulps above and below:
  // a G row reads [lo, lo + r], an L row reads [up - r, up].
  double above = r0, below = r0;
  for (int step = 0; step < 64; ++step) {
    for (double r : {above, below}) {
      if (r <= 0.0) continue;
      if (lo + r == up) return {'G', lo, r};
      if (up - r == lo) return {'L', up, r};
    }
    above = std::nextafter(above, kInf);
    below = std::nextafter(below, 0.0);
  }
  return {'G', lo, r0};  // not met for finite lo < up in practice
}

}  // namespace

std::string writeMpsString(const LpModel& model, const MpsWriteOptions& options) {
  model.validate();
  const int m = model.numRows();
  const int n = model.numCols();
  std::vector<std::string> rname(static_cast<std::size_t>(m)), cname(static_cast<std::size_t>(n));
  for (int i = 0; i < m; ++i) rname[i] = model.rowName(i);
  for (int j = 0; j < n; ++j) cname[j] = model.colName(j);
  const std::string obj = model.objective_name.empty() ? std::string("obj") : model.objective_name;

  {
    std::unordered_set<std::string> seen;
    seen.insert(obj);
    for (const auto& s : rname)
      if (!seen.insert(s).second) throw ModelError(fmt::format("writeMps: duplicate row name '{}'", s));
    seen.clear();
    for (const auto& s : cname)
      if (!seen.insert(s).second) throw ModelError(fmt::format("writeMps: duplicate column name '{}'", s));
  }

  std::vector<Record> rec;
  auto header = [&](std::string s) {
    Record r;
    r.raw = std::move(s);
    rec.push_back(std::move(r));
  };
  auto data = [](std::string a, std::string b, std::string c, std::string d = {}, std::string e = {}) {
    Record r;
    r.f[0] = std::move(a);
    r.f[1] = std::move(b);
    r.f[2] = std::move(c);
    r.f[3] = std::move(d);
    r.f[4] = std::move(e);
    return r;
  };
  auto line = [&](std::string a, std::string b, std::string c, std::string d = {}) {
    rec.push_back(data(std::move(a), std::move(b), std::move(c), std::move(d)));
  };

  // ROWS.
  std::vector<char> type(static_cast<std::size_t>(m));
  std::vector<double> rhs(static_cast<std::size_t>(m), 0.0), range(static_cast<std::size_t>(m), 0.0);
  for (int i = 0; i < m; ++i) {
    const double lo = model.row_lower[i], up = model.row_upper[i];
    if (lo == -kInf && up == kInf) type[i] = 'N';
    else if (lo == up) type[i] = 'E', rhs[i] = lo;
    else if (lo == -kInf) type[i] = 'L', rhs[i] = up;
    else if (up == kInf) type[i] = 'G', rhs[i] = lo;
    else {
      const RangedRow rr = rangedRow(lo, up);
      type[i] = rr.type;
      rhs[i] = rr.rhs;
      range[i] = rr.range;
    }
  }
  header("ROWS");
  line("N", obj, {});
  for (int i = 0; i < m; ++i) line(std::string(1, type[i]), rname[i], {});

  header("COLUMNS");
  bool in_int = false;
  int marker = 0;
  for (int j = 0; j < n; ++j) {
    const bool integer = model.is_integer[j] != 0;
    if (integer != in_int) {
      rec.push_back(data({}, fmt::format("MARKER{:02}", marker++ % 100), "'MARKER'", {},
                         integer ? "'INTORG'" : "'INTEND'"));
      in_int = integer;
    }
    const int b = model.a.start[j], e = model.a.start[j + 1];
    if (model.cost[j] != 0.0 || b == e) rec.push_back(data({}, cname[j], obj, num(model.cost[j])));
    for (int k = b; k < e; ++k)
      rec.push_back(data({}, cname[j], rname[model.a.index[k]], num(model.a.value[k])));
  }
  if (in_int) rec.push_back(data({}, fmt::format("MARKER{:02}", marker % 100), "'MARKER'", {}, "'INTEND'"));

  header("RHS");
  if (model.offset != 0.0) rec.push_back(data({}, "RHS", obj, num(-model.offset)));
  for (int i = 0; i < m; ++i)
    if (type[i] != 'N' && rhs[i] != 0.0) rec.push_back(data({}, "RHS", rname[i], num(rhs[i])));

  bool any_range = false;
  for (int i = 0; i < m; ++i) any_range = any_range || range[i] != 0.0;
  if (any_range) {
    header("RANGES");
    for (int i = 0; i < m; ++i)
      if (range[i] != 0.0) rec.push_back(data({}, "RNG", rname[i], num(range[i])));
  }

  std::vector<Record> bounds;
  auto bound = [&](const char* t, int j, std::string v = {}) {
    bounds.push_back(data(t, "BND", cname[j], std::move(v)));
  };
  for (int j = 0; j < n; ++j) {
    const double lo = model.col_lower[j], up = model.col_upper[j];
    const bool integer = model.is_integer[j] != 0;
    const std::size_t before = bounds.size();
    if (lo == up) {
      bound("FX", j, num(lo));
    } else if (lo == -kInf && up == kInf) {
      bound("FR", j);
    } else {
      if (lo == -kInf) bound("MI", j);
      else if (lo != 0.0 || (up < 0.0)) bound("LO", j, num(lo));
      if (up != kInf) bound("UP", j, num(up));
    }
    // An integer column needs a bound entry, else readers take it as binary.
    if (integer && bounds.size() == before) bound("PL", j);
  }
  if (!bounds.empty()) {
    header("BOUNDS");
    for (auto& r : bounds) rec.push_back(std::move(r));
  }
  header("ENDATA");

  // Format.
  bool fixed = options.format == MpsFormat::kFixed;
  if (options.format == MpsFormat::kAutomatic) {
    fixed = fixedName(obj);
    for (const auto& r : rec) {
      if (!fixed) break;
      if (!r.raw.empty()) continue;
      for (std::size_t k = 0; k < 6 && fixed; ++k) {
        if (r.f[k].size() > kFieldWidth[k]) fixed = false;
        if ((k == 1 || k == 2 || k == 4) && !r.f[k].empty() && !fixedName(r.f[k])) fixed = false;
      }
    }
  }
  if (fixed) {
    for (const auto& r : rec) {
      if (!r.raw.empty()) continue;
      for (std::size_t k = 0; k < 6; ++k) {
        const bool bad = r.f[k].size() > kFieldWidth[k] ||
                         ((k == 1 || k == 2 || k == 4) && !r.f[k].empty() && !fixedName(r.f[k]));
        if (bad) throw ModelError(fmt::format("writeMps: '{}' does not fit the fixed MPS format", r.f[k]));
      }
    }
  } else {
    if (!freeName(obj)) throw ModelError(fmt::format("writeMps: objective name '{}' has blanks", obj));
    for (const auto& s : rname)
      if (!freeName(s)) throw ModelError(fmt::format("writeMps: row name '{}' cannot be written in free MPS", s));
    for (const auto& s : cname)
      if (!freeName(s)) throw ModelError(fmt::format("writeMps: column name '{}' cannot be written in free MPS", s));
  }

  std::string out;
  out.reserve(rec.size() * 40);
  out += "* written by duet (";
  out += fixed ? "fixed" : "free";
  out += " MPS)\n";
  out += fixed ? fmt::format("NAME          {}\n", model.name) : fmt::format("NAME {}\n", model.name);
  if (model.sense == ObjSense::kMaximize) out += "OBJSENSE\n    MAX\n";
  for (const auto& r : rec) {
    if (!r.raw.empty()) {
      out += r.raw;
      out += '\n';
      continue;
    }
    if (fixed) {
      std::string l;
      for (std::size_t k = 0; k < 6; ++k) {
        if (r.f[k].empty()) continue;
        if (l.size() < kFieldStart[k]) l.resize(kFieldStart[k], ' ');
        l += r.f[k];
      }
      out += l;
    } else {
      out += ' ';
      for (std::size_t k = 0; k < 6; ++k) {
        if (r.f[k].empty()) continue;
        out += ' ';
        out += r.f[k];
      }
    }
    out += '\n';
  }
  return out;
}

void writeMps(const LpModel& model, const std::filesystem::path& file, const MpsWriteOptions& options) {
  const std::string text = writeMpsString(model, options);
  std::ofstream out(file, std::ios::binary);
  if (!out) throw duet::InputError(fmt::format("{}: cannot open file for writing", file.string()));
  out << text;
  if (!out) throw duet::InputError(fmt::format("{}: write failed", file.string()));
}

}  // namespace duet::milp
