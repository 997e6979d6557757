#include <cmath>
#include <string>

#include "core/error.hpp"
#include "world/dem_world.hpp"

namespace subgrade::world {

WorldState DemWorld::captureState() const {
  const BodyStore& bs = m_bodies;
  WorldState s;
  s.time = m_time;
  s.steps = m_steps;
  s.started = m_started;
  s.dt = m_settings.dt;
  s.bodies.resize(static_cast<size_t>(bodyCount()));
  for (int i = 0; i < bodyCount(); ++i) {
    BodyState& b = s.bodies[i];
    b.kind = static_cast<std::uint8_t>(bs.kind[i]);
    b.radius = bs.radius[i];
    b.position = bs.pos[i];
    b.orientation = bs.rot[i];
    b.velocity_half = bs.vel_half[i];
    b.acceleration = bs.acc[i];
    b.angular_velocity_half = bs.angvel_half[i];
    b.angular_acceleration = bs.angacc[i];
    b.persistent_force = bs.persistent_force[i];
    b.dof_linear = bs.dofs[i].linear;
    b.dof_angular = bs.dofs[i].angular;
  }
  // Only touching pairs carry history (it is reset on separation); the pairs are sorted by (a, b).
  const CandidateList::Pairs& pairs = m_candidates.pairs();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!m_candidates.touch()[k]) continue;
    const Vec3 normal = m_pair_loop.valid()            ? pairGeometry(k).normal
                        : k < m_restored_normal.size() ? m_restored_normal[k]
                                                       : Vec3::Zero();
    s.pairs.push_back({pairs[k].a, pairs[k].b, pairs[k].history, normal});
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
    if (b.kind != static_cast<std::uint8_t>(m_bodies.kind[i]) || b.radius != m_bodies.radius[i])
      pr.add("checkpoint body " + std::to_string(i) +
             " differs in shape from the scene: it was written for "
             "another configuration");
  }
  for (const PairState& p : s.pairs)
    if (pr.empty() && (p.a < 0 || p.b < 0 || p.a >= bodyCount() || p.b >= bodyCount()))
      pr.add("checkpoint pair (" + std::to_string(p.a) + ", " + std::to_string(p.b) +
             ") names a missing body");
  if (!(std::isfinite(s.dt) && s.dt > 0.0)) pr.add("checkpoint time step is invalid");
  pr.throwIfAny();
  m_time = s.time;
  m_force_time = s.time - s.dt;
  m_steps = s.steps;
  m_started = s.started;
  m_settings.dt = s.dt;
  BodyStore& bs = m_bodies;
  for (int i = 0; i < bodyCount(); ++i) {
    const BodyState& b = s.bodies[i];
    bs.pos[i] = b.position;
    bs.pos_prev[i] = b.position;
    bs.rot[i] = b.orientation;
    bs.vel_half[i] = b.velocity_half;
    bs.acc[i] = b.acceleration;
    bs.angvel_half[i] = b.angular_velocity_half;
    bs.angacc[i] = b.angular_acceleration;
    bs.persistent_force[i] = b.persistent_force;
    setDofs(i, DofMask{b.dof_linear, b.dof_angular});
    // setDofs masks the velocities with the new dofs, which the captured state already obeys.
    bs.vel_half[i] = b.velocity_half;
    bs.acc[i] = b.acceleration;
    bs.angvel_half[i] = b.angular_velocity_half;
  }
  // Rebuild the candidates now and re-attach the histories (both sorted by key).
  ensureBroadphase();
  rebuildCandidates();
  CandidateList::Pairs& pairs = m_candidates.pairs();
  std::vector<std::uint8_t>& touch = m_candidates.touch();
  m_restored_normal.assign(pairs.size(), Vec3::Zero());
  size_t j = 0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    CandidatePair& p = pairs[k];
    const std::uint64_t key = pairKey(p.a, p.b);
    while (j < s.pairs.size() && pairKey(s.pairs[j].a, s.pairs[j].b) < key) ++j;
    const bool captured = j < s.pairs.size() && pairKey(s.pairs[j].a, s.pairs[j].b) == key;
    p.history = captured ? s.pairs[j].history : rheology::ContactHistory{};
    m_restored_normal[k] = captured ? s.pairs[j].normal : Vec3::Zero();
    // Captured pairs are those that touched: the flag lets the first step reset a history whose
    // pair no longer touches, as the uninterrupted run does.
    touch[k] = captured ? 1 : 0;
  }
}

}  // namespace subgrade::world
