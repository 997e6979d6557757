// Hertz-Mindlin contact law against closed forms.
#include "rheology/hertz_mindlin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace subgrade::rheology {
namespace {

constexpr double kPi = std::numbers::pi;

// Table 1 of the paper.
HertzMaterial particleMaterial() { return {1.0e9, 0.25, 0.577, 0.1}; }
HertzMaterial wallMaterial() { return {210.0e9, 0.25, 0.0, 0.1}; }

constexpr double kRadius = 0.01;                                                // [m]
constexpr double kDensity = 2650.0;                                             // [kg/m^3]
const double kMass = kDensity * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;  // [kg]

ContactKinematics staticContact(double overlap, double dt = 1e-6) {
  ContactKinematics k;
  k.normal = Vec3::UnitZ();
  k.overlap = overlap;
  k.dt = dt;
  return k;
}

double hertzForce(double E_star, double R_star, double delta) {
  return 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(delta, 1.5);
}

TEST(HertzMindlin, EffectiveModuliMatchTable1Materials) {
  // Particle-particle: E* = E / (2 (1 - nu^2)), G = E / 2.5, G* = G / (2 (2 - nu)).
  const HertzMindlinPair pp = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  EXPECT_NEAR(pp.E_star, 1.0e9 / (2.0 * 0.9375), 1e-12 * 1e9);
  EXPECT_NEAR(pp.G_star, 4.0e8 / 3.5, 1e-12 * 1e9);
  EXPECT_DOUBLE_EQ(pp.mu, 0.577);
  EXPECT_DOUBLE_EQ(pp.mu_r, 0.1);
  // Particle-wall (E = 210 GPa): E* = 1 / (0.9375 (1/1e9 + 1/210e9)) = 1e9 * 210 / (0.9375 * 211),
  // G* = 1 / (1.75 (1/4e8 + 1/8.4e10)) = 4e8 * 210 / (1.75 * 211); the wall makes it frictionless.
  const HertzMindlinPair pw = makeHertzMindlinPair(particleMaterial(), wallMaterial(), 0.5);
  EXPECT_NEAR(pw.E_star, 1.0e9 * 210.0 / (0.9375 * 211.0), 1e-12 * 1e9);
  EXPECT_NEAR(pw.G_star, 4.0e8 * 210.0 / (1.75 * 211.0), 1e-12 * 1e9);
  EXPECT_EQ(pw.mu, 0.0);
  EXPECT_EQ(pw.alpha, pp.alpha);  // damping depends on e only
}

TEST(HertzMindlin, EffectiveRadiusAndMassHandleFlatFaces) {
  EXPECT_DOUBLE_EQ(effectiveRadius(0.01, 0.01), 0.005);
  EXPECT_DOUBLE_EQ(effectiveRadius(0.01, 0.03), 0.0075);
  EXPECT_DOUBLE_EQ(effectiveRadius(0.01, kInf), 0.01);
  EXPECT_DOUBLE_EQ(effectiveRadius(kInf, 0.012), 0.012);
  EXPECT_DOUBLE_EQ(effectiveMass(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(effectiveMass(kInf, 3.0), 3.0);
}

TEST(HertzMindlin, BadInputListsEveryProblem) {
  HertzMaterial bad{-1.0, 0.7, -0.1, -2.0};
  EXPECT_EQ(validate(bad).size(), 4u);
  try {
    makeHertzMindlinPair(bad, particleMaterial(), 1.5);
    FAIL() << "expected InputError";
  } catch (const InputError& err) {
    EXPECT_EQ(err.problems().size(), 5u);  // four material fields + restitution
  }
  EXPECT_THROW(dampingFactorForRestitution(0.0), InputError);
  EXPECT_THROW(dampingFactorForRestitution(1.01), InputError);
}

TEST(HertzMindlin, NormalForceFollowsHertzLawExactly) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double R_star = 0.005;
  for (double delta : {1e-8, 1e-7, 1e-6, 1e-5, 1e-4}) {
    ContactHistory h;
    const ContactLoad load =
        hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, staticContact(delta), h);
    const double expected = hertzForce(p.E_star, R_star, delta);
    // Same formula rearranged: only rounding differs.
    EXPECT_NEAR(load.normal_force, expected, 1e-13 * expected) << "delta " << delta;
    EXPECT_NEAR(load.force.z(), expected, 1e-13 * expected);
    EXPECT_EQ(load.force.x(), 0.0);
    EXPECT_EQ(load.moment.norm(), 0.0);
    // dFn/d(delta) = 2 E* sqrt(R* delta) = (3/2) Fn / delta.
    EXPECT_NEAR(hertzNormalStiffness(p, R_star, delta), 1.5 * expected / delta,
                1e-12 * expected / delta);
  }
  ContactHistory h;
  h.tangential_force = Vec3(1, 0, 0);
  const ContactLoad none = hertzMindlin(p, R_star, 2.0 * R_star, kMass, staticContact(-1e-6), h);
  EXPECT_EQ(none.force.norm(), 0.0);
  EXPECT_EQ(h.tangential_force.x(), 1.0);  // untouched out of contact
}

TEST(HertzMindlin, NormalDampingIsTsujiTypeAndNeverTensile) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double R_star = 0.005, m_star = kMass / 2.0, delta = 1e-6;
  const double fe = hertzForce(p.E_star, R_star, delta);
  const double cn = p.alpha * std::sqrt(m_star * 2.0 * p.E_star * std::sqrt(R_star * delta));
  ContactKinematics k = staticContact(delta);
  k.rel_velocity = Vec3(0, 0, -0.01);  // approaching: the dashpot adds to the spring
  ContactHistory h;
  EXPECT_NEAR(hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h).normal_force, fe + cn * 0.01,
              1e-12 * fe);
  k.rel_velocity = Vec3(0, 0, 10.0);  // separating fast: would pull, clamped to zero
  h = {};
  const ContactLoad sep = hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h);
  EXPECT_EQ(sep.normal_force, 0.0);
  EXPECT_EQ(sep.force.norm(), 0.0);
}

TEST(HertzMindlin, TangentialStiffnessIsMindlin) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 1.0);
  const double R_star = 0.005, delta = 2e-6, dt = 1e-6;
  const double kt = 8.0 * p.G_star * std::sqrt(R_star * delta);
  ContactKinematics k = staticContact(delta, dt);
  k.rel_velocity = Vec3(1e-3, 0, 0);  // 1 nm per step: far below the Coulomb limit
  ContactHistory h;
  ContactLoad load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  EXPECT_NEAR(-load.force.x() / (1e-3 * dt), kt, 1e-12 * kt);
  load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);  // history accumulates
  EXPECT_NEAR(-load.force.x() / (2e-3 * dt), kt, 1e-12 * kt);
  EXPECT_NEAR(h.tangential_force.x(), load.force.x(), 1e-15);

  // With damping the viscous part ct = alpha sqrt(m* kt) adds, and the history stays elastic.
  const HertzMindlinPair pd = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double ct = pd.alpha * std::sqrt(kMass / 2.0 * kt);
  h = {};
  load = hertzMindlin(pd, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  EXPECT_NEAR(-load.force.x(), (kt * dt + ct) * 1e-3, 1e-12 * (kt * dt + ct) * 1e-3);
  EXPECT_NEAR(-h.tangential_force.x(), kt * dt * 1e-3, 1e-12 * kt * dt * 1e-3);
}

TEST(HertzMindlin, CoulombCapOpposesLargeSlip) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double R_star = 0.005, delta = 1e-6;
  const double fn = hertzForce(p.E_star, R_star, delta);
  ContactKinematics k = staticContact(delta);
  const Vec3 slip_dir = Vec3(3, -4, 0).normalized();
  k.rel_velocity = 0.5 * slip_dir;
  ContactHistory h;
  ContactLoad load;
  for (int i = 0; i < 100; ++i) load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  const Vec3 ft = load.force - load.normal_force * k.normal;
  EXPECT_NEAR(ft.norm(), 0.577 * fn, 1e-12 * fn);
  EXPECT_NEAR(ft.normalized().dot(slip_dir), -1.0, 1e-12);
  EXPECT_NEAR(h.tangential_force.norm(), 0.577 * fn, 1e-12 * fn);  // spring holds the yield force
  // A frictionless wall gives no tangential force at all.
  const HertzMindlinPair pw = makeHertzMindlinPair(particleMaterial(), wallMaterial(), 0.5);
  h = {};
  load = hertzMindlin(pw, 0.01, 0.01, kMass, k, h);
  EXPECT_EQ(load.force.x(), 0.0);
  EXPECT_EQ(load.force.y(), 0.0);
}

TEST(HertzMindlin, HistoryIsRotatedIntoTheNewTangentPlane) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  ContactHistory h;  // stored in the plane of the old normal +z
  h.tangential_force = Vec3(0.02, 0.01, 0.0);
  h.rolling_moment = Vec3(0.0, 1e-5, 0.0);
  const double ft0 = h.tangential_force.norm(), mr0 = h.rolling_moment.norm();
  ContactKinematics k = staticContact(1e-5);  // Fn ~ 1.7 N: caps far above the stored loads
  k.normal = Vec3(std::sin(0.1), 0.05, std::cos(0.1)).normalized();
  const ContactLoad load = hertzMindlin(p, 0.005, 0.01, kMass / 2.0, k, h);
  const Vec3 ft = load.force - load.normal_force * k.normal;
  EXPECT_NEAR(ft.norm(), ft0, 1e-15);
  EXPECT_NEAR(ft.dot(k.normal), 0.0, 1e-15);
  EXPECT_NEAR(h.tangential_force.dot(k.normal), 0.0, 1e-15);
  EXPECT_NEAR(h.rolling_moment.norm(), mr0, 1e-18);
  EXPECT_NEAR(h.rolling_moment.dot(k.normal), 0.0, 1e-18);
}

TEST(HertzMindlin, RollingSpringHasStiffnessKtRSquaredAndCap) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double R_star = 0.005, delta = 1e-6, dt = 1e-6;
  const double fn = hertzForce(p.E_star, R_star, delta);
  const double kr = 8.0 * p.G_star * std::sqrt(R_star * delta) * R_star * R_star;
  ContactKinematics k = staticContact(delta, dt);
  k.rel_angular_velocity = Vec3(2.0, 0.0, 0.0);  // pure rolling: 2 urad per step
  ContactHistory h;
  ContactLoad load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  EXPECT_NEAR(-load.moment.x() / (2.0 * dt), kr, 1e-12 * kr);
  EXPECT_EQ(load.moment.z(), 0.0);
  // The normal spin goes to the twisting spring only, the tangential spin to the rolling one.
  k.rel_angular_velocity = Vec3(0.0, 50.0, 0.0) + Vec3(0.0, 0.0, 7.0);
  for (int i = 0; i < 2000; ++i) load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  const Vec3 mr = load.moment - load.moment.dot(k.normal) * k.normal;
  EXPECT_NEAR(mr.norm(), 0.1 * R_star * fn, 1e-12 * R_star * fn);
  // The first step's x-moment is negligible against the cap: the capped moment opposes the y-spin.
  EXPECT_NEAR(mr.normalized().y(), -1.0, 1e-6);
}

TEST(HertzMindlin, TwistingSpringResistsSpinAboutTheNormal) {
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double R_star = 0.005, delta = 1e-6, dt = 1e-6;
  const double fn = hertzForce(p.E_star, R_star, delta);
  const double ktw = 8.0 * p.G_star * std::sqrt(R_star * delta) * R_star * R_star;
  ContactKinematics k = staticContact(delta, dt);
  k.rel_angular_velocity = Vec3(0.0, 0.0, 1.0);
  ContactHistory h;
  ContactLoad load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  EXPECT_NEAR(-load.moment.z() / dt, ktw, 1e-12 * ktw);
  EXPECT_EQ(load.moment.x(), 0.0);
  k.rel_angular_velocity = Vec3(0.0, 0.0, -100.0);
  for (int i = 0; i < 1000; ++i) load = hertzMindlin(p, R_star, 2.0 * R_star, kMass / 2.0, k, h);
  EXPECT_NEAR(load.moment.z(), 0.1 * R_star * fn, 1e-12 * R_star * fn);  // opposes the spin
  EXPECT_NEAR(h.twisting_moment, 0.1 * R_star * fn, 1e-12 * R_star * fn);
}

TEST(HertzMindlin, DampingFactorInvertsTheImpactMap) {
  for (double e : {0.1, 0.5, 0.9})
    EXPECT_NEAR(restitutionForDampingFactor(dampingFactorForRestitution(e)), e, 1e-9);
  EXPECT_EQ(dampingFactorForRestitution(1.0), 0.0);
}

TEST(HertzMindlin, WeakDampingLosesTheFirstOrderEnergyOfTheUndampedImpact) {
  // An independent check of the forward map e(alpha), which dampingFactorForRestitution inverts:
  // for weak damping the energy lost is the dashpot's work along the undamped Hertz trajectory,
  // dE = 2 c Int_0^xmax x^(1/4) x'(x) dx with x'(x) = sqrt(1 - (4/5) x^(5/2)), xmax = (5/4)^(2/5),
  // c = sqrt(3/2) alpha (dimensionless impact of the header, E0 = 1/2), so e = sqrt(1 - 2 dE).
  // Evaluated here by Simpson quadrature, no time integration; O(alpha^2) terms remain.
  const double xmax = std::pow(1.25, 0.4);
  const int n = 200000;
  double integral = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = xmax * i / n;
    const double f = std::pow(x, 0.25) * std::sqrt(std::max(0.0, 1.0 - 0.8 * std::pow(x, 2.5)));
    integral += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  integral *= xmax / n / 3.0;
  for (double alpha : {1e-3, 3e-3}) {
    const double dE = 2.0 * std::sqrt(1.5) * alpha * integral;
    const double e_first_order = std::sqrt(1.0 - 2.0 * dE);
    const double e = restitutionForDampingFactor(alpha);
    // 1 - e is ~2e-3 resp. 6e-3; the second-order term is ~(1 - e)^2, so 1 % of (1 - e) resp. 3 %.
    EXPECT_NEAR((1.0 - e) / (1.0 - e_first_order), 1.0, alpha * 10.0) << "alpha = " << alpha;
  }
}

// Head-on collision of two Table 1 spheres, integrated with leapfrog (velocity Verlet with the
// half-step velocity in the dashpot) at dt = contact time / ~3000. Returns the restitution.
double headOnRestitution(const HertzMindlinPair& p, double impact_speed) {
  const double m = kMass, R_star = kRadius / 2.0, m_star = m / 2.0;
  // Hertz contact time 2.87 (m*^2 / (R* E*^2 v))^(1/5).
  const double tc =
      2.87 * std::pow(m_star * m_star / (R_star * p.E_star * p.E_star * impact_speed), 0.2);
  const double dt = tc / 3000.0;
  double xa = 0.0, xb = 2.0 * kRadius, va = 0.5 * impact_speed, vb = -0.5 * impact_speed;
  ContactHistory h;
  bool touched = false;
  for (int i = 0; i < 100000; ++i) {
    ContactKinematics k;
    k.normal = Vec3::UnitX();
    k.overlap = 2.0 * kRadius - (xb - xa);
    k.rel_velocity = Vec3(vb - va, 0.0, 0.0);
    k.dt = dt;
    if (k.overlap > 0.0) touched = true;
    if (touched && k.overlap <= 0.0) break;
    const double f = hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h).force.x();
    vb += f / m * dt;
    va -= f / m * dt;
    xa += va * dt;
    xb += vb * dt;
  }
  return (vb - va) / impact_speed;
}

TEST(HertzMindlin, HeadOnCollisionReboundsWithTheInputRestitution) {
  for (double e : {0.5, 0.9, 1.0}) {
    const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), e);
    for (double v : {1.0, 0.1}) {
      const double measured = headOnRestitution(p, v);
      // Within 1 %: the law and the alpha map are exact, the residual is the O(dt)
      // half-step lag of the dashpot velocity (measured <= 4e-5 at 3000 steps per contact).
      EXPECT_NEAR(measured / e, 1.0, 0.01) << "e " << e << " v " << v;
      if (e == 1.0) {
        EXPECT_NEAR(measured, 1.0, 1e-6) << "energy conserved, v " << v;  // leapfrog: ~1e-10 seen
      }
      std::printf("[ restitution ] e_in %.2f v %.2f m/s: e_out %.6f (rel. err %.2e)\n", e, v,
                  measured, measured / e - 1.0);
    }
  }
}

TEST(HertzMindlin, SphereRestingOnFlatFaceHasHertzStaticOverlap) {
  // Wall material (E = 210 GPa) under the particle: R* = R, m* = m, n = +z from wall to sphere.
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), wallMaterial(), 0.5);
  const double g = 10.0, m = kMass, dt = 1e-6;
  double z = kRadius, vz = 0.0;  // touching, at rest
  ContactHistory h;
  for (int i = 0; i < 30000; ++i) {  // 30 ms: ~20 oscillation periods of ~1.5 ms, damped by e = 0.5
    ContactKinematics k = staticContact(kRadius - z, dt);
    k.rel_velocity = Vec3(0, 0, vz);
    const double f = hertzMindlin(p, kRadius, kRadius, m, k, h).force.z();
    vz += (f / m - g) * dt;
    z += vz * dt;
  }
  const double E_star = 1.0e9 * 210.0 / (0.9375 * 211.0);
  const double expected = std::pow(3.0 * m * g / (4.0 * E_star * std::sqrt(kRadius)), 2.0 / 3.0);
  const double measured = kRadius - z;
  std::printf("[ static overlap ] expected %.6e m, measured %.6e m (rel. err %.2e)\n", expected,
              measured, measured / expected - 1.0);
  EXPECT_NEAR(measured / expected, 1.0, 0.01);  // 1 %: residual oscillation is far smaller
}

TEST(HertzMindlin, RollingSphereStopsAtTheEnergyBalanceDistance) {
  // A Table 1 particle rolls on a flat face of the same material (a tile): mu = 0.577, mu_r = 0.1.
  // Once the rolling spring is plastic its moment is M = mu_r R Fn = mu_r R m g, constant; the work
  // M d / R equals the kinetic energy (1/2 m v^2 + 1/2 I w^2 = 7/10 m v^2 at pure rolling), so
  // d = 7 v^2 / (10 mu_r g).
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double g = 10.0, m = kMass, I = 0.4 * m * kRadius * kRadius, v0 = 0.1, dt = 2e-6;
  const double delta0 = std::pow(3.0 * m * g / (4.0 * p.E_star * std::sqrt(kRadius)), 2.0 / 3.0);
  Vec3 x(0.0, 0.0, kRadius - delta0), v(v0, 0.0, 0.0), w(0.0, v0 / kRadius, 0.0);  // pure rolling
  ContactHistory h;
  double stop_x = -1.0;
  for (int i = 0; i < 200000 && stop_x < 0.0; ++i) {
    ContactKinematics k = staticContact(kRadius - x.z(), dt);
    const Vec3 lever = -kRadius * k.normal;  // contact point relative to the centre
    k.rel_velocity = v + w.cross(lever);     // the plane is at rest
    k.rel_angular_velocity = w;
    const ContactLoad load = hertzMindlin(p, kRadius, kRadius, m, k, h);
    const Vec3 torque = lever.cross(load.force) + load.moment;
    v += (load.force / m - Vec3(0, 0, g)) * dt;
    w += torque / I * dt;
    x += v * dt;
    if (v.x() <= 0.0) stop_x = x.x();
  }
  const double expected = 7.0 * v0 * v0 / (10.0 * 0.1 * g);
  std::printf("[ rolling stop ] expected %.6e m, measured %.6e m (rel. err %.2e)\n", expected,
              stop_x, stop_x / expected - 1.0);
  // A few %: the elastic spring-up of the rolling and tangential springs and the dashpot losses
  // while it settles are tiny compared with the plastic work.
  EXPECT_NEAR(stop_x / expected, 1.0, 0.02);
}

TEST(HertzMindlin, SlipReversalStoresOnlyTheElasticTangentialForce) {
  // Hand computation. Static overlap (vn = 0), so Fn is the Hertz force; the cap is mu Fn.
  // Step 1, slip +v: elastic e1 = -kt v dt is below the cap but e1 - ct v is beyond it, so the
  // force is held at -mu Fn while the stored history is e1 alone. Step 2, at rest: the force is
  // the stored e1 (a dashpot share stored as spring force would give -mu Fn here). Step 3,
  // slip -v: elastic e1 + kt v dt = 0, force = ct v held to +mu Fn.
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  const double R_star = 0.005, delta = 1e-6, dt = 1e-6, m_star = kMass / 2.0;
  const double fn = hertzForce(p.E_star, R_star, delta);
  const double kt = 8.0 * p.G_star * std::sqrt(R_star * delta);
  const double ct = p.alpha * std::sqrt(m_star * kt);
  const double cap = 0.577 * fn;
  const double v = 0.5 * cap / (kt * dt);  // elastic increment = half the cap
  ASSERT_GT(kt * v * dt + ct * v, cap);    // the dashpot pushes the sum past the cap
  ContactKinematics k = staticContact(delta, dt);
  ContactHistory h;
  k.rel_velocity = Vec3(v, 0, 0);
  ContactLoad load = hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h);
  EXPECT_NEAR(load.force.x(), -cap, 1e-12 * cap);
  EXPECT_NEAR(h.tangential_force.x(), -kt * v * dt, 1e-12 * cap);
  k.rel_velocity = Vec3::Zero();
  load = hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h);
  EXPECT_NEAR(load.force.x(), -0.5 * cap, 1e-12 * cap);
  k.rel_velocity = Vec3(-v, 0, 0);
  load = hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h);
  EXPECT_NEAR(h.tangential_force.x(), 0.0, 1e-12 * cap);
  EXPECT_NEAR(load.force.x(), std::min(ct * v, cap), 1e-12 * cap);
  // Gross sliding: the elastic part itself exceeds the cap and is the whole force (no dashpot).
  k.rel_velocity = Vec3(-4.0 * v, 0, 0);
  load = hertzMindlin(p, R_star, 2.0 * R_star, m_star, k, h);
  EXPECT_NEAR(load.force.x(), cap, 1e-12 * cap);
  EXPECT_NEAR(h.tangential_force.x(), cap, 1e-12 * cap);
}

TEST(HertzMindlin, YadeRollingUsesGivenStiffnessesAndTheMeanRadiusCap) {
  // Yade's Law2_ScGeom_MindlinPhys_Mindlin(includeMoment=True): Mr -= kr wr dt, capped at
  // eta Rbar Fn; Mtw -= ktw wn dt, never capped.
  RollingParams r{RollingModel::YadeMindlin, 298.0, 150.0, 0.05};
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5, r);
  EXPECT_TRUE(validate(p).empty());
  const double Ra = 0.02, Rb = 0.03, R_star = Ra * Rb / (Ra + Rb), R_bar = 0.025, delta = 1e-5,
               dt = 1e-6;
  EXPECT_DOUBLE_EQ(meanRadius(Ra, Rb), R_bar);
  EXPECT_DOUBLE_EQ(meanRadius(kInf, Rb), Rb);
  const double fn = hertzForce(p.E_star, R_star, delta);
  ContactKinematics k = staticContact(delta, dt);
  k.rel_angular_velocity = Vec3(2.0, 0.0, 3.0);
  ContactHistory h;
  ContactLoad load = hertzMindlin(p, R_star, R_bar, kMass / 2.0, k, h);
  EXPECT_NEAR(load.moment.x(), -298.0 * 2.0 * dt, 1e-15);
  EXPECT_NEAR(load.moment.z(), -150.0 * 3.0 * dt, 1e-15);
  // Keep rolling and twisting far past the caps.
  for (int i = 0; i < 20000; ++i) load = hertzMindlin(p, R_star, R_bar, kMass / 2.0, k, h);
  const double cap = 0.05 * R_bar * fn;  // Rbar, not R* (which would give 0.48 of it)
  EXPECT_NEAR(-load.moment.x(), cap, 1e-12 * cap);
  EXPECT_NEAR(load.moment.z(), -150.0 * 3.0 * dt * 20001, 1e-9);  // twisting: elastic, no cap
  EXPECT_GT(-load.moment.z(), 10.0 * cap);
  // eta = 0: no cap at all, the bending spring stays elastic.
  r.eta = 0.0;
  const HertzMindlinPair pe = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5, r);
  h = {};
  for (int i = 0; i < 20001; ++i) load = hertzMindlin(pe, R_star, R_bar, kMass / 2.0, k, h);
  EXPECT_NEAR(load.moment.x(), -298.0 * 2.0 * dt * 20001, 1e-9);
}

TEST(HertzMindlin, YadeRollingDerivesItsStiffnessFromKtAndTheMeanRadius) {
  // kr = ktw = 0: kt Rbar^2 per contact (Iwashita and Oda), with kt = 8 G* sqrt(R* delta).
  const RollingParams r{RollingModel::YadeMindlin, 0.0, 0.0, 0.3};
  const HertzMindlinPair p = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5, r);
  const double R_star = 0.005, R_bar = 0.01, delta = 1e-6, dt = 1e-6;
  const double kr = 8.0 * p.G_star * std::sqrt(R_star * delta) * R_bar * R_bar;
  ContactKinematics k = staticContact(delta, dt);
  k.rel_angular_velocity = Vec3(0.0, 1.0, 1.0);
  ContactHistory h;
  const ContactLoad load = hertzMindlin(p, R_star, R_bar, kMass / 2.0, k, h);
  EXPECT_NEAR(-load.moment.y() / dt, kr, 1e-12 * kr);
  EXPECT_NEAR(-load.moment.z() / dt, kr, 1e-12 * kr);
  // rolling_model none: no moment whatever the spin.
  const HertzMindlinPair pn = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5,
                                                   {RollingModel::None, 0, 0, 0});
  h = {};
  EXPECT_EQ(hertzMindlin(pn, R_star, R_bar, kMass / 2.0, k, h).moment.norm(), 0.0);
}

TEST(HertzMindlin, HandFilledPairsAndBadRollingParametersAreReported) {
  HertzMindlinPair hand;
  hand.E_star = 5e8;
  hand.G_star = 1e8;  // hot-path coefficients left at 0: would give zero force
  const auto problems = validate(hand);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("kn_coef"), std::string::npos);
  HertzMindlinPair stale = makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5);
  stale.E_star *= 2.0;  // edited after construction
  EXPECT_EQ(validate(stale).size(), 1u);
  EXPECT_EQ(validate(RollingParams{RollingModel::YadeMindlin, -1.0, kInf, -0.5}).size(), 3u);
  try {
    makeHertzMindlinPair(particleMaterial(), particleMaterial(), 0.5,
                         {RollingModel::YadeMindlin, -1.0, 0.0, 0.0});
    FAIL() << "expected InputError";
  } catch (const InputError& err) {
    EXPECT_NE(err.problems().at(0).find("rolling: kr [N m/rad] = -1"), std::string::npos);
  }
}

TEST(HertzMindlin, RayleighTimeStepMatchesFormula) {
  // pi R sqrt(rho / G) / (0.1631 nu + 0.8766) with G = 4e8 Pa for the Table 1 particle.
  const double expected = kPi * 0.008 * std::sqrt(2650.0 / 4.0e8) / (0.1631 * 0.25 + 0.8766);
  EXPECT_NEAR(rayleighTimeStep(0.008, 2650.0, 1.0e9, 0.25), expected, 1e-15);
  EXPECT_NEAR(expected, 7.0516e-5, 1e-9);  // hand value: 0.025133 * 2.5739e-3 / 0.91738
}

}  // namespace
}  // namespace subgrade::rheology
