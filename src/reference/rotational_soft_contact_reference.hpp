#pragma once
/// Independent reference for the rotational soft contact (beyond the paper): a sphere guided
/// vertically at an eccentricity e from the tilt axis falls onto the top face of a tile whose
/// centre is fixed and which tilts about x on a rotational Zener support (k1 in series with
/// k2 || c2). The ODE in (u, u', theta, theta', phi) with the contact switch located as an event,
/// integrated by Boost.Odeint; it shares no code with the rheology or world layers.
#include <string>
#include <vector>

namespace subgrade::reference {

/// How the contact gap is measured from the tilted face.
enum class TiltGeometry {
  Exact,      ///< the exact distance of the sphere centre from the tilted face plane
  SmallAngle  ///< linearised in theta: sin theta ~ theta, cos theta ~ 1
};

/// Parameters of the rotational soft contact. Angles are positive about +x (the +y side rises).
struct RotationalSoftContactParams {
  double m = 4.18879020478639;  ///< sphere mass (r = 0.1 m, rho = 1000 kg/m^3) [kg]
  double r = 0.1;               ///< sphere radius [m]
  double I = 2.0 * (0.4 * 0.4 + 0.02 * 0.02) /
             12.0;          ///< tile (2 kg, 0.4 x 0.02 m) about the axis [kg m^2]
  double h = 0.01;          ///< distance from the tilt axis (tile centre) to its top face [m]
  double half_width = 0.2;  ///< half width of the top face across the axis (along y) [m]
  double e = 0.1;           ///< eccentricity: sphere centre's y from the axis [m]
  double k1 = 840.0;        ///< Maxwell spring of the rotational support [N m/rad]
  double k2 = 840.0;        ///< Kelvin-Voigt spring [N m/rad]
  double c2 = 42.0;   ///< Kelvin-Voigt dashpot [N m s/rad]; negative: the branch is off (k1 alone)
  double k3 = 1.0e4;  ///< linear contact spring, normal to the face [N/m]
  double g = 10.0;    ///< gravitational acceleration [m/s^2]
  double u0 = 0.16;   ///< initial height of the sphere centre above the tilt axis [m]
  double v0 = 0.0;    ///< initial vertical velocity of the sphere (positive up) [m/s]
  double theta0 = 0.0;                          ///< initial tilt [rad]
  double omega0 = 0.0;                          ///< initial tilt rate [rad/s]
  double phi0 = 0.0;                            ///< initial Kelvin-Voigt angle [rad]
  TiltGeometry geometry = TiltGeometry::Exact;  ///< how the gap is measured
  double rel_tol = 1e-12;  ///< relative tolerance of the adaptive integrator [-]
  double abs_tol = 1e-15;  ///< absolute tolerance of the adaptive integrator [m, rad]
};

/// One sample of the reference solution.
struct RotationalSoftContactSample {
  double t = 0.0;               ///< time [s]
  double u = 0.0;               ///< sphere centre height above the tilt axis [m]
  double u_dot = 0.0;           ///< its rate, positive up [m/s]
  double theta = 0.0;           ///< tile tilt about x [rad]
  double theta_dot = 0.0;       ///< tilt rate [rad/s]
  double phi = 0.0;             ///< Kelvin-Voigt angle of the support [rad]
  double overlap = 0.0;         ///< contact overlap, 0 when apart [m]
  double normal_force = 0.0;    ///< contact force normal to the face [N]
  double contact_moment = 0.0;  ///< moment of the contact on the tile about x [N m]
  double support_moment = 0.0;  ///< moment of the support on the tile about x [N m]
  double dissipated = 0.0;      ///< energy dissipated by the dashpot c2 since t = 0 [J]
};

/// A located contact switch (overlap crossing zero).
struct RotationalSoftContactEvent {
  double t = 0.0;         ///< time of the switch [s]
  bool touching = false;  ///< true: contact starts; false: contact ends
};

/// The sampled solution and its located contact switches.
struct RotationalSoftContactSolution {
  std::vector<RotationalSoftContactSample> samples;  ///< at the requested times
  std::vector<RotationalSoftContactEvent> events;    ///< every contact switch in [0, t_end]
  long accepted_steps = 0;                           ///< accepted integrator steps (diagnostic) [-]
  int contactEpisodes() const;                       ///< number of contact starts [-]
};

/// Every problem with the inputs, one line each naming the parameter, its value and the allowed
/// range; empty when all is well.
std::vector<std::string> validateRotationalSoftContact(const RotationalSoftContactParams& p,
                                                       double t_end, double sample_dt);

/// Solves on [0, t_end], sampled at t = i * sample_dt. Throws InputError on bad parameters and
/// std::runtime_error if the sphere's foot leaves the top face (the model would not hold).
RotationalSoftContactSolution solveRotationalSoftContact(const RotationalSoftContactParams& p,
                                                         double t_end, double sample_dt);

/// Total mechanical energy of a sample (gravity zero at u = 0; the tile's centre does not move)
/// [J]. With the dissipated energy it is constant.
double mechanicalEnergy(const RotationalSoftContactParams& p, const RotationalSoftContactSample& s);

}  // namespace subgrade::reference
