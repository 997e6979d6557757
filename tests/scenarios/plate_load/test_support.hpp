#pragma once
/// Helpers shared by the plate-load test files: the tiny preset, a fresh folder per test process,
/// a file's bytes.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios::testing {

/// The tiny preset with the committed plate mesh; `threads` 2 also runs the scenarios side by side.
inline PlateLoadConfig tinyConfig(int threads = 2) {
  namespace fs = std::filesystem;
  PlateLoadConfig c =
      loadPlateLoadConfig(fs::path(SUBGRADE_SOURCE_DIR) / "assets/presets/tiny.toml");
  c.plate_mesh = (fs::path(SUBGRADE_SOURCE_DIR) / "assets/plate.obj").string();
  c.threads = threads;
  return c;
}

/// An empty folder for this test: ctest runs each test in its own process, two at a time.
inline std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("subgrade_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

/// Run options writing into `dir`, without progress lines.
inline PlateLoadRunOptions quietOptions(const std::filesystem::path& dir) {
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  return opt;
}

/// The bytes of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace subgrade::scenarios::testing
