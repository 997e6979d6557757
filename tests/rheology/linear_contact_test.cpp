// The linear spring-dashpot law with Coulomb friction (the soft-contact validation's k3 law).
#include "rheology/linear_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace subgrade;
using namespace subgrade::rheology;

namespace {
ContactKinematics kin(double overlap, const Vec3& v = Vec3::Zero(), const Vec3& n = Vec3::UnitZ()) {
  ContactKinematics k;
  k.normal = n;
  k.overlap = overlap;
  k.rel_velocity = v;
  k.dt = 1e-4;
  return k;
}
}  // namespace

TEST(LinearContact, NormalForceIsKnTimesOverlap) {
  ContactHistory h;
  const auto load = linearContact({.kn = 1e4}, kin(2e-3), h);
  EXPECT_DOUBLE_EQ(load.normal_force, 20.0);
  EXPECT_TRUE(load.force.isApprox(Vec3(0, 0, 20.0)));
  EXPECT_EQ(linearContact({.kn = 1e4}, kin(-1e-3), h).normal_force, 0.0);  // apart: no force
}

TEST(LinearContact, DampingOpposesApproachButNeverPulls) {
  ContactHistory h;
  // b approaching a (vn < 0): the dashpot adds repulsion.
  EXPECT_DOUBLE_EQ(
      linearContact({.kn = 1e4, .cn = 100.0}, kin(1e-3, Vec3(0, 0, -0.1)), h).normal_force, 20.0);
  // Separating fast: spring 10 N minus dashpot 50 N would pull: clamped to zero.
  EXPECT_EQ(linearContact({.kn = 1e4, .cn = 100.0}, kin(1e-3, Vec3(0, 0, 0.5)), h).normal_force,
            0.0);
}

TEST(LinearContact, TangentialSpringThenCoulombCap) {
  const LinearContactParams p{.kn = 1e4, .cn = 0.0, .kt = 5e3, .mu = 0.5};
  ContactHistory h;
  // b slides along +x at 0.01 m/s: the elastic force grows by kt v dt per step, against the slip.
  const auto l1 = linearContact(p, kin(1e-3, Vec3(0.01, 0, 0)), h);
  EXPECT_NEAR(l1.force.x(), -5e3 * 0.01 * 1e-4, 1e-15);
  for (int i = 0; i < 10000; ++i) linearContact(p, kin(1e-3, Vec3(0.01, 0, 0)), h);
  const auto l2 = linearContact(p, kin(1e-3, Vec3(0.01, 0, 0)), h);
  EXPECT_NEAR(l2.force.x(), -0.5 * 10.0, 1e-12);  // capped at mu Fn
  EXPECT_NEAR(h.tangential_force.norm(), 5.0, 1e-12);
}

TEST(LinearContact, HistoryIsRotatedIntoTheNewTangentPlane) {
  const LinearContactParams p{.kn = 1e4, .kt = 5e3, .mu = 10.0};
  ContactHistory h;
  h.tangential_force = Vec3(1.0, 0, 0);
  const Vec3 n = Vec3(0.1, 0, 1).normalized();
  const auto load = linearContact(p, kin(1e-3, Vec3::Zero(), n), h);
  EXPECT_NEAR(h.tangential_force.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(h.tangential_force.norm(), 1.0, 1e-15);  // magnitude kept
  EXPECT_NEAR((load.force - load.normal_force * n).norm(), 1.0, 1e-12);
}

TEST(LinearContact, ValidateNamesEveryBadParameter) {
  const auto problems = validate(LinearContactParams{.kn = -1.0, .cn = NAN, .kt = 0.0, .mu = -0.1});
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("kn [N/m] = -1"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("cn [N s/m] = nan"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("mu [-] = -0.1"), std::string::npos) << problems[2];
  EXPECT_TRUE(validate(LinearContactParams{}).empty());
}
