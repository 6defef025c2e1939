#include "duet/base/version.h"
namespace duet::core {
const char* version() { return duet::version(); }
}  // namespace duet::core
