#pragma once
/// What a plate-load scenario's summary reports from its time series: the force balance, the
/// settlement when the final load is reached, the creep over the end of the hold. Pure: rows and
/// config in, numbers out, no simulation.
#include <span>

#include "rheology/burgers.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// The metrics of one scenario (summary.json's balance and plate blocks).
struct ScenarioMetrics {
  double expected_tiles_force = 0.0;  ///< weight of particles and plate plus the final load [N]
  double relative_error = 0.0;        ///< final tiles_force_z / expected_tiles_force - 1 [-]
  /// tiles_force_z averaged over the second half of the hold; NaN: no sample there [N]
  double hold_mean_tiles_force = 0.0;
  double hold_mean_relative_error = 0.0;  ///< hold_mean_tiles_force / expected_tiles_force - 1 [-]
  double final_load_reached_at = 0.0;     ///< finalHoldStart: when the final load is reached [s]
  double settlement_at_F_max =
      0.0;  ///< plate settlement at the first sample from then on; NaN: none [m]
  double seating_read_at = 0.0;  ///< seatingReadTime: the end of the seating hold (t_ref: none) [s]
  /// plate settlement at the first sample from seating_read_at on (0 without seating); NaN: none
  /// [m]
  double seating_settlement = 0.0;
  double creep_from =
      0.0;  ///< start of the creep window: the last 0.5 s of the hold, within it [s]
  double creep_window = 0.0;  ///< final row's t minus creep_from [s]
  double creep_end_of_hold =
      0.0;  ///< final settlement minus that at the first sample from creep_from on [m]
  double settlement_over_layer_thickness = 0.0;  ///< final settlement / layer thickness [-]
};

/// The metrics of a scenario from its rows (sampled in time order), its final row (rows.back(),
/// or a sample of the final state when there are no rows), the config, the time step dt [s] (a
/// sample counts from half a step before a time on), the particles' weight [N] and the settled
/// layer's thickness [m].
ScenarioMetrics scenarioMetrics(std::span<const TimeSeriesRow> rows, const TimeSeriesRow& final_row,
                                const PlateLoadConfig& cfg, double dt, double particle_weight,
                                double layer_thickness);

/// The Burgers parameters the tiles' supports use (summary.json's foundation.tile_supports).
struct TileSupportSummary {
  int tiles = 0;                ///< supported tiles [-]
  double tile_top_area = 0.0;   ///< top area of one tile, which the bedding moduli multiply [m^2]
  bool shared = true;           ///< every tile has the same set (then min == max)
  rheology::BurgersParams min;  ///< smallest k1 [N/m], c1 [N s/m], k2 [N/m], c2 [N s/m] of any tile
  rheology::BurgersParams max;  ///< largest of each over the tiles
  /// The bedding moduli they came from, NaN where the per-tile value was given:
  /// kb1, kb2 [N/m^3], cb1, cb2 [N s/m^3].
  double kb1 = 0.0, cb1 = 0.0, kb2 = 0.0, cb2 = 0.0;
};

/// Summarises the parameters of each supported tile (`per_tile`, one set per tile) with the
/// config's tile top area and bedding moduli.
TileSupportSummary tileSupportSummary(const PlateLoadConfig& cfg,
                                      std::span<const rheology::BurgersParams> per_tile);

}  // namespace subgrade::scenarios
