#include "world/dem_world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "world/bullet/collision_adapter.hpp"
#include "world/integrator.hpp"

namespace subgrade::world {

namespace {

bool finiteVec(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

void checkFinite(Problems& pr, const char* name, const Vec3& v) {
  if (!finiteVec(v)) pr.add(std::string(name) + " has a non-finite component: allowed finite");
}

}  // namespace

std::vector<std::string> validate(const WorldSettings& s) {
  Problems pr;
  requirePositive(pr, "dt [s]", s.dt);
  requirePositive(pr, "verlet_distance [m]", s.verlet_distance);
  requirePositive(pr, "max_overlap_fraction [-]", s.max_overlap_fraction);
  checkFinite(pr, "gravity [m/s^2]", s.gravity);
  if (s.threads < 1 || s.threads > 256)
    pr.add("threads = " + std::to_string(s.threads) + " is invalid: allowed 1 to 256");
  if (s.parallel_threshold < 1)
    pr.add("parallel_threshold = " + std::to_string(s.parallel_threshold) +
           " is invalid: allowed >= 1");
  if (s.critical_dt_interval < 0)
    pr.add("critical_dt_interval = " + std::to_string(s.critical_dt_interval) +
           " is invalid: allowed >= 0 (0 = never)");
  return pr.items();
}

DemWorld::DemWorld(const WorldSettings& settings) : m_settings(settings) {
  Problems pr;
  pr.addAll(validate(settings), "world: ");
  pr.throwIfAny();
}

DemWorld::~DemWorld() = default;

BodyId DemWorld::pushBody(ShapeKind kind, const Vec3& x, const Quat& q, MaterialId mat,
                          const DofMask& d) {
  if (mat < 0)
    throw InputError({"material id = " + std::to_string(mat) + " is invalid: allowed >= 0"});
  const BodyId id = m_bodies.push(kind, x, q, mat, d);
  // The broadphase registers the new body at the next step (ensureBroadphase): alone if the sweep
  // and prune has room for it inside its domain, else it is built anew for all bodies (Bullet only
  // asserts on overflow). Contact histories survive either way: they are keyed by body pair.
  m_pairs_need_rebuild = true;
  return id;
}

BodyId DemWorld::addSphere(const SphereDef& def) {
  Problems pr;
  requirePositive(pr, "sphere radius [m]", def.radius);
  requirePositive(pr, "sphere density [kg/m^3]", def.density);
  checkFinite(pr, "sphere position [m]", def.position);
  checkFinite(pr, "sphere velocity [m/s]", def.velocity);
  pr.throwIfAny();
  const BodyId id =
      pushBody(ShapeKind::Sphere, def.position, Quat::Identity(), def.material, def.dofs);
  BodyStore& b = m_bodies;
  const double r = def.radius;
  const double m = def.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double I = 0.4 * m * r * r;
  b.mass[id] = m;
  b.inv_mass[id] = def.dofs.linear.isZero() ? 0.0 : 1.0 / m;
  b.radius[id] = r;
  b.bound_radius[id] = r;
  b.inertia_body[id] = Mat3::Identity() * I;
  b.inv_inertia_free[id] = Mat3::Identity() / I;
  b.inv_inertia_body[id] = def.dofs.angular.isZero() ? Mat3::Zero() : b.inv_inertia_free[id];
  b.inv_inertia_sphere[id] = b.inv_inertia_body[id](0, 0);
  b.vel_half[id] = def.velocity.cwiseProduct(def.dofs.linear);
  b.angvel_half[id] = def.angular_velocity.cwiseProduct(def.dofs.angular);
  return id;
}

BodyId DemWorld::addBox(const BoxDef& def) {
  Problems pr;
  requirePositive(pr, "box half_extents.x [m]", def.half_extents.x());
  requirePositive(pr, "box half_extents.y [m]", def.half_extents.y());
  requirePositive(pr, "box half_extents.z [m]", def.half_extents.z());
  requirePositive(pr, "box mass [kg]", def.mass);
  checkFinite(pr, "box position [m]", def.position);
  pr.throwIfAny();
  const BodyId id = pushBody(ShapeKind::Box, def.position, def.orientation, def.material, def.dofs);
  BodyStore& b = m_bodies;
  const Vec3& h = def.half_extents;
  const double m = def.mass;
  b.mass[id] = m;
  b.inv_mass[id] = def.dofs.linear.isZero() ? 0.0 : 1.0 / m;
  b.half[id] = h;
  b.bound_radius[id] = h.norm();
  const Vec3 I(m / 3.0 * (h.y() * h.y() + h.z() * h.z()), m / 3.0 * (h.x() * h.x() + h.z() * h.z()),
               m / 3.0 * (h.x() * h.x() + h.y() * h.y()));
  b.inertia_body[id] = I.asDiagonal();
  b.inv_inertia_free[id] = I.cwiseInverse().asDiagonal();
  b.inv_inertia_body[id] = def.dofs.angular.isZero() ? Mat3::Zero() : b.inv_inertia_free[id];
  return id;
}

BodyId DemWorld::addMesh(const MeshDef& def) {
  Problems pr;
  if (!def.mesh || def.mesh->triangles.empty()) pr.add("mesh: no triangles");
  requirePositive(pr, "mesh mass [kg]", def.mass);
  requirePositive(pr, "mesh bounding_radius [m]", def.bounding_radius);
  checkFinite(pr, "mesh position [m]", def.position);
  if (!def.inertia.allFinite() || def.inertia.determinant() <= 0.0)
    pr.add("mesh inertia [kg m^2]: not a positive definite tensor");
  pr.throwIfAny();
  const BodyId id =
      pushBody(ShapeKind::Mesh, def.position, def.orientation, def.material, def.dofs);
  BodyStore& b = m_bodies;
  b.mass[id] = def.mass;
  b.inv_mass[id] = def.dofs.linear.isZero() ? 0.0 : 1.0 / def.mass;
  b.bound_radius[id] = def.bounding_radius;
  b.inertia_body[id] = def.inertia;
  b.inv_inertia_free[id] = def.inertia.inverse();
  b.inv_inertia_body[id] = def.dofs.angular.isZero() ? Mat3::Zero() : b.inv_inertia_free[id];
  b.mesh_index[id] = static_cast<int>(b.meshes.size());
  b.meshes.push_back(std::make_unique<TriangleMesh>(*def.mesh));
  return id;
}

void DemWorld::setContactModel(MaterialId a, MaterialId b, const ContactModel& model) {
  if (a < 0 || b < 0) throw InputError({"material ids must be >= 0"});
  {
    Problems pr;
    if (model.kind == ContactModel::Kind::Linear)
      pr.addAll(rheology::validate(model.linear), "linear contact: ");
    if (model.kind == ContactModel::Kind::HertzMindlin)
      pr.addAll(rheology::validate(model.hertz), "Hertz-Mindlin contact: ");
    pr.throwIfAny();
  }
  m_models.set(a, b, model);
  m_pairs_need_rebuild = true;
}

namespace {
class LambdaCallback final : public PreIntegrationCallback {
 public:
  explicit LambdaCallback(std::function<void(DemWorld&)> fn) : m_fn(std::move(fn)) {}
  void apply(DemWorld& w) override { m_fn(w); }

 private:
  std::function<void(DemWorld&)> m_fn;
};
}  // namespace

void DemWorld::addCallback(std::function<void(DemWorld&)> fn) {
  emplaceCallback<LambdaCallback>(std::move(fn));
}

void DemWorld::addObserver(std::function<void(const DemWorld&)> fn) {
  m_observers.push_back(std::move(fn));
}

void DemWorld::setTimeStep(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0))
    throw InputError({"dt [s] = " + formatValue(dt) + " is invalid: allowed finite > 0"});
  m_settings.dt = dt;
}

void DemWorld::setPosition(BodyId i, const Vec3& x) {
  m_bodies.pos[i] = x;
  m_bodies.pos_prev[i] = x;
  m_pairs_need_rebuild = true;
}

void DemWorld::setVelocity(BodyId i, const Vec3& v) {
  m_bodies.vel_half[i] = v.cwiseProduct(m_bodies.dofs[i].linear);
  m_bodies.acc[i].setZero();
}

void DemWorld::setDofs(BodyId i, const DofMask& d) {
  m_bodies.setDofs(i, d);
  // Candidates of two immovable bodies were dropped at the last rebuild: a body released next to
  // one needs that pair now, not once something has moved half a skin.
  m_pairs_need_rebuild = true;
}

// ----------------------------------------------------------------------------------------
// The step. Phases in the paper's order (§2.1, a-e), then observers.
// ----------------------------------------------------------------------------------------
StepReport DemWorld::step() {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  // (a) gravity and persistent forces are set in the gather (d), which overwrites the forces.
  const auto t0 = Clock::now();
  prepareCandidates();  // (b) candidate pairs from Bullet's broadphase, when some body moved half a
                        // skin
  const auto t1 = Clock::now();
  computePairLoads();  // (b, c) exact geometry and the contact laws per candidate pair
  const auto t2 = Clock::now();
  gatherForces();  // (a, d) per body: gravity + persistent + its pairs' loads, in a fixed order
  const auto t3 = Clock::now();
  runCallbacks();  // pre-integration callbacks: Burgers supports, prescribed loads
  const auto t4 = Clock::now();
  integrate();  // (e) velocity Verlet with blocked degrees of freedom; health and skin flags
  const auto t5 = Clock::now();
  runObservers();  // outputs see positions at time() and forces at forceTime()
  const auto t6 = Clock::now();
  StepReport report = checkHealth();  // non-finite state, overlap, critical time step
  const auto t7 = Clock::now();
  m_times.rebuild += seconds(t0, t1);
  m_times.pairs += seconds(t1, t2);
  m_times.gather += seconds(t2, t3);
  m_times.callbacks += seconds(t3, t4);
  m_times.integrate += seconds(t4, t5);
  m_times.observers += seconds(t5, t6);
  m_times.health += seconds(t6, t7);
  ++m_times.steps;
  return report;
}

void DemWorld::prepareCandidates() {
  ensureBroadphase();
  if (needsRebuild()) {
    rebuildCandidates();
    ++m_times.rebuilds;
  }
}

void DemWorld::registerWithBroadphase(BodyId i) {
  const BodyStore& b = m_bodies;
  switch (b.kind[i]) {
    case ShapeKind::Sphere:
      m_collision->addSphere(i, b.radius[i], b.pos[i]);
      break;
    case ShapeKind::Box:
      m_collision->addBox(i, b.half[i], b.pos[i], b.rot[i]);
      break;
    case ShapeKind::Mesh:
      m_collision->addMesh(i, *b.meshes[b.mesh_index[i]], b.pos[i], b.rot[i]);
      break;
  }
}

void DemWorld::ensureBroadphase() {
  if (m_collision && m_collision->bodyCount() == bodyCount()) return;
  const BodyStore& b = m_bodies;
  if (m_collision) {
    // Bodies added since the broadphase was built (the plate, placed on a settled layer).
    const int first = m_collision->bodyCount();
    Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    const Vec3 pad = Vec3::Constant(m_settings.verlet_distance);
    for (int i = first; i < bodyCount(); ++i) {
      lo = lo.cwiseMin(b.pos[i] - Vec3::Constant(b.bound_radius[i]) - pad);
      hi = hi.cwiseMax(b.pos[i] + Vec3::Constant(b.bound_radius[i]) + pad);
    }
    if (m_collision->canAdd(bodyCount() - first, lo, hi)) {
      for (int i = first; i < bodyCount(); ++i) registerWithBroadphase(i);
      m_pairs_need_rebuild = true;
      return;
    }
    m_broadphase_runs_before += m_collision->broadphaseRuns();
    m_collision.reset();
  }
  Vec3 lo = m_settings.domain_min, hi = m_settings.domain_max;
  if ((lo.array() > hi.array()).any()) {
    lo = Vec3::Constant(kInf);
    hi = Vec3::Constant(-kInf);
    for (int i = 0; i < bodyCount(); ++i) {
      lo = lo.cwiseMin(b.pos[i] - Vec3::Constant(b.bound_radius[i]));
      hi = hi.cwiseMax(b.pos[i] + Vec3::Constant(b.bound_radius[i]));
    }
    if (bodyCount() == 0) lo = hi = Vec3::Zero();
    const Vec3 pad = ((hi - lo) * 0.5).cwiseMax(Vec3::Constant(1.0));
    lo -= pad;
    hi += pad;
  }
  // The broadphase's two halves split along the axis least aligned with gravity (x when level).
  const Vec3 ga = m_settings.gravity.cwiseAbs();
  const int split_axis = ga.x() <= ga.y() && ga.x() <= ga.z() ? 0 : ga.y() <= ga.z() ? 1 : 2;
  // Room for a quarter more bodies (at least 1024: the plate joins a settled layer) before the
  // broadphase is built anew; each half reserves handles for all of them.
  const int room = bodyCount() + std::max(bodyCount() / 4, 1024);
  m_collision = std::make_unique<bullet::CollisionAdapter>(lo, hi, room, split_axis);
  for (int i = 0; i < bodyCount(); ++i) registerWithBroadphase(i);
  m_pairs_need_rebuild = true;
}

bool DemWorld::needsRebuild() const {
  // The half-skin test runs inside integrate (one pass over the bodies instead of two).
  return m_pairs_need_rebuild || m_skin_exceeded;
}

void DemWorld::rebuildCandidates() {
  const int n = bodyCount();
  BodyStore& b = m_bodies;
  const int bp_threads = n >= m_settings.parallel_threshold ? m_settings.threads : 1;
  m_collision->setPoses(b.pos.data(), b.rot.data(), n, bp_threads);
  m_collision->candidatePairs(0.5 * m_settings.verlet_distance, m_candidates.broadphasePairs(),
                              bp_threads);
  m_candidates.rebuild(b, m_models, m_settings.verlet_distance, m_settings.threads,
                       m_settings.parallel_threshold);
  m_pair_loop.resize(m_candidates.size());
  m_partition.cut(static_cast<int>(m_candidates.size()), m_settings.threads,
                  m_settings.parallel_threshold);
  m_partition.assignBodies(m_candidates, n);
  // A body without pairs: the pair loop skips its record, and its contact loads stay zero until it
  // has some.
  for (int i = 0; i < n; ++i) {
    if (m_partition.chunkOf(i) != PairPartition::kNoChunk) continue;
    b.contact_force[i].setZero();
    b.contact_torque[i].setZero();
  }
  b.pos_at_rebuild = b.pos;
  b.rot_at_rebuild = b.rot;
  m_pairs_need_rebuild = false;
  m_skin_exceeded = false;
}

void DemWorld::computePairLoads() {
  m_restored_normal.clear();
  // Last step's callback torques: a body with pairs has its sums cleared by the pair loop, one
  // without here.
  m_bodies.clearCallbackTorques();
  m_pair_loop.run(m_bodies, m_candidates, m_partition, m_models, *m_collision, m_settings.dt,
                  m_settings.threads, m_settings.parallel_threshold);
}

void DemWorld::gatherForces() {
  m_pair_loop.gather(m_bodies, m_candidates, m_partition, m_settings.gravity, m_settings.threads,
                     m_settings.parallel_threshold);
}

void DemWorld::runCallbacks() {
  for (auto& cb : m_callbacks) cb->apply(*this);
}

void DemWorld::integrate() {
  const IntegrationFlags flags =
      world::integrate(m_bodies, m_settings.dt, !m_started, 0.5 * m_settings.verlet_distance,
                       m_settings.threads, m_settings.parallel_threshold);
  m_nonfinite = flags.nonfinite;
  m_skin_exceeded = flags.skin_exceeded;
  m_started = true;
  m_force_time = m_time;
  m_time += m_settings.dt;
  ++m_steps;
}

void DemWorld::runObservers() {
  for (auto& ob : m_observers) ob(*this);
}

HealthInputs DemWorld::healthInputs() const {
  return HealthInputs{m_bodies,    m_candidates, m_models,    m_pair_loop, m_collision.get(),
                      m_callbacks, m_settings,   m_nonfinite, m_time,      m_force_time,
                      m_steps};
}

StepReport DemWorld::checkHealth() { return m_health.check(healthInputs()); }

std::vector<ContactInfo> DemWorld::contacts() const {
  std::vector<ContactInfo> out;
  const CandidateList::Pairs& pairs = m_candidates.pairs();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!m_candidates.touch()[k]) continue;
    ContactInfo c{pairs[k].a, pairs[k].b};
    if (m_pair_loop.valid()) {
      const ContactGeometry g = pairGeometry(k);
      c.point = g.point;
      c.normal = g.normal;
      c.overlap = g.overlap;
      c.force = m_pair_loop.pairForce(k);
    } else if (k < m_restored_normal.size()) {
      c.normal = m_restored_normal[k];  // restored, not yet evaluated: only the normal is known
    }
    out.push_back(c);
  }
  return out;
}

double DemWorld::contactForceMagnitudeSum() const {
  double sum = 0.0;
  if (!m_pair_loop.valid()) return 0.0;
  for (size_t k = 0; k < m_candidates.size(); ++k)
    if (m_candidates.touch()[k]) sum += m_pair_loop.pairForce(k).norm();
  return sum;
}

long DemWorld::broadphaseLateInsertions() const {
  return m_collision ? m_collision->lateInsertions() : 0;
}

long DemWorld::broadphaseRuns() const {
  return m_broadphase_runs_before + (m_collision ? m_collision->broadphaseRuns() : 0);
}

double DemWorld::kineticEnergy() const {
  const BodyStore& b = m_bodies;
  double e = 0.0;
  for (int i = 0; i < bodyCount(); ++i) {
    if (b.inv_mass[i] > 0.0) e += 0.5 * b.mass[i] * velocityAtForces(i).squaredNorm();
    const Vec3& w = b.angvel_half[i];
    if (!b.inv_inertia_body[i].isZero()) {
      const Mat3 R = b.rot[i].toRotationMatrix();
      e += 0.5 * w.dot(R * b.inertia_body[i] * R.transpose() * w);
    }
  }
  return e;
}

}  // namespace subgrade::world
