// Tests of the generalized Kelvin (Prony) chain: N = 1 against the Burgers stepper bit for bit,
// creep against the Prony closed form (N = 3), the complex stiffness of steady harmonic motion
// against its closed form, stability at large dt, and the validation messages.
#include "rheology/kelvin_chain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "rheology/burgers.hpp"

namespace {

using subgrade::InputError;
using subgrade::rheology::BurgersParams;
using subgrade::rheology::BurgersState;
using subgrade::rheology::BurgersStepper;
using subgrade::rheology::complexStiffness;
using subgrade::rheology::creepCompliance;
using subgrade::rheology::fromBurgers;
using subgrade::rheology::KelvinChainParams;
using subgrade::rheology::KelvinChainState;
using subgrade::rheology::KelvinChainStepper;
using subgrade::rheology::validate;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Three retardation times a decade apart (0.01, 0.1, 1 s), a paper-sized series spring and a slow
// Maxwell dashpot (tau = 5 s).
KelvinChainParams threeUnits(bool maxwell) {
  KelvinChainParams p;
  p.k0 = 2.0e4;
  p.c0 = maxwell ? 1.0e5 : -1.0;
  p.addUnit(4.0e4, 4.0e2);
  p.addUnit(2.0e4, 2.0e3);
  p.addUnit(1.0e4, 1.0e4);
  return p;
}

TEST(KelvinChain, OneUnitGivesTheBurgersForcesBitForBit) {
  // The same parameter sets as the Burgers tests with finite k1 (elastic, Maxwell, Zener,
  // Burgers), over 20,000 steps of a random displacement history: every force and every state
  // variable identical in all 64 bits, because the chain builds the same 4 x 4 matrix exponential
  // and sums in the same order.
  const BurgersParams sets[] = {{1.0e4, -1.0, 1.0e4, -1.0},
                                {1.0e4, 2.0e3, 1.0e4, -1.0},
                                {1.0e4, -1.0, 1.0e4, 1.0e3},
                                {1.0e4, 5.0e3, 2.0e4, 1.0e3}};
  for (double dt : {1e-5, 3.7e-4, 0.5}) {
    for (const BurgersParams& b : sets) {
      const BurgersStepper ref(b, dt);
      const KelvinChainStepper chain(fromBurgers(b), dt);
      ASSERT_EQ(bits(ref.effectiveStiffness()), bits(chain.effectiveStiffness()));
      std::mt19937_64 rng(42);
      std::uniform_real_distribution<double> du(-1e-4, 1e-4);
      BurgersState sb;
      KelvinChainState sc;
      double u = 0.0;
      for (int n = 0; n < 20000; ++n) {
        u += du(rng);
        const double fb = ref.step(sb, u);
        const double fc = chain.step(sc, u);
        ASSERT_EQ(bits(fb), bits(fc)) << "dt " << dt << " c1 " << b.c1 << " c2 " << b.c2 << " step "
                                      << n << ": " << fb << " vs " << fc;
        ASSERT_EQ(bits(sb.s), bits(sc.s));
        ASSERT_EQ(bits(sb.z), bits(sc.z[0]));
      }
    }
  }
}

// Force-controlled creep: each step solve the affine F(u) = F0 for u, from the exact state at
// t = 0+ (only the spring deformed), and return the largest error against F0 J(t) relative to the
// final creep.
double creepError(const KelvinChainParams& p, double dt, double t_end) {
  const KelvinChainStepper stepper(p, dt);
  const double f0 = 100.0;
  KelvinChainState st;
  st.u_prev = f0 * creepCompliance(p, 0.0);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  double err = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const double u = (f0 - stepper.peek(st, 0.0)) / stepper.effectiveStiffness();
    stepper.step(st, u);
    err = std::max(err, std::abs(u - f0 * creepCompliance(p, n * dt)));
  }
  return err / (f0 * creepCompliance(p, steps * dt));
}

TEST(KelvinChain, CreepOfThreeUnitsMatchesTheProny) {
  // dt = tau_min / 1000 over 5 s; the scheme is second order (measured below), so the error is of
  // order (dt/tau_min)^2 = 1e-6 relative, inside the 1e-6 acceptance.
  for (bool maxwell : {false, true}) {
    const double err = creepError(threeUnits(maxwell), 1e-5, 5.0);
    EXPECT_LT(err, 1e-6) << "maxwell " << maxwell;
    RecordProperty(maxwell ? "creep_rel_error_maxwell" : "creep_rel_error", std::to_string(err));
  }
}

TEST(KelvinChain, CreepConvergesAtSecondOrder) {
  std::vector<double> errs;
  for (double dt = 4e-3; dt > 4e-4; dt /= 2.0)
    errs.push_back(creepError(threeUnits(true), dt, 1.0));
  for (size_t i = 1; i < errs.size(); ++i) {
    const double order = std::log2(errs[i - 1] / errs[i]);
    EXPECT_NEAR(order, 2.0, 0.25) << "refinement " << i;
  }
}

TEST(KelvinChain, HarmonicMotionMatchesTheComplexStiffness) {
  // u = U sin(omega t) at 2 Hz, 200 steps per period, run 30 s so that the slowest transient
  // (1 s) has died out (e^-30); then F = U (K' sin + K'' cos): fit over the last period by
  // projection. Discretisation error (dt omega)^2 ~ 1e-3 at second order is too coarse for 1e-5,
  // so dt = period / 4000 gives ~2.5e-6.
  KelvinChainParams p = threeUnits(false);
  p.c0 = 2.0e3;  // a Maxwell dashpot fast enough (c0/k0 = 0.1 s) for its start offset to decay
  const double f = 2.0, omega = 2.0 * std::numbers::pi * f, period = 1.0 / f;
  const int per = 4000;
  const double dt = period / per;
  const KelvinChainStepper stepper(p, dt);
  KelvinChainState st;
  const double amp = 1e-4;
  const int total = per * 60;
  double a = 0.0, b = 0.0;
  for (int n = 1; n <= total; ++n) {
    const double t = n * dt;
    const double force = stepper.step(st, amp * std::sin(omega * t));
    if (n > total - per) {
      a += force * std::sin(omega * t);
      b += force * std::cos(omega * t);
    }
  }
  const std::complex<double> k_num(2.0 * a / per / amp, 2.0 * b / per / amp);
  const std::complex<double> k_exact = complexStiffness(p, omega);
  EXPECT_LT(std::abs(k_num - k_exact) / std::abs(k_exact), 1e-5) << k_num << " vs " << k_exact;
}

TEST(KelvinChain, StableAtLargeSteps) {
  // dt = 1000 tau_min: the force stays bounded under a bounded displacement (|Phi| < 1).
  const KelvinChainStepper stepper(threeUnits(false), 10.0);
  KelvinChainState st;
  double fmax = 0.0;
  for (int n = 0; n < 1000; ++n) fmax = std::max(fmax, std::abs(stepper.step(st, 1e-3 * (n % 2))));
  EXPECT_TRUE(std::isfinite(fmax));
  EXPECT_LE(fmax, 2.0e4 * 1e-3 * 1.0001);  // never above the instantaneous k0 |u|
}

TEST(KelvinChain, ValidationListsEveryProblem) {
  KelvinChainParams p;
  p.k0 = kNaN;
  p.c0 = 0.0;
  p.addUnit(-1.0, 5.0);   // on with a bad spring
  p.addUnit(1.0e4, 0.0);  // ambiguous dashpot
  const std::vector<std::string> problems = validate(p);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("k0"), std::string::npos);
  EXPECT_NE(problems[1].find("c0"), std::string::npos);
  EXPECT_NE(problems[2].find("k1 (unit 1)"), std::string::npos);
  EXPECT_NE(problems[3].find("c2 (unit 2)"), std::string::npos);
  EXPECT_THROW(KelvinChainStepper(p, 1e-3), InputError);

  KelvinChainParams many;
  for (int i = 0; i < 9; ++i) many.addUnit(1.0, 1.0);
  ASSERT_EQ(validate(many).size(), 1u);
  EXPECT_NE(validate(many)[0].find("= 9"), std::string::npos);

  KelvinChainParams off_unit = threeUnits(false);
  off_unit.c[1] = -1.0;  // switched off: its k is ignored and its variable stays zero
  off_unit.k[1] = kNaN;
  EXPECT_TRUE(validate(off_unit).empty());
  const KelvinChainStepper s(off_unit, 1e-3);
  KelvinChainState st;
  for (int n = 0; n < 100; ++n) s.step(st, 1e-4);
  EXPECT_EQ(st.z[1], 0.0);
}

}  // namespace
