#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>

#include "../support/shared_data.h"
#include "duet/milp/errors.h"
#include "duet/milp/tsp/tsplib.h"

using namespace duet::milp;
using namespace duet::milp::tsp;
namespace fs = std::filesystem;

namespace {

const fs::path kData = DUET_DATA_DIR;

/// name -> (nodes, optimum) from an optima.tsv; empty when the data is absent.
std::map<std::string, std::pair<int, double>> readOptima(const fs::path& file) {
  std::map<std::string, std::pair<int, double>> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string name;
    int nodes = 0;
    double opt = 0;
    if (ls >> name >> nodes >> opt) out[name] = {nodes, opt};
  }
  return out;
}

bool haveData(const fs::path& dir) { return duet::testing::haveSharedData(dir / "optima.tsv"); }

TsplibProblem parseString(const std::string& text) {
  std::istringstream in(text);
  return parseTsplib(in, "mem.tsp");
}

std::string parseError(const std::string& text) {
  try {
    (void)parseString(text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("TSPLIB: every .opt.tour has the published optimum", "[milp][tsp][tsplib]") {
  const fs::path dir = kData / "tsplib-tsp";
  if (!haveData(dir)) return;
  const auto optima = readOptima(dir / "optima.tsv");
  int tours = 0;
  for (const auto& [name, info] : optima) {
    const fs::path tour_file = dir / (name + ".opt.tour");
    if (!fs::exists(tour_file)) continue;
    const TsplibProblem p = readTsplib((dir / (name + ".tsp")).string());
    const Tour t = readTsplibTour(tour_file.string(), p.dimension);
    INFO(name);
    CHECK(isHamiltonianCycle(p.dimension, t));
    CHECK(tourLength(p.cost, t) == info.second);
    ++tours;
  }
  CHECK(tours == 21);
}

TEST_CASE("TSPLIB: canonical tours of pcb442 and dantzig42", "[milp][tsp][tsplib]") {
  const fs::path dir = kData / "tsplib-tsp";
  if (!haveData(dir)) return;
  for (const auto& [name, length] :
       {std::pair<std::string, double>{"pcb442", 221440.0}, {"dantzig42", 699.0}}) {
    const TsplibProblem p = readTsplib((dir / (name + ".tsp")).string());
    Tour t(static_cast<std::size_t>(p.dimension));
    std::iota(t.begin(), t.end(), 0);
    INFO(name);
    CHECK(tourLength(p.cost, t) == length);
  }
}

TEST_CASE("TSPLIB: all ATSP and TSP files parse with their dimension", "[milp][tsp][tsplib]") {
  for (const auto& [sub, ext, type, count] :
       {std::tuple<std::string, std::string, std::string, int>{"tsplib-atsp", ".atsp", "ATSP", 19},
        {"tsplib-tsp", ".tsp", "TSP", 32}}) {
    const fs::path dir = kData / sub;
    if (!haveData(dir)) return;
    const auto optima = readOptima(dir / "optima.tsv");
    CHECK(static_cast<int>(optima.size()) == count);
    for (const auto& [name, info] : optima) {
      INFO(name);
      const TsplibProblem p = readTsplib((dir / (name + ext)).string());
      CHECK(p.type == type);
      CHECK(p.dimension == info.first);
      CHECK(p.cost.size() == info.first);
      CHECK(p.name.starts_with(name));  // ulysses16 says "ulysses16.tsp"
      for (int i = 0; i < p.dimension; ++i) CHECK(p.cost(i, i) == 0.0);
      if (type == "TSP") CHECK(p.cost.isSymmetric());
    }
  }
  // Spot values: br17 row 0 starts 9999(diag) 3 5 48; ftv33 has 34 nodes.
  if (!duet::testing::haveSharedData(kData / "tsplib-atsp" / "br17.atsp")) return;
  const TsplibProblem br17 = readTsplib((kData / "tsplib-atsp" / "br17.atsp").string());
  CHECK(br17.cost(0, 1) == 3.0);
  CHECK(br17.cost(0, 2) == 5.0);
  CHECK(br17.cost(0, 3) == 48.0);
}

TEST_CASE("TSPLIB: explicit formats agree on one symmetric matrix", "[milp][tsp][tsplib]") {
  // 4 nodes, w(i,j) = 10*min + max for i != j: 0-1:1, 0-2:2, 0-3:3, 1-2:12, 1-3:13, 2-3:23.
  const std::string head = "NAME: t\nTYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n";
  const std::map<std::string, std::string> bodies = {
      {"FULL_MATRIX", "0 1 2 3\n1 0 12 13\n2 12 0 23\n3 13 23 0"},
      {"UPPER_ROW", "1 2 3 12 13 23"},
      {"LOWER_ROW", "1\n2 12\n3 13 23"},
      {"UPPER_DIAG_ROW", "0 1 2 3 0 12 13 0 23 0"},
      {"LOWER_DIAG_ROW", "0 1 0 2 12 0 3 13 23 0"},
      {"UPPER_COL", "1 2 12 3 13 23"},
      {"LOWER_COL", "1 2 3 12 13 23"},
      {"UPPER_DIAG_COL", "0 1 0 2 12 0 3 13 23 0"},
      {"LOWER_DIAG_COL", "0 1 2 3 0 12 13 0 23 0"},
  };
  for (const auto& [format, body] : bodies) {
    INFO(format);
    const TsplibProblem p =
        parseString(head + "EDGE_WEIGHT_FORMAT : " + format + "\nEDGE_WEIGHT_SECTION\n" + body + "\nEOF\n");
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j) CHECK(p.cost(i, j) == 10.0 * std::min(i, j) + std::max(i, j));
  }
}

TEST_CASE("TSPLIB: distance functions", "[milp][tsp][tsplib]") {
  CHECK(tsplibEuc2d({0, 0}, {3, 4}) == 5.0);
  CHECK(tsplibEuc2d({0, 0}, {1, 1}) == 1.0);    // 1.414 -> 1
  CHECK(tsplibEuc2d({0, 0}, {1.5, 1}) == 2.0);  // 1.803 -> 2
  CHECK(tsplibCeil2d({0, 0}, {1, 1}) == 2.0);
  CHECK(tsplibCeil2d({0, 0}, {3, 4}) == 5.0);
  // ATT: r = sqrt(100/10) = 3.162, nint = 3 < r -> 4; r = sqrt(90/10) = 3 exactly -> 3.
  CHECK(tsplibAtt({0, 0}, {10, 0}) == 4.0);
  CHECK(tsplibAtt({0, 0}, {9, 3}) == 3.0);
  // GEO: one degree of longitude on the equator: RRR * (pi/180) = 111.32 -> (int)(111.32 + 1) = 112.
  CHECK(tsplibGeo({0, 0}, {0, 1}) == 112.0);
  // 0.30 means 30 minutes: half a degree, 55.66 -> 56.
  CHECK(tsplibGeo({0, 0}, {0, 0.30}) == 56.0);
}

TEST_CASE("TSPLIB: display data, coordinates in any order and odd spacing", "[milp][tsp][tsplib]") {
  const TsplibProblem p = parseString(
      "NAME : sq\nTYPE : TSP\nCOMMENT : a square\nDIMENSION :4\nEDGE_WEIGHT_TYPE:EUC_2D\n"
      "NODE_COORD_SECTION\n 3 10 10\n1 0 0 2\n10 0\n4 0 10\nDISPLAY_DATA_SECTION\n1 0 0\n2 1 1\n3 2 2\n4 3 "
      "3\nEOF\n");
  CHECK(p.dimension == 4);
  CHECK(p.comment == "a square");
  CHECK(p.cost(0, 1) == 10.0);
  CHECK(p.cost(0, 2) == 14.0);
  CHECK(p.cost(2, 3) == 10.0);
  const Tour t{0, 1, 2, 3};
  CHECK(tourLength(p.cost, t) == 40.0);
}

TEST_CASE("TSPLIB: errors name file, line and token", "[milp][tsp][tsplib]") {
  const std::string head =
      "NAME: t\nTYPE: ATSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n";
  CHECK(parseError(head + "EDGE_WEIGHT_SECTION\n0 1 2\n3 x 5\n6 7 8\nEOF\n") ==
        "mem.tsp:8: expected edge weight, got 'x'");
  CHECK(parseError(head + "EDGE_WEIGHT_SECTION\n0 1 2\n3 4 5\n6 7\n") ==
        "mem.tsp:9: unexpected end of file, expected edge weight 'EOF'");
  CHECK(parseError(head + "EDGE_WEIGHT_SECTION\n0 1 2\n3 4 5\n6 7 8\n9\nEOF\n") ==
        "mem.tsp:10: unknown keyword '9'");
  CHECK(parseError("NAME: t\nTYPE: ATSP\nDIMENSION: -3\n") ==
        "mem.tsp:3: DIMENSION must be a positive integer, got '-3'");
  CHECK(parseError("NAME: t\nTYPE: CVRP\nDIMENSION: 3\n") ==
        "mem.tsp:2: TYPE must be TSP or ATSP, got 'CVRP'");
  CHECK(
      parseError(
          "NAME: t\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_3D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n") ==
      "mem.tsp:4: unsupported EDGE_WEIGHT_TYPE 'EUC_3D'");
  CHECK(
      parseError(
          "NAME: t\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n1 1 1\n") ==
      "mem.tsp:7: node id out of range 1..DIMENSION or repeated '1'");
  CHECK(parseError("NAME: t\nTYPE: TSP\nNODE_COORD_SECTION\n1 0 0\n") ==
        "mem.tsp:3: section before DIMENSION 'NODE_COORD_SECTION'");
  CHECK(
      parseError("NAME: t\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_SECTION\n1\n") ==
      "mem.tsp:5: EDGE_WEIGHT_SECTION needs a supported EDGE_WEIGHT_FORMAT before it, got '(none)'");
  // A second DIMENSION after the sections it sized (found by fuzz_tsplib: the distance
  // loop read past the coordinates).
  CHECK(
      parseError("NAME: t\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 "
                 "1\nDIMENSION: 42\n") == "mem.tsp:8: DIMENSION given twice, again as '42'");
  CHECK_THROWS_AS(readTsplib("/nonexistent/x.tsp"), ParseError);

  auto tourError = [](const std::string& text) -> std::string {
    std::istringstream in(text);
    try {
      (void)parseTsplibTour(in, "mem.tour", 3);
    } catch (const ParseError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK(tourError("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n2\n-1\n") ==
        "mem.tour:6: tour node out of range 1..DIMENSION or repeated '2'");
  CHECK(tourError("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n-1\n") ==
        "mem.tour:6: tour has 2 nodes, DIMENSION is '3'");
  CHECK(tourError("TYPE: TOUR\nDIMENSION: 4\nTOUR_SECTION\n1\n2\n3\n4\n-1\n") ==
        "mem.tour:2: DIMENSION differs from the problem's 3: '4'");
  std::istringstream ok("NAME: x\nTYPE : TOUR\nDIMENSION : 3\nTOUR_SECTION\n3 1\n2\n");  // no -1, no EOF
  CHECK(parseTsplibTour(ok, "ok.tour", 3) == Tour{2, 0, 1});
}
