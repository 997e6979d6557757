#pragma once
// What the sweep tests share: the source tree's presets.
#include <filesystem>
#include <string>

#include "scenarios/sweep/sweep_table.hpp"

namespace subgrade::scenarios::sweep::test {

/// The source tree's assets/presets/NAME.toml, or empty.
inline std::filesystem::path sourcePreset(const std::string& name) {
  const auto p = std::filesystem::path(SUBGRADE_SOURCE_DIR) / "assets/presets" / (name + ".toml");
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

/// Parses a table's text with the source tree's presets.
inline SweepTable parse(const std::string& text) {
  return parseSweepTable(text, "t.table", sourcePreset);
}

}  // namespace subgrade::scenarios::sweep::test
