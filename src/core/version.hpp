#pragma once
/// The version of subgrade (CMake's project version), as every executable prints it with --version
/// and every summary.json records it.

namespace subgrade {

/// "MAJOR.MINOR.PATCH".
const char* version();

}  // namespace subgrade
