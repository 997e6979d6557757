// Tests of the Burgers element against closed forms derived here, independently of the stepper's
// matrix exponential: creep compliance, relaxation modulus, ramp, complex stiffness, plus stability
// at large dt, measured convergence order, validation messages and model classification.
#include "rheology/burgers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace {

using subgrade::InputError;
using subgrade::rheology::BurgersModel;
using subgrade::rheology::BurgersParams;
using subgrade::rheology::BurgersState;
using subgrade::rheology::BurgersStepper;
using subgrade::rheology::classify;
using subgrade::rheology::modelName;
using subgrade::rheology::validate;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

// One parameter set per supported model, round numbers of the paper's magnitude (k ~ 1e4 N/m,
// c ~ 1e3 N s/m). Fields: k1, c1, k2, c2.
struct ModelCase {
  const char* name;
  BurgersParams p;
  BurgersModel model;
};

const ModelCase kCases[] = {
    {"Elastic", {1.0e4, -1.0, 1.0e4, -1.0}, BurgersModel::Elastic},
    {"Maxwell", {1.0e4, 2.0e3, 1.0e4, -1.0}, BurgersModel::Maxwell},  // tau = c1/k1 = 0.2 s
    {"Zener", {1.0e4, -1.0, 1.0e4, 1.0e3}, BurgersModel::Zener},      // paper §2.2.2, tau = 0.05 s
    {"Burgers", {1.0e4, 5.0e3, 2.0e4, 1.0e3}, BurgersModel::Burgers},  // tau = 0.77 s and 0.033 s
    {"KelvinVoigt", {kInf, -1.0, 1.0e4, 1.0e3}, BurgersModel::KelvinVoigt},  // tau = c2/k2 = 0.1 s
    {"Dashpot", {kInf, 2.0e3, 1.0e4, -1.0}, BurgersModel::Maxwell},  // rigid spring: F = c1 du/dt
    {"DashpotKelvinVoigt", {kInf, 5.0e3, 1.0e4, 1.0e3}, BurgersModel::Burgers},  // tau = 0.6 s
};

// gtest prints the parameter by name instead of its bytes.
void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }

std::string sci(double v) {
  std::ostringstream os;
  os.precision(3);
  os << std::scientific << v;
  return os.str();
}

bool rigidSpring(const BurgersParams& p) { return std::isinf(p.k1); }

// ---------------------------------------------------------------------------------------------
// Closed forms (independent of the code under test).

// Creep compliance J(t) = u(t)/F0 under a force F0 applied at t = 0 to the relaxed element: the
// three parts are in series, so their compliances add (spring 1/k1, dashpot t/c1, Kelvin-Voigt
// (1 - exp(-k2 t/c2))/k2).
double creepCompliance(const BurgersParams& p, double t) {
  double j = 0.0;
  if (!rigidSpring(p)) j += 1.0 / p.k1;
  if (p.c1 > 0.0) j += t / p.c1;
  if (p.c2 > 0.0) j += -std::expm1(-p.k2 * t / p.c2) / p.k2;
  return j;
}

// Relaxation modulus G(t) = F(t)/u0 after a step u0 at t = 0, written as
//   G(t) = eta delta(t) + g0 + sum_i a_i exp(r_i t),
// with the state right after the step (s0, z0 per unit u0).
struct Relaxation {
  double eta = 0.0;  // impulse per unit step [N s/m] (only with a rigid Maxwell spring)
  double g0 = 0.0;   // long-time stiffness [N/m]
  int n = 0;
  double a[2] = {0.0, 0.0};   // [N/m]
  double r[2] = {0.0, 0.0};   // [1/s], negative
  double s0 = 0.0, z0 = 0.0;  // state at t = 0+ per unit u0 [-]

  double modulus(double t) const {
    double g = g0;
    for (int i = 0; i < n; ++i) g += a[i] * std::exp(r[i] * t);
    return g;
  }
  // Force under the ramp u = v t from rest, per unit v: eta + integral_0^t G.
  double rampForce(double t) const {
    double f = eta + g0 * t;
    for (int i = 0; i < n; ++i) f += a[i] * std::expm1(r[i] * t) / r[i];
    return f;
  }
};

Relaxation relaxation(const ModelCase& c) {
  const BurgersParams& p = c.p;
  Relaxation rel;
  const std::string name = c.name;
  if (name == "Elastic") {
    rel.g0 = p.k1;
  } else if (name == "Maxwell") {
    rel.n = 1;
    rel.a[0] = p.k1;
    rel.r[0] = -p.k1 / p.c1;
  } else if (name == "Zener") {
    // Zener: F = u0 [k1 k2/(k1+k2) + k1^2/(k1+k2) exp(-(k1+k2) t/c2)].
    rel.g0 = p.k1 * p.k2 / (p.k1 + p.k2);
    rel.n = 1;
    rel.a[0] = p.k1 * p.k1 / (p.k1 + p.k2);
    rel.r[0] = -(p.k1 + p.k2) / p.c2;
  } else if (name == "Burgers") {
    // Textbook Burgers operator form F + p1 F' + p2 F'' = q1 u' + q2 u'' with
    // p1 = c1/k1 + c1/k2 + c2/k2, p2 = c1 c2/(k1 k2), q1 = c1, q2 = c1 c2/k2. For a step u0:
    // F(0+) = (q2/p2) u0 = k1 u0, and integrating once across t = 0: p2 F'(0+) + p1 F(0+) = q1 u0.
    // F(t) = A1 exp(r1 t) + A2 exp(r2 t), r the roots of p2 r^2 + p1 r + 1 = 0; F(inf) = 0.
    const double p1 = p.c1 / p.k1 + p.c1 / p.k2 + p.c2 / p.k2;
    const double p2 = p.c1 * p.c2 / (p.k1 * p.k2);
    const double q1 = p.c1;
    const double disc = std::sqrt(p1 * p1 - 4.0 * p2);
    const double r1 = (-p1 - disc) / (2.0 * p2);
    const double r2 = 2.0 / (-p1 - disc);  // = (-p1 + disc)/(2 p2) without cancellation
    const double f0 = p.k1;
    const double df0 = (q1 - p1 * p.k1) / p2;
    rel.n = 2;
    rel.r[0] = r1;
    rel.r[1] = r2;
    rel.a[0] = (df0 - r2 * f0) / (r1 - r2);
    rel.a[1] = f0 - rel.a[0];
  } else if (name == "KelvinVoigt") {
    // F = k2 u + c2 u': impulse c2, then k2.
    rel.eta = p.c2;
    rel.g0 = p.k2;
    rel.z0 = 1.0;
  } else if (name == "Dashpot") {
    rel.eta = p.c1;
    rel.s0 = 1.0;
  } else if (name == "DashpotKelvinVoigt") {
    // The step is taken by the two dashpots alone (an impulse I: c1 ds = c2 dz = I, s + z = u0), so
    // z(0+) = u0 c1/(c1+c2). Then F = -c1 z' = k2 z + c2 z' gives z ~ exp(-k2 t/(c1+c2)) and
    // F = c1 k2 z/(c1+c2).
    const double cs = p.c1 + p.c2;
    rel.eta = p.c1 * p.c2 / cs;
    rel.n = 1;
    rel.a[0] = p.c1 * p.c1 * p.k2 / (cs * cs);
    rel.r[0] = -p.k2 / cs;
    rel.z0 = p.c1 / cs;
    rel.s0 = p.c2 / cs;
  }
  return rel;
}

// Shortest time constant [s] of a model (smallest |1/r| of its relaxation exponentials, or the
// Kelvin-Voigt retardation time); 0 for the models without one.
double shortestTimeConstant(const ModelCase& c) {
  const Relaxation rel = relaxation(c);
  double tau = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rel.n; ++i) tau = std::min(tau, -1.0 / rel.r[i]);
  if (c.p.c2 > 0.0) tau = std::min(tau, c.p.c2 / c.p.k2);
  return std::isinf(tau) ? 0.0 : tau;
}

// Longest time constant [s] (for how long transients last).
double longestTimeConstant(const ModelCase& c) {
  const Relaxation rel = relaxation(c);
  double tau = 0.0;
  for (int i = 0; i < rel.n; ++i) tau = std::max(tau, -1.0 / rel.r[i]);
  if (c.p.c2 > 0.0) tau = std::max(tau, c.p.c2 / c.p.k2);
  return tau;
}

// Complex stiffness K* = 1/J*, J* = 1/k1 + 1/(i w c1) + 1/(k2 + i w c2), parts switched off
// dropped.
std::complex<double> complexStiffness(const BurgersParams& p, double omega) {
  const std::complex<double> i(0.0, 1.0);
  std::complex<double> j = 0.0;
  if (!rigidSpring(p)) j += 1.0 / p.k1;
  if (p.c1 > 0.0) j += 1.0 / (i * omega * p.c1);
  if (p.c2 > 0.0) j += 1.0 / (p.k2 + i * omega * p.c2);
  return 1.0 / j;
}

// Steady state under u = U sin(w t) = Im(U e^{iwt}) at t = 0: phasors F = K* U, s = F/(i w c1),
// z = F/(k2 + i w c2); the state is their imaginary part.
BurgersState sinusoidSteadyState(const BurgersParams& p, double amplitude, double omega) {
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> f = complexStiffness(p, omega) * amplitude;
  BurgersState st;
  if (p.c1 > 0.0) st.s = (f / (i * omega * p.c1)).imag();
  if (p.c2 > 0.0) st.z = (f / (p.k2 + i * omega * p.c2)).imag();
  st.u_prev = 0.0;
  return st;
}

// Max |F_n - F_exact(t_n)| / |F*| over two periods of u = U sin(w t), started in the steady state.
double sinusoidError(const ModelCase& c, double omega, int steps_per_period) {
  const double amplitude = 1.0e-3;
  const double period = 2.0 * kPi / omega;
  const double dt = period / steps_per_period;
  const BurgersStepper stepper(c.p, dt);
  BurgersState st = sinusoidSteadyState(c.p, amplitude, omega);
  const std::complex<double> f_hat = complexStiffness(c.p, omega) * amplitude;
  double err = 0.0;
  for (int n = 1; n <= 2 * steps_per_period; ++n) {
    const double t = n * dt;
    const double f = stepper.step(st, amplitude * std::sin(omega * t));
    const double f_exact = (f_hat * std::exp(std::complex<double>(0.0, omega * t))).imag();
    err = std::max(err, std::abs(f - f_exact));
  }
  return err / std::abs(f_hat);
}

// Force-controlled creep: each step solve the affine F(u) = F0 for u. Started from the exact state
// at t = 0+ (instantaneous elastic response u = F0/k1; u = 0 with a rigid spring). Returns the max
// |u_n - F0 J(t_n)| over [0, t_end] relative to F0 J(t_end); optionally the final u.
double creepError(const ModelCase& c, double dt, double t_end, double* u_end = nullptr) {
  const double f0 = 100.0;
  const BurgersStepper stepper(c.p, dt);
  BurgersState st;
  st.u_prev = f0 * creepCompliance(c.p, 0.0);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  double err = 0.0;
  double u = st.u_prev;
  for (int n = 1; n <= steps; ++n) {
    u = (f0 - stepper.peek(st, 0.0)) / stepper.effectiveStiffness();
    const double f = stepper.step(st, u);
    EXPECT_NEAR(f, f0, 1e-9 * f0) << "the solved u must give F0 (F is affine in u)";
    err = std::max(err, std::abs(u - f0 * creepCompliance(c.p, n * dt)));
  }
  if (u_end != nullptr) *u_end = u;
  return err / (f0 * creepCompliance(c.p, steps * dt));
}

class BurgersModels : public ::testing::TestWithParam<ModelCase> {};

std::string caseName(const ::testing::TestParamInfo<ModelCase>& info) { return info.param.name; }

// ---------------------------------------------------------------------------------------------

TEST_P(BurgersModels, ClassifiesAsItsModel) {
  const ModelCase& c = GetParam();
  EXPECT_TRUE(validate(c.p).empty());
  EXPECT_EQ(classify(c.p), c.model);
  EXPECT_EQ(BurgersStepper(c.p, 1e-3).model(), c.model);
}

TEST_P(BurgersModels, RelaxationMatchesClosedFormToRoundOff) {
  // A held displacement is linear (constant) over every step, for which the propagator is exact:
  // the only error is round-off, accumulated over the steps (~1e-16 per step, 400 steps), hence
  // 1e-12 of the initial force. Run at a small and at a huge step (100 x shortest time constant).
  const ModelCase& c = GetParam();
  const Relaxation rel = relaxation(c);
  const double u0 = 2.0e-3;
  const double tau = shortestTimeConstant(c) > 0.0 ? shortestTimeConstant(c) : 0.1;
  for (double dt : {tau / 50.0, 100.0 * tau}) {
    const BurgersStepper stepper(c.p, dt);
    BurgersState st{rel.s0 * u0, rel.z0 * u0, u0};
    const double scale = std::abs(rel.modulus(0.0) * u0) + 1e-300;
    for (int n = 1; n <= 400; ++n) {
      const double f = stepper.step(st, u0);
      ASSERT_NEAR(f, rel.modulus(n * dt) * u0, 1e-12 * scale) << "dt " << dt << " step " << n;
    }
  }
}

TEST_P(BurgersModels, RampMatchesClosedFormToRoundOff) {
  // u = v t is linear over every step: the scheme is exact, also with a rigid Maxwell spring (its
  // displacement rate is the exact one). Tolerance: round-off only, 1e-12 of the largest force plus
  // the cancellation in the affine force, ~eps (|fu1| + |fu0|) |u| (it matters for the rate terms
  // c/dt of a rigid spring: measured 7e-13 of the force for the pure dashpot at dt = 1 ms).
  const ModelCase& c = GetParam();
  const Relaxation rel = relaxation(c);
  const double v = 1.0e-2;
  for (double dt : {1.0e-3, 0.1}) {
    const BurgersStepper stepper(c.p, dt);
    BurgersState st;
    const int steps = static_cast<int>(std::lround(2.0 / dt));
    const double scale = std::abs(v * rel.rampForce(2.0)) + std::abs(v * rel.eta);
    const double cancel =
        8.0 * std::numeric_limits<double>::epsilon() * stepper.effectiveStiffness() * v * 2.0;
    for (int n = 1; n <= steps; ++n) {
      const double f = stepper.step(st, v * n * dt);
      ASSERT_NEAR(f, v * rel.rampForce(n * dt), 1e-12 * scale + cancel)
          << "dt " << dt << " step " << n;
    }
  }
}

TEST_P(BurgersModels, CreepMatchesClosedForm) {
  // Force control at dt = tau_min/100 over 5 longest time constants. Finite k1: second order,
  // measured 3.8e-7 (Zener) and 4.8e-8 (Burgers) relative; 1e-5 leaves margin and still fails a
  // first-order scheme (~ (dt/tau)/2 = 5e-3). With a rigid spring the rate is the step average,
  // first order: measured 1.8e-3 (Kelvin-Voigt), 3.0e-4 (dashpot + Kelvin-Voigt); tolerance 1e-2.
  // Elastic, Maxwell (u piecewise linear after the jump) and the pure dashpot are exact: 1e-12.
  const ModelCase& c = GetParam();
  const double tau = shortestTimeConstant(c) > 0.0 ? shortestTimeConstant(c) : 0.1;
  const double t_end = 5.0 * std::max(longestTimeConstant(c), tau);
  const double err = creepError(c, tau / 100.0, t_end);
  const std::string name = c.name;
  const bool exact = name == "Elastic" || name == "Maxwell" || name == "Dashpot";
  const double tol = exact ? 1e-12 : (rigidSpring(c.p) ? 1e-2 : 1e-5);
  EXPECT_LT(err, tol);
  RecordProperty("creep_rel_error", sci(err));
}

TEST_P(BurgersModels, SinusoidReachesStorageAndLossStiffnessFromRest) {
  // u = U sin(w t) from rest, w = 2 pi x 2 rad/s, 2000 steps a period; after 30 longest time
  // constants (transients below e^-30) the first Fourier coefficients of F over one period give
  // storage and loss stiffness. Discretisation: finite k1 second order, below (w dt)^2 = 1e-5 of
  // |K*| (measured <= 4.4e-7), tolerance 5e-6; rigid spring first order, the rate lags half a step,
  // w dt/2 = 1.6e-3 of |K*| in the storage part (measured 1.2e-3 to 1.6e-3), tolerance 3e-3.
  const ModelCase& c = GetParam();
  const double omega = 2.0 * kPi * 2.0;
  const int per_period = 2000;
  const double period = 2.0 * kPi / omega;
  const double dt = period / per_period;
  const double amplitude = 1.0e-3;
  const int periods_settle =
      static_cast<int>(std::ceil(30.0 * longestTimeConstant(c) / period)) + 1;
  const BurgersStepper stepper(c.p, dt);
  BurgersState st;
  long n = 0;
  for (int k = 0; k < periods_settle * per_period; ++k) {
    ++n;
    stepper.step(st, amplitude * std::sin(omega * static_cast<double>(n) * dt));
  }
  double a_sin = 0.0, a_cos = 0.0;
  for (int k = 0; k < per_period; ++k) {
    ++n;
    const double ph = omega * static_cast<double>(n) * dt;
    const double f = stepper.step(st, amplitude * std::sin(ph));
    ASSERT_TRUE(std::isfinite(f));
    a_sin += f * std::sin(ph);
    a_cos += f * std::cos(ph);
  }
  // F = U (K' sin + K'' cos): uniform sampling over a whole period makes sin/cos orthogonal.
  const double storage = 2.0 * a_sin / (per_period * amplitude);
  const double loss = 2.0 * a_cos / (per_period * amplitude);
  const std::complex<double> k = complexStiffness(c.p, omega);
  const double tol = (rigidSpring(c.p) ? 3e-3 : 5e-6) * std::abs(k);
  EXPECT_NEAR(storage, k.real(), tol);
  EXPECT_NEAR(loss, k.imag(), tol);
}

TEST_P(BurgersModels, SinusoidConvergesAtTheExpectedOrder) {
  // Started in the exact steady state, so the error is the discretisation error alone. Halving dt
  // four times from 20 steps a period: finite k1 measured order >= 1.9 (second order); rigid
  // Maxwell spring >= 0.95 (the force uses the step-average rate: first order for curved u, see
  // header); Elastic exact (round-off, 1e-13).
  const ModelCase& c = GetParam();
  const double omega = 2.0 * kPi * 2.0;
  std::vector<double> errs;
  for (int m = 20; m <= 320; m *= 2) errs.push_back(sinusoidError(c, omega, m));
  if (std::string(c.name) == "Elastic") {
    for (double e : errs) EXPECT_LT(e, 1e-13);
    return;
  }
  const double min_order = rigidSpring(c.p) ? 0.95 : 1.9;
  std::string orders;
  for (std::size_t i = 0; i + 1 < errs.size(); ++i) {
    const double order = std::log2(errs[i] / errs[i + 1]);
    orders += sci(order) + " ";
    EXPECT_GE(order, min_order) << "error " << errs[i] << " -> " << errs[i + 1];
  }
  RecordProperty("sinusoid_orders", orders);
  RecordProperty("sinusoid_error_320", sci(errs.back()));
}

TEST_P(BurgersModels, StableAndCorrectLimitAtHundredTimesShortestTimeConstant) {
  // dt = 100 tau_min: force-controlled creep stays finite and bounded by its exact envelope, and
  // ends at the right place. Models with a finite creep limit (Zener, Kelvin-Voigt, Elastic) reach
  // F0 J(inf) to 1e-9 (the error decays by >= e^-1 per step, 50 steps). Models with a Maxwell
  // dashpot must creep at the exact rate F0/c1 (to 1e-9) once the fast part has settled.
  const ModelCase& c = GetParam();
  const double tau = shortestTimeConstant(c) > 0.0 ? shortestTimeConstant(c) : 0.1;
  const double dt = 100.0 * tau;
  const double f0 = 100.0;
  const BurgersStepper stepper(c.p, dt);
  BurgersState st;
  st.u_prev = f0 * creepCompliance(c.p, 0.0);
  const int steps = 50;
  double u = st.u_prev, u_before = u;
  for (int n = 1; n <= steps; ++n) {
    u_before = u;
    u = (f0 - stepper.peek(st, 0.0)) / stepper.effectiveStiffness();
    stepper.step(st, u);
    ASSERT_TRUE(std::isfinite(u) && std::isfinite(st.s) && std::isfinite(st.z));
    // Bounded: never beyond twice the exact creep at that time.
    ASSERT_LE(std::abs(u), 2.0 * f0 * creepCompliance(c.p, n * dt)) << "step " << n;
  }
  if (c.p.c1 > 0.0) {
    EXPECT_NEAR((u - u_before) / dt, f0 / c.p.c1, 1e-9 * f0 / c.p.c1);
    // The offset: in the first step u is linear while the exact creep of the fast parts is not, so
    // dashpot c1 may miss at most one step's worth of creep, F0 dt/c1 (Burgers: measured 7 % of
    // it).
    EXPECT_NEAR(u, f0 * creepCompliance(c.p, steps * dt), f0 * dt / c.p.c1);
  } else {
    const double u_inf = f0 * creepCompliance(c.p, 1e30);
    EXPECT_NEAR(u, u_inf, 1e-9 * u_inf);
  }
  // Displacement driven: a random bounded sequence gives bounded forces, no NaN.
  BurgersState st2;
  std::uint64_t seed = 12345;
  double fmax = 0.0;
  for (int n = 0; n < 1000; ++n) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u_n = 1e-3 * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
    fmax = std::max(fmax, std::abs(stepper.step(st2, u_n)));
  }
  ASSERT_TRUE(std::isfinite(fmax));
  // |F| <= (|fu1| + |fu0|) |u|max + state terms: bounded by a few effective stiffnesses x 1e-3.
  EXPECT_LT(fmax, 10.0 * stepper.effectiveStiffness() * 1e-3);
}

INSTANTIATE_TEST_SUITE_P(AllModels, BurgersModels, ::testing::ValuesIn(kCases), caseName);

// ---------------------------------------------------------------------------------------------

TEST(BurgersStepper, CreepConvergesAtSecondOrderWithFiniteSpring) {
  // Force-controlled creep (u curved, Zener and Burgers) over 0.5 s, dt = 10, 5, 2.5, 1.25 ms:
  // second order measured (>= 1.9). Kelvin-Voigt under force control is backward Euler: >= 0.95.
  for (const char* name : {"Zener", "Burgers", "KelvinVoigt", "DashpotKelvinVoigt"}) {
    const ModelCase* c = nullptr;
    for (const auto& k : kCases) {
      if (std::string(k.name) == name) c = &k;
    }
    ASSERT_NE(c, nullptr);
    std::vector<double> errs;
    for (double dt = 1e-2; dt > 1e-3; dt /= 2.0) errs.push_back(creepError(*c, dt, 0.5));
    const double min_order = rigidSpring(c->p) ? 0.95 : 1.9;
    for (std::size_t i = 0; i + 1 < errs.size(); ++i) {
      EXPECT_GE(std::log2(errs[i] / errs[i + 1]), min_order)
          << name << " " << errs[i] << " -> " << errs[i + 1];
    }
  }
}

TEST(BurgersStepper, PeekDoesNotAdvanceAndMatchesStep) {
  const BurgersParams p{1.0e4, 5.0e3, 2.0e4, 1.0e3};
  const BurgersStepper stepper(p, 1e-3);
  BurgersState st{1e-4, -2e-4, 3e-4};
  const BurgersState before = st;
  const double f_peek = stepper.peek(st, 5e-4);
  EXPECT_EQ(st.s, before.s);
  EXPECT_EQ(st.z, before.z);
  EXPECT_EQ(st.u_prev, before.u_prev);
  EXPECT_EQ(stepper.step(st, 5e-4), f_peek);
  EXPECT_EQ(st.u_prev, 5e-4);
  EXPECT_NE(st.s, before.s);
  EXPECT_NE(st.z, before.z);
}

TEST(BurgersStepper, ForceIsAffineInDisplacementWithEffectiveStiffness) {
  // peek(u) - peek(0) = effectiveStiffness() u for every model (to round-off, 1e-12 relative).
  for (const auto& c : kCases) {
    const BurgersStepper stepper(c.p, 1e-3);
    const BurgersState st{rigidSpring(c.p) ? 1e-4 : 2e-5, 1e-4, 2e-4};
    const double k = stepper.effectiveStiffness();
    EXPECT_NEAR(stepper.peek(st, 3e-4) - stepper.peek(st, 0.0), 3e-4 * k, 1e-12 * 3e-4 * k)
        << c.name;
  }
}

TEST(BurgersStepper, EffectiveStiffnessHasTheRightLimits) {
  const BurgersParams elastic{1.0e4, -1.0, 1.0e4, -1.0};
  EXPECT_EQ(BurgersStepper(elastic, 1e-3).effectiveStiffness(), 1.0e4);
  // Short step: the dashpots cannot move, F jumps with the Maxwell spring: k1 (1 - O(dt/tau)).
  const BurgersParams burgers{1.0e4, 5.0e3, 2.0e4, 1.0e3};
  EXPECT_NEAR(BurgersStepper(burgers, 1e-9).effectiveStiffness(), 1.0e4, 1e-4 * 1.0e4);
  // Long step on Zener: the static series stiffness k1 k2/(k1+k2) plus a viscous part ~ c2/dt.
  const BurgersParams zener{1.0e4, -1.0, 1.0e4, 1.0e3};
  EXPECT_NEAR(BurgersStepper(zener, 1e6).effectiveStiffness(), 5.0e3, 1e-5 * 5.0e3);
  // Kelvin-Voigt: F = k2 u + c2 (u - u_prev)/dt exactly.
  const BurgersParams kv{kInf, -1.0, 1.0e4, 1.0e3};
  EXPECT_DOUBLE_EQ(BurgersStepper(kv, 1e-3).effectiveStiffness(), 1.0e4 + 1.0e3 / 1e-3);
}

TEST(BurgersStepper, NoOneStepLag) {
  // The force at the end of a step belongs to the displacement at the end of it: the first step of
  // a Zener element from rest to u carries nearly k1 u (a lagged scheme would report 0).
  const BurgersParams zener{1.0e4, -1.0, 1.0e4, 1.0e3};
  const BurgersStepper stepper(zener, 1e-6);
  BurgersState st;
  // Exact for a ramp 0 -> u over dt: k1 u (1 - dt k1/(2 c2) + ...), 1e-5 relative here.
  EXPECT_NEAR(stepper.step(st, 1e-3), 10.0, 1e-4);
}

// ---------------------------------------------------------------------------------------------

std::vector<std::string> problemsOf(double k1, double c1, double k2, double c2) {
  return validate(BurgersParams{k1, c1, k2, c2});
}

TEST(BurgersValidate, RejectsBadMaxwellSpring) {
  EXPECT_EQ(problemsOf(-5.0, -1.0, 1e4, -1.0),
            std::vector<std::string>{
                "k1 [N/m] = -5 is invalid: allowed > 0 (inf for a rigid Maxwell spring)"});
  EXPECT_EQ(problemsOf(0.0, -1.0, 1e4, -1.0),
            std::vector<std::string>{
                "k1 [N/m] = 0 is invalid: allowed > 0 (inf for a rigid Maxwell spring)"});
  EXPECT_EQ(problemsOf(kNaN, -1.0, 1e4, -1.0),
            std::vector<std::string>{
                "k1 [N/m] = nan is invalid: allowed > 0 (inf for a rigid Maxwell spring)"});
  EXPECT_EQ(problemsOf(-kInf, -1.0, 1e4, -1.0),
            std::vector<std::string>{
                "k1 [N/m] = -inf is invalid: allowed > 0 (inf for a rigid Maxwell spring)"});
}

TEST(BurgersValidate, RejectsZeroNanAndInfiniteDashpots) {
  const std::string c1_tail =
      " is invalid: allowed finite > 0 (Maxwell dashpot on) or < 0 (Maxwell dashpot off; "
      "use a negative value to switch it off)";
  const std::string c2_tail =
      " is invalid: allowed finite > 0 (Kelvin-Voigt branch on) or < 0 (Kelvin-Voigt "
      "branch off; use a negative value to switch it off)";
  EXPECT_EQ(problemsOf(1e4, 0.0, 1e4, -1.0), std::vector<std::string>{"c1 [N s/m] = 0" + c1_tail});
  EXPECT_EQ(problemsOf(1e4, kNaN, 1e4, -1.0),
            std::vector<std::string>{"c1 [N s/m] = nan" + c1_tail});
  EXPECT_EQ(problemsOf(1e4, kInf, 1e4, -1.0),
            std::vector<std::string>{"c1 [N s/m] = inf" + c1_tail});
  EXPECT_EQ(problemsOf(1e4, -1.0, 1e4, 0.0), std::vector<std::string>{"c2 [N s/m] = 0" + c2_tail});
  EXPECT_EQ(problemsOf(1e4, -1.0, 1e4, kNaN),
            std::vector<std::string>{"c2 [N s/m] = nan" + c2_tail});
  // c2 = +inf counts as "on", so k2 is checked too (fine here).
  EXPECT_EQ(problemsOf(1e4, -1.0, 1e4, kInf),
            std::vector<std::string>{"c2 [N s/m] = inf" + c2_tail});
  // -inf is a negative value: switched off, valid.
  EXPECT_TRUE(problemsOf(1e4, -kInf, 1e4, -kInf).empty());
}

TEST(BurgersValidate, RejectsBadKelvinVoigtSpringOnlyWhenBranchOn) {
  const std::string tail =
      " is invalid while the Kelvin-Voigt branch is on (c2 > 0): allowed finite > 0";
  EXPECT_EQ(problemsOf(1e4, -1.0, 0.0, 1e3), std::vector<std::string>{"k2 [N/m] = 0" + tail});
  EXPECT_EQ(problemsOf(1e4, -1.0, -3.0, 1e3), std::vector<std::string>{"k2 [N/m] = -3" + tail});
  EXPECT_EQ(problemsOf(1e4, -1.0, kNaN, 1e3), std::vector<std::string>{"k2 [N/m] = nan" + tail});
  EXPECT_EQ(problemsOf(1e4, -1.0, kInf, 1e3), std::vector<std::string>{"k2 [N/m] = inf" + tail});
  EXPECT_TRUE(problemsOf(1e4, -1.0, kNaN, -1.0).empty()) << "k2 is unused while the branch is off";
  EXPECT_TRUE(problemsOf(1e4, 1e3, -1.0, -1.0).empty());
}

TEST(BurgersValidate, RejectsDashpotsWhoseTimeScaleVanishes) {
  // Found by the fuzz test: c2 = 5e-324 made k2/c2 infinite and the propagator non-finite.
  EXPECT_EQ(problemsOf(12500.0, -1.0, 6250.0, 5e-324),
            std::vector<std::string>{
                "c2 [N s/m] = 5e-324 is invalid: its time scale c2/k1 = 0 s is below "
                "1e-12 s; allowed c2 >= 1.25e-08 N s/m, or < 0 to switch it off"});
  EXPECT_EQ(problemsOf(1e4, 1e-20, 1e4, -1.0).size(), 1u);
  EXPECT_TRUE(problemsOf(1e4, 1e-7, 1e4, 1e-7).empty());  // 1e-11 s: a fast but real dashpot
  EXPECT_NO_THROW(BurgersStepper(BurgersParams{1e4, 1e-7, 1e4, 1e-7}, 1e-5));
}

TEST(BurgersValidate, RejectsRigidConstraint) {
  EXPECT_EQ(problemsOf(kInf, -1.0, 1e4, -2.0),
            std::vector<std::string>{
                "k1 [N/m] = inf is invalid with both dashpots off (c1 = -1, c2 = -2): that is a "
                "rigid constraint; allowed finite > 0 (elastic support), or inf with c1 > 0 or "
                "c2 > 0"});
  EXPECT_TRUE(problemsOf(kInf, 1e3, 1e4, -1.0).empty());
  EXPECT_TRUE(problemsOf(kInf, -1.0, 1e4, 1e3).empty());
  EXPECT_TRUE(problemsOf(kInf, 1e3, 1e4, 1e3).empty());
}

TEST(BurgersValidate, ReportsEveryProblemAtOnce) {
  EXPECT_EQ(problemsOf(-1.0, 0.0, -1.0, 0.0).size(), 3u);  // k1, c1, c2 (branch not on: k2 unused)
  EXPECT_EQ(problemsOf(kNaN, kNaN, 0.0, 1e3).size(), 3u);  // k1, c1, k2
}

TEST(BurgersStepper, ConstructorThrowsWithEveryProblem) {
  const BurgersParams good{1.0e4, -1.0, 1.0e4, 1.0e3};
  for (double dt : {0.0, -1e-3, kNaN, kInf}) {
    try {
      BurgersStepper s(good, dt);
      ADD_FAILURE() << "dt " << dt << " accepted";
    } catch (const InputError& e) {
      ASSERT_EQ(e.problems().size(), 1u);
      EXPECT_EQ(e.problems()[0].rfind("dt [s] = ", 0), 0u) << e.problems()[0];
      EXPECT_NE(e.problems()[0].find("allowed finite > 0"), std::string::npos);
    }
  }
  try {
    BurgersStepper s(BurgersParams{-1.0, 0.0, 1.0e4, -1.0}, -1.0);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 3u);  // k1, c1, dt
  }
}

TEST(BurgersClassify, NamesEveryModel) {
  EXPECT_EQ(classify({1e4, -1.0, 1e4, -1.0}), BurgersModel::Elastic);
  EXPECT_EQ(classify({1e4, 1e3, 1e4, -1.0}), BurgersModel::Maxwell);
  EXPECT_EQ(classify({1e4, -1.0, 1e4, 1e3}), BurgersModel::Zener);
  EXPECT_EQ(classify({1e4, 1e3, 1e4, 1e3}), BurgersModel::Burgers);
  EXPECT_EQ(classify({kInf, -1.0, 1e4, 1e3}), BurgersModel::KelvinVoigt);
  EXPECT_EQ(classify({kInf, 1e3, 1e4, -1.0}), BurgersModel::Maxwell);
  EXPECT_EQ(classify({kInf, 1e3, 1e4, 1e3}), BurgersModel::Burgers);
  EXPECT_STREQ(modelName(BurgersModel::Elastic), "elastic");
  EXPECT_STREQ(modelName(BurgersModel::Maxwell), "maxwell");
  EXPECT_STREQ(modelName(BurgersModel::KelvinVoigt), "kelvin-voigt");
  EXPECT_STREQ(modelName(BurgersModel::Zener), "zener");
  EXPECT_STREQ(modelName(BurgersModel::Burgers), "burgers");
}

}  // namespace
