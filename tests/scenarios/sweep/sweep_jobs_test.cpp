// Specimen groups, the job order and ensemble groups of a sweep table.
#include "scenarios/sweep/sweep_jobs.hpp"

#include <gtest/gtest.h>

#include "sweep_test_support.hpp"

namespace subgrade::scenarios::sweep {
namespace {

using test::parse;

// Rows differing only in [loading] or [foundation] share a specimen; a seed does not.
constexpr const char* kTable =
    "description preset particles.seed loading.F_max foundation.k1\n"
    "a tiny 1 17715 -\n"
    "b tiny 1 10000 -\n"
    "c tiny 2 17715 -\n"
    "d tiny 1 17715 1e6\n"
    "e tiny 2 10000 -\n"
    "f tiny 3 17715 -\n";

TEST(SweepJobs, RowsThatDifferOnlyInLoadingOrFoundationShareASpecimen) {
  const SweepTable t = parse(kTable);
  const auto g = specimenGroups(t);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].rows, (std::vector<size_t>{0, 1, 3}));
  EXPECT_EQ(g[1].rows, (std::vector<size_t>{2, 4}));
  EXPECT_EQ(g[2].rows, (std::vector<size_t>{5}));
  EXPECT_EQ(g[0].fingerprint, t.rows[0].specimen_fp);
  EXPECT_EQ(g[0].fingerprint.size(), 16u);
  EXPECT_NE(g[0].fingerprint, g[1].fingerprint);
}

TEST(SweepJobs, TheFirstRowOfEachSpecimenRunsFirst) {
  EXPECT_EQ(jobOrder(parse(kTable)), (std::vector<size_t>{0, 2, 5, 1, 3, 4}));
}

TEST(SweepJobs, EnsemblesAreRowsThatDifferOnlyInTheSeed) {
  const auto e = ensembleGroups(parse(kTable));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0], (std::vector<size_t>{0, 2, 5}));
  EXPECT_EQ(e[1], (std::vector<size_t>{1, 4}));
  EXPECT_EQ(e[2], (std::vector<size_t>{3}));
}

}  // namespace
}  // namespace subgrade::scenarios::sweep
