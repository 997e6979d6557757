// A scenario's metrics from a synthetic time series, against hand computations: a known ramp with
// a known creep and a ringing reaction, no simulation.
#include "scenarios/plate_load/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/plate_load.hpp"

using namespace subgrade::scenarios;

namespace {

/// The ramp protocol from t_ref = 2 s: F_max = 1000 N reached at 3 s, held to t_end.
PlateLoadConfig rampConfig(double t_end) {
  PlateLoadConfig c;
  c.protocol = LoadingProtocol::Ramp;
  c.t_ref = 2.0;
  c.ramp_time = 1.0;
  c.t_end = t_end;
  c.F_max = 1000.0;
  c.plate_mass = 10.0;
  c.gravity = 10.0;
  return c;
}

/// Samples every 1/8 s (exact in binary) from t_ref to t_end: the plate sinks 1 mm/s during the
/// ramp (1 mm at F_max), then creeps 0.2 mm/s; the tiles carry `before` until the hold's second
/// half, then ring between 1640 N (rows of even index) and 1560 N (odd index).
std::vector<TimeSeriesRow> rampRows(double t_end, double before = 0.0) {
  std::vector<TimeSeriesRow> rows;
  for (int k = 0; 2.0 + k / 8.0 <= t_end; ++k) {
    TimeSeriesRow r;
    r.t = 2.0 + k / 8.0;
    r.F = r.t < 3.0 ? 1000.0 * (r.t - 2.0) : 1000.0;
    r.plate_settlement = r.t < 3.0 ? 1e-3 * (r.t - 2.0) : 1e-3 + 2e-4 * (r.t - 3.0);
    r.tiles_force_z =
        r.t >= 0.5 * (3.0 + t_end) ? (rows.size() % 2 == 0 ? 1640.0 : 1560.0) : before;
    rows.push_back(r);
  }
  return rows;
}

constexpr double kDt = 1e-3;               // [s]: a sample counts from dt/2 before a time on
constexpr double kParticleWeight = 490.0;  // [N]: with the plate's 100 N and F_max, 1590 N expected
constexpr double kThickness = 0.1;         // [m]

}  // namespace

TEST(ScenarioMetrics, RampWithKnownCreep) {
  const PlateLoadConfig c = rampConfig(4.0);
  const std::vector<TimeSeriesRow> rows = rampRows(4.0, 77.0);
  ASSERT_EQ(rows.size(), 17u);
  const ScenarioMetrics m = scenarioMetrics(rows, rows.back(), c, kDt, kParticleWeight, kThickness);
  // Balance: 490 N of particles + 10 kg x 10 m/s^2 of plate + 1000 N.
  EXPECT_DOUBLE_EQ(m.expected_tiles_force, 1590.0);
  // The second half of the hold is [3.5, 4] s: samples at 3.5, 3.625, ..., 4 (5 of them), the
  // ringing's 1640, 1560, 1640, 1560, 1640 N, starting at the 13th row (index 12, even: high).
  EXPECT_DOUBLE_EQ(m.hold_mean_tiles_force, (3 * 1640.0 + 2 * 1560.0) / 5.0);
  EXPECT_DOUBLE_EQ(m.hold_mean_relative_error, 1608.0 / 1590.0 - 1.0);
  // The final row (t = 4 s, index 16: high) carries 1640 N.
  EXPECT_DOUBLE_EQ(m.relative_error, 1640.0 / 1590.0 - 1.0);
  // F_max is reached at t_ref + ramp_time = 3 s, where the plate has sunk 1 mm.
  EXPECT_DOUBLE_EQ(m.final_load_reached_at, 3.0);
  EXPECT_DOUBLE_EQ(m.settlement_at_F_max, 1e-3);
  // Creep over the last 0.5 s: 0.2 mm/s x 0.5 s = 0.1 mm, from 1.1 mm at 3.5 s to 1.2 mm at 4 s.
  EXPECT_DOUBLE_EQ(m.creep_from, 3.5);
  EXPECT_DOUBLE_EQ(m.creep_window, 0.5);
  EXPECT_NEAR(m.creep_end_of_hold, 1e-4, 1e-16);
  EXPECT_NEAR(m.settlement_over_layer_thickness, 1.2e-3 / 0.1, 1e-15);
}

TEST(ScenarioMetrics, ShortHoldMeasuresCreepFromTheFinalLoad) {
  // A hold of 0.25 s, shorter than the 0.5 s creep window: the window starts at F_max (3 s).
  const PlateLoadConfig c = rampConfig(3.25);
  const std::vector<TimeSeriesRow> rows = rampRows(3.25);
  const ScenarioMetrics m = scenarioMetrics(rows, rows.back(), c, kDt, kParticleWeight, kThickness);
  EXPECT_DOUBLE_EQ(m.creep_from, 3.0);
  EXPECT_DOUBLE_EQ(m.creep_window, 0.25);
  EXPECT_NEAR(m.creep_end_of_hold, 2e-4 * 0.25, 1e-16);
  // The hold's second half [3.125, 3.25] s: two samples, 1640 and 1560 N.
  EXPECT_DOUBLE_EQ(m.hold_mean_tiles_force, 1600.0);
}

TEST(ScenarioMetrics, SampleHalfAStepEarlyCountsAsReachingTheLoad) {
  // Sampled at force times a rounding below the grid: a row dt/4 before 3 s is the one at F_max.
  const PlateLoadConfig c = rampConfig(4.0);
  std::vector<TimeSeriesRow> rows = rampRows(4.0);
  rows[8].t = 3.0 - 0.25 * kDt;
  rows[8].plate_settlement = 0.9e-3;
  const ScenarioMetrics m = scenarioMetrics(rows, rows.back(), c, kDt, kParticleWeight, kThickness);
  EXPECT_DOUBLE_EQ(m.settlement_at_F_max, 0.9e-3);
}

TEST(ScenarioMetrics, NoSampleInTheHoldGivesNaN) {
  // Stopped at 2.5 s, before F_max: nothing to average, no settlement at F_max, no creep.
  const PlateLoadConfig c = rampConfig(4.0);
  const std::vector<TimeSeriesRow> rows = rampRows(2.5);
  const ScenarioMetrics m = scenarioMetrics(rows, rows.back(), c, kDt, kParticleWeight, kThickness);
  EXPECT_TRUE(std::isnan(m.hold_mean_tiles_force));
  EXPECT_TRUE(std::isnan(m.hold_mean_relative_error));
  EXPECT_TRUE(std::isnan(m.settlement_at_F_max));
  EXPECT_TRUE(std::isnan(m.creep_end_of_hold));
  EXPECT_DOUBLE_EQ(m.creep_window, 2.5 - 3.5);
}

TEST(ScenarioMetrics, SeatingIsReadAtTheEndOfItsHold) {
  // A seating load of 200 N: reached at the ramp's 1000 N/s after 0.2 s, held 0.25 s, so read at
  // 2.45 s; F_max is then reached 0.25 s later than without it, at 3.25 s.
  PlateLoadConfig c = rampConfig(4.0);
  c.seating_stress = 200.0 / plateArea(c);
  c.seating_time = 0.25;
  const std::vector<TimeSeriesRow> rows = rampRows(4.0);
  const ScenarioMetrics m = scenarioMetrics(rows, rows.back(), c, kDt, kParticleWeight, kThickness);
  EXPECT_NEAR(m.seating_read_at, 2.45, 1e-12);
  // The first sample from 2.45 s on is at 2.5 s, where the synthetic plate has sunk 0.5 mm.
  EXPECT_DOUBLE_EQ(m.seating_settlement, 0.5e-3);
  EXPECT_NEAR(m.final_load_reached_at, 3.25, 1e-12);
  EXPECT_DOUBLE_EQ(m.settlement_at_F_max, 1e-3 + 2e-4 * 0.25);
  // Without a seating stage the reading is at t_ref and zero.
  const ScenarioMetrics m0 =
      scenarioMetrics(rows, rows.back(), rampConfig(4.0), kDt, kParticleWeight, kThickness);
  EXPECT_EQ(m0.seating_read_at, 2.0);
  EXPECT_EQ(m0.seating_settlement, 0.0);
}

TEST(RampPlateLoad, FollowsTheSeatingScheduleAndIsThePapersRampWithoutIt) {
  PlateLoadConfig c = rampConfig(4.0);  // 1000 N/s from t_ref = 2 s to F_max = 1000 N at 3 s
  EXPECT_EQ(rampPlateLoad(c, 1.9), 0.0);
  EXPECT_EQ(rampPlateLoad(c, 2.5), 1000.0 * std::min(1.0, 0.5 / 1.0));
  EXPECT_EQ(rampPlateLoad(c, 3.5), 1000.0);
  c.seating_stress = 200.0 / plateArea(c);
  c.seating_time = 0.25;
  EXPECT_EQ(rampPlateLoad(c, 1.9), 0.0);
  EXPECT_NEAR(rampPlateLoad(c, 2.1), 100.0, 1e-9);   // rising at 1000 N/s
  EXPECT_NEAR(rampPlateLoad(c, 2.3), 200.0, 1e-9);   // held from 2.2 s
  EXPECT_NEAR(rampPlateLoad(c, 2.44), 200.0, 1e-9);  // to 2.45 s
  EXPECT_NEAR(rampPlateLoad(c, 2.95), 700.0, 1e-9);  // on at 1000 N/s: 200 N + 0.5 s x 1000 N/s
  EXPECT_EQ(rampPlateLoad(c, 3.25), 1000.0);         // F_max 0.25 s later than without seating
  EXPECT_EQ(rampPlateLoad(c, 3.9), 1000.0);
}

TEST(TileSupportSummary, OneSharedSetIsSaidOnceAndDifferentSetsGiveTheirRange) {
  PlateLoadConfig c;  // 0.6 m box of 24 x 24 tiles: 6.25e-4 m^2 each
  c.box_size = 0.6;
  c.tiles_nx = c.tiles_ny = 24;
  c.kb1 = 2e7;
  const subgrade::rheology::BurgersParams p = tileBurgersParams(c);
  const std::vector<subgrade::rheology::BurgersParams> same(576, p);
  const TileSupportSummary s = tileSupportSummary(c, same);
  EXPECT_EQ(s.tiles, 576);
  EXPECT_TRUE(s.shared);
  EXPECT_EQ(s.tile_top_area, tileTopArea(c));
  EXPECT_NEAR(s.tile_top_area, 0.025 * 0.025, 1e-18);
  EXPECT_EQ(s.min.k1, 2e7 * tileTopArea(c));
  EXPECT_EQ(s.max.k1, s.min.k1);
  EXPECT_EQ(s.min.k2, c.k2);  // no kb2: the per-tile value
  EXPECT_EQ(s.kb1, 2e7);
  EXPECT_TRUE(std::isnan(s.kb2));
  std::vector<subgrade::rheology::BurgersParams> differ = same;
  differ[7].c2 = 3.0 * p.c2;
  differ[9].k1 = 0.5 * p.k1;
  const TileSupportSummary d = tileSupportSummary(c, differ);
  EXPECT_FALSE(d.shared);
  EXPECT_EQ(d.min.k1, 0.5 * p.k1);
  EXPECT_EQ(d.max.k1, p.k1);
  EXPECT_EQ(d.min.c2, p.c2);
  EXPECT_EQ(d.max.c2, 3.0 * p.c2);
}
