// Tests of the support with Kelvin chains: a box under a constant vertical force creeps as the
// force times the chain's creep compliance (the Prony closed form), N = 1 moves bitwise as the
// Burgers support, the checkpoint state round-trips, and invalid chains are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "rheology/kelvin_chain.hpp"
#include "world/burgers_support.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;
using namespace subgrade::world;

namespace {

constexpr double kForce = 50.0;  // [N], pushing down

// Three units with retardation times 0.01, 0.04, 0.1 s, and the Maxwell dashpot on (tau0 = 20 s).
rheology::KelvinChainParams threeUnits() {
  rheology::KelvinChainParams p;
  p.k0 = 2.0e4;
  p.c0 = 4.0e5;
  p.addUnit(1.0e4, 1.0e2);
  p.addUnit(2.0e4, 8.0e2);
  p.addUnit(4.0e4, 4.0e3);
  return p;
}

struct BoxOnSupport {
  std::unique_ptr<DemWorld> w;
  BodyId box = kNoBody;
  BurgersSupport* support = nullptr;
};

template <class Params>
BoxOnSupport makeBox(const Params& p, double dt) {
  WorldSettings s;
  s.gravity = Vec3::Zero();
  s.dt = dt;
  BoxOnSupport t;
  t.w = std::make_unique<DemWorld>(s);
  BoxDef b;
  b.half_extents = Vec3(0.05, 0.05, 0.02);
  b.mass = 0.2;
  b.dofs = DofMask::verticalOnly();
  t.box = t.w->addBox(b);
  t.support =
      &t.w->emplaceCallback<BurgersSupport>(*t.w, std::vector<BodyId>{t.box}, p, kVerticalAxis);
  const BodyId box = t.box;
  t.w->addCallback([box](DemWorld& wd) { wd.addForce(box, Vec3(0, 0, -kForce)); });
  return t;
}

}  // namespace

TEST(KelvinChainSupport, CreepUnderAConstantForceFollowsTheCompliance) {
  // The box (0.2 kg) rings on k0 at sqrt(k0 / m) = 316 rad/s, damped by the units' dashpots;
  // after 1.5 s that and the units' transients (slowest tau 0.1 s: e^-15) are gone, and what is
  // left is the Maxwell creep at a constant rate (no acceleration): the settlement is F J(t)
  // within the integrator's error on a motion that is linear in time, far below 1e-6.
  const rheology::KelvinChainParams p = threeUnits();
  BoxOnSupport t = makeBox(p, 1e-5);
  for (long k = 0; k < 150000; ++k) ASSERT_TRUE(t.w->step().ok());
  const double tt = t.w->forceTime();
  const double expected = kForce * rheology::creepCompliance(p, tt);
  const double settlement = -t.support->displacement(0).z();
  EXPECT_NEAR(settlement, expected, 1e-6 * expected) << "t " << tt;
  EXPECT_NEAR(t.support->reaction(0).z(), kForce, 1e-6 * kForce);
  EXPECT_TRUE(t.support->isKelvinChain());
  EXPECT_EQ(t.support->chainParams().n, 3);
}

TEST(KelvinChainSupport, OneUnitMovesBitwiseAsTheBurgersSupport) {
  const rheology::BurgersParams b{1.25e4, -1.0, 6.25e3, 1.25e4};
  BoxOnSupport burgers = makeBox(b, 2e-5);
  BoxOnSupport chain = makeBox(rheology::fromBurgers(b), 2e-5);
  for (long k = 0; k < 20000; ++k) {
    ASSERT_TRUE(burgers.w->step().ok());
    ASSERT_TRUE(chain.w->step().ok());
    ASSERT_EQ(burgers.w->position(burgers.box).z(), chain.w->position(chain.box).z()) << k;
    ASSERT_EQ(burgers.support->reaction(0).z(), chain.support->reaction(0).z()) << k;
  }
}

TEST(KelvinChainSupport, CheckpointStateRoundTripsAndResumesBitwise) {
  const rheology::KelvinChainParams p = threeUnits();
  BoxOnSupport a = makeBox(p, 2e-5);
  for (long k = 0; k < 3000; ++k) ASSERT_TRUE(a.w->step().ok());
  // Per body and constrained axis: s, z_1..z_3, u_prev.
  const std::vector<double> flat = a.support->chainStateArray();
  ASSERT_EQ(flat.size(), 5u);
  const WorldState ws = a.w->captureState();

  BoxOnSupport b = makeBox(p, 2e-5);
  b.w->restoreState(ws);
  b.support->restore({a.support->reference(0)}, a.support->states());
  EXPECT_FALSE(b.support->restoreChainState(std::vector<double>(4, 0.0)));
  ASSERT_TRUE(b.support->restoreChainState(flat));
  EXPECT_EQ(b.support->chainStateArray(), flat);
  for (long k = 0; k < 2000; ++k) {
    ASSERT_TRUE(a.w->step().ok());
    ASSERT_TRUE(b.w->step().ok());
  }
  EXPECT_EQ(a.w->position(a.box).z(), b.w->position(b.box).z());
  EXPECT_EQ(a.support->chainStateArray(), b.support->chainStateArray());
}

TEST(KelvinChainSupport, RejectsInvalidChains) {
  WorldSettings s;
  s.gravity = Vec3::Zero();
  DemWorld w(s);
  BoxDef b;
  b.mass = 1.0;
  const BodyId box = w.addBox(b);
  rheology::KelvinChainParams bad = threeUnits();
  bad.k0 = -1.0;
  bad.c[1] = 0.0;
  try {
    BurgersSupport sup(w, {box}, bad, kVerticalAxis);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_NE(e.problems().front().find("Kelvin-chain support: k0"), std::string::npos);
  }
  EXPECT_THROW(BurgersSupport(w, {3}, threeUnits(), kVerticalAxis), InputError);
}
