#pragma once
/// A sphere as plain data, and its volume.
#include <numbers>

#include "core/types.hpp"

namespace subgrade {

/// A sphere: centre [m] and radius [m].
struct Sphere {
  Vec3 center = Vec3::Zero();  ///< centre [m]
  double radius = 0.0;         ///< radius [m]
};

/// Volume of a sphere of radius r [m^3].
inline double sphereVolume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

}  // namespace subgrade
