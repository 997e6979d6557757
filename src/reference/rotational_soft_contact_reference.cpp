#include "reference/rotational_soft_contact_reference.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "core/error.hpp"

namespace subgrade::reference {

namespace {

namespace odeint = boost::numeric::odeint;

// State: u (sphere centre height above the tilt axis), u', theta, theta', phi (the Kelvin-Voigt
// angle), plus the dissipated energy as a quadrature for the energy balance (it feeds nothing
// back).
using State = std::array<double, 6>;
constexpr std::size_t kU = 0, kUDot = 1, kTheta = 2, kThetaDot = 3, kPhi = 4, kDiss = 5;

constexpr double kMaxSamples = 1e7;
constexpr double kEventTimeTol = 1e-13;  // event bracket width on the interpolant [s]
constexpr int kScanPoints = 4;           // gap checks per accepted step

// The sphere centre in the tile's frame: p_y along the face across the axis, p_z above the axis.
// The overlap is r - (p_z - h); dOverlap/du and dOverlap/dtheta give the generalised contact
// loads (the contact is frictionless and the spring linear, so it has the potential k3 d^2 / 2).
struct Geometry {
  double p_y = 0.0, p_z = 0.0;
  double overlap = 0.0;   // [m], negative when apart
  double d_du = 0.0;      // dOverlap/du [-]
  double d_dtheta = 0.0;  // dOverlap/dtheta [m/rad]
};

Geometry geometry(const RotationalSoftContactParams& p, double u, double theta) {
  Geometry g;
  if (p.geometry == TiltGeometry::Exact) {
    // Rotate the centre (0, e, u) by -theta about x: the tile's frame.
    const double c = std::cos(theta), s = std::sin(theta);
    g.p_y = p.e * c + u * s;
    g.p_z = -p.e * s + u * c;
    g.d_du = -c;
    g.d_dtheta = g.p_y;
  } else {
    g.p_y = p.e;
    g.p_z = u - p.e * theta;
    g.d_du = -1.0;
    g.d_dtheta = p.e;
  }
  g.overlap = p.r + p.h - g.p_z;
  return g;
}

bool branchOn(const RotationalSoftContactParams& p) { return p.c2 > 0.0; }

// Right-hand side on one branch of the contact switch: fixed between events, so the integrator
// only sees a smooth system.
struct Rhs {
  const RotationalSoftContactParams* p;
  bool touching;

  void operator()(const State& s, State& ds, double /*t*/) const {
    const Geometry g = geometry(*p, s[kU], s[kTheta]);
    const double fn = touching ? p->k3 * g.overlap : 0.0;  // normal force, signed on its branch
    // Generalised forces of the contact potential k3 d^2 / 2: -k3 d dd/dq.
    const double f_u = -fn * g.d_du;
    const double m_c = -fn * g.d_dtheta;
    const double phi_dot =
        branchOn(*p) ? (p->k1 * (s[kTheta] - s[kPhi]) - p->k2 * s[kPhi]) / p->c2 : 0.0;
    const double m_s = -p->k1 * (s[kTheta] - s[kPhi]);  // the Maxwell spring carries the moment
    ds[kU] = s[kUDot];
    ds[kUDot] = f_u / p->m - p->g;
    ds[kTheta] = s[kThetaDot];
    ds[kThetaDot] = (m_c + m_s) / p->I;
    ds[kPhi] = phi_dot;
    ds[kDiss] = branchOn(*p) ? p->c2 * phi_dot * phi_dot : 0.0;
  }
};

bool switches(const RotationalSoftContactParams& p, const State& s, bool touching) {
  const double d = geometry(p, s[kU], s[kTheta]).overlap;
  return touching ? d < 0.0 : d > 0.0;
}

RotationalSoftContactSample makeSample(const RotationalSoftContactParams& p, double t,
                                       const State& s) {
  const Geometry g = geometry(p, s[kU], s[kTheta]);
  RotationalSoftContactSample out;
  out.t = t;
  out.u = s[kU];
  out.u_dot = s[kUDot];
  out.theta = s[kTheta];
  out.theta_dot = s[kThetaDot];
  out.phi = s[kPhi];
  out.overlap = std::max(g.overlap, 0.0);
  out.normal_force = p.k3 * out.overlap;
  out.contact_moment = -out.normal_force * g.d_dtheta;
  out.support_moment = -p.k1 * (s[kTheta] - s[kPhi]);
  out.dissipated = s[kDiss];
  if (out.overlap > 0.0 && (std::abs(g.p_y) > p.half_width || g.p_z <= p.h))
    throw std::runtime_error(
        "rotational soft contact: at t = " + formatValue(t) +
        " s the sphere's foot left the tile's top face (p_y = " + formatValue(g.p_y) +
        " m, p_z = " + formatValue(g.p_z) + " m); the model holds on the face only");
  return out;
}

void requirePos(Problems& pr, const char* name, double v, const char* unit) {
  if (!(std::isfinite(v) && v > 0.0))
    pr.add(std::string(name) + " = " + formatValue(v) + " " + unit + ": must be finite and > 0");
}

void requireFin(Problems& pr, const char* name, double v, const char* unit) {
  if (!std::isfinite(v))
    pr.add(std::string(name) + " = " + formatValue(v) + " " + unit + ": must be finite");
}

}  // namespace

int RotationalSoftContactSolution::contactEpisodes() const {
  return static_cast<int>(
      std::count_if(events.begin(), events.end(),
                    [](const RotationalSoftContactEvent& e) { return e.touching; }));
}

std::vector<std::string> validateRotationalSoftContact(const RotationalSoftContactParams& p,
                                                       double t_end, double sample_dt) {
  Problems pr;
  requirePos(pr, "m", p.m, "kg");
  requirePos(pr, "r", p.r, "m");
  requirePos(pr, "I", p.I, "kg m^2");
  requirePos(pr, "h", p.h, "m");
  requirePos(pr, "half_width", p.half_width, "m");
  requireFin(pr, "e", p.e, "m");
  if (std::isfinite(p.e) && std::isfinite(p.half_width) && std::abs(p.e) >= p.half_width)
    pr.add("e = " + formatValue(p.e) +
           " m: must lie on the face, |e| < half_width = " + formatValue(p.half_width) + " m");
  requirePos(pr, "k1", p.k1, "N m/rad");
  if (!(std::isfinite(p.c2) && p.c2 != 0.0))
    pr.add("c2 = " + formatValue(p.c2) + " N m s/rad: must be finite and > 0 (or < 0: branch off)");
  if (p.c2 > 0.0) requirePos(pr, "k2", p.k2, "N m/rad");
  requirePos(pr, "k3", p.k3, "N/m");
  requirePos(pr, "g", p.g, "m/s^2");
  requireFin(pr, "u0", p.u0, "m");
  requireFin(pr, "v0", p.v0, "m/s");
  requireFin(pr, "theta0", p.theta0, "rad");
  requireFin(pr, "omega0", p.omega0, "rad/s");
  requireFin(pr, "phi0", p.phi0, "rad");
  requirePos(pr, "rel_tol", p.rel_tol, "");
  requirePos(pr, "abs_tol", p.abs_tol, "");
  requirePos(pr, "t_end", t_end, "s");
  requirePos(pr, "sample_dt", sample_dt, "s");
  if (std::isfinite(t_end) && t_end > 0.0 && std::isfinite(sample_dt) && sample_dt > 0.0 &&
      t_end / sample_dt > kMaxSamples)
    pr.add("t_end / sample_dt = " + formatValue(t_end / sample_dt) +
           ": too many samples, must be <= " + formatValue(kMaxSamples));
  return pr.items();
}

RotationalSoftContactSolution solveRotationalSoftContact(const RotationalSoftContactParams& p,
                                                         double t_end, double sample_dt) {
  const auto problems = validateRotationalSoftContact(p, t_end, sample_dt);
  if (!problems.empty()) throw InputError(problems);

  const auto n_samples = static_cast<std::size_t>(std::floor(t_end / sample_dt + 1e-9)) + 1;
  const double t_last = std::max(t_end, static_cast<double>(n_samples - 1) * sample_dt);

  RotationalSoftContactSolution sol;
  sol.samples.reserve(n_samples);
  State s{p.u0, p.v0, p.theta0, p.omega0, branchOn(p) ? p.phi0 : 0.0, 0.0};
  bool touching = geometry(p, s[kU], s[kTheta]).overlap > 0.0;
  sol.samples.push_back(makeSample(p, 0.0, s));
  std::size_t next = 1;

  auto stepper =
      odeint::make_dense_output(p.abs_tol, p.rel_tol, odeint::runge_kutta_dopri5<State>());
  // Initial step: a small fraction of the fastest period (the tile on its springs and the
  // contact); the controller adapts from there.
  const double lever = std::abs(p.e) + p.r + p.h;
  const double fastest_omega = std::sqrt(p.k3 / p.m + (p.k1 + p.k3 * lever * lever) / p.I);
  stepper.initialize(s, 0.0, std::min(1e-3 / fastest_omega, sample_dt));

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

    double t_lo = t_a, t_hi = t_a;
    bool found = false;
    for (int k = 1; k <= kScanPoints && !found; ++k) {
      t_lo = t_hi;
      t_hi = (k == kScanPoints) ? t_b : t_a + (t_b - t_a) * k / kScanPoints;
      if (k == kScanPoints)
        tmp = stepper.current_state();
      else
        stepper.calc_state(t_hi, tmp);
      found = switches(p, tmp, touching);
    }
    if (!found) {
      emitUpTo(t_b);
      if (t_b >= t_last) break;
      continue;
    }
    // Bisection on the interpolant; t_hi always holds a state already on the other side.
    while (t_hi - t_lo > kEventTimeTol) {
      const double t_mid = 0.5 * (t_lo + t_hi);
      if (t_mid <= t_lo || t_mid >= t_hi) break;
      stepper.calc_state(t_mid, tmp);
      if (switches(p, tmp, touching))
        t_hi = t_mid;
      else
        t_lo = t_mid;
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

double mechanicalEnergy(const RotationalSoftContactParams& p,
                        const RotationalSoftContactSample& s) {
  const double spring1 = s.theta - s.phi;
  return 0.5 * p.m * s.u_dot * s.u_dot + 0.5 * p.I * s.theta_dot * s.theta_dot + p.m * p.g * s.u +
         0.5 * p.k3 * s.overlap * s.overlap + 0.5 * p.k1 * spring1 * spring1 +
         (p.c2 > 0.0 ? 0.5 * p.k2 * s.phi * s.phi : 0.0);
}

}  // namespace subgrade::reference
