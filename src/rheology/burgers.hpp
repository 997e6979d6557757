#pragma once
/// The Burgers rheological element (paper §2.1, Fig. 1): Maxwell spring k1 and dashpot c1 in series
/// with a Kelvin-Voigt branch (k2 || c2). Scalar, displacement-driven, no Bullet.
#include <string>
#include <vector>

namespace subgrade::rheology {

/// Parameters of one Burgers element, as in the paper. Negative dashpots switch parts off.
struct BurgersParams {
  double k1 = 1.0e4;   ///< Maxwell spring stiffness [N/m]; +inf = rigid (Kelvin-Voigt model)
  double c1 = -1.0;    ///< Maxwell dashpot [N s/m]; negative: dashpot off (locked)
  double k2 = 1.0e4;   ///< Kelvin-Voigt spring stiffness [N/m]; unused when the branch is off
  double c2 = -1.0;    ///< Kelvin-Voigt dashpot [N s/m]; negative: whole Kelvin-Voigt branch off

  bool maxwellDashpotOn() const { return c1 > 0.0; }
  bool kelvinVoigtOn() const { return c2 > 0.0; }
};

/// Which model a parameter set degenerates to.
enum class BurgersModel { Elastic, Maxwell, KelvinVoigt, Zener, Burgers };

/// Every problem with a parameter set, one message each naming the parameter, its value and the
/// allowed range (empty: valid).
std::vector<std::string> validate(const BurgersParams& p);

/// The model of a valid parameter set.
BurgersModel classify(const BurgersParams& p);
const char* modelName(BurgersModel m);

/// Internal state of one scalar element between steps.
struct BurgersState {
  double s = 0.0;       ///< displacement of Maxwell dashpot c1 [m]
  double z = 0.0;       ///< displacement of the Kelvin-Voigt branch [m]
  double u_prev = 0.0;  ///< total displacement at the previous step [m]
};

/// Discrete propagator of one scalar element at a fixed time step. Exact when the total
/// displacement varies linearly over the step, and stable for any dt (matrix exponential of the
/// internal-variable ODE). Immutable after construction: share one per parameter set and dt.
class BurgersStepper {
 public:
  /// Throws InputError if the parameters are invalid or dt <= 0.
  BurgersStepper(const BurgersParams& p, double dt);

  /// Advances the state from u_prev to u over one step and returns the element force [N]
  /// (positive when the element is extended, i.e. the reaction on the body is -force).
  double step(BurgersState& st, double u) const;

  /// Force the element would carry at displacement u after one step from st, without advancing.
  double peek(const BurgersState& st, double u) const;

  /// dF/du for one step: the stiffness the integrator sees (for the critical time step) [N/m].
  double effectiveStiffness() const;

  const BurgersParams& params() const { return m_p; }
  double dt() const { return m_dt; }

 private:
  BurgersParams m_p;
  double m_dt;
  // Discrete update: [s, z]_{n+1} = Phi [s, z]_n + G0 u_n + G1 u_{n+1}; F = f_u u + f_s s + f_z z.
  double m_phi[2][2] = {{0, 0}, {0, 0}};
  double m_g0[2] = {0, 0};
  double m_g1[2] = {0, 0};
  double m_fu = 0.0, m_fs = 0.0, m_fz = 0.0;
  // For k1 = inf the force needs the displacement rate: F = f_u u + f_s s + f_z z + f_du (u - u_prev).
  double m_fdu = 0.0;
};

}  // namespace subgrade::rheology
