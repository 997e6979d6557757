// The rotational soft contact on the DEM world against the independent reference: order 2 in dt,
// the accuracy at the finest step, the geometry the contact detection measures, bad input.
#include "scenarios/rotational_soft_contact.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/error.hpp"

using namespace subgrade;
using namespace subgrade::scenarios;

namespace {

RotationalSoftContactConfig config(double dt) {
  RotationalSoftContactConfig c;
  c.dt = dt;
  c.t_end = 2.0;  // nine contact episodes
  return c;
}

// The reference does not depend on dt: solved once.
const reference::RotationalSoftContactSolution& referenceSolution() {
  static const auto ref = runRotationalSoftContactReference(config(1e-5));
  return ref;
}

}  // namespace

TEST(RotationalSoftContact, ConvergesAtOrderTwoInDtToTheReference) {
  const std::array<double, 3> dts = {2e-5, 1e-5, 5e-6};
  std::array<RotationalSoftContactComparison, 3> cmp;
  for (int k = 0; k < 3; ++k) {
    const auto c = config(dts[k]);
    cmp[k] = compare(runRotationalSoftContactDem(c), referenceSolution(), c);
    EXPECT_EQ(cmp[k].episodes_dem, cmp[k].episodes_ref) << "dt = " << dts[k];
  }
  EXPECT_EQ(cmp[2].episodes_ref, 9);
  for (int k = 0; k < 2; ++k) {
    // Velocity Verlet is second order; the contact switches fall at arbitrary points of a step,
    // which moves the ratio about 4 (measured orders 1.92 and 1.93 for both z and theta here;
    // single halvings from 4e-5 to 1.25e-6 s range from 1.77 to 2.26, the slope over all 1.97).
    const double order_z = std::log2(cmp[k].max_abs_dz / cmp[k + 1].max_abs_dz);
    const double order_theta = std::log2(cmp[k].max_abs_dtheta / cmp[k + 1].max_abs_dtheta);
    EXPECT_GE(order_z, 1.8) << "dt = " << dts[k];
    EXPECT_LE(order_z, 2.2) << "dt = " << dts[k];
    EXPECT_GE(order_theta, 1.8) << "dt = " << dts[k];
    EXPECT_LE(order_theta, 2.2) << "dt = " << dts[k];
  }
  // At dt = 5e-6 s (measured 7.7e-9 m and 1.66e-8 rad, of a 77 mm bounce and 39 mrad tilt).
  EXPECT_LT(cmp[2].max_abs_dz, 1.5e-8);
  EXPECT_LT(cmp[2].max_abs_dtheta, 3e-8);
  ASSERT_FALSE(cmp[2].peaks_ref.empty());
  ASSERT_EQ(cmp[2].peaks_dem.size(), cmp[2].peaks_ref.size());
  EXPECT_NEAR(cmp[2].peaks_dem[0].R / cmp[2].peaks_ref[0].R, 1.0, 1e-5);
  EXPECT_GT(cmp[2].max_abs_theta, 0.01);  // the support is exercised
  EXPECT_LT(cmp[2].max_abs_theta, 0.07);  // and the tilt stays a few degrees
}

TEST(RotationalSoftContact, DemMeasuresTheExactTiltedFaceNotTheSmallAngleOne) {
  const auto c = config(1e-5);
  const auto dem = runRotationalSoftContactDem(c);
  auto p = referenceParams(c);
  p.geometry = reference::TiltGeometry::SmallAngle;
  const auto lin = reference::solveRotationalSoftContact(p, c.t_end, c.sample_dt);
  const double exact = compare(dem, referenceSolution(), c).max_abs_dz;
  const double small_angle = compare(dem, lin, c).max_abs_dz;
  // The small-angle gap keeps the lever at e; the DEM's box-sphere contact sees the foot of the
  // normal move by u sin theta (3 % of e at the largest tilt). Measured: 8.7 mm against 2.9e-8 m.
  EXPECT_GT(small_angle, 100.0 * exact);
}

TEST(RotationalSoftContact, NothingActsOnTheTileBeforeTheTouchAndTheLeverIsAboutE) {
  const auto dem = runRotationalSoftContactDem(config(1e-5));
  // Before the first touch (0.1 s) nothing acts on the tile; in contact, the contact moment is
  // the normal force times a lever of about e = 0.1 m, pushing the +y side down.
  for (const auto& r : dem.rows) {
    if (r.t < 0.099) {
      EXPECT_EQ(r.normal_force, 0.0);
      EXPECT_EQ(r.theta, 0.0);
      EXPECT_EQ(r.support_moment, 0.0);
    }
    if (r.normal_force > 1.0) {
      EXPECT_NEAR(-r.contact_moment / r.normal_force, 0.1, 0.01) << "t = " << r.t;
    }
  }
}

TEST(RotationalSoftContact, BadConfigIsRejectedWithEveryProblem) {
  RotationalSoftContactConfig c;
  c.eccentricity = 0.25;  // beyond the 0.2 m half width
  c.k1 = -1.0;
  const auto problems = validate(c);
  ASSERT_EQ(problems.size(), 2u) << "the dt check runs only once the parameters are valid";
  EXPECT_NE(problems[0].find("eccentricity"), std::string::npos);
  EXPECT_NE(problems[1].find("k1"), std::string::npos);
  c = RotationalSoftContactConfig{};
  c.dt = 3e-4;  // does not divide the 1 ms output interval
  const auto p2 = validate(c);
  ASSERT_EQ(p2.size(), 1u);
  EXPECT_NE(p2[0].find("dt"), std::string::npos);
  EXPECT_THROW(runRotationalSoftContactDem(c), InputError);
}
