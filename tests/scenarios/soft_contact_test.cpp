// The soft-contact validation (paper §2.2, Fig. 5) shortened to 0..2 s: the same acceptance
// tolerances as the full command over the first three contact episodes.
#include "scenarios/soft_contact.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

using namespace subgrade;
using namespace subgrade::scenarios;

namespace {
struct Outcome {
  SoftContactDem dem;
  reference::SoftContactSolution ref;
  SoftContactComparison cmp;
};
Outcome run(double dt, double t_end) {
  SoftContactConfig c;
  c.dt = dt;
  c.t_end = t_end;
  Outcome r{runSoftContactDem(c), runSoftContactReference(c), {}};
  r.cmp = compare(r.dem, r.ref, c);
  return r;
}
}  // namespace

TEST(SoftContact, DemMatchesTheReferenceOverTheFirstTwoSeconds) {
  const Outcome r = run(1e-5, 2.0);
  EXPECT_LE(r.cmp.max_abs_dx, 1e-5);  // the original Yade algorithm is off by ~2.2e-4 m
  ASSERT_GE(r.cmp.peaks_ref.size(), 3u);
  ASSERT_EQ(r.cmp.peaks_dem.size(), r.cmp.peaks_ref.size());
  EXPECT_NEAR(r.cmp.peaks_ref[0].R, 603.3, 0.5);  // the paper's Fig. 5b first peak
  EXPECT_NEAR(r.cmp.peaks_ref[0].t, 0.471, 1e-3);
  EXPECT_NEAR(r.cmp.peaks_dem[0].R / r.cmp.peaks_ref[0].R, 1.0, 1e-3);  // within 0.1 %
  EXPECT_EQ(r.cmp.episodes_dem, r.cmp.episodes_ref);
  EXPECT_EQ(r.cmp.episodes_ref, 3);
  EXPECT_EQ(r.dem.rows.size(), 2001u);
  EXPECT_DOUBLE_EQ(r.dem.rows.front().x, -0.9);
}

TEST(SoftContact, DividingDtBy5DividesTheErrorByAtLeast15) {
  const Outcome coarse = run(1e-5, 2.0), fine = run(2e-6, 2.0);
  ASSERT_GT(fine.cmp.max_abs_dx, 0.0);
  EXPECT_GE(coarse.cmp.max_abs_dx / fine.cmp.max_abs_dx, 15.0);  // second order: 25
}

TEST(SoftContact, BadConfigIsRejectedWithEveryProblem) {
  SoftContactConfig c;
  c.dt = 3e-4;  // does not divide the 1 ms output interval
  c.k1 = -1.0;
  const auto problems = validate(c);
  ASSERT_EQ(problems.size(), 1u) << "the dt check runs only once the parameters are valid";
  EXPECT_NE(problems[0].find("k1"), std::string::npos);
  c.k1 = 1e4;
  const auto p2 = validate(c);
  ASSERT_EQ(p2.size(), 1u);
  EXPECT_NE(p2[0].find("dt"), std::string::npos);
  EXPECT_THROW(runSoftContactDem(c), InputError);
}
