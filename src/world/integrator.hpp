#pragma once
/// Velocity Verlet (kick-drift) over the bodies, with blocked degrees of freedom, and the checks
/// that ride on the same pass: finiteness and the half-skin motion since the last rebuild.
#include "world/body_store.hpp"

namespace subgrade::world {

/// What the integration pass found.
struct IntegrationFlags {
  bool nonfinite = false;      ///< some position or velocity is not finite
  bool skin_exceeded = false;  ///< some body moved half a skin since the last rebuild
};

/// One step dt [s] of every body from its total force and contact torque; first: the first step
/// (a half kick). half_skin [m]: the motion since the rebuild poses that needs a rebuild.
IntegrationFlags integrate(BodyStore& bodies, double dt, bool first, double half_skin, int threads,
                           int parallel_threshold);

/// True if the body's position and velocities are finite.
bool isFiniteBody(const BodyStore& bodies, BodyId i);

}  // namespace subgrade::world
