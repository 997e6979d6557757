// The rotational soft-contact reference against closed forms: free fall, the in-contact 2-DOF
// linear oscillator (small-angle geometry, Kelvin-Voigt branch off) by its normal modes, the
// energy balance with the dashpot, and bad input.
#include "reference/rotational_soft_contact_reference.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace subgrade::reference {
namespace {

const RotationalSoftContactSolution& defaultCase() {
  static const RotationalSoftContactSolution sol =
      solveRotationalSoftContact(RotationalSoftContactParams{}, 2.0, 1e-3);
  return sol;
}

TEST(RotationalSoftContactReference, FallsFreelyOntoAnUntouchedTileBeforeFirstTouch) {
  const RotationalSoftContactParams p;
  const auto& sol = defaultCase();
  ASSERT_FALSE(sol.events.empty());
  ASSERT_TRUE(sol.events.front().touching);
  // Touch when u0 - g t^2 / 2 = r + h (the face is level until then).
  const double t_touch = std::sqrt(2.0 * (p.u0 - p.r - p.h) / p.g);
  // Bracket 1e-13 s plus position round-off over an approach speed of 1 m/s (measured 2.7e-14 s).
  EXPECT_NEAR(sol.events.front().t, t_touch, 1e-12);
  int checked = 0;
  for (const auto& s : sol.samples) {
    if (s.t > t_touch - 1e-6) break;
    // RK integrates a quadratic exactly: round-off only (measured 1e-16 m).
    EXPECT_NEAR(s.u, p.u0 - 0.5 * p.g * s.t * s.t, 1e-12) << "t = " << s.t;
    EXPECT_EQ(s.theta, 0.0) << "t = " << s.t;
    EXPECT_EQ(s.normal_force, 0.0) << "t = " << s.t;
    ++checked;
  }
  EXPECT_EQ(checked, 100);  // samples 0 .. 99 ms precede the touch at 0.1 s
}

// In contact with the small-angle geometry and the Kelvin-Voigt branch off, the system is
// M q'' + K q = f with q = (u, theta): a 2-DOF linear oscillator about its static equilibrium.
TEST(RotationalSoftContactReference, InContactItIsTheTwoModeLinearOscillator) {
  RotationalSoftContactParams p;
  p.geometry = TiltGeometry::SmallAngle;
  p.c2 = -1.0;  // branch off: the support is the spring k1 alone
  // Static equilibrium: k3 d = m g, k1 theta = -k3 d e; d = r + h - u + e theta.
  const double d_s = p.m * p.g / p.k3;
  const double theta_s = -p.e * p.m * p.g / p.k1;
  const double u_s = p.r + p.h + p.e * theta_s - d_s;
  // Start displaced (d stays > 0: 4.2 mm static, 1.5 mm + 0.1 * 3 mrad of disturbance).
  const Eigen::Vector2d q0(1.5e-3, 3e-3);
  p.u0 = u_s + q0(0);
  p.theta0 = theta_s + q0(1);
  const double t_end = 1.0;
  const auto sol = solveRotationalSoftContact(p, t_end, 1e-3);
  ASSERT_TRUE(sol.events.empty()) << "the contact must stay closed";

  Eigen::Matrix2d M, K;
  M << p.m, 0.0, 0.0, p.I;
  K << p.k3, -p.k3 * p.e, -p.k3 * p.e, p.k3 * p.e * p.e + p.k1;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> eig(K, M);
  const Eigen::Vector2d w = eig.eigenvalues().cwiseSqrt();
  const Eigen::Matrix2d V = eig.eigenvectors();  // M-orthonormal
  // The two frequencies [rad/s], roots of (k3 - w^2 m)(k1 + k3 e^2 - w^2 I) = (k3 e)^2: the
  // sphere bouncing on the contact (uncoupled sqrt(k3 / m) = 48.86) and the tile rocking
  // (uncoupled sqrt((k1 + k3 e^2) / I) = 187.52), pushed apart by the coupling k3 e.
  EXPECT_NEAR(w(0), 46.0118, 1e-4);
  EXPECT_NEAR(w(1), 188.2348, 1e-4);
  const Eigen::Vector2d a = V.transpose() * M * q0;  // modal amplitudes, at rest initially
  double worst_u = 0.0, worst_theta = 0.0;
  for (const auto& s : sol.samples) {
    Eigen::Vector2d q = Eigen::Vector2d(u_s, theta_s);
    for (int k = 0; k < 2; ++k) q += V.col(k) * a(k) * std::cos(w(k) * s.t);
    worst_u = std::max(worst_u, std::abs(s.u - q(0)));
    worst_theta = std::max(worst_theta, std::abs(s.theta - q(1)));
  }
  // Tolerances 1e-12 relative on amplitudes of ~1e-3 (measured 1.6e-15 m and 8.2e-14 rad): 1e-10
  // leaves margin for other compilers.
  EXPECT_LT(worst_u, 1e-10);
  EXPECT_LT(worst_theta, 1e-10);
}

TEST(RotationalSoftContactReference, EnergyIsConservedUpToWhatTheDashpotDissipates) {
  const RotationalSoftContactParams p;
  const auto& sol = defaultCase();
  ASSERT_GE(sol.contactEpisodes(), 2) << "the contact opens and closes";
  const double e0 = mechanicalEnergy(p, sol.samples.front());
  double previous_dissipated = 0.0;
  for (const auto& s : sol.samples) {
    // E + D = E0 (6.7 J) to the integrator's tolerance summed over the run (measured 8.3e-13 J).
    EXPECT_NEAR(mechanicalEnergy(p, s) + s.dissipated, e0, 1e-9) << "t = " << s.t;
    EXPECT_GE(s.dissipated, previous_dissipated) << "t = " << s.t;
    previous_dissipated = s.dissipated;
  }
  EXPECT_GT(sol.samples.back().dissipated, 0.01) << "the support takes energy out";
}

TEST(RotationalSoftContactReference, TiltStaysSmallAndTheSphereOnTheFace) {
  const auto& sol = defaultCase();
  double worst = 0.0;
  for (const auto& s : sol.samples) worst = std::max(worst, std::abs(s.theta));
  EXPECT_GT(worst, 0.01);  // the support is exercised (measured 0.039 rad, 2.3 degrees)
  EXPECT_LT(worst, 0.07);  // a few degrees at most
  // The contact moment is the normal force times the lever along the face, about e.
  for (const auto& s : sol.samples)
    if (s.normal_force > 1.0) {
      EXPECT_NEAR(-s.contact_moment / s.normal_force, RotationalSoftContactParams{}.e, 0.01);
    }
}

TEST(RotationalSoftContactReference, SmallAngleGeometryDriftsMeasurablyFromTheExactOne) {
  RotationalSoftContactParams lin;
  lin.geometry = TiltGeometry::SmallAngle;
  const auto a = defaultCase();
  const auto b = solveRotationalSoftContact(lin, 2.0, 1e-3);
  double du = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    du = std::max(du, std::abs(a.samples[i].u - b.samples[i].u));
  // The small-angle gap d = r + h - u + e theta keeps the lever at e; on the tilted face the foot
  // of the normal moves by u sin theta (3 % of e at the largest tilt) and the gap by O(theta^2).
  // The bounce phase drifts with it: measured 8.7 mm over 2 s, far above any solver error.
  EXPECT_GT(du, 1e-5);
  EXPECT_LT(du, 3e-2);  // but still an approximation of the same motion (bounces of 77 mm)
}

TEST(RotationalSoftContactReference, BadInputIsRejectedWithEveryProblem) {
  RotationalSoftContactParams p;
  p.m = -1.0;
  p.e = 0.3;  // beyond half_width 0.2
  p.c2 = 0.0;
  p.k3 = std::nan("");
  const auto problems = validateRotationalSoftContact(p, 1.0, 0.0);
  ASSERT_EQ(problems.size(), 5u);
  EXPECT_NE(problems[0].find("m = -1"), std::string::npos);
  EXPECT_NE(problems[1].find("e = 0.3"), std::string::npos);
  EXPECT_NE(problems[2].find("c2 = 0"), std::string::npos);
  EXPECT_NE(problems[3].find("k3 = nan"), std::string::npos);
  EXPECT_NE(problems[4].find("sample_dt"), std::string::npos);
  EXPECT_THROW(solveRotationalSoftContact(p, 1.0, 0.0), InputError);
}

}  // namespace
}  // namespace subgrade::reference
