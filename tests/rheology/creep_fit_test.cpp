// Tests of the creep fit: synthetic creep curves from the chain's own stepper with 1 % noise
// give back the parameters within their stated standard errors (Burgers free times, a two-unit
// chain on free times), a noise-free curve is fitted to round-off, and the CSV reader rejects bad
// files with one line per problem.
#include "rheology/creep_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/error.hpp"

namespace {

using namespace subgrade::rheology;

// Force-controlled creep from the chain's exact stepper: each step solves F(u) = F0 for u.
CreepData synthetic(const KelvinChainParams& p, double t_end, int rows, double noise_share,
                    unsigned seed) {
  const double f0 = 100.0, dt = t_end / rows / 20.0;
  const KelvinChainStepper s(p, dt);
  KelvinChainState st;
  st.u_prev = f0 / p.k0;
  CreepData d;
  d.load = f0;
  const double u_max = f0 * creepCompliance(p, t_end);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_share * u_max);
  for (int k = 1; k <= rows * 20; ++k) {
    const double u = (f0 - s.peek(st, 0.0)) / s.effectiveStiffness();
    s.step(st, u);
    if (k % 20 == 0) {
      d.t.push_back(k * dt);
      d.u.push_back(u + noise(rng));
    }
  }
  return d;
}

KelvinChainParams burgers() {
  KelvinChainParams p;
  p.k0 = 12500.0;
  p.c0 = 2.0e5;
  p.addUnit(6250.0, 12500.0);  // tau = 2 s
  return p;
}

void expectWithin(double fit, double se, double truth, const char* what, double z_max = 3.0) {
  EXPECT_GT(se, 0.0) << what;
  EXPECT_LT(std::abs(fit - truth), z_max * se)
      << what << ": fit " << fit << " +- " << se << ", true " << truth;
}

TEST(CreepFit, RecoversBurgersFromNoisyCreepWithinTheStandardErrors) {
  // 1 % of the final displacement as Gaussian noise on 400 samples over 10 s (5 tau): each
  // parameter within 3 standard errors (a 0.3 % chance per parameter for a correct fit).
  const KelvinChainParams truth = burgers();
  const CreepData d = synthetic(truth, 10.0, 400, 0.01, 7);
  const CreepFit f = fitCreep(d, CreepFitOptions{1, true, true});
  expectWithin(f.params.k0, f.se_k0, truth.k0, "k0");
  expectWithin(f.params.c0, f.se_c0, truth.c0, "c0");
  expectWithin(f.params.k[0], f.se_k[0], truth.k[0], "k1");
  expectWithin(f.params.c[0], f.se_c[0], truth.c[0], "c1");
  // The residual is the noise: 1 % of u_max within 10 %.
  const double u_max = 100.0 * creepCompliance(truth, 10.0);
  EXPECT_NEAR(f.rms_residual, 0.01 * u_max, 0.1 * 0.01 * u_max);
  // And the errors are not vacuous: each below 20 % of its value.
  EXPECT_LT(f.se_k0, 0.2 * truth.k0);
  EXPECT_LT(f.se_c[0], 0.2 * truth.c[0]);
}

TEST(CreepFit, RecoversATwoUnitChainWithinTheStandardErrors) {
  KelvinChainParams truth;
  truth.k0 = 2.0e4;
  truth.addUnit(1.0e4, 2.0e3);  // tau = 0.2 s
  truth.addUnit(5.0e3, 2.0e4);  // tau = 4 s
  const CreepData d = synthetic(truth, 20.0, 800, 0.002, 11);
  const CreepFit f = fitCreep(d, CreepFitOptions{2, false, true});
  // The units come out in the order of their start times (log-spaced, ascending).
  expectWithin(f.params.k0, f.se_k0, truth.k0, "k0");
  for (int i = 0; i < 2; ++i) {
    expectWithin(f.params.k[static_cast<size_t>(i)], f.se_k[static_cast<size_t>(i)],
                 truth.k[static_cast<size_t>(i)], "k_i");
    expectWithin(f.params.c[static_cast<size_t>(i)], f.se_c[static_cast<size_t>(i)],
                 truth.c[static_cast<size_t>(i)], "c_i");
  }
}

TEST(CreepFit, WellPosedFitsHaveNoWarnings) {
  const KelvinChainParams truth = burgers();
  const CreepFit f = fitCreep(synthetic(truth, 10.0, 400, 0.01, 7), CreepFitOptions{1, true, true});
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
}

TEST(CreepFit, UnitsTheDataDoNotNeedAreFlagged) {
  // Three units on fixed log-spaced times fitted to a one-unit curve: the units the data cannot
  // tell apart come out with a negligible share of the compliance or a standard error above their
  // value, and each such parameter gets a warning naming it.
  const KelvinChainParams truth = burgers();
  const CreepFit f =
      fitCreep(synthetic(truth, 10.0, 400, 0.01, 7), CreepFitOptions{3, true, false});
  ASSERT_FALSE(f.warnings.empty());
  for (const std::string& w : f.warnings)
    EXPECT_TRUE(w.find("not determined") != std::string::npos ||
                w.find("fewer units") != std::string::npos)
        << w;
}

TEST(CreepFit, NoiseFreeBurgersIsFittedToRoundOff) {
  const KelvinChainParams truth = burgers();
  const CreepFit f = fitCreep(synthetic(truth, 10.0, 200, 0.0, 1), CreepFitOptions{});
  EXPECT_NEAR(f.params.k0, truth.k0, 1e-6 * truth.k0);
  EXPECT_NEAR(f.params.c0, truth.c0, 1e-6 * truth.c0);
  EXPECT_NEAR(f.params.k[0], truth.k[0], 1e-6 * truth.k[0]);
  EXPECT_NEAR(f.params.c[0], truth.c[0], 1e-6 * truth.c[0]);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("creep_fit_test_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string errorOf(const std::string& path) {
  try {
    readCreepCsv(path);
  } catch (const subgrade::InputError& e) {
    return e.what();
  }
  return {};
}

TEST(CreepFit, BadFilesGetOneLineEach) {
  EXPECT_NE(errorOf(writeFile("hdr.csv", "t,u,F\n0,1,2\n")).find("header"), std::string::npos);
  const std::string m = errorOf(writeFile(
      "rows.csv",
      "t_s,displacement_m,load_N\n0,0.001,100\n0.2,nan,100\n0.3,0.002,100\n0.25,0.003,100\n"));
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;  // NaN
  EXPECT_NE(m.find("line 5"), std::string::npos) << m;  // t not increasing
  EXPECT_NE(
      errorOf(writeFile("one.csv", "t_s,displacement_m,load_N\n0,0.001,100\n")).find("too few"),
      std::string::npos);
  EXPECT_NE(errorOf(writeFile("load.csv", "t_s,displacement_m,load_N\n0,0.001,100\n1,0.002,150\n"))
                .find("constant"),
            std::string::npos);
  EXPECT_TRUE(
      errorOf(writeFile("good.csv", "t_s,displacement_m,load_N\n0,0.001,100\n1,0.002,100\n"))
          .empty());
}

}  // namespace
