// Specimen preparation of the plate load test on the tiny preset: the deposition
// parameters act while the layer falls, the materials' own from t_plate on, and the reported
// layer statistics agree with an independent count from the geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/mesh_loader.hpp"
#include "scenarios/plate_load/plate_load.hpp"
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
