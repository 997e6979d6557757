#pragma once
/// The per-cycle results of a cyclic run (cycles.csv, the summary's cyclic block), computed from
/// the sampled time series alone, so a resumed run (whose series is bitwise the same) gives the
/// same cycles.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "scenarios/plate_load/cyclic.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// One row of cycles.csv. Settlements positive down; "since t_ref" unless said otherwise.
struct CycleRow {
  long cycle = 0;                     ///< 1-based cycle index [-]
  double t_start = 0.0;               ///< start of its pulse [s]
  double t_end = 0.0;                 ///< end of its rest [s]
  double stress_peak = 0.0;           ///< the schedule's peak stress [Pa]
  double settlement_peak = 0.0;       ///< largest plate settlement in the cycle [m]
  double settlement_min = 0.0;        ///< plate settlement at the end of the rest (last sample) [m]
  double settlement_permanent = 0.0;  ///< settlement_min minus that at the end of seating [m]
  double settlement_resilient = 0.0;  ///< settlement_peak minus settlement_min [m]
  /// 1.5 r (stress_peak - seating) / settlement_resilient, as Ev; NaN if not > 0 [Pa]
  double resilient_modulus = 0.0;
  /// Area of the load-settlement loop: the trapezoid sum of F ds from the end of the previous
  /// rest (or of seating) to the end of this one, positive when the plate does net work [J]
  double energy = 0.0;
  double tiles_settlement_mean = 0.0;  ///< mean tile settlement at the end of the rest [m]
  double tiles_settlement_max = 0.0;   ///< settlement of the tile that moved most, then [m]
};

/// The complete cycles of a series sampled every `sample_interval` from t_ref: row r belongs to
/// cycle k when t_ref + cycleStart(k) - 1e-9 s <= r.t < t_ref + cycleStart(k + 1) - 1e-9 s; a
/// cycle is complete when its last row lies within 1.01 sample_interval of its end. Seating
/// settlement: the last row before the first cycle (0 if none). r: plate radius [m].
std::vector<CycleRow> detectCycles(std::span<const TimeSeriesRow> rows, const CyclicSchedule& s,
                                   double t_ref, double plate_radius, double sample_interval);

/// The cycles of a cyclic run's series (its config's schedule, plate radius and sampling).
std::vector<CycleRow> runCycles(const PlateLoadConfig& c, std::span<const TimeSeriesRow> rows);

/// Writes cycles.csv (header with units, one row per complete cycle) into dir.
void writeCyclesCsv(const std::filesystem::path& dir, const std::vector<CycleRow>& cycles);

/// The summary's "cyclic" block (JSON text): the schedule, cycles run, permanent settlement after
/// 1, 10, 100, 1000 cycles (those reached), resilient modulus and energy of the last cycle.
std::string cyclicSummaryJson(const PlateLoadConfig& c, const std::vector<CycleRow>& cycles);

}  // namespace subgrade::scenarios
