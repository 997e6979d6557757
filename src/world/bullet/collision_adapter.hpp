#pragma once
/// The only part of subgrade that talks to Bullet: collision objects, the broadphase (sweep and
/// prune over AABBs we inflate ourselves) and, for triangle meshes, Bullet's narrowphase.
/// Bullet-free header (pimpl) so that world headers stay engine-neutral.
#include <memory>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace subgrade {
struct TriangleMesh;
}

namespace subgrade::world::bullet {

/// One contact point from Bullet's narrowphase, world frame.
struct MeshContactPoint {
  Vec3 point = Vec3::Zero();   ///< contact point on the sphere's surface side [m]
  Vec3 normal = Vec3::Zero();  ///< unit normal from the mesh towards the sphere [-]
  double overlap = 0.0;        ///< penetration depth, > 0 in contact [m]
};

class CollisionAdapter {
 public:
  /// world_min/max bound every AABB ever passed (sweep-and-prune quantises inside them) [m].
  CollisionAdapter(const Vec3& world_min, const Vec3& world_max, int max_bodies);
  ~CollisionAdapter();
  CollisionAdapter(const CollisionAdapter&) = delete;
  CollisionAdapter& operator=(const CollisionAdapter&) = delete;

  /// Registers bodies at their current pose (an AABB at a wrong place would flood the pair
  /// cache); ids must be added in increasing order, 0, 1, 2, ...
  void addSphere(BodyId id, double radius, const Vec3& position);
  void addBox(BodyId id, const Vec3& half_extents, const Vec3& position, const Quat& orientation);
  /// The mesh in body coordinates; kept by the adapter.
  void addMesh(BodyId id, const TriangleMesh& mesh, const Vec3& position, const Quat& orientation);

  /// Updates a body's pose (used for the AABB and for mesh narrowphase).
  void setPose(BodyId id, const Vec3& position, const Quat& orientation);

  /// Recomputes every AABB from the current poses inflated by `margin` on each side, runs the
  /// broadphase and returns the candidate pairs as (a, b), a < b, sorted, without pairs of two
  /// non-spheres (boxes and meshes meet only spheres) [m].
  void candidatePairs(double margin, std::vector<std::pair<BodyId, BodyId>>& out);

  /// Narrowphase between a sphere and a mesh at the current poses: the deepest contact point,
  /// or nullopt-like false when they do not touch.
  bool meshContact(BodyId mesh, BodyId sphere, MeshContactPoint& out);

  /// Number of broadphase runs so far.
  long broadphaseRuns() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace subgrade::world::bullet
