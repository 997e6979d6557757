#pragma once
/// The soft-contact validation case of paper §2.2.2 on the DEM world: a sphere dropped on a thin
/// box held by a Zener support, linear contact k3, and its comparison with the reference DAE.
#include <string>
#include <vector>

#include "reference/soft_contact_reference.hpp"

namespace subgrade::scenarios {

struct SoftContactConfig {
  double dt = 1.0e-5;         ///< DEM time step [s]
  double t_end = 10.0;        ///< simulated time [s]
  double sample_dt = 1.0e-3;  ///< output interval [s]
  double radius = 0.1;        ///< sphere radius r [m]
  double density = 1000.0;    ///< sphere density [kg/m^3] (m_I = 4.1888 kg)
  double drop = 0.9;          ///< gap between the sphere's lowest point and the box top [m]
  double box_x = 0.1, box_y = 0.1, box_z = 0.0001;  ///< box size [m]
  double m_II = 0.001;                              ///< box mass [kg]
  double k1 = 1.0e4;                                ///< Maxwell spring of the support [N/m]
  double c1 = -1.0;   ///< Maxwell dashpot [N s/m]; negative: off (Zener)
  double k2 = 1.0e4;  ///< Kelvin-Voigt spring [N/m]
  double c2 = 1.0e3;  ///< Kelvin-Voigt dashpot [N s/m]
  double k3 = 1.0e4;  ///< linear contact stiffness [N/m]
  double g = 10.0;    ///< gravitational acceleration [m/s^2]
};

/// Every problem, naming the option, its value and the allowed range.
std::vector<std::string> validate(const SoftContactConfig& c);

/// One output row: x, y positive down (x = 0 at first touch), R the contact force.
struct SoftContactRow {
  double t = 0.0;  ///< [s]
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
  double R = 0.0;  ///< [N]
};

struct SoftContactDem {
  std::vector<SoftContactRow> rows;  ///< every sample_dt from t = 0
  int episodes = 0;                  ///< contact episodes, counted every step
  long steps = 0;
  double wall_seconds = 0.0;  ///< wall time of the stepping loop [s]
  double m_I = 0.0;           ///< sphere mass [kg]
};

/// Runs the DEM. Throws InputError on a bad config and std::runtime_error (with the step report's
/// message) if the run becomes unhealthy.
SoftContactDem runSoftContactDem(const SoftContactConfig& c);

/// The reference DAE's parameters for a config (Zener support only).
reference::SoftContactParams referenceParams(const SoftContactConfig& c);

/// The reference for the same config (Boost.Odeint, independent code).
reference::SoftContactSolution runSoftContactReference(const SoftContactConfig& c);

/// A force peak located by a parabola through the largest sample and its neighbours.
struct Peak {
  double t = 0.0;  ///< [s]
  double R = 0.0;  ///< [N]
};
/// The largest force of each contact episode in a sampled series, in time order.
std::vector<Peak> forcePeaks(const std::vector<double>& t, const std::vector<double>& R);

struct SoftContactComparison {
  double max_abs_dx = 0.0;    ///< max over samples of |x_dem - x_ref| [m]
  double t_max_abs_dx = 0.0;  ///< where it occurs [s]
  std::vector<Peak> peaks_dem, peaks_ref;
  int episodes_dem = 0, episodes_ref = 0;
  double x_end_dem = 0.0, x_end_ref = 0.0, x_static = 0.0;  ///< [m]
};

SoftContactComparison compare(const SoftContactDem& dem, const reference::SoftContactSolution& ref,
                              const SoftContactConfig& c);

}  // namespace subgrade::scenarios
