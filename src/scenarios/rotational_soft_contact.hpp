#pragma once
/// The rotational soft contact on the DEM world (beyond the paper): a sphere guided vertically
/// (only its z free) at an eccentricity e from the tilt axis is dropped onto the top face of a
/// tile whose centre is held fixed (translations locked by its dof mask) and which tilts about x
/// on a rotational Zener support; frictionless linear contact k3. Compared with the independent
/// Boost.Odeint reference.
#include <string>
#include <vector>

#include "reference/rotational_soft_contact_reference.hpp"
#include "scenarios/soft_contact.hpp"

namespace subgrade::scenarios {

/// The scene (defaults: the case of docs/validation.md, SI units as stated per field).
struct RotationalSoftContactConfig {
  double dt = 1.0e-5;         ///< DEM time step [s]
  double t_end = 2.0;         ///< simulated time [s]
  double sample_dt = 1.0e-3;  ///< output interval [s]
  double radius = 0.1;        ///< sphere radius r [m]
  double density = 1000.0;    ///< sphere density [kg/m^3] (m = 4.1888 kg)
  double eccentricity = 0.1;  ///< sphere centre's y from the tilt axis e [m]
  double drop = 0.05;         ///< gap between the sphere's lowest point and the level face [m]
  double tile_x = 0.4, tile_y = 0.4, tile_z = 0.02;  ///< tile size [m]
  double tile_mass = 2.0;                            ///< tile mass [kg]
  double k1 = 840.0;  ///< Maxwell spring of the rotational support [N m/rad]
  double c1 = -1.0;   ///< Maxwell dashpot [N m s/rad]; negative: off (Zener)
  double k2 = 840.0;  ///< Kelvin-Voigt spring [N m/rad]
  double c2 = 42.0;   ///< Kelvin-Voigt dashpot [N m s/rad]
  double k3 = 1.0e4;  ///< linear contact stiffness [N/m]
  double g = 10.0;    ///< gravitational acceleration [m/s^2]
};

/// Every problem, naming the option, its value and the allowed range.
std::vector<std::string> validate(const RotationalSoftContactConfig& c);

/// One output row at a force-evaluation time.
struct RotationalSoftContactRow {
  double t = 0.0;               ///< [s]
  double z = 0.0;               ///< sphere centre height (the level face at z = 0) [m]
  double theta = 0.0;           ///< tile tilt about x, positive: the +y side rises [rad]
  double normal_force = 0.0;    ///< contact force on the sphere (normal to the face) [N]
  double contact_moment = 0.0;  ///< moment of the contact on the tile about x [N m]
  double support_moment = 0.0;  ///< moment of the support on the tile about x [N m]
};

/// The DEM run: its samples and counters.
struct RotationalSoftContactDem {
  std::vector<RotationalSoftContactRow> rows;  ///< every sample_dt from t = 0
  int episodes = 0;                            ///< contact episodes, counted every step
  long steps = 0;                              ///< DEM steps [-]
  double wall_seconds = 0.0;                   ///< wall time of the stepping loop [s]
};

/// Runs the DEM. Throws InputError on a bad config and std::runtime_error (with the step report's
/// message) if the run becomes unhealthy.
RotationalSoftContactDem runRotationalSoftContactDem(const RotationalSoftContactConfig& c);

/// The reference's parameters for a config (exact tilted-face geometry, as the DEM's sphere-box
/// contact measures it).
reference::RotationalSoftContactParams referenceParams(const RotationalSoftContactConfig& c);

/// The reference for the same config (Boost.Odeint, independent code).
reference::RotationalSoftContactSolution runRotationalSoftContactReference(
    const RotationalSoftContactConfig& c);

/// The DEM against the reference, over the common samples.
struct RotationalSoftContactComparison {
  double max_abs_dz = 0.0;                 ///< max over samples of |z_dem - z_ref| [m]
  double t_max_abs_dz = 0.0;               ///< where it occurs [s]
  double max_abs_dtheta = 0.0;             ///< max over samples of |theta_dem - theta_ref| [rad]
  double t_max_abs_dtheta = 0.0;           ///< where it occurs [s]
  double max_abs_theta = 0.0;              ///< largest |theta| of the reference [rad]
  std::vector<Peak> peaks_dem, peaks_ref;  ///< normal force peaks per contact episode
  int episodes_dem = 0, episodes_ref = 0;  ///< contact episodes [-]
};

/// The DEM against the reference, sample by sample (same times).
RotationalSoftContactComparison compare(const RotationalSoftContactDem& dem,
                                        const reference::RotationalSoftContactSolution& ref,
                                        const RotationalSoftContactConfig& c);

}  // namespace subgrade::scenarios
