#include "reference/soft_contact_reference.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstddef>

#include "core/error.hpp"

namespace subgrade::reference {

namespace {

namespace odeint = boost::numeric::odeint;

// State of the DAE (2.3): x, x', y, y', z, plus the dissipated energy as a quadrature so that the
// energy balance can be checked (it feeds nothing back into the dynamics).
using State = std::array<double, 6>;
constexpr std::size_t kX = 0, kXDot = 1, kY = 2, kYDot = 3, kZ = 4, kDiss = 5;

// Largest number of samples a caller may ask for (each sample is 64 bytes).
constexpr double kMaxSamples = 1e7;
// Event times are refined on the dense-output interpolant to this bracket width [s].
constexpr double kEventTimeTol = 1e-13;
// The gap g = x - y is checked at this many equally spaced points of every accepted step, so that
// a double crossing inside one step (impossible here unless grazing) would still be seen.
constexpr int kScanPoints = 4;

// Right-hand side on one branch of Eq. (2.5): the branch is fixed for a whole stretch between
// events, so the integrator only ever sees a smooth (linear) system.
struct Rhs {
  const SoftContactParams* p;
  bool touching;

  void operator()(const State& s, State& ds, double /*t*/) const {
    const double R = touching ? p->k3 * (s[kX] - s[kY]) : 0.0;                 // Eq. (2.5)_2
    const double z_dot = ((p->k1 * s[kY]) - (p->k1 + p->k2) * s[kZ]) / p->c2;  // Eq. (2.3)_3
    ds[kX] = s[kXDot];
    ds[kXDot] = -R / p->m_I + p->g;  // Eq. (2.3)_1
    ds[kY] = s[kYDot];
    ds[kYDot] = R / p->m_II - (p->k1 / p->m_II) * (s[kY] - s[kZ]) + p->g;  // Eq. (2.3)_2
    ds[kZ] = z_dot;
    ds[kDiss] = p->c2 * z_dot * z_dot;  // power dissipated by the dashpot c2
  }
};

// True when the gap has the sign of the other branch: contact starts when x - y > 0, ends when
// x - y < 0 (at x - y = 0 both branches give R = 0, so either is right there).
bool switches(const State& s, bool touching) {
  const double gap = s[kX] - s[kY];
  return touching ? gap < 0.0 : gap > 0.0;
}

SoftContactSample makeSample(const SoftContactParams& p, double t, const State& s) {
  SoftContactSample out;
  out.t = t;
  out.x = s[kX];
  out.y = s[kY];
  out.z = s[kZ];
  out.R = p.k3 * std::max(s[kX] - s[kY], 0.0);  // Eq. (2.5)_2
  out.x_dot = s[kXDot];
  out.y_dot = s[kYDot];
  out.dissipated = s[kDiss];
  return out;
}

void requirePositive(Problems& problems, const char* name, double value, const char* unit) {
  if (!(std::isfinite(value) && value > 0.0)) {
    problems.add(std::string(name) + " = " + formatValue(value) + " " + unit +
                 ": must be finite and > 0");
  }
}

void requireFinite(Problems& problems, const char* name, double value, const char* unit) {
  if (!std::isfinite(value)) {
    problems.add(std::string(name) + " = " + formatValue(value) + " " + unit + ": must be finite");
  }
}

}  // namespace

int SoftContactSolution::contactEpisodes() const {
  return static_cast<int>(std::count_if(events.begin(), events.end(),
                                        [](const SoftContactEvent& e) { return e.touching; }));
}

std::vector<std::string> validateSoftContact(const SoftContactParams& p, double t_end,
                                             double sample_dt) {
  Problems problems;
  requirePositive(problems, "m_I", p.m_I, "kg");
  requirePositive(problems, "m_II", p.m_II, "kg");
  requirePositive(problems, "k1", p.k1, "N/m");
  requirePositive(problems, "k2", p.k2, "N/m");
  requirePositive(problems, "c2", p.c2, "N s/m");
  requirePositive(problems, "k3", p.k3, "N/m");
  requirePositive(problems, "g", p.g, "m/s^2");
  requireFinite(problems, "x0", p.x0, "m");
  requireFinite(problems, "v0", p.v0, "m/s");
  requirePositive(problems, "rel_tol", p.rel_tol, "");
  requirePositive(problems, "abs_tol", p.abs_tol, "");
  requirePositive(problems, "t_end", t_end, "s");
  requirePositive(problems, "sample_dt", sample_dt, "s");
  if (std::isfinite(t_end) && t_end > 0.0 && std::isfinite(sample_dt) && sample_dt > 0.0 &&
      t_end / sample_dt > kMaxSamples) {
    problems.add("t_end / sample_dt = " + formatValue(t_end / sample_dt) +
                 ": too many samples, must be <= " + formatValue(kMaxSamples));
  }
  return problems.items();
}

SoftContactSolution solveSoftContact(const SoftContactParams& p, double t_end, double sample_dt) {
  const auto problems = validateSoftContact(p, t_end, sample_dt);
  if (!problems.empty()) throw InputError(problems);

  // Samples at t_i = i * sample_dt up to t_end (the small allowance keeps t_end itself when
  // t_end / sample_dt is an integer up to rounding).
  const auto n_samples = static_cast<std::size_t>(std::floor(t_end / sample_dt + 1e-9)) + 1;
  const double t_last = std::max(t_end, static_cast<double>(n_samples - 1) * sample_dt);

  SoftContactSolution sol;
  sol.samples.reserve(n_samples);

  // Both bodies start at rest at their references (y = z = 0: the box is unloaded at t = 0).
  State s{p.x0, p.v0, 0.0, 0.0, 0.0, 0.0};
  bool touching = p.x0 > 0.0;
  sol.samples.push_back(makeSample(p, 0.0, s));
  std::size_t next = 1;

  auto stepper =
      odeint::make_dense_output(p.abs_tol, p.rel_tol, odeint::runge_kutta_dopri5<State>());
  // Initial step: a small fraction of the fastest period (the box on its springs); the controller
  // adapts from there.
  const double fastest_omega = std::sqrt((p.k1 + p.k3) / p.m_II + p.k3 / p.m_I);
  const double dt0 = std::min(1e-3 / fastest_omega, sample_dt);
  stepper.initialize(s, 0.0, dt0);

  // Emits every pending sample with t_i <= t_hi from the current step's interpolant.
  State tmp;
  auto emitUpTo = [&](double t_hi) {
    while (next < n_samples) {
      const double t_i = static_cast<double>(next) * sample_dt;
      if (t_i > t_hi) break;
      stepper.calc_state(t_i, tmp);
      sol.samples.push_back(makeSample(p, t_i, tmp));
      ++next;
    }
  };

  while (true) {
    const auto [t_a, t_b] = stepper.do_step(Rhs{&p, touching});
    ++sol.accepted_steps;

    // Look for the first scan point at which the gap has changed sign.
    double t_lo = t_a;
    double t_hi = t_a;
    bool found = false;
    for (int k = 1; k <= kScanPoints && !found; ++k) {
      t_lo = t_hi;
      t_hi = (k == kScanPoints) ? t_b : t_a + (t_b - t_a) * k / kScanPoints;
      if (k == kScanPoints) {
        tmp = stepper.current_state();
      } else {
        stepper.calc_state(t_hi, tmp);
      }
      found = switches(tmp, touching);
    }

    if (!found) {
      emitUpTo(t_b);
      if (t_b >= t_last) break;
      continue;
    }

    // Bisection on the interpolant; t_hi always holds a state already on the other side, so the
    // restart begins strictly (or exactly at zero) on the new branch.
    while (t_hi - t_lo > kEventTimeTol) {
      const double t_mid = 0.5 * (t_lo + t_hi);
      if (t_mid <= t_lo || t_mid >= t_hi) break;  // bracket at machine resolution
      stepper.calc_state(t_mid, tmp);
      if (switches(tmp, touching)) {
        t_hi = t_mid;
      } else {
        t_lo = t_mid;
      }
    }
    const double t_event = t_hi;
    if (t_event > t_last) {
      emitUpTo(t_last);
      break;
    }
    emitUpTo(t_event);
    if (t_event <= t_end) sol.events.push_back({t_event, !touching});

    // Restart exactly at the event on the other branch: no accepted step straddles a switch.
    State at_event;
    stepper.calc_state(t_event, at_event);
    touching = !touching;
    stepper.initialize(at_event, t_event, std::min(stepper.current_time_step(), t_b - t_a));
  }

  SUBGRADE_ASSERT(sol.samples.size() == n_samples, "every requested sample was produced");
  return sol;
}

double staticDisplacement(const SoftContactParams& p) {
  return p.m_I * p.g / p.k3 + (p.m_I + p.m_II) * p.g * (1.0 / p.k1 + 1.0 / p.k2);
}

}  // namespace subgrade::reference
