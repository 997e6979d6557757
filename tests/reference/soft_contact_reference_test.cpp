#include "reference/soft_contact_reference.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <string>

#include "core/error.hpp"

namespace subgrade::reference {
namespace {

// The paper's full case, solved once and shared (about 0.3 s in Release).
const SoftContactSolution& paperCase() {
  static const SoftContactSolution sol = solveSoftContact(SoftContactParams{}, 10.0, 1e-3);
  return sol;
}

// Total mechanical energy of Fig. 2 (potential of gravity taken as zero at x = y = 0) [J].
double mechanicalEnergy(const SoftContactParams& p, const SoftContactSample& s) {
  const double gap = std::max(s.x - s.y, 0.0);
  return 0.5 * p.m_I * s.x_dot * s.x_dot + 0.5 * p.m_II * s.y_dot * s.y_dot - p.m_I * p.g * s.x -
         p.m_II * p.g * s.y + 0.5 * p.k3 * gap * gap + 0.5 * p.k1 * (s.y - s.z) * (s.y - s.z) +
         0.5 * p.k2 * s.z * s.z;
}

// Closed form of the free box (no contact) on its Zener support, from rest at y = z = 0 under its
// own weight: X' = A X + b with X = (y, y', z), so X(t) = X_s + V exp(L t) V^-1 (X_0 - X_s).
struct FreeBox {
  Eigen::Vector3d x_static;
  Eigen::Matrix3cd modes;
  Eigen::Vector3cd eigenvalues;
  Eigen::Vector3cd coefficients;

  explicit FreeBox(const SoftContactParams& p) {
    Eigen::Matrix3d a;
    a << 0.0, 1.0, 0.0,                      //
        -p.k1 / p.m_II, 0.0, p.k1 / p.m_II,  //
        p.k1 / p.c2, 0.0, -(p.k1 + p.k2) / p.c2;
    x_static << p.m_II * p.g * (1.0 / p.k1 + 1.0 / p.k2), 0.0, p.m_II * p.g / p.k2;
    const Eigen::EigenSolver<Eigen::Matrix3d> eig(a);
    modes = eig.eigenvectors();
    eigenvalues = eig.eigenvalues();
    coefficients = modes.partialPivLu().solve((-x_static).cast<std::complex<double>>());
  }
  Eigen::Vector3d at(double t) const {
    Eigen::Vector3cd e;
    for (int i = 0; i < 3; ++i) e(i) = std::exp(eigenvalues(i) * t) * coefficients(i);
    return x_static + (modes * e).real();
  }
};

TEST(SoftContactReference, FreeFlightFollowsTheParabolaBeforeFirstTouch) {
  const SoftContactParams p;
  const auto& sol = paperCase();
  ASSERT_FALSE(sol.events.empty());
  int checked = 0;
  for (const auto& s : sol.samples) {
    if (s.t >= sol.events.front().t) break;
    // RK methods integrate a quadratic exactly; what is left is round-off summed over ~7e4 steps
    // and the dense-output interpolation (measured 4e-13 m): 1e-11 m leaves margin.
    EXPECT_NEAR(s.x, p.x0 + 0.5 * p.g * s.t * s.t, 1e-11) << "t = " << s.t;
    EXPECT_NEAR(s.x_dot, p.g * s.t, 1e-11) << "t = " << s.t;
    EXPECT_EQ(s.R, 0.0) << "t = " << s.t;
    ++checked;
  }
  EXPECT_EQ(checked, 425);  // samples 0, 1 ms, ..., 424 ms precede the touch at 0.42426 s
}

TEST(SoftContactReference, BoxSagsAsItsOwnZenerBeforeFirstTouch) {
  const SoftContactParams p;
  const FreeBox box(p);
  const auto& sol = paperCase();
  for (const auto& s : sol.samples) {
    if (s.t >= sol.events.front().t) break;
    const Eigen::Vector3d expect = box.at(s.t);
    // y is ~2e-6 m and rings at ~3e3 rad/s with ~1e-9 m amplitude; with abs_tol 1e-14 the
    // measured errors are 1.3e-14 m (y), 4e-17 m (z) and 4e-11 m/s (y', ~3e-6 m/s in size; its
    // error carries the ringing frequency): each bound leaves a margin of about 10.
    EXPECT_NEAR(s.y, expect(0), 1e-13) << "t = " << s.t;
    EXPECT_NEAR(s.y_dot, expect(1), 5e-10) << "t = " << s.t;
    EXPECT_NEAR(s.z, expect(2), 1e-15) << "t = " << s.t;
  }
}

TEST(SoftContactReference, FirstTouchIsTheRootOfTheClosedFormGap) {
  const SoftContactParams p;
  const FreeBox box(p);
  // Newton on h(t) = x0 + g t^2 / 2 - y(t), from the touch time of a rigid, unsagging box.
  const double t_rigid = std::sqrt(-2.0 * p.x0 / p.g);
  double t = t_rigid;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d s = box.at(t);
    t -= (p.x0 + 0.5 * p.g * t * t - s(0)) / (p.g * t - s(1));
  }
  const auto& sol = paperCase();
  ASSERT_FALSE(sol.events.empty());
  EXPECT_TRUE(sol.events.front().touching);
  // Bracket 1e-13 s plus position errors ~4e-13 m over an approach speed of 4.2 m/s: 1e-12 s
  // (measured 4e-14 s).
  EXPECT_NEAR(sol.events.front().t, t, 1e-12);
  // The sag m_II g (1/k1 + 1/k2) = 2e-6 m delays the touch by about sag / speed = 4.7e-7 s.
  const double sag = p.m_II * p.g * (1.0 / p.k1 + 1.0 / p.k2);
  EXPECT_NEAR(sol.events.front().t - t_rigid, sag / (p.g * t_rigid), 0.1 * sag / (p.g * t_rigid));
}

TEST(SoftContactReference, KineticEnergyAtFirstTouchIsTheWorkOfGravity) {
  const SoftContactParams p;
  const double t_touch = paperCase().events.front().t;
  // Sample exactly at the event: the last of 1001 samples falls on t_touch.
  const auto sol = solveSoftContact(p, t_touch, t_touch / 1000.0);
  ASSERT_EQ(sol.samples.size(), 1001u);
  const auto& s = sol.samples.back();
  EXPECT_NEAR(s.t, t_touch, 1e-15);
  // At the located switch the gap is zero to the event bracket times the speed (1e-13 s x 4.2 m/s).
  EXPECT_NEAR(s.x - s.y, 0.0, 1e-12);
  // 0.5 m_I v^2 = m_I g (x - x0) to round-off of a 37.7 J quantity (measured 3e-13 J).
  EXPECT_NEAR(0.5 * p.m_I * s.x_dot * s.x_dot, p.m_I * p.g * (s.x - p.x0), 1e-10);
  ASSERT_EQ(sol.events.size(), 1u);
  EXPECT_TRUE(sol.events.front().touching);
}

TEST(SoftContactReference, EnergyIsConservedUpToWhatTheDashpotDissipates) {
  const SoftContactParams p;
  const auto& sol = paperCase();
  const double e0 = mechanicalEnergy(p, sol.samples.front());
  double previous_total = e0;
  double previous_dissipated = 0.0;
  for (const auto& s : sol.samples) {
    const double e = mechanicalEnergy(p, s);
    // E + D = E0: tolerances 1e-12 over 10 s of ~38 J (measured drift 8e-11 J), 1e-9 J leaves
    // margin.
    EXPECT_NEAR(e + s.dissipated, e0, 1e-9) << "t = " << s.t;
    // The dashpot only dissipates: D non-decreasing, E non-increasing (to the same 1e-9 J).
    EXPECT_GE(s.dissipated, previous_dissipated) << "t = " << s.t;
    EXPECT_LE(e, previous_total + 1e-9) << "t = " << s.t;
    previous_total = e;
    previous_dissipated = s.dissipated;
  }
  // Settled at rest, everything lost is the drop of the potential energy to the static state.
  EXPECT_GT(sol.samples.back().dissipated, 37.0);
}

TEST(SoftContactReference, EventsAlternateAndAgreeWithTheSampledForce) {
  const auto& sol = paperCase();
  ASSERT_GE(sol.events.size(), 3u);
  for (std::size_t i = 0; i < sol.events.size(); ++i) {
    EXPECT_EQ(sol.events[i].touching, i % 2 == 0) << "event " << i;
    if (i > 0) {
      EXPECT_GT(sol.events[i].t, sol.events[i - 1].t) << "event " << i;
    }
  }
  EXPECT_TRUE(sol.events.back().touching);  // it settles in contact
  EXPECT_EQ(sol.contactEpisodes(), static_cast<int>((sol.events.size() + 1) / 2));
  // Every sample lies in contact (R > 0) or in flight (R = 0) as the events say; samples within
  // 1e-9 s of a switch are skipped (the gap there is below the event resolution).
  std::size_t next_event = 0;
  bool touching = false;
  for (const auto& s : sol.samples) {
    while (next_event < sol.events.size() && sol.events[next_event].t <= s.t) {
      touching = sol.events[next_event++].touching;
    }
    const double near =
        std::min(next_event < sol.events.size() ? sol.events[next_event].t - s.t : 1.0,
                 next_event > 0 ? s.t - sol.events[next_event - 1].t : 1.0);
    if (near < 1e-9) continue;
    if (touching) {
      EXPECT_GT(s.R, 0.0) << "t = " << s.t;
    } else {
      EXPECT_EQ(s.R, 0.0) << "t = " << s.t;
    }
  }
}

TEST(SoftContactReference, FirstForcePeakMatchesTheValueReportedInIssue2) {
  const auto& sol = paperCase();
  double peak = 0.0;
  double t_peak = 0.0;
  for (const auto& s : sol.samples) {
    if (s.t > sol.events.at(1).t) break;  // first contact episode only
    if (s.R > peak) {
      peak = s.R;
      t_peak = s.t;
    }
  }
  // Expected: about 603 N at t = 0.471 s (measured here: 603.31 N on the 1 ms samples, 603.33 N at
  // 1 us); 1 N and one sample interval cover "about".
  EXPECT_NEAR(peak, 603.0, 1.0);
  EXPECT_NEAR(t_peak, 0.471, 1.01e-3);
}

TEST(SoftContactReference, SettlesToTheStaticDisplacement) {
  const SoftContactParams p;
  const auto& last = paperCase().samples.back();
  EXPECT_DOUBLE_EQ(last.t, 10.0);
  // Brief/issue: within 1e-6 m at 10 s (measured 4e-8 m still to creep).
  EXPECT_NEAR(last.x, staticDisplacement(p), 1e-6);
  EXPECT_NEAR(staticDisplacement(p), 12.568e-3, 1e-6);
  EXPECT_NEAR(last.y, (p.m_I + p.m_II) * p.g * (1.0 / p.k1 + 1.0 / p.k2), 1e-6);
  EXPECT_NEAR(last.R, p.m_I * p.g, 1e-6 * p.k3);  // R = k3 gap: a 1e-6 m gap error is 1e-2 N
  EXPECT_NEAR(last.x_dot, 0.0, 1e-6);
}

TEST(SoftContactReference, TighteningTheToleranceBarelyMovesTheSolution) {
  SoftContactParams loose;
  loose.rel_tol = 1e-10;
  loose.abs_tol = 1e-12;
  const auto coarse = solveSoftContact(loose, 10.0, 1e-3);
  const auto& fine = paperCase();
  ASSERT_EQ(coarse.samples.size(), fine.samples.size());
  ASSERT_EQ(coarse.events.size(), fine.events.size());
  double max_dx = 0.0;
  for (std::size_t i = 0; i < fine.samples.size(); ++i) {
    max_dx = std::max(max_dx, std::abs(coarse.samples[i].x - fine.samples[i].x));
  }
  // Brief: below 1e-9 m everywhere (measured 6e-12 m).
  EXPECT_LT(max_dx, 1e-9);
  for (std::size_t i = 0; i < fine.events.size(); ++i) {
    EXPECT_NEAR(coarse.events[i].t, fine.events[i].t, 1e-9) << "event " << i;  // measured 3e-11 s
  }
}

TEST(SoftContactReference, SamplesSitOnMultiplesOfTheSampleInterval) {
  const auto sol = solveSoftContact(SoftContactParams{}, 0.5, 0.1);
  ASSERT_EQ(sol.samples.size(), 6u);
  for (std::size_t i = 0; i < sol.samples.size(); ++i) {
    EXPECT_EQ(sol.samples[i].t, static_cast<double>(i) * 0.1);
  }
  EXPECT_EQ(sol.samples.front().x, -0.9);
  // A solve to a shorter end reproduces the longer one's samples exactly (same steps).
  const auto& full = paperCase();
  EXPECT_EQ(sol.samples[5].x, full.samples[500].x);
}

TEST(SoftContactReference, BadInputThrowsNamingEveryParameter) {
  SoftContactParams p;
  p.m_I = -1.0;
  p.m_II = 0.0;
  p.k1 = std::nan("");
  p.k2 = -5.0;
  p.c2 = 0.0;
  p.k3 = INFINITY;
  p.g = -10.0;
  p.x0 = std::nan("");
  p.v0 = INFINITY;
  p.rel_tol = 0.0;
  p.abs_tol = -1.0;
  try {
    solveSoftContact(p, 0.0, -1.0);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const auto& items = e.problems();
    EXPECT_EQ(items.size(), 13u);
    for (const std::string name :
         {"m_I = ", "m_II = ", "k1 = ", "k2 = ", "c2 = ", "k3 = ", "g = ", "x0 = ", "v0 = ",
          "rel_tol = ", "abs_tol = ", "t_end = ", "sample_dt = "}) {
      EXPECT_TRUE(std::any_of(items.begin(), items.end(),
                              [&](const std::string& s) { return s.rfind(name, 0) == 0; }))
          << name << " not named in:\n"
          << e.what();
    }
    EXPECT_NE(std::string(e.what()).find("m_I = -1 kg: must be finite and > 0"), std::string::npos);
  }
  EXPECT_THROW(solveSoftContact(SoftContactParams{}, 1e3, 1e-5), InputError);  // 1e8 samples
  EXPECT_TRUE(validateSoftContact(SoftContactParams{}, 10.0, 1e-3).empty());
}

}  // namespace
}  // namespace subgrade::reference
