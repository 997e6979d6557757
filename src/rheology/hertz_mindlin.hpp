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
///   (magnitude kept) and incremented by -kt vt dt with kt = 8 G* a. Coulomb (as Yade's
///   Law2_ScGeom_MindlinPhys_Mindlin): if the elastic part exceeds mu Fn the contact slides, the
///   elastic part is scaled to mu Fn and is the whole tangential force (no dashpot while sliding);
///   otherwise the viscous part -ct vt, ct = alpha sqrt(m* kt) (same alpha and m*, a damping
///   choice, not a tangential restitution), is added and the sum is held to mu Fn. The history is
///   always the elastic part alone, so a dashpot's share never comes back as spring force after a
///   stop or a slip reversal. The history is only projected, not also spun about the normal with
///   the pair (Yade's twist correction), which is second order in the rotation per step.
/// - rolling and twisting, one of two laws (RollingModel; wr = w - (w.n) n, wn = w.n):
///   * YadeMindlin, the paper's engine (Yade, Law2_ScGeom_MindlinPhys_Mindlin with
///     includeMoment = True): bending moment Mr -= kr wr dt (history rotated into the tangent
///     plane), capped at eta Rbar Fn, with Rbar = (Ra + Rb)/2 for two spheres and R for a sphere
///     on a face; eta = 0: no cap (purely elastic rolling). Twisting Mtw -= ktw wn dt, never
///     capped. kr, ktw [N m/rad] as given; 0 = derived per contact as kt Rbar^2 (Iwashita and Oda
///     1998).
///   * Epsd2 (LIGGGHTS' rolling_friction epsd2): kr = ktw = kt R*^2, |Mr| <= mu_r R* Fn, and the
///     twisting spring capped the same way; mu_r = the smaller rolling_friction of the pair.
///   * None: no moment.
///   No rolling viscosity in either.
/// - mu and mu_r are the smaller of the pair: a wall with mu = 0 is frictionless.
///
/// R* (effectiveRadius): R_a R_b/(R_a+R_b) for two spheres, R for a sphere on a flat face (tile,
/// wall, plate facet): the true Hertz sphere-plane value. Note: Yade's Ig2 functors pass R/2 for a
/// sphere on a box and 2R/3 for a sphere on a facet (its "refR" convention), so its sphere-wall
/// contacts are softer than Hertz by sqrt(2) resp. sqrt(3/2); we do not follow that.
#include <cstdint>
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

/// Poisson's ratio allowed for an isotropic elastic material: -1 < nu <= 0.5 (E* needs 1 - nu^2 > 0
/// and G = E / (2 (1 + nu)) > 0; 0.5 is the incompressible limit). The one rule, used by configs.
inline bool validPoisson(double nu) { return nu > -1.0 && nu <= 0.5; }
inline constexpr const char* kPoissonRange = "(-1, 0.5]";

/// Every problem with a material, naming the field, its value and the allowed range.
std::vector<std::string> validate(const HertzMaterial& m);

/// Which rolling/twisting resistance law a pair uses (see the header comment).
enum class RollingModel : std::uint8_t { None, Epsd2, YadeMindlin };

/// "none", "epsd2", "yade"; the names config files use.
const char* rollingModelName(RollingModel m);

/// Rolling resistance of a pair beyond the materials: the law and, for YadeMindlin, its constants.
struct RollingParams {
  RollingModel model = RollingModel::Epsd2;
  double kr = 0.0;   ///< YadeMindlin bending stiffness [N m/rad]; 0 = kt Rbar^2 per contact
  double ktw = 0.0;  ///< YadeMindlin twisting stiffness [N m/rad]; 0 = kt Rbar^2 per contact
  double eta = 0.0;  ///< YadeMindlin bending cap coefficient: |Mr| <= eta Rbar Fn [-]; 0 = no cap
};

/// Every problem with rolling parameters (kr, ktw, eta finite and >= 0).
std::vector<std::string> validate(const RollingParams& r);

/// Constants of one material pair, computed once at set-up.
struct HertzMindlinPair {
  double E_star = 0.0;       ///< effective Young's modulus 1/[(1-nu_a^2)/E_a + (1-nu_b^2)/E_b] [Pa]
  double G_star = 0.0;       ///< effective shear modulus 1/[(2-nu_a)/G_a + (2-nu_b)/G_b] [Pa]
  double mu = 0.0;           ///< friction coefficient: the smaller of the pair [-]
  double mu_r = 0.0;         ///< rolling resistance coefficient: the smaller of the pair [-]
  double alpha = 0.0;        ///< damping factor derived from the restitution coefficient [-]
  double restitution = 1.0;  ///< the coefficient of restitution it was built for [-]
  RollingModel rolling = RollingModel::Epsd2;  ///< rolling/twisting law
  double kr = 0.0;   ///< YadeMindlin bending stiffness [N m/rad]; 0 = kt Rbar^2
  double ktw = 0.0;  ///< YadeMindlin twisting stiffness [N m/rad]; 0 = kt Rbar^2
  double eta = 0.0;  ///< YadeMindlin bending cap coefficient [-]; 0 = no cap
  /// R* of a sphere of radius R on a flat face (box, facet) is face_radius_factor R: 1 is the
  /// true Hertz sphere-plane value (the default); Yade's convention is 0.5 on a box, 2/3 on a
  /// facet (the switch for the cross-check with Yade). Not used between two spheres.
  double face_radius_factor = 1.0;
  // Derived constants for the hot path (filled by makeHertzMindlinPair; 0 if built by hand).
  double kn_coef = 0.0;  ///< (4/3) E*: Fn_elastic = kn_coef a delta [Pa]
  double kt_coef = 0.0;  ///< 8 G*: kt = kt_coef a [Pa]
  double cn_coef = 0.0;  ///< alpha sqrt(2 E*): cn = cn_coef sqrt(m* a) [Pa^0.5]
  double ct_coef = 0.0;  ///< alpha sqrt(8 G*): ct = ct_coef sqrt(m* a) [Pa^0.5]
};

/// Pair constants for materials a and b, a normal coefficient of restitution e in [0.01, 1] and
/// a rolling law. Throws InputError listing every problem (materials prefixed "material a: " /
/// "material b: ", rolling parameters "rolling: ").
HertzMindlinPair makeHertzMindlinPair(const HertzMaterial& a, const HertzMaterial& b,
                                      double restitution, const RollingParams& rolling = {});

/// Problems of a pair that was filled by hand rather than by makeHertzMindlinPair (zero or
/// non-finite moduli or hot-path coefficients would silently give zero force).
std::vector<std::string> validate(const HertzMindlinPair& p);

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
/// Inline: called per contact per step.
inline double effectiveRadius(double r_a, double r_b) {
  if (std::isinf(r_a)) return r_b;
  if (std::isinf(r_b)) return r_a;
  return r_a * r_b / (r_a + r_b);
}
/// Effective mass: m_a m_b / (m_a + m_b); pass kInf for an immovable body [kg].
inline double effectiveMass(double m_a, double m_b) {
  if (std::isinf(m_a)) return m_b;
  if (std::isinf(m_b)) return m_a;
  return m_a * m_b / (m_a + m_b);
}

/// Mean radius of the rolling cap (Yade's Rbar): (R_a + R_b)/2; pass kInf for a flat face (gives
/// the other radius) [m].
inline double meanRadius(double r_a, double r_b) {
  if (std::isinf(r_a)) return r_b;
  if (std::isinf(r_b)) return r_a;
  return 0.5 * (r_a + r_b);
}

/// The contact law. R_star: effectiveRadius [m]; R_bar: meanRadius [m] (YadeMindlin rolling);
/// m_star [kg]. Updates the pair history (rotated into the current tangent plane). Returns zero
/// load and leaves history untouched if overlap <= 0. Allocation-free; two square roots plus one
/// per non-zero history term, more only when capping.
ContactLoad hertzMindlin(const HertzMindlinPair& pair, double R_star, double R_bar, double m_star,
                         const ContactKinematics& k, ContactHistory& h);

/// Normal stiffness dFn/d(delta) = 2 E* sqrt(R* delta) at an overlap [N/m] (critical time step).
double hertzNormalStiffness(const HertzMindlinPair& pair, double R_star, double overlap);

/// Rayleigh time step of a sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E/(2(1+nu)) [s].
double rayleighTimeStep(double radius, double density, double young, double poisson);

}  // namespace subgrade::rheology
