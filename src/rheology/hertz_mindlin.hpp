#pragma once
/// Hertz-Mindlin contact with viscous damping from a coefficient of restitution, Coulomb friction,
/// and elastic-plastic rolling and twisting resistance (paper §2.3). Pure functions, no Bullet.
#include <string>
#include <vector>

#include "rheology/contact_types.hpp"

namespace subgrade::rheology {

/// Elastic and frictional properties of one material (Table 1 of the paper).
struct HertzMaterial {
  double young = 1.0e9;           ///< Young's modulus E [Pa]
  double poisson = 0.25;          ///< Poisson's ratio nu [-]
  double friction = 0.577;        ///< Coulomb friction coefficient mu = tan(phi) [-]
  double rolling_friction = 0.1;  ///< rolling resistance coefficient mu_r [-] (moment cap mu_r R* Fn)
};

/// Every problem with a material, naming the field, its value and the allowed range.
std::vector<std::string> validate(const HertzMaterial& m);

/// Constants of one material pair, computed once at set-up.
struct HertzMindlinPair {
  double E_star = 0.0;   ///< effective Young's modulus 1/[(1-nu_a^2)/E_a + (1-nu_b^2)/E_b] [Pa]
  double G_star = 0.0;   ///< effective shear modulus 1/[(2-nu_a)/G_a + (2-nu_b)/G_b] [Pa]
  double mu = 0.0;       ///< friction coefficient: the smaller of the pair [-]
  double mu_r = 0.0;     ///< rolling resistance coefficient: the smaller of the pair [-]
  double alpha = 0.0;    ///< damping factor derived from the restitution coefficient [-]
  double restitution = 1.0;  ///< the coefficient of restitution it was built for [-]
};

/// Pair constants for materials a and b and a normal coefficient of restitution e in (0, 1].
HertzMindlinPair makeHertzMindlinPair(const HertzMaterial& a, const HertzMaterial& b,
                                      double restitution);

/// Damping factor alpha that makes a Hertzian head-on impact rebound with restitution e.
double dampingFactorForRestitution(double e);

/// Effective radius: R_a R_b / (R_a + R_b); pass kInf for a flat face (gives the other radius) [m].
double effectiveRadius(double r_a, double r_b);
/// Effective mass: m_a m_b / (m_a + m_b); pass kInf for an immovable body [kg].
double effectiveMass(double m_a, double m_b);

/// The contact law. R_star [m], m_star [kg]. Updates the pair history (rotated into the current
/// tangent plane). Returns zero load and leaves history untouched if overlap <= 0.
ContactLoad hertzMindlin(const HertzMindlinPair& pair, double R_star, double m_star,
                         const ContactKinematics& k, ContactHistory& h);

/// Normal stiffness dFn/d(delta) at an overlap [N/m] (for the critical time step).
double hertzNormalStiffness(const HertzMindlinPair& pair, double R_star, double overlap);

/// Rayleigh time step of a sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766) [s].
double rayleighTimeStep(double radius, double density, double young, double poisson);

}  // namespace subgrade::rheology
