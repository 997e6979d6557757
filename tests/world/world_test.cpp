// Tests of the DEM world: integrator, contact detection and step order, Burgers support, health.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "world/burgers_support.hpp"
#include "world/contact_geometry.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;
using namespace subgrade::world;

namespace {

constexpr MaterialId kWall = 0, kBall = 1;

WorldSettings settings(double dt = 1e-5, double g = 10.0) {
  WorldSettings s;
  s.gravity = Vec3(0, 0, -g);
  s.dt = dt;
  s.verlet_distance = 2e-3;
  return s;
}

/// A fixed slab whose top face is z = 0.
BodyId addFloor(DemWorld& w, MaterialId mat = kWall) {
  BoxDef b;
  b.position = Vec3(0, 0, -0.05);
  b.half_extents = Vec3(0.5, 0.5, 0.05);
  b.material = mat;
  b.dofs = DofMask::fixed();
  return w.addBox(b);
}

BodyId addBall(DemWorld& w, const Vec3& x, double r = 0.05, double rho = 1000.0) {
  SphereDef s;
  s.position = x;
  s.radius = r;
  s.density = rho;
  s.material = kBall;
  return w.addSphere(s);
}

void stepOk(DemWorld& w, long n) {
  for (long i = 0; i < n; ++i) {
    const StepReport r = w.step();
    ASSERT_TRUE(r.ok()) << r.message;
  }
}

}  // namespace

TEST(DemWorld, FreeFallMatchesTheClosedForm) {
  DemWorld w(settings(1e-4));
  const Vec3 x0(0.1, -0.2, 3.0), v0(0.5, 0.0, 2.0);
  const BodyId b = addBall(w, x0);
  w.setVelocity(b, v0);
  stepOk(w, 10000);  // 1 s
  const double t = w.time();
  const Vec3 g(0, 0, -10.0);
  // Velocity Verlet is exact for constant acceleration: only round-off remains.
  const Vec3 x_exact = x0 + v0 * t + 0.5 * g * t * t;
  EXPECT_NEAR((w.position(b) - x_exact).norm(), 0.0, 1e-11);
  EXPECT_NEAR((w.velocity(b) - (v0 + g * t)).norm(), 0.0, 1e-11);
}

TEST(DemWorld, ElasticBounceConservesEnergyOver20Bounces) {
  DemWorld w(settings(1e-5));
  w.setContactModel(kWall, kBall,
                    ContactModel::makeLinear({.kn = 1e5, .cn = 0.0, .kt = 0.0, .mu = 0.0}));
  addFloor(w);
  const double r = 0.05, h0 = 0.2;
  const BodyId b = addBall(w, Vec3(0, 0, r + h0));
  const double m = w.mass(b), kn = 1e5, g = 10.0;
  auto energy = [&] {
    // At the force-evaluation time: kinetic + gravity + spring (overlap at the same positions).
    const Vec3 x = w.positionAtForces(b), v = w.velocityAtForces(b);
    const double overlap = std::max(0.0, r - x.z());
    return 0.5 * m * v.squaredNorm() + m * g * x.z() + 0.5 * kn * overlap * overlap;
  };
  stepOk(w, 1);
  const double e0 = energy();
  int bounces = 0;
  bool touching = false;
  double max_rel = 0.0;
  // Apex of each flight (highest centre between two contacts) [m].
  std::vector<double> apex;
  double z_max = -kInf;
  while (bounces < 20) {
    stepOk(w, 1);
    const bool now = w.activeContactCount() > 0;
    if (now && !touching) {
      ++bounces;
      if (bounces > 1) apex.push_back(z_max);
      z_max = -kInf;
    }
    touching = now;
    if (!now) z_max = std::max(z_max, w.positionAtForces(b).z());
    max_rel = std::max(max_rel, std::abs(energy() / e0 - 1.0));
    ASSERT_LT(w.time(), 20.0) << "the ball stopped bouncing";
  }
  // Acceptance: within 0.1 % over 20 bounces. Leapfrog's energy error is bounded, O((omega dt)^2).
  EXPECT_LT(max_rel, 1e-3);
  // And the ball rebounds to its initial height after every bounce (elastic contact, no
  // damping). Measured: within 7e-7 m (the leapfrog's bounded energy error, sampled at dt: the
  // sampling adds at most g dt^2 / 2 = 5e-10 m). 1e-5 m leaves room for round-off and is still
  // tight: a restitution of 0.9999 would lose 4e-5 m at the first bounce, 8e-4 m after 19.
  ASSERT_EQ(apex.size(), 19u);
  for (size_t k = 0; k < apex.size(); ++k)
    EXPECT_NEAR(apex[k], r + h0, 1e-5) << "after bounce " << k + 1;
}

TEST(DemWorld, FirstStepForceUsesTheCurrentOverlap) {
  // A ball placed with a known overlap: the first step's contact force is kn * overlap exactly
  // (contacts are detected at the current positions, not a step late), and is not accumulated.
  DemWorld w(settings(1e-6, 0.0));
  const double kn = 2e4;
  w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = kn}));
  addFloor(w);
  const double r = 0.05, overlap = 1e-3;
  const BodyId b = addBall(w, Vec3(0, 0, r - overlap));
  stepOk(w, 1);
  EXPECT_NEAR(w.contactForce(b).z(), kn * overlap,
              1e-12 * kn * overlap);  // round-off of r - z only
  const double expected2 = kn * (r - w.position(b).z());
  stepOk(w, 1);
  EXPECT_NEAR(w.contactForce(b).z(), expected2, 1e-9 * expected2);
  EXPECT_DOUBLE_EQ(w.force(b).z(),
                   w.contactForce(b).z());  // no gravity here: nothing counted twice
}

TEST(DemWorld, SphereSphereCollisionConservesMomentumAndEnergy) {
  DemWorld w(settings(1e-6, 0.0));
  w.setContactModel(kBall, kBall, ContactModel::makeLinear({.kn = 1e5}));
  const BodyId a = addBall(w, Vec3(0, 0, 0), 0.05, 1000.0);
  const BodyId b = addBall(w, Vec3(0.2, 0.01, 0), 0.03, 2000.0);
  w.setVelocity(a, Vec3(1.0, 0, 0));
  const Vec3 p0 = w.mass(a) * Vec3(1.0, 0, 0);
  const double e0 = 0.5 * w.mass(a);
  stepOk(w, 300000);
  const Vec3 p = w.mass(a) * w.velocityAtForces(a) + w.mass(b) * w.velocityAtForces(b);
  EXPECT_NEAR((p - p0).norm(), 0.0, 1e-12);  // forces are equal and opposite
  EXPECT_GT(w.velocity(b).norm(), 0.1);      // they did collide
  EXPECT_EQ(w.activeContactCount(), 0);
  const double e = 0.5 * w.mass(a) * w.velocityAtForces(a).squaredNorm() +
                   0.5 * w.mass(b) * w.velocityAtForces(b).squaredNorm();
  EXPECT_NEAR(e / e0, 1.0, 1e-4);
}

TEST(DemWorld, BlockedDegreesOfFreedomDoNotMove) {
  DemWorld w(settings(1e-4));
  BoxDef box;
  box.position = Vec3(1, 2, 3);
  box.half_extents = Vec3(0.1, 0.1, 0.1);
  box.mass = 1.0;
  box.dofs = DofMask::verticalOnly();
  const BodyId id = w.addBox(box);
  w.addCallback([id](DemWorld& wd) {
    wd.addForce(id, Vec3(5.0, -3.0, 0.0));
    wd.addTorque(id, Vec3(1.0, 1.0, 1.0));
  });
  stepOk(w, 1000);
  EXPECT_EQ(w.position(id).x(), 1.0);
  EXPECT_EQ(w.position(id).y(), 2.0);
  EXPECT_LT(w.position(id).z(), 3.0);  // gravity acts on the free axis
  EXPECT_TRUE(w.orientation(id).isApprox(Quat::Identity(), 0.0));
}

TEST(DemWorld, ACallbackTorqueActsOnTheStepItIsAddedInOnly) {
  // A constant torque added every step to a sphere without contacts: the angular velocity grows
  // linearly, (N - 1/2) dt tau / I after N steps (the first kick is half a step); a torque left
  // over from the step before would make it grow quadratically.
  DemWorld w(settings(1e-4));
  const BodyId b = addBall(w, Vec3(0, 0, 1.0), 0.05);
  const Vec3 tau(0.0, 0.0, 2e-3);
  w.addCallback([b, tau](DemWorld& wd) { wd.addTorque(b, tau); });
  const int n = 500;
  stepOk(w, n);
  const double r = 0.05, I = 0.4 * w.mass(b) * r * r;
  const double expected = (n - 0.5) * 1e-4 * tau.z() / I;
  EXPECT_NEAR(w.angularVelocity(b).z(), expected, 1e-12 * expected);
  EXPECT_EQ(w.angularVelocity(b).x(), 0.0);
}

TEST(DemWorld, SkinSizeDoesNotChangeTheResult) {
  // The neighbour skin only decides how often Bullet's broadphase runs; the physics must be
  // bitwise the same for a tiny and a large skin.
  auto run = [](double skin, long& broadphase_runs) {
    WorldSettings s = settings(1e-5);
    s.verlet_distance = skin;
    DemWorld w(s);
    w.setContactModel(kWall, kBall,
                      ContactModel::makeLinear({.kn = 1e5, .cn = 5.0, .kt = 5e4, .mu = 0.5}));
    w.setContactModel(kBall, kBall,
                      ContactModel::makeLinear({.kn = 1e5, .cn = 5.0, .kt = 5e4, .mu = 0.5}));
    addFloor(w);
    for (int i = 0; i < 5; ++i) {
      const BodyId b = addBall(w, Vec3(0.03 * i, 0.01 * i, 0.06 + 0.11 * i), 0.05);
      w.setVelocity(b, Vec3(0.3 - 0.1 * i, 0.05 * i, 0));
    }
    for (int k = 0; k < 50000; ++k) EXPECT_TRUE(w.step().ok());
    broadphase_runs = w.broadphaseRuns();
    std::vector<double> state;
    for (int i = 0; i < w.bodyCount(); ++i)
      for (int d = 0; d < 3; ++d) state.push_back(w.position(i)[d]);
    return state;
  };
  long runs_small = 0, runs_large = 0;
  const auto a = run(1e-4, runs_small);
  const auto b = run(5e-2, runs_large);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_GT(runs_small, 10 * runs_large);  // the large skin really skipped broadphase runs
}

TEST(DemWorld, CandidatesAreTheSpherePairsWithinOneSkin) {
  // Spheres a and b (r = 0.01 m) start 0.99 skin apart and close the gap at 2 m/s: each moves
  // 0.495 skin before they touch, less than the half skin that triggers a rebuild, so the pair
  // must be a candidate from the first rebuild on. Sphere c is diagonal to a: the padded boxes of
  // a and c overlap (0.018 m < 0.022 m per axis), their surfaces are 2.7 skins apart; a Verlet
  // list drops that pair.
  const double skin = 2e-3, r = 0.01;
  DemWorld w(settings(1e-6, 0.0));
  w.setContactModel(kBall, kBall, ContactModel::makeLinear({.kn = 1e5}));
  const BodyId a = addBall(w, Vec3(0, 0, 0), r);
  const BodyId b = addBall(w, Vec3(2 * r + 0.99 * skin, 0, 0), r);
  addBall(w, Vec3(-0.018, 0.018, 0), r);
  w.setVelocity(a, Vec3(1.0, 0, 0));
  w.setVelocity(b, Vec3(-1.0, 0, 0));
  stepOk(w, 1);
  EXPECT_EQ(w.candidatePairCount(), 1);
  long runs_at_touch = -1;
  for (int k = 0; k < 1200; ++k) {
    stepOk(w, 1);
    const double gap = (w.positionAtForces(b) - w.positionAtForces(a)).norm() - 2 * r;
    ASSERT_EQ(w.activeContactCount(), gap < 0.0 ? 1 : 0) << "step " << k << ", gap " << gap << " m";
    if (gap < 0.0 && runs_at_touch < 0) runs_at_touch = w.broadphaseRuns();
  }
  EXPECT_EQ(runs_at_touch, 1);  // they touched, and with the first list: it had the pair
}

TEST(DemWorld, SameInputSameStateForAnyThreadCount) {
  auto run = [](int threads) {
    WorldSettings s = settings(1e-5);
    s.threads = threads;
    s.parallel_threshold = 64;  // so that two threads really split every loop of this small scene
    DemWorld w(s);
    w.setContactModel(kBall, kBall,
                      ContactModel::makeLinear({.kn = 1e4, .cn = 1.0, .kt = 5e3, .mu = 0.4}));
    w.setContactModel(kWall, kBall,
                      ContactModel::makeLinear({.kn = 1e4, .cn = 1.0, .kt = 5e3, .mu = 0.4}));
    addFloor(w);
    for (int i = 0; i < 600; ++i)
      addBall(
          w,
          Vec3(-0.2 + 0.021 * (i % 20), -0.2 + 0.021 * ((i / 20) % 10), 0.011 + 0.0205 * (i / 200)),
          0.01);
    for (int k = 0; k < 2000; ++k) EXPECT_TRUE(w.step().ok());
    std::vector<double> state;
    for (int i = 0; i < w.bodyCount(); ++i)
      for (int d = 0; d < 3; ++d) state.push_back(w.position(i)[d]);
    return state;
  };
  // Two and three threads: the spheres on the floor (body 0, its pairs first) whose other pairs
  // lie in later chunks have their sums begun by one chunk and finished by the gather.
  const auto one = run(1), again = run(1), two = run(2), three = run(3);
  EXPECT_EQ(std::memcmp(one.data(), again.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), one.size() * sizeof(double)), 0);
}

TEST(BurgersSupport, BallOnSupportedBoxSettlesToTheStaticDeflection) {
  // Zener support and a linear contact: the ball sinks by m g (1/kn + 1/k1 + 1/k2) in total.
  DemWorld w(settings(1e-5));
  const double kn = 2e4, k1 = 1e4, k2 = 5e3, g = 10.0;
  w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = kn, .cn = 20.0}));
  BoxDef box;
  box.position = Vec3(0, 0, -0.005);
  box.half_extents = Vec3(0.1, 0.1, 0.005);
  box.mass = 1e-3;  // light, as in the paper, so the support carries almost only the ball
  box.dofs = DofMask::verticalOnly();
  const BodyId bx = w.addBox(box);
  const double r = 0.05;
  const BodyId b = addBall(w, Vec3(0, 0, r));
  auto& support = w.emplaceCallback<BurgersSupport>(
      w, std::vector<BodyId>{bx}, rheology::BurgersParams{k1, -1.0, k2, 50.0}, kVerticalAxis);
  stepOk(w, 300000);  // 3 s: many times the Zener time constant c2/k2 = 0.01 s
  const double m = w.mass(b), mb = w.mass(bx);
  const double expected = m * g * (1.0 / kn + 1.0 / k1 + 1.0 / k2) + mb * g * (1.0 / k1 + 1.0 / k2);
  EXPECT_NEAR(r - w.position(b).z(), expected, 1e-6 * expected);
  // At rest the support's reaction equals the weight it carries (ball + box).
  EXPECT_NEAR(support.reaction(0).z(), (m + mb) * g, 1e-6 * (m + mb) * g);
  EXPECT_NEAR(support.totalReaction().z(), (m + mb) * g, 1e-6 * (m + mb) * g);
  EXPECT_EQ(support.reaction(0).x(), 0.0);  // only the vertical axis is constrained
}

TEST(BurgersSupport, StoreReferenceRelaxesTheElements) {
  DemWorld w(settings(1e-4));
  BoxDef box;
  box.half_extents = Vec3(0.1, 0.1, 0.1);
  box.mass = 1.0;
  box.dofs = DofMask::verticalOnly();
  const BodyId bx = w.addBox(box);
  auto& s = w.emplaceCallback<BurgersSupport>(
      w, std::vector<BodyId>{bx}, rheology::BurgersParams{1e3, -1, 1e3, -1}, kVerticalAxis);
  stepOk(w, 2345);
  // Elastic (Winkler) support: the reaction is -k1 u at the force-evaluation positions.
  EXPECT_GT(s.displacement(0).norm(), 1e-3);
  EXPECT_NEAR(s.reaction(0).z(), -1e3 * s.displacement(0).z(), 1e-9);
  s.storeReference(w);
  const double v = std::abs(w.velocity(bx).z());
  stepOk(w, 1);
  EXPECT_EQ(s.reaction(0).z(), 0.0);  // the first force evaluation is at the reference itself
  stepOk(w, 1);
  // Relaxed at the new reference: only the motion during one step is felt.
  EXPECT_LE(std::abs(s.reaction(0).z()), 1e3 * (v * 1e-4 + 20.0 * 1e-8) * 1.01);
  EXPECT_GT(std::abs(s.reaction(0).z()), 0.0);
}

TEST(BurgersSupport, RejectsInvalidParametersAndBodies) {
  DemWorld w(settings());
  const BodyId b = addBall(w, Vec3::Zero());
  try {
    BurgersSupport s(w, {b}, rheology::BurgersParams{-5.0, -1, 1e3, -1});
    FAIL() << "accepted k1 < 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BurgersSupport(w, {7}, rheology::BurgersParams{}), InputError);
}

TEST(DemWorld, ReportsTimeStepAboveTheCriticalOne) {
  WorldSettings s = settings(1e-3, 0.0);
  s.critical_dt_interval = 1;
  DemWorld w(s);
  w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = 1e7}));
  addFloor(w);
  addBall(w, Vec3(0, 0, 0.0499), 0.05,
          1000.0);  // m = 0.52 kg: omega = 4.4e3 rad/s, dt_crit = 4.6e-4 s
  const StepReport r = w.step();
  EXPECT_EQ(r.status, StepReport::Status::TimeStepTooLarge);
  EXPECT_NEAR(r.value, 2.0 / std::sqrt(1e7 / (1000.0 * 4.0 / 3.0 * M_PI * 1.25e-4)), 1e-9);
  EXPECT_NE(r.message.find("critical"), std::string::npos);
}

TEST(DemWorld, ReportsNonFiniteStateAndExcessiveOverlap) {
  {
    DemWorld w(settings());
    const BodyId b = addBall(w, Vec3::Zero());
    w.addCallback([b](DemWorld& wd) { wd.addForce(b, Vec3(NAN, 0, 0)); });
    const StepReport r = w.step();
    EXPECT_EQ(r.status, StepReport::Status::NonFinite);
    EXPECT_EQ(r.body, b);
  }
  {
    DemWorld w(settings());
    w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = 1e3}));
    addFloor(w);
    addBall(w, Vec3(0, 0, 0.02), 0.05);  // 60 % of the radius inside the floor
    const StepReport r = w.step();
    EXPECT_EQ(r.status, StepReport::Status::ExcessiveOverlap);
    EXPECT_NEAR(r.value, 0.6, 1e-12);
  }
}

TEST(DemWorld, RejectsInvalidSettingsAndBodies) {
  WorldSettings s;
  s.dt = -1.0;
  s.threads = 0;
  try {
    DemWorld w(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
  }
  DemWorld w(settings());
  SphereDef bad;
  bad.radius = -0.01;
  bad.density = NAN;
  try {
    w.addSphere(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos);
  }
}

TEST(ContactGeometry, ClosestPointOnTriangleCoversEveryRegion) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(
      closestPointOnTriangle(Vec3(0.2, 0.3, 5), a, b, c).isApprox(Vec3(0.2, 0.3, 0)));  // face
  EXPECT_TRUE(closestPointOnTriangle(Vec3(-1, -1, 1), a, b, c).isApprox(a));            // vertex a
  EXPECT_TRUE(closestPointOnTriangle(Vec3(2, -0.5, 0), a, b, c).isApprox(b));           // vertex b
  EXPECT_TRUE(
      closestPointOnTriangle(Vec3(0.5, -2, 0), a, b, c).isApprox(Vec3(0.5, 0, 0)));  // edge ab
  EXPECT_TRUE(
      closestPointOnTriangle(Vec3(1, 1, 0), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));  // edge bc
  EXPECT_TRUE(
      closestPointOnTriangle(Vec3(-3, 0.25, 0), a, b, c).isApprox(Vec3(0, 0.25, 0)));  // edge ca
}

TEST(DemWorld, SphereRestsOnAFacetedMeshAtTheStaticOverlap) {
  // A fixed 20-gon prism (the plate's shape) as the floor: a ball settles to m g / kn on its top
  // face, whether above a face interior or right above a cap triangle's edge.
  for (const Vec3& xy : {Vec3(0.03, 0.02, 0), Vec3(0.0, 0.0, 0), Vec3(0.1, 0.0, 0)}) {
    DemWorld w(settings(1e-5));
    const double kn = 1e5;
    w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = kn, .cn = 30.0}));
    const TriangleMesh prism = makePrism(20, 0.15, 0.02);
    MeshDef md;
    md.mesh = &prism;
    md.position = Vec3(0, 0, -0.01);  // top face at z = 0
    md.mass = 10.0;
    md.inertia = Mat3::Identity();
    md.bounding_radius = 0.16;
    md.material = kWall;
    md.dofs = DofMask::fixed();
    w.addMesh(md);
    const double r = 0.02;
    const BodyId b = addBall(w, xy + Vec3(0, 0, r + 0.001), r);
    stepOk(w, 100000);
    const double expected = w.mass(b) * 10.0 / kn;
    EXPECT_NEAR(r - w.position(b).z(), expected, 1e-3 * expected) << xy.transpose();
    EXPECT_NEAR(w.position(b).x(), xy.x(), 1e-9);  // a flat face pushes straight up
    EXPECT_EQ(w.activeContactCount(), 1);          // one contact, not one per triangle
  }
}

TEST(DemWorld, SphereOnAMeshEdgeIsPushedAlongTheEdgeNormal) {
  DemWorld w(settings(1e-5, 0.0));
  w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = 1e5}));
  const TriangleMesh prism =
      makePrism(4, std::sqrt(2.0) * 0.1, 0.2);  // a 0.2 m cube, rotated 45 deg
  MeshDef md;
  md.mesh = &prism;
  md.mass = 1.0;
  md.inertia = Mat3::Identity();
  md.bounding_radius = 0.2;
  md.material = kWall;
  md.dofs = DofMask::fixed();
  md.orientation = Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()));  // faces now axis-aligned
  w.addMesh(md);
  // Sphere centre diagonally out from the top edge at x = 0.1, z = 0.1, overlapping by 1 mm.
  const double r = 0.02;
  const Vec3 dir = Vec3(1, 0, 1).normalized();
  addBall(w, Vec3(0.1, 0.0, 0.1) + dir * (r - 1e-3), r);
  stepOk(w, 1);
  const auto cs = w.contacts();
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].overlap, 1e-3, 1e-12);
  EXPECT_TRUE(cs[0].normal.isApprox(dir, 1e-12));
}

TEST(DemWorld, BodiesAddedAfterTheFirstStepGetTheirContacts) {
  // The broadphase is sized at the first step (2 N handles, at least 1024). Bodies added later,
  // beyond that capacity and outside the domain it was given, must still find their contacts:
  // 700 pairs of spheres, each pair overlapping by 1 mm, added after one step of a single ball.
  DemWorld w(settings(1e-6, 0.0));
  const double kn = 1e5, r = 0.01, overlap = 1e-3;
  w.setContactModel(kBall, kBall, ContactModel::makeLinear({.kn = kn}));
  addBall(w, Vec3(0, 0, 0), r);
  stepOk(w, 1);
  constexpr int kPairs = 700;  // 1401 bodies: beyond the 1024 handles of the first broadphase
  std::vector<BodyId> left;
  for (int k = 0; k < kPairs; ++k) {
    const Vec3 c(5.0 + 0.1 * (k % 30), 0.1 * (k / 30), 3.0);  // far outside the first domain
    left.push_back(addBall(w, c, r));
    addBall(w, c + Vec3(2 * r - overlap, 0, 0), r);
  }
  stepOk(w, 1);
  EXPECT_EQ(w.activeContactCount(), kPairs);
  for (const BodyId a : left)
    ASSERT_NEAR(w.contactForce(a).x(), -kn * overlap, 1e-9 * kn * overlap) << a;
}

TEST(DemWorld, ABodyAddedLateInsideTheDomainIsRegisteredAloneAndGetsItsContacts) {
  // The plate's case: a body added to a running world, inside the broadphase's domain and
  // capacity, is registered alone (no O(N^2) rebuild of the sweep and prune) and must see its
  // contacts at once, as must every body that was there before.
  DemWorld w(settings(1e-6, 0.0));
  const double kn = 1e5, r = 0.01, overlap = 1e-3;
  w.setContactModel(kBall, kBall, ContactModel::makeLinear({.kn = kn}));
  std::vector<BodyId> first;
  for (int k = 0; k < 20; ++k) first.push_back(addBall(w, Vec3(0.1 * k, 0, 0), r));
  stepOk(w, 1);
  EXPECT_EQ(w.activeContactCount(), 0);
  std::vector<BodyId> late;
  for (int k = 0; k < 20; ++k) late.push_back(addBall(w, Vec3(0.1 * k + 2 * r - overlap, 0, 0), r));
  stepOk(w, 1);
  EXPECT_EQ(w.activeContactCount(), 20);
  for (int k = 0; k < 20; ++k) {
    ASSERT_NEAR(w.contactForce(first[k]).x(), -kn * overlap, 1e-9 * kn * overlap) << k;
    ASSERT_NEAR(w.contactForce(late[k]).x(), kn * overlap, 1e-9 * kn * overlap) << k;
  }
}

TEST(DemWorld, ABodyReleasedNextToAnImmovableOneGetsItsContactAtOnce) {
  // Pairs of two immovable bodies are dropped from the candidates. A ball held fixed while it
  // overlaps the fixed floor by 1 mm, then released: its very next step must see the floor
  // (kn * overlap upward), not wait until something moves half a skin.
  DemWorld w(settings(1e-6, 0.0));
  const double kn = 2e4, r = 0.05, overlap = 1e-3;
  w.setContactModel(kWall, kBall, ContactModel::makeLinear({.kn = kn}));
  addFloor(w);
  SphereDef s;
  s.position = Vec3(0, 0, r - overlap);
  s.radius = r;
  s.density = 1000.0;
  s.material = kBall;
  s.dofs = DofMask::fixed();
  const BodyId b = w.addSphere(s);
  stepOk(w, 3);
  EXPECT_EQ(w.activeContactCount(), 0);  // two immovable bodies: no contact computed
  w.setDofs(b, DofMask::free());
  stepOk(w, 1);
  EXPECT_EQ(w.activeContactCount(), 1);
  EXPECT_NEAR(w.contactForce(b).z(), kn * overlap, 1e-9 * kn * overlap);
}

TEST(DemWorld, ContactsDescribeThePosesOfTheLastForceEvaluation) {
  // contacts() recomputes a pair's normal, overlap and point when asked (the pair loop does not
  // store them): they must be those at which the forces were computed, not those after the
  // integration moved and turned the bodies. A ball strikes a free box off its centre and sets it
  // spinning; with a pure normal spring the stored force on the ball is kn * overlap * normal of
  // the same evaluation, and it is the ball's gathered contact force.
  DemWorld w(settings(1e-5, 0.0));
  const double kn = 1e5;
  w.setContactModel(kBall, kBall, ContactModel::makeLinear({.kn = kn}));
  BoxDef box;
  box.half_extents = Vec3(0.1, 0.05, 0.05);
  box.mass = 1.0;
  box.material = kBall;
  box.dofs = DofMask::free();
  w.addBox(box);
  const BodyId ball = addBall(w, Vec3(0.1 + 0.05 + 1e-4, 0.04, 0.0), 0.05);
  w.setVelocity(ball, Vec3(-1.0, 0.0, 0.0));
  int checked = 0;
  for (int s = 0; s < 1500; ++s) {
    stepOk(w, 1);
    for (const ContactInfo& c : w.contacts()) {
      ASSERT_EQ(c.b, ball);
      const Vec3 expected = (kn * c.overlap) * c.normal;
      for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(c.force[d], expected[d], 1e-12 * kn * c.overlap) << "step " << s;
        EXPECT_NEAR(w.contactForce(ball)[d], expected[d], 1e-12 * kn * c.overlap) << "step " << s;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(w.orientation(0).angularDistance(Quat::Identity()), 1e-3);  // the box did turn
}

TEST(DemWorld, ARestoredStateContinuesBitwiseLikeTheOriginal) {
  // Checkpoint/resume rests on this: a world restored from a captured state, in a scene built
  // the same way, continues exactly as the original (every double equal). Spinning balls with
  // friction on a floor and on a free box, so that rotations and inertia tensors matter.
  auto build = [](DemWorld& w) {
    const rheology::LinearContactParams p{.kn = 1e5, .cn = 5.0, .kt = 5e4, .mu = 0.5};
    w.setContactModel(kWall, kBall, ContactModel::makeLinear(p));
    w.setContactModel(kBall, kBall, ContactModel::makeLinear(p));
    addFloor(w);
    BoxDef box;
    box.position = Vec3(0.3, 0, 0.05);
    box.half_extents = Vec3(0.04, 0.03, 0.05);
    box.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(0, 0, 1)));
    box.mass = 0.5;
    box.material = kBall;
    box.dofs = DofMask{Vec3(1, 1, 0), Vec3::Ones()};  // no box-floor contact: it slides on z = 0.05
    w.addBox(box);
    for (int k = 0; k < 4; ++k)
      addBall(w, Vec3(0.1 * k, 0.02 * k, 0.06 + 0.03 * k), 0.03 + 0.005 * k);
  };
  DemWorld a(settings(1e-5)), b(settings(1e-5));
  build(a);
  build(b);
  for (BodyId i = 2; i < a.bodyCount(); ++i) a.setVelocity(i, Vec3(1.0, -0.2 * i, 0));
  stepOk(a, 2000);  // a ball touches a box at this step: the state carries a pair's normal
  const WorldState captured = a.captureState();
  b.restoreState(captured);
  // Captured again before any step, the restored world writes the same pairs and normals back.
  const WorldState again = b.captureState();
  ASSERT_EQ(again.pairs.size(), captured.pairs.size());
  ASSERT_FALSE(captured.pairs.empty());
  for (size_t k = 0; k < captured.pairs.size(); ++k) {
    EXPECT_EQ(again.pairs[k].normal, captured.pairs[k].normal) << "pair " << k;
    EXPECT_NE(captured.pairs[k].normal, Vec3::Zero()) << "pair " << k;
  }
  stepOk(a, 3000);
  stepOk(b, 3000);
  for (int i = 0; i < a.bodyCount(); ++i) {
    EXPECT_EQ(a.position(i), b.position(i)) << "body " << i;
    EXPECT_EQ(a.orientation(i).coeffs(), b.orientation(i).coeffs()) << "body " << i;
    EXPECT_EQ(a.angularVelocity(i), b.angularVelocity(i)) << "body " << i;
  }
}
