#pragma once
/// The dynamic state of a DEM world, for checkpoints: what a world rebuilt from the same scene
/// needs to continue bitwise identically (positions, half-step velocities, last accelerations,
/// per-pair contact history of the touching pairs, persistent forces, blocked dofs).
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "rheology/contact_types.hpp"

namespace subgrade::world {

struct BodyState {
  std::uint8_t kind = 0;         ///< ShapeKind as a number (checked on restore)
  double radius = 0.0;           ///< sphere radius, 0 otherwise (checked on restore) [m]
  Vec3 position = Vec3::Zero();  ///< [m]
  Quat orientation = Quat::Identity();
  Vec3 velocity_half = Vec3::Zero();          ///< velocity at t - dt/2 [m/s]
  Vec3 acceleration = Vec3::Zero();           ///< of the last step [m/s^2]
  Vec3 angular_velocity_half = Vec3::Zero();  ///< [rad/s]
  Vec3 angular_acceleration = Vec3::Zero();   ///< [rad/s^2]
  Vec3 persistent_force = Vec3::Zero();       ///< [N]
  Vec3 dof_linear = Vec3::Ones();             ///< DofMask::linear
  Vec3 dof_angular = Vec3::Ones();            ///< DofMask::angular
};

struct PairState {
  BodyId a = kNoBody, b = kNoBody;
  rheology::ContactHistory history;
  /// Normal of the last force evaluation, a to b [-]: written to checkpoints for readers of the
  /// file; no contact law reads it back (the histories are rotated with the current normal).
  Vec3 normal = Vec3::Zero();
};

struct WorldState {
  double time = 0.0;  ///< [s]
  long steps = 0;
  bool started = false;  ///< the first half-kick has been done
  double dt = 0.0;       ///< [s]
  std::vector<BodyState> bodies;
  std::vector<PairState> pairs;  ///< pairs with a non-zero history, sorted by (a, b)
};

}  // namespace subgrade::world
