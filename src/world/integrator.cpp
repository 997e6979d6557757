#include "world/integrator.hpp"

#include <cmath>

#include "core/parallel.hpp"

namespace subgrade::world {

namespace {

bool finiteVec(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

/// Rotation angle between two unit quaternions [rad].
double angleBetween(const Quat& a, const Quat& b) { return a.angularDistance(b); }

}  // namespace

bool isFiniteBody(const BodyStore& b, BodyId i) {
  return finiteVec(b.pos[i]) && finiteVec(b.vel_half[i]) && finiteVec(b.angvel_half[i]);
}

IntegrationFlags integrate(BodyStore& b, double dt, bool first, double half_skin, int threads,
                           int parallel_threshold) {
  const int n = b.size();
  const double lim2 = half_skin * half_skin;
  // Velocity Verlet as kick-drift: v(n+1/2) = v(n-1/2) + a(n) dt (first step: v(0) + a(0) dt/2),
  // x(n+1) = x(n) + v(n+1/2) dt. Second order in positions; velocities at t(n) and predicted at
  // t(n+1) are v(n+1/2) -/+ a(n) dt/2. The same pass checks finiteness and the half-skin motion
  // (bit 1: not finite, bit 2: moved half a skin since the last rebuild).
  const int flags = parallelReduce(
      n, threads, parallel_threshold, 0,
      [&](int i) {
        b.pos_prev[i] = b.pos[i];
        // A free body's factors are all 1 (x * 1 = x, bitwise): its 48-byte mask is not read.
        const bool free_dofs = b.dof_free[i] != 0;
        if (b.inv_mass[i] > 0.0) {
          const Vec3 f = b.force[i] * b.inv_mass[i];
          const Vec3 a = free_dofs ? f : Vec3(f.cwiseProduct(b.dofs[i].linear));
          b.vel_half[i] += (first ? 0.5 * dt : dt) * a;
          b.acc[i] = a;
          b.pos[i] += b.vel_half[i] * dt;
        }
        double moved2 = (b.pos[i] - b.pos_at_rebuild[i]).squaredNorm();
        if (b.kind[i] == ShapeKind::Sphere) {
          // A sphere's orientation enters no force: only its angular velocity is integrated.
          if (b.inv_inertia_sphere[i] > 0.0) {
            const Vec3 t = b.inv_inertia_sphere[i] * b.contact_torque[i];
            const Vec3 alpha = free_dofs ? t : Vec3(t.cwiseProduct(b.dofs[i].angular));
            b.angvel_half[i] += (first ? 0.5 * dt : dt) * alpha;
            b.angacc[i] = alpha;
          }
        } else {
          if (!b.inv_inertia_body[i].isZero()) {
            const Mat3 R = b.rot[i].toRotationMatrix();
            const Mat3 I_w = R * b.inertia_body[i] * R.transpose();
            const Mat3 Iinv_w = R * b.inv_inertia_body[i] * R.transpose();
            const Vec3& w = b.angvel_half[i];
            Vec3 alpha = Iinv_w * (b.contact_torque[i] -
                                   w.cross(I_w * w));  // Euler's equations, world frame
            alpha = alpha.cwiseProduct(b.dofs[i].angular);
            b.angvel_half[i] += (first ? 0.5 * dt : dt) * alpha;
            b.angacc[i] = alpha;
            const Vec3 dphi = b.angvel_half[i] * dt;
            const double ang = dphi.norm();
            if (ang > 0.0)
              b.rot[i] = (Quat(Eigen::AngleAxisd(ang, dphi / ang)) * b.rot[i]).normalized();
          }
          // A turning box or mesh sweeps its surface by up to angle * bounding radius.
          const double sweep =
              std::sqrt(moved2) + angleBetween(b.rot[i], b.rot_at_rebuild[i]) * b.bound_radius[i];
          moved2 = sweep * sweep;
        }
        const bool finite =
            finiteVec(b.pos[i]) && finiteVec(b.vel_half[i]) && finiteVec(b.angvel_half[i]);
        return (finite ? 0 : 1) | (moved2 > lim2 ? 2 : 0);
      },
      [](int x, int y) { return x | y; });
  return IntegrationFlags{(flags & 1) != 0, (flags & 2) != 0};
}

}  // namespace subgrade::world
