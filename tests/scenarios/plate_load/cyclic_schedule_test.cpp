// The cyclic protocol's load against its schedule, step by step, and its bad schedules.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config_test_support.hpp"
#include "scenarios/plate_load/cyclic.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace {

namespace sc = subgrade::scenarios;
using sc::PlateLoadConfig;
using subgrade::scenarios::test::anyContains;

// Binary-exact times, so that the phases below are exact: period 1 s, seating 0.5 s.
PlateLoadConfig cyclicConfig() {
  PlateLoadConfig c;
  c.protocol = sc::LoadingProtocol::Cyclic;
  c.cyclic_seating_stress = 2.0e4;
  c.cyclic_seating_time = 0.5;
  c.cyclic_pulse = 0.125;
  c.cyclic_rest = 0.875;
  c.cyclic_peak = 2.0e5;
  c.cyclic_cycles = 3;
  return c;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

TEST(CyclicSchedule, StressAtKeyTimesOfTheSchedule) {
  const sc::CyclicSchedule s = sc::cyclicSchedule(cyclicConfig());
  ASSERT_EQ(s.cycles(), 3);
  EXPECT_DOUBLE_EQ(s.duration(), 3.5);
  EXPECT_EQ(s.stressAt(-0.1), 0.0);
  EXPECT_EQ(s.stressAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.stressAt(0.125), 1.0e4);  // halfway up the rise (0.25 s)
  EXPECT_EQ(s.stressAt(0.25), 2.0e4);
  EXPECT_EQ(s.stressAt(0.4), 2.0e4);
  for (int k = 0; k < 3; ++k) {
    const double t0 = 0.5 + k;
    EXPECT_EQ(s.stressAt(t0), 2.0e4) << k;                                  // pulse start
    EXPECT_NEAR(s.stressAt(t0 + 0.03125), 2.0e4 + 0.5 * 1.8e5, 1e-6) << k;  // sin^2(pi/4)
    EXPECT_NEAR(s.stressAt(t0 + 0.0625), 2.0e5, 1e-9) << k;                 // the peak, mid-pulse
    EXPECT_EQ(s.stressAt(t0 + 0.125), 2.0e4) << k;                          // end of the pulse
    EXPECT_EQ(s.stressAt(t0 + 0.6), 2.0e4) << k;                            // rest
  }
  EXPECT_EQ(s.stressAt(3.5 + 0.0625), 2.0e4);  // after the last cycle: no fourth pulse
}

TEST(CyclicSchedule, FollowsTheScheduleToTheStep) {
  // Stepping at dt: per cycle, the steps above the seating stress are the pulse's, pulse / dt
  // of them (the step at the pulse start is at the seating stress), the largest is the peak to
  // the haversine's curvature over half a step, and every rest step is at the seating stress.
  PlateLoadConfig c = cyclicConfig();
  c.cyclic_peaks = {1e5, 3e5};
  c.cyclic_counts = {1, 2};
  const sc::CyclicSchedule s = sc::cyclicSchedule(c);
  ASSERT_EQ(s.cycles(), 3);
  const double dt = 1.0 / 4096;  // exact: 512 steps per pulse
  const double peaks[] = {1e5, 3e5, 3e5};
  for (int k = 0; k < 3; ++k) {
    const long first = std::lround(s.cycleStart(k) / dt),
               last = std::lround(s.cycleStart(k + 1) / dt);
    long above = 0, rest_ok = 0;
    double top = 0.0;
    long top_step = -1;
    for (long n = first; n < last; ++n) {
      const double tau = static_cast<double>(n) * dt;
      const double sigma = s.stressAt(tau);
      if (sigma > s.seating) ++above;
      if (sigma > top) top = sigma, top_step = n;
      if (tau >= s.cycleStart(k) + s.pulse && sigma == s.seating) ++rest_ok;
    }
    EXPECT_EQ(above, 511) << k;
    EXPECT_EQ(top_step, first + 256) << k;  // mid-pulse
    EXPECT_NEAR(top, peaks[k], 1e-9 * peaks[k]) << k;
    EXPECT_EQ(rest_ok, last - first - 512) << k;  // 0.875 s of rest, all at the seating stress
  }
  EXPECT_EQ(s.peakOf(0), 1e5);
  EXPECT_EQ(s.peakOf(1), 3e5);
  EXPECT_EQ(s.peakOf(2), 3e5);
}

TEST(CyclicSchedule, LoadingEndAndFinalLoadFollowTheSchedule) {
  PlateLoadConfig c = cyclicConfig();
  EXPECT_DOUBLE_EQ(sc::loadingEndTime(c), c.t_ref + 3.5);
  EXPECT_DOUBLE_EQ(sc::finalHoldStart(c), c.t_ref + 2.5 + 0.125);
  EXPECT_DOUBLE_EQ(sc::finalPlateLoad(c), 2.0e4 * sc::plateArea(c));
  EXPECT_DOUBLE_EQ(sc::seatingReadTime(c), c.t_ref + 0.5);
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
}

TEST(CyclicSchedule, SampleIntervalResolvesThePulse) {
  PlateLoadConfig c = cyclicConfig();
  c.sample_interval = 0.01;
  EXPECT_DOUBLE_EQ(sc::effectiveSampleInterval(c), 0.125 / 20);
  c.sample_interval = 0.001;
  EXPECT_DOUBLE_EQ(sc::effectiveSampleInterval(c), 0.001);
  c.protocol = sc::LoadingProtocol::Ramp;
  c.sample_interval = 0.01;
  EXPECT_DOUBLE_EQ(sc::effectiveSampleInterval(c), 0.01);
}

TEST(CyclicSchedule, BadSchedulesGetOneLineEach) {
  const auto problemsOf = [](auto edit) {
    PlateLoadConfig c = cyclicConfig();
    edit(c);
    return sc::validate(c);
  };
  struct Case {
    const char* what;
    std::vector<std::string> problems;
    const char* expect;
  };
  const double nan = std::nan("");
  const Case cases[] = {
      {"peak below seating", problemsOf([](auto& c) { c.cyclic_peak = 1e4; }),
       "loading.cyclic_peak [Pa] = 10000 is invalid: allowed finite > "
       "loading.cyclic_seating_stress"},
      {"zero pulses", problemsOf([](auto& c) { c.cyclic_cycles = 0; }),
       "loading.cyclic_cycles [-] = 0 is invalid: allowed an integer in [1, 10000000]"},
      {"negative pulse", problemsOf([](auto& c) { c.cyclic_pulse = -0.1; }),
       "loading.cyclic_pulse [s] = -0.1 is invalid: allowed finite > 0"},
      {"NaN rest", problemsOf([nan](auto& c) { c.cyclic_rest = nan; }),
       "loading.cyclic_rest [s] = nan is invalid"},
      {"negative seating time", problemsOf([](auto& c) { c.cyclic_seating_time = -1; }),
       "loading.cyclic_seating_time [s] = -1 is invalid"},
      {"negative seating stress", problemsOf([](auto& c) { c.cyclic_seating_stress = -5; }),
       "loading.cyclic_seating_stress [Pa] = -5 is invalid"},
      {"lengths differ", problemsOf([](auto& c) {
         c.cyclic_peaks = {1e5, 2e5};
         c.cyclic_counts = {50};
       }),
       "as many counts as loading.cyclic_peaks has peaks (2, not 1)"},
      {"counts missing", problemsOf([](auto& c) { c.cyclic_peaks = {1e5}; }),
       "loading.cyclic_counts [-] = [] is invalid"},
      {"peak not a number", problemsOf([nan](auto& c) {
         c.cyclic_peaks = {1e5, nan};
         c.cyclic_counts = {1, 1};
       }),
       "loading.cyclic_peaks [Pa] = [1e5, nan] is invalid"},
      {"count not whole", problemsOf([](auto& c) {
         c.cyclic_peaks = {1e5};
         c.cyclic_counts = {1.5};
       }),
       "loading.cyclic_counts [-] = [1.5] is invalid"},
      {"stage peak below seating", problemsOf([](auto& c) {
         c.cyclic_peaks = {1e5, 1e3};
         c.cyclic_counts = {1, 1};
       }),
       "(item 2 is 1000)"},
      {"zero count in a stage", problemsOf([](auto& c) {
         c.cyclic_peaks = {1e5, 2e5};
         c.cyclic_counts = {1, 0};
       }),
       "(item 2 is 0)"},
  };
  for (const auto& k : cases) {
    EXPECT_EQ(k.problems.size(), 1u) << k.what << ":\n" << joined(k.problems);
    EXPECT_TRUE(anyContains(k.problems, k.expect)) << k.what << ":\n" << joined(k.problems);
  }
  // t_end is the ramp's: a cyclic run ends with its schedule, whatever t_end says.
  EXPECT_TRUE(problemsOf([](auto& c) { c.t_end = 0.0; }).empty());
}
