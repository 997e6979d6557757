// The Bullet adapter. Bullet does the broadphase (32-bit sweep and prune, over AABBs we set
// ourselves with the neighbour skin, so no game-tuned margin or gContactBreakingThreshold
// inflates them) and, for meshes, the BVH query for the triangles near a sphere. Distances are
// computed in double from our own state (Bullet's sphere-triangle algorithm is allocated per
// triangle per call from a pool that is not thread-safe: measured as the bottleneck of the plate).
#include "world/bullet/collision_adapter.hpp"

#include <btBulletCollisionCommon.h>

#include <algorithm>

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
  Vec3 domain_lo, domain_hi;
  int capacity;
  Impl(const Vec3& lo, const Vec3& hi, int max_bodies)
      : broadphase(toBt(lo), toBt(hi), static_cast<unsigned>(std::max(max_bodies, 16)), nullptr,
                   /*disableRaycastAccelerator=*/true),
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
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(obj));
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
  m_impl->add(id, std::move(shape), false, position, orientation);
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
