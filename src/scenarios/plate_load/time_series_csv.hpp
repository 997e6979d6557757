#pragma once
/// timeseries.csv of a plate-load scenario, and its exact copy that a checkpoint resumes from
/// (checkpoint_timeseries.csv), with the columns of io/result_schema.hpp (TimeSeriesCsv, in the
/// order of TimeSeriesRow's fields).
#include <filesystem>
#include <vector>

#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// Writes rows to file (atomically): `exact` with 17 significant digits, for a resume that must
/// read back the same bits; otherwise with the digits of the published results.
void writeTimeSeries(const std::filesystem::path& file, const std::vector<TimeSeriesRow>& rows,
                     bool exact);

/// Reads the exact rows of a checkpoint (written by writeTimeSeries with exact = true). Throws
/// InputError for a damaged file.
std::vector<TimeSeriesRow> readTimeSeries(const std::filesystem::path& file);

}  // namespace subgrade::scenarios
