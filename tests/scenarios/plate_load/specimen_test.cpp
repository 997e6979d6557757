// Specimen preparation of the plate load test on the tiny preset: the deposition
// parameters act while the layer falls, the materials' own from t_plate on, and the reported
// layer statistics agree with an independent count from the geometry. Specimens as files: an
// exported specimen imports as the same state at rest, the checks of an imported packing, and
// its key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "io/mesh_loader.hpp"
#include "io/packing_file.hpp"
#include "scenarios/plate_load/checkpoint_files.hpp"
#include "scenarios/plate_load/output_folder.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "scenarios/plate_load/preflight.hpp"
#include "scenarios/plate_load/stepper.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace subgrade;
using namespace subgrade::scenarios;

using namespace subgrade::scenarios::testing;

namespace {

void stepTo(PlateLoadSimulation& sim, double t) {
  while (sim.time() < t - 0.5 * sim.dt()) {
    const world::StepReport r = sim.step();
    ASSERT_TRUE(r.ok()) << r.message;
  }
}

/// Largest |tangential force| / |normal force| and largest |moment| over the current contacts of
/// particles (the world's contact records carry the total force on b).
double maxTangentialRatio(const PlateLoadSimulation& sim) {
  double worst = 0.0;
  for (const world::ContactInfo& c : sim.world().contacts()) {
    const double fn = c.force.dot(c.normal);
    if (fn <= 0.0) continue;
    worst = std::max(worst, (c.force - fn * c.normal).norm() / fn);
  }
  return worst;
}

}  // namespace

TEST(Specimen, DepositionIsFrictionlessAndTheMaterialsFrictionStartsAtThePlate) {
  const PlateLoadConfig cfg = tinyConfig(1);
  ASSERT_EQ(cfg.deposition_friction, 0.0);  // the presets' preparation
  const TriangleMesh mesh = io::loadMesh(cfg.plate_mesh);
  PlateLoadSimulation sim(cfg, mesh);
  stepTo(sim, cfg.t_plate);
  ASSERT_GT(sim.world().activeContactCount(), sim.particleCount());  // a resting bed
  // No tangential force at all while depositing: a law that ignored the deposition friction
  // would show up to mu = 0.577 here.
  EXPECT_LT(maxTangentialRatio(sim), 1e-12);
  sim.placePlate();
  stepTo(sim, cfg.t_plate + 0.05);
  const double ratio = maxTangentialRatio(sim);
  EXPECT_GT(ratio, 0.05);                                   // friction is on
  EXPECT_LE(ratio, cfg.particles.friction * (1.0 + 1e-9));  // and Coulomb holds
}

TEST(Specimen, DepositionFrictionIsTheKeysValue) {
  PlateLoadConfig cfg = tinyConfig(1);
  cfg.deposition_friction = 0.2;
  cfg.t_plate = 0.2;  // contacts form by then; shorter run
  const TriangleMesh mesh = io::loadMesh(cfg.plate_mesh);
  PlateLoadSimulation sim(cfg, mesh);
  stepTo(sim, cfg.t_plate);
  const double ratio = maxTangentialRatio(sim);
  EXPECT_GT(ratio, 0.1);
  EXPECT_LE(ratio, 0.2 * (1.0 + 1e-9));
}

TEST(Specimen, LayerStatisticsMatchAnIndependentCountFromTheGeometry) {
  const PlateLoadConfig cfg = tinyConfig(1);
  const TriangleMesh mesh = io::loadMesh(cfg.plate_mesh);
  PlateLoadSimulation sim(cfg, mesh);
  stepTo(sim, cfg.t_plate);
  const LayerInfo layer = sim.measureLayer();
  // Count contacts from the positions of the last force evaluation: particle pairs closer than
  // the sum of their radii, particles below the tile tops (z = 0) or across a wall.
  const world::DemWorld& w = sim.world();
  std::vector<int> ids;
  for (int i = 0; i < w.bodyCount(); ++i)
    if (w.kind(i) == world::ShapeKind::Sphere) ids.push_back(i);
  ASSERT_EQ(static_cast<int>(ids.size()), sim.particleCount());
  long ends = 0;
  double volume = 0.0;
  for (size_t k = 0; k < ids.size(); ++k) {
    const Vec3 x = w.positionAtForces(ids[k]);
    const double r = w.radius(ids[k]);
    volume += 4.0 / 3.0 * std::acos(-1.0) * r * r * r;
    for (size_t l = k + 1; l < ids.size(); ++l)
      if ((w.positionAtForces(ids[l]) - x).norm() < r + w.radius(ids[l])) ends += 2;
    ends += x.z() < r ? 1 : 0;  // on the tiles
    ends += (x.x() < r) + (x.x() > cfg.box_size - r) + (x.y() < r) + (x.y() > cfg.box_size - r);
  }
  // A sphere over a tile edge touches two (or four) tiles: the geometric count above counts one,
  // so the world's count may exceed it by the tiles' edge contacts, never fall below it.
  const double independent = static_cast<double>(ends) / sim.particleCount();
  EXPECT_GE(layer.coordination, independent - 1e-12);
  EXPECT_LT(layer.coordination, independent + 0.5);
  EXPECT_GT(layer.coordination,
            2.0);  // a bed, not a gas (tiny's thin layer: ~2.8, half of it surface)
  // Porosity: 1 - V / (L^2 H) with the reported thickness.
  EXPECT_NEAR(layer.porosity, 1.0 - volume / (cfg.box_size * cfg.box_size * layer.thickness),
              1e-12);
  EXPECT_GT(layer.porosity,
            0.3);  // no packing of spheres is denser than 0.26; a bed with walls ~0.36-0.45
  EXPECT_LT(layer.porosity, 0.5);
}

namespace {

/// Steps to step index n (the driver's grid: stepIndex of a time).
void stepToIndex(PlateLoadSimulation& sim, long n) {
  while (sim.world().stepCount() < n) {
    const world::StepReport r = sim.step();
    ASSERT_TRUE(r.ok()) << r.message;
  }
}

/// The same bits: == would also let -0.0 equal 0.0.
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(Specimen, AnExportedSpecimenImportsAsTheSameStateAtRest) {
  PlateLoadConfig cfg = tinyConfig(1);
  cfg.t_ref = cfg.t_plate + 0.05;  // short times: a little plate settling, then the loading
  const TriangleMesh mesh = io::loadMesh(cfg.plate_mesh);
  PlateLoadSimulation deposited(cfg, mesh);
  const long plate_step = stepIndex(cfg.t_plate, deposited.dt());
  stepToIndex(deposited, plate_step);
  const io::Checkpoint state = deposited.capture("settling", "test");

  // B: exported to a packing file and imported (particles.packing).
  const fs::path dir = freshDir("specimen_round_trip");
  fs::create_directories(dir);
  const fs::path file = dir / "specimen.txt";
  io::writePackingFile(file, deposited.particleSpheres());
  PlateLoadConfig cfg_b = cfg;
  cfg_b.packing = file.string();
  PlateLoadSimulation b(cfg_b, mesh);
  ASSERT_EQ(b.particleCount(), deposited.particleCount());
  b.placeAtRest(plate_step);

  // A: the same state in memory, velocities, orientations and contact histories zeroed, in B's
  // scene: an import builds the funnel's walls up from the layer's top, a deposition from the
  // loose packing's, and walls of another height change the candidate pairs and so the order of
  // the force sums (results bitwise equal only for the same candidates).
  PlateLoadSimulation a(cfg_b, mesh);
  io::Checkpoint rest = state;
  rest.world = atRest(state.world);
  const world::WorldState scene = a.world().captureState();
  for (size_t i = 0; i < rest.world.bodies.size(); ++i)
    if (a.world().kind(static_cast<BodyId>(i)) != world::ShapeKind::Sphere)
      rest.world.bodies[i].position = scene.bodies[i].position;
  a.restore(rest);
  ASSERT_EQ(a.time(), deposited.time());
  ASSERT_EQ(b.time(), a.time());  // as if B had stepped to t_plate
  ASSERT_EQ(b.world().stepCount(), a.world().stepCount());

  // Both through the normal path from t_plate: the plate, its settling, the loading.
  const long ref_step = stepIndex(cfg.t_ref, a.dt());
  const long end_step = ref_step + stepIndex(0.1, a.dt());  // a third of the ramp
  for (PlateLoadSimulation* sim : {&a, &b}) {
    sim->placePlate();
    stepToIndex(*sim, ref_step);
    sim->beginScenario(PlateScenario::Viscoelastic);
    stepToIndex(*sim, end_step);
  }
  ASSERT_GT(a.sample().F, 1000.0);  // well into the loading
  const world::DemWorld &wa = a.world(), &wb = b.world();
  ASSERT_EQ(wa.bodyCount(), wb.bodyCount());
  int differing = 0;
  for (int i = 0; i < wa.bodyCount(); ++i)
    for (int k = 0; k < 3; ++k) differing += sameBits(wa.position(i)[k], wb.position(i)[k]) ? 0 : 1;
  EXPECT_EQ(differing, 0);
  const std::vector<double> fa = a.tileForces(), fb = b.tileForces();
  ASSERT_EQ(fa.size(), fb.size());
  int tiles_differing = 0;
  for (size_t k = 0; k < fa.size(); ++k) tiles_differing += sameBits(fa[k], fb[k]) ? 0 : 1;
  EXPECT_EQ(tiles_differing, 0);
  // And the loading did move the layer: a test of equal states, not of a frozen one.
  EXPECT_GT(a.sample().plate_settlement, 1e-4);
  fs::remove_all(dir);
}

namespace {

/// A packing file as packingProblems sees one: the spheres on lines 1, 2, ...
io::PackingFile packing(std::vector<Sphere> spheres) {
  io::PackingFile p;
  p.spheres = std::move(spheres);
  for (size_t i = 0; i < p.spheres.size(); ++i) p.lines.push_back(i + 1);
  return p;
}

}  // namespace

TEST(Specimen, PackingProblemsNameEachKindWithTheLineAndAtMostFiveOfOne) {
  const PlateLoadConfig cfg = tinyConfig(1);  // box 0.5 m, r in [0.02, 0.03] m
  const double r = 0.025;
  // Fine: a sphere resting on the tiles against a wall.
  EXPECT_TRUE(packingProblems(packing({{Vec3(r, 0.2, r), r}}), cfg, "f").empty());
  const auto one = [&](const Sphere& s) { return packingProblems(packing({s}), cfg, "f"); };
  const auto beyond = one({Vec3(0.5, 0.2, 0.1), r});
  ASSERT_EQ(beyond.size(), 1u);
  EXPECT_NE(beyond[0].find("'f' line 1"), std::string::npos) << beyond[0];
  EXPECT_NE(beyond[0].find("beyond the walls in x"), std::string::npos) << beyond[0];
  const auto below = one({Vec3(0.2, 0.2, 0.01), r});
  ASSERT_EQ(below.size(), 1u);
  EXPECT_NE(below[0].find("below the tiles' top"), std::string::npos) << below[0];
  const auto big = one({Vec3(0.2, 0.2, 0.1), 0.031});
  ASSERT_EQ(big.size(), 1u);
  EXPECT_NE(big[0].find("particles.r_min, particles.r_max"), std::string::npos) << big[0];
  // Seven spheres beyond the walls in y: five lines and a count.
  std::vector<Sphere> many;
  for (int k = 0; k < 7; ++k) many.push_back({Vec3(0.1 + 0.06 * k, -0.1, 0.1), r});
  const auto seven = packingProblems(packing(many), cfg, "f");
  ASSERT_EQ(seven.size(), 6u);
  EXPECT_NE(seven[5].find("and 2 more"), std::string::npos) << seven[5];
}

TEST(Specimen, PackingOverlapsOnTheGridAgreeWithEveryPair) {
  const PlateLoadConfig cfg = tinyConfig(1);
  // A random cloud dense enough for overlaps of every size; every pair counted by brute force.
  std::vector<Sphere> s;
  std::uint64_t x = 12345;
  auto uniform = [&x] {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(x >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 300; ++k)
    s.push_back({Vec3(0.03 + 0.44 * uniform(), 0.03 + 0.44 * uniform(), 0.03 + 0.3 * uniform()),
                 0.02 + 0.01 * uniform()});
  int expected = 0;
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t j = i + 1; j < s.size(); ++j) {
      const double d = s[i].radius + s[j].radius - (s[i].center - s[j].center).norm();
      expected += d > 0.2 * std::min(s[i].radius, s[j].radius) ? 1 : 0;
    }
  ASSERT_GT(expected, 5);
  const auto pr = packingProblems(packing(s), cfg, "f");
  ASSERT_EQ(pr.size(), 6u);  // five named pairs and the count of the rest
  EXPECT_NE(pr.back().find("and " + std::to_string(expected - 5) + " more overlapping pairs"),
            std::string::npos)
      << pr.back();
}

TEST(Specimen, AnImportedSpecimensKeyIsItsSpheresAndTimeStepNotItsPathOrSeed) {
  const fs::path dir = freshDir("specimen_key");
  fs::create_directories(dir);
  const std::vector<Sphere> s = {{Vec3(0.1, 0.1, 0.03), 0.025}, {Vec3(0.2, 0.2, 0.03), 0.021}};
  io::writePackingFile(dir / "a.txt", s);
  io::writePackingFile(dir / "b.txt", s, {"another header"});
  PlateLoadConfig a = tinyConfig(1), b = a;
  a.packing = (dir / "a.txt").string();
  b.packing = (dir / "b.txt").string();
  b.seed = 7;  // deposition keys do not matter for an imported specimen
  b.layer_thickness = 0.3;
  b.F_max = 1000.0;  // nor the loading
  EXPECT_EQ(specimenFingerprint(a), specimenFingerprint(b));
  b.dt_fraction = 0.1;  // the plate settles at the run's step
  EXPECT_NE(specimenFingerprint(a), specimenFingerprint(b));
  PlateLoadConfig c = a;
  io::writePackingFile(dir / "c.txt", {s[0], {Vec3(0.2, 0.2, 0.03), 0.022}});
  c.packing = (dir / "c.txt").string();
  EXPECT_NE(specimenFingerprint(a), specimenFingerprint(c));
  // A deposited specimen keeps the key it had before particles.packing existed.
  EXPECT_EQ(specimenFingerprint(tinyConfig(1)),
            configFingerprint(withSectionsReset(tinyConfig(1), kNotSpecimen)));
  fs::remove_all(dir);
}
