#include "world/dem_world.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

#include <omp.h>

#include "core/error.hpp"
#include "core/mesh.hpp"
#include "world/bullet/collision_adapter.hpp"
#include "world/contact_geometry.hpp"
#include "core/parallel.hpp"

namespace subgrade::world {

using rheology::ContactHistory;
using rheology::ContactKinematics;
using rheology::ContactLoad;

namespace {

bool finiteVec(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void checkFinite(Problems& pr, const char* name, const Vec3& v) {
  if (!finiteVec(v)) pr.add(std::string(name) + " has a non-finite component: allowed finite");
}

std::uint64_t pairKey(BodyId a, BodyId b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

bool isFree(const DofMask& d) { return (d.linear.array() == 1.0).all() && (d.angular.array() == 1.0).all(); }

/// Rotation angle between two unit quaternions [rad].
double angleBetween(const Quat& a, const Quat& b) { return a.angularDistance(b); }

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
    pr.add("parallel_threshold = " + std::to_string(s.parallel_threshold) + " is invalid: allowed >= 1");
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
  if (mat < 0) throw InputError({"material id = " + std::to_string(mat) + " is invalid: allowed >= 0"});
  const BodyId id = static_cast<BodyId>(m_kind.size());
  m_kind.push_back(kind);
  m_material.push_back(mat);
  m_pos.push_back(x);
  m_pos_prev.push_back(x);
  m_vel_half.push_back(Vec3::Zero());
  m_acc.push_back(Vec3::Zero());
  m_angvel_half.push_back(Vec3::Zero());
  m_angacc.push_back(Vec3::Zero());
  m_rot.push_back(q.normalized());
  m_force.push_back(Vec3::Zero());
  m_contact_force.push_back(Vec3::Zero());
  m_contact_torque.push_back(Vec3::Zero());
  m_persistent_force.push_back(Vec3::Zero());
  m_mass.push_back(0.0);
  m_inv_mass.push_back(0.0);
  m_radius.push_back(0.0);
  m_bound_radius.push_back(0.0);
  m_half.push_back(Vec3::Zero());
  m_inertia_body.push_back(Mat3::Zero());
  m_inv_inertia_body.push_back(Mat3::Zero());
  m_inv_inertia_free.push_back(Mat3::Zero());
  m_inv_inertia_sphere.push_back(0.0);
  m_dofs.push_back(d);
  m_dof_free.push_back(isFree(d) ? 1 : 0);
  m_pos_at_rebuild.push_back(x);
  m_rot_at_rebuild.push_back(q.normalized());
  m_mesh_index.push_back(-1);
  // The broadphase registers the new body at the next step (ensureBroadphase): alone if the sweep
  // and prune has room for it inside its domain, else it is built anew for all bodies (Bullet only
  // asserts on overflow). Contact histories survive either way: they are keyed by body pair.
  m_candidates.clear();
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
  const BodyId id = pushBody(ShapeKind::Sphere, def.position, Quat::Identity(), def.material, def.dofs);
  const double r = def.radius;
  const double m = def.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double I = 0.4 * m * r * r;
  m_mass[id] = m;
  m_inv_mass[id] = def.dofs.linear.isZero() ? 0.0 : 1.0 / m;
  m_radius[id] = r;
  m_bound_radius[id] = r;
  m_inertia_body[id] = Mat3::Identity() * I;
  m_inv_inertia_free[id] = Mat3::Identity() / I;
  m_inv_inertia_body[id] = def.dofs.angular.isZero() ? Mat3::Zero() : m_inv_inertia_free[id];
  m_inv_inertia_sphere[id] = m_inv_inertia_body[id](0, 0);
  m_vel_half[id] = def.velocity.cwiseProduct(def.dofs.linear);
  m_angvel_half[id] = def.angular_velocity.cwiseProduct(def.dofs.angular);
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
  const Vec3& h = def.half_extents;
  const double m = def.mass;
  m_mass[id] = m;
  m_inv_mass[id] = def.dofs.linear.isZero() ? 0.0 : 1.0 / m;
  m_half[id] = h;
  m_bound_radius[id] = h.norm();
  const Vec3 I(m / 3.0 * (h.y() * h.y() + h.z() * h.z()), m / 3.0 * (h.x() * h.x() + h.z() * h.z()),
               m / 3.0 * (h.x() * h.x() + h.y() * h.y()));
  m_inertia_body[id] = I.asDiagonal();
  m_inv_inertia_free[id] = I.cwiseInverse().asDiagonal();
  m_inv_inertia_body[id] = def.dofs.angular.isZero() ? Mat3::Zero() : m_inv_inertia_free[id];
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
  const BodyId id = pushBody(ShapeKind::Mesh, def.position, def.orientation, def.material, def.dofs);
  m_mass[id] = def.mass;
  m_inv_mass[id] = def.dofs.linear.isZero() ? 0.0 : 1.0 / def.mass;
  m_bound_radius[id] = def.bounding_radius;
  m_inertia_body[id] = def.inertia;
  m_inv_inertia_free[id] = def.inertia.inverse();
  m_inv_inertia_body[id] = def.dofs.angular.isZero() ? Mat3::Zero() : m_inv_inertia_free[id];
  m_mesh_index[id] = static_cast<int>(m_meshes.size());
  m_meshes.push_back(std::make_unique<TriangleMesh>(*def.mesh));
  return id;
}

void DemWorld::setContactModel(MaterialId a, MaterialId b, const ContactModel& model) {
  if (a < 0 || b < 0) throw InputError({"material ids must be >= 0"});
  {
    Problems pr;
    if (model.kind == ContactModel::Kind::Linear) pr.addAll(rheology::validate(model.linear), "linear contact: ");
    if (model.kind == ContactModel::Kind::HertzMindlin) pr.addAll(rheology::validate(model.hertz), "Hertz-Mindlin contact: ");
    pr.throwIfAny();
  }
  const int n = std::max({m_n_materials, a + 1, b + 1});
  if (n != m_n_materials) {
    std::vector<ContactModel> grown(static_cast<size_t>(n * n));
    for (int i = 0; i < m_n_materials; ++i)
      for (int j = 0; j < m_n_materials; ++j) grown[i * n + j] = m_models[i * m_n_materials + j];
    m_models = std::move(grown);
    m_n_materials = n;
  }
  m_models[a * n + b] = model;
  m_models[b * n + a] = model;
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
  m_pos[i] = x;
  m_pos_prev[i] = x;
  m_pairs_need_rebuild = true;
}

void DemWorld::setVelocity(BodyId i, const Vec3& v) {
  m_vel_half[i] = v.cwiseProduct(m_dofs[i].linear);
  m_acc[i].setZero();
}

void DemWorld::setDofs(BodyId i, const DofMask& d) {
  m_dofs[i] = d;
  m_dof_free[i] = isFree(d) ? 1 : 0;
  m_inv_mass[i] = d.linear.isZero() ? 0.0 : 1.0 / m_mass[i];
  // The inverse computed when the body was added: recomputing it (a cofactor inverse) could differ
  // in the last bit, and a run restored from a checkpoint would drift from the original.
  m_inv_inertia_body[i] = d.angular.isZero() ? Mat3::Zero() : m_inv_inertia_free[i];
  if (m_kind[i] == ShapeKind::Sphere) m_inv_inertia_sphere[i] = m_inv_inertia_body[i](0, 0);
  m_vel_half[i] = m_vel_half[i].cwiseProduct(d.linear);
  m_acc[i] = m_acc[i].cwiseProduct(d.linear);
  m_angvel_half[i] = m_angvel_half[i].cwiseProduct(d.angular);
  // Candidates of two immovable bodies were dropped at the last rebuild: a body released next to
  // one needs that pair now, not once something has moved half a skin.
  m_pairs_need_rebuild = true;
}

// ----------------------------------------------------------------------------------------
// The step. Phases in the paper's order (§2.1, a-e), then observers.
// ----------------------------------------------------------------------------------------
StepReport DemWorld::step() {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  // (a) gravity and persistent forces are set in the gather (d), which overwrites the forces.
  const auto t0 = Clock::now();
  prepareCandidates();    // (b) candidate pairs from Bullet's broadphase, when some body moved half a skin
  const auto t1 = Clock::now();
  computePairLoads();     // (b, c) exact geometry and the contact laws per candidate pair
  const auto t2 = Clock::now();
  gatherForces();         // (a, d) per body: gravity + persistent + its pairs' loads, in a fixed order
  const auto t3 = Clock::now();
  runCallbacks();         // pre-integration callbacks: Burgers supports, prescribed loads
  const auto t4 = Clock::now();
  integrate();            // (e) velocity Verlet with blocked degrees of freedom; health and skin flags
  const auto t5 = Clock::now();
  runObservers();         // outputs see positions at time() and forces at forceTime()
  const auto t6 = Clock::now();
  StepReport report = checkHealth();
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
  switch (m_kind[i]) {
    case ShapeKind::Sphere: m_collision->addSphere(i, m_radius[i], m_pos[i]); break;
    case ShapeKind::Box: m_collision->addBox(i, m_half[i], m_pos[i], m_rot[i]); break;
    case ShapeKind::Mesh: m_collision->addMesh(i, *m_meshes[m_mesh_index[i]], m_pos[i], m_rot[i]); break;
  }
}

void DemWorld::ensureBroadphase() {
  if (m_collision && m_collision->bodyCount() == bodyCount()) return;
  if (m_collision) {
    // Bodies added since the broadphase was built (the plate, placed on a settled layer).
    const int first = m_collision->bodyCount();
    Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    const Vec3 pad = Vec3::Constant(m_settings.verlet_distance);
    for (int i = first; i < bodyCount(); ++i) {
      lo = lo.cwiseMin(m_pos[i] - Vec3::Constant(m_bound_radius[i]) - pad);
      hi = hi.cwiseMax(m_pos[i] + Vec3::Constant(m_bound_radius[i]) + pad);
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
      lo = lo.cwiseMin(m_pos[i] - Vec3::Constant(m_bound_radius[i]));
      hi = hi.cwiseMax(m_pos[i] + Vec3::Constant(m_bound_radius[i]));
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
  const int bp_threads = n >= m_settings.parallel_threshold ? m_settings.threads : 1;
  m_collision->setPoses(m_pos.data(), m_rot.data(), n, bp_threads);
  m_collision->candidatePairs(0.5 * m_settings.verlet_distance, m_candidates, bp_threads);
  // Canonical order: a non-sphere is always body a. Then sorted by (a, b), the order of the pair
  // loop, in O(pairs): a counting sort by a, then each body's few pairs by b (keys are unique, so
  // the order is the one a full sort would give). The filter then reads body a's data in id order
  // and b's nearby: a cache-friendly pass.
  m_bucket.assign(static_cast<size_t>(n) + 1, 0);
  for (auto& [a, b] : m_candidates) {
    if (m_kind[a] == ShapeKind::Sphere && m_kind[b] != ShapeKind::Sphere) std::swap(a, b);
    ++m_bucket[a + 1];
  }
  for (int i = 0; i < n; ++i) m_bucket[i + 1] += m_bucket[i];
  m_sorted_candidates.resize(m_candidates.size());
  m_inc_fill.assign(m_bucket.begin(), m_bucket.end() - 1);
  for (const auto& p : m_candidates) m_sorted_candidates[m_inc_fill[p.first]++] = p;
  // Pairs without a contact model are dropped, and so are pairs of two immovable bodies.
  const auto keep = [&](BodyId a, BodyId b) {
    if (m_n_materials == 0 || m_material[a] >= m_n_materials || m_material[b] >= m_n_materials) return false;
    if (m_models[m_material[a] * m_n_materials + m_material[b]].kind == ContactModel::Kind::None) return false;
    if (m_inv_mass[a] == 0.0 && m_inv_mass[b] == 0.0 && m_inv_inertia_body[a].isZero() &&
        m_inv_inertia_body[b].isZero())
      return false;
    // Two spheres whose surfaces are a skin or more apart cannot touch before the next rebuild:
    // each moves at most half a skin first. The broadphase's padded boxes also pair their
    // corners (about 30 % of a dense bed's candidates never touch); a Verlet list keeps only the
    // pairs within the skin. The 1 % margin covers the rounding of the two tests.
    if (m_kind[a] == ShapeKind::Sphere && m_kind[b] == ShapeKind::Sphere) {
      const double reach = m_radius[a] + m_radius[b] + 1.01 * m_settings.verlet_distance;
      return (m_pos[b] - m_pos[a]).squaredNorm() < reach * reach;
    }
    return true;
  };
  // Per body a, in parallel: its pairs sorted by b and the filter's verdicts; then the kept ones
  // in order.
  m_keep.resize(m_sorted_candidates.size());
  parallelFor(n, m_settings.threads, m_settings.parallel_threshold, [&](int i) {
    const auto first = m_sorted_candidates.begin() + m_bucket[i], last = m_sorted_candidates.begin() + m_bucket[i + 1];
    if (last - first > 1) std::sort(first, last, [](const auto& p, const auto& q) { return p.second < q.second; });
    for (int k = m_bucket[i]; k < m_bucket[i + 1]; ++k)
      m_keep[k] = keep(m_sorted_candidates[k].first, m_sorted_candidates[k].second) ? 1 : 0;
  });
  m_candidates.clear();
  for (size_t k = 0; k < m_sorted_candidates.size(); ++k)
    if (m_keep[k]) m_candidates.push_back(m_sorted_candidates[k]);
  // Carry the history and the touch flag of pairs that stay candidates (both lists sorted by key).
  std::swap(m_pairs, m_pairs_old);
  std::swap(m_touch, m_touch_old);
  const size_t nc = m_candidates.size();
  m_pairs.resize(nc);
  m_touch.resize(nc);
  // A merge of the two sorted lists, cut into one contiguous part per thread (each part finds
  // its start in the old list by bisection).
  const auto merge = [&](size_t k0, size_t k1) {
    if (k0 >= k1) return;
    const std::uint64_t key0 = pairKey(m_candidates[k0].first, m_candidates[k0].second);
    size_t j = static_cast<size_t>(
        std::lower_bound(m_pairs_old.begin(), m_pairs_old.end(), key0,
                         [](const Pair& p, std::uint64_t key) { return pairKey(p.a, p.b) < key; }) -
        m_pairs_old.begin());
    for (size_t k = k0; k < k1; ++k) {
      const auto [a, b] = m_candidates[k];
      const std::uint64_t key = pairKey(a, b);
      while (j < m_pairs_old.size() && pairKey(m_pairs_old[j].a, m_pairs_old[j].b) < key) ++j;
      m_pairs[k].a = a;
      m_pairs[k].b = b;
      const bool kept = j < m_pairs_old.size() && pairKey(m_pairs_old[j].a, m_pairs_old[j].b) == key;
      m_pairs[k].history = kept ? m_pairs_old[j].history : ContactHistory{};
      m_touch[k] = kept ? m_touch_old[j] : 0;
    }
  };
  const int parts = static_cast<int>(nc) >= m_settings.parallel_threshold ? m_settings.threads : 1;
  parallelFor(parts, parts, 1, [&](int t) { merge(nc * t / parts, nc * (t + 1) / parts); });
  const size_t np = m_pairs.size();
  m_pair_force.resize(np);
  m_pair_torque_a.resize(np);
  m_pair_torque_b.resize(np);
  // Incidence lists (CSR) so each body gathers its own pair forces: no atomics, and the sums
  // are in a fixed order, hence bitwise reproducible for any thread count.
  m_inc_start.assign(static_cast<size_t>(n) + 1, 0);
  for (const auto& p : m_pairs) {
    ++m_inc_start[p.a + 1];
    ++m_inc_start[p.b + 1];
  }
  for (int i = 0; i < n; ++i) m_inc_start[i + 1] += m_inc_start[i];
  m_inc.resize(2 * np);
  m_inc_is_b.resize(2 * np);
  std::vector<int>& fill = m_inc_fill;
  fill.assign(m_inc_start.begin(), m_inc_start.end() - 1);
  for (size_t k = 0; k < np; ++k) {
    const int ia = fill[m_pairs[k].a]++, ib = fill[m_pairs[k].b]++;
    m_inc[ia] = static_cast<int>(k);
    m_inc_is_b[ia] = 0;
    m_inc[ib] = static_cast<int>(k);
    m_inc_is_b[ib] = 1;
  }
  // Chunks of the pair loop (one per thread, contiguous) and the chunk that owns each body's sums.
  // The cuts share the cost measured since the last rebuild equally: the old list's cost is taken
  // as uniform within each of its chunks, its cumulative cost inverted at equal fractions, and the
  // cut placed at the same fraction of the new list (consecutive lists cover the same bodies in
  // the same order). The first list, or one after a change of size or thread count, is cut into
  // equal pair counts. A pair's cost depends on where it is (the settled bottom of a bed touches,
  // the falling top does not) and on the core that runs it; equal counts left the loose 14k
  // scene's two tasks at 1.09 / 0.90 ms. Where the cuts fall changes which task adds a body's
  // loads, never the order of its sums: results do not depend on the chunks (nor on the timing).
  const int npi = static_cast<int>(np);
  const int chunks = (m_settings.threads <= 1 || npi < m_settings.parallel_threshold) ? 1 : m_settings.threads;
  const int old_chunks = static_cast<int>(m_chunk_begin.size()) - 1;
  double measured = 0.0;
  if (old_chunks == chunks && static_cast<int>(m_chunk_seconds.size()) == chunks)
    for (const double t : m_chunk_seconds) measured += t;
  if (chunks > 1 && measured > 0.0 && m_chunk_begin[chunks] > 0) {
    const double old_n = m_chunk_begin[chunks];
    std::vector<int>& cuts = m_inc_fill;  // scratch: the new cuts
    cuts.assign(static_cast<size_t>(chunks) + 1, 0);
    int c = 0;
    double before = 0.0;  // measured cost of the old chunks below c
    for (int k = 1; k < chunks; ++k) {
      const double target = measured * k / chunks;
      while (c < chunks - 1 && before + m_chunk_seconds[c] < target) before += m_chunk_seconds[c++];
      const double len = m_chunk_begin[c + 1] - m_chunk_begin[c];
      const double in = m_chunk_seconds[c] > 0.0 ? (target - before) / m_chunk_seconds[c] : 0.5;
      const double at = (m_chunk_begin[c] + std::clamp(in, 0.0, 1.0) * len) / old_n;  // fraction of the old list
      cuts[k] = std::clamp(static_cast<int>(at * npi), cuts[k - 1], npi);
    }
    cuts[chunks] = npi;
    m_chunk_begin.assign(cuts.begin(), cuts.end());
  } else {
    m_chunk_begin.resize(static_cast<size_t>(chunks) + 1);
    for (int c = 0; c <= chunks; ++c)
      m_chunk_begin[c] = static_cast<int>(static_cast<long long>(npi) * c / chunks);
  }
  m_chunk_seconds.assign(static_cast<size_t>(chunks), 0.0);
  // A body's incidence list is sorted by pair: its pairs lie in one chunk iff its first and last do.
  const auto chunk_of_pair = [&](int k) {
    return static_cast<int>(std::upper_bound(m_chunk_begin.begin() + 1, m_chunk_begin.end() - 1, k) -
                            (m_chunk_begin.begin() + 1));
  };
  m_chunk_of.resize(static_cast<size_t>(n));
  // A body whose pairs span chunks: the chunk of its first pair sums those of its pairs it holds
  // in place (its sum starts from zero, in pair order), and the gather goes on from there with the
  // pairs of the later chunks, in pair order: the same sequence of additions as one thread's.
  m_spanning.clear();
  m_span_from.clear();
  for (int i = 0; i < n; ++i) {
    const int e0 = m_inc_start[i], e1 = m_inc_start[i + 1];
    if (e0 == e1) {
      // No pairs: the pair loop skips its record, and its contact loads stay zero until it has some.
      m_chunk_of[i] = kNoChunk;
      m_contact_force[i].setZero();
      m_contact_torque[i].setZero();
      continue;
    }
    const int c0 = chunk_of_pair(m_inc[e0]);
    m_chunk_of[i] = c0;
    if (c0 == chunk_of_pair(m_inc[e1 - 1])) continue;
    const int later = m_chunk_begin[c0 + 1];  // the first pair beyond its first chunk
    m_spanning.push_back(i);
    m_span_from.push_back(static_cast<int>(
        std::lower_bound(m_inc.begin() + e0, m_inc.begin() + e1, later) - m_inc.begin()));
  }
  m_pos_at_rebuild = m_pos;
  m_rot_at_rebuild = m_rot;
  m_hot_valid = false;  // until the pair loop has evaluated the new list
  m_pairs_need_rebuild = false;
  m_skin_exceeded = false;
}

void DemWorld::computePairLoads() {
  const int nm = m_n_materials;
  const double dt = m_settings.dt;
  // Per pair: geometry at the current positions, then (if it touches) kinematics, the contact law
  // and the loads, in blocks of candidates (see run_chunk). A pair that does not touch costs its
  // geometry test only (its history is reset once, when it separates; its loads are not read by
  // the gather).
  struct Acc {
    double max_frac;
    int active;
  };
  // What a pair reads of its two bodies, packed per body (one pass over the bodies): the pair
  // loop then touches two records instead of a dozen arrays at random places. The values are the
  // same expressions as velocity() and the predicted angular velocity: bitwise the same loads.
  const int n_bodies = bodyCount();
  m_hot.resize(static_cast<size_t>(n_bodies));
  m_hot_rot.resize(static_cast<size_t>(n_bodies));
  m_restored_normal.clear();
  // Last step's callback torques: a body with pairs has its sums cleared below, one without here.
  for (const BodyId i : m_torqued) m_contact_torque[i].setZero();
  m_torqued.clear();
  // A body without candidate pairs (most of a loose bed while it falls) is read by no pair: its
  // record is not written (outputs read the records of pairs only).
  parallelFor(n_bodies, m_settings.threads, m_settings.parallel_threshold, [&](int i) {
    if (m_chunk_of[i] == kNoChunk) return;
    HotBody& h = m_hot[i];
    h.pos = m_pos[i];
    h.radius = m_radius[i];
    h.vel = velocity(i);
    h.mass = m_inv_mass[i] > 0.0 ? m_mass[i] : kInf;
    h.angvel = m_angvel_half[i] + 0.5 * dt * m_angacc[i];
    h.material = m_material[i];
    h.kind = m_kind[i];
    if (h.kind != ShapeKind::Sphere) m_hot_rot[i] = m_rot[i];
    // Bodies owned by a chunk sum into these in the pair loop; the others get theirs in the gather.
    m_contact_force[i].setZero();
    m_contact_torque[i].setZero();
  });
  // The geometry of candidate k: false if it does not touch (its history is reset once, when
  // it separates).
  auto geometry = [&](int k, ContactGeometry& g) {
        Pair& pair = m_pairs[k];
        const HotBody& A = m_hot[pair.a];
        const HotBody& B = m_hot[pair.b];
        // Sphere pairs (body a is a sphere only if b is one) take the inline test directly.
        g = A.kind == ShapeKind::Sphere ? sphereSphere(A.pos, A.radius, B.pos, B.radius) : geometryOf(A, B, pair.a);
        if (!g.touching) {
          if (m_touch[k]) {
            pair.history = ContactHistory{};
            m_touch[k] = 0;
          }
          return false;
        }
        m_touch[k] = 1;
        return true;
  };
  // The law and the loads of a touching candidate k with geometry g.
  auto evaluate = [&](int k, const ContactGeometry& g, int c) {
        Pair& pair = m_pairs[k];
        const HotBody& A = m_hot[pair.a];
        const HotBody& B = m_hot[pair.b];
        const BodyId a = pair.a;
        ContactKinematics kin;
        kin.normal = g.normal;
        kin.overlap = g.overlap;
        kin.dt = dt;
        kin.rel_velocity = (B.vel + B.angvel.cross(g.point - B.pos)) - (A.vel + A.angvel.cross(g.point - A.pos));
        kin.rel_angular_velocity = B.angvel - A.angvel;
        const bool sphere_a = A.kind == ShapeKind::Sphere;
        const ContactModel& model = m_models[A.material * nm + B.material];
        ContactLoad load;
        switch (model.kind) {
          case ContactModel::Kind::Linear: load = rheology::linearContact(model.linear, kin, pair.history); break;
          case ContactModel::Kind::HertzMindlin: {
            const double ra = sphere_a ? A.radius : kInf;
            const double Rs = sphere_a ? rheology::effectiveRadius(ra, B.radius) : model.hertz.face_radius_factor * B.radius;
            load = rheology::hertzMindlin(model.hertz, Rs,
                                          rheology::meanRadius(ra, B.radius), rheology::effectiveMass(A.mass, B.mass),
                                          kin, pair.history);
            break;
          }
          case ContactModel::Kind::None: break;
        }
        m_pair_force[k] = load.force;
        // The loads go straight onto each body whose first pair lies in this chunk; a body whose
        // pairs go on into later chunks gets theirs from the gather, which reads their torques.
        const Vec3 torque_b = (g.point - B.pos).cross(load.force) + load.moment;
        const Vec3 torque_a = (g.point - A.pos).cross(-load.force) - load.moment;
        const BodyId b = pair.b;
        if (m_chunk_of[b] == c) {
          m_contact_force[b] += load.force;
          m_contact_torque[b] += torque_b;
        } else {
          m_pair_torque_b[k] = torque_b;
        }
        if (m_chunk_of[a] == c) {
          m_contact_force[a] -= load.force;
          m_contact_torque[a] += torque_a;
        } else {
          m_pair_torque_a[k] = torque_a;
        }
        const double rmin = sphere_a ? std::min(A.radius, B.radius) : B.radius;
        return Acc{g.overlap / rmin, 1};
  };
  const auto combine = [](Acc x, Acc y) { return Acc{std::max(x.max_frac, y.max_frac), x.active + y.active}; };
  // The pair range is cut into m_chunk_begin's contiguous chunks, one task each (one chunk when
  // serial). A pair's loads go straight onto each of its bodies whose first pair lies in this
  // chunk (m_chunk_of, set at the rebuild), in ascending pair order: the order of the body's
  // incidence list (sorted by pair), so the sums are bitwise those of one thread. For the few
  // bodies whose pairs go on into later chunks, the gather adds the rest afterwards, in order.
  const int chunks = static_cast<int>(m_chunk_begin.size()) - 1;
  constexpr int kPrefetch = 8;
  // Blocks of candidates: the geometry of the whole block first (short independent tests, about
  // half of which fail on a loose bed), then the law for the touching ones in pair order. The
  // branch on touching no longer sits between two laws, and the tests of a block overlap in the
  // pipeline. The same values in the same order as one pass: bitwise the same loads and sums.
  constexpr int kBlock = 32;
  auto run_chunk = [&](int c) {
    const double t0 = omp_get_wtime();
    Acc local{0.0, 0};
    const int end = m_chunk_begin[c + 1];
    std::array<int, kBlock> touching;
    std::array<ContactGeometry, kBlock> geo;
    for (int k0 = m_chunk_begin[c]; k0 < end; k0 += kBlock) {
      const int k1 = std::min(end, k0 + kBlock);
      int nt = 0;
      for (int k = k0; k < k1; ++k) {
        // Body b of a pair is a neighbour of a a few layers of ids away: a read the hardware
        // cannot predict. Fetch the record of the pair kPrefetch ahead (both cache lines of it).
        if (k + kPrefetch < end) {
          const char* next = reinterpret_cast<const char*>(&m_hot[m_pairs[k + kPrefetch].b]);
          __builtin_prefetch(next);
          __builtin_prefetch(next + sizeof(HotBody) - 1);
        }
        if (geometry(k, geo[nt])) touching[nt++] = k;
      }
      for (int t = 0; t < nt; ++t) local = combine(local, evaluate(touching[t], geo[t], c));
    }
    if (chunks > 1) m_chunk_seconds[c] += omp_get_wtime() - t0;
    return local;
  };
  Acc acc{0.0, 0};
  if (chunks <= 1) {
    if (chunks == 1) acc = run_chunk(0);
  } else {
    std::array<Acc, kMaxThreads> partial;
    partial.fill(Acc{0.0, 0});
#pragma omp parallel for num_threads(m_settings.threads) schedule(static, 1)
    for (int c = 0; c < chunks; ++c) partial[c] = run_chunk(c);
    for (int c = 0; c < chunks; ++c) acc = combine(acc, partial[c]);
  }
  m_active_contacts = acc.active;
  m_max_overlap_fraction = acc.max_frac;
  m_hot_valid = true;
}

ContactGeometry DemWorld::geometryOf(const HotBody& A, const HotBody& B, BodyId a) const {
  switch (A.kind) {
    case ShapeKind::Sphere: return sphereSphere(A.pos, A.radius, B.pos, B.radius);
    case ShapeKind::Box: return boxSphere(A.pos, m_hot_rot[a], m_half[a], B.pos, B.radius);
    case ShapeKind::Mesh: return m_collision->meshContact(a, A.pos, m_hot_rot[a], B.pos, B.radius);
  }
  return {};
}

void DemWorld::gatherForces() {
  const int n = bodyCount();
  const Vec3 g = m_settings.gravity;
  // Bodies whose pairs lie in several chunks of the pair loop add here, in pair order, the pairs
  // beyond their first chunk to what that chunk summed. They cluster (the walls and the spheres
  // along them, near a chunk boundary), so they are split evenly over the threads first; then
  // every body adds gravity and its persistent force.
  const auto sum_spanning = [&](int s) {
    const int i = m_spanning[s];
    Vec3 f = m_contact_force[i], t = m_contact_torque[i];
    for (int e = m_span_from[s]; e < m_inc_start[i + 1]; ++e) {
      const int k = m_inc[e];
      if (!m_touch[k]) continue;
      if (m_inc_is_b[e]) {
        f += m_pair_force[k];
        t += m_pair_torque_b[k];
      } else {
        f -= m_pair_force[k];
        t += m_pair_torque_a[k];
      }
    }
    m_contact_force[i] = f;
    m_contact_torque[i] = t;
  };
  const auto total = [&](int i) {
    m_force[i] = (m_mass[i] * g + m_persistent_force[i]) + m_contact_force[i];
  };
  parallelForThen(static_cast<int>(m_spanning.size()), n, m_settings.threads, m_settings.parallel_threshold,
                  sum_spanning, total);
}

void DemWorld::runCallbacks() {
  for (auto& cb : m_callbacks) cb->apply(*this);
}

void DemWorld::integrate() {
  const int n = bodyCount();
  const double dt = m_settings.dt;
  const bool first = !m_started;
  const double half_skin = 0.5 * m_settings.verlet_distance;
  const double lim2 = half_skin * half_skin;
  // Velocity Verlet as kick-drift: v(n+1/2) = v(n-1/2) + a(n) dt (first step: v(0) + a(0) dt/2),
  // x(n+1) = x(n) + v(n+1/2) dt. Second order in positions; velocities at t(n) and predicted at
  // t(n+1) are v(n+1/2) -/+ a(n) dt/2. The same pass checks finiteness and the half-skin motion
  // (bit 1: not finite, bit 2: moved half a skin since the last rebuild).
  const int flags = parallelReduce(
      n, m_settings.threads, m_settings.parallel_threshold, 0,
      [&](int i) {
        m_pos_prev[i] = m_pos[i];
        // A free body's factors are all 1 (x * 1 = x, bitwise): its 48-byte mask is not read.
        const bool free_dofs = m_dof_free[i] != 0;
        if (m_inv_mass[i] > 0.0) {
          const Vec3 f = m_force[i] * m_inv_mass[i];
          const Vec3 a = free_dofs ? f : Vec3(f.cwiseProduct(m_dofs[i].linear));
          m_vel_half[i] += (first ? 0.5 * dt : dt) * a;
          m_acc[i] = a;
          m_pos[i] += m_vel_half[i] * dt;
        }
        double moved2 = (m_pos[i] - m_pos_at_rebuild[i]).squaredNorm();
        if (m_kind[i] == ShapeKind::Sphere) {
          // A sphere's orientation enters no force: only its angular velocity is integrated.
          if (m_inv_inertia_sphere[i] > 0.0) {
            const Vec3 t = m_inv_inertia_sphere[i] * m_contact_torque[i];
            const Vec3 alpha = free_dofs ? t : Vec3(t.cwiseProduct(m_dofs[i].angular));
            m_angvel_half[i] += (first ? 0.5 * dt : dt) * alpha;
            m_angacc[i] = alpha;
          }
        } else {
          if (!m_inv_inertia_body[i].isZero()) {
            const Mat3 R = m_rot[i].toRotationMatrix();
            const Mat3 I_w = R * m_inertia_body[i] * R.transpose();
            const Mat3 Iinv_w = R * m_inv_inertia_body[i] * R.transpose();
            const Vec3& w = m_angvel_half[i];
            Vec3 alpha = Iinv_w * (m_contact_torque[i] - w.cross(I_w * w));  // Euler's equations, world frame
            alpha = alpha.cwiseProduct(m_dofs[i].angular);
            m_angvel_half[i] += (first ? 0.5 * dt : dt) * alpha;
            m_angacc[i] = alpha;
            const Vec3 dphi = m_angvel_half[i] * dt;
            const double ang = dphi.norm();
            if (ang > 0.0) m_rot[i] = (Quat(Eigen::AngleAxisd(ang, dphi / ang)) * m_rot[i]).normalized();
          }
          // A turning box or mesh sweeps its surface by up to angle * bounding radius.
          const double sweep = std::sqrt(moved2) + angleBetween(m_rot[i], m_rot_at_rebuild[i]) * m_bound_radius[i];
          moved2 = sweep * sweep;
        }
        const bool finite = finiteVec(m_pos[i]) && finiteVec(m_vel_half[i]) && finiteVec(m_angvel_half[i]);
        return (finite ? 0 : 1) | (moved2 > lim2 ? 2 : 0);
      },
      [](int x, int y) { return x | y; });
  m_nonfinite = (flags & 1) != 0;
  m_skin_exceeded = (flags & 2) != 0;
  m_started = true;
  m_force_time = m_time;
  m_time += dt;
  ++m_steps;
}

void DemWorld::runObservers() {
  for (auto& ob : m_observers) ob(*this);
}

double DemWorld::estimateCriticalTimeStep(BodyId& worst) const {
  // Gershgorin bound on the largest eigenvalue of M^-1/2 K M^-1/2 (translation, with the
  // rotation coupling of a tangential spring on a sphere: 1/m + r^2/I = 3.5/m).
  const int n = bodyCount();
  std::vector<double>& k_body = m_scratch_k;
  std::vector<double>& lambda = m_scratch_lambda;
  k_body.assign(static_cast<size_t>(n), 0.0);  // reuses capacity: no allocation once sized
  lambda.assign(static_cast<size_t>(n), 0.0);
  for (size_t k = 0; k < m_pairs.size(); ++k) {
    if (!m_touch[k]) continue;
    const BodyId a = m_pairs[k].a, b = m_pairs[k].b;
    const ContactModel& model = m_models[m_material[a] * m_n_materials + m_material[b]];
    double kn = 0.0, kt = 0.0;
    if (model.kind == ContactModel::Kind::Linear) {
      kn = model.linear.kn;
      kt = model.linear.kt;
    } else if (model.kind == ContactModel::Kind::HertzMindlin) {
      const double ra = m_kind[a] == ShapeKind::Sphere ? m_radius[a] : kInf;
      const double Rs = std::isinf(ra) ? model.hertz.face_radius_factor * m_radius[b] : rheology::effectiveRadius(ra, m_radius[b]);
      kn = m_hot_valid ? rheology::hertzNormalStiffness(model.hertz, Rs, pairGeometry(k).overlap) : 0.0;
      kt = kn * 4.0 * model.hertz.G_star / model.hertz.E_star;  // 8 G* sqrt(R d) / (2 E* sqrt(R d))
    }
    const double kc = std::max(kn, 3.5 * kt);
    for (int side = 0; side < 2; ++side) {
      const BodyId i = side ? b : a, j = side ? a : b;
      if (m_inv_mass[i] == 0.0) continue;
      lambda[i] += kc / m_mass[i];
      if (m_inv_mass[j] > 0.0) lambda[i] += kc / std::sqrt(m_mass[i] * m_mass[j]);
    }
  }
  for (const auto& cb : m_callbacks) cb->addStiffness(k_body);
  double lmax = 0.0;
  worst = kNoBody;
  for (int i = 0; i < n; ++i) {
    if (m_inv_mass[i] == 0.0) continue;
    const double l = lambda[i] + k_body[i] / m_mass[i];
    if (l > lmax) {
      lmax = l;
      worst = i;
    }
  }
  return lmax > 0.0 ? 2.0 / std::sqrt(lmax) : kInf;
}

StepReport DemWorld::checkHealth() {
  StepReport r;
  const int n = bodyCount();
  if (m_nonfinite) {  // flagged by integrate; find the first such body

    for (int i = 0; i < n; ++i) {
      if (!(finiteVec(m_pos[i]) && finiteVec(m_vel_half[i]) && finiteVec(m_angvel_half[i]))) {
        r.status = StepReport::Status::NonFinite;
        r.body = i;
        r.message = "body " + std::to_string(i) + ": position or velocity is not finite at t = " +
                    formatValue(m_time) + " s; likely cause: time step dt = " + formatValue(m_settings.dt) +
                    " s above the critical one, or a non-finite force from a callback";
        return r;
      }
    }
  }
  if (m_max_overlap_fraction > m_settings.max_overlap_fraction) {
    r.status = StepReport::Status::ExcessiveOverlap;
    r.value = m_max_overlap_fraction;
    r.message = "an overlap reached " + formatValue(std::round(m_max_overlap_fraction * 1000) / 10) +
                " % of the smaller radius (limit " + formatValue(m_settings.max_overlap_fraction * 100) +
                " %) at t = " + formatValue(m_force_time) +
                " s; likely cause: time step too large for the impact speed, or a load beyond what "
                "the contact stiffness can carry";
    return r;
  }
  const int every = m_settings.critical_dt_interval;
  if (every > 0 && (m_steps % every == 1 || every == 1)) {
    BodyId worst = kNoBody;
    const double dt_crit = estimateCriticalTimeStep(worst);
    if (m_settings.dt > dt_crit) {
      r.status = StepReport::Status::TimeStepTooLarge;
      r.body = worst;
      r.value = dt_crit;
      r.message = "time step dt = " + formatValue(m_settings.dt) + " s is above the critical time step " +
                  formatValue(dt_crit) + " s (stiffest body " + std::to_string(worst) + " at t = " +
                  formatValue(m_force_time) + " s); reduce dt below the critical value";
      return r;
    }
  }
  return r;
}

std::vector<ContactInfo> DemWorld::contacts() const {
  std::vector<ContactInfo> out;
  for (size_t k = 0; k < m_pairs.size(); ++k) {
    if (!m_touch[k]) continue;
    ContactInfo c{m_pairs[k].a, m_pairs[k].b};
    if (m_hot_valid) {
      const ContactGeometry g = pairGeometry(k);
      c.point = g.point;
      c.normal = g.normal;
      c.overlap = g.overlap;
      c.force = m_pair_force[k];
    } else if (k < m_restored_normal.size()) {
      c.normal = m_restored_normal[k];  // restored, not yet evaluated: only the normal is known
    }
    out.push_back(c);
  }
  return out;
}

double DemWorld::contactForceMagnitudeSum() const {
  double sum = 0.0;
  if (!m_hot_valid) return 0.0;
  for (size_t k = 0; k < m_pairs.size(); ++k)
    if (m_touch[k]) sum += m_pair_force[k].norm();
  return sum;
}

long DemWorld::broadphaseLateInsertions() const { return m_collision ? m_collision->lateInsertions() : 0; }

long DemWorld::broadphaseRuns() const {
  return m_broadphase_runs_before + (m_collision ? m_collision->broadphaseRuns() : 0);
}

double DemWorld::kineticEnergy() const {
  double e = 0.0;
  for (int i = 0; i < bodyCount(); ++i) {
    if (m_inv_mass[i] > 0.0) e += 0.5 * m_mass[i] * velocityAtForces(i).squaredNorm();
    const Vec3& w = m_angvel_half[i];
    if (!m_inv_inertia_body[i].isZero()) {
      const Mat3 R = m_rot[i].toRotationMatrix();
      e += 0.5 * w.dot(R * m_inertia_body[i] * R.transpose() * w);
    }
  }
  return e;
}

WorldState DemWorld::captureState() const {
  WorldState s;
  s.time = m_time;
  s.steps = m_steps;
  s.started = m_started;
  s.dt = m_settings.dt;
  s.bodies.resize(static_cast<size_t>(bodyCount()));
  for (int i = 0; i < bodyCount(); ++i) {
    BodyState& b = s.bodies[i];
    b.kind = static_cast<std::uint8_t>(m_kind[i]);
    b.radius = m_radius[i];
    b.position = m_pos[i];
    b.orientation = m_rot[i];
    b.velocity_half = m_vel_half[i];
    b.acceleration = m_acc[i];
    b.angular_velocity_half = m_angvel_half[i];
    b.angular_acceleration = m_angacc[i];
    b.persistent_force = m_persistent_force[i];
    b.dof_linear = m_dofs[i].linear;
    b.dof_angular = m_dofs[i].angular;
  }
  // Only touching pairs carry history (it is reset on separation); m_pairs is sorted by (a, b).
  for (size_t k = 0; k < m_pairs.size(); ++k) {
    if (!m_touch[k]) continue;
    const Vec3 normal = m_hot_valid ? pairGeometry(k).normal
                        : k < m_restored_normal.size() ? m_restored_normal[k] : Vec3::Zero();
    s.pairs.push_back({m_pairs[k].a, m_pairs[k].b, m_pairs[k].history, normal});
  }
  return s;
}

void DemWorld::restoreState(const WorldState& s) {
  Problems pr;
  if (static_cast<int>(s.bodies.size()) != bodyCount())
    pr.add("checkpoint has " + std::to_string(s.bodies.size()) + " bodies, the scene " +
           std::to_string(bodyCount()) + ": it was written for another configuration");
  for (int i = 0; pr.empty() && i < bodyCount(); ++i) {
    const BodyState& b = s.bodies[i];
    if (b.kind != static_cast<std::uint8_t>(m_kind[i]) || b.radius != m_radius[i])
      pr.add("checkpoint body " + std::to_string(i) + " differs in shape from the scene: it was written for "
             "another configuration");
  }
  for (const PairState& p : s.pairs)
    if (pr.empty() && (p.a < 0 || p.b < 0 || p.a >= bodyCount() || p.b >= bodyCount()))
      pr.add("checkpoint pair (" + std::to_string(p.a) + ", " + std::to_string(p.b) + ") names a missing body");
  if (!(std::isfinite(s.dt) && s.dt > 0.0)) pr.add("checkpoint time step is invalid");
  pr.throwIfAny();
  m_time = s.time;
  m_force_time = s.time - s.dt;
  m_steps = s.steps;
  m_started = s.started;
  m_settings.dt = s.dt;
  for (int i = 0; i < bodyCount(); ++i) {
    const BodyState& b = s.bodies[i];
    m_pos[i] = b.position;
    m_pos_prev[i] = b.position;
    m_rot[i] = b.orientation;
    m_vel_half[i] = b.velocity_half;
    m_acc[i] = b.acceleration;
    m_angvel_half[i] = b.angular_velocity_half;
    m_angacc[i] = b.angular_acceleration;
    m_persistent_force[i] = b.persistent_force;
    setDofs(i, DofMask{b.dof_linear, b.dof_angular});
    // setDofs masks the velocities with the new dofs, which the captured state already obeys.
    m_vel_half[i] = b.velocity_half;
    m_acc[i] = b.acceleration;
    m_angvel_half[i] = b.angular_velocity_half;
  }
  // Rebuild the candidates now and re-attach the histories (both sorted by key).
  ensureBroadphase();
  rebuildCandidates();
  m_restored_normal.assign(m_pairs.size(), Vec3::Zero());
  size_t j = 0;
  for (size_t k = 0; k < m_pairs.size(); ++k) {
    Pair& p = m_pairs[k];
    const std::uint64_t key = pairKey(p.a, p.b);
    while (j < s.pairs.size() && pairKey(s.pairs[j].a, s.pairs[j].b) < key) ++j;
    const bool captured = j < s.pairs.size() && pairKey(s.pairs[j].a, s.pairs[j].b) == key;
    p.history = captured ? s.pairs[j].history : ContactHistory{};
    m_restored_normal[k] = captured ? s.pairs[j].normal : Vec3::Zero();
    // Captured pairs are those that touched: the flag lets the first step reset a history whose
    // pair no longer touches, as the uninterrupted run does.
    m_touch[k] = captured ? 1 : 0;
  }
}

}  // namespace subgrade::world
