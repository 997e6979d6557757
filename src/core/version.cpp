#include "core/version.hpp"

namespace subgrade {

// SUBGRADE_VERSION is defined for this file only (src/core/CMakeLists.txt), so that a new version
// recompiles one file.
const char* version() { return SUBGRADE_VERSION; }

}  // namespace subgrade
