// Tests of the rotational Burgers support: a box tilting about x under a constant moment against
// the exact solution of the linear ODE of its inertia on a Zener moment support (a matrix
// exponential in this file, independent of the stepper's), measured order 2 in dt, the late-time
// creep angle M J(t) up to the inertial correction, the critical time step of the rotation rows,
// and the validation of the parameters.
#include "world/rotational_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "core/error.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;
using namespace subgrade::world;

namespace {

// Zener moment support: k1 in series with k2 || c2 (tau = c2/k2 = 0.1 s), and a box of inertia
// about x of 1.01e-3 kg m^2 (mass 0.3 kg, half extents 0.1, 0.1, 0.01 m): natural frequency
// sqrt(k1/I) = 315 rad/s.
constexpr double kK1 = 100.0, kK2 = 50.0, kC2 = 5.0;  // [N m/rad], [N m/rad], [N m s/rad]
constexpr double kMoment = 0.2;                       // [N m]

struct TiltWorld {
  std::unique_ptr<DemWorld> w;
  BodyId box = kNoBody;
  RotationalBurgersSupport* support = nullptr;
};

TiltWorld makeTiltWorld(double dt, const rheology::BurgersParams& p) {
  WorldSettings s;
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.critical_dt_interval = 1;
  TiltWorld t;
  t.w = std::make_unique<DemWorld>(s);
  BoxDef b;
  b.half_extents = Vec3(0.1, 0.1, 0.01);
  b.mass = 0.3;
  b.dofs = DofMask{Vec3(0, 0, 1), Vec3(1, 0, 0)};  // as a tile: vertical, tilting about x only
  t.box = t.w->addBox(b);
  const std::array<rheology::BurgersParams, 3> params{p, p, p};
  t.support = &t.w->emplaceCallback<RotationalBurgersSupport>(*t.w, std::vector<BodyId>{t.box},
                                                              params, AxisMask{true, false, false});
  const BodyId box = t.box;
  t.w->addCallback([box](DemWorld& wd) { wd.addTorque(box, Vec3(kMoment, 0, 0)); });
  return t;
}

double inertiaX() { return 0.3 / 3.0 * (0.1 * 0.1 + 0.01 * 0.01); }

// The exact tilt angle: x = [theta, omega, z] (z the Kelvin-Voigt rotation), I omega' = M -
// k1 (theta - z), c2 z' = k1 (theta - z) - k2 z, from rest; x(t) from exp of the augmented
// matrix [[A t, b t], [0, 0]].
double exactAngle(double t) {
  const double I = inertiaX();
  Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
  n(0, 1) = 1.0;
  n(1, 0) = -kK1 / I;
  n(1, 2) = kK1 / I;
  n(1, 3) = kMoment / I;
  n(2, 0) = kK1 / kC2;
  n(2, 2) = -(kK1 + kK2) / kC2;
  n *= t;
  const Eigen::Matrix4d e = n.exp();
  return e(0, 3);  // from x0 = 0 with the constant input 1 in the fourth slot
}

// The largest error of the tilt angle over 0.5 s against the exact one [rad].
double tiltError(double dt) {
  TiltWorld t = makeTiltWorld(dt, rheology::BurgersParams{kK1, -1.0, kK2, kC2});
  const long steps = std::lround(0.5 / dt);
  double err = 0.0;
  for (long k = 0; k < steps; ++k) {
    const StepReport r = t.w->step();
    EXPECT_TRUE(r.ok()) << r.message;
    if (!r.ok()) return kInf;
    // The support saw the orientation at the force time: compare there.
    const double theta = t.support->rotation(0).x();
    err = std::max(err, std::abs(theta - exactAngle(t.w->forceTime())));
  }
  return err;
}

}  // namespace

TEST(RotationalSupport, TiltUnderAConstantMomentFollowsTheExactSolution) {
  // dt = 1e-5 s is omega dt = 3e-3: a second-order error of about (omega dt)^2 = 1e-5 of the
  // oscillation's amplitude M/k1; the creep angle at 0.5 s is about M (1/k1 + 1/k2) = 6e-3 rad.
  const double err = tiltError(1e-5);
  const double theta_end = exactAngle(0.5);
  EXPECT_LT(err, 1e-5 * theta_end) << "err " << err << " of " << theta_end;
}

TEST(RotationalSupport, TiltConvergesAtSecondOrder) {
  const double e1 = tiltError(4e-5), e2 = tiltError(2e-5);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.3) << e1 << " " << e2;
}

TEST(RotationalSupport, CreepAngleApproachesTheComplianceTimesTheMoment) {
  // After the oscillation has decayed (rate k1 / (2 c2) = 10 /s, so e^-20 by 2 s), the angle is
  // M J(t) less the inertial term I theta'' / k_eff, of relative size I / (k2 tau^2) = 2e-3 here,
  // and which vanishes with the creep rate: at 2 s, theta'' ~ M/(k2 tau^2) e^-20, negligible.
  TiltWorld t = makeTiltWorld(1e-5, rheology::BurgersParams{kK1, -1.0, kK2, kC2});
  for (long k = 0; k < 200000; ++k) ASSERT_TRUE(t.w->step().ok());
  const double tt = t.w->forceTime();
  const double j = 1.0 / kK1 + (1.0 - std::exp(-kK2 * tt / kC2)) / kK2;
  EXPECT_NEAR(t.support->rotation(0).x(), kMoment * j, 1e-6 * kMoment * j);
  // The reaction balances the applied moment, and no other axis is touched.
  EXPECT_NEAR(t.support->moment(0).x(), -kMoment, 1e-6 * kMoment);
  EXPECT_EQ(t.support->moment(0).y(), 0.0);
  EXPECT_EQ(t.w->orientation(t.box).y(), 0.0);
}

TEST(RotationalSupport, ATimeStepAboveTheRotationRowsIsRefused) {
  // k1 = 1e4 N m/rad on I = 1.01e-3 kg m^2: critical step 2 sqrt(I/k1) = 6.4e-4 s. No contact
  // and no translational stiffness: only the rotation rows can refuse it.
  const rheology::BurgersParams stiff{1e4, -1.0, 1e4, -1.0};
  {
    TiltWorld t = makeTiltWorld(1e-3, stiff);
    const StepReport r = t.w->step();
    EXPECT_EQ(r.status, StepReport::Status::TimeStepTooLarge) << r.message;
    EXPECT_EQ(r.body, t.box);
    EXPECT_NEAR(r.value, 2.0 * std::sqrt(inertiaX() / 1e4), 1e-9);
  }
  {
    TiltWorld t = makeTiltWorld(5e-4, stiff);
    EXPECT_TRUE(t.w->step().ok());
  }
}

TEST(RotationalSupport, RejectsInvalidParametersOfAConstrainedAxis) {
  WorldSettings s;
  DemWorld w(s);
  BoxDef b;
  b.dofs = DofMask{Vec3(0, 0, 1), Vec3(1, 1, 0)};
  const BodyId box = w.addBox(b);
  const rheology::BurgersParams good{1e3, -1.0, 1e3, 10.0}, bad{-1.0, 0.0, 1e3, 10.0};
  try {
    RotationalBurgersSupport r(w, {box}, {good, bad, bad}, AxisMask{true, true, false});
    FAIL() << "accepted k1 < 0 about y";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("about y"), std::string::npos) << m;
    EXPECT_NE(m.find("k1"), std::string::npos) << m;
    EXPECT_NE(m.find("c1"), std::string::npos) << m;
    EXPECT_EQ(m.find("about x"), std::string::npos) << m;
    EXPECT_EQ(m.find("about z"), std::string::npos) << m;  // not constrained: not read
  }
  EXPECT_THROW(RotationalBurgersSupport(w, {5}, {good, good, good}), InputError);
  EXPECT_NO_THROW(RotationalBurgersSupport(w, {box}, {good, good, bad}, kTiltAxes));
}

TEST(RotationalSupport, RotationVectorIsAngleTimesAxis) {
  const Quat ref(Eigen::AngleAxisd(0.3, Vec3(0, 0, 1)));
  const Quat q = Quat(Eigen::AngleAxisd(0.01, Vec3(1, 0, 0))) * ref;
  const Vec3 th = RotationalBurgersSupport::rotationVector(q, ref);
  EXPECT_NEAR(th.x(), 0.01, 1e-15);
  EXPECT_NEAR(th.y(), 0.0, 1e-15);
  EXPECT_NEAR(th.z(), 0.0, 1e-15);
  EXPECT_EQ(RotationalBurgersSupport::rotationVector(ref, ref), Vec3::Zero());
}
