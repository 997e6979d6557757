#pragma once
/// The data files the executables read (presets, the plate mesh): found in the working directory,
/// in $SUBGRADE_DATA_DIR, in the installed share/subgrade, or in the source tree of a build.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace subgrade {

/// Where findDataFile found a file.
enum class DataFileOrigin {
  AsGiven,      ///< the path exists as given (absolute, or relative to the working directory)
  Environment,  ///< under $SUBGRADE_DATA_DIR
  Installed,    ///< under the installed share/subgrade (next to the executable, or the prefix)
  SourceTree,   ///< under the source tree this library was built from (build-tree use)
};

/// A data file found, and where.
struct DataFile {
  std::filesystem::path path;                       ///< the file to open [path]
  DataFileOrigin origin = DataFileOrigin::AsGiven;  ///< which place held it
};

/// The folders findDataFile searches after the working directory, in order: $SUBGRADE_DATA_DIR
/// (when set), share/subgrade relative to the running executable, the configured install prefix's
/// share/subgrade, the source tree. Each holds the data as the source tree does (assets/...).
std::vector<std::filesystem::path> dataSearchDirs();

/// As findDataFile, also saying where the file was found.
DataFile locateDataFile(const std::filesystem::path& relative, std::string_view what);

/// A data file by its path relative to the data root, e.g. "assets/presets/quick.toml" or a
/// preset's plate.mesh [path]: the path itself when it exists (absolute, or relative to the
/// working directory), else the first dataSearchDirs() entry holding it. Throws InputError naming
/// `what`, the path and every place searched when none does.
std::filesystem::path findDataFile(const std::filesystem::path& relative, std::string_view what);

}  // namespace subgrade
