#include "render/figures.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/error.hpp"

using namespace subgrade::render;
namespace fs = std::filesystem;

namespace {

// A fresh temporary folder per test and process (several builds may run the suite at once),
// removed afterwards (kept if SUBGRADE_KEEP_TEST_FILES is set).
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : m_path(fs::temp_directory_path() /
               ("subgrade_render_" + name + "_" + std::to_string(::getpid()))) {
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

// Tiny scene: 4 x 4 tiles of 0.25 m, a few particles, tile (i, j) gets force 10 i + j [N].
void writeScenario(const fs::path& dir, const std::string& scenario, double force_scale) {
  writeFile(dir / "scene.json",
            R"({"scenario": ")" + scenario + R"(", "box_size": 1.0, "tiles_nx": 4, "tiles_ny": 4,
    "tile_size": 0.25, "tile_height": 0.05, "tile_top_z": 0.0,
    "plate": {"center": [0.5, 0.5, 0.21], "radius": 0.15, "thickness": 0.02, "edges": 20},
    "t": 5.0, "mean_diameter": 0.1})");
  std::string p = "id,x_m,y_m,z_m,r_m,ux_m,uy_m,uz_m,vx_m_per_s,vy_m_per_s,vz_m_per_s\n";
  int id = 0;
  for (int k = 0; k < 9; ++k) {
    for (int l = 0; l < 2; ++l) {
      const double x = 0.1 + 0.1 * k, z = 0.05 + 0.1 * l;
      p += std::to_string(id++) + "," + std::to_string(x) + ",0.5," + std::to_string(z) +
           ",0.05,0,0," + std::to_string(-0.001 * force_scale * (k + 1)) + ",0,0,0\n";
    }
  }
  writeFile(dir / "particles.csv", p);
  std::string t = "i,j,x_m,y_m,force_N,settlement_m\n";
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      t += std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(0.125 + 0.25 * i) +
           "," + std::to_string(0.125 + 0.25 * j) + "," +
           std::to_string(force_scale * (10 * i + j)) + ",0.001\n";
    }
  }
  writeFile(dir / "tiles.csv", t);
}

// load_settlement.csv and ev.json of a DIN 18134 run: the first loading and reloading follow
// s = scale (a1 sigma + a2 sigma^2) [m] exactly, the unloading lies above.
void writeLoadSettlement(const fs::path& dir, double scale) {
  const double a1 = 4e-8 * scale, a2 = -4e-14 * scale;
  const auto s = [&](double sigma) { return a1 * sigma + a2 * sigma * sigma; };
  std::string csv = "cycle,branch,sigma_Pa,settlement_m,t_s\n";
  double t = 0.0;
  const auto row = [&](int cycle, int branch, double sigma, double settlement) {
    csv += std::to_string(cycle) + "," + std::to_string(branch) + "," + std::to_string(sigma) +
           "," + std::to_string(settlement) + "," + std::to_string(t += 0.3) + "\n";
  };
  for (double sigma : {0.0, 5e4, 1e5, 1.5e5, 2e5, 2.5e5}) row(1, 0, sigma, s(sigma));
  const double top = s(2.5e5);
  for (double sigma : {1.25e5, 6.25e4, 0.0}) row(1, 1, sigma, top - 0.2 * (s(2.5e5) - s(sigma)));
  writeFile(dir / "load_settlement.csv", csv);
  const double ev = 1.5 * 0.15 / (a1 + a2 * 2.5e5);
  writeFile(dir / "ev.json",
            R"({"protocol": "din18134", "complete": true, "failed": false, "Ev1": )" +
                std::to_string(ev) + R"(, "Ev2": )" + std::to_string(3 * ev) +
                R"(, "Ev2_Ev1": 3.0, "first_loading": {"a0": 0, "a1": )" + std::to_string(a1) +
                R"(, "a2": )" + std::to_string(a2) + R"(, "sigma_max": 250000, "Ev": )" +
                std::to_string(ev) + R"(}, "reloading": {"a0": 0.001, "a1": 1e-8, "a2": 0,
                                 "sigma_max": 200000, "Ev": )" +
                std::to_string(3 * ev) + "}}");
}

std::vector<std::uint8_t> readBytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::size_t fileCount(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// Expects InputError whose message names `file_part` and `problem_part`.
template <class F>
void expectInputError(F&& f, const std::string& file_part, const std::string& problem_part) {
  try {
    f();
    FAIL() << "no InputError";
  } catch (const subgrade::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file_part), std::string::npos) << msg;
    EXPECT_NE(msg.find(problem_part), std::string::npos) << msg;
  }
}

}  // namespace

TEST(TileForceFigure, TileCentresHaveExactlyTheMapColourOfTheirForce) {
  TempDir tmp("tiles");
  writeScenario(tmp.path() / "fixed", "fixed", 1.0);
  const auto all = readPlateLoadResults(tmp.path());
  ASSERT_EQ(all.size(), 1u);
  const ColorScale scale = tileForceScale(all);
  EXPECT_DOUBLE_EQ(scale.lo(), 0.0);
  EXPECT_DOUBLE_EQ(scale.hi(), 33.0);
  const auto fig = renderTileForces(all[0], scale, "test");
  EXPECT_EQ(fig.image.width(), 1400);
  EXPECT_EQ(fig.image.height(), 1200);
  const auto& P = fig.plot;
  for (const auto& t : all[0].tiles) {
    // Tile centre in pixels (y up on screen): each tile is 240 px wide, so its centre is 120 px
    // from the anti-aliased tile edges, and the plate outline (radius 0.15 m about (0.5, 0.5))
    // passes 0.027 m = 26 px from the nearest centres (0.177 m away): every centre sample is a pure
    // tile colour.
    const int px = static_cast<int>(P.left + t.x * P.width());
    const int py = static_cast<int>(P.bottom - t.y * P.height());
    EXPECT_EQ(fig.image.at(px, py), scale(t.fz)) << "tile " << t.i << "," << t.j;
  }
  // The two ends of the colour bar are the two ends of the map.
  const auto& B = fig.colorbar;
  const int bx = static_cast<int>((B.left + B.right) / 2);
  EXPECT_EQ(fig.image.at(bx, static_cast<int>(B.bottom) - 1), viridis(0.0));
  EXPECT_EQ(fig.image.at(bx, static_cast<int>(B.top)), viridis(1.0));
  EXPECT_EQ(fig.image.at(bx, static_cast<int>(B.bottom) - 1), (Rgb{0x44, 0x01, 0x54}));
}

TEST(SectionFigure, DrawsColouredParticlesAndAColourBarOfTheMapsEnds) {
  TempDir tmp("section");
  writeScenario(tmp.path() / "fixed", "fixed", 1.0);
  writeScenario(tmp.path() / "viscoelastic", "viscoelastic", 2.0);
  const auto all = readPlateLoadResults(tmp.path());
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(sectionParticles(all[0]).size(), 18u);
  // The common scale spans both: the largest |u| is the viscoelastic one, 2 * 9 mm.
  const ColorScale u = displacementScaleMm(all);
  EXPECT_NEAR(u.hi(), 18.0, 1e-6);  // the CSV holds 6 significant digits
  const auto fig = renderSection(all[0], u, sectionRange(all), "test");
  EXPECT_EQ(fig.image.width(), 1750);
  EXPECT_GT(fig.image.height(), 300);
  EXPECT_TRUE(fig.image.hasPixelOtherThan({255, 255, 255}));
  const auto& B = fig.colorbar;
  const int bx = static_cast<int>((B.left + B.right) / 2);
  EXPECT_EQ(fig.image.at(bx, static_cast<int>(B.bottom) - 1), viridis(0.0));
  EXPECT_EQ(fig.image.at(bx, static_cast<int>(B.top)), viridis(1.0));
  // Particle centres are shaded versions of their map colour: the hue is kept, so the
  // lit colour at the centre of the rightmost particle (|u| = 9 mm, mid-map) is greenish-teal.
  const auto& P = fig.plot;
  const double x_lo = -0.015 - 0.02, x_hi = 1.0 + 0.015 + 0.02;
  const int px = static_cast<int>(P.left + (0.9 - x_lo) / (x_hi - x_lo) * P.width());
  bool coloured = false;
  for (int y = static_cast<int>(P.top); y < static_cast<int>(P.bottom); ++y) {
    const Rgb c = fig.image.at(px, y);
    coloured = coloured || (c.g > c.r + 40 && c.b > c.r + 20);
  }
  EXPECT_TRUE(coloured);
}

TEST(PlateLoadFigures, WritesAllFiguresAndTheSameInputGivesIdenticalBytes) {
  TempDir tmp("plate");
  writeScenario(tmp.path() / "in" / "fixed", "fixed", 1.0);
  writeScenario(tmp.path() / "in" / "viscoelastic", "viscoelastic", 2.0);
  const auto a = renderPlateLoadFigures(tmp.path() / "in", tmp.path() / "a");
  const auto b = renderPlateLoadFigures(tmp.path() / "in", tmp.path() / "b");
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(b.size(), 5u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].filename(), b[k].filename());
    const auto ba = readBytes(a[k]);
    EXPECT_GT(ba.size(), 1000u) << a[k];
    EXPECT_EQ(ba, readBytes(b[k])) << a[k];
  }
  EXPECT_TRUE(fs::exists(tmp.path() / "a" / "fig6a_fixed.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "a" / "fig6b_viscoelastic.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "a" / "fig7a_fixed.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "a" / "fig7b_viscoelastic.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "a" / "overview.png"));
}

TEST(PlateLoadFigures, MissingOrMalformedFoldersThrowInputErrorAndWriteNothing) {
  TempDir tmp("bad");
  const fs::path out = tmp.path() / "out";
  expectInputError([&] { renderPlateLoadFigures(tmp.path() / "nope", out); }, "nope", "not found");
  expectInputError([&] { renderPlateLoadFigures(tmp.path(), out); }, tmp.path().string(),
                   "neither fixed/");

  // fixed/ is good, viscoelastic/ is broken: nothing at all may be written.
  writeScenario(tmp.path() / "in" / "fixed", "fixed", 1.0);
  const fs::path v = tmp.path() / "in" / "viscoelastic";
  writeScenario(v, "viscoelastic", 1.0);
  writeFile(v / "tiles.csv", "i,j,x_m,y_m,settlement_m\n0,0,0.1,0.1,0\n");
  expectInputError([&] { renderPlateLoadFigures(tmp.path() / "in", out); }, "tiles.csv",
                   "missing column 'force_N'");
  writeScenario(v, "viscoelastic", 1.0);
  writeFile(v / "particles.csv",
            "id,x_m,y_m,z_m,r_m,ux_m,uy_m,uz_m,vx_m_per_s,vy_m_per_s,vz_m_per_s\n0,0.5,0.5,abc,0."
            "01,0,0,0,0,0,0\n");
  expectInputError([&] { renderPlateLoadFigures(tmp.path() / "in", out); }, "particles.csv",
                   "'abc' is not a finite number");
  writeFile(v / "particles.csv",
            "id,x_m,y_m,z_m,r_m,ux_m,uy_m,uz_m,vx_m_per_s,vy_m_per_s,vz_m_per_s\n");
  expectInputError([&] { renderPlateLoadFigures(tmp.path() / "in", out); }, "particles.csv",
                   "empty");
  writeScenario(v, "viscoelastic", 1.0);
  writeFile(v / "scene.json", R"({"scenario": "rubber"})");
  expectInputError([&] { renderPlateLoadFigures(tmp.path() / "in", out); }, "scene.json",
                   "unknown scenario 'rubber'");
  fs::remove(v / "scene.json");
  expectInputError([&] { renderPlateLoadFigures(tmp.path() / "in", out); }, "scene.json",
                   "file not found");
  EXPECT_EQ(fileCount(out), 0u);
}

TEST(SoftContactFigure, RendersTheFigureAndRejectsBadCsv) {
  TempDir tmp("soft");
  // Free fall from x = -0.9 m, then a half sine of contact force: enough for the layout and the
  // zoom.
  std::string csv = "t_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m,R_ref_N\n";
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.001 * k;
    const double x = -0.9 + 5.0 * t * t;
    const double r = (t > 0.42 && t < 0.52) ? 600.0 * std::sin((t - 0.42) / 0.1 * 3.14159265) : 0.0;
    csv += std::to_string(t) + "," + std::to_string(x) + ",0," + std::to_string(r) + "," +
           std::to_string(x) + ",0," + std::to_string(r) + "\n";
  }
  writeFile(tmp.path() / "soft_contact.csv", csv);
  const fs::path png = renderSoftContactFigure(tmp.path() / "soft_contact.csv", tmp.path() / "out");
  EXPECT_EQ(png, tmp.path() / "out" / "fig5_soft_contact.png");
  const auto bytes = readBytes(png);
  ASSERT_GT(bytes.size(), 24u);
  // IHDR: 1800 x 1150 px.
  EXPECT_EQ((bytes[18] << 8) | bytes[19], 1800);
  EXPECT_EQ((bytes[22] << 8) | bytes[23], 1150);
  const Image img = renderSoftContact(readSoftContactCsv(tmp.path() / "soft_contact.csv"));
  EXPECT_TRUE(img.hasPixelOtherThan({255, 255, 255}));
  EXPECT_EQ(encodePng(img), bytes);

  const fs::path out2 = tmp.path() / "out2";
  expectInputError([&] { renderSoftContactFigure(tmp.path() / "missing.csv", out2); },
                   "missing.csv", "not found");
  writeFile(tmp.path() / "bad.csv", "t_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m\n0,0,0,0,0,0\n");
  expectInputError([&] { renderSoftContactFigure(tmp.path() / "bad.csv", out2); }, "bad.csv",
                   "missing column 'R_ref_N'");
  writeFile(tmp.path() / "bad.csv", "t_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m,R_ref_N\n");
  expectInputError([&] { renderSoftContactFigure(tmp.path() / "bad.csv", out2); }, "bad.csv",
                   "empty");
  writeFile(
      tmp.path() / "bad.csv",
      "t_s,x_dem_m,y_dem_m,R_dem_N,x_ref_m,y_ref_m,R_ref_N\n0,0,0,0,0,0,0\n0.1,1,2,x,4,5,6\n");
  expectInputError([&] { renderSoftContactFigure(tmp.path() / "bad.csv", out2); }, "bad.csv",
                   "line 3, column 'R_dem_N': 'x'");
  EXPECT_FALSE(fs::exists(out2));
}

TEST(LoadSettlementFigure, ReadingsSitAtTheirStressAndSettlementWithSettlementDownward) {
  TempDir tmp("din");
  writeScenario(tmp.path() / "fixed", "fixed", 1.0);
  writeScenario(tmp.path() / "viscoelastic", "viscoelastic", 2.0);
  writeLoadSettlement(tmp.path() / "fixed", 1.0);
  writeLoadSettlement(tmp.path() / "viscoelastic", 2.0);
  const auto all = readPlateLoadResults(tmp.path());
  ASSERT_EQ(all.size(), 2u);
  ASSERT_TRUE(all[0].has_load_settlement);
  ASSERT_EQ(all[0].load_settlement.readings.size(), 9u);
  EXPECT_TRUE(all[0].load_settlement.complete);
  EXPECT_DOUBLE_EQ(all[0].load_settlement.ratio, 3.0);
  const auto fig = renderLoadSettlement(all);
  EXPECT_EQ(fig.image.width(), 1700);
  EXPECT_EQ(fig.image.height(), 1150);
  EXPECT_GT(fig.y_bottom, fig.y_top);  // settlement grows downward, as in the standard's report
  const auto& P = fig.plot;
  // The largest settlement (viscoelastic, 2 x 7.5 mm) fits, with the padding below it.
  EXPECT_GT(fig.y_bottom, 15.0);
  // A loading reading is a 14 px square of its scenario's colour: its centre pixel is exact.
  for (const auto& sc : all) {
    const Rgb c = loadSettlementColor(sc.scene.scenario);
    for (const auto& q : sc.load_settlement.readings) {
      if (q.branch != 0 || q.sigma == 0.0) continue;  // the preload points of both coincide
      const double x = q.sigma / 1e3, y = q.settlement * 1e3;
      const int px =
          static_cast<int>(P.left + (x - fig.x_left) / (fig.x_right - fig.x_left) * P.width());
      const int py =
          static_cast<int>(P.bottom - (y - fig.y_bottom) / (fig.y_top - fig.y_bottom) * P.height());
      EXPECT_EQ(fig.image.at(px, py), c) << sc.scene.scenario << " sigma " << q.sigma;
    }
  }
  EXPECT_NE(loadSettlementColor("fixed"), loadSettlementColor("viscoelastic"));
  {
    // A modulus without a value (null: the parabola did not rise) reads as NaN, not as an error.
    TempDir t2("din_null");
    writeScenario(t2.path() / "fixed", "fixed", 1.0);
    writeLoadSettlement(t2.path() / "fixed", 1.0);
    std::ifstream in(t2.path() / "fixed" / "ev.json");
    std::string ev((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ev.replace(ev.find("\"Ev2_Ev1\": 3.0"), 14, "\"Ev2_Ev1\": null");
    writeFile(t2.path() / "fixed" / "ev.json", ev);
    const auto r = readPlateLoadResults(t2.path());
    EXPECT_TRUE(std::isnan(r.at(0).load_settlement.ratio));
  }

  // renderPlateLoadFigures adds fig8 when the readings exist; a missing ev.json is an error.
  const auto written = renderPlateLoadFigures(tmp.path(), tmp.path() / "out");
  ASSERT_EQ(written.size(), 6u);
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "fig8_load_settlement.png"));
  fs::remove(tmp.path() / "viscoelastic" / "ev.json");
  expectInputError([&] { renderPlateLoadFigures(tmp.path(), tmp.path() / "out2"); }, "ev.json",
                   "file not found");
  EXPECT_FALSE(fs::exists(tmp.path() / "out2"));
}
