// The Bullet adapter. Bullet does the broadphase (32-bit sweep and prune, over AABBs we set
// ourselves with the neighbour skin, so no game-tuned margin or gContactBreakingThreshold
// inflates them) and, for meshes, the BVH query for the triangles near a sphere. Distances are
// computed in double from our own state (Bullet's sphere-triangle algorithm is allocated per
// triangle per call from a pool that is not thread-safe: measured as the bottleneck of the plate).
#include "world/bullet/collision_adapter.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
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

  btBroadphaseProxy* createProxy(const btVector3& aabb_min, const btVector3& aabb_max,
                                 int shape_type, void* user, int group, int mask,
                                 btDispatcher* dispatcher) override {
    if (!m_deferring)
      return bt32BitAxisSweep3::createProxy(aabb_min, aabb_max, shape_type, user, group, mask,
                                            dispatcher);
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
      std::stable_sort(edges.begin(), edges.end(),
                       [](const Edge& a, const Edge& b) { return a.m_pos < b.m_pos; });
      Edge* out = m_pEdges[axis];
      out[0] = Edge{0, 0};
      for (unsigned e = 0; e < 2 * n; ++e) {
        out[e + 1] = edges[e];
        Handle* p = getHandle(edges[e].m_handle);
        if (edges[e].IsMax())
          p->m_maxEdges[axis] = e + 1;
        else
          p->m_minEdges[axis] = e + 1;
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

/// One half of the domain along the split axis, with a sweep and prune of its own. A body is live
/// in a slab while its box reaches into the slab's half, and stays live until it is more than the
/// hysteresis `band` beyond it; a body that leaves is parked: its box stays where it was with
/// filter group and mask 0, so it meets nothing, costs nothing, and comes back by a short move
/// (the pairs its box then overlaps are added to the cache by a scan, since its edges cross none).
/// A body that never reached the slab has no proxy there; the first time it does, Bullet inserts
/// it (O(N) edge swaps, as for any proxy added after the bulk build).
struct Slab {
  Slab(const btVector3& lo, const btVector3& hi, unsigned max_handles) : sap(lo, hi, max_handles) {}
  BulkSweepAndPrune sap;
  std::vector<btBroadphaseProxy*> proxy;  // per body, nullptr until it first reaches the slab
  std::vector<std::uint8_t> live;         // per body
  std::vector<BodyId> handle_body;        // per handle of this sweep and prune
  std::vector<BodyId> members;            // bodies with a proxy here, in the order they got it
  std::vector<BodyId> unparked;           // scratch: bodies made live again in this query
  std::vector<std::pair<BodyId, BodyId>> found;  // this query's pairs owned by the slab
  long inserted = 0;                             // bodies Bullet inserted after the bulk build
};

struct CollisionAdapter::Impl {
  // Order matters for destruction: objects before their shapes.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> mesh_arrays;
  std::vector<std::vector<btScalar>> mesh_vertices;
  std::vector<std::vector<int>> mesh_indices;
  // Per body: the sphere radius, or a negative value for boxes and meshes (their AABB comes from
  // Bullet's shape at their transform); its filter group and mask (spheres meet everything, the
  // others only spheres); its inflated AABB of the current query.
  std::vector<double> sphere_radius;
  std::vector<int> group, mask;
  std::vector<btVector3> aabb_lo, aabb_hi;
  // Two slabs split at the domain's middle along split_axis (a horizontal axis: bodies settle
  // across it rarely). A pair belongs to the slab holding the low end of the two boxes' overlap
  // along the axis, so each pair is reported once and the set does not depend on the split.
  std::vector<std::unique_ptr<Slab>> slabs;
  int split_axis;
  double split = 0.0, band = 0.0;  // [m]
  bool built = false;              // the first query has run (bulk builds done)
  std::atomic<long> runs{0};       // read by the world while a query may run elsewhere
  Vec3 domain_lo, domain_hi;
  int capacity;
  Impl(const Vec3& lo, const Vec3& hi, int max_bodies, int axis)
      : split_axis(axis), domain_lo(lo), domain_hi(hi), capacity(std::max(max_bodies, 16)) {
    split = 0.5 * (lo[axis] + hi[axis]);
    for (int k = 0; k < 2; ++k)
      slabs.push_back(std::make_unique<Slab>(toBt(lo), toBt(hi), static_cast<unsigned>(capacity)));
  }

  void add(BodyId id, std::unique_ptr<btCollisionShape> shape, bool sphere, const Vec3& pos,
           const Quat& rot) {
    SUBGRADE_ASSERT(id == static_cast<BodyId>(objects.size()), "bodies must be added in id order");
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape.get());
    btTransform tr;
    tr.setOrigin(toBt(pos));
    tr.setRotation(toBt(rot));
    obj->setWorldTransform(tr);
    obj->setUserIndex(id);
    sphere_radius.push_back(sphere ? static_cast<const btSphereShape*>(shape.get())->getRadius()
                                   : -1.0);
    group.push_back(sphere ? kGroupSphere : kGroupOther);
    mask.push_back(sphere ? (kGroupSphere | kGroupOther) : kGroupSphere);
    aabb_lo.emplace_back();
    aabb_hi.emplace_back();
    for (auto& sl : slabs) {
      sl->proxy.push_back(nullptr);
      sl->live.push_back(0);
    }
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(obj));
  }

  /// Whether body i's box reaches into slab k's half, widened by `widen` on the split side.
  bool reaches(int k, BodyId i, double widen) const {
    return k == 0 ? aabb_lo[i][split_axis] < split + widen
                  : aabb_hi[i][split_axis] >= split - widen;
  }

  btBroadphaseProxy* createIn(Slab& sl, BodyId i) {
    btBroadphaseProxy* p =
        sl.sap.createProxy(aabb_lo[i], aabb_hi[i], objects[i]->getCollisionShape()->getShapeType(),
                           objects[i].get(), group[i], mask[i], &dispatcher);
    const unsigned h = sl.sap.handleIndex(p);
    if (sl.handle_body.size() <= h) sl.handle_body.resize(static_cast<size_t>(h) + 1, kNoBody);
    sl.handle_body[h] = i;
    sl.proxy[i] = p;
    sl.live[i] = 1;
    sl.members.push_back(i);
    return p;
  }

  /// Slab k's part of a query: its bodies' boxes updated, bodies entering, leaving and coming back,
  /// then the pairs it owns.
  void querySlab(int k) {
    Slab& sl = *slabs[static_cast<size_t>(k)];
    const int n = static_cast<int>(objects.size());
    if (!built) {
      // The first query: the bodies that reach the slab are sorted into its axes at once.
      for (BodyId i = 0; i < n; ++i)
        if (reaches(k, i, 0.0)) createIn(sl, i);
      sl.sap.finishBulk();
    } else {
      sl.unparked.clear();
      for (BodyId i = 0; i < n; ++i) {
        btBroadphaseProxy* p = sl.proxy[i];
        if (!p) {
          if (reaches(k, i, 0.0)) {
            createIn(sl, i);
            ++sl.inserted;
          }
          continue;
        }
        if (sl.live[i]) {
          if (!reaches(k, i, band)) {  // park: it meets nothing until it comes back
            p->m_collisionFilterGroup = 0;
            p->m_collisionFilterMask = 0;
            sl.live[i] = 0;
            continue;
          }
        } else {
          if (!reaches(k, i, 0.0)) continue;
          p->m_collisionFilterGroup = group[i];
          p->m_collisionFilterMask = mask[i];
          sl.live[i] = 1;
          sl.unparked.push_back(i);
        }
        sl.sap.setAabb(p, aabb_lo[i], aabb_hi[i], &dispatcher);
      }
      // A body back from the parking may already overlap boxes its edges never crossed.
      btOverlappingPairCache* cache = sl.sap.getOverlappingPairCache();
      for (const BodyId i : sl.unparked)
        for (const BodyId j : sl.members)
          if (j != i && sl.live[j] && sl.sap.testAabbOverlap(sl.proxy[i], sl.proxy[j]))
            cache->addOverlappingPair(sl.proxy[i], sl.proxy[j]);
    }
    sl.sap.calculateOverlappingPairs(&dispatcher);
    // The pairs this slab owns: both live, their boxes overlapping along the split axis (the
    // quantised test may also pair boxes that only just miss) from a low end on this side.
    const btBroadphasePairArray& pairs =
        sl.sap.getOverlappingPairCache()->getOverlappingPairArray();
    sl.found.clear();
    sl.found.reserve(static_cast<size_t>(pairs.size()));
    const int ax = split_axis;
    for (int q = 0; q < pairs.size(); ++q) {
      BodyId a = sl.handle_body[sl.sap.handleIndex(pairs[q].m_pProxy0)];
      BodyId b = sl.handle_body[sl.sap.handleIndex(pairs[q].m_pProxy1)];
      if (!sl.live[a] || !sl.live[b]) continue;
      const double low = std::max(aabb_lo[a][ax], aabb_lo[b][ax]);
      if (low > std::min(aabb_hi[a][ax], aabb_hi[b][ax])) continue;
      if ((low < split) != (k == 0)) continue;
      if (a > b) std::swap(a, b);
      sl.found.emplace_back(a, b);
    }
  }
};

CollisionAdapter::CollisionAdapter(const Vec3& world_min, const Vec3& world_max, int max_bodies,
                                   int split_axis)
    : m_impl(std::make_unique<Impl>(world_min, world_max, max_bodies, split_axis)) {}

CollisionAdapter::~CollisionAdapter() = default;

void CollisionAdapter::addSphere(BodyId id, double radius, const Vec3& position) {
  m_impl->add(id, std::make_unique<btSphereShape>(radius), true, position, Quat::Identity());
}

void CollisionAdapter::addBox(BodyId id, const Vec3& half_extents, const Vec3& position,
                              const Quat& orientation) {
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

void CollisionAdapter::setPoses(const Vec3* positions, const Quat* orientations, int n,
                                int threads) {
#pragma omp parallel for num_threads(std::max(threads, 1)) schedule(static) if (threads > 1)
  for (int i = 0; i < n; ++i) setPose(i, positions[i], orientations[i]);
}

void CollisionAdapter::candidatePairs(double margin, std::vector<std::pair<BodyId, BodyId>>& out,
                                      int threads) {
  Impl& m = *m_impl;
  const btVector3 pad(margin, margin, margin);
  const int n = static_cast<int>(m.objects.size());
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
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
      largest = std::max(largest, r);
    } else {
      obj.getCollisionShape()->getAabb(obj.getWorldTransform(), lo, hi);
    }
    m.aabb_lo[i] = lo - pad;
    m.aabb_hi[i] = hi + pad;
  }
  // Hysteresis: a body stays live in a slab until it is a sphere's width (inflated) beyond it.
  if (!m.built) m.band = 2.0 * (largest + margin);
#pragma omp parallel for num_threads(std::clamp(threads, 1, 2)) schedule(static, 1)
  for (int k = 0; k < 2; ++k) m.querySlab(k);
  m.built = true;
  ++m.runs;
  out.clear();
  for (const auto& sl : m.slabs) out.insert(out.end(), sl->found.begin(), sl->found.end());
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

ContactGeometry CollisionAdapter::meshContact(BodyId mesh, const Vec3& mesh_pos,
                                              const Quat& mesh_rot, const Vec3& centre,
                                              double radius) const {
  const auto* shape =
      static_cast<const btBvhTriangleMeshShape*>(m_impl->objects[mesh]->getCollisionShape());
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

long CollisionAdapter::broadphaseRuns() const { return m_impl->runs.load(); }

long CollisionAdapter::lateInsertions() const {
  long n = 0;
  for (const auto& sl : m_impl->slabs) n += sl->inserted;
  return n;
}

int CollisionAdapter::bodyCount() const { return static_cast<int>(m_impl->objects.size()); }

bool CollisionAdapter::canAdd(int more, const Vec3& lo, const Vec3& hi) const {
  // Bullet keeps one handle as a sentinel; stay well clear of the limit.
  return bodyCount() + more < m_impl->capacity - 1 &&
         (lo.array() >= m_impl->domain_lo.array()).all() &&
         (hi.array() <= m_impl->domain_hi.array()).all();
}

}  // namespace subgrade::world::bullet
