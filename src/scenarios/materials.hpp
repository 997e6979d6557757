#pragma once
/// Contact models between the materials of a granular scene (Hertz-Mindlin for every pair).
#include <vector>

#include "scenarios/plate_load_config.hpp"
#include "world/dem_world.hpp"

namespace subgrade::scenarios {

/// Material ids used by the scene builders.
enum SceneMaterial : world::MaterialId { kParticles = 0, kTiles = 1, kPlate = 2, kWalls = 3 };

rheology::HertzMaterial hertzMaterial(const MaterialConfig& m);

/// Sets Hertz-Mindlin between particles and every material (and none between the rigid bodies),
/// all with the same coefficient of restitution.
void setGranularContactModels(world::DemWorld& w, const MaterialConfig& particles, const MaterialConfig& tiles,
                              const MaterialConfig& plate, const MaterialConfig& walls, double restitution);

/// Adds four fixed, frictionless vertical walls around [0, L] x [0, L], from z_bottom to z_top,
/// `thickness` thick outside the box. Returns their ids.
std::vector<BodyId> addSquareFunnel(world::DemWorld& w, double L, double z_bottom, double z_top,
                                    double thickness);

}  // namespace subgrade::scenarios
