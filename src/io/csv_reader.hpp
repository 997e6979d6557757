#pragma once
/// The one reader of subgrade's numeric CSV tables (soft-contact results, plate-load time series,
/// tiles and particles): a header line naming the columns, then one row of numbers per line.
/// Every problem is collected (up to a few listed per file, the rest counted), each naming the
/// file, the line and the column.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace subgrade::io {

struct CsvReadOptions {
  /// Accept nan and inf (e.g. a run's own exact checkpoint rows); otherwise a non-finite value is a
  /// problem.
  bool allow_non_finite = false;
  /// Accept a header without data rows; otherwise "no data rows" is a problem.
  bool allow_empty = false;
};

/// Reads the `required` columns (others are ignored) of a numeric CSV, by header name. Problems
/// (missing file or column, a row with another field count, a field that is not a number) are
/// added to `problems`; the columns read so far are returned either way (empty if the header is
/// unusable).
std::map<std::string, std::vector<double>> readNumericCsv(const std::filesystem::path& path,
                                                          const std::vector<std::string>& required,
                                                          Problems& problems,
                                                          const CsvReadOptions& options = {});

}  // namespace subgrade::io
