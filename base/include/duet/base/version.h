// duet — version of the library and of the build.
#pragma once

namespace duet {

/// The release version, e.g. "0.1.0" (the CMake project version).
const char* version() noexcept;
/// What built this binary: `git describe --always --dirty` of the source tree at build
/// time (e.g. "ac47695-dirty"), or "unknown" outside a git checkout.
const char* buildDescription() noexcept;
/// "duet 0.1.0 (ac47695)": what solution files and benchmark rows record.
const char* versionLine() noexcept;

}  // namespace duet
