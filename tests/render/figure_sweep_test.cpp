#include "render/figure_sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "render/figures.hpp"

using namespace subgrade::render;
namespace fs = std::filesystem;

namespace {

// A fresh temporary folder per test and process, removed afterwards (kept if
// SUBGRADE_KEEP_TEST_FILES is set).
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : m_path(fs::temp_directory_path() /
               ("subgrade_sweep_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(m_path);
    fs::create_directories(m_path);
  }
  ~TempDir() {
    if (std::getenv("SUBGRADE_KEEP_TEST_FILES") == nullptr) fs::remove_all(m_path);
  }
  const fs::path& path() const { return m_path; }

 private:
  fs::path m_path;
};

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

constexpr double kFMax = 20000.0;  // [N]
constexpr double kRamp = 0.3;      // [s]
constexpr double kCreep = 0.01;    // settlement rate of the hold from t = 0.4 s on [m/s]
constexpr double kTEnd = 1.0;      // [s]
// Settlement at F_max [m] of the three seeds: fixed 2, 4, 9 mm (mean 5 mm, sd sqrt(13) = 3.61 mm:
// the +-1 sd band is not the min..max range), viscoelastic 10, 12, 14 mm.
constexpr double kFixed[3] = {0.002, 0.004, 0.009};
constexpr double kVisco[3] = {0.010, 0.012, 0.014};

// timeseries.csv of a ramp to F_max in kRamp seconds and a hold to kTEnd: the settlement is
// a F / F_max during the ramp (linear, so interpolating between rows is exact) and creeps after
// t = 0.4 s, past the first row at F_max. Each seed has its own sampling interval dt [s].
void writeTimeSeries(const fs::path& csv, double a, double dt) {
  std::string s =
      "t_s,F_N,plate_settlement_m,tiles_force_N,tiles_mean_settlement_m,tiles_max_settlement_m,"
      "kinetic_energy_J,unbalanced_force_1\n";
  for (int k = 0;; ++k) {
    const double t = k * dt;
    if (t > kTEnd + 1e-12) break;
    const double F = kFMax * std::min(t / kRamp, 1.0);
    const double set = a * F / kFMax + kCreep * std::max(0.0, t - 0.4);
    s += num(t) + "," + num(F) + "," + num(set) + "," + num(F) + ",0,0,0,0\n";
  }
  writeFile(csv, s);
}

std::string sweepHeader() {
  std::string h = "row,name,folder,status,exit_code,particles.seed";
  for (const char* sc : {"fixed", "viscoelastic"}) {
    for (const char* o : {"settlement_F_max_m", "settlement_end_m", "creep_hold_m", "balance_rel",
                          "tile_force_cv", "ev1_Pa", "ev2_Pa", "ev2_ev1"})
      h += std::string(",") + sc + "." + o;
  }
  return h + ",wall_s\n";
}

std::string outputs(double a) {
  const double end = a + kCreep * (kTEnd - 0.4);
  return num(a) + "," + num(end) + "," + num(end - a) + ",0.001,0.5,,,";
}

// A sweep folder: 3 seeds of one recipe with known curves, and a fourth row that failed.
void writeSweepFolder(const fs::path& dir) {
  std::string csv =
      "# subgrade sweep results, 4 runs; SI units; '<key> [unit]' for swept keys:\n"
      "# units: particles.seed [-]\n" +
      sweepHeader();
  for (int k = 0; k < 3; ++k) {
    const std::string name = "s" + std::to_string(k + 1);
    const double dt = 0.01 + 0.003 * k;
    writeTimeSeries(dir / "runs" / name / "fixed" / "timeseries.csv", kFixed[k], dt);
    writeTimeSeries(dir / "runs" / name / "viscoelastic" / "timeseries.csv", kVisco[k], dt);
    csv += std::to_string(k + 1) + "," + name + ",runs/" + name + ",ok,0," + std::to_string(k + 1) +
           "," + outputs(kFixed[k]) + "," + outputs(kVisco[k]) + ",30\n";
  }
  csv += "4,s4,runs/s4,failed,3,4,,,,,,,,,,,,,,,,,12\n";
  writeFile(dir / "sweep.csv", csv);
}

// Width and height from a PNG's IHDR chunk [px].
std::pair<int, int> pngSize(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  unsigned char b[24] = {};
  f.read(reinterpret_cast<char*>(b), 24);
  const auto be = [&](int o) {
    return (b[o] << 24) | (b[o + 1] << 16) | (b[o + 2] << 8) | b[o + 3];
  };
  return {be(16), be(20)};
}

bool near(Rgb a, Rgb b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

// How many of the 7 pixels of column x around row y are within tol of c.
int matchesAround(const Image& img, int x, int y, Rgb c, int tol) {
  int n = 0;
  for (int d = -3; d <= 3; ++d) n += near(img.at(x, y + d), c, tol) ? 1 : 0;
  return n;
}

Point pixel(const Axes& ax, double x, double y) { return {ax.px(x), ax.py(y)}; }

template <class F>
void expectInputError(F&& f, const std::string& part1, const std::string& part2) {
  try {
    f();
    FAIL() << "no InputError";
  } catch (const subgrade::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(part1), std::string::npos) << msg;
    EXPECT_NE(msg.find(part2), std::string::npos) << msg;
  }
}

}  // namespace

TEST(SweepTable, ReadsKeysUnitsStatusesAndGroupsTheSeedsOfOneRecipe) {
  TempDir tmp("table");
  writeSweepFolder(tmp.path());
  const SweepTable t = readSweepTable(tmp.path());
  ASSERT_EQ(t.keys.size(), 1u);
  EXPECT_EQ(t.keys[0], "particles.seed");
  EXPECT_EQ(t.units.at("particles.seed"), "-");
  ASSERT_EQ(t.runs.size(), 4u);
  EXPECT_EQ(t.runs[3].status, "failed");
  EXPECT_TRUE(std::isnan(t.runs[3].outputs[0][0]));
  EXPECT_DOUBLE_EQ(t.runs[1].outputs[1][0], 0.012);
  EXPECT_TRUE(std::isnan(t.runs[1].outputs[0][2]));  // no Ev2 outside din18134
  const auto groups = sweepEnsembles(t);
  ASSERT_EQ(groups.size(), 1u);  // the failed run is left out
  EXPECT_EQ(groups[0], (std::vector<std::size_t>{0, 1, 2}));
}

TEST(SweepEnsemble, RampStopsAtFMaxAndTheBandHasTheSeedsStatistics) {
  TempDir tmp("band");
  writeSweepFolder(tmp.path());
  subgrade::Problems pr;
  const RampCurve c = readRampCurve(tmp.path() / "runs/s2/fixed/timeseries.csv", pr);
  ASSERT_TRUE(pr.empty());
  EXPECT_DOUBLE_EQ(c.F.back(), kFMax);
  EXPECT_NEAR(c.s.back(), kFixed[1], 1e-12);  // the hold's creep is not part of the ramp
  // The rows are 0.013 s apart: 0.6 F_max (t = 0.18 s) lies between two of them.
  EXPECT_NEAR(settlementAtLoad(c, 0.6 * kFMax), 0.6 * kFixed[1], 1e-12);
  EXPECT_TRUE(std::isnan(settlementAtLoad(c, 1.01 * kFMax)));

  const SweepFigureInputs in = readSweepFigureInputs(tmp.path());
  ASSERT_EQ(in.panels.size(), 1u);
  ASSERT_EQ(in.panels[0].bands.size(), 2u);
  const EnsembleBand& b = in.panels[0].bands[0];
  EXPECT_EQ(b.scenario, "fixed");
  EXPECT_EQ(b.runs, 3);
  ASSERT_EQ(b.F.size(), 50u);
  EXPECT_DOUBLE_EQ(b.F.back(), kFMax);
  // Settlements 2, 4, 9 mm at F_max: mean 5 mm, sample sd sqrt(26 / 2) mm.
  EXPECT_NEAR(b.s.back().mean, 0.005, 1e-12);
  EXPECT_NEAR(b.s.back().sd, 1e-3 * std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(b.s.back().min, 0.002, 1e-12);
  EXPECT_NEAR(b.s.back().max, 0.009, 1e-12);
  EXPECT_NEAR(b.s[10].mean, 0.005 * 10.0 / 49.0, 1e-12);
  EXPECT_NEAR(b.at_F_max.mean, 0.005, 1e-12);
  EXPECT_NEAR(b.at_F_max.sd, 1e-3 * std::sqrt(13.0), 1e-12);
  EXPECT_EQ(b.at_F_max.n, 3);
  const auto one = spreadStats({1.0, std::nan("")});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.sd, 0.0);
}

TEST(EnsembleFigure, BandLiesBetweenMinAndMaxAndTheMeanLineAtTheMean) {
  TempDir tmp("fig");
  writeSweepFolder(tmp.path());
  const SweepFigureInputs in = readSweepFigureInputs(tmp.path());
  const PanelFigure fig = renderEnsembleLoadSettlement(in.panels, in.subtitle);
  EXPECT_EQ(fig.image.width(), 1700);
  EXPECT_EQ(fig.image.height(), 1250);
  ASSERT_EQ(fig.axes.size(), 1u);
  const Axes& ax = fig.axes[0];
  EXPECT_GT(ax.y0, ax.y1);  // settlement grows downward
  EXPECT_GT(ax.y0, 14.0);   // the largest settlement fits
  EXPECT_NE(ensembleBandColor("fixed"), ensembleBandColor("viscoelastic"));
  // At 0.6 F_max = 12 kN the fixed curves are at 1.2, 2.4 and 5.4 mm (mean 3 mm, band 0.84 to
  // 5.16 mm), the viscoelastic ones at 6, 7.2 and 8.4 mm (band = min..max): the bands are apart,
  // the samples 30 px (0.7 mm) from the lines. A grid line (2 px) may cross a 7-pixel column: 5 of
  // 7 must match.
  const double f = 0.6 * kFMax / 1e3;
  const auto at = [&](double s_mm) {
    const Point p = pixel(ax, f, s_mm);
    return std::pair<int, int>{static_cast<int>(p.x), static_cast<int>(p.y)};
  };
  for (const auto& [scenario, s_mm] : {std::pair<std::string, double>{"fixed", 2.0},
                                       {"fixed", 4.1},
                                       {"viscoelastic", 7.8},
                                       {"viscoelastic", 6.6}}) {
    const auto [x, y] = at(s_mm);
    EXPECT_GE(matchesAround(fig.image, x, y, ensembleBandColor(scenario), 2), 5)
        << scenario << " band at " << s_mm << " mm";
  }
  // Outside the bands (above the fixed band, between the bands, below the viscoelastic max) the
  // pixels are white or grid grey: no colour of either band.
  for (double s_mm : {0.4, 5.75, 9.6}) {
    const auto [x, y] = at(s_mm);
    for (int d = -3; d <= 3; ++d) {
      const Rgb c = fig.image.at(x, y + d);
      EXPECT_TRUE(c.r == c.g && c.g == c.b) << "outside the bands at " << s_mm << " mm";
    }
  }
  // Between the fixed band's lower edge (5.16 mm) and its max curve (5.4 mm, 10 px below): neither
  // band nor line, so the band is +-1 sd, not min..max.
  {
    const auto [x, y] = at(5.28);
    const Rgb c = fig.image.at(x, y);
    EXPECT_TRUE(c.r == c.g && c.g == c.b) << "between the sd band and the max curve";
  }
  // The mean lines (3.6 px, opaque) at the means of the synthetic curves.
  {
    const auto [x, y] = at(3.0);
    EXPECT_EQ(fig.image.at(x, y), loadSettlementColor("fixed"));
  }
  {
    const auto [x, y] = at(7.2);
    EXPECT_EQ(fig.image.at(x, y), loadSettlementColor("viscoelastic"));
  }
  // Four ensembles: a 2 x 2 grid.
  const PanelFigure four = renderEnsembleLoadSettlement(
      {in.panels[0], in.panels[0], in.panels[0], in.panels[0]}, "four");
  EXPECT_EQ(four.image.width(), 2400);
  EXPECT_EQ(four.image.height(), 2000);
  EXPECT_EQ(four.axes.size(), 4u);
  // The panels share one data range.
  EXPECT_EQ(four.axes[3].y0, ax.y0);
  EXPECT_EQ(four.axes[3].x1, ax.x1);
}

TEST(SweepOutputsFigure, SeedOnlySweepDrawsTheMeanLinesAgainstTheSeed) {
  TempDir tmp("outputs");
  writeSweepFolder(tmp.path());
  const SweepTable t = readSweepTable(tmp.path());
  const PanelFigure fig = renderSweepOutputs(t);
  // Two outputs (no Ev2 in the table) against the seed: 2 panels, one column.
  ASSERT_EQ(fig.axes.size(), 2u);
  EXPECT_EQ(fig.image.width(), 1500);
  EXPECT_EQ(fig.image.height(), 150 + 2 * 640);
  const Axes& ax = fig.axes[0];  // settlement at F_max [mm], seeds at x = 0, 1, 2
  // Between the first two seeds' dots: the mean lines at 5 and 12 mm.
  const auto px = [&](double y) {
    return std::pair<int, int>{static_cast<int>(ax.px(0.5)), static_cast<int>(ax.py(y))};
  };
  {
    const auto [x, y] = px(5.0);
    EXPECT_EQ(fig.image.at(x, y), loadSettlementColor("fixed"));
  }
  {
    const auto [x, y] = px(12.0);
    EXPECT_EQ(fig.image.at(x, y), loadSettlementColor("viscoelastic"));
  }
  {
    const auto [x, y] = px(8.0);  // between the two scenarios' spreads
    const Rgb c = fig.image.at(x, y);
    EXPECT_TRUE(c.r == c.g && c.g == c.b);
  }
}

TEST(SweepOutputsFigure, ASweptKeyGetsMeanAndSdBarsPerSetting) {
  // Built in memory: foundation.k1 at 1e6 and 1e8 N/m (a log axis), 3 seeds each.
  SweepTable t;
  t.keys = {"particles.seed", "foundation.k1"};
  t.units = {{"particles.seed", "-"}, {"foundation.k1", "N/m"}};
  for (int k = 0; k < 6; ++k) {
    SweepRun r;
    r.row = k + 1;
    r.status = "ok";
    r.values = {std::to_string(k % 3 + 1), k < 3 ? "1e6" : "1e8"};
    for (auto& sc : r.outputs) sc.fill(std::nan(""));
    r.outputs[0][0] = (k < 3 ? 0.010 : 0.004) + 0.001 * (k % 3);  // mean 11 and 5 mm
    r.outputs[1][0] = 0.020 + 0.001 * (k % 3);
    r.outputs[0][1] = r.outputs[1][1] = 0.03;
    r.outputs[0][2] = 5e7 + 1e6 * k;  // Ev2 present: a third output row
    t.runs.push_back(r);
  }
  ASSERT_EQ(sweepEnsembles(t).size(), 2u);
  const PanelFigure fig = renderSweepOutputs(t);
  ASSERT_EQ(fig.axes.size(), 3u);  // 3 outputs x 1 key
  const Axes& ax = fig.axes[0];
  EXPECT_LT(ax.x0, 6.0);  // log10 of k1
  EXPECT_GT(ax.x1, 8.0);
  // The mean squares (14 px) sit 21 px left (fixed) and right (viscoelastic) of the setting.
  EXPECT_EQ(fig.image.at(static_cast<int>(ax.px(6.0) - 21), static_cast<int>(ax.py(11.0))),
            loadSettlementColor("fixed"));
  EXPECT_EQ(fig.image.at(static_cast<int>(ax.px(8.0) - 21), static_cast<int>(ax.py(5.0))),
            loadSettlementColor("fixed"));
  EXPECT_EQ(fig.image.at(static_cast<int>(ax.px(8.0) + 21), static_cast<int>(ax.py(21.0))),
            loadSettlementColor("viscoelastic"));
}

TEST(SweepFigures, WritesBothPngsIntoTheFolderAndRejectsBadInputWritingNothing) {
  TempDir tmp("files");
  writeSweepFolder(tmp.path());
  drawSweepFigures(tmp.path());
  EXPECT_EQ(pngSize(tmp.path() / "ensemble_load_settlement.png"),
            (std::pair<int, int>{1700, 1250}));
  EXPECT_EQ(pngSize(tmp.path() / "sweep.png"), (std::pair<int, int>{1500, 1430}));
  EXPECT_FALSE(fs::exists(tmp.path() / "sweep.png.partial"));

  const auto fresh = [&](const std::string& name) {
    const fs::path d = tmp.path() / name;
    writeSweepFolder(d);
    return d;
  };
  const auto replaceIn = [](const fs::path& f, const std::string& from, const std::string& to) {
    std::ifstream in(f);
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    writeFile(f, s);
  };
  const auto expectNothingWritten = [](const fs::path& d) {
    EXPECT_FALSE(fs::exists(d / "ensemble_load_settlement.png"));
    EXPECT_FALSE(fs::exists(d / "sweep.png"));
  };
  {
    const fs::path d = tmp.path() / "empty";
    fs::create_directories(d);
    expectInputError([&] { drawSweepFigures(d); }, "sweep.csv", "file not found");
    expectNothingWritten(d);
  }
  {
    const fs::path d = fresh("status");
    replaceIn(d / "sweep.csv", ",ok,0,2,", ",done,0,2,");
    expectInputError([&] { drawSweepFigures(d); }, "line 5", "'done' is unknown");
    expectNothingWritten(d);
  }
  {
    const fs::path d = fresh("number");
    replaceIn(d / "sweep.csv", ",0.004,", ",abc,");
    expectInputError([&] { drawSweepFigures(d); }, "fixed.settlement_F_max_m", "'abc'");
    expectNothingWritten(d);
  }
  {
    const fs::path d = fresh("column");
    replaceIn(d / "sweep.csv", "viscoelastic.ev2_Pa", "viscoelastic.ev2");
    expectInputError([&] { drawSweepFigures(d); }, "missing column", "viscoelastic.ev2_Pa");
    expectNothingWritten(d);
  }
  {
    const fs::path d = fresh("fields");
    replaceIn(d / "sweep.csv", ",30\n", ",30,extra\n");
    expectInputError([&] { drawSweepFigures(d); }, "line 4", "fields, the header has");
    expectNothingWritten(d);
  }
  {
    const fs::path d = fresh("series");
    fs::remove(d / "runs/s3/viscoelastic/timeseries.csv");
    expectInputError([&] { drawSweepFigures(d); }, "s3/viscoelastic/timeseries.csv",
                     "file not found");
    expectNothingWritten(d);
  }
  {
    const fs::path d = fresh("none_ok");
    writeFile(d / "sweep.csv", sweepHeader() + "1,s1,runs/s1,missing,,1,,,,,,,,,,,,,,,,,\n");
    expectInputError([&] { drawSweepFigures(d); }, "sweep.csv", "no run has status ok");
    expectNothingWritten(d);
  }
}
