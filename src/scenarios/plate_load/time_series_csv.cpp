// timeseries.csv: the writer and the reader of the resume copy.
#include "scenarios/plate_load/time_series_csv.hpp"

#include <fstream>
#include <limits>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/output_file.hpp"
#include "io/result_schema.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

void writeTimeSeries(const fs::path& file, const std::vector<TimeSeriesRow>& rows, bool exact) {
  io::OutputFile f(file);
  f.printf("%s\n", io::csvHeader(io::TimeSeriesCsv::columns).c_str());
  const char* fmt = exact ? "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n"
                          : "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g\n";
  for (const auto& r : rows)
    // The tiles' displacements (z up) are written as settlements, positive down; 0.0 - x
    // negates exactly and writes a zero as 0, not -0.
    f.printf(fmt, r.t, r.F, r.plate_settlement, r.tiles_force_z, 0.0 - r.tiles_mean_uz,
             0.0 - r.tiles_max_uz, r.kinetic_energy, r.unbalanced_force, r.plate_tilt);
  f.commit();
}

std::vector<TimeSeriesRow> readTimeSeries(const fs::path& file) {
  static const std::vector<std::string> kAll = io::columnNames(io::TimeSeriesCsv::columns);
  // A time series of 0.4.0 (a checkpoint's copy of a run being resumed) has no plate_tilt_rad:
  // its rows are read with the tilt NaN, not recorded.
  std::vector<std::string> kColumns = kAll;
  // The header before the unit suffixes, whose tile columns were negative down: said as such
  // rather than as a missing column.
  static constexpr std::string_view kUnsuffixed =
      "t,F,plate_settlement,tiles_force_z,tiles_mean_uz,tiles_max_uz,kinetic_energy,"
      "unbalanced_force";
  {
    std::ifstream in(file);
    std::string header;
    if (std::getline(in, header) && header == kUnsuffixed)
      throw InputError({file.string() +
                        " has the columns of a subgrade version before the unit suffixes "
                        "(t,F,...,tiles_mean_uz with its tiles negative down): it is not read"});
    if (header.find(io::TimeSeriesCsv::plate_tilt) == std::string::npos) kColumns.pop_back();
  }
  Problems pr;
  auto cols =
      io::readNumericCsv(file, kColumns, pr, {.allow_non_finite = true, .allow_empty = true});
  pr.throwIfAny();
  std::vector<TimeSeriesRow> rows(cols[std::string(io::TimeSeriesCsv::t)].size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    TimeSeriesRow& r = rows[k];
    double* fields[] = {&r.t,
                        &r.F,
                        &r.plate_settlement,
                        &r.tiles_force_z,
                        &r.tiles_mean_uz,
                        &r.tiles_max_uz,
                        &r.kinetic_energy,
                        &r.unbalanced_force,
                        &r.plate_tilt};
    r.plate_tilt = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t c = 0; c < kColumns.size(); ++c) *fields[c] = cols[kColumns[c]][k];
    r.tiles_mean_uz = 0.0 - r.tiles_mean_uz;  // the file's settlements back to z-up values
    r.tiles_max_uz = 0.0 - r.tiles_max_uz;
  }
  return rows;
}

}  // namespace subgrade::scenarios
