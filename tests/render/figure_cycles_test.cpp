// The cyclic figures: read from cycles.csv and timeseries.csv, data drawn where it belongs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/result_schema.hpp"
#include "render/figures.hpp"

using namespace subgrade::render;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("subgrade_cycles_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Three cycles of 1 s from t = 1 s; permanent settlement grows by `perm` per cycle [m].
void writeScenario(const fs::path& dir, double perm, double modulus) {
  fs::create_directories(dir);
  std::ofstream c(dir / "cycles.csv");
  c << "cycle,t_start_s,t_end_s,stress_peak_Pa,settlement_peak_m,settlement_min_m,"
       "settlement_permanent_m,settlement_resilient_m,resilient_modulus_Pa,energy_J,"
       "tiles_settlement_mean_m,tiles_settlement_max_m\n";
  for (int k = 1; k <= 3; ++k)
    c << k << "," << k << "," << k + 1 << ",250000,0.01,0.008," << perm * k << ",0.002,"
      << modulus * k << ",1,0,0\n";
  std::ofstream t(dir / subgrade::io::TimeSeriesCsv::file);
  std::string header;
  for (const auto col : subgrade::io::TimeSeriesCsv::columns)
    header += (header.empty() ? "" : ",") + std::string(col);
  t << header << "\n";
  for (int i = 0; i <= 400; ++i) {
    const double time = 0.9 + 0.01 * i, phase = std::fmod(time - 1.0 + 10.0, 1.0);
    const double F = phase < 0.1 ? 17000.0 * std::pow(std::sin(M_PI * phase / 0.1), 2) : 1700.0;
    t << time << "," << F << "," << perm * (time - 0.9) + F * 1e-7 << ",0,0,0,0,0,0\n";
  }
}

}  // namespace

TEST(CycleFigures, DrawEachScenarioWhereItsDataIs) {
  const fs::path d = tempDir("draw");
  writeScenario(d / "fixed", 0.001, 20e6);
  writeScenario(d / "viscoelastic", 0.003, 8e6);
  const auto all = readCycleResults(d);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].scenario, "fixed");
  ASSERT_EQ(all[1].cycle.size(), 3u);
  EXPECT_EQ(loopCycles(all), (std::vector<int>{1, 3}));
  const auto perm = renderCyclePermanent(all);
  EXPECT_EQ(perm.image.width(), 1700);
  EXPECT_EQ(perm.image.height(), 1100);
  // The marker of each scenario's cycle 2 (log10 2 on the N axis) in its colour.
  const auto at = [](const RenderedFigure& f, double x, double y) {
    const double px = f.plot.left + (x - f.x_left) / (f.x_right - f.x_left) * f.plot.width();
    const double py = f.plot.bottom - (y - f.y_bottom) / (f.y_top - f.y_bottom) * f.plot.height();
    return f.image.at(static_cast<int>(std::lround(px)), static_cast<int>(std::lround(py)));
  };
  EXPECT_EQ(at(perm, std::log10(2.0), 2.0), loadSettlementColor("fixed"));         // 2 mm
  EXPECT_EQ(at(perm, std::log10(2.0), 6.0), loadSettlementColor("viscoelastic"));  // 6 mm
  EXPECT_GT(perm.y_bottom, perm.y_top);  // settlement downward
  const auto mod = renderCycleModulus(all);
  EXPECT_EQ(at(mod, std::log10(3.0), 60.0), loadSettlementColor("fixed"));  // 60 MPa
  EXPECT_EQ(at(mod, std::log10(3.0), 24.0), loadSettlementColor("viscoelastic"));
  const auto loops = renderCycleLoops(all);
  int orange = 0;
  for (int y = 0; y < loops.image.height(); ++y)
    for (int x = 0; x < loops.image.width(); ++x)
      orange += loops.image.at(x, y) == loadSettlementColor("viscoelastic");
  EXPECT_GT(orange, 2000);
  EXPECT_NEAR(loops.x_right, 1.06 * 17.0, 0.2);  // kN, the largest load drawn
  fs::remove_all(d);
}

TEST(CycleFigures, NoCyclesCsvNoScenarioAndMalformedOneThrows) {
  const fs::path d = tempDir("bad");
  EXPECT_TRUE(readCycleResults(d).empty());
  writeScenario(d / "fixed", 0.001, 20e6);
  std::ofstream(d / "fixed" / "cycles.csv") << "cycle,t_start_s\n1,2\n";
  EXPECT_THROW(readCycleResults(d), subgrade::InputError);
  fs::remove_all(d);
}
