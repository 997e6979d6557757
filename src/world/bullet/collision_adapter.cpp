// The Bullet adapter. Bullet does the broadphase (32-bit sweep and prune, over AABBs we set
// ourselves with the neighbour skin, so no game-tuned margin or gContactBreakingThreshold
// inflates them) and, for meshes, the BVH query for the triangles near a sphere. Distances are
// computed in double from our own state (Bullet's sphere-triangle algorithm is allocated per
// triangle per call from a pool that is not thread-safe: measured as the bottleneck of the plate).
#include "world/bullet/collision_adapter.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "world/contact_geometry.hpp"

namespace subgrade::world::bullet {

namespace {
btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 fromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btQuaternion toBt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }

constexpr int kGroupSphere = 1;
constexpr int kGroupOther = 2;

/// Bullet's 32-bit sweep and prune with a bulk build. Bullet inserts a proxy by appending its six
/// edges at the ends of the three axes and swapping them down into place, O(N) each: O(N^2) for a
/// world (about 120 s at 57,000 bodies, once per world). Here the proxies registered before the
/// first query only get a handle; the first query sorts each axis once (O(N log N)) and adds the
/// overlapping pairs by one sweep along x, leaving exactly the state the incremental insertions
/// would have left: every axis sorted, each handle's edge indices, and in the pair cache every
/// pair whose boxes overlap on all three axes (the cache's filter decides as it does for
/// insertions). From then on it is Bullet's incremental sweep and prune, unchanged. Uses the
/// protected interface Bullet gives subclasses (handles, edges, quantisation, the pair cache).
class BulkSweepAndPrune final : public bt32BitAxisSweep3 {
 public:
  BulkSweepAndPrune(const btVector3& lo, const btVector3& hi, unsigned max_handles)
      : bt32BitAxisSweep3(lo, hi, max_handles, nullptr, /*disableRaycastAccelerator=*/true) {}

  btBroadphaseProxy* createProxy(const btVector3& aabb_min, const btVector3& aabb_max, int shape_type, void* user,
                                 int group, int mask, btDispatcher* dispatcher) override {
    if (!m_deferring) return bt32BitAxisSweep3::createProxy(aabb_min, aabb_max, shape_type, user, group, mask, dispatcher);
    const unsigned h = allocHandle();
    Handle* p = getHandle(h);
    p->m_uniqueId = static_cast<int>(h);
    p->m_clientObject = user;
    p->m_collisionFilterGroup = group;
    p->m_collisionFilterMask = mask;
    p->m_aabbMin = aabb_min;
    p->m_aabbMax = aabb_max;
    p->m_dbvtProxy = nullptr;
    return p;
  }

  void setAabb(btBroadphaseProxy* proxy, const btVector3& aabb_min, const btVector3& aabb_max,
               btDispatcher* dispatcher) override {
    if (!m_deferring) return bt32BitAxisSweep3::setAabb(proxy, aabb_min, aabb_max, dispatcher);
    proxy->m_aabbMin = aabb_min;
    proxy->m_aabbMax = aabb_max;
  }

  void destroyProxy(btBroadphaseProxy* proxy, btDispatcher* dispatcher) override {
    finishBulk();
    bt32BitAxisSweep3::destroyProxy(proxy, dispatcher);
  }

  /// The handle index of a proxy of this broadphase (pointer arithmetic: no read of the proxy).
  unsigned handleIndex(const btBroadphaseProxy* proxy) const {
    return static_cast<unsigned>(static_cast<const Handle*>(proxy) - m_pHandles);
  }

  /// Sorts the deferred proxies into the axes and fills the pair cache; later proxies are
  /// inserted one by one as Bullet does. Idempotent.
  void finishBulk() {
    if (!m_deferring) return;
    m_deferring = false;
    const unsigned n = m_numHandles;  // handles 1..n, allocated in order from a fresh pool
    std::vector<unsigned> lo(3 * static_cast<size_t>(n) + 3), hi(lo.size());
    for (unsigned h = 1; h <= n; ++h) {
      quantize(&lo[3 * h], getHandle(h)->m_aabbMin, 0);
      quantize(&hi[3 * h], getHandle(h)->m_aabbMax, 1);
    }
    std::vector<Edge> edges(2 * static_cast<size_t>(n));
    for (int axis = 0; axis < 3; ++axis) {
      for (unsigned h = 1; h <= n; ++h) {
        edges[2 * (h - 1)] = Edge{lo[3 * h + axis], h};
        edges[2 * (h - 1) + 1] = Edge{hi[3 * h + axis], h};
      }
      // A minimum is even and a maximum odd, so no minimum ties a maximum: any order of ties is
      // the sorted order Bullet's insertions keep. Stable, so the build is reproducible.
      std::stable_sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.m_pos < b.m_pos; });
      Edge* out = m_pEdges[axis];
      out[0] = Edge{0, 0};
      for (unsigned e = 0; e < 2 * n; ++e) {
        out[e + 1] = edges[e];
        Handle* p = getHandle(edges[e].m_handle);
        if (edges[e].IsMax()) p->m_maxEdges[axis] = e + 1;
        else p->m_minEdges[axis] = e + 1;
      }
      out[2 * n + 1] = Edge{m_handleSentinel, 0};
      m_pHandles[0].m_minEdges[axis] = 0;
      m_pHandles[0].m_maxEdges[axis] = 2 * n + 1;
    }
    // One sweep along x: at each minimum, the boxes whose x-interval is open overlap it in x; the
    // pair enters the cache if they overlap in y and z too (Bullet's own test on edge indices).
    std::vector<unsigned> open, slot(static_cast<size_t>(n) + 1, 0);
    for (unsigned e = 1; e <= 2 * n; ++e) {
      const Edge& edge = m_pEdges[0][e];
      const unsigned h = edge.m_handle;
      if (edge.IsMax()) {
        const unsigned s = slot[h];
        slot[open.back()] = s;
        open[s] = open.back();
        open.pop_back();
        continue;
      }
      Handle* p = getHandle(h);
      for (const unsigned o : open) {
        Handle* q = getHandle(o);
        if (!testOverlap2D(p, q, 1, 2)) continue;
        m_pairCache->addOverlappingPair(p, q);
        if (m_userPairCallback) m_userPairCallback->addOverlappingPair(p, q);
      }
      slot[h] = static_cast<unsigned>(open.size());
      open.push_back(h);
    }
  }

 private:
  bool m_deferring = true;
};
}  // namespace

struct CollisionAdapter::Impl {
  // Order matters for destruction: objects before the world, the world before its parts.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  BulkSweepAndPrune broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> mesh_arrays;
  std::vector<std::vector<btScalar>> mesh_vertices;
  std::vector<std::vector<int>> mesh_indices;
  // Per body: the sphere radius, or a negative value for boxes and meshes (their AABB comes from
  // Bullet's shape at their transform).
  std::vector<double> sphere_radius;
  // Body id of each sweep-and-prune handle: reading the pairs' ids from their collision objects
  // would cost two dependent cache misses per pair.
  std::vector<BodyId> handle_body;
  long runs = 0;
  Vec3 domain_lo, domain_hi;
  int capacity;
  Impl(const Vec3& lo, const Vec3& hi, int max_bodies)
      : broadphase(toBt(lo), toBt(hi), static_cast<unsigned>(std::max(max_bodies, 16))),
        domain_lo(lo),
        domain_hi(hi),
        capacity(std::max(max_bodies, 16)) {}

  ~Impl() {
    // Removing objects one by one is O(N) each in sweep and prune (O(N^2) for 57k bodies: minutes
    // at exit). Nothing else refers to the proxies (no manifolds, no algorithms), so the world
    // forgets its objects and the broadphase and pair cache free their arrays whole.
    world.getCollisionObjectArray().clear();
  }

  void add(BodyId id, std::unique_ptr<btCollisionShape> shape, bool sphere, const Vec3& pos, const Quat& rot) {
    SUBGRADE_ASSERT(id == static_cast<BodyId>(objects.size()), "bodies must be added in id order");
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape.get());
    btTransform tr;
    tr.setOrigin(toBt(pos));
    tr.setRotation(toBt(rot));
    obj->setWorldTransform(tr);
    obj->setUserIndex(id);
    // Contact forces are ours: keep any Bullet response out, and never let a body sleep.
    obj->setCollisionFlags(obj->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    obj->setActivationState(DISABLE_DEACTIVATION);
    world.addCollisionObject(obj.get(), sphere ? kGroupSphere : kGroupOther,
                             sphere ? (kGroupSphere | kGroupOther) : kGroupSphere);
    const unsigned h = broadphase.handleIndex(obj->getBroadphaseHandle());
    if (handle_body.size() <= h) handle_body.resize(static_cast<size_t>(h) + 1, kNoBody);
    handle_body[h] = id;
    sphere_radius.push_back(sphere ? static_cast<const btSphereShape*>(shape.get())->getRadius() : -1.0);
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(obj));
  }
};

CollisionAdapter::CollisionAdapter(const Vec3& world_min, const Vec3& world_max, int max_bodies)
    : m_impl(std::make_unique<Impl>(world_min, world_max, max_bodies)) {}

CollisionAdapter::~CollisionAdapter() = default;

void CollisionAdapter::addSphere(BodyId id, double radius, const Vec3& position) {
  m_impl->add(id, std::make_unique<btSphereShape>(radius), true, position, Quat::Identity());
}

void CollisionAdapter::addBox(BodyId id, const Vec3& half_extents, const Vec3& position, const Quat& orientation) {
  // The world computes box contacts itself; the shape only bounds the AABB. A zero margin keeps
  // Bullet's AABB equal to the true box.
  auto shape = std::make_unique<btBoxShape>(toBt(half_extents));
  shape->setMargin(0.0);
  m_impl->add(id, std::move(shape), false, position, orientation);
}

void CollisionAdapter::addMesh(BodyId id, const TriangleMesh& mesh, const Vec3& position,
                               const Quat& orientation) {
  auto& v = m_impl->mesh_vertices.emplace_back();
  auto& ix = m_impl->mesh_indices.emplace_back();
  for (const Vec3& p : mesh.vertices) v.insert(v.end(), {p.x(), p.y(), p.z()});
  for (const auto& t : mesh.triangles) ix.insert(ix.end(), {t[0], t[1], t[2]});
  auto arr = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(mesh.triangles.size()), ix.data(), 3 * static_cast<int>(sizeof(int)),
      static_cast<int>(mesh.vertices.size()), v.data(), 3 * static_cast<int>(sizeof(btScalar)));
  // A BVH triangle mesh is fine on a moving body here: Bullet never integrates it (we do), it
  // only answers sphere-triangle queries in the body frame.
  auto shape = std::make_unique<btBvhTriangleMeshShape>(arr.get(), true, true);
  shape->setMargin(0.0);
  m_impl->mesh_arrays.push_back(std::move(arr));
  m_impl->add(id, std::move(shape), false, position, orientation);
}

void CollisionAdapter::setPose(BodyId id, const Vec3& position, const Quat& orientation) {
  btCollisionObject& obj = *m_impl->objects[id];
  if (m_impl->sphere_radius[id] >= 0.0) {
    // A sphere's orientation does not change its shape (and the world keeps it the identity).
    obj.getWorldTransform().setOrigin(toBt(position));
    return;
  }
  btTransform tr;
  tr.setOrigin(toBt(position));
  tr.setRotation(toBt(orientation));
  obj.setWorldTransform(tr);
}

void CollisionAdapter::candidatePairs(double margin, std::vector<std::pair<BodyId, BodyId>>& out) {
  Impl& m = *m_impl;
  const btVector3 pad(margin, margin, margin);
  for (size_t i = 0; i < m.objects.size(); ++i) {
    btCollisionObject& obj = *m.objects[i];
    btVector3 lo, hi;
    const double r = m.sphere_radius[i];
    if (r >= 0.0) {
      // What btSphereShape::getAabb computes (centre -+ its margin, the radius), without the
      // virtual call and the read of the shape.
      const btVector3& c = obj.getWorldTransform().getOrigin();
      const btVector3 extent(r, r, r);
      lo = c - extent;
      hi = c + extent;
    } else {
      obj.getCollisionShape()->getAabb(obj.getWorldTransform(), lo, hi);
    }
    m.broadphase.setAabb(obj.getBroadphaseHandle(), lo - pad, hi + pad, &m.dispatcher);
  }
  m.broadphase.finishBulk();  // the first query sorts the bodies registered so far at once
  m.broadphase.calculateOverlappingPairs(&m.dispatcher);
  ++m.runs;
  const btBroadphasePairArray& pairs = m.broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  out.clear();
  out.reserve(static_cast<size_t>(pairs.size()));
  for (int k = 0; k < pairs.size(); ++k) {
    BodyId a = m.handle_body[m.broadphase.handleIndex(pairs[k].m_pProxy0)];
    BodyId b = m.handle_body[m.broadphase.handleIndex(pairs[k].m_pProxy1)];
    if (a > b) std::swap(a, b);
    out.emplace_back(a, b);
  }
}

namespace {
/// Feeds the triangles Bullet's BVH reports into our exact sphere-mesh query.
class TriangleCollector final : public btTriangleCallback {
 public:
  explicit TriangleCollector(SphereMeshQuery& q) : m_q(q) {}
  void processTriangle(btVector3* t, int /*part*/, int /*index*/) override {
    m_q.addTriangle(fromBt(t[0]), fromBt(t[1]), fromBt(t[2]));
  }

 private:
  SphereMeshQuery& m_q;
};
}  // namespace

ContactGeometry CollisionAdapter::meshContact(BodyId mesh, const Vec3& mesh_pos, const Quat& mesh_rot,
                                              const Vec3& centre, double radius) const {
  const auto* shape = static_cast<const btBvhTriangleMeshShape*>(m_impl->objects[mesh]->getCollisionShape());
  const Vec3 c_local = mesh_rot.conjugate() * (centre - mesh_pos);
  SphereMeshQuery query(c_local, radius);
  TriangleCollector collect(query);
  const btVector3 r(radius, radius, radius);
  shape->processAllTriangles(&collect, toBt(c_local) - r, toBt(c_local) + r);
  ContactGeometry g = query.result();
  if (g.touching) {
    g.normal = mesh_rot * g.normal;
    g.point = mesh_pos + mesh_rot * g.point;
  }
  return g;
}

long CollisionAdapter::broadphaseRuns() const { return m_impl->runs; }

int CollisionAdapter::bodyCount() const { return static_cast<int>(m_impl->objects.size()); }

bool CollisionAdapter::canAdd(int more, const Vec3& lo, const Vec3& hi) const {
  // Bullet keeps one handle as a sentinel; stay well clear of the limit.
  return bodyCount() + more < m_impl->capacity - 1 && (lo.array() >= m_impl->domain_lo.array()).all() &&
         (hi.array() <= m_impl->domain_hi.array()).all();
}

}  // namespace subgrade::world::bullet
