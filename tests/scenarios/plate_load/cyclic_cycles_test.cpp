// Cycle detection and the per-cycle quantities against a hand computation on a synthetic
// settlement signal.
#include "scenarios/plate_load/cyclic_cycles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

namespace {

namespace sc = subgrade::scenarios;

// Seating 1000 Pa over 0.2 s, pulses 0.2 s to 3000 Pa, rests 0.2 s; t_ref = 1 s, so the
// cycles start at 1.2 and 1.6 s and the second ends at 2.0 s. Sampled every 0.1 s.
sc::CyclicSchedule schedule(int cycles) {
  sc::CyclicSchedule s;
  s.seating = 1000.0;
  s.seating_time = 0.2;
  s.pulse = 0.2;
  s.rest = 0.2;
  s.stages = {{3000.0, cycles}};
  return s;
}

std::vector<sc::TimeSeriesRow> series() {
  // t [s], F [N], plate settlement [m], tiles' mean and largest uz [m, negative down]
  const double v[][5] = {{1.0, 0, 0, 0, 0},      {1.1, 5, 0.001, 0, 0},
                         {1.2, 10, 0.002, 0, 0}, {1.3, 30, 0.006, -0.0003, -0.001},
                         {1.4, 10, 0.004, 0, 0}, {1.5, 10, 0.003, -0.0002, -0.0009},
                         {1.6, 10, 0.003, 0, 0}, {1.7, 30, 0.007, 0, 0},
                         {1.8, 10, 0.005, 0, 0}, {1.9, 10, 0.0045, -0.00025, -0.0012}};
  std::vector<sc::TimeSeriesRow> rows;
  for (const auto& r : v) {
    sc::TimeSeriesRow x;
    x.t = r[0];
    x.F = r[1];
    x.plate_settlement = r[2];
    x.tiles_mean_uz = r[3];
    x.tiles_max_uz = r[4];
    rows.push_back(x);
  }
  return rows;
}

}  // namespace

TEST(CyclicCycles, MatchTheHandComputation) {
  const auto rows = series();
  const auto c = sc::detectCycles(rows, schedule(2), 1.0, 0.1, 0.1);
  ASSERT_EQ(c.size(), 2u);
  // Seating ends with the row at 1.1 s: s_seat = 1 mm.
  // Cycle 1, rows 1.2 to 1.5 s: peak 6 mm, end of rest 3 mm, permanent 3 - 1 = 2 mm, resilient
  // 6 - 3 = 3 mm, M_r = 1.5 x 0.1 m x 2000 Pa / 3 mm = 1e5 Pa; loop from 1.1 s:
  // 7.5 x 1 mm + 20 x 4 mm - 20 x 2 mm - 10 x 1 mm = 0.0375 J.
  EXPECT_EQ(c[0].cycle, 1);
  EXPECT_DOUBLE_EQ(c[0].t_start, 1.2);
  EXPECT_DOUBLE_EQ(c[0].t_end, 1.6);
  EXPECT_EQ(c[0].stress_peak, 3000.0);
  EXPECT_DOUBLE_EQ(c[0].settlement_peak, 0.006);
  EXPECT_DOUBLE_EQ(c[0].settlement_min, 0.003);
  EXPECT_DOUBLE_EQ(c[0].settlement_permanent, 0.002);
  EXPECT_DOUBLE_EQ(c[0].settlement_resilient, 0.003);
  EXPECT_NEAR(c[0].resilient_modulus, 1.0e5, 1e-6);
  EXPECT_NEAR(c[0].energy, 0.0375, 1e-15);
  EXPECT_DOUBLE_EQ(c[0].tiles_settlement_mean, 0.0002);
  EXPECT_DOUBLE_EQ(c[0].tiles_settlement_max, 0.0009);
  // Cycle 2, rows 1.6 to 1.9 s: peak 7 mm, end of rest 4.5 mm, permanent 3.5 mm, resilient
  // 2.5 mm, M_r = 300 / 2.5e-3 = 1.2e5 Pa; loop from 1.5 s: 0 + 20 x 4 mm - 20 x 2 mm -
  // 10 x 0.5 mm = 0.035 J.
  EXPECT_EQ(c[1].cycle, 2);
  EXPECT_DOUBLE_EQ(c[1].settlement_peak, 0.007);
  EXPECT_DOUBLE_EQ(c[1].settlement_min, 0.0045);
  EXPECT_DOUBLE_EQ(c[1].settlement_permanent, 0.0035);
  EXPECT_DOUBLE_EQ(c[1].settlement_resilient, 0.0025);
  EXPECT_NEAR(c[1].resilient_modulus, 1.2e5, 1e-6);
  EXPECT_NEAR(c[1].energy, 0.035, 1e-15);
  EXPECT_DOUBLE_EQ(c[1].tiles_settlement_mean, 0.00025);
  EXPECT_DOUBLE_EQ(c[1].tiles_settlement_max, 0.0012);
}

TEST(CyclicCycles, OnlyCompleteCyclesCount) {
  auto rows = series();
  // Scheduled 3, the series covers 2.
  EXPECT_EQ(sc::detectCycles(rows, schedule(3), 1.0, 0.1, 0.1).size(), 2u);
  // Ending at 1.8 s, the second cycle lacks its rest.
  rows.resize(9);
  const auto c = sc::detectCycles(rows, schedule(2), 1.0, 0.1, 0.1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].cycle, 1);
  // No sample at all after seating: no cycle.
  rows.resize(2);
  EXPECT_TRUE(sc::detectCycles(rows, schedule(2), 1.0, 0.1, 0.1).empty());
}

TEST(CyclicCycles, NoResilientPartGivesNoModulus) {
  auto rows = series();
  for (auto& r : rows) r.plate_settlement = 0.001;  // a plate that does not move
  const auto c = sc::detectCycles(rows, schedule(2), 1.0, 0.1, 0.1);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(std::isnan(c[0].resilient_modulus));
  EXPECT_EQ(c[0].energy, 0.0);
}

TEST(CyclicCycles, SummaryBlockListsTheCyclesReached) {
  sc::PlateLoadConfig cfg;
  cfg.protocol = sc::LoadingProtocol::Cyclic;
  cfg.cyclic_cycles = 12;
  std::vector<sc::CycleRow> cycles(12);
  for (int k = 0; k < 12; ++k) {
    cycles[static_cast<std::size_t>(k)].cycle = k + 1;
    cycles[static_cast<std::size_t>(k)].settlement_permanent = 0.001 * (k + 1);
    cycles[static_cast<std::size_t>(k)].resilient_modulus = 5e6;
  }
  const auto j = nlohmann::json::parse(sc::cyclicSummaryJson(cfg, cycles));
  EXPECT_EQ(j["cycles_run"], 12);
  EXPECT_EQ(j["cycles_scheduled"], 12);
  EXPECT_DOUBLE_EQ(j["permanent_settlement_after_m"]["1"].get<double>(), 0.001);
  EXPECT_DOUBLE_EQ(j["permanent_settlement_after_m"]["10"].get<double>(), 0.010);
  EXPECT_FALSE(j["permanent_settlement_after_m"].contains("100"));
  EXPECT_EQ(j["last_cycle"]["cycle"], 12);
  EXPECT_EQ(j["last_cycle"]["resilient_modulus_Pa"], 5e6);
  EXPECT_DOUBLE_EQ(j["sample_interval_s"].get<double>(), 0.1 / 20);
}
