// The Bullet adapter. Bullet does the broadphase (32-bit sweep and prune, over AABBs we set
// ourselves with the neighbour skin, so no game-tuned margin or gContactBreakingThreshold
// inflates them) and the sphere-triangle narrowphase for meshes. Sphere-sphere and sphere-box
// geometry is computed by the world in double precision from its own state.
#include "world/bullet/collision_adapter.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <unordered_map>

#include "core/error.hpp"
#include "core/mesh.hpp"

namespace subgrade::world::bullet {

namespace {
btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 fromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btQuaternion toBt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }

constexpr int kGroupSphere = 1;
constexpr int kGroupOther = 2;
}  // namespace

struct CollisionAdapter::Impl {
  // Order matters for destruction: objects before the world, the world before its parts.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  bt32BitAxisSweep3 broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> mesh_arrays;
  std::vector<std::vector<btScalar>> mesh_vertices;
  std::vector<std::vector<int>> mesh_indices;
  std::vector<Vec3> positions;
  std::vector<Quat> rotations;
  long runs = 0;
  // Per sphere-mesh pair: a cached collision algorithm (created on the pair's first query,
  // freed when the pair leaves the candidate list).
  std::unordered_map<std::uint64_t, btCollisionAlgorithm*> mesh_algos;
  std::vector<bool> is_mesh;

  static std::uint64_t key(BodyId mesh, BodyId sphere) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(mesh)) << 32) | static_cast<std::uint32_t>(sphere);
  }
  void freeAlgo(btCollisionAlgorithm* a) {
    a->~btCollisionAlgorithm();
    dispatcher.freeCollisionAlgorithm(a);
  }

  Impl(const Vec3& lo, const Vec3& hi, int max_bodies)
      : broadphase(toBt(lo), toBt(hi), static_cast<unsigned>(std::max(max_bodies, 16)), nullptr,
                   /*disableRaycastAccelerator=*/true) {}

  ~Impl() {
    for (auto& [k, a] : mesh_algos) freeAlgo(a);
    for (auto& o : objects) world.removeCollisionObject(o.get());
  }

  void add(BodyId id, std::unique_ptr<btCollisionShape> shape, bool sphere, const Vec3& pos, const Quat& rot,
           bool shape_is_mesh = false) {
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
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(obj));
    is_mesh.push_back(shape_is_mesh);
    positions.push_back(pos);
    rotations.push_back(rot);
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
  m_impl->add(id, std::move(shape), false, position, orientation, true);
}

void CollisionAdapter::setPose(BodyId id, const Vec3& position, const Quat& orientation) {
  btTransform tr;
  tr.setOrigin(toBt(position));
  tr.setRotation(toBt(orientation));
  m_impl->objects[id]->setWorldTransform(tr);
  m_impl->positions[id] = position;
  m_impl->rotations[id] = orientation;
}

void CollisionAdapter::candidatePairs(double margin, std::vector<std::pair<BodyId, BodyId>>& out) {
  Impl& m = *m_impl;
  const btVector3 pad(margin, margin, margin);
  for (auto& obj : m.objects) {
    btVector3 lo, hi;
    obj->getCollisionShape()->getAabb(obj->getWorldTransform(), lo, hi);
    m.broadphase.setAabb(obj->getBroadphaseHandle(), lo - pad, hi + pad, &m.dispatcher);
  }
  m.broadphase.calculateOverlappingPairs(&m.dispatcher);
  ++m.runs;
  const btBroadphasePairArray& pairs = m.broadphase.getOverlappingPairCache()->getOverlappingPairArray();
  out.clear();
  out.reserve(static_cast<size_t>(pairs.size()));
  for (int k = 0; k < pairs.size(); ++k) {
    const auto* o0 = static_cast<const btCollisionObject*>(pairs[k].m_pProxy0->m_clientObject);
    const auto* o1 = static_cast<const btCollisionObject*>(pairs[k].m_pProxy1->m_clientObject);
    BodyId a = o0->getUserIndex(), b = o1->getUserIndex();
    if (a > b) std::swap(a, b);
    out.emplace_back(a, b);
  }
  // Drop cached mesh algorithms of pairs that left the candidate list.
  if (!m.mesh_algos.empty()) {
    std::vector<std::uint64_t> live;
    for (const auto& [a, b] : out) {
      if (m.is_mesh[a]) live.push_back(Impl::key(a, b));
      if (m.is_mesh[b]) live.push_back(Impl::key(b, a));
    }
    std::sort(live.begin(), live.end());
    for (auto it = m.mesh_algos.begin(); it != m.mesh_algos.end();) {
      if (std::binary_search(live.begin(), live.end(), it->first)) {
        ++it;
      } else {
        m.freeAlgo(it->second);
        it = m.mesh_algos.erase(it);
      }
    }
  }
}

bool CollisionAdapter::meshContact(BodyId mesh, BodyId sphere, MeshContactPoint& out) {
  Impl& m = *m_impl;
  btCollisionObject* om = m.objects[mesh].get();
  btCollisionObject* os = m.objects[sphere].get();
  btCollisionObjectWrapper wm(nullptr, om->getCollisionShape(), om, om->getWorldTransform(), -1, -1);
  btCollisionObjectWrapper ws(nullptr, os->getCollisionShape(), os, os->getWorldTransform(), -1, -1);
  btCollisionAlgorithm*& algo = m.mesh_algos[Impl::key(mesh, sphere)];
  if (!algo) algo = m.dispatcher.findAlgorithm(&ws, &wm, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  // Fresh contact points at the current poses: clear what the manifolds kept from last step.
  btManifoldArray manifolds;
  algo->getAllContactManifolds(manifolds);
  for (int k = 0; k < manifolds.size(); ++k) manifolds[k]->clearManifold();
  btManifoldResult result(&ws, &wm);
  btDispatcherInfo info;
  algo->processCollision(&ws, &wm, info, &result);
  manifolds.resize(0);
  algo->getAllContactManifolds(manifolds);
  double deepest = 0.0;
  bool found = false;
  for (int k = 0; k < manifolds.size(); ++k) {
    const btPersistentManifold* pm = manifolds[k];
    const bool sphere_is_0 = pm->getBody0() == os;
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      const btManifoldPoint& pt = pm->getContactPoint(c);
      const double depth = -pt.getDistance();
      if (depth <= deepest) continue;
      deepest = depth;
      found = true;
      // Bullet's normal points from body 1 towards body 0 (normalOnB, on B).
      Vec3 n = fromBt(pt.m_normalWorldOnB);
      if (!sphere_is_0) n = -n;  // we want mesh -> sphere
      out.normal = n;
      out.overlap = depth;
      // Middle of the overlap: the sphere's deepest point moved back by half the depth.
      out.point = m.positions[sphere] - n * (static_cast<const btSphereShape*>(os->getCollisionShape())->getRadius() - 0.5 * depth);
    }
  }
  return found;
}

long CollisionAdapter::broadphaseRuns() const { return m_impl->runs; }

}  // namespace subgrade::world::bullet
