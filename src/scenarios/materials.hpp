#pragma once
/// Contact models between the materials of a granular scene (Hertz-Mindlin for every pair).
#include <vector>

#include "scenarios/plate_load/config.hpp"
#include "world/dem_world.hpp"

namespace subgrade::scenarios {

/// Material ids used by the scene builders.
enum SceneMaterial : world::MaterialId { kParticles = 0, kTiles = 1, kPlate = 2, kWalls = 3 };

rheology::HertzMaterial hertzMaterial(const MaterialConfig& m);

/// Sets Hertz-Mindlin between particles and every material (and none between the rigid bodies),
/// all with the same coefficient of restitution and rolling law; the walls get no rolling or
/// twisting moment when they are frictionless (a face that transmits no tangential force is not
/// given a rolling couple either).
void setGranularContactModels(world::DemWorld& w, const MaterialConfig& particles,
                              const MaterialConfig& tiles, const MaterialConfig& plate,
                              const MaterialConfig& walls, double restitution,
                              const rheology::RollingParams& rolling = {},
                              bool yade_face_radius = false);

/// Which parameters a plate-load scene's contacts use.
enum class GranularPhase {
  Deposition,  ///< t < t_plate: particles.deposition_friction, epsd2 with
               ///< deposition_rolling_friction
  Material     ///< t >= t_plate: the materials' own parameters and materials.rolling_model
};

/// The plate-load scene's contact models for a phase (walls always as configured).
void setPlateLoadContactModels(world::DemWorld& w, const PlateLoadConfig& c, GranularPhase phase);

/// Adds four fixed, frictionless vertical walls around [0, L] x [0, L], from z_bottom to z_top,
/// `thickness` thick outside the box. Returns their ids.
std::vector<BodyId> addSquareFunnel(world::DemWorld& w, double L, double z_bottom, double z_top,
                                    double thickness);

}  // namespace subgrade::scenarios
