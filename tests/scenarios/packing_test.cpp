#include "scenarios/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/packing_file.hpp"

namespace {

using subgrade::Sphere;
using subgrade::Vec3;
using subgrade::scenarios::LoosePackingParams;
namespace fs = std::filesystem;
namespace sc = subgrade::scenarios;

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("subgrade_packing_test_" + name);
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path writeText(const std::string& name, const std::string& text) {
  const fs::path p = tempPath(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The peer-benchmark packing: 56,000 spheres in a 1.0 m x 1.0 m footprint.
LoosePackingParams benchmarkParams(int count, double l) {
  LoosePackingParams p;
  p.count = count;
  p.box_max = Vec3(l, l, 1.0);
  p.seed = 42;
  p.box_max.z() = sc::requiredHeight(p);
  return p;
}

TEST(LoosePacking, FiftySixThousandSpheresDoNotOverlapAndStayInside) {
  const LoosePackingParams p = benchmarkParams(56000, 1.0);
  ASSERT_TRUE(sc::validate(p).empty());
  const auto spheres = sc::generateLoosePacking(p);
  ASSERT_EQ(spheres.size(), 56000u);
  EXPECT_TRUE(sc::findOverlaps(spheres).empty());
  double r_lo = 1.0, r_hi = 0.0, z_top = 0.0;
  for (const Sphere& s : spheres) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(s.center[a] - s.radius, p.box_min[a]);
      ASSERT_LE(s.center[a] + s.radius, p.box_max[a]);
    }
    ASSERT_GE(s.radius, p.r_min);
    ASSERT_LT(s.radius, p.r_max);  // uniform on [r_min, r_max)
    r_lo = std::min(r_lo, s.radius);
    r_hi = std::max(r_hi, s.radius);
    z_top = std::max(z_top, s.center.z() + s.radius);
  }
  // 56,000 uniform draws cover the range: the expected extreme gap is (r_max-r_min)/56001 ~ 7e-8,
  // the probability of a gap above 1e-6 m at either end is exp(-56000 * 1e-6/0.004) ~ 1e-6.
  EXPECT_LT(r_lo - p.r_min, 1e-6);
  EXPECT_LT(p.r_max - r_hi, 1e-6);
  // The mean radius is (r_min + r_max)/2 within 5 standard errors (sd = 0.004/sqrt(12)).
  double mean = 0.0;
  for (const Sphere& s : spheres) mean += s.radius / static_cast<double>(spheres.size());
  EXPECT_NEAR(mean, 0.010, 5.0 * 0.004 / std::sqrt(12.0 * 56000.0));
  // Whole layers from the bottom: spacing 0.0264 m, 37 x 37 = 1369 per layer, 41 layers.
  const auto cells = sc::latticeCells(p);
  EXPECT_EQ(cells[0], 37);
  EXPECT_EQ(cells[1], 37);
  EXPECT_EQ(cells[2], 41);
  EXPECT_NEAR(p.box_max.z(), 41 * 0.0264, 1e-9);
  EXPECT_GT(z_top, 40 * 0.0264);  // the last layer is occupied
}

TEST(LoosePacking, PartialCountFillsTheLowestLayersFirst) {
  LoosePackingParams p;
  p.box_max = Vec3(0.5, 0.5, 1.0);
  p.count = 400;  // 18 x 18 = 324 per layer: one full layer, then 76 spheres of the second
  const auto spheres = sc::generateLoosePacking(p);
  ASSERT_EQ(spheres.size(), 400u);
  const double s = sc::latticeSpacing(p);
  int first = 0, second = 0;
  for (const Sphere& sp : spheres) {
    // Each centre within s/2 of its layer's mid-height (it stays in its cell).
    if (sp.center.z() < s)
      ++first;
    else if (sp.center.z() < 2 * s)
      ++second;
  }
  EXPECT_EQ(first, 324);
  EXPECT_EQ(second, 76);
  // The partial layer is spread over the footprint, not packed into its first rows (the first
  // 76 cells in row order would end at y < 5 s = 0.132 m).
  double y_max = 0.0, x_mean = 0.0;
  for (std::size_t i = 324; i < 400; ++i) {
    y_max = std::max(y_max, spheres[i].center.y());
    x_mean += spheres[i].center.x() / 76.0;
  }
  EXPECT_GT(y_max, 0.4);
  EXPECT_NEAR(x_mean, 0.25, 0.1);  // uniform x: sd of the mean 0.14/sqrt(76) = 0.017, ~6 sd
}

TEST(LoosePacking, ZeroCountFillsTheRegion) {
  LoosePackingParams p;
  p.box_max = Vec3(0.1, 0.2, 0.3);
  const auto cells = sc::latticeCells(p);  // floor(L / 0.0264): 3, 7, 11
  EXPECT_EQ(cells, (std::array<int, 3>{3, 7, 11}));
  const auto spheres = sc::generateLoosePacking(p);
  EXPECT_EQ(spheres.size(), 3u * 7u * 11u);
  EXPECT_TRUE(sc::findOverlaps(spheres).empty());
}

TEST(LoosePacking, FullJitterWithoutGapStillKeepsSpheresApart) {
  // The worst case of the bound: spheres may touch but not overlap (tolerance: rounding of
  // coordinates of order 1 m, 1e-12 m).
  LoosePackingParams p;
  p.box_max = Vec3(0.3, 0.3, 0.3);
  p.gap = 0.0;
  p.jitter = 1.0;
  p.r_min = 0.004;
  const auto spheres = sc::generateLoosePacking(p);
  EXPECT_TRUE(sc::findOverlaps(spheres, 1e-12).empty());
  // The jitter is there: centres do move off the lattice points.
  const double s = sc::latticeSpacing(p);
  double max_offset = 0.0;
  for (const Sphere& sp : spheres)
    max_offset =
        std::max(max_offset, std::abs(sp.center.z() - s * (std::floor(sp.center.z() / s) + 0.5)));
  EXPECT_GT(max_offset, 0.5 * (0.5 * s - p.r_min));  // half the largest room
}

TEST(LoosePacking, SameSeedSameBytesOtherSeedOtherPacking) {
  const LoosePackingParams p = benchmarkParams(14000, 0.5);
  const fs::path a = tempPath("a.txt"), b = tempPath("b.txt"), c = tempPath("c.txt");
  subgrade::io::writePackingFile(a, sc::generateLoosePacking(p));
  subgrade::io::writePackingFile(b, sc::generateLoosePacking(p));
  LoosePackingParams q = p;
  q.seed = 43;
  subgrade::io::writePackingFile(c, sc::generateLoosePacking(q));
  const std::string bytes = readBytes(a);
  EXPECT_GT(bytes.size(), 14000u * 40u);
  EXPECT_EQ(bytes, readBytes(b));
  EXPECT_NE(bytes, readBytes(c));
  for (const auto& f : {a, b, c}) fs::remove(f);
}

TEST(LoosePacking, FirstSpheresAreFixedByTheStandardGenerator) {
  // mt19937_64's output is fixed by the C++ standard (its 10000th value is 9981545732273789042),
  // so this packing is the same on every platform; pin the first radius against an independent
  // evaluation of r_min + (r_max - r_min) * (first draw >> 11) * 2^-53.
  std::mt19937_64 rng(7);
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  LoosePackingParams p;
  p.box_max = Vec3(0.1, 0.1, 0.1);
  p.count = 9;  // one whole layer of 3 x 3: no draws spent on choosing the cells of a partial one
  p.seed = 7;
  EXPECT_EQ(sc::generateLoosePacking(p).front().radius, 0.008 + 0.004 * u);
  std::mt19937_64 check;
  check.discard(9999);
  EXPECT_EQ(check(), 9981545732273789042ull);
}

TEST(LoosePacking, ValidationNamesEveryProblemWithItsValue) {
  LoosePackingParams p;
  p.r_min = -0.001;
  p.r_max = -0.002;
  p.jitter = 1.5;
  p.gap = -0.1;
  p.count = -3;
  p.box_max = Vec3(1.0, -1.0, 1.0);
  const auto problems = sc::validate(p);
  const std::vector<std::string> expected = {
      "r_min = -0.001 m, must be finite and > 0",
      "r_max = -0.002 m, must be finite and > 0",
      "r_min = -0.001 m is greater than r_max = -0.002 m, the radius range is inverted",
      "gap = -0.1, must be finite and >= 0",
      "jitter = 1.5, must be in [0, 1]",
      "count = -3, must be >= 0 (0 = fill)",
      "region y extent -1 m (box_min.y = 0 m to box_max.y = -1 m): box_max must be finite and "
      "greater than box_min"};
  EXPECT_EQ(problems, expected);
  try {
    sc::generateLoosePacking(p);
    FAIL() << "no exception";
  } catch (const subgrade::InputError& e) {
    EXPECT_EQ(e.problems(), expected);
  }
}

TEST(LoosePacking, ValidationRejectsRegionsTooSmallAndCountsThatDoNotFit) {
  LoosePackingParams p;
  p.box_max = Vec3(0.02, 0.5, 0.5);
  // 2 * 0.012 * 1.1 is 0.026400000000000003 in double; messages quote values exactly.
  const std::string s = subgrade::formatValue(sc::latticeSpacing(p));
  EXPECT_EQ(s, "0.026400000000000003");
  EXPECT_EQ(
      sc::validate(p),
      std::vector<std::string>{"region x extent 0.02 m (box_min.x = 0 m to box_max.x = 0.02 m) is "
                               "smaller than one lattice cell of " +
                               s + " m = 2 r_max (1 + gap)"});
  p.box_max = Vec3(0.5, 0.5, 0.5);
  p.count = 6000;  // 18^3 = 5832 cells
  EXPECT_EQ(sc::validate(p), std::vector<std::string>{
                                 "count = 6000 does not fit: the region holds 5832 spheres (18 x "
                                 "18 x 18 cells of " +
                                 s + " m)"});
  p.count = 5832;
  EXPECT_TRUE(sc::validate(p).empty());
}

TEST(LoosePacking, FindOverlapsAgreesWithAllPairs) {
  // Random, deliberately overlapping spheres of mixed sizes: the grid search must find exactly the
  // pairs the O(N^2) loop finds.
  std::mt19937_64 rng(3);
  const auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Sphere> spheres(600);
  for (auto& s : spheres) s = Sphere{Vec3(u(), u(), 0.5 * u()), 0.005 + 0.03 * u()};
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < 600; ++i)
    for (int j = i + 1; j < 600; ++j)
      if ((spheres[i].center - spheres[j].center).norm() < spheres[i].radius + spheres[j].radius)
        brute.emplace_back(i, j);
  ASSERT_GT(brute.size(), 100u);
  EXPECT_EQ(sc::findOverlaps(spheres), brute);
}

TEST(PackingFile, RoundTripsBitForBit) {
  LoosePackingParams p;
  p.box_min = Vec3(-0.3, 1.0 / 3.0, 1e-3);
  p.box_max = Vec3(0.2, 0.9, 0.5);
  p.count = 500;
  const auto spheres = sc::generateLoosePacking(p);
  const fs::path f = tempPath("roundtrip.txt");
  subgrade::io::writePackingFile(f, spheres);
  EXPECT_FALSE(fs::exists(fs::path(f.string() + ".tmp")));
  const auto back = subgrade::io::readPackingFile(f);
  ASSERT_EQ(back.size(), spheres.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].center, spheres[i].center);
    EXPECT_EQ(back[i].radius, spheres[i].radius);
  }
  fs::remove(f);
}

TEST(PackingFile, AcceptsCommentsBlankLinesTabsAndCrLf) {
  const fs::path f = writeText(
      "comments.txt", "# header\n\n  # indented comment\n1 2 3 0.5\r\n\t-1e-3\t+2.5 0 1e-2\n");
  const auto s = subgrade::io::readPackingFile(f);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].center, Vec3(1, 2, 3));
  EXPECT_EQ(s[0].radius, 0.5);
  EXPECT_EQ(s[1].center, Vec3(-1e-3, 2.5, 0));
  EXPECT_EQ(s[1].radius, 1e-2);
  fs::remove(f);
}

TEST(PackingFile, MissingFileIsAnIoError) {
  const fs::path f = tempPath("does_not_exist.txt");
  try {
    subgrade::io::readPackingFile(f);
    FAIL() << "no exception";
  } catch (const subgrade::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
}

TEST(PackingFile, UnwritableTargetIsAnIoError) {
  const fs::path f = tempPath("no_such_dir") / "out.txt";
  EXPECT_THROW(subgrade::io::writePackingFile(f, {Sphere{Vec3::Zero(), 1.0}}), subgrade::IoError);
}

TEST(PackingFile, EveryMalformedLineIsReportedWithNumberAndContent) {
  const fs::path f = writeText("bad.txt",
                               "# x y z r\n"
                               "0 0 0 0.01\n"
                               "1 2 3\n"
                               "1 2 3 4 5\n"
                               "1 nan 3 0.01\n"
                               "1 2 inf 0.01\n"
                               "1 2 3 -0.01\n"
                               "1 2 3 0\n"
                               "1 2 x3 0.01\n"
                               "1,0 2 3 0.01\n");
  const std::string w = "packing file '" + f.string() + "' line ";
  try {
    subgrade::io::readPackingFile(f);
    FAIL() << "no exception";
  } catch (const subgrade::InputError& e) {
    const std::vector<std::string> expected = {
        w + "3: expected 4 numbers x y z r [m], found 3 fields: '1 2 3'",
        w + "4: expected 4 numbers x y z r [m], found 5 fields: '1 2 3 4 5'",
        w + "5: 'nan' is not finite: '1 nan 3 0.01'",
        w + "6: 'inf' is not finite: '1 2 inf 0.01'",
        w + "7: radius r = -0.01 m, must be > 0: '1 2 3 -0.01'",
        w + "8: radius r = 0 m, must be > 0: '1 2 3 0'",
        w + "9: 'x3' is not a number: '1 2 x3 0.01'",
        w + "10: '1,0' is not a number: '1,0 2 3 0.01'"};
    EXPECT_EQ(e.problems(), expected);
  }
  fs::remove(f);
}

TEST(PackingFile, EmptyPackingIsAnInputError) {
  const fs::path f = writeText("empty.txt", "# nothing here\n\n");
  EXPECT_THROW(subgrade::io::readPackingFile(f), subgrade::InputError);
  fs::remove(f);
}

}  // namespace
