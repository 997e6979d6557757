#include "world/rotational_support.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace subgrade::world {

namespace {
const char* const kAxisName[3] = {"x", "y", "z"};
}  // namespace

RotationalBurgersSupport::RotationalBurgersSupport(
    const DemWorld& world, std::vector<BodyId> bodies,
    const std::array<rheology::BurgersParams, 3>& params, AxisMask axes)
    : m_bodies(std::move(bodies)), m_params(params), m_axes(axes) {
  Problems pr;
  for (int ax = 0; ax < 3; ++ax)
    if (m_axes[ax])
      pr.addAll(rheology::validate(m_params[ax]),
                std::string("rotational Burgers support about ") + kAxisName[ax] +
                    " (k [N m/rad], c [N m s/rad] for [N/m], [N s/m]): ");
  for (BodyId b : m_bodies)
    if (b < 0 || b >= world.bodyCount())
      pr.add("rotational Burgers support: body id " + std::to_string(b) + " does not exist (0.." +
             std::to_string(world.bodyCount() - 1) + ")");
  pr.throwIfAny();
  for (int ax = 0; ax < 3; ++ax)
    if (m_axes[ax]) m_stepper[ax].emplace(m_params[ax], world.timeStep());
  storeReference(world);
}

Vec3 RotationalBurgersSupport::rotationVector(const Quat& q, const Quat& q_ref) {
  Quat d = q * q_ref.conjugate();
  // The shorter of the two quaternions of one rotation: angle in [0, pi].
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const Eigen::AngleAxisd aa(d);
  return aa.angle() * aa.axis();
}

void RotationalBurgersSupport::storeReference(const DemWorld& world) {
  m_ref.resize(m_bodies.size());
  for (size_t k = 0; k < m_bodies.size(); ++k) m_ref[k] = world.orientation(m_bodies[k]);
  m_state.assign(m_bodies.size(), {});
  m_moment.assign(m_bodies.size(), Vec3::Zero());
  m_rotation.assign(m_bodies.size(), Vec3::Zero());
}

void RotationalBurgersSupport::restore(std::vector<Quat> reference,
                                       std::vector<std::array<rheology::BurgersState, 3>> states) {
  SUBGRADE_ASSERT(reference.size() == m_bodies.size() && states.size() == m_bodies.size(),
                  "checkpoint does not match the rotational support");
  m_ref = std::move(reference);
  m_state = std::move(states);
}

void RotationalBurgersSupport::apply(DemWorld& world) {
  for (int ax = 0; ax < 3; ++ax)
    if (m_axes[ax] && world.timeStep() != m_stepper[ax]->dt())
      m_stepper[ax].emplace(m_params[ax], world.timeStep());
  for (size_t k = 0; k < m_bodies.size(); ++k) {
    const BodyId b = m_bodies[k];
    // Rotation at the force-evaluation time: the orientations the contact forces just used.
    const Vec3 theta = rotationVector(world.orientation(b), m_ref[k]);
    Vec3 m = Vec3::Zero();
    for (int ax = 0; ax < 3; ++ax)
      if (m_axes[ax]) m[ax] = -m_stepper[ax]->step(m_state[k][ax], theta[ax]);
    m_rotation[k] = theta;
    m_moment[k] = m;
    world.addTorque(b, m);
  }
}

double RotationalBurgersSupport::rotationalStiffness() const {
  double k = 0.0;
  for (int ax = 0; ax < 3; ++ax)
    if (m_axes[ax]) k = std::max(k, m_stepper[ax]->effectiveStiffness());
  return k;
}

}  // namespace subgrade::world
