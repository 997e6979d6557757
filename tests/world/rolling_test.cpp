// Hertz-Mindlin with rolling resistance through the world: the radius conventions of
// the Yade-type rolling cap on a sphere-face and a sphere-sphere contact, against hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rheology/hertz_mindlin.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;
using namespace subgrade::world;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr MaterialId kGrain = 0;
constexpr double kR = 0.01, kRho = 2650.0;  // [m], [kg/m^3]
const double kMass = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
const double kInertia = 0.4 * kMass * kR * kR;

rheology::HertzMaterial grain() { return {1.0e9, 0.25, 0.577, 0.1}; }  // Table 1

void setYade(DemWorld& w, double kr, double eta) {
  const rheology::RollingParams r{rheology::RollingModel::YadeMindlin, kr, kr, eta};
  w.setContactModel(
      kGrain, kGrain,
      ContactModel::makeHertz(rheology::makeHertzMindlinPair(grain(), grain(), 0.5, r)));
}

double hertzOverlap(double force, double R_star) {
  const double E_star = 1.0e9 / (2.0 * (1.0 - 0.25 * 0.25));
  return std::pow(3.0 * force / (4.0 * E_star * std::sqrt(R_star)), 2.0 / 3.0);
}

/// A fixed box of the grain material whose top face is z = 0.
void addFloor(DemWorld& w, const Vec3& centre_xy, const Vec3& half_extents) {
  BoxDef floor;
  floor.position = Vec3(centre_xy.x(), centre_xy.y(), -half_extents.z());
  floor.half_extents = half_extents;
  floor.material = kGrain;
  w.addBox(floor);
}

/// A grain sphere of radius kR at `position`.
SphereDef grainAt(const Vec3& position) {
  SphereDef b;
  b.radius = kR;
  b.density = kRho;
  b.material = kGrain;
  b.position = position;
  return b;
}

}  // namespace

TEST(RollingResistance, SphereRollingOnAFaceStopsAfterTheCapDistance) {
  // Pure rolling on a tile face: the bending moment saturates at M = eta R Fn = eta R m g
  // (Rbar = R on a face). No slip (|Ft| = m eta g / 1.4 << mu m g), so m a R = Ft R and
  // I a / R = -M - Ft R give a = -eta g / 1.4 and the stop distance d = 0.7 v0^2 / (eta g).
  // A law that ignored the cap, or used another radius, or a world that dropped the pure moment
  // or flipped its sign, would roll another distance (or not stop).
  const double eta = 0.1, g = 10.0, v0 = 0.1, dt = 5e-6;
  WorldSettings s;
  s.gravity = Vec3(0, 0, -g);
  s.dt = dt;
  s.verlet_distance = 2e-3;
  DemWorld w(s);
  setYade(w, 0.0, eta);  // kr = kt R^2 per contact
  addFloor(w, Vec3(0.2, 0, 0), Vec3(0.5, 0.5, 0.05));
  SphereDef b = grainAt(Vec3(0, 0, kR - hertzOverlap(kMass * g, kR)));
  b.velocity = Vec3(v0, 0, 0);
  b.angular_velocity = Vec3(0, v0 / kR, 0);  // rolling towards +x
  const BodyId ball = w.addSphere(b);
  double stop_x = -1.0;
  for (int i = 0; i < 200000 && stop_x < 0.0; ++i) {
    const StepReport r = w.step();
    ASSERT_TRUE(r.ok()) << r.message;
    if (w.velocity(ball).x() <= 0.0) stop_x = w.position(ball).x();
  }
  const double expected = 0.7 * v0 * v0 / (eta * g);
  // 1 %: the spring-up of the rolling and tangential springs is ~1e-5 of the distance; the
  // residual is the Verlet discretisation of the stop and the contact's small vertical ringing.
  EXPECT_NEAR(stop_x / expected, 1.0, 0.01)
      << "stopped at " << stop_x << " m, expected " << expected << " m";
  EXPECT_NEAR(w.position(ball).y(), 0.0, 1e-12);  // no sideways drift
}

TEST(RollingResistance, TwoEqualSpheresCapTheMomentWithTheMeanRadius) {
  // Two equal spheres pressed together by F, counter-rotating about x so that the contact does
  // not slip (only relative rolling): each is braked by M = eta Rbar Fn with Rbar = (Ra+Rb)/2 = R
  // and stops after t = I w0 / M. The harmonic radius R* = R/2 (epsd2's convention) would take
  // twice as long.
  const double F = 1.0, eta = 0.1, w0 = 10.0, dt = 1e-6, kr = 50.0;
  WorldSettings s;
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.verlet_distance = 1e-3;
  DemWorld w(s);
  setYade(w, kr, eta);
  SphereDef a;
  a.radius = kR;
  a.density = kRho;
  a.material = kGrain;
  a.dofs = DofMask{Vec3::Zero(), Vec3::Ones()};  // held in place, free to turn
  a.angular_velocity = Vec3(w0, 0, 0);
  const BodyId ia = w.addSphere(a);
  SphereDef b = a;
  b.position = Vec3(0, 0, 2.0 * kR - hertzOverlap(F, 0.5 * kR));  // at the static overlap for F
  b.dofs = DofMask{Vec3(0, 0, 1), Vec3::Ones()};
  b.angular_velocity = Vec3(-w0, 0, 0);
  const BodyId ib = w.addSphere(b);
  w.setPersistentForce(ib, Vec3(0, 0, -F));
  double t_stop = -1.0;
  for (int i = 0; i < 100000 && t_stop < 0.0; ++i) {
    const StepReport r = w.step();
    ASSERT_TRUE(r.ok()) << r.message;
    if (w.angularVelocity(ia).x() <= 0.0) t_stop = w.time();
  }
  const double expected = kInertia * w0 / (eta * kR * F);
  // 1 %: the elastic spring-up (M / kr = 2e-5 rad, 2 us) and the normal force's ringing about F.
  EXPECT_NEAR(t_stop / expected, 1.0, 0.01)
      << "stopped at " << t_stop << " s, expected " << expected << " s";
  EXPECT_NEAR(w.angularVelocity(ib).x(), -w.angularVelocity(ia).x(), 1e-9);  // symmetric braking
}

TEST(HertzFaceRadius, SphereOnABoxRestsAtTheHertzOverlapOfItsFaceRadius) {
  // A sphere resting on a box under gravity settles at the static Hertz overlap of R* = factor R:
  // factor 1 (the true sphere-plane value, the default) and 0.5 (Yade's box convention),
  // deeper by 2^(1/3) = 1.26. A world that ignored the factor, or applied it between two spheres'
  // radii, would sit at the other overlap.
  const double g = 10.0;
  for (const double factor : {1.0, 0.5}) {
    WorldSettings s;
    s.gravity = Vec3(0, 0, -g);
    s.dt = 2e-6;
    s.verlet_distance = 1e-3;
    DemWorld w(s);
    rheology::HertzMindlinPair p = rheology::makeHertzMindlinPair(grain(), grain(), 0.5);
    p.face_radius_factor = factor;
    ASSERT_TRUE(rheology::validate(p).empty());
    w.setContactModel(kGrain, kGrain, ContactModel::makeHertz(p));
    addFloor(w, Vec3::Zero(), Vec3(0.1, 0.1, 0.05));
    // Touching, released at rest: it rings about the static overlap and settles.
    const BodyId ball = w.addSphere(grainAt(Vec3(0, 0, kR)));
    for (int i = 0; i < 20000; ++i) ASSERT_TRUE(w.step().ok());
    const double expected = hertzOverlap(kMass * g, factor * kR);
    EXPECT_NEAR((kR - w.position(ball).z()) / expected, 1.0, 0.01) << "factor " << factor;
  }
  rheology::HertzMindlinPair bad = rheology::makeHertzMindlinPair(grain(), grain(), 0.5);
  bad.face_radius_factor = 0.0;
  EXPECT_FALSE(rheology::validate(bad).empty());
}

TEST(RollingResistance, CriticalTimeStepCountsTheRotationRowsOfTheSphere) {
  // A sphere at rest on a fixed face at its static Hertz overlap under 2 N (gravity set so), with
  // Yade's derived kr = ktw = kt R^2 (Rbar = R on a face). The stiffest row is the sphere's
  // rotation: (kt R^2 + kr) / I + kt R / sqrt(m I) = (5 + 1/sqrt(0.4)) kt / m, against
  // 3.5 kt / m for the translation; the health check reports 2 / sqrt of it when dt is above.
  const double force = 2.0, overlap = hertzOverlap(force, kR);
  WorldSettings s;
  s.gravity = Vec3(0, 0, -force / kMass);
  s.dt = 3e-4;  // above the critical step of this contact (about 1.6e-4 s)
  s.critical_dt_interval = 1;
  DemWorld w(s);
  setYade(w, 0.0, 0.0);
  addFloor(w, Vec3::Zero(), Vec3(0.05, 0.05, 0.01));
  w.addSphere(grainAt(Vec3(0, 0, kR - overlap)));
  // The first step evaluates the contact; the check after the next one knows its overlap.
  StepReport r = w.step();
  if (r.status == StepReport::Status::Ok) r = w.step();
  ASSERT_EQ(r.status, StepReport::Status::TimeStepTooLarge) << r.message;
  const rheology::HertzMindlinPair p = rheology::makeHertzMindlinPair(grain(), grain(), 0.5);
  const double kn = rheology::hertzNormalStiffness(p, kR, overlap);
  const double kt = kn * 4.0 * p.G_star / p.E_star;
  const double lambda_rot = kt * (2.0 * kR * kR / kInertia + kR / std::sqrt(kMass * kInertia));
  EXPECT_GT(lambda_rot, std::max(kn, 3.5 * kt) / kMass);
  EXPECT_NEAR(r.value, 2.0 / std::sqrt(lambda_rot), 1e-3 * r.value);
}
