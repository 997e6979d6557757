// Where the module finds the shipped presets and plate mesh.
#include <cstdio>

#include "bindings.hpp"

namespace fs = std::filesystem;

namespace subgrade::python {

fs::path resolveDataFile(const fs::path& relative, const char* what) {
  if (relative.is_absolute() || fs::exists(relative)) return relative;
  const fs::path in_tree = fs::path(SUBGRADE_SOURCE_DIR) / relative;
  if (!fs::exists(in_tree)) return relative;
  (void)what;  // the CLI says on stderr which copy it used; a library stays quiet
  return in_tree;
}

}  // namespace subgrade::python
