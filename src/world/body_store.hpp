#pragma once
/// The bodies of a DEM world in flat arrays indexed by body id: shape, mass properties, blocked
/// degrees of freedom, the integrated state and the forces of the step. A plain store: the parts of
/// the step (pair loop, integrator, health check) read and write its arrays directly.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/types.hpp"
#include "world/contact_model.hpp"

namespace subgrade {
struct TriangleMesh;
}

namespace subgrade::world {

enum class ShapeKind : std::uint8_t { Sphere, Box, Mesh };

/// Which degrees of freedom a body may use: 1 free, 0 blocked, per world axis.
struct DofMask {
  Vec3 linear = Vec3::Ones();   ///< translation factors along x, y, z [-]
  Vec3 angular = Vec3::Ones();  ///< rotation factors about x, y, z [-]
  static DofMask free() { return {}; }
  static DofMask fixed() { return {Vec3::Zero(), Vec3::Zero()}; }
  /// Translation along z only, no rotation (tiles, the soft-contact box).
  static DofMask verticalOnly() { return {Vec3(0, 0, 1), Vec3::Zero()}; }
};

/// True if every factor of the mask is 1 (nothing blocked).
bool isFree(const DofMask& d);

struct BodyStore {
  BodyStore();
  ~BodyStore();
  BodyStore(const BodyStore&) = delete;
  BodyStore& operator=(const BodyStore&) = delete;

  /// Number of bodies [-].
  int size() const { return static_cast<int>(kind.size()); }
  /// Appends a body at rest with zero mass properties (the caller sets them); returns its id.
  BodyId push(ShapeKind k, const Vec3& x, const Quat& q, MaterialId mat, const DofMask& d);
  /// Changes the blocked degrees of freedom of body i and masks its velocities with them.
  void setDofs(BodyId i, const DofMask& d);
  /// Clears the torques the callbacks added last step to bodies the pair loop does not clear.
  void clearCallbackTorques() {
    for (const BodyId i : torqued) contact_torque[i].setZero();
    torqued.clear();
  }

  std::vector<ShapeKind> kind;
  std::vector<MaterialId> material;
  // Integrated state: positions [m], half-step velocities [m/s], last accelerations [m/s^2], and
  // the same for rotation [rad/s], [rad/s^2]; positions at the force evaluation time (pos_prev).
  std::vector<Vec3> pos, pos_prev, vel_half, acc, angvel_half, angacc;
  std::vector<Quat> rot;  // body to world
  // force: the total force of the step [N]. contact_torque: the contact torque, plus what the
  // callbacks add (the total torque the integration reads; no copy of it is made) [N m].
  std::vector<Vec3> force, contact_force, contact_torque, persistent_force;
  std::vector<BodyId> torqued;  // bodies given a callback torque this step (cleared at the next)
  std::vector<double> mass, inv_mass, radius, bound_radius;  // [kg], [1/kg], [m], [m]
  std::vector<Vec3> half;                                    // box half extents [m]
  std::vector<Mat3> inertia_body, inv_inertia_body;          // body axes [kg m^2], [1/(kg m^2)]
  std::vector<Mat3>
      inv_inertia_free;  // inverse inertia with every rotation free, fixed at creation
  std::vector<double> inv_inertia_sphere;  // spheres: the scalar 1/I, 0 if no rotation is free
  std::vector<DofMask> dofs;
  std::vector<std::uint8_t> dof_free;  // 1 if every factor of dofs is 1
  // Poses at the last candidate rebuild, for the half-skin test [m].
  std::vector<Vec3> pos_at_rebuild;
  std::vector<Quat> rot_at_rebuild;
  std::vector<std::unique_ptr<TriangleMesh>> meshes;
  std::vector<int> mesh_index;  // per body, -1 unless a mesh (index into meshes)
};

}  // namespace subgrade::world
