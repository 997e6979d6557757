#include "core/data_files.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace subgrade {

namespace {

/// The configured install's data folder relative to its executables' folder, e.g.
/// "../share/subgrade": an installed executable finds its data wherever the prefix was moved.
constexpr const char* kDataDirFromBinDir = SUBGRADE_DATA_DIR_FROM_BIN_DIR;
/// The configured install prefix's data folder, for programs that are not installed next to it
/// (a consumer of the libraries).
constexpr const char* kInstallDataDir = SUBGRADE_INSTALL_DATA_DIR;
/// The source tree this library was built from (build-tree use).
constexpr const char* kSourceDir = SUBGRADE_SOURCE_DIR;

bool pathExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

/// The installed data folder next to the running executable (Linux: /proc/self/exe), or empty.
fs::path dataDirOfExecutable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return (exe.parent_path() / kDataDirFromBinDir).lexically_normal();
}

}  // namespace

std::vector<fs::path> dataSearchDirs() {
  std::vector<fs::path> dirs;
  auto add = [&dirs](const fs::path& d) {
    if (d.empty()) return;
    for (const fs::path& have : dirs)
      if (have == d) return;
    dirs.push_back(d);
  };
  if (const char* env = std::getenv("SUBGRADE_DATA_DIR"); env != nullptr && *env != '\0')
    add(fs::path(env));
  add(dataDirOfExecutable());
  add(fs::path(kInstallDataDir).lexically_normal());
  add(fs::path(kSourceDir).lexically_normal());
  return dirs;
}

DataFile locateDataFile(const fs::path& relative, std::string_view what) {
  if (pathExists(relative)) return {relative, DataFileOrigin::AsGiven};
  if (relative.is_absolute())
    throw InputError({std::string(what) + ": " + relative.string() +
                      " does not exist (an absolute path is not looked up elsewhere)"});
  std::error_code ec;
  std::string searched = "the working directory (" + fs::current_path(ec).string() + ")";
  if (!relative.empty()) {
    const char* env = std::getenv("SUBGRADE_DATA_DIR");
    const bool has_env = env != nullptr && *env != '\0';
    const fs::path exe_dir = dataDirOfExecutable();
    const fs::path source_dir = fs::path(kSourceDir).lexically_normal();
    for (const fs::path& dir : dataSearchDirs()) {
      const fs::path candidate = dir / relative;
      if (pathExists(candidate)) {
        DataFileOrigin origin = DataFileOrigin::Installed;
        if (has_env && dir == fs::path(env))
          origin = DataFileOrigin::Environment;
        else if (dir == source_dir && dir != exe_dir)
          origin = DataFileOrigin::SourceTree;
        return {candidate, origin};
      }
      searched += ", " + dir.string();
    }
    if (!has_env) searched += " ($SUBGRADE_DATA_DIR is not set)";
  }
  throw InputError(
      {std::string(what) + ": " + relative.string() + " does not exist: searched " + searched});
}

fs::path findDataFile(const fs::path& relative, std::string_view what) {
  return locateDataFile(relative, what).path;
}

}  // namespace subgrade
