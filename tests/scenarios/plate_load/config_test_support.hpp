#pragma once
// What the config tests share: temporary config files and the problems a load reports.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios::test {

namespace fs = std::filesystem;
namespace sc = subgrade::scenarios;

// One file per test name, so that tests run in parallel by ctest do not share files.
inline fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("subgrade_plate_load_config_test_" + name + ".toml");
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The problems of loading `text` as a config file (empty: it loaded).
inline std::vector<std::string> loadProblems(const std::string& name, const std::string& text) {
  try {
    sc::loadPlateLoadConfig(writeTemp(name, text));
  } catch (const subgrade::InputError& e) {
    return e.problems();
  }
  return {};
}

inline bool anyContains(const std::vector<std::string>& problems, const std::string& part) {
  for (const auto& p : problems) {
    if (p.find(part) != std::string::npos) return true;
  }
  return false;
}

inline std::string joined(const std::vector<std::string>& problems) {
  std::string s;
  for (const auto& p : problems) s += p + "\n";
  return s;
}

}  // namespace subgrade::scenarios::test
