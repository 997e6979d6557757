#pragma once
/// The strike-off of a specimen's top under the plate (particles.strike_off): as a site engineer
/// levels the test spot before a plate load test, every particle whose centre lies above the
/// plane z_cut = (mean top surface) - strike_off within the plate's footprint plus a margin is
/// removed before the plate is placed. Applied to an imported specimen (particles.packing), whose
/// spheres are filtered before the scene is built, so that every simulation of the run (settling,
/// a reused specimen, each scenario) builds the same struck layer.
#include <vector>

#include "core/sphere.hpp"
#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios {

/// What a strike-off removed, and the layer it left.
struct StrikeOff {
  std::vector<Sphere> kept;       ///< the remaining spheres, in their input order [m]
  int removed = 0;                ///< particles removed [-]
  double surface = 0.0;           ///< mean top surface before, as measureLayer computes it [m]
  double z_cut = 0.0;             ///< surface - strike_off: centres above it were removed [m]
  double footprint_radius = 0.0;  ///< plate radius + 2 r_max around the box's centre axis [m]
};

/// The mean top surface of a layer on the tiles (top faces at z = 0) in a box of side box_size:
/// the highest sphere top in each square cell of side 2 r_max, averaged over the occupied cells,
/// as PlateLoadSimulation::measureLayer computes the layer thickness [m].
double meanTopSurface(const std::vector<Sphere>& spheres, double box_size, double r_max);

/// Removes every sphere whose centre lies above meanTopSurface - strike_off and within
/// footprint_radius of the box's vertical centre axis (horizontal distance). strike_off <= 0:
/// nothing removed.
StrikeOff strikeOff(const std::vector<Sphere>& spheres, double box_size, double r_max,
                    double footprint_radius, double strike_off);

/// The strike-off a configuration asks for: particles.strike_off over the plate's footprint,
/// plate.diameter / 2 + 2 particles.r_max.
StrikeOff strikeOff(const std::vector<Sphere>& spheres, const PlateLoadConfig& cfg);

}  // namespace subgrade::scenarios
