// DIN 18134 schedule and evaluation (pure): step values and order, the stress history, Ev of an
// exact parabola to round-off and of a hand-computed field-style example.
#include "scenarios/din18134.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace subgrade::scenarios::din18134;

TEST(Din18134Schedule, PreloadFirstLoadingUnloadingReloadingInOrder) {
  Protocol p;
  p.sigma_pre = 1.0e4;
  p.sigma_max = 3.0e5;
  p.steps = 6;
  p.change_time = 0.1;
  p.hold = 0.25;
  const auto s = schedule(p);
  // 1 preload + 6 loading + 3 unloading + 5 reloading (to the last-but-one step).
  struct Want {
    int cycle, branch;
    double sigma;
  };
  const std::vector<Want> want = {{1, 0, 1.0e4},  {1, 0, 5.0e4}, {1, 0, 1.0e5}, {1, 0, 1.5e5},
                                  {1, 0, 2.0e5},  {1, 0, 2.5e5}, {1, 0, 3.0e5}, {1, 1, 1.5e5},
                                  {1, 1, 0.75e5}, {1, 1, 1.0e4}, {2, 0, 5.0e4}, {2, 0, 1.0e5},
                                  {2, 0, 1.5e5},  {2, 0, 2.0e5}, {2, 0, 2.5e5}};
  ASSERT_EQ(s.size(), want.size());
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k].cycle, want[k].cycle) << k;
    EXPECT_EQ(s[k].branch, want[k].branch) << k;
    EXPECT_DOUBLE_EQ(s[k].sigma, want[k].sigma) << k;
    EXPECT_EQ(s[k].preload, k == 0) << k;
    // Each step: change 0.1 s, hold 0.25 s, back to back.
    EXPECT_NEAR(s[k].t_change, 0.35 * static_cast<double>(k), 1e-12) << k;
    EXPECT_NEAR(s[k].t_hold, s[k].t_change + 0.1, 1e-12) << k;
    EXPECT_NEAR(s[k].t_read, s[k].t_hold + 0.25, 1e-12) << k;
  }
  EXPECT_EQ(s[6].sigma, p.sigma_max);  // exactly sigma_max, not a sum of increments
  EXPECT_NEAR(duration(s), 15 * 0.35, 1e-12);
}

TEST(Din18134Schedule, StressRisesLinearlyToEachStepAndIsHeld) {
  Protocol p;  // defaults: 10 kPa preload, 250 kPa, 6 steps, 0.1 s change, 0.2 s hold
  const auto s = schedule(p);
  EXPECT_EQ(stressAt(s, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(stressAt(s, 0.05), 0.5e4);  // halfway up to the preload
  EXPECT_DOUBLE_EQ(stressAt(s, 0.2), 1.0e4);   // preload held
  // Halfway through the change from the preload to the first step (250/6 kPa).
  EXPECT_NEAR(stressAt(s, 0.35), 0.5 * (1.0e4 + 2.5e5 / 6), 1e-9);
  for (const Step& st : s) {
    EXPECT_DOUBLE_EQ(stressAt(s, st.t_hold), st.sigma);
    EXPECT_DOUBLE_EQ(stressAt(s, 0.5 * (st.t_hold + st.t_read)), st.sigma);
    EXPECT_DOUBLE_EQ(stressAt(s, st.t_read), st.sigma);
  }
  EXPECT_DOUBLE_EQ(stressAt(s, duration(s) + 10.0), s.back().sigma);
}

TEST(Din18134Schedule, ValidityNeedsThreeStepsPositiveTimesAndLoadsAboveThePreload) {
  Protocol p;
  EXPECT_TRUE(isValid(p));
  Protocol q = p;
  q.steps = 2;
  EXPECT_FALSE(isValid(q));
  q = p;
  q.hold = 0.0;
  EXPECT_FALSE(isValid(q));
  q = p;
  q.sigma_max = 5.0e3;  // below the preload
  EXPECT_FALSE(isValid(q));
  q = p;
  q.sigma_max = 5.0e4;  // the first of 6 steps (8.3 kPa) would lie below the 10 kPa preload
  EXPECT_FALSE(isValid(q));
}

TEST(Din18134Evaluation, ExactParabolaGivesItsCoefficientsAndEvToRoundOff) {
  // s = a0 + a1 sigma + a2 sigma^2 with SI magnitudes like a field test; Ev = 1.5 r / (a1 + a2
  // smax).
  const double a0 = 2.0e-4, a1 = 6.0e-9, a2 = -4.0e-15, r = 0.15;
  std::vector<double> sig = {1.0e4, 8.0e4, 1.6e5, 2.5e5, 3.3e5, 4.2e5, 5.0e5}, s;
  for (double x : sig) s.push_back(a0 + a1 * x + a2 * x * x);
  const BranchFit f = fitBranch(sig, s, r);
  EXPECT_NEAR(f.a0, a0,
              1e-13 * std::abs(a0) * 1e3);  // a0 is the smallest term at the largest stress
  EXPECT_NEAR(f.a1, a1, 1e-12 * a1);
  EXPECT_NEAR(f.a2, a2, 1e-11 * std::abs(a2));
  EXPECT_EQ(f.sigma_max, 5.0e5);
  EXPECT_EQ(f.points, 7);
  const double ev = 1.5 * r / (a1 + a2 * 5.0e5);  // 56.25 MN/m^2
  EXPECT_NEAR(f.Ev, ev, 1e-12 * ev);
}

TEST(Din18134Evaluation, FieldStyleExampleMatchesTheHandComputedModuli) {
  // A base-course test on the 300 mm plate as a report lists it (sigma_0 in MN/m^2, s in mm).
  // Hand computation (normal equations in exact rational arithmetic, DIN units):
  //   first loading, 7 points:  a0 = -0.028110388 mm, a1 = 5.521936512 mm/(MN/m^2),
  //                             a2 = -3.646001237 mm/(MN/m^2)^2,
  //                             Ev1 = 1.5 x 150 mm / (a1 + a2 x 0.50) = 60.828304805 MN/m^2;
  //   reloading from (0.01, 1.18), 6 points: a0 = 1.163957459 mm, a1 = 1.980554336,
  //                             a2 = -1.235687490, Ev2 = 225 / (a1 + a2 x 0.42) = 153.944510908
  //                             MN/m^2;
  //   Ev2 / Ev1 = 2.530803898.
  const double MN = 1e6, mm = 1e-3;
  const std::vector<std::pair<double, double>> first = {{0.01, 0.00}, {0.08, 0.42}, {0.16, 0.78},
                                                        {0.25, 1.12}, {0.33, 1.38}, {0.42, 1.63},
                                                        {0.50, 1.84}};
  const std::vector<std::pair<double, double>> unload = {{0.25, 1.72}, {0.125, 1.55}, {0.01, 1.18}};
  const std::vector<std::pair<double, double>> reload = {
      {0.08, 1.32}, {0.16, 1.45}, {0.25, 1.58}, {0.33, 1.68}, {0.42, 1.78}};
  std::vector<Reading> readings;
  double t = 0.0;
  for (auto [x, y] : first) readings.push_back({1, 0, x * MN, y * mm, t += 1});
  for (auto [x, y] : unload) readings.push_back({1, 1, x * MN, y * mm, t += 1});
  for (auto [x, y] : reload) readings.push_back({2, 0, x * MN, y * mm, t += 1});
  const Evaluation e = evaluate(readings, 0.15);
  // Tolerance: the hand values are given to 9-10 digits.
  EXPECT_EQ(e.first.points, 7);
  EXPECT_EQ(e.reload.points, 6);
  EXPECT_NEAR(e.first.a0 / mm, -0.028110388, 1e-9);
  EXPECT_NEAR(e.first.a1 * MN / mm, 5.521936512, 1e-9);
  EXPECT_NEAR(e.first.a2 * MN * MN / mm, -3.646001237, 1e-9);
  EXPECT_NEAR(e.first.Ev / MN, 60.828304805, 1e-8);
  EXPECT_NEAR(e.reload.a0 / mm, 1.163957459, 1e-9);
  EXPECT_NEAR(e.reload.a1 * MN / mm, 1.980554336, 1e-9);
  EXPECT_NEAR(e.reload.a2 * MN * MN / mm, -1.235687490, 1e-9);
  EXPECT_NEAR(e.reload.Ev / MN, 153.944510908, 1e-8);
  EXPECT_DOUBLE_EQ(e.first.sigma_max, 0.50 * MN);
  EXPECT_DOUBLE_EQ(e.reload.sigma_max, 0.42 * MN);
  EXPECT_NEAR(e.ratio, 2.530803898, 1e-9);
  EXPECT_DOUBLE_EQ(e.permanent_settlement, 1.18 * mm);
}
