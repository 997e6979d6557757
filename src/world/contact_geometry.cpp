#include "world/contact_geometry.hpp"

#include <cmath>

namespace subgrade::world {

ContactGeometry boxSphere(const Vec3& box_centre, const Quat& box_rot, const Vec3& half,
                          const Vec3& cb, double rb) {
  ContactGeometry g;
  const Vec3 p = box_rot.conjugate() * (cb - box_centre);  // sphere centre in box coordinates
  const Vec3 q = p.cwiseMax(-half).cwiseMin(half);         // closest point of the solid box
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

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Barycentric region tests (Voronoi regions of the vertices, then edges, then the face).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

void SphereMeshQuery::addTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 q = closestPointOnTriangle(m_c, a, b, c);
  const double d2 = (m_c - q).squaredNorm();
  if (d2 < m_best_d2) {
    m_best_d2 = d2;
    m_best_q = q;
    m_best_face_n = (b - a).cross(c - a).normalized();
  }
}

ContactGeometry SphereMeshQuery::result() const {
  ContactGeometry g;
  if (!std::isfinite(m_best_d2)) return g;
  const double d = std::sqrt(m_best_d2);
  const bool inside = (m_c - m_best_q).dot(m_best_face_n) < 0.0;
  if (!inside && d >= m_r) return g;
  g.touching = true;
  g.normal = (inside || d == 0.0) ? m_best_face_n : Vec3((m_c - m_best_q) / d);
  g.overlap = inside ? m_r + d : m_r - d;
  g.point = m_best_q - 0.5 * g.overlap * g.normal;
  return g;
}

}  // namespace subgrade::world
