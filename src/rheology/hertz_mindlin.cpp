#include "rheology/hertz_mindlin.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <utility>

#include "core/error.hpp"

namespace subgrade::rheology {

namespace {

constexpr double kMinRestitution = 0.01;

// Right-hand side of the dimensionless damped Hertz impact (see the header):
// x'' = -max(0, x^(3/2) + c x^(1/4) x'), c = sqrt(3/2) alpha. Negative x (past separation) gives 0.
double impactAcceleration(double x, double v, double c) {
  const double xp = std::max(x, 0.0);
  const double s = std::sqrt(xp);
  const double f = xp * s + c * std::sqrt(s) * v;
  return -std::max(f, 0.0);
}

// Rebound speed ratio for damping factor alpha: RK4 until the overlap returns to zero.
// Once the clamp engages the acceleration is 0 for good (x^(5/4) keeps falling while x' stays
// constant), so the velocity at x = 0 is the separation velocity.
double integrateImpact(double alpha) {
  const double c = std::sqrt(1.5) * alpha;
  constexpr double h = 1.0e-4;
  double x = 0.0, v = 1.0;
  // The undamped contact lasts tau ~ 3.2; heavy damping stretches it. 1e6 steps is far beyond any
  // e >= 0.01 and only guards against an endless loop.
  for (int i = 0; i < 1000000; ++i) {
    const double a1 = impactAcceleration(x, v, c);
    const double x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1;
    const double a2 = impactAcceleration(x2, v2, c);
    const double x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
    const double a3 = impactAcceleration(x3, v3, c);
    const double x4 = x + h * v3, v4 = v + h * a3;
    const double a4 = impactAcceleration(x4, v4, c);
    x += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    if (x <= 0.0 && v < 0.0) return -v;
  }
  return 0.0;  // still in contact: no measurable rebound
}

// Few distinct restitution values exist in a run; a tiny list guarded by a mutex is enough.
struct AlphaCache {
  std::mutex mutex;
  std::vector<std::pair<double, double>> entries;  // (e, alpha)
};
AlphaCache& alphaCache() {
  static AlphaCache cache;
  return cache;
}

std::string rangeProblem(const char* name, double v, const char* allowed) {
  return std::string(name) + " = " + formatValue(v) + " is invalid: allowed " + allowed;
}

// Scales v down to magnitude cap if it is longer (cap >= 0).
inline void capMagnitude(Vec3& v, double cap) {
  const double m2 = v.squaredNorm();
  if (m2 > cap * cap) v *= (m2 > 0.0 ? cap / std::sqrt(m2) : 0.0);
}

}  // namespace

std::vector<std::string> validate(const HertzMaterial& m) {
  std::vector<std::string> out;
  if (!std::isfinite(m.young) || m.young <= 0.0)
    out.push_back(rangeProblem("young [Pa]", m.young, "finite > 0"));
  // E* needs 1 - nu^2 > 0 and G = E/(2(1+nu)) > 0; nu <= 0.5 for a stable isotropic solid.
  if (!std::isfinite(m.poisson) || !validPoisson(m.poisson))
    out.push_back(rangeProblem("poisson [-]", m.poisson, kPoissonRange));
  if (!std::isfinite(m.friction) || m.friction < 0.0)
    out.push_back(rangeProblem("friction [-]", m.friction, "finite >= 0"));
  if (!std::isfinite(m.rolling_friction) || m.rolling_friction < 0.0)
    out.push_back(rangeProblem("rolling_friction [-]", m.rolling_friction, "finite >= 0"));
  return out;
}

const char* rollingModelName(RollingModel m) {
  switch (m) {
    case RollingModel::None:
      return "none";
    case RollingModel::Epsd2:
      return "epsd2";
    case RollingModel::YadeMindlin:
      return "yade";
  }
  return "?";
}

std::vector<std::string> validate(const RollingParams& r) {
  std::vector<std::string> out;
  if (!std::isfinite(r.kr) || r.kr < 0.0)
    out.push_back(rangeProblem("kr [N m/rad]", r.kr, "finite >= 0 (0 = kt Rbar^2 per contact)"));
  if (!std::isfinite(r.ktw) || r.ktw < 0.0)
    out.push_back(rangeProblem("ktw [N m/rad]", r.ktw, "finite >= 0 (0 = kt Rbar^2 per contact)"));
  if (!std::isfinite(r.eta) || r.eta < 0.0)
    out.push_back(rangeProblem("eta [-]", r.eta, "finite >= 0 (0 = no cap)"));
  return out;
}

std::vector<std::string> validate(const HertzMindlinPair& p) {
  std::vector<std::string> out;
  auto positive = [&](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0)
      out.push_back(rangeProblem(name, v, "finite > 0 (use makeHertzMindlinPair)"));
  };
  auto nonNegative = [&](const char* name, double v) {
    if (!std::isfinite(v) || v < 0.0)
      out.push_back(rangeProblem(name, v, "finite >= 0 (use makeHertzMindlinPair)"));
  };
  positive("E_star [Pa]", p.E_star);
  positive("G_star [Pa]", p.G_star);
  positive("kn_coef [Pa]", p.kn_coef);
  positive("kt_coef [Pa]", p.kt_coef);
  nonNegative("mu [-]", p.mu);
  nonNegative("mu_r [-]", p.mu_r);
  nonNegative("alpha [-]", p.alpha);
  nonNegative("cn_coef [Pa^0.5]", p.cn_coef);
  nonNegative("ct_coef [Pa^0.5]", p.ct_coef);
  if (!(p.face_radius_factor > 0.0 && p.face_radius_factor <= 1.0))
    out.push_back(rangeProblem("face_radius_factor [-]", p.face_radius_factor, "(0, 1]"));
  for (auto& s : validate(RollingParams{p.rolling, p.kr, p.ktw, p.eta}))
    out.push_back(std::move(s));
  // The hot-path coefficients must be the ones the moduli imply (a pair edited after
  // makeHertzMindlinPair would otherwise use stale values).
  if (out.empty() && (std::abs(p.kn_coef - 4.0 / 3.0 * p.E_star) > 1e-12 * p.kn_coef ||
                      std::abs(p.kt_coef - 8.0 * p.G_star) > 1e-12 * p.kt_coef))
    out.push_back(
        "kn_coef / kt_coef do not match E_star / G_star: build the pair with makeHertzMindlinPair");
  return out;
}

double restitutionForDampingFactor(double alpha) {
  if (!(alpha > 0.0)) return 1.0;
  return integrateImpact(alpha);
}

double dampingFactorForRestitution(double e) {
  if (!std::isfinite(e) || e < kMinRestitution || e > 1.0)
    throw InputError({rangeProblem("restitution [-]", e, "[0.01, 1]")});
  if (e == 1.0) return 0.0;
  AlphaCache& cache = alphaCache();
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    for (const auto& [ce, ca] : cache.entries)
      if (ce == e) return ca;
  }
  // e(alpha) falls monotonically from 1 at alpha = 0: bracket, then bisect.
  double lo = 0.0, hi = 0.5;
  while (integrateImpact(hi) > e) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 60 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (integrateImpact(mid) > e ? lo : hi) = mid;
  }
  const double alpha = 0.5 * (lo + hi);
  std::lock_guard<std::mutex> lock(cache.mutex);
  cache.entries.emplace_back(e, alpha);
  return alpha;
}

HertzMindlinPair makeHertzMindlinPair(const HertzMaterial& a, const HertzMaterial& b,
                                      double restitution, const RollingParams& rolling) {
  Problems problems;
  problems.addAll(validate(a), "material a: ");
  problems.addAll(validate(b), "material b: ");
  problems.addAll(validate(rolling), "rolling: ");
  if (!std::isfinite(restitution) || restitution < kMinRestitution || restitution > 1.0)
    problems.add(rangeProblem("restitution [-]", restitution, "[0.01, 1]"));
  problems.throwIfAny();

  HertzMindlinPair p;
  p.E_star =
      1.0 / ((1.0 - a.poisson * a.poisson) / a.young + (1.0 - b.poisson * b.poisson) / b.young);
  const double G_a = a.young / (2.0 * (1.0 + a.poisson));
  const double G_b = b.young / (2.0 * (1.0 + b.poisson));
  p.G_star = 1.0 / ((2.0 - a.poisson) / G_a + (2.0 - b.poisson) / G_b);
  p.mu = std::min(a.friction, b.friction);
  p.mu_r = std::min(a.rolling_friction, b.rolling_friction);
  p.restitution = restitution;
  p.rolling = rolling.model;
  p.kr = rolling.kr;
  p.ktw = rolling.ktw;
  p.eta = rolling.eta;
  p.alpha = dampingFactorForRestitution(restitution);
  p.kn_coef = 4.0 / 3.0 * p.E_star;
  p.kt_coef = 8.0 * p.G_star;
  p.cn_coef = p.alpha * std::sqrt(2.0 * p.E_star);
  p.ct_coef = p.alpha * std::sqrt(8.0 * p.G_star);
  return p;
}

ContactLoad hertzMindlin(const HertzMindlinPair& pair, double R_star, double R_bar, double m_star,
                         const ContactKinematics& k, ContactHistory& h) {
  ContactLoad load;
  if (k.overlap <= 0.0) return load;
  const Vec3& n = k.normal;
  const double a = std::sqrt(R_star * k.overlap);  // Hertz contact radius
  const double sqrt_ma = std::sqrt(m_star * a);    // shared by both dashpots
  const double vn = k.rel_velocity.dot(n);         // > 0: separating

  // Normal: Hertz spring plus Tsuji-type dashpot cn = alpha sqrt(m* 2E* a); never tensile.
  const double fn = std::max(0.0, pair.kn_coef * a * k.overlap - pair.cn_coef * sqrt_ma * vn);
  load.normal_force = fn;

  // Tangential (Mindlin, incremental): rotate the elastic history into the current tangent plane
  // and add the increment opposing the slip of b. Sliding when the elastic part alone exceeds
  // mu Fn: it is held at the cap and is the whole force (Yade's rule). Sticking: the dashpot is
  // added and the sum kept within the Coulomb cone. Only the elastic part is stored.
  const double kt = pair.kt_coef * a;
  const Vec3 vt = k.rel_velocity - vn * n;
  Vec3 ft_elastic = rotateIntoTangentPlane(h.tangential_force, n) - (kt * k.dt) * vt;
  const double cap_t = pair.mu * fn;
  Vec3 ft;
  const double fe2 = ft_elastic.squaredNorm();
  if (fe2 > cap_t * cap_t) {
    ft_elastic *= (fe2 > 0.0 ? cap_t / std::sqrt(fe2) : 0.0);
    ft = ft_elastic;
  } else {
    ft = ft_elastic - (pair.ct_coef * sqrt_ma) * vt;
    capMagnitude(ft, cap_t);
  }
  h.tangential_force = ft_elastic;
  load.force = fn * n + ft;

  // Rolling (bending) and twisting resistance.
  const double wn = k.rel_angular_velocity.dot(n);
  const Vec3 wr = k.rel_angular_velocity - wn * n;
  switch (pair.rolling) {
    case RollingModel::YadeMindlin: {
      // Yade: Mr -= kr wr dt, |Mr| <= eta Rbar Fn (eta > 0); Mtw -= ktw wn dt, never capped.
      const double k_derived = kt * R_bar * R_bar;
      const double kr = pair.kr > 0.0 ? pair.kr : k_derived;
      const double ktw = pair.ktw > 0.0 ? pair.ktw : k_derived;
      Vec3 mr = rotateIntoTangentPlane(h.rolling_moment, n) - (kr * k.dt) * wr;
      if (pair.eta > 0.0) capMagnitude(mr, pair.eta * R_bar * fn);
      h.rolling_moment = mr;
      h.twisting_moment -= ktw * k.dt * wn;
      load.moment = mr + h.twisting_moment * n;
      break;
    }
    case RollingModel::Epsd2: {
      // LIGGGHTS epsd2: kr = ktw = kt R*^2, both capped at mu_r R* Fn.
      const double k_roll = kt * R_star * R_star;
      const double cap_roll = pair.mu_r * R_star * fn;
      Vec3 mr = rotateIntoTangentPlane(h.rolling_moment, n) - (k_roll * k.dt) * wr;
      capMagnitude(mr, cap_roll);
      h.rolling_moment = mr;
      h.twisting_moment = std::clamp(h.twisting_moment - k_roll * k.dt * wn, -cap_roll, cap_roll);
      load.moment = mr + h.twisting_moment * n;
      break;
    }
    case RollingModel::None:
      break;
  }

  return load;
}

double hertzNormalStiffness(const HertzMindlinPair& pair, double R_star, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return 2.0 * pair.E_star * std::sqrt(R_star * overlap);
}

double rayleighTimeStep(double radius, double density, double young, double poisson) {
  const double G = young / (2.0 * (1.0 + poisson));
  return std::numbers::pi * radius * std::sqrt(density / G) / (0.1631 * poisson + 0.8766);
}

}  // namespace subgrade::rheology
