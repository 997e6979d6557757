#include "io/result_schema.hpp"

namespace subgrade::io {

std::string csvHeader(std::span<const std::string_view> columns) {
  std::string s;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k > 0) s += ',';
    s += columns[k];
  }
  return s;
}

std::vector<std::string> columnNames(std::span<const std::string_view> columns) {
  return {columns.begin(), columns.end()};
}

}  // namespace subgrade::io
