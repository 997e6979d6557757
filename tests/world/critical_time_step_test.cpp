// Tests of the critical stiffness and time step of a contact, without a world.
#include "world/critical_time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "world/contact_model.hpp"

using namespace subgrade;
using namespace subgrade::world;

TEST(CriticalTimeStep, OneContactGivesTheClosedForm) {
  rheology::LinearContactParams p;
  p.kn = 1e4;
  p.kt = 4e3;
  const double kc = criticalStiffness(ContactModel::makeLinear(p), 0.0, 0.0);
  EXPECT_EQ(kc, 1.4e4);  // 3.5 kt > kn
  // Against an immovable partner: 2 sqrt(m / kc).
  EXPECT_DOUBLE_EQ(singleContactCriticalTimeStep(kc, 2.0, kInf), 2.0 * std::sqrt(2.0 / 1.4e4));
  // Two equal masses: lambda = 2 kc / m.
  EXPECT_DOUBLE_EQ(singleContactCriticalTimeStep(kc, 2.0, 2.0), 2.0 * std::sqrt(1.0 / 1.4e4));
  EXPECT_EQ(criticalTimeStep(0.0), kInf);
  EXPECT_EQ(criticalStiffness(ContactModel{}, 1.0, 1.0), 0.0);
}
