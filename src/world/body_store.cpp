#include "world/body_store.hpp"

#include "core/mesh.hpp"

namespace subgrade::world {

bool isFree(const DofMask& d) {
  return (d.linear.array() == 1.0).all() && (d.angular.array() == 1.0).all();
}

BodyStore::BodyStore() = default;
BodyStore::~BodyStore() = default;

BodyId BodyStore::push(ShapeKind k, const Vec3& x, const Quat& q, MaterialId mat,
                       const DofMask& d) {
  const BodyId id = static_cast<BodyId>(kind.size());
  kind.push_back(k);
  material.push_back(mat);
  pos.push_back(x);
  pos_prev.push_back(x);
  vel_half.push_back(Vec3::Zero());
  acc.push_back(Vec3::Zero());
  angvel_half.push_back(Vec3::Zero());
  angacc.push_back(Vec3::Zero());
  rot.push_back(q.normalized());
  force.push_back(Vec3::Zero());
  contact_force.push_back(Vec3::Zero());
  contact_torque.push_back(Vec3::Zero());
  persistent_force.push_back(Vec3::Zero());
  mass.push_back(0.0);
  inv_mass.push_back(0.0);
  radius.push_back(0.0);
  bound_radius.push_back(0.0);
  half.push_back(Vec3::Zero());
  inertia_body.push_back(Mat3::Zero());
  inv_inertia_body.push_back(Mat3::Zero());
  inv_inertia_free.push_back(Mat3::Zero());
  inv_inertia_sphere.push_back(0.0);
  dofs.push_back(d);
  dof_free.push_back(isFree(d) ? 1 : 0);
  pos_at_rebuild.push_back(x);
  rot_at_rebuild.push_back(q.normalized());
  mesh_index.push_back(-1);
  return id;
}

void BodyStore::setDofs(BodyId i, const DofMask& d) {
  dofs[i] = d;
  dof_free[i] = isFree(d) ? 1 : 0;
  inv_mass[i] = d.linear.isZero() ? 0.0 : 1.0 / mass[i];
  // The inverse computed when the body was added: recomputing it (a cofactor inverse) could differ
  // in the last bit, and a run restored from a checkpoint would drift from the original.
  inv_inertia_body[i] = d.angular.isZero() ? Mat3::Zero() : inv_inertia_free[i];
  if (kind[i] == ShapeKind::Sphere) inv_inertia_sphere[i] = inv_inertia_body[i](0, 0);
  vel_half[i] = vel_half[i].cwiseProduct(d.linear);
  acc[i] = acc[i].cwiseProduct(d.linear);
  angvel_half[i] = angvel_half[i].cwiseProduct(d.angular);
}

}  // namespace subgrade::world
