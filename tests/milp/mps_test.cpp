#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/shared_data.h"
#include "duet/milp/errors.h"
#include "duet/milp/mps.h"

using namespace duet::milp;

namespace {

// Exact comparison of every array of two models.
void requireSameModel(const LpModel& a, const LpModel& b) {
  CHECK(a.name == b.name);
  CHECK(a.sense == b.sense);
  CHECK(a.offset == b.offset);
  CHECK(a.objective_name == b.objective_name);
  CHECK(a.cost == b.cost);
  CHECK(a.col_lower == b.col_lower);
  CHECK(a.col_upper == b.col_upper);
  CHECK(a.is_integer == b.is_integer);
  CHECK(a.col_names == b.col_names);
  CHECK(a.row_lower == b.row_lower);
  CHECK(a.row_upper == b.row_upper);
  CHECK(a.row_names == b.row_names);
  CHECK(a.a.rows == b.a.rows);
  CHECK(a.a.cols == b.a.cols);
  CHECK(a.a.start == b.a.start);
  CHECK(a.a.index == b.a.index);
  CHECK(a.a.value == b.a.value);
}

struct Manifest {
  std::string name;
  int rows = 0;
  int cols = 0;
  int integers = -1;
};

std::vector<Manifest> readManifest(const std::filesystem::path& tsv, bool with_integers) {
  std::vector<Manifest> out;
  std::ifstream in(tsv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ss(line);
    Manifest m;
    ss >> m.name >> m.rows >> m.cols;
    if (with_integers) ss >> m.integers;
    out.push_back(m);
  }
  return out;
}

LpModel parse(const std::string& text, std::vector<std::string>* warnings = nullptr,
              MpsFormat format = MpsFormat::kAutomatic) {
  MpsReadOptions o;
  o.format = format;
  if (warnings) o.on_warning = [warnings](const std::string& w) { warnings->push_back(w); };
  return readMpsString(text, o, "t.mps");
}

// A fixed-format data line with fields at columns 2, 5, 15, 25, 40, 50.
std::string fixedLine(std::vector<std::string> f) {
  const std::size_t start[] = {1, 4, 14, 24, 39, 49};
  std::string l;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k].empty()) continue;
    l.resize(start[k], ' ');
    l += f[k];
  }
  return l + "\n";
}

std::string parseError(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

void roundTripDirectory(const std::string& set, bool with_integers) {
  const std::filesystem::path dir = std::filesystem::path(DUET_DATA_DIR) / set;
  if (!duet::testing::haveSharedData(dir / "optima.tsv")) return;
  const auto manifest = readManifest(dir / "optima.tsv", with_integers);
  REQUIRE(!manifest.empty());
  for (const auto& e : manifest) {
    INFO(set << "/" << e.name);
    const LpModel m = readMps(dir / (e.name + ".mps"));
    m.validate();
    // Counts agree with the manifest (rows exclude the objective and dropped free rows).
    CHECK(m.numRows() == e.rows);
    CHECK(m.numCols() == e.cols);
    if (with_integers) {
      int ints = 0;
      for (char c : m.is_integer) ints += c != 0;
      CHECK(ints == e.integers);
    }
    const std::string text = writeMpsString(m);
    const LpModel back = readMpsString(text, {}, e.name + " (written)");
    requireSameModel(m, back);
    // The free writer too, wherever names allow it.
    bool blank_names = false;
    for (const auto& s : m.row_names) blank_names = blank_names || s.find(' ') != std::string::npos;
    for (const auto& s : m.col_names) blank_names = blank_names || s.find(' ') != std::string::npos;
    if (!blank_names) {
      const LpModel back_free = readMpsString(writeMpsString(m, {.format = MpsFormat::kFree}), {}, e.name);
      requireSameModel(m, back_free);
    }
  }
}

}  // namespace

TEST_CASE("MPS: read -> write -> read reproduces every Netlib model", "[milp][mps][data]") {
  roundTripDirectory("netlib", false);
}

TEST_CASE("MPS: read -> write -> read reproduces every MIPLIB model", "[milp][mps][data]") {
  roundTripDirectory("miplib", true);
}

TEST_CASE("MPS: Netlib nonzero counts agree with the netlib readme", "[milp][mps][data]") {
  const std::filesystem::path tsv = std::filesystem::path(DUET_DATA_DIR) / "netlib" / "optima_sources.tsv";
  if (!duet::testing::haveSharedData(tsv)) return;
  std::ifstream in(tsv);
  std::string line;
  std::getline(in, line);
  int checked = 0;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string name, netlib_name;
    long rows = 0, cols = 0, readme_nnz = 0;
    ss >> name >> netlib_name >> rows >> cols >> readme_nnz;
    INFO(name);
    const LpModel m = readMps(tsv.parent_path() / (name + ".mps"));
    long nnz = m.a.nonzeros();
    for (double c : m.cost) nnz += c != 0.0;
    // standgub has one explicit zero entry (column Z.....99, row 'ENDX'), which is not stored.
    CHECK(nnz + (name == "standgub" ? 1 : 0) == readme_nnz);
    ++checked;
  }
  CHECK(checked == 88);
}

TEST_CASE("MPS: Netlib pitfalls (forplan blanks, e226 objective RHS, dsbmip free rows)",
          "[milp][mps][data]") {
  const std::filesystem::path dir = std::filesystem::path(DUET_DATA_DIR);
  if (!duet::testing::haveSharedData(dir / "netlib" / "forplan.mps")) return;
  const LpModel forplan = readMps(dir / "netlib" / "forplan.mps");
  CHECK(std::find(forplan.row_names.begin(), forplan.row_names.end(), "DEDO3 1R") != forplan.row_names.end());
  CHECK(forplan.objective_name == "OB1PNW20");
  CHECK_THROWS_AS(readMps(dir / "netlib" / "forplan.mps", {.format = MpsFormat::kFree}), ParseError);

  const LpModel e226 = readMps(dir / "netlib" / "e226.mps");
  CHECK(e226.offset == 7.113);  // RHS -7.113 on the objective row

  std::vector<std::string> warnings;
  const LpModel dsbmip = readMps(dir / "miplib" / "dsbmip.mps",
                                 {.on_warning = [&](const std::string& w) { warnings.push_back(w); }});
  CHECK(!warnings.empty());
  const LpModel kept = readMps(dir / "miplib" / "dsbmip.mps", {.keep_free_rows = true});
  CHECK(kept.numRows() == dsbmip.numRows() + 672);
}

TEST_CASE("MPS: sections, row types, ranges and objective constant", "[milp][mps]") {
  const std::string text =
      "* comment\n"
      "NAME          TESTLP\n"
      "ROWS\n"
      " N  COST\n"
      " L  LIM1\n"
      " G  LIM2\n"
      " E  MYEQN\n"
      " E  EQ2\n"
      " E  EQ3\n"
      " L  LR\n"
      " G  GR\n"
      "COLUMNS\n"
      "    X1        COST         1.0   LIM1         1.0\n"
      "    X1        LIM2         1.0\n"
      "    X2        COST         2.0   LIM1         1.0\n"
      "    X2        MYEQN       -1.0   EQ2          1.0\n"
      "    X3        EQ3          1.0   LR           1.0\n"
      "    X3        GR           1.0   COST         0.0\n"
      "RHS\n"
      "    RHS       COST        -2.5   LIM1         4.0\n"
      "    RHS       LIM2         1.0   MYEQN        7.0\n"
      "    RHS       EQ2          3.0   EQ3          5.0\n"
      "    RHS       LR           6.0   GR           6.0\n"
      "RANGES\n"
      "    RNG       MYEQN        2.0   EQ2         -2.0\n"
      "    RNG       LR          -1.5   GR          -1.5\n"
      "    RNG       EQ3          0.0\n"
      "ENDATA\n"
      "this text is not read\n";
  const LpModel m = parse(text);
  REQUIRE(m.numRows() == 7);
  REQUIRE(m.numCols() == 3);
  CHECK(m.name == "TESTLP");
  CHECK(m.objective_name == "COST");
  CHECK(m.offset == 2.5);
  CHECK(m.cost == std::vector<double>{1.0, 2.0, 0.0});
  CHECK(m.row_lower == std::vector<double>{-kInf, 1.0, 7.0, 1.0, 5.0, 4.5, 6.0});
  CHECK(m.row_upper == std::vector<double>{4.0, kInf, 9.0, 3.0, 5.0, 6.0, 7.5});
  CHECK(m.a.start == std::vector<int>{0, 2, 5, 8});
  CHECK(m.a.index == std::vector<int>{0, 1, 0, 2, 3, 4, 5, 6});
  CHECK(m.a.value == std::vector<double>{1, 1, 1, -1, 1, 1, 1, 1});
  // The same model in free format with blank set names.
  const std::string free_text =
      "NAME TESTLP\n"
      "ROWS\n N COST\n L LIM1\n G LIM2\n E MYEQN\n E EQ2\n E EQ3\n L LR\n G GR\n"
      "COLUMNS\n X1 COST 1.0 LIM1 1.0\n X1 LIM2 1.0\n X2 COST 2 LIM1 1\n X2 MYEQN -1 EQ2 1\n"
      " X3 EQ3 1 LR 1\n X3 GR 1 COST 0\n"
      "RHS\n COST -2.5 LIM1 4\n LIM2 1 MYEQN 7\n EQ2 3 EQ3 5\n LR 6 GR 6\n"
      "RANGES\n MYEQN 2 EQ2 -2\n LR -1.5 GR -1.5\n EQ3 0\n"
      "ENDATA\n";
  requireSameModel(m, parse(free_text));
}

TEST_CASE("MPS: bound types", "[milp][mps]") {
  const std::string text =
      "NAME B\n"
      "ROWS\n N obj\n L c\n"
      "COLUMNS\n"
      " up c 1\n lo c 1\n fx c 1\n fr c 1\n mi c 1\n pl c 1\n bv c 1\n li c 1\n ui c 1\n neg c 1\n negl c 1\n"
      " MARKER 'MARKER' 'INTORG'\n"
      " i1 c 1\n i2 c 1\n i3 c 1\n"
      " MARKER 'MARKER' 'INTEND'\n"
      " plain c 1\n"
      "RHS\n RHS c 10\n"
      "BOUNDS\n"
      " UP BND up 4\n LO BND lo -3\n FX BND fx 2.5\n FR BND fr\n MI BND mi\n PL BND pl\n"
      " BV BND bv\n LI BND li 2\n UI BND ui 7\n UP BND neg -2\n LO BND negl 0\n UP BND negl 5\n"
      " LO BND i2 3\n PL BND i3\n"
      "ENDATA\n";
  std::vector<std::string> warnings;
  const LpModel m = parse(text, &warnings);
  REQUIRE(m.numCols() == 15);
  const std::vector<double> lo{0, -3, 2.5, -kInf, -kInf, 0, 0, 2, 0, -kInf, 0, 0, 3, 0, 0};
  const std::vector<double> up{4, kInf, 2.5, kInf, kInf, kInf, 1, kInf, 7, -2, 5, 1, kInf, kInf, kInf};
  CHECK(m.col_lower == lo);
  CHECK(m.col_upper == up);
  CHECK(m.is_integer == std::vector<char>{0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0});
  // One warning: the negative UP bound that moved the lower bound to -inf.
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("neg") != std::string::npos);
  CHECK(warnings[0].find("t.mps:") == 0);
  // Round trip keeps the integer [0, +inf] columns (written with PL).
  requireSameModel(m, parse(writeMpsString(m)));
  // Blank BOUNDS set names in free format.
  const std::string blank_sets =
      "NAME\nROWS\n N obj\n L c\nCOLUMNS\n x c 1\n y c 1\nRHS\n c 1\nBOUNDS\n UP x 4\n FR y\nENDATA\n";
  const LpModel b = parse(blank_sets);
  CHECK(b.col_upper == std::vector<double>{4, kInf});
  CHECK(b.col_lower == std::vector<double>{0, -kInf});
  CHECK(b.row_upper == std::vector<double>{1});
}

TEST_CASE("MPS: objective sense forms and extra free rows", "[milp][mps]") {
  const std::string body =
      "ROWS\n N obj\n N other\n G c\nCOLUMNS\n x obj 1 other 5\n x c 1\nRHS\n RHS c 1\nENDATA\n";
  CHECK(parse("NAME s\n" + body).sense == ObjSense::kMinimize);
  CHECK(parse("NAME s\nOBJSENSE MAX\n" + body).sense == ObjSense::kMaximize);
  CHECK(parse("NAME s\nOBJSENSE\n    MAXIMIZE\n" + body).sense == ObjSense::kMaximize);
  CHECK(parse("NAME s\nOBJSENSE\n    MIN\n" + body).sense == ObjSense::kMinimize);
  std::vector<std::string> warnings;
  const LpModel m = parse("NAME s\nOBJSENSE\n MAX\n" + body, &warnings);
  CHECK(m.numRows() == 1);
  CHECK(m.cost == std::vector<double>{1});
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("other") != std::string::npos);
  requireSameModel(m, parse(writeMpsString(m)));
  const LpModel named = parse("NAME s\nOBJNAME other\n" + body);
  CHECK(named.objective_name == "other");
  CHECK(named.cost == std::vector<double>{5});
}

TEST_CASE("MPS: fixed format with blanks in names", "[milp][mps]") {
  const std::string text =
      "NAME          BLANKS\nROWS\n" + fixedLine({"N", "OBJ"}) + fixedLine({"L", "ROW 1"}) +
      fixedLine({"G", "ROW 2"}) + "COLUMNS\n" + fixedLine({"", "X 1", "OBJ", "1.0", "ROW 1", "2.0"}) +
      fixedLine({"", "X 2", "ROW 2", "3.0"}) + "RHS\n" + fixedLine({"", "", "ROW 1", "4.0"}) + "BOUNDS\n" +
      fixedLine({"UP", "", "X 2", "5.0"}) + "ENDATA\n";
  const LpModel m = parse(text);
  CHECK(m.row_names == std::vector<std::string>{"ROW 1", "ROW 2"});
  CHECK(m.col_names == std::vector<std::string>{"X 1", "X 2"});
  CHECK(m.row_upper[0] == 4.0);
  CHECK(m.col_upper == std::vector<double>{kInf, 5.0});
  const std::string written = writeMpsString(m);
  requireSameModel(m, parse(written));
  CHECK_THROWS_AS(writeMpsString(m, {.format = MpsFormat::kFree}), ModelError);
}

TEST_CASE("MPS: writer round-trips awkward numbers and ranges exactly", "[milp][mps]") {
  LpModel m;
  m.name = "awkward";
  m.offset = 0.1 + 0.2;
  m.row_lower = {0.1, -1e-300, 1.0 / 3.0};
  m.row_upper = {0.3, 5e-324, 2.0 / 3.0};
  m.a.rows = 3;
  const int rows[] = {0, 1, 2};
  const double vals[] = {1.0 / 7.0, -2.0 / 9.0, 123456789.123456789};
  m.addColumn(0.1, -0.7, 1e10 + 0.5, rows, vals, "a_very_long_column_name");
  m.addColumn(0.0, 0.0, kInf, {}, {}, "empty", true);
  m.sense = ObjSense::kMaximize;
  const LpModel back = parse(writeMpsString(m));
  CHECK(back.name == m.name);
  CHECK(back.offset == m.offset);
  CHECK(back.row_lower == m.row_lower);
  CHECK(back.row_upper == m.row_upper);
  CHECK(back.a.value == m.a.value);
  CHECK(back.cost == m.cost);
  CHECK(back.col_lower == m.col_lower);
  CHECK(back.col_upper == m.col_upper);
  CHECK(back.is_integer == m.is_integer);
  CHECK(back.sense == ObjSense::kMaximize);
}

TEST_CASE("MPS: errors name the file, line and token", "[milp][mps]") {
  const std::string head = "NAME e\nROWS\n N obj\n L c\nCOLUMNS\n x c 1\n";
  auto err = [&](const std::string& tail) { return parseError(head + tail); };
  CHECK_THAT(err("RHS\n RHS nope 1\nENDATA\n"), Catch::Contains("t.mps:8:") && Catch::Contains("'nope'"));
  CHECK_THAT(err("BOUNDS\n SC BND x 1\nENDATA\n"), Catch::Contains("t.mps:8:") && Catch::Contains("SC"));
  CHECK_THAT(err("BOUNDS\n XX BND x 1\nENDATA\n"),
             Catch::Contains("unknown bound type") && Catch::Contains("'XX'"));
  CHECK_THAT(err("BOUNDS\n UP BND y 1\nENDATA\n"),
             Catch::Contains("unknown column") && Catch::Contains("'y'"));
  CHECK_THAT(err("BOUNDS\n UP BND x 1.5.2\nENDATA\n"),
             Catch::Contains("t.mps:8:") && Catch::Contains("'1.5.2'"));
  CHECK_THAT(err("RHS\n RHS c 1\n"), Catch::Contains("missing ENDATA"));
  CHECK_THAT(err(" y c 1\n x obj 1\nENDATA\n"), Catch::Contains("t.mps:8:") && Catch::Contains("'x'"));
  CHECK_THAT(err(" y c 1 c 2\nENDATA\n"), Catch::Contains("twice"));
  CHECK_THAT(err("QUADOBJ\n x x 1\nENDATA\n"), Catch::Contains("not supported"));
  CHECK_THAT(parseError("NAME e\nROWS\n X c\nENDATA\n"),
             Catch::Contains("t.mps:3:") && Catch::Contains("'X'"));
  CHECK_THAT(parseError("NAME e\nROWS\n N obj\n L c\n L c\nENDATA\n"), Catch::Contains("duplicate row"));
  CHECK_THROWS_AS(readMps("/nonexistent/file.mps"), ParseError);
}
