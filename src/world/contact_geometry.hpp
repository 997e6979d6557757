#pragma once
/// Exact contact geometry in double precision for the simple shape pairs (no Bullet): Bullet's
/// box shapes are shrunk by their collision margin, so we compute these overlaps ourselves.
#include <cmath>

#include "core/types.hpp"

namespace subgrade::world {

struct ContactGeometry {
  bool touching = false;
  double overlap = 0.0;        ///< penetration depth [m]
  Vec3 normal = Vec3::Zero();  ///< unit, from body a towards body b [-]
  Vec3 point = Vec3::Zero();   ///< contact point (middle of the overlap) [m]
};

/// Sphere a (centre ca, radius ra) against sphere b. Inline: the pair loop calls it for every
/// candidate pair, and most of them (about half on a loose bed) end at the first test.
inline ContactGeometry sphereSphere(const Vec3& ca, double ra, const Vec3& cb, double rb) {
  ContactGeometry g;
  const Vec3 d = cb - ca;
  const double dist2 = d.squaredNorm();
  const double rsum = ra + rb;
  if (dist2 >= rsum * rsum) return g;
  const double dist = std::sqrt(dist2);
  g.touching = true;
  g.overlap = rsum - dist;
  // Coincident centres have no defined normal: choose +z so the run can continue and the health
  // check (overlap fraction) reports it.
  g.normal = dist > 0.0 ? Vec3(d / dist) : Vec3::UnitZ();
  g.point = ca + g.normal * (ra - 0.5 * g.overlap);
  return g;
}

/// Box a (centre, orientation, half extents) against sphere b. Handles a centre inside the box
/// (pushes out through the nearest face).
ContactGeometry boxSphere(const Vec3& box_centre, const Quat& box_rot, const Vec3& half,
                          const Vec3& cb, double rb);

/// The point of triangle (a, b, c) closest to p (regions: vertices, edges, face) [m].
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Running search for the contact of a sphere with a closed, outward-oriented triangle mesh:
/// feed it the candidate triangles (body frame); the nearest surface point decides. A centre
/// behind the nearest face (inside the solid) is pushed out along that face's outward normal.
class SphereMeshQuery {
 public:
  SphereMeshQuery(const Vec3& centre, double radius) : m_c(centre), m_r(radius) {}
  void addTriangle(const Vec3& a, const Vec3& b, const Vec3& c);
  /// The contact in the frame the triangles were given in.
  ContactGeometry result() const;

 private:
  Vec3 m_c;
  double m_r;
  double m_best_d2 = kInf;
  Vec3 m_best_q = Vec3::Zero(), m_best_face_n = Vec3::Zero();
};

}  // namespace subgrade::world
