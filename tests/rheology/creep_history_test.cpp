// Tests of the creep fit under a load history (Boltzmann superposition of the compliance over
// piecewise-linear load increments): synthetic ramp-then-hold curves from the chain's own stepper
// under force control (independent of the superposition formula) give back the parameters within
// their stated standard errors with 1 % noise, and are fitted to the stepper's discretisation
// error without noise; the reader takes a varying load column only when asked to.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/error.hpp"
#include "rheology/creep_fit.hpp"

namespace {

using namespace subgrade::rheology;

constexpr double kPeak = 100.0;  // [N]

// The load: linear from 0 to kPeak over ramp, then held [N].
double load(double t, double ramp) { return t < ramp ? kPeak * t / ramp : kPeak; }

// Force-controlled response from the exact stepper at 20 substeps per sample: each step solves
// F(u) = load(t) for u, the displacement linear within the step.
CreepData rampThenHold(const KelvinChainParams& p, double ramp, double t_end, int rows,
                       double noise_share, unsigned seed) {
  const int sub = 20;
  const double dt = t_end / rows / sub;
  const KelvinChainStepper s(p, dt);
  KelvinChainState st;
  CreepData d;
  std::mt19937_64 rng(seed);
  const double u_max = kPeak * creepCompliance(p, t_end);
  std::normal_distribution<double> noise(0.0, noise_share * u_max);
  d.t.push_back(0.0);
  d.u.push_back(0.0);
  d.F.push_back(0.0);
  for (int k = 1; k <= rows * sub; ++k) {
    const double t = k * dt;
    const double u = (load(t, ramp) - s.peek(st, 0.0)) / s.effectiveStiffness();
    s.step(st, u);
    if (k % sub == 0) {
      d.t.push_back(t);
      d.u.push_back(u + (noise_share > 0.0 ? noise(rng) : 0.0));
      d.F.push_back(load(t, ramp));
    }
  }
  d.load = d.F.front();
  return d;
}

KelvinChainParams burgers() {
  KelvinChainParams p;
  p.k0 = 12500.0;
  p.c0 = 2.0e5;
  p.addUnit(6250.0, 12500.0);  // tau = 2 s
  return p;
}

void expectWithin(double fit, double se, double truth, const char* what) {
  EXPECT_GT(se, 0.0) << what;
  EXPECT_LT(std::abs(fit - truth), 3.0 * se)
      << what << ": fit " << fit << " +- " << se << ", true " << truth;
}

}  // namespace

TEST(CreepHistoryFit, RecoversBurgersUnderARampThenHoldWithinTheStandardErrors) {
  // A 1 s ramp (half the retardation time: the ramp and the creep overlap), held to 10 s.
  const KelvinChainParams p = burgers();
  const CreepData d = rampThenHold(p, 1.0, 10.0, 400, 0.01, 7);
  const CreepFit f = fitCreep(d, CreepFitOptions{});
  expectWithin(f.params.k0, f.se_k0, p.k0, "k0");
  expectWithin(f.params.c0, f.se_c0, p.c0, "c0");
  expectWithin(f.params.k[0], f.se_k[0], p.k[0], "k1");
  expectWithin(f.params.c[0], f.se_c[0], p.c[0], "c1");
  const double u_max = kPeak * creepCompliance(p, 10.0);
  EXPECT_NEAR(f.rms_residual, 0.01 * u_max, 0.002 * u_max);  // the noise, and no misfit
}

TEST(CreepHistoryFit, RecoversATwoUnitChainUnderARamp) {
  KelvinChainParams p;
  p.k0 = 2.0e4;
  p.c0 = -1.0;
  p.addUnit(1.0e4, 2.0e3);  // tau = 0.2 s
  p.addUnit(5.0e3, 1.5e4);  // tau = 3 s
  const CreepData d = rampThenHold(p, 0.5, 12.0, 600, 0.01, 3);
  CreepFitOptions o;
  o.units = 2;
  o.maxwell = false;
  const CreepFit f = fitCreep(d, o);
  expectWithin(f.params.k0, f.se_k0, p.k0, "k0");
  for (int i = 0; i < 2; ++i) {
    // The units come out in the order of the starting times: short first.
    expectWithin(f.params.k[static_cast<size_t>(i)], f.se_k[static_cast<size_t>(i)],
                 p.k[static_cast<size_t>(i)], "k_i");
    expectWithin(f.params.c[static_cast<size_t>(i)], f.se_c[static_cast<size_t>(i)],
                 p.c[static_cast<size_t>(i)], "c_i");
  }
}

TEST(CreepHistoryFit, NoiseFreeRampIsFittedToTheSteppersError) {
  // Without noise the superposition is exact for the piecewise-linear load and what is left is
  // the force-controlled stepper's own error (its displacement, not its force, is linear within
  // a step): far below the 1 % noise of the tests above.
  const KelvinChainParams p = burgers();
  const CreepData d = rampThenHold(p, 1.0, 10.0, 400, 0.0, 1);
  const CreepFit f = fitCreep(d, CreepFitOptions{});
  const double u_max = kPeak * creepCompliance(p, 10.0);
  EXPECT_LT(f.rms_residual, 1e-5 * u_max);
  EXPECT_NEAR(f.params.k0, p.k0, 1e-3 * p.k0);
  EXPECT_NEAR(f.params.c[0], p.c[0], 1e-3 * p.c[0]);
}

TEST(CreepHistoryFit, TheReaderTakesAVaryingLoadOnlyWhenAsked) {
  const auto file = std::filesystem::temp_directory_path() / "subgrade_creep_history_test.csv";
  std::ofstream(file) << "t_s,displacement_m,load_N\n0,0,0\n1,0.001,50\n2,0.002,100\n";
  EXPECT_THROW(readCreepCsv(file), subgrade::InputError);
  const CreepData d = readCreepCsv(file, true);
  EXPECT_EQ(d.F, (std::vector<double>{0, 50, 100}));
  std::ofstream(file) << "t_s,displacement_m,load_N\n0,0,0\n1,0.001,0\n";
  try {
    readCreepCsv(file, true);
    FAIL() << "a zero history accepted";
  } catch (const subgrade::InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_NE(e.problems()[0].find("load_N = 0 on every row"), std::string::npos);
  }
  std::filesystem::remove(file);
}
