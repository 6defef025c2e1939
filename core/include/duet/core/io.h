// duet — reading and writing duet.problem/1 and duet.solution/1 files (JSON).
// The formats are specified in docs/problem-format.md and docs/duet.schema.json.
//
// Readers validate completely and throw InputError naming the file, the JSON pointer
// of the offending field and its value: malformed JSON (line, column), unknown
// format version, missing / extra / mistyped fields, non-finite numbers, negative
// radii, duplicate names, an object footprint not inside the table, two objects
// whose start or goal footprints overlap (the instance would not be monotone), and an
// object that no arm reaches; in the Kuka domain also joint angles outside the iiwa
// limits, cuboid extents that are not positive and objects below the table top.
// Whether an object's footprint meets an obstacle (a polygon or a block), and whether
// a Kuka arm's home is consistent with its kinematics, are geometric questions
// answered by duet_scene (scene/problem_validation.h), which core does not depend on;
// duet::scene::readProblemFile runs both and is the reader programs use.
//
// Solution waypoints are [t, x, y] in the picker domain and [t, q1, ..., q7] (joint
// angles, radians) in the Kuka domain.
//
// Writers produce the canonical layout (stable key order, shortest round-trip
// decimal form of every number), so equal models give byte-identical files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "duet/core/errors.h"
#include "duet/core/model.h"
#include "duet/core/solution.h"

namespace duet::core {

inline constexpr const char* kProblemFormat = "duet.problem/1";
inline constexpr const char* kSolutionFormat = "duet.solution/1";

/// Parse a problem document; `file` names it in error messages.
Problem parseProblem(std::string_view text, const std::string& file = "<problem>");
/// Read and parse a problem file (InputError also when it cannot be opened), with the
/// validation of parseProblem only: no geometric check (see the top of this file). Named
/// apart from scene::readProblemFile, the complete reader, so that a call says which
/// validation it gets.
Problem parseProblemFile(const std::filesystem::path& path);

/// Parse a solution document for `problem` (object names are resolved against it).
/// Structure and types are validated here; whether the plan is valid is the checker's
/// business (duet check), so e.g. a wrong cost or a misplaced path is accepted.
Solution parseSolution(std::string_view text, const Problem& problem, const std::string& file = "<solution>");
Solution readSolutionFile(const std::filesystem::path& path, const Problem& problem);

/// Canonical text of a problem / solution file, ending in a newline.
std::string formatProblem(const Problem& problem);
/// The canonical text of `solution`, with "problem_sha256" (problemDigest(problem)) and
/// "duet_version" (the running duet's versionLine()) after "format".
std::string formatSolution(const Solution& solution, const Problem& problem);
/// SHA-256 (hex) of formatProblem(problem): the same for every file that holds the
/// same problem, whatever its layout. Solution files record it to name their problem.
std::string problemDigest(const Problem& problem);

/// Bounds on what the readers take, so that a hostile file ends in an InputError, not in
/// exhausted memory or stack: a document of at most kMaxDocumentBytes (a 10,000-object
/// problem is about 2 MB), nested at most kMaxJsonDepth deep (the formats need 6).
inline constexpr std::uintmax_t kMaxDocumentBytes = std::uintmax_t{256} << 20;
inline constexpr int kMaxJsonDepth = 64;

/// Read a whole file (InputError naming it when it cannot be read, or when it is a
/// regular file larger than kMaxDocumentBytes).
std::string readTextFile(const std::filesystem::path& path);
/// Write `content` to `path` atomically: a temporary file in the same directory, then
/// rename. On failure nothing is left behind and InputError names the path.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

}  // namespace duet::core
