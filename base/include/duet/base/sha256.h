// duet — SHA-256 (FIPS 180-4), for digests that tie a solution file to its problem.
// Not for security: only to tell whether two documents are the same.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace duet {

/// The 32-byte SHA-256 digest of `data`. O(|data|).
std::array<std::uint8_t, 32> sha256(std::string_view data);
/// The digest as 64 lower-case hexadecimal digits.
std::string sha256Hex(std::string_view data);

}  // namespace duet
