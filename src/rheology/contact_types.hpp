#pragma once
/// The engine-neutral contact record shared by the world and the contact laws (pure functions).
#include <cmath>

#include "core/types.hpp"

namespace subgrade::rheology {

/// Geometry and kinematics of one contact at the current step, world frame.
struct ContactKinematics {
  Vec3 normal = Vec3::UnitZ();       ///< unit normal from body a towards body b [-]
  double overlap = 0.0;              ///< normal overlap delta, > 0 in contact [m]
  Vec3 rel_velocity = Vec3::Zero();  ///< velocity of b minus that of a at the contact point [m/s]
  Vec3 rel_angular_velocity = Vec3::Zero();  ///< omega_b - omega_a [rad/s]
  double dt = 0.0;                           ///< time step [s]
};

/// Per-pair history carried across steps; the world resets it to {} when the pair separates.
struct ContactHistory {
  Vec3 tangential_force = Vec3::Zero();  ///< elastic tangential force on b [N]
  Vec3 rolling_moment = Vec3::Zero();    ///< elastic rolling moment on b [N m]
  double twisting_moment = 0.0;          ///< elastic twisting moment on b about the normal [N m]
};

/// What a contact law returns: the load on body b; body a receives the opposite.
struct ContactLoad {
  Vec3 force = Vec3::Zero();   ///< total force on b, acting at the contact point [N]
  Vec3 moment = Vec3::Zero();  ///< pure moment on b (rolling + twisting), lever arms excluded [N m]
  double normal_force = 0.0;   ///< magnitude of the normal force, >= 0 [N]
};

/// A stored history vector (tangential force, rolling moment) carried into the tangent plane of
/// the current normal n: projected onto the plane, its magnitude restored. Shared by the contact
/// laws so that every law treats its history alike.
inline Vec3 rotateIntoTangentPlane(const Vec3& stored, const Vec3& n) {
  const double old2 = stored.squaredNorm();
  Vec3 p = stored - stored.dot(n) * n;
  const double new2 = p.squaredNorm();
  if (new2 > 0.0) p *= std::sqrt(old2 / new2);
  return p;
}

}  // namespace subgrade::rheology
