#include "world/contact_geometry.hpp"

#include <cmath>

namespace subgrade::world {

ContactGeometry sphereSphere(const Vec3& ca, double ra, const Vec3& cb, double rb) {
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

ContactGeometry boxSphere(const Vec3& box_centre, const Quat& box_rot, const Vec3& half,
                          const Vec3& cb, double rb) {
  ContactGeometry g;
  const Vec3 p = box_rot.conjugate() * (cb - box_centre);  // sphere centre in box coordinates
  const Vec3 q = p.cwiseMax(-half).cwiseMin(half);        // closest point of the solid box
  const Vec3 d = p - q;
  const double dist2 = d.squaredNorm();
  Vec3 n_local, surface;
  double overlap;
  if (dist2 > 0.0) {
    if (dist2 >= rb * rb) return g;
    const double dist = std::sqrt(dist2);
    n_local = d / dist;
    overlap = rb - dist;
    surface = q;
  } else {
    // Centre inside the box: leave through the face with the smallest penetration.
    const Vec3 depth = half - p.cwiseAbs();
    int k = 0;
    depth.minCoeff(&k);
    n_local = Vec3::Zero();
    n_local[k] = p[k] >= 0.0 ? 1.0 : -1.0;
    overlap = rb + depth[k];
    surface = p;
    surface[k] = n_local[k] * half[k];
  }
  g.touching = true;
  g.overlap = overlap;
  g.normal = box_rot * n_local;
  // Middle of the overlap region along the normal.
  g.point = box_centre + box_rot * surface - 0.5 * overlap * g.normal;
  return g;
}

}  // namespace subgrade::world
