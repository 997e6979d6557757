#pragma once
/// The critical time step of a contact, as the world's health check estimates it, usable without a
/// world (a scenario's pre-run check): the stiffness a contact couples into a sphere's translation
/// and the step 2/sqrt(lambda) of the largest eigenvalue bound lambda of M^-1/2 K M^-1/2.
#include <algorithm>
#include <cmath>

#include "core/types.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "rheology/linear_contact.hpp"
#include "world/contact_model.hpp"

namespace subgrade::world {

/// The stiffness a contact of normal stiffness kn and tangential stiffness kt couples into a
/// sphere's translation, with the rotation coupling of a tangential spring on a sphere
/// (1/m + r^2/I = 3.5/m): kc = max(kn, 3.5 kt) [N/m].
inline double criticalStiffness(double kn, double kt) { return std::max(kn, 3.5 * kt); }

/// kc of a linear contact (constant stiffnesses) [N/m].
inline double criticalStiffness(const rheology::LinearContactParams& p) {
  return criticalStiffness(p.kn, p.kt);
}

/// kc of a Hertz-Mindlin contact of effective radius R* [m] at an overlap [m] (0 if not
/// touching): kn = 2 E* sqrt(R* d), kt = kn 4 G*/E* (8 G* sqrt(R d) / (2 E* sqrt(R d))) [N/m].
inline double criticalStiffness(const rheology::HertzMindlinPair& pair, double effective_radius,
                                double overlap) {
  const double kn = rheology::hertzNormalStiffness(pair, effective_radius, overlap);
  const double kt = kn * 4.0 * pair.G_star / pair.E_star;
  return criticalStiffness(kn, kt);
}

/// The larger of the bending and twisting stiffness a Hertz-Mindlin contact of tangential
/// stiffness kt [N/m] puts on a sphere's rotation, as the contact law derives them: YadeMindlin
/// kr, ktw as given or kt Rbar^2, Epsd2 kt R*^2, None 0 [N m/rad].
inline double rollingStiffness(const rheology::HertzMindlinPair& pair, double kt,
                               double effective_radius, double mean_radius) {
  switch (pair.rolling) {
    case rheology::RollingModel::YadeMindlin: {
      const double k_derived = kt * mean_radius * mean_radius;
      return std::max(pair.kr > 0.0 ? pair.kr : k_derived, pair.ktw > 0.0 ? pair.ktw : k_derived);
    }
    case rheology::RollingModel::Epsd2:
      return kt * effective_radius * effective_radius;
    case rheology::RollingModel::None:
      break;
  }
  return 0.0;
}

/// The Gershgorin row bound of a sphere's rotation from one Hertz-Mindlin contact [1/s^2]: the
/// tangential spring kt [N/m] at the lever arm r [m] plus the bending stiffness kr [N m/rad],
/// coupled to the sphere's own translation (mass m [kg], inertia I [kg m^2]) and, for a movable
/// partner (finite m_partner), to its translation and, for a sphere (finite r_partner), to its
/// rotation (inertia I_partner).
inline double sphereRotationRow(double kt, double kr, double r, double m, double I,
                                double m_partner, double r_partner, double I_partner) {
  double l = (kt * r * r + kr) / I + kt * r / std::sqrt(m * I);
  if (std::isfinite(m_partner)) {
    l += kt * r / std::sqrt(I * m_partner);
    if (std::isfinite(r_partner)) l += (kt * r * r_partner + kr) / std::sqrt(I * I_partner);
  }
  return l;
}

/// kc of a contact with this model [N/m]; effective_radius [m] and overlap [m] are read by
/// Hertz-Mindlin only (see hertzEffectiveRadius); 0 for Kind::None.
inline double criticalStiffness(const ContactModel& model, double effective_radius,
                                double overlap) {
  switch (model.kind) {
    case ContactModel::Kind::Linear:
      return criticalStiffness(model.linear);
    case ContactModel::Kind::HertzMindlin:
      return criticalStiffness(model.hertz, effective_radius, overlap);
    case ContactModel::Kind::None:
      break;
  }
  return criticalStiffness(0.0, 0.0);
}

/// R* of a Hertz-Mindlin contact as the world's contact law uses it: two spheres of radii r_a and
/// r_b, or (r_a = kInf) sphere r_b on a flat face, face_radius_factor r_b [m].
inline double hertzEffectiveRadius(const rheology::HertzMindlinPair& pair, double r_a, double r_b) {
  return std::isinf(r_a) ? pair.face_radius_factor * r_b : rheology::effectiveRadius(r_a, r_b);
}

/// The critical time step 2/sqrt(lambda) of an eigenvalue bound lambda [1/s^2]; kInf if lambda
/// is not positive [s].
inline double criticalTimeStep(double lambda) {
  return lambda > 0.0 ? 2.0 / std::sqrt(lambda) : kInf;
}

/// The critical time step of a movable body of mass m [kg] with a single contact of stiffness kc
/// [N/m] to a partner of mass m_partner [kg] (kInf: immovable): what the health check estimates
/// for that body, lambda = kc/m + kc/sqrt(m m_partner) [s].
inline double singleContactCriticalTimeStep(double kc, double m, double m_partner) {
  double lambda = kc / m;
  if (std::isfinite(m_partner)) lambda += kc / std::sqrt(m * m_partner);
  return criticalTimeStep(lambda);
}

}  // namespace subgrade::world
