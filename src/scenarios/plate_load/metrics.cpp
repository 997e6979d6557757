// A scenario's metrics from its time series.
#include "scenarios/plate_load/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace subgrade::scenarios {

ScenarioMetrics scenarioMetrics(std::span<const TimeSeriesRow> rows, const TimeSeriesRow& final_row,
                                const PlateLoadConfig& cfg, double dt, double particle_weight,
                                double layer_thickness) {
  ScenarioMetrics m;
  const double expected = particle_weight + cfg.plate_mass * cfg.gravity + finalPlateLoad(cfg);
  m.expected_tiles_force = expected;
  {
    // Quasi-static balance, averaged over the second half of the hold (the ringing of a stiff
    // granular column averages out; a single sample does not).
    const double t_from = 0.5 * (finalHoldStart(cfg) + loadingEndTime(cfg));
    double sum = 0.0;
    int n = 0;
    for (const auto& r : rows)
      if (r.t >= t_from) {
        sum += r.tiles_force_z;
        ++n;
      }
    m.hold_mean_tiles_force = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  }
  // Settlement when F_max is first reached, and the creep over the last 0.5 s of the hold (a
  // plate still sinking there is failing slowly, not indenting).
  double s_at_fmax = std::numeric_limits<double>::quiet_NaN(), s_before_end = s_at_fmax;
  // The final load is reached at finalHoldStart: t_ref + ramp_time for the ramp, the start of
  // the last hold for din18134 (whose final load is its last step's, not F_max).
  const double t_final_load = finalHoldStart(cfg);
  const double t_creep = std::max(t_final_load, loadingEndTime(cfg) - 0.5);
  m.seating_read_at = seatingReadTime(cfg);
  const bool seated = m.seating_read_at > cfg.t_ref;
  m.seating_settlement = seated ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  for (const auto& r : rows) {
    if (std::isnan(m.seating_settlement) && r.t >= m.seating_read_at - 0.5 * dt)
      m.seating_settlement = r.plate_settlement;
    if (std::isnan(s_at_fmax) && r.t >= t_final_load - 0.5 * dt) s_at_fmax = r.plate_settlement;
    if (std::isnan(s_before_end) && r.t >= t_creep - 0.5 * dt) s_before_end = r.plate_settlement;
  }
  const TimeSeriesRow& fr = final_row;
  m.relative_error = fr.tiles_force_z / expected - 1.0;
  m.hold_mean_relative_error = m.hold_mean_tiles_force / expected - 1.0;
  m.final_load_reached_at = t_final_load;
  m.settlement_at_F_max = s_at_fmax;
  m.creep_from = t_creep;
  m.creep_window = fr.t - t_creep;
  m.creep_end_of_hold = fr.plate_settlement - s_before_end;
  m.settlement_over_layer_thickness = fr.plate_settlement / layer_thickness;
  return m;
}

TileSupportSummary tileSupportSummary(const PlateLoadConfig& cfg,
                                      std::span<const rheology::BurgersParams> per_tile) {
  TileSupportSummary s;
  s.tiles = static_cast<int>(per_tile.size());
  s.tile_top_area = tileTopArea(cfg);
  s.kb1 = cfg.kb1;
  s.cb1 = cfg.cb1;
  s.kb2 = cfg.kb2;
  s.cb2 = cfg.cb2;
  if (per_tile.empty()) return s;
  s.min = s.max = per_tile.front();
  using P = rheology::BurgersParams;
  for (const P& p : per_tile) {
    for (double P::*f : {&P::k1, &P::c1, &P::k2, &P::c2}) {
      s.min.*f = std::min(s.min.*f, p.*f);
      s.max.*f = std::max(s.max.*f, p.*f);
      // Exact equality: a set derived from the same modulus and area is the same double.
      s.shared = s.shared && p.*f == per_tile.front().*f;
    }
  }
  return s;
}

}  // namespace subgrade::scenarios
