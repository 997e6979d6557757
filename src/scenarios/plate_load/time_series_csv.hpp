#pragma once
/// timeseries.csv of a plate-load scenario, and its exact copy that a checkpoint resumes from
/// (checkpoint_timeseries.csv): one column list for the writer and the reader.
#include <array>
#include <filesystem>
#include <vector>

#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// The columns of timeseries.csv, in the order of TimeSeriesRow's fields.
inline constexpr std::array<const char*, 8> kTimeSeriesColumns = {
    "t", "F", "plate_settlement", "tiles_force_z", "tiles_mean_uz", "tiles_max_uz", "kinetic_energy",
    "unbalanced_force"};

/// Writes rows to file (atomically): `exact` with 17 significant digits, for a resume that must
/// read back the same bits; otherwise with the digits of the published results.
void writeTimeSeries(const std::filesystem::path& file, const std::vector<TimeSeriesRow>& rows, bool exact);

/// Reads the exact rows of a checkpoint (written by writeTimeSeries with exact = true). Throws
/// InputError for a damaged file.
std::vector<TimeSeriesRow> readTimeSeries(const std::filesystem::path& file);

}  // namespace subgrade::scenarios
