#include "world/burgers_support.hpp"

#include "core/error.hpp"

namespace subgrade::world {

namespace {
rheology::BurgersStepper makeStepper(const rheology::BurgersParams& p, double dt) {
  Problems pr;
  pr.addAll(rheology::validate(p), "Burgers support: ");
  pr.throwIfAny();
  return rheology::BurgersStepper(p, dt);
}
rheology::KelvinChainStepper makeChainStepper(const rheology::KelvinChainParams& p, double dt) {
  Problems pr;
  pr.addAll(rheology::validate(p), "Kelvin-chain support: ");
  pr.throwIfAny();
  return rheology::KelvinChainStepper(p, dt);
}
// The Burgers parameters that stand in for a chain's where the Burgers stepper is built anyway:
// always valid, never used.
rheology::BurgersParams placeholder(const rheology::KelvinChainParams& chain) {
  rheology::BurgersParams p;
  p.k1 = chain.k0 > 0.0 && chain.k0 < kInf ? chain.k0 : 1.0;
  return p;
}
}  // namespace

BurgersSupport::BurgersSupport(const DemWorld& world, std::vector<BodyId> bodies,
                               const rheology::KelvinChainParams& chain, AxisMask axes)
    : BurgersSupport(world, std::move(bodies), placeholder(chain), axes) {
  m_chain.emplace(makeChainStepper(chain, world.timeStep()));
  m_chain_state.assign(m_bodies.size(), {});
}

BurgersSupport::BurgersSupport(const DemWorld& world, std::vector<BodyId> bodies,
                               const rheology::BurgersParams& params, AxisMask axes)
    : m_bodies(std::move(bodies)),
      m_params(params),
      m_axes(axes),
      m_stepper(makeStepper(params, world.timeStep())) {
  Problems pr;
  for (BodyId b : m_bodies)
    if (b < 0 || b >= world.bodyCount())
      pr.add("Burgers support: body id " + std::to_string(b) + " does not exist (0.." +
             std::to_string(world.bodyCount() - 1) + ")");
  pr.throwIfAny();
  m_reaction.assign(m_bodies.size(), Vec3::Zero());
  m_disp.assign(m_bodies.size(), Vec3::Zero());
  storeReference(world);
}

void BurgersSupport::storeReference(const DemWorld& world) {
  m_ref.resize(m_bodies.size());
  for (size_t k = 0; k < m_bodies.size(); ++k) m_ref[k] = world.position(m_bodies[k]);
  m_state.assign(m_bodies.size(), {});
  m_chain_state.assign(m_chain ? m_bodies.size() : 0, {});
  m_reaction.assign(m_bodies.size(), Vec3::Zero());
  m_disp.assign(m_bodies.size(), Vec3::Zero());
}

void BurgersSupport::restore(std::vector<Vec3> reference,
                             std::vector<std::array<rheology::BurgersState, 3>> states) {
  SUBGRADE_ASSERT(reference.size() == m_bodies.size() && states.size() == m_bodies.size(),
                  "checkpoint does not match the support");
  m_ref = std::move(reference);
  m_state = std::move(states);
}

int BurgersSupport::constrainedAxes() const {
  int n = 0;
  for (bool a : m_axes) n += a ? 1 : 0;
  return n;
}

std::vector<double> BurgersSupport::chainStateArray() const {
  std::vector<double> out;
  if (!m_chain) return out;
  const auto n = static_cast<size_t>(m_chain->params().n);
  for (const auto& body : m_chain_state)
    for (int ax = 0; ax < 3; ++ax) {
      if (!m_axes[ax]) continue;
      const rheology::KelvinChainState& st = body[static_cast<size_t>(ax)];
      out.push_back(st.s);
      out.insert(out.end(), st.z.begin(), st.z.begin() + static_cast<std::ptrdiff_t>(n));
      out.push_back(st.u_prev);
    }
  return out;
}

bool BurgersSupport::restoreChainState(const std::vector<double>& flat) {
  if (!m_chain) return flat.empty();
  const auto n = static_cast<size_t>(m_chain->params().n);
  if (flat.size() != m_bodies.size() * static_cast<size_t>(constrainedAxes()) * (n + 2))
    return false;
  const double* p = flat.data();
  for (auto& body : m_chain_state)
    for (int ax = 0; ax < 3; ++ax) {
      if (!m_axes[ax]) continue;
      rheology::KelvinChainState st;
      st.s = *p++;
      for (size_t i = 0; i < n; ++i) st.z[i] = *p++;
      st.u_prev = *p++;
      body[static_cast<size_t>(ax)] = st;
    }
  return true;
}

void BurgersSupport::apply(DemWorld& world) {
  if (m_chain) {
    applyChain(world);
    return;
  }
  if (world.timeStep() != m_stepper.dt())
    m_stepper = rheology::BurgersStepper(m_params, world.timeStep());
  for (size_t k = 0; k < m_bodies.size(); ++k) {
    const BodyId b = m_bodies[k];
    // Displacement at the force-evaluation time: the positions the contact forces just used.
    const Vec3 u = world.position(b) - m_ref[k];
    Vec3 r = Vec3::Zero();
    for (int ax = 0; ax < 3; ++ax)
      if (m_axes[ax]) r[ax] = -m_stepper.step(m_state[k][ax], u[ax]);
    m_disp[k] = u;
    m_reaction[k] = r;
    world.addForce(b, r);
  }
}

void BurgersSupport::applyChain(DemWorld& world) {
  if (world.timeStep() != m_chain->dt())
    m_chain.emplace(rheology::KelvinChainStepper(m_chain->params(), world.timeStep()));
  for (size_t k = 0; k < m_bodies.size(); ++k) {
    const BodyId b = m_bodies[k];
    const Vec3 u = world.position(b) - m_ref[k];
    Vec3 r = Vec3::Zero();
    for (int ax = 0; ax < 3; ++ax)
      if (m_axes[ax]) r[ax] = -m_chain->step(m_chain_state[k][static_cast<size_t>(ax)], u[ax]);
    m_disp[k] = u;
    m_reaction[k] = r;
    world.addForce(b, r);
  }
}

void BurgersSupport::addStiffness(std::vector<double>& per_body) const {
  const double k = m_chain ? m_chain->effectiveStiffness() : m_stepper.effectiveStiffness();
  for (BodyId b : m_bodies) per_body[b] += k;
}

Vec3 BurgersSupport::totalReaction() const {
  Vec3 s = Vec3::Zero();
  for (const Vec3& r : m_reaction) s += r;
  return s;
}

}  // namespace subgrade::world
