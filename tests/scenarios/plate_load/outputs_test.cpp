// On the tiny preset: results of another configuration are never overwritten, the settled
// specimen is reused when only what acts after t_ref changes, the time step is checked before a
// run, and the ParaView series reads back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/mesh_loader.hpp"
#include "io/vtk_xml.hpp"
#include "scenarios/materials.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace subgrade;
using namespace subgrade::scenarios;

using namespace subgrade::scenarios::testing;

namespace {

/// Every file under dir with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

/// Settles the tiny specimen and runs a few steps of one scenario (stops with a checkpoint).
PlateLoadRunInfo shortRun(const PlateLoadConfig& cfg, const fs::path& dir,
                          PlateScenario s = PlateScenario::Fixed, const fs::path& specimen = {},
                          bool force = false) {
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  opt.scenarios = {s};
  opt.stop_at = cfg.t_ref + 0.01;
  opt.specimen = specimen;
  opt.force = force;
  return runPlateLoad(cfg, opt);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 1u) << e.what();  // one line
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(PlateLoadFolder, AnotherConfigurationIsRefusedAndTheEarlierResultsStayByteIdentical) {
  const fs::path dir = freshDir("refuse");
  const PlateLoadConfig cfg = tinyConfig();
  shortRun(cfg, dir);
  const auto before = snapshot(dir);
  ASSERT_TRUE(before.count("config.toml") && before.count("settled.ckpt") &&
              before.count("fixed/checkpoint.ckpt"));

  PlateLoadConfig other = cfg;
  other.F_max = 10000.0;  // the example
  const std::string m = messageOf([&] { shortRun(other, dir); });
  EXPECT_TRUE(has(m, dir.string())) << m;
  EXPECT_TRUE(has(m, "loading.F_max = 17715.0 there, 10000.0 here")) << m;
  EXPECT_TRUE(has(m, "--out") && has(m, "--force")) << m;
  // --resume into it: refused the same way.
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  opt.resume = true;
  const std::string r = messageOf([&] { runPlateLoad(other, opt); });
  EXPECT_TRUE(has(r, "loading.F_max")) << r;
  EXPECT_EQ(snapshot(dir), before);  // byte-identical, nothing added

  // Without config.toml, a settled.ckpt of another specimen is not replaced either.
  fs::remove(dir / "config.toml");
  PlateLoadConfig radius = cfg;
  radius.r_max = 0.031;
  const std::string s = messageOf([&] { shortRun(radius, dir); });
  EXPECT_TRUE(has(s, "settled.ckpt holds another specimen") && has(s, "--force")) << s;
  PlateLoadConfig same_again = cfg;  // the same specimen: reused
  EXPECT_EQ(shortRun(same_again, dir).specimen_from, dir / "settled.ckpt");

  // The same configuration with other outputs (not part of the trajectory) is accepted.
  PlateLoadConfig same = cfg;
  same.sample_interval = 0.02;
  same.threads = 1;
  EXPECT_EQ(shortRun(same, dir).specimen_from, dir / "settled.ckpt");  // and reuses its specimen
}

TEST(PlateLoadSpecimen, KeyIgnoresLoadingFoundationAndOutputsOnly) {
  const PlateLoadConfig c = tinyConfig();
  const std::string key = specimenFingerprint(c);
  auto changed = [&](auto&& edit) {
    PlateLoadConfig t = c;
    edit(t);
    return specimenFingerprint(t) != key;
  };
  EXPECT_FALSE(changed([](auto& t) { t.F_max = 1000; }));
  EXPECT_FALSE(changed([](auto& t) { t.ramp_time = 0.1; }));
  EXPECT_FALSE(changed([](auto& t) { t.t_end = 9.0; }));
  EXPECT_FALSE(changed([](auto& t) { t.k1 = 1.0; }));
  EXPECT_FALSE(changed([](auto& t) { t.cb2 = 3e7; }));
  EXPECT_FALSE(changed([](auto& t) { t.vtk_interval = 0.0; }));
  EXPECT_FALSE(changed([](auto& t) { t.threads = 1; }));
  EXPECT_TRUE(changed([](auto& t) { t.r_max = 0.031; }));
  EXPECT_TRUE(changed([](auto& t) { t.seed = 2; }));
  EXPECT_TRUE(changed([](auto& t) { t.particles.friction = 0.3; }));
  EXPECT_TRUE(changed([](auto& t) { t.plate_mass = 12.0; }));
  EXPECT_TRUE(changed([](auto& t) { t.plate_dofs = PlateDofs::Free; }));
  EXPECT_TRUE(changed([](auto& t) { t.t_ref = 0.7; }));
  EXPECT_TRUE(changed([](auto& t) { t.dt_fraction = 0.2; }));
  EXPECT_TRUE(changed([](auto& t) { t.gravity = 9.81; }));
}

TEST(PlateLoadSpecimen, ChangingTheFoundationOrFmaxReusesTheSettledStateAndARadiusDoesNot) {
  const fs::path a = freshDir("specimen_a"), b = freshDir("specimen_b"), c = freshDir("specimen_c");
  const PlateLoadConfig cfg = tinyConfig();
  const auto first = shortRun(cfg, a);
  EXPECT_TRUE(first.specimen_from.empty());  // settled here
  EXPECT_GT(first.settle_wall_seconds, 0.0);

  // Another folder, another load and foundation, the specimen of a: reused and copied.
  PlateLoadConfig load = cfg;
  load.F_max = 10000.0;
  load.k1 = 20000.0;
  const auto reused = shortRun(load, b, PlateScenario::Viscoelastic, a / "settled.ckpt");
  EXPECT_EQ(reused.specimen_from, a / "settled.ckpt");
  EXPECT_EQ(reused.settle_wall_seconds, 0.0);
  EXPECT_EQ(reused.layer.thickness, first.layer.thickness);  // stored with the specimen
  EXPECT_EQ(slurp(b / "settled.ckpt"), slurp(a / "settled.ckpt"));

  // The same folder, another foundation (replacing a's results): its settled.ckpt is reused.
  PlateLoadConfig soft = cfg;
  soft.c2 = 5000.0;
  const auto same_folder = shortRun(soft, a, PlateScenario::Viscoelastic, {}, true);
  EXPECT_EQ(same_folder.specimen_from, a / "settled.ckpt");

  // Another radius: --specimen is refused (naming the key), nothing written ...
  PlateLoadConfig radius = cfg;
  radius.r_max = 0.031;
  const std::string m =
      messageOf([&] { shortRun(radius, c, PlateScenario::Fixed, a / "settled.ckpt"); });
  EXPECT_TRUE(has(m, "particles.r_max = 0.03 there, 0.031 here")) << m;
  EXPECT_FALSE(fs::exists(c));
  // ... and in the same folder the specimen is settled anew.
  const std::string old_specimen = slurp(a / "settled.ckpt");
  const auto resettled = shortRun(radius, a, PlateScenario::Fixed, {}, true);
  EXPECT_TRUE(resettled.specimen_from.empty());
  EXPECT_NE(slurp(a / "settled.ckpt"), old_specimen);
}

TEST(PlateLoadTimeStep, StepsAboveTheCriticalOnesAreRefusedBeforeAnythingIsWritten) {
  PlateLoadConfig c = tinyConfig();
  EXPECT_TRUE(timeStepProblems(c, true).empty());  // the default: 0.15 of the Rayleigh step
  c.dt = 1e-2;  // the example: 56.7 Rayleigh steps (r_min = 0.02 m, as in quick)
  auto p = timeStepProblems(c, true);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(has(p[0], "time.dt [s] = 0.01") && has(p[0], "Rayleigh time step 0.0001763 s") &&
              has(p[0], "56.72 times") && has(p[0], "time.dt_fraction = 0.15"))
      << p[0];
  // Below the Rayleigh step but above one particle-plate contact at the 20 % overlap limit
  // (0.323 of the Rayleigh step for these materials: the particle's rotation row, tangential and
  // rolling springs, is the stiffest).
  c.dt = 0.0;
  c.dt_fraction = 0.6;
  p = timeStepProblems(c, false);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(has(p[0], "time.dt_fraction [-] = 0.6") && has(p[0], "particle-plate contact"))
      << p[0];
  c.dt_fraction = 0.3;
  EXPECT_TRUE(timeStepProblems(c, false).empty());
  // A rigid Maxwell spring leaves the Kelvin-Voigt dashpot as c2/dt = 2.8e8 N/m on a 0.083 kg
  // tile: critical 3.4e-5 s < dt. Only a run with the viscoelastic scenario is concerned.
  c = tinyConfig();
  c.k1 = kInf;
  EXPECT_TRUE(timeStepProblems(c, false).empty());
  p = timeStepProblems(c, true);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(has(p[0], "Burgers support")) << p[0];

  // The same limit as the health check's: released at t = 0 (no contact yet), the first checked
  // step stops with the critical step of a tile on its support.
  {
    const TriangleMesh mesh = io::loadMesh(c.plate_mesh);
    PlateLoadSimulation sim(c, mesh);
    sim.beginScenario(PlateScenario::Viscoelastic);
    const world::StepReport r = sim.step();
    ASSERT_EQ(r.status, world::StepReport::Status::TimeStepTooLarge) << r.message;
    EXPECT_TRUE(has(
        p[0], "critical time step " +
                  [&] {
                    char b[32];
                    std::snprintf(b, sizeof b, "%.4g", r.value);
                    return std::string(b);
                  }() +
                  " s of a tile"))
        << p[0] << " vs " << r.message;
  }

  // The contact estimate is the health check's too: with soft tiles, plate and walls the stiffest
  // contact is particle-particle; two r_min spheres at 19.9 % overlap (just inside the overlap
  // limit) at a dt just above the estimate stop at the first checked step with the same limit
  // (scaled by (0.2 / 0.199)^(1/4): Hertz stiffness grows as sqrt(overlap)).
  {
    c = tinyConfig();
    for (MaterialConfig* m : {&c.tiles, &c.plate_material, &c.walls}) m->young = 1e6;
    c.dt_fraction = 0.6;
    const auto q = timeStepProblems(c, false);
    ASSERT_EQ(q.size(), 1u);
    const auto at = q[0].find("critical time step ");
    ASSERT_TRUE(at != std::string::npos && has(q[0], "particle-particle contact")) << q[0];
    const double estimate = std::stod(q[0].substr(at + 19));
    world::WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.dt = 1.01 * estimate;
    ws.verlet_distance = 0.005;
    world::DemWorld w(ws);
    setGranularContactModels(w, c.particles, c.tiles, c.plate_material, c.walls, c.restitution,
                             rollingParams(c));
    world::SphereDef d;
    d.radius = c.r_min;
    d.density = c.particles.density;
    d.material = kParticles;
    w.addSphere(d);
    d.position = Vec3(2.0 * c.r_min - 0.199 * c.r_min, 0, 0);
    w.addSphere(d);
    const world::StepReport r = w.step();
    ASSERT_EQ(r.status, world::StepReport::Status::TimeStepTooLarge) << r.message;
    EXPECT_NEAR(r.value * std::pow(0.199 / 0.2, 0.25), estimate,
                1e-3 * estimate);  // 4 digits in the message
  }

  const fs::path dir = freshDir("dt");
  c = tinyConfig();
  c.dt = 1e-2;
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  EXPECT_THROW(runPlateLoad(c, opt), InputError);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(PlateLoadSeries, ReadsBackWithCountsArraysAndTimesAndEndsInTheFinalState) {
  const fs::path dir = freshDir("series");
  PlateLoadConfig cfg = tinyConfig();
  cfg.vtk_interval = 0.1;
  PlateLoadRunOptions opt;
  opt.out_dir = dir;
  opt.progress = nullptr;
  opt.scenarios = {PlateScenario::Viscoelastic};
  const auto info = runPlateLoad(cfg, opt);
  const int n = info.layer.particles;
  ASSERT_GT(n, 300);
  const double dt = info.dt;
  const long every = std::lround(cfg.vtk_interval / dt);

  // Settling: frames at k * every steps from t = 0 up to t_ref (exclusive), zero displacement.
  const auto settling = io::readPvd(dir / "settling/particles.pvd");
  const long settle_steps = std::lround(cfg.t_ref / dt);
  ASSERT_EQ(settling.size(), static_cast<size_t>((settle_steps - 1) / every + 1));
  for (size_t k = 0; k < settling.size(); ++k) {
    EXPECT_NEAR(settling[k].time, static_cast<double>(k * every) * dt, 1e-9) << k;
    const auto f = io::readVtkXml(dir / "settling" / settling[k].file);
    EXPECT_EQ(f.points, n);
    EXPECT_EQ(f.cells, n);
    EXPECT_EQ(f.time, settling[k].time);
    EXPECT_EQ(f.arrays.at("PointData/radius").values.size(), static_cast<size_t>(n));
    EXPECT_EQ(f.arrays.at("PointData/velocity").components, 3);
    for (double u : f.arrays.at("PointData/displacement").values)
      ASSERT_EQ(u, 0.0);  // before t_ref
    for (double r : f.arrays.at("PointData/radius").values)
      ASSERT_TRUE(r >= 0.02f && r <= 0.03f) << r;
    const auto& ids = f.arrays.at("PointData/id").values;
    EXPECT_EQ(std::set<double>(ids.begin(), ids.end()).size(), static_cast<size_t>(n));  // unique
  }
  // The plate and tile series have every frame; the plate has no points before t_plate.
  const auto plate = io::readPvd(dir / "settling/plate.pvd");
  ASSERT_EQ(plate.size(), settling.size());
  const long plate_step = std::lround(cfg.t_plate / dt);
  for (size_t k = 0; k < plate.size(); ++k) {
    EXPECT_EQ(plate[k].time, settling[k].time);
    const auto f = io::readVtkXml(dir / "settling" / plate[k].file);
    EXPECT_EQ(f.points == 0, static_cast<long>(k) * every < plate_step) << k;
    if (f.points > 0) {
      EXPECT_GT(f.arrays.at("Polys/offsets").values.size(), 20u);  // the 20-edge prism
    }
  }
  EXPECT_EQ(io::readPvd(dir / "settling/tiles.pvd").size(), settling.size());

  // The scenario: from t_ref to t_end, the last frame being the final state of particles.csv.
  const auto scen = io::readPvd(dir / "viscoelastic/particles.pvd");
  const long steps = std::lround((cfg.t_end - cfg.t_ref) / dt);
  ASSERT_EQ(scen.size(), static_cast<size_t>(steps / every + 1 + (steps % every ? 1 : 0)));
  EXPECT_NEAR(scen.front().time, cfg.t_ref, dt);
  EXPECT_NEAR(scen.back().time, cfg.t_end, dt);
  for (size_t k = 1; k < scen.size(); ++k) EXPECT_GT(scen[k].time, scen[k - 1].time);
  const auto last = io::readVtkXml(dir / "viscoelastic" / scen.back().file);
  std::ifstream csv(dir / "viscoelastic/particles.csv");
  std::string line;
  std::getline(csv, line);
  const auto& pts = last.arrays.at("Points/Points").values;
  const auto& disp = last.arrays.at("PointData/displacement").values;
  const auto& ids = last.arrays.at("PointData/id").values;
  int row = 0;
  double max_disp = 0.0;
  while (std::getline(csv, line)) {
    int id;
    double x, y, z, r, ux, uy, uz;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &id, &x, &y, &z, &r, &ux,
                          &uy, &uz),
              8);
    ASSERT_LT(row, n);
    EXPECT_EQ(ids[row], id);
    // Float32 in the frame (6e-8 relative), 9 digits for positions in the CSV.
    EXPECT_NEAR(pts[3 * row + 2], z, 1e-7 * std::abs(z) + 1e-9);
    EXPECT_NEAR(disp[3 * row + 2], uz, 5e-6 * std::abs(uz) + 1e-9);  // the CSV has 6 digits here
    max_disp = std::max(max_disp, std::abs(uz));
    ++row;
  }
  EXPECT_EQ(row, n);
  EXPECT_GT(max_disp, 1e-3);  // the layer did deform under the plate
  const auto tiles = io::readVtkXml(dir / "viscoelastic" /
                                    io::readPvd(dir / "viscoelastic/tiles.pvd").back().file);
  EXPECT_EQ(tiles.cells, cfg.tiles_nx * cfg.tiles_ny);
  EXPECT_EQ(tiles.points, 8 * tiles.cells);
  // The same final state as tiles.csv, tile by tile (Float32 against 9 digits).
  std::ifstream tcsv(dir / "viscoelastic/tiles.csv");
  std::getline(tcsv, line);
  const auto& fz = tiles.arrays.at("CellData/Fz").values;
  const auto& tuz = tiles.arrays.at("CellData/uz").values;
  size_t k = 0;
  double settlement_max = 0.0;
  while (std::getline(tcsv, line)) {
    int i, j;
    double x, y, f, u;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%lf,%lf", &i, &j, &x, &y, &f, &u), 6);
    ASSERT_LT(k, fz.size());
    EXPECT_NEAR(fz[k], f, 1e-6 * std::abs(f) + 1e-6);
    EXPECT_NEAR(tuz[k], -u, 1e-6 * std::abs(u) + 1e-12);  // the CSV's settlement is positive down
    settlement_max = std::max(settlement_max, u);
    ++k;
  }
  EXPECT_EQ(k, fz.size());
  EXPECT_GT(settlement_max, 1e-3);  // the foundation gave way under the plate
  // The legacy files of the final state carry every array of the frames (the header lines of
  // their arrays: "SCALARS NAME TYPE 1" or "VECTORS NAME double").
  auto legacyArrays = [](const fs::path& vtk) {
    std::ifstream in(vtk, std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::set<std::string> names;
    for (const char* kind : {"\nSCALARS ", "\nVECTORS "}) {
      for (std::size_t at = all.find(kind); at != std::string::npos; at = all.find(kind, at + 1)) {
        const std::size_t from = at + std::strlen(kind);
        names.insert(all.substr(from, all.find(' ', from) - from));
      }
    }
    return names;
  };
  const auto vtk_particles = legacyArrays(dir / "viscoelastic/particles.vtk");
  for (const auto& [name, array] : last.arrays) {
    if (name.rfind("PointData/", 0) == 0) {
      EXPECT_TRUE(vtk_particles.count(name.substr(10))) << name << " missing in particles.vtk";
    }
  }
  EXPECT_TRUE(vtk_particles.count("id"));
  const auto vtk_tiles = legacyArrays(dir / "viscoelastic/tiles.vtk");
  for (const auto& [name, array] : tiles.arrays) {
    if (name.rfind("CellData/", 0) == 0) {
      EXPECT_TRUE(vtk_tiles.count(name.substr(9))) << name << " missing in tiles.vtk";
    }
  }
}

TEST(PlateLoadSeries, AKilledRunLeavesAReadableSeriesAndResumingContinuesItIdentically) {
  const fs::path full = freshDir("series_full"), dir = freshDir("series_killed");
  PlateLoadConfig cfg = tinyConfig();
  cfg.checkpoint_interval = 0.05;
  PlateLoadRunOptions opt;
  opt.progress = nullptr;
  opt.scenarios = {PlateScenario::Viscoelastic};
  opt.out_dir = full;
  const auto whole = runPlateLoad(cfg, opt);

  // A run "killed" at 0.83 s whose last checkpoint is that of 0.80 s: stopped at 0.80, its
  // checkpoint kept, continued to 0.83 (frames written after the checkpoint), the checkpoint put
  // back.
  opt.out_dir = dir;
  opt.stop_at = 0.80;
  runPlateLoad(cfg, opt);
  const fs::path ck = dir / "viscoelastic/checkpoint.ckpt",
                 rows = dir / "viscoelastic/checkpoint_timeseries.csv";
  const std::string ck_080 = slurp(ck), rows_080 = slurp(rows);
  opt.resume = true;
  opt.stop_at = 0.83;
  runPlateLoad(cfg, opt);
  std::ofstream(ck, std::ios::binary | std::ios::trunc) << ck_080;
  std::ofstream(rows, std::ios::binary | std::ios::trunc) << rows_080;

  // What the killed run left: a series readable to its last frame (past the checkpoint).
  const auto left = io::readPvd(dir / "viscoelastic/particles.pvd");
  ASSERT_FALSE(left.empty());
  EXPECT_GT(left.back().time, 0.80);
  EXPECT_LT(left.back().time, 0.83);
  for (const auto& e : left)
    EXPECT_EQ(io::readVtkXml(dir / "viscoelastic" / e.file).points, whole.layer.particles);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".partial");

  // Resumed from 0.80 s: the frames after it are written again, the series equals the whole run's.
  cfg.threads = 1;
  opt.stop_at = 0.0;
  runPlateLoad(cfg, opt);
  for (const char* pvd : {"particles.pvd", "tiles.pvd", "plate.pvd"}) {
    EXPECT_EQ(slurp(dir / "viscoelastic" / pvd), slurp(full / "viscoelastic" / pvd)) << pvd;
    for (const auto& e : io::readPvd(full / "viscoelastic" / pvd))
      ASSERT_EQ(slurp(dir / "viscoelastic" / e.file), slurp(full / "viscoelastic" / e.file))
          << e.file;
  }
}
