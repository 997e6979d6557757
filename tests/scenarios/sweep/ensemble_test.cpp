// Ensemble statistics against a hand computation.
#include "scenarios/sweep/ensemble.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace subgrade::scenarios::sweep {
namespace {

TEST(EnsembleStats, MatchesAHandComputation) {
  // The quick-preset settlements at F_max [mm] over seeds 1..5: 5.29 6.18 8.34 8.41
  // 12.35. By hand: sum 40.57, mean 8.114; deviations -2.824 -1.934 0.226 0.296 4.236, squares
  // 7.974976 3.740356 0.051076 0.087616 17.943696, sum 29.79772; / 4 = 7.44943; sqrt = 2.729364...
  const std::vector<double> v{5.29, 6.18, 8.34, 8.41, 12.35};
  const EnsembleStats s = ensembleStats(v);
  EXPECT_EQ(s.n, 5);
  // Tolerances: a few ulps of the values' rounding in binary.
  EXPECT_NEAR(s.mean, 8.114, 1e-12);
  EXPECT_NEAR(s.sd, std::sqrt(7.44943), 1e-12);
  EXPECT_NEAR(s.sd, 2.7293644, 1e-7);
  EXPECT_EQ(s.min, 5.29);
  EXPECT_EQ(s.max, 12.35);
}

TEST(EnsembleStats, SkipsMissingValuesAndLeavesSdUndefinedForOne) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> one{nan, 2.5, nan};
  const EnsembleStats s = ensembleStats(one);
  EXPECT_EQ(s.n, 1);
  EXPECT_EQ(s.mean, 2.5);
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_EQ(s.min, 2.5);
  const EnsembleStats none = ensembleStats(std::vector<double>{nan});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.min) && std::isnan(none.max));
  // Two values: sd = |a - b| / sqrt(2).
  const EnsembleStats two = ensembleStats(std::vector<double>{1.0, 4.0});
  EXPECT_DOUBLE_EQ(two.sd, 3.0 / std::sqrt(2.0));
}

TEST(EnsembleStats, IsAccurateForCloseValues) {
  // Settlements equal to 1e-9 m relative: a one-pass sum of squares would lose every digit.
  const std::vector<double> v{0.005 + 1e-12, 0.005 - 1e-12, 0.005};
  EXPECT_NEAR(ensembleStats(v).sd, 1e-12, 1e-16);
}

}  // namespace
}  // namespace subgrade::scenarios::sweep
