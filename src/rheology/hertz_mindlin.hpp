#pragma once
/// Hertz-Mindlin contact with viscous damping from a coefficient of restitution, Coulomb friction,
/// and elastic-plastic rolling and twisting resistance (paper §2.3). Pure functions, no Bullet.
///
/// Conventions (shared with linear_contact): the normal n points from body a to body b, the overlap
/// delta > 0 in contact, v = rel_velocity (b minus a at the contact point), vn = v.n (> 0:
/// separating), vt = v - vn n, w = rel_angular_velocity (omega_b - omega_a). The returned load acts
/// on b; a gets the opposite force and moment (the world adds the lever-arm moments of the force
/// itself).
///
/// The law, with a = sqrt(R* delta) the Hertz contact radius [m]:
/// - normal:     Fn = max(0, (4/3) E* sqrt(R*) delta^(3/2) - cn vn),
///               cn = alpha sqrt(m* Sn), Sn = dFn/d(delta) = 2 E* a (Tsuji-type damping).
///   No tensile force: near the end of a damped rebound the dashpot would pull (cn |vn| grows like
///   delta^(1/4) while the spring falls like delta^(3/2)); the total is clamped at 0, so the bodies
///   coast apart with Fn = 0 for the last part of the overlap. dampingFactorForRestitution()
///   includes this clamp, so the rebound restitution is exactly the input e.
/// - tangential: the elastic force from the history is rotated into the current tangent plane
///   (magnitude kept), incremented by -kt vt dt with kt = 8 G* a, then the viscous part -ct vt with
///   ct = alpha sqrt(m* kt) (same alpha, tangential stiffness, same effective mass m*; this is a
///   damping choice, not a tangential restitution) is added. The Coulomb cap |Ft| <= mu Fn applies
///   to the elastic + viscous sum; when it is reached the capped sum is stored as the new history
///   (the spring sits at the yield force while sliding, so it never points along the slip).
///   The history is only projected, not also spun about the normal with the pair (Yade's twist
///   correction), which is second order in the rotation per step.
/// - rolling:    elastic-plastic spring on the rolling part wr = w - (w.n) n: the history moment
///   is rotated into the current tangent plane (magnitude kept), incremented by -kr wr dt with
///   kr = kt R*^2, and capped at |Mr| <= mu_r R* Fn. No rolling viscosity.
/// - twisting:   the same about the normal: Mtw -= ktw (w.n) dt, ktw = kt R*^2, |Mtw| <= mu_r R* Fn
///   (the "resistance of the same kind"; a Mindlin-Deresiewicz torsion cap (2/3) mu a Fn
///   would be far weaker, a << R*). So no particle spins freely about a contact normal.
/// - mu and mu_r are the smaller of the pair: a wall with mu = 0 is frictionless; its rolling
///   resistance is whatever its HertzMaterial::rolling_friction says (default 0.1).
///
/// R* (effectiveRadius): R_a R_b/(R_a+R_b) for two spheres, R for a sphere on a flat face (tile,
/// wall, plate facet): the true Hertz sphere-plane value. Note: Yade's Ig2 functors pass R/2 for a
/// sphere on a box and 2R/3 for a sphere on a facet (its "refR" convention), so its sphere-wall
/// contacts are softer than Hertz by sqrt(2) resp. sqrt(3/2); we do not follow that.
#include <string>
#include <vector>

#include "rheology/contact_types.hpp"

namespace subgrade::rheology {

/// Elastic and frictional properties of one material (Table 1 of the paper).
struct HertzMaterial {
  double young = 1.0e9;           ///< Young's modulus E [Pa]
  double poisson = 0.25;          ///< Poisson's ratio nu [-]
  double friction = 0.577;        ///< Coulomb friction coefficient mu = tan(phi) [-]
  double rolling_friction = 0.1;  ///< rolling resistance mu_r [-]: moment cap mu_r R* Fn
};

/// Every problem with a material, naming the field, its value and the allowed range.
std::vector<std::string> validate(const HertzMaterial& m);

/// Constants of one material pair, computed once at set-up.
struct HertzMindlinPair {
  double E_star = 0.0;       ///< effective Young's modulus 1/[(1-nu_a^2)/E_a + (1-nu_b^2)/E_b] [Pa]
  double G_star = 0.0;       ///< effective shear modulus 1/[(2-nu_a)/G_a + (2-nu_b)/G_b] [Pa]
  double mu = 0.0;           ///< friction coefficient: the smaller of the pair [-]
  double mu_r = 0.0;         ///< rolling resistance coefficient: the smaller of the pair [-]
  double alpha = 0.0;        ///< damping factor derived from the restitution coefficient [-]
  double restitution = 1.0;  ///< the coefficient of restitution it was built for [-]
  // Derived constants for the hot path (filled by makeHertzMindlinPair; 0 if built by hand).
  double kn_coef = 0.0;  ///< (4/3) E*: Fn_elastic = kn_coef a delta [Pa]
  double kt_coef = 0.0;  ///< 8 G*: kt = kt_coef a [Pa]
  double cn_coef = 0.0;  ///< alpha sqrt(2 E*): cn = cn_coef sqrt(m* a) [Pa^0.5]
  double ct_coef = 0.0;  ///< alpha sqrt(8 G*): ct = ct_coef sqrt(m* a) [Pa^0.5]
};

/// Pair constants for materials a and b and a normal coefficient of restitution e in [0.01, 1].
/// Throws InputError listing every problem (materials prefixed "material a: "/"material b: ").
HertzMindlinPair makeHertzMindlinPair(const HertzMaterial& a, const HertzMaterial& b,
                                      double restitution);

/// Damping factor alpha [-] that makes a Hertzian head-on impact rebound with restitution e.
/// With m* d''(delta) = -Fn and the damping above, K = (4/3) E* sqrt(R*), delta = delta0 x,
/// t = (delta0 / v0) tau, delta0 = (m* v0^2 / K)^(2/5), every impact (any speed, masses, radii,
/// moduli) becomes x'' = -max(0, x^(3/2) + sqrt(3/2) alpha x^(1/4) x'), x(0) = 0, x'(0) = 1, and
/// e(alpha) = -x' when x returns to 0. This is integrated (RK4, step 1e-4 in tau, e accurate to
/// ~1e-6) and inverted by bisection on alpha; results are cached per e. Values: e = 0.9 ->
/// 0.062559, e = 0.5 -> 0.466068, e = 0.1 -> 2.269743. The closed form alpha ~ 2 sqrt(5/6) |ln e| /
/// sqrt(ln^2 e + pi^2) of Tsuji-type laws gives 0.0612, 0.3934, 1.079 (rebounding with e = 0.902,
/// 0.550, 0.253 under the no-tension clamp). e in [0.01, 1]; outside it throws InputError.
/// Thread-safe; ~50 ms per new e.
double dampingFactorForRestitution(double e);

/// Restitution [-] of a head-on Hertzian impact with damping factor alpha (the forward map above).
double restitutionForDampingFactor(double alpha);

/// Effective radius: R_a R_b / (R_a + R_b); pass kInf for a flat face (gives the other radius) [m].
double effectiveRadius(double r_a, double r_b);
/// Effective mass: m_a m_b / (m_a + m_b); pass kInf for an immovable body [kg].
double effectiveMass(double m_a, double m_b);

/// The contact law. R_star [m], m_star [kg]. Updates the pair history (rotated into the current
/// tangent plane). Returns zero load and leaves history untouched if overlap <= 0.
/// Allocation-free; two square roots plus one per non-zero history term, more only when capping.
ContactLoad hertzMindlin(const HertzMindlinPair& pair, double R_star, double m_star,
                         const ContactKinematics& k, ContactHistory& h);

/// Normal stiffness dFn/d(delta) = 2 E* sqrt(R* delta) at an overlap [N/m] (critical time step).
double hertzNormalStiffness(const HertzMindlinPair& pair, double R_star, double overlap);

/// Rayleigh time step of a sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E/(2(1+nu)) [s].
double rayleighTimeStep(double radius, double density, double young, double poisson);

}  // namespace subgrade::rheology
