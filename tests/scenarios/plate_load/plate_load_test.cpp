// The plate-load test on the tiny preset (a 0.5 m box, ~330 coarse particles, shortened timeline):
// the qualitative behaviour of the paper's test, checkpoint/resume identity, bad input.
#include "scenarios/plate_load/plate_load.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace subgrade;
using namespace subgrade::scenarios;

using namespace subgrade::scenarios::testing;

namespace {

struct TileRow {
  double x, y, force, settlement;  ///< tiles.csv: [m], [m], positive down [N], positive down [m]
};
std::vector<TileRow> readTiles(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<TileRow> rows;
  while (std::getline(in, line)) {
    TileRow r{};
    int i, j;
    EXPECT_EQ(std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%lf,%lf", &i, &j, &r.x, &r.y, &r.force,
                          &r.settlement),
              6);
    rows.push_back(r);
  }
  return rows;
}

/// The tiles' force in the first sample of a scenario's timeseries.csv (t_ref) [N].
double ts0TilesForce(const fs::path& dir) {
  Problems pr;
  auto ts = io::readNumericCsv(dir / "viscoelastic/timeseries.csv", {"tiles_force_N"}, pr);
  return ts["tiles_force_N"].empty() ? 0.0 : ts["tiles_force_N"].front();
}

/// Root mean square of tiles_force_z / (tiles_force_z at t_ref + F) - 1 over a scenario's series:
/// how far the tiles' force strays from the weight plus the load while the layer rings.
double forceScatter(const fs::path& scenario_dir) {
  Problems pr;
  auto ts = io::readNumericCsv(scenario_dir / "timeseries.csv", {"F_N", "tiles_force_N"}, pr);
  EXPECT_TRUE(pr.empty());
  const auto& F = ts["F_N"];
  const auto& R = ts["tiles_force_N"];
  double sq = 0.0;
  for (size_t k = 1; k < R.size(); ++k) sq += std::pow(R[k] / (R.front() + F[k]) - 1.0, 2);
  EXPECT_GT(R.size(), 20u);
  return std::sqrt(sq / std::max<double>(1.0, static_cast<double>(R.size()) - 1.0));
}

/// One shared run of both scenarios (the suite's most expensive part, a few seconds).
const PlateLoadRunInfo& sharedRun(fs::path* dir_out = nullptr) {
  static const fs::path dir = freshDir("both");
  static const PlateLoadRunInfo info = [] {
    PlateLoadRunOptions opt;
    opt.out_dir = dir;
    opt.progress = nullptr;
    return runPlateLoad(tinyConfig(), opt);
  }();
  if (dir_out) *dir_out = dir;
  return info;
}

/// The tiny preset under the DIN 18134 protocol with short steps (0.02 s change, 0.05 s hold:
/// 15 steps, 1.05 s of loading), fixed tiles only.
PlateLoadConfig tinyDinConfig() {
  PlateLoadConfig c = tinyConfig();
  c.protocol = LoadingProtocol::Din18134;
  c.din_change_time = 0.02;
  c.din_hold = 0.05;
  return c;
}

const PlateLoadRunInfo& sharedDinRun(fs::path* dir_out = nullptr) {
  static const fs::path dir = freshDir("din");
  static const PlateLoadRunInfo info = [] {
    PlateLoadRunOptions opt;
    opt.out_dir = dir;
    opt.progress = nullptr;
    opt.scenarios = {PlateScenario::Fixed};
    return runPlateLoad(tinyDinConfig(), opt);
  }();
  if (dir_out) *dir_out = dir;
  return info;
}

}  // namespace

TEST(PlateLoad, ViscoelasticTilesFollowTheBurgersElementAndSettleUnderThePlate) {
  fs::path dir;
  const auto& info = sharedRun(&dir);
  ASSERT_EQ(info.scenarios.size(), 2u);
  const auto visco = readTiles(dir / "viscoelastic/tiles.csv");
  ASSERT_EQ(visco.size(), 400u);
  // The tiles' supports are identical linear elements, so their sum is one element driven by the
  // total force the tiles carry: c1 off, u = R / k1 + x with c2 x' + k2 x = R (x: Kelvin-Voigt
  // branch). Integrated here from the sampled force (every 0.01 s; exact for R constant over a
  // sample), it predicts the mean tile displacement the run reports. Tolerances: the layer rings,
  // and a tile's force differs from its support's by its inertia, so single samples scatter
  // (measured: rms 10 %, worst 20 %) while the means agree (measured: +0.6 % over the series,
  // +1.3 % over the hold). A support on the wrong axis, a missing Kelvin-Voigt branch (ratio 1.44
  // at the end), another k1 or tiles that stay fixed fail.
  {
    const PlateLoadConfig cfg = tinyConfig();
    const rheology::BurgersParams bp = tileBurgersParams(cfg);
    ASSERT_LT(bp.c1, 0.0);  // the paper's Zener support: Maxwell dashpot off
    // During the release the supports carry the tiles' force less the part still held, which
    // decreases linearly from the tiles' force at t_ref (summary.json) to 0 over release_time.
    ASSERT_GT(cfg.release_time, 0.0);
    const auto summary = nlohmann::json::parse(slurp(dir / "viscoelastic/summary.json"));
    const double held = summary.at("foundation").at("release_held_total_N").get<double>();
    EXPECT_NEAR(held, ts0TilesForce(dir),
                0.05 * held);  // the first sample: what the tiles carry at t_ref
    auto support_force = [&](double t, double R) {
      return R - held * std::clamp(1.0 - (t - cfg.t_ref) / cfg.release_time, 0.0, 1.0);
    };
    Problems pr;
    auto ts = io::readNumericCsv(dir / "viscoelastic/timeseries.csv",
                                 {"t_s", "tiles_force_N", "tiles_mean_settlement_m"}, pr);
    ASSERT_TRUE(pr.empty());
    const auto& t = ts["t_s"];
    const auto& R = ts["tiles_force_N"];
    const auto& mean_settlement = ts["tiles_mean_settlement_m"];
    const double n_tiles = cfg.tiles_nx * cfg.tiles_ny;
    double x = 0.0, hold_sum = 0.0, sum = 0.0, sq = 0.0;
    int hold_n = 0, n = 0;
    for (size_t k = 1; k < t.size(); ++k) {
      const double a = std::exp(-bp.k2 / bp.c2 * (t[k] - t[k - 1]));
      const double Rs0 = support_force(t[k - 1], R[k - 1]), Rs1 = support_force(t[k], R[k]);
      x = x * a + (1.0 - a) * 0.5 * (Rs0 + Rs1) / bp.k2;
      const double predicted = (Rs1 / bp.k1 + x) / n_tiles;  // positive down
      if (t[k] < cfg.t_ref + 0.05)
        continue;  // the first samples: the supports are still picking up the weight
      const double ratio = mean_settlement[k] / predicted;
      sum += ratio;
      sq += (ratio - 1.0) * (ratio - 1.0);
      ++n;
      if (t[k] >= cfg.t_ref + cfg.ramp_time) {
        hold_sum += ratio;
        ++hold_n;
      }
    }
    ASSERT_GT(hold_n, 10);
    EXPECT_NEAR(hold_sum / hold_n, 1.0, 0.03);
    EXPECT_NEAR(sum / n, 1.0, 0.03);
    EXPECT_LT(std::sqrt(sq / n), 0.15);
  }
  // Viscoelastic: tiles under the plate (r < 0.15 m from the centre) settle more than tiles near
  // the walls (within one tile of them).
  double under = 0.0, edge = 0.0;
  int n_under = 0, n_edge = 0;
  for (const auto& t : visco) {
    const double r = std::hypot(t.x - 0.25, t.y - 0.25);
    if (r < 0.15) {
      under += t.settlement;
      ++n_under;
    }
    if (std::min({t.x, t.y, 0.5 - t.x, 0.5 - t.y}) < 0.025) {
      edge += t.settlement;
      ++n_edge;
    }
  }
  ASSERT_GT(n_under, 0);
  ASSERT_GT(n_edge, 0);
  EXPECT_GT(under / n_under, 2.0 * edge / n_edge);  // positive down: at least twice as deep
  EXPECT_GT(under / n_under, 1e-3);
  // The plate settles more on the soft foundation.
  EXPECT_GT(info.scenarios[1].final_row.plate_settlement,
            info.scenarios[0].final_row.plate_settlement);
}

// The layer's weight handed over to the supports over foundation.release_time: the tiles' force
// stays on the layer's weight; released at once (the paper's protocol), the layer rings on its
// supports, a step load the Kelvin-Voigt dashpot hardly damps. A plate load of 1 N isolates the
// release (the tiny preset's 0.3 s ramp to 17.7 kN rings by itself). Measured: rms 0.029 against
// 0.373. A release that were a no-op, or held the tiles by the wrong sign or amount, fails.
TEST(PlateLoad, GradualReleaseKeepsTheTilesForceOnTheLayersWeight) {
  double scatter[2] = {0, 0}, held[2] = {0, 0};
  for (int gradual = 0; gradual < 2; ++gradual) {
    const fs::path d = freshDir(gradual ? "release_gradual" : "release_sudden");
    PlateLoadConfig cfg = tinyConfig(1);
    cfg.F_max = 1.0;
    cfg.release_time = gradual ? 0.2 : 0.0;
    PlateLoadRunOptions opt = quietOptions(d);
    opt.scenarios = {PlateScenario::Viscoelastic};
    runPlateLoad(cfg, opt);
    scatter[gradual] = forceScatter(d / "viscoelastic");
    held[gradual] = nlohmann::json::parse(slurp(d / "viscoelastic/summary.json"))
                        .at("foundation")
                        .at("release_held_total_N")
                        .get<double>();
    if (gradual) {
      EXPECT_NEAR(held[gradual], ts0TilesForce(d),
                  0.05 * held[gradual]);  // what the tiles carry at t_ref
    }
  }
  std::printf("rms scatter of the tiles' force: sudden release %.4f, gradual %.4f\n", scatter[0],
              scatter[1]);
  EXPECT_LT(scatter[1], 0.25 * scatter[0]);
  EXPECT_LT(scatter[1], 0.06);
  EXPECT_EQ(held[0], 0.0);
}

TEST(PlateLoad, TilesCarryTheWeightAndTheLoad) {
  fs::path dir;
  const auto& info = sharedRun(&dir);
  // The weight of the layer and the plate, computed here from particles.csv (not by the run).
  const PlateLoadConfig cfg = tinyConfig();
  Problems pr;
  auto particles = io::readNumericCsv(dir / "viscoelastic/particles.csv", {"r_m"}, pr);
  ASSERT_TRUE(pr.empty());
  double weight = cfg.plate_mass * cfg.gravity;
  for (const double r : particles["r_m"])
    weight += cfg.particles.density * 4.0 / 3.0 * M_PI * r * r * r * cfg.gravity;
  for (const auto& s : info.scenarios) {
    EXPECT_NEAR(s.expected_tiles_force, weight + cfg.F_max, 1e-9 * weight) << s.name;
    // Static equilibrium of the settled layer and plate at t_ref, before any load: the
    // frictionless walls carry nothing, the tiles everything. The first sample of the series;
    // 3 % because the layer still rings a little (measured -1.3 %).
    Problems p2;
    auto ts =
        io::readNumericCsv(dir / s.name / "timeseries.csv", {"t_s", "F_N", "tiles_force_N"}, p2);
    ASSERT_TRUE(p2.empty());
    ASSERT_NEAR(ts["t_s"].front(), cfg.t_ref, 1e-4);
    EXPECT_LT(ts["F_N"].front(), 1e-5 * cfg.F_max);  // the ramp has just begun
    EXPECT_NEAR(ts["tiles_force_N"].front() / weight, 1.0, 0.03) << s.name;
    // The tiny layer still rings during its short hold: the force averaged over the last 0.15 s
    // balances the weight and the load within the 2 % (measured: -0.15 % and +0.48 %).
    EXPECT_NEAR(s.hold_mean_tiles_force / s.expected_tiles_force, 1.0, 0.02) << s.name;
    EXPECT_DOUBLE_EQ(s.final_row.F, 17715.0) << s.name;
  }
  for (const char* f : {"timeseries.csv", "tiles.csv", "particles.csv", "particles.vtk",
                        "tiles.vtk", "plate.vtk", "scene.json", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / "viscoelastic" / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "settled.ckpt"));
  EXPECT_FALSE(
      fs::exists(dir / "viscoelastic/checkpoint.ckpt"));  // removed once a scenario completes
}

TEST(PlateLoad, ResumedRunIsIdenticalToAnUninterruptedOne) {
  fs::path dir_full;
  sharedRun(&dir_full);
  const fs::path dir = freshDir("resume");
  PlateLoadConfig cfg = tinyConfig();
  cfg.checkpoint_interval = 0.05;
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  opt.scenarios = {PlateScenario::Viscoelastic};
  opt.stop_at = 0.83;  // mid-loading
  const auto first = runPlateLoad(cfg, opt);
  ASSERT_TRUE(first.scenarios.at(0).stopped_early);
  EXPECT_FALSE(fs::exists(dir / "viscoelastic/timeseries.csv"));
  cfg.threads = 1;  // the thread count is not part of the trajectory
  opt.stop_at = 0.0;
  opt.resume = true;
  const auto second = runPlateLoad(cfg, opt);
  ASSERT_FALSE(second.scenarios.at(0).stopped_early);
  EXPECT_EQ(slurp(dir / "viscoelastic/timeseries.csv"),
            slurp(dir_full / "viscoelastic/timeseries.csv"));
  EXPECT_EQ(slurp(dir / "viscoelastic/particles.csv"),
            slurp(dir_full / "viscoelastic/particles.csv"));
  EXPECT_EQ(slurp(dir / "viscoelastic/tiles.csv"), slurp(dir_full / "viscoelastic/tiles.csv"));
}

TEST(PlateLoad, BadInputWritesNothing) {
  const fs::path dir = freshDir("bad");
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  PlateLoadConfig cfg = tinyConfig();
  cfg.plate_mesh = "/nonexistent/plate.obj";
  EXPECT_THROW(runPlateLoad(cfg, opt), IoError);
  cfg = tinyConfig();
  cfg.r_min = 0.04;  // above r_max: radius range inverted
  try {
    runPlateLoad(cfg, opt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r_min"), std::string::npos) << e.what();
  }
  cfg = tinyConfig();
  cfg.plate_diameter = 0.2;  // the mesh is 0.3 m
  EXPECT_THROW(runPlateLoad(cfg, opt), InputError);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(PlateLoad, DinProtocolReadsEveryStepOfTheScheduleAndEvaluatesEv) {
  fs::path dir;
  const auto& info = sharedDinRun(&dir);
  const PlateLoadConfig cfg = tinyDinConfig();
  ASSERT_EQ(info.scenarios.size(), 1u);
  const auto& s = info.scenarios[0];
  ASSERT_TRUE(s.din);
  const DinResult& d = s.din_result;
  ASSERT_TRUE(d.complete) << d.failure;
  const auto steps = din18134::schedule(dinProtocol(cfg));
  ASSERT_EQ(d.readings.size(), 15u);
  for (size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(d.readings[k].cycle, steps[k].cycle) << k;
    EXPECT_EQ(d.readings[k].branch, steps[k].branch) << k;
    EXPECT_EQ(d.readings[k].sigma, steps[k].sigma) << k;
    // Read at the step whose force time is the end of the hold (within half a step).
    EXPECT_NEAR(d.readings[k].t, cfg.t_ref + steps[k].t_read, 0.5 * info.dt) << k;
  }
  EXPECT_EQ(d.readings[0].settlement, 0.0);  // zeroed at the preload
  // The run ends with the schedule, holding the last reloading step (the last sample of the time
  // series lies within one sample interval of the end).
  EXPECT_NEAR(d.readings.back().t, cfg.t_ref + 15 * 0.07, 0.5 * info.dt);
  EXPECT_GT(s.final_row.t, cfg.t_ref + 15 * 0.07 - cfg.sample_interval);
  EXPECT_NEAR(s.final_row.F, 2.5e5 * 5.0 / 6.0 * plateArea(cfg), 1e-9);
  EXPECT_NEAR(s.expected_tiles_force - s.final_row.F, 100.0 + 600.0, 60.0);  // plate and particles
  // As in every real test: the plate does not come back up (settlement left after unloading),
  // the loading moduli are positive, the reloading is stiffer than the first loading.
  EXPECT_GT(d.ev.permanent_settlement, 0.0);
  EXPECT_GT(d.ev.first.Ev, 0.0);
  EXPECT_GT(d.ev.reload.Ev, d.ev.first.Ev);
  EXPECT_DOUBLE_EQ(d.ev.ratio, d.ev.reload.Ev / d.ev.first.Ev);
  EXPECT_EQ(d.ev.first.points, 7);
  EXPECT_EQ(d.ev.reload.points, 6);
  // The files: 15 readings, ev.json, and the result in summary.json.
  std::ifstream csv(dir / "fixed/load_settlement.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "cycle,branch,sigma_Pa,settlement_m,t_s");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 15);
  const std::string ev = slurp(dir / "fixed/ev.json");
  for (const char* key : {"\"Ev1\"", "\"Ev2\"", "\"Ev2_Ev1\"", "\"first_loading\"", "\"reloading\"",
                          "\"protocol\": \"din18134\""})
    EXPECT_NE(ev.find(key), std::string::npos) << key;
  const std::string summary = slurp(dir / "fixed/summary.json");
  EXPECT_NE(summary.find("\"loading_protocol\": \"din18134\""), std::string::npos);
  EXPECT_NE(summary.find("\"Ev2_Ev1\""), std::string::npos);
}

TEST(PlateLoad, DinReadingsSurviveAStopAndResume) {
  fs::path dir_full;
  sharedDinRun(&dir_full);
  const fs::path dir = freshDir("din_resume");
  PlateLoadConfig cfg = tinyDinConfig();
  cfg.checkpoint_interval = 0.1;
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  opt.scenarios = {PlateScenario::Fixed};
  opt.stop_at = 1.2;  // mid first loading: 8 readings taken
  ASSERT_TRUE(runPlateLoad(cfg, opt).scenarios.at(0).stopped_early);
  EXPECT_FALSE(fs::exists(dir / "fixed/load_settlement.csv"));
  opt.stop_at = 0.0;
  opt.resume = true;
  ASSERT_FALSE(runPlateLoad(cfg, opt).scenarios.at(0).stopped_early);
  EXPECT_EQ(slurp(dir / "fixed/load_settlement.csv"),
            slurp(dir_full / "fixed/load_settlement.csv"));
  EXPECT_EQ(slurp(dir / "fixed/ev.json"), slurp(dir_full / "fixed/ev.json"));
}

TEST(PlateLoad, ScenariosSideBySideGiveTheSameBitsAsOneAfterTheOther) {
  // output.scenario_jobs = 2 runs the two scenarios on their own threads, 1 runs them in turn:
  // each world is independent of its thread count, so every output byte must agree.
  fs::path side_by_side;
  (void)sharedRun(&side_by_side);  // tinyConfig(): 2 threads, scenario_jobs 2
  const fs::path one_by_one = freshDir("one_by_one");
  PlateLoadConfig c = tinyConfig();
  c.scenario_jobs = 1;
  (void)runPlateLoad(c, quietOptions(one_by_one));
  for (const char* s : {"fixed", "viscoelastic"})
    for (const char* f : {"timeseries.csv", "particles.csv", "tiles.csv"}) {
      const std::string a = slurp(side_by_side / s / f), b = slurp(one_by_one / s / f);
      ASSERT_FALSE(a.empty()) << s << "/" << f;
      EXPECT_EQ(a, b) << s << "/" << f;
    }
}
