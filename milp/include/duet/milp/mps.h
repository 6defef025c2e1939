// duet — MPS reader and writer (fixed and free format).
//
// An MPS file describes an LpModel (lp_model.h) section by section:
//
//   NAME      model name (rest of the line)
//   OBJSENSE  MIN | MINIMIZE | MAX | MAXIMIZE (same line or next line)
//   OBJNAME   name of the N row to use as the objective (free MPS extension)
//   ROWS      one row per line: type N (free), E (=), L (<=), G (>=) and name
//   COLUMNS   column, row, value [, row, value]; MARKER lines 'INTORG' and
//             'INTEND' bracket integer columns
//   RHS       [set], row, value [, row, value]
//   RANGES    [set], row, value [, row, value]
//   BOUNDS    type, [set], column [, value]
//   ENDATA    end of the model; the rest of the file is not read
//
// Reading rules (those of CLP and HiGHS where the format leaves a choice):
//  - Format: fixed fields sit in columns 2-3, 5-12, 15-22, 25-36, 40-47 and
//    50-61 (1-based); free fields are separated by blanks. `automatic` uses the
//    fixed layout when every data line fits it and some field holds an
//    embedded blank (Netlib forplan: "DEDO3 1R"); otherwise free, which reads
//    every fixed file whose names have no blanks. If the fixed reading of such
//    a file fails, the free reading is tried and the error that came later in
//    the file is reported.
//  - Rows: the first N row (or the OBJNAME row) is the objective; other N rows
//    are dropped with a warning (kept as free rows with keep_free_rows).
//    Row bounds from type and right-hand side b: E [b, b], L [-inf, b],
//    G [b, +inf]. RANGES value R: L [b-|R|, b], G [b, b+|R|],
//    E with R > 0 [b, b+R], E with R < 0 [b+R, b], E with R == 0 [b, b].
//  - An RHS on the objective row is minus the objective constant:
//    offset = -value (CLP and HiGHS; Netlib e226 reads offset 7.113).
//  - Default column bounds [0, +inf]. BOUNDS: UP u (if u < 0 and the lower
//    bound was not set, lower becomes -inf, with a warning), LO, FX, FR
//    [-inf, +inf], MI (lower -inf), PL (upper +inf), BV (integer [0, 1]),
//    LI / UI (integer, lower / upper). SC and other types are a ParseError.
//  - Integer columns from MARKER blocks that get no BOUNDS entry at all are
//    binary, bounds [0, 1]. This is the convention of CPLEX, Gurobi, GLPK and
//    HiGHS (HiGHS issues #149 and #2152 rely on it). Writers that mean
//    [0, +inf] for an integer column say so with a PL bound, as ours does.
//  - Values with |v| >= MpsReadOptions::infinity in RHS, RANGES and BOUNDS
//    are infinite (CLP's 1e30 convention).
//  - Only the first RHS, RANGES and BOUNDS set is used; lines of other sets
//    are skipped with a warning. Blank set names are allowed.
//  - Explicit zero matrix entries are not stored. A column whose entries are
//    split over non-adjacent lines, an entry given twice, an unknown row or
//    column, a malformed number or a missing ENDATA is a ParseError whose
//    message is "<file>:<line>: <what> ('<token>')".
//
// Writing: fixed format when every name is 1-8 characters without leading or
// trailing blanks and every number fits its 12-character field; free format
// otherwise (names must then be free of blanks). Numbers are written in the
// shortest form that reads back to the same double, so read -> write -> read
// reproduces the model exactly (free rows are written as extra N rows: read
// them back with keep_free_rows). Integer columns always get an explicit
// bound. Ranged rows are written as G or L rows with a RANGES value chosen so
// that both bounds read back exactly.
//
// Complexity: reading and writing are O(file size) with hashed name lookup.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "duet/milp/lp_model.h"

namespace duet::milp {

enum class MpsFormat { kAutomatic, kFixed, kFree };

struct MpsReadOptions {
  MpsFormat format = MpsFormat::kAutomatic;
  /// Receives each warning ("<file>:<line>: ..."); empty: warnings are dropped.
  std::function<void(const std::string&)> on_warning{};
  /// Keep N rows other than the objective as free rows [-inf, +inf].
  bool keep_free_rows = false;
  /// RHS / RANGES / BOUNDS values with |v| >= infinity are taken as infinite.
  double infinity = 1e30;
};

struct MpsWriteOptions {
  /// automatic: fixed when names and numbers fit the fixed fields, else free.
  MpsFormat format = MpsFormat::kAutomatic;
};

/// Largest MPS file readMps takes (the whole file is read into memory, then parsed):
/// a model with 10^6 nonzeros is about 40 MB.
inline constexpr std::uintmax_t kMaxMpsBytes = std::uintmax_t{512} << 20;

/// Reads an MPS file. Throws ParseError (file, line, token) on bad input, when the file
/// cannot be opened and when it is larger than kMaxMpsBytes.
[[nodiscard]] LpModel readMps(const std::filesystem::path& file, const MpsReadOptions& options = {});

/// Reads MPS text; `source` names it in messages.
[[nodiscard]] LpModel readMpsString(std::string_view text, const MpsReadOptions& options = {},
                                    std::string_view source = "<string>");

/// Writes `model` as MPS. Throws ModelError when the model cannot be written
/// in the requested format (duplicate names, blanks in names for free format,
/// names or numbers too long for fixed format) and duet::InputError, naming the
/// file, when the file cannot be opened or written.
void writeMps(const LpModel& model, const std::filesystem::path& file, const MpsWriteOptions& options = {});

/// The MPS text of `model`.
[[nodiscard]] std::string writeMpsString(const LpModel& model, const MpsWriteOptions& options = {});

}  // namespace duet::milp
