#include "duet/base/version.h"

#include "duet_git_describe.h"  // DUET_GIT_DESCRIBE, regenerated at every build (cmake/GitDescribe.cmake)

namespace duet {

const char* version() noexcept { return DUET_VERSION; }
const char* buildDescription() noexcept { return DUET_GIT_DESCRIBE; }
const char* versionLine() noexcept {
  static const char* const line = "duet " DUET_VERSION " (" DUET_GIT_DESCRIBE ")";
  return line;
}

}  // namespace duet
