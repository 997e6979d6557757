#pragma once
/// Exact contact geometry in double precision for the simple shape pairs (no Bullet): Bullet's
/// box shapes are shrunk by their collision margin, so we compute these overlaps ourselves.
#include "core/types.hpp"

namespace subgrade::world {

struct ContactGeometry {
  bool touching = false;
  double overlap = 0.0;        ///< penetration depth [m]
  Vec3 normal = Vec3::Zero();  ///< unit, from body a towards body b [-]
  Vec3 point = Vec3::Zero();   ///< contact point (middle of the overlap) [m]
};

/// Sphere a (centre ca, radius ra) against sphere b.
ContactGeometry sphereSphere(const Vec3& ca, double ra, const Vec3& cb, double rb);

/// Box a (centre, orientation, half extents) against sphere b. Handles a centre inside the box
/// (pushes out through the nearest face).
ContactGeometry boxSphere(const Vec3& box_centre, const Quat& box_rot, const Vec3& half,
                          const Vec3& cb, double rb);

}  // namespace subgrade::world
