#pragma once
/// Independent reference for the soft-contact problem (paper §2.2.1, Eqs. (2.3)-(2.5)): the DAE
/// integrated by Boost.Odeint with the contact switches located as events. Shares no code with the
/// rheology or world layers, so that one bug cannot hide in both.
#include <string>
#include <vector>

namespace subgrade::reference {

/// Parameters of the soft-contact system (Fig. 2). Defaults: the paper's §2.2.2 case.
struct SoftContactParams {
  double m_I = 4.18879020478639;  ///< upper mass (sphere r = 0.1 m, rho = 1000 kg/m^3) [kg]
  double m_II = 0.001;            ///< lower mass (the box) [kg]
  double k1 = 1.0e4;              ///< Maxwell spring of the support [N/m]
  double k2 = 1.0e4;              ///< Kelvin-Voigt spring of the support [N/m]
  double c2 = 1.0e3;              ///< Kelvin-Voigt dashpot of the support [N s/m]
  double k3 = 1.0e4;              ///< contact spring [N/m]
  double g = 10.0;                ///< gravitational acceleration [m/s^2]
  double x0 = -0.9;               ///< initial displacement of m_I (positive down, 0 at touch) [m]
  double v0 = 0.0;                ///< initial velocity of m_I (positive down) [m/s]
  double rel_tol = 1e-12;         ///< relative tolerance of the adaptive integrator [-]
  double abs_tol = 1e-14;         ///< absolute tolerance of the adaptive integrator [m]
};

/// One sample of the reference solution.
struct SoftContactSample {
  double t = 0.0;           ///< time [s]
  double x = 0.0;           ///< displacement of m_I, positive down, 0 at first touch [m]
  double y = 0.0;           ///< displacement of m_II (the box's top face), positive down [m]
  double z = 0.0;           ///< Kelvin-Voigt displacement [m]
  double R = 0.0;           ///< contact force [N]
  double x_dot = 0.0;       ///< velocity of m_I, positive down [m/s]
  double y_dot = 0.0;       ///< velocity of m_II, positive down [m/s]
  double dissipated = 0.0;  ///< energy dissipated by the dashpot c2 since t = 0 [J]
};

/// A located contact switch (x - y crossing zero).
struct SoftContactEvent {
  double t = 0.0;         ///< time of the switch [s]
  bool touching = false;  ///< true: contact starts; false: contact ends
};

struct SoftContactSolution {
  std::vector<SoftContactSample> samples;  ///< at the requested times
  std::vector<SoftContactEvent> events;    ///< every contact switch in [0, t_end]
  long accepted_steps = 0;                 ///< accepted integrator steps (diagnostic) [-]
  int contactEpisodes() const;             ///< number of contact starts
};

/// Every problem with the inputs of solveSoftContact, one line each naming the parameter, its value
/// and the allowed range; empty when all is well.
std::vector<std::string> validateSoftContact(const SoftContactParams& p, double t_end,
                                             double sample_dt);

/// Solves on [0, t_end] and samples at t = i * sample_dt (i = 0, 1, ...). Throws InputError on bad
/// parameters.
SoftContactSolution solveSoftContact(const SoftContactParams& p, double t_end, double sample_dt);

/// Static displacement of m_I at rest: m_I g / k3 + (m_I + m_II) g (1/k1 + 1/k2) [m].
double staticDisplacement(const SoftContactParams& p);

}  // namespace subgrade::reference
