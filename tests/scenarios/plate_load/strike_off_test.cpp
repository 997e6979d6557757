// The strike-off of an imported specimen (particles.strike_off): on a hand-made packing it removes
// exactly the centres above the cut within the footprint, its surface is measureLayer's, bad
// values are refused, and a tiny run on a struck specimen completes, the same at 1 and 2 threads.
#include "scenarios/plate_load/strike_off.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/mesh_loader.hpp"
#include "io/packing_file.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace subgrade;
using namespace subgrade::scenarios;
using namespace subgrade::scenarios::testing;

namespace {

/// A flat bed on a 1 m box (r_max 0.03: measureLayer's cells are 1/16 m wide): one sphere of
/// r = 0.025 m resting on the tiles at the centre of each of the 16 x 16 cells (tops at 0.05 m),
/// then four spheres of r = 0.02 m in four other cells near the box's axis (0.5, 0.5).
std::vector<Sphere> handPacking() {
  std::vector<Sphere> s;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) s.push_back({Vec3((i + 0.5) / 16, (j + 0.5) / 16, 0.025), 0.025});
  s.push_back({Vec3(0.53, 0.53, 0.07), 0.02});   // 256: on the axis, high: top 0.09
  s.push_back({Vec3(0.68, 0.50, 0.045), 0.02});  // 257: 0.18 m out, inside 0.21: top 0.065
  s.push_back({Vec3(0.73, 0.50, 0.08), 0.02});   // 258: 0.23 m out, outside: top 0.10
  s.push_back({Vec3(0.50, 0.40, 0.03), 0.02});   // 259: inside, low: top 0.05 (its cell's 0.05)
  return s;
}

/// The hand packing's mean top surface: 256 cells at 0.05 m, three of them raised.
constexpr double kHandSurface = (256 * 0.05 + (0.09 - 0.05) + (0.065 - 0.05) + (0.10 - 0.05)) / 256;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(StrikeOff, RemovesExactlyTheCentresAboveTheCutWithinTheFootprint) {
  const std::vector<Sphere> s = handPacking();
  // Footprint 0.21 m: the quick preset's plate radius 0.15 m + 2 r_max.
  const StrikeOff a = strikeOff(s, 1.0, 0.03, 0.21, 0.01);
  EXPECT_NEAR(a.surface, kHandSurface, 1e-15);
  EXPECT_NEAR(a.z_cut, kHandSurface - 0.01, 1e-15);  // 0.0404: the bed's centres (0.025) stay
  EXPECT_EQ(a.removed, 2);
  ASSERT_EQ(a.kept.size(), s.size() - 2);
  // The kept spheres are the input without 256 and 257, in the input order.
  std::vector<Sphere> expected(s.begin(), s.begin() + 256);
  expected.push_back(s[258]);
  expected.push_back(s[259]);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(a.kept[k].center, expected[k].center) << k;
    EXPECT_EQ(a.kept[k].radius, expected[k].radius) << k;
  }
  // Deeper, 0.03 m (cut 0.0204 m): the bed's spheres within 0.21 m of the axis go as well, and
  // sphere 259 (centre 0.03 m).
  int bed_inside = 0;
  for (int k = 0; k < 256; ++k)
    bed_inside += (s[k].center - Vec3(0.5, 0.5, s[k].center.z())).norm() < 0.21 ? 1 : 0;
  EXPECT_GT(bed_inside, 30);  // pi 0.21^2 / (1/16)^2 = 35 cells
  EXPECT_EQ(strikeOff(s, 1.0, 0.03, 0.21, 0.03).removed, bed_inside + 3);
  // None at 0, and none with an empty footprint.
  EXPECT_EQ(strikeOff(s, 1.0, 0.03, 0.21, 0.0).removed, 0);
  EXPECT_EQ(strikeOff(s, 1.0, 0.03, 0.21, 0.0).kept.size(), s.size());
  EXPECT_EQ(strikeOff(s, 1.0, 0.03, 0.0, 0.01).removed, 0);
}

TEST(StrikeOff, TheConfigsFootprintIsThePlateRadiusPlusTwoLargestRadii) {
  PlateLoadConfig c;
  c.box_size = 1.0;
  c.r_max = 0.03;
  c.plate_diameter = 0.3;
  c.strike_off = 0.01;
  const StrikeOff a = strikeOff(handPacking(), c);
  EXPECT_DOUBLE_EQ(a.footprint_radius, 0.21);
  EXPECT_EQ(a.removed, 2);
  c.plate_diameter = 0.5;  // footprint 0.31 m: sphere 258 (0.23 m out) goes too
  EXPECT_EQ(strikeOff(handPacking(), c).removed, 3);
}

TEST(StrikeOff, MeanTopSurfaceIsMeasureLayersThickness) {
  const PlateLoadConfig cfg = tinyConfig(1);
  const PlateLoadSimulation sim(cfg, io::loadMesh(cfg.plate_mesh));
  const double t = meanTopSurface(sim.particleSpheres(), cfg.box_size, cfg.r_max);
  EXPECT_TRUE(sameBits(t, sim.measureLayer().thickness)) << t;
  EXPECT_GT(t, 0.1);
}

TEST(StrikeOff, BadValuesAreEachReportedWithTheirValue) {
  auto problems = [](double v, const std::string& packing) {
    PlateLoadConfig c = tinyConfig(1);
    c.strike_off = v;
    c.packing = packing;
    return validate(c);
  };
  auto one = [](const std::vector<std::string>& p, const std::string& what) {
    return p.size() == 1 && p[0].find("particles.strike_off") != std::string::npos &&
           p[0].find(what) != std::string::npos;
  };
  const auto neg = problems(-0.01, "x.txt");
  EXPECT_TRUE(one(neg, "-0.01")) << ::testing::PrintToString(neg);
  const auto nan = problems(std::numeric_limits<double>::quiet_NaN(), "x.txt");
  EXPECT_TRUE(one(nan, "nan")) << ::testing::PrintToString(nan);
  const auto deep = problems(0.1, "x.txt");  // tiny's layer_thickness 0.15 m: at most 0.075
  EXPECT_TRUE(one(deep, "layer_thickness")) << ::testing::PrintToString(deep);
  const auto deposited = problems(0.01, "");
  EXPECT_TRUE(one(deposited, "particles.packing")) << ::testing::PrintToString(deposited);
  EXPECT_TRUE(problems(0.0, "").empty());
  EXPECT_TRUE(problems(0.01, "x.txt").empty());  // the file itself is read later
}

TEST(StrikeOff, ARunOnAStruckSpecimenCompletesTheSameAtOneAndTwoThreads) {
  // The tiny preset's specimen at t_plate, exported by a settling run.
  const fs::path dir = freshDir("strike_off");
  PlateLoadConfig base = tinyConfig(2);
  base.t_ref = base.t_plate + 0.05;
  base.ramp_time = 0.05;
  base.t_end = base.t_ref + 0.05;
  {
    PlateLoadRunOptions opt = quietOptions(dir / "deposit");
    opt.scenarios = {};
    runPlateLoad(base, opt);
  }
  const fs::path specimen = dir / "deposit" / "specimen.txt";
  const std::size_t n_file = io::readPackingFileLines(specimen).spheres.size();
  PlateLoadConfig cfg = base;
  cfg.packing = specimen.string();
  cfg.strike_off = 0.5 * (cfg.r_min + cfg.r_max);  // one mean radius
  const StrikeOff so = strikeOff(io::readPackingFileLines(specimen).spheres, cfg);
  ASSERT_GT(so.removed, 0);
  std::vector<fs::path> out;
  for (int threads : {1, 2}) {
    cfg.threads = threads;
    PlateLoadRunOptions opt = quietOptions(dir / ("t" + std::to_string(threads)));
    opt.scenarios = {PlateScenario::Fixed};
    const PlateLoadRunInfo info = runPlateLoad(cfg, opt);
    ASSERT_FALSE(info.interrupted);
    EXPECT_EQ(info.layer.particles, static_cast<int>(n_file) - so.removed);
    out.push_back(opt.out_dir);
  }
  const std::string series = slurp(out[0] / "fixed" / "timeseries.csv");
  EXPECT_GT(series.size(), 100u);
  EXPECT_EQ(series, slurp(out[1] / "fixed" / "timeseries.csv"));
  EXPECT_EQ(slurp(out[0] / "settled.ckpt"), slurp(out[1] / "settled.ckpt"));
  // The specimen the plate was placed on: the struck spheres, its header saying so.
  const std::string header = slurp(out[0] / "specimen.txt");
  EXPECT_NE(header.find("strike-off"), std::string::npos);
  EXPECT_EQ(io::readPackingFileLines(out[0] / "specimen.txt").spheres.size(), so.kept.size());
  const std::string summary = slurp(out[0] / "fixed" / "summary.json");
  EXPECT_NE(summary.find("\"strike_off\""), std::string::npos);
  EXPECT_NE(summary.find("\"removed\": " + std::to_string(so.removed)), std::string::npos);
  fs::remove_all(dir);
}
