// duet — TSPLIB 95 reader (G. Reinelt, "TSPLIB 95", Universitaet Heidelberg).
//
// Reads `.tsp` (TYPE: TSP) and `.atsp` (TYPE: ATSP) files into a dense
// CostMatrix, and `.opt.tour` files (TYPE: TOUR) into a 0-based Tour.
//
// Supported EDGE_WEIGHT_TYPE values and their exact TSPLIB distance functions
// (nodes i, j with coordinates (x, y); nint(v) = (int)(v + 0.5)):
//   EUC_2D   d = nint(sqrt(dx^2 + dy^2))
//   CEIL_2D  d = ceil(sqrt(dx^2 + dy^2))
//   ATT      r = sqrt((dx^2 + dy^2) / 10), t = nint(r), d = t + 1 if t < r else t
//   GEO      x = latitude, y = longitude in DDD.MM (degrees.minutes);
//            deg = (int)v (truncation, not the nint the PDF prints),
//            rad = PI * (deg + 5 (v - deg) / 3) / 180 with PI = 3.141592,
//            q1 = cos(lon_i - lon_j), q2 = cos(lat_i - lat_j), q3 = cos(lat_i + lat_j),
//            d = (int)(RRR * acos(0.5 ((1 + q1) q2 - (1 - q1) q3)) + 1) with RRR = 6378.388
//   EXPLICIT with EDGE_WEIGHT_FORMAT FULL_MATRIX, UPPER_ROW, LOWER_ROW,
//            UPPER_DIAG_ROW, LOWER_DIAG_ROW, UPPER_COL, LOWER_COL,
//            UPPER_DIAG_COL, LOWER_DIAG_COL (the triangular ones are symmetric).
// The diagonal of the file is ignored and stored as 0. Numbers are read as one
// stream of tokens across lines (rows wrap over text lines). DISPLAY_DATA_SECTION
// and FIXED_EDGES_SECTION are skipped; keywords are matched with or without
// blanks around ':'. Reading costs O(n^2) time and memory.
//
// Errors (unreadable file, unknown keyword values, missing or malformed numbers,
// wrong counts, duplicate / missing tour nodes) throw ParseError with the message
// "<file>:<line>: <what> '<token>'".
#pragma once

#include <array>
#include <istream>
#include <string>
#include <vector>

#include "duet/milp/tsp/cost_matrix.h"

namespace duet::milp::tsp {

struct TsplibProblem {
  std::string name;
  std::string type;  ///< "TSP" or "ATSP"
  std::string comment;
  int dimension = 0;
  std::string edge_weight_type;               ///< e.g. "EUC_2D", "EXPLICIT"
  std::string edge_weight_format;             ///< e.g. "FULL_MATRIX"; empty or "FUNCTION" for coordinates
  std::vector<std::array<double, 2>> coords;  ///< NODE_COORD_SECTION, 0-based; empty for EXPLICIT
  CostMatrix cost;                            ///< dimension x dimension, diagonal 0

  [[nodiscard]] bool symmetric() const { return type == "TSP"; }
};

/// Largest DIMENSION the readers accept: the cost matrix is dense (n^2 doubles, 2 GiB at
/// this size), so a larger one is refused with a ParseError before anything is allocated.
inline constexpr int kMaxTsplibDimension = 16384;

/// Reads a .tsp / .atsp file. `source_name` is used in error messages. The input is read
/// line by line (lines of more than 16 MiB are refused), so memory stays bounded by the
/// instance, not by the file.
[[nodiscard]] TsplibProblem readTsplib(const std::string& path);
[[nodiscard]] TsplibProblem parseTsplib(std::istream& in, const std::string& source_name);

/// Reads a TSPLIB tour file (TOUR_SECTION of 1-based ids ended by -1 or EOF);
/// returns 0-based node ids. When `expected_dimension` > 0 the tour must have
/// that many nodes. Checks that the tour is a permutation of 0..n-1.
[[nodiscard]] Tour readTsplibTour(const std::string& path, int expected_dimension = 0);
[[nodiscard]] Tour parseTsplibTour(std::istream& in, const std::string& source_name,
                                   int expected_dimension = 0);

/// TSPLIB distance functions (exposed for tests); coordinates as in the file.
[[nodiscard]] double tsplibEuc2d(std::array<double, 2> a, std::array<double, 2> b);
[[nodiscard]] double tsplibCeil2d(std::array<double, 2> a, std::array<double, 2> b);
[[nodiscard]] double tsplibAtt(std::array<double, 2> a, std::array<double, 2> b);
[[nodiscard]] double tsplibGeo(std::array<double, 2> a, std::array<double, 2> b);

}  // namespace duet::milp::tsp
