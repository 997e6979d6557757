#pragma once
/// The only part of subgrade that talks to Bullet: collision objects and shapes, the broadphase
/// (sweep and prune over AABBs we inflate ourselves) and, for triangle meshes, Bullet's BVH
/// midphase.
/// Bullet-free header (pimpl) so that world headers stay engine-neutral.
#include <memory>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "world/contact_geometry.hpp"

namespace subgrade {
struct TriangleMesh;
}

namespace subgrade::world::bullet {

class CollisionAdapter {
 public:
  /// world_min/max bound every AABB ever passed (sweep-and-prune quantises inside them) [m].
  /// The domain is split at its middle along split_axis (0, 1, 2: x, y, z) into two halves with a
  /// sweep and prune each, updated side by side; pick an axis bodies rarely cross (a horizontal
  /// one under gravity): a body's first visit to the other half costs an insertion, O(N).
  CollisionAdapter(const Vec3& world_min, const Vec3& world_max, int max_bodies,
                   int split_axis = 0);
  ~CollisionAdapter();
  CollisionAdapter(const CollisionAdapter&) = delete;
  CollisionAdapter& operator=(const CollisionAdapter&) = delete;

  /// Registers bodies at their current pose (an AABB at a wrong place would flood the pair
  /// cache); ids must be added in increasing order, 0, 1, 2, ...
  void addSphere(BodyId id, double radius, const Vec3& position);
  void addBox(BodyId id, const Vec3& half_extents, const Vec3& position, const Quat& orientation);
  /// The mesh in body coordinates; kept by the adapter.
  void addMesh(BodyId id, const TriangleMesh& mesh, const Vec3& position, const Quat& orientation);

  /// Updates a body's pose for its AABB (meshContact takes the poses it needs as arguments).
  void setPose(BodyId id, const Vec3& position, const Quat& orientation);
  /// setPose for bodies 0 .. n-1 from the arrays, on up to `threads` threads.
  void setPoses(const Vec3* positions, const Quat* orientations, int n, int threads = 1);

  /// Recomputes every AABB from the current poses inflated by `margin` on each side, runs the
  /// broadphase (the two halves on up to two of `threads`) and returns the candidate pairs as
  /// (a, b), a < b, each once, in the pair caches' order (not sorted), without pairs of two
  /// non-spheres (boxes and meshes meet only spheres). Every pair whose inflated boxes overlap is
  /// there; the quantised sweep may add pairs whose boxes only just miss [m].
  void candidatePairs(double margin, std::vector<std::pair<BodyId, BodyId>>& out, int threads = 1);

  /// Contact of a sphere with a mesh body at the given poses: Bullet's BVH (midphase) picks the
  /// triangles near the sphere, the distance is computed exactly in double. Read-only on Bullet's
  /// structures, so safe to call from several threads at once. World frame, normal mesh -> sphere.
  ContactGeometry meshContact(BodyId mesh, const Vec3& mesh_pos, const Quat& mesh_rot,
                              const Vec3& centre, double radius) const;

  /// Number of broadphase runs so far.
  long broadphaseRuns() const;
  /// Bodies inserted one by one into a half after its bulk build (their first visit to it, or
  /// bodies added later such as the plate): O(N) each.
  long lateInsertions() const;
  /// Bodies registered so far.
  int bodyCount() const;
  /// Whether `more` further bodies with AABBs inside [lo, hi] can still be registered: the sweep
  /// and prune has room for its handles and quantises them inside its domain. The bodies
  /// registered before the first candidatePairs() are sorted into the axes at once there
  /// (O(N log N)); a body added later is inserted alone as Bullet does, a sort of its edges into
  /// the axes (O(N)), which for one body (the plate) is cheaper than a new broadphase.
  bool canAdd(int more, const Vec3& lo, const Vec3& hi) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace subgrade::world::bullet
