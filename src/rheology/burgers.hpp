#pragma once
/// The Burgers rheological element (paper §2.1, Fig. 1): Maxwell spring k1 and dashpot c1 in series
/// with a Kelvin-Voigt branch (k2 || c2). Scalar, displacement-driven, no Bullet.
///
/// Internal variables: s = displacement of dashpot c1, z = displacement of the Kelvin-Voigt branch;
/// the total displacement u is the input and the element force is
///   F = k1 (u - s - z) = c1 ds/dt = k2 z + c2 dz/dt.
/// Switched-off parts keep their variable at zero (c1 < 0: s = 0; c2 < 0: z = 0). With k1 = +inf
/// the Maxwell spring is rigid, u = s + z, and F depends on the displacement rate.
///
/// Supported parameter sets (validate() rejects everything else):
///   k1 finite: Elastic/Winkler (c1 < 0, c2 < 0), Maxwell (c1 > 0, c2 < 0), Zener (c1 < 0, c2 > 0),
///              Burgers (c1 > 0, c2 > 0).
///   k1 = inf:  Kelvin-Voigt (c1 < 0, c2 > 0), a pure dashpot c1 (c1 > 0, c2 < 0; classified as
///              Maxwell, its k1 -> inf limit) and dashpot c1 in series with Kelvin-Voigt (c1 > 0,
///              c2 > 0; classified as Burgers, its k1 -> inf limit). k1 = inf with both dashpots
///              off would be a rigid constraint and is rejected.
///   c1 = 0 or c2 = 0 exactly is rejected (ambiguous: use a negative value to switch a part off),
///   and so is an infinite dashpot (a locked dashpot is a switched-off one: use a negative value).
///   k2 is ignored while the Kelvin-Voigt branch is off.
#include <string>
#include <vector>

namespace subgrade::rheology {

/// Parameters of one Burgers element, as in the paper. Negative dashpots switch parts off.
struct BurgersParams {
  double k1 = 1.0e4;  ///< Maxwell spring stiffness [N/m]; +inf = rigid (Kelvin-Voigt model)
  double c1 = -1.0;   ///< Maxwell dashpot [N s/m]; negative: dashpot off (locked)
  double k2 = 1.0e4;  ///< Kelvin-Voigt spring stiffness [N/m]; unused when the branch is off
  double c2 = -1.0;   ///< Kelvin-Voigt dashpot [N s/m]; negative: whole Kelvin-Voigt branch off

  bool maxwellDashpotOn() const { return c1 > 0.0; }
  bool kelvinVoigtOn() const { return c2 > 0.0; }
};

/// Which model a parameter set degenerates to.
enum class BurgersModel { Elastic, Maxwell, KelvinVoigt, Zener, Burgers };

/// Every problem with a parameter set, one message each naming the parameter, its value and the
/// allowed range (empty: valid).
std::vector<std::string> validate(const BurgersParams& p);

/// The model of a valid parameter set: decided by which dashpots are on; with c1 off and c2 on,
/// k1 finite is Zener and k1 = inf Kelvin-Voigt. k1 = inf with c1 on gives Maxwell (pure dashpot)
/// or Burgers (dashpot + Kelvin-Voigt), the k1 -> inf limits of those models.
BurgersModel classify(const BurgersParams& p);
/// Lower-case name of a model ("elastic", "maxwell", "kelvin-voigt", "zener", "burgers").
const char* modelName(BurgersModel m);

/// Internal state of one scalar element between steps. The zero state is the element relaxed at
/// u = 0. With k1 = inf a state must satisfy s + z = u_prev (the stepper keeps it so).
struct BurgersState {
  double s = 0.0;       ///< displacement of Maxwell dashpot c1 [m]
  double z = 0.0;       ///< displacement of the Kelvin-Voigt branch [m]
  double u_prev = 0.0;  ///< total displacement at the previous step [m]
};

/// Discrete propagator of one scalar element at a fixed time step. Exact when the total
/// displacement varies linearly over the step, and stable for any dt (matrix exponential of the
/// internal-variable ODE). Immutable after construction: share one per parameter set and dt.
///
/// With x = [s, z] the internal variables obey x' = A x + b u(t); for u linear over the step the
/// exact solution is x_{n+1} = Phi x_n + G0 u_n + G1 u_{n+1}, Phi = exp(A dt) (eigenvalues of A are
/// negative: |Phi| < 1 for every dt). The force at the end of the step, F_{n+1}, is consistent with
/// u_{n+1} (no one-step lag) and affine in it. For k1 = inf the force contains the displacement
/// rate, which the scheme takes as (u_{n+1} - u_n)/dt: exact for linear u, first order for curved
/// u.
class BurgersStepper {
 public:
  /// Throws InputError if the parameters are invalid or dt <= 0 (every problem listed).
  BurgersStepper(const BurgersParams& p, double dt);

  /// Advances the state from u_prev to u over one step and returns the element force [N]
  /// (positive when the element is extended, i.e. the reaction on the body is -force).
  double step(BurgersState& st, double u) const {
    const double f = peek(st, u);
    const double s = m_phi[0][0] * st.s + m_phi[0][1] * st.z + m_g0[0] * st.u_prev + m_g1[0] * u;
    const double z = m_phi[1][0] * st.s + m_phi[1][1] * st.z + m_g0[1] * st.u_prev + m_g1[1] * u;
    st.s = s;
    st.z = z;
    st.u_prev = u;
    return f;
  }

  /// Force the element would carry at displacement u after one step from st, without advancing [N].
  double peek(const BurgersState& st, double u) const {
    return m_fu1 * u + m_fu0 * st.u_prev + m_fs * st.s + m_fz * st.z;
  }

  /// dF/du for one step: the stiffness the integrator sees (for the critical time step) [N/m].
  double effectiveStiffness() const { return m_fu1; }

  /// The model the parameters degenerate to.
  BurgersModel model() const { return m_model; }

  /// The (validated) parameters [N/m, N s/m].
  const BurgersParams& params() const { return m_p; }
  /// The time step the propagator was built for [s].
  double dt() const { return m_dt; }

 private:
  BurgersParams m_p;
  double m_dt;
  BurgersModel m_model;
  // Discrete update: [s, z]_{n+1} = Phi [s, z]_n + G0 u_n + G1 u_{n+1}. Rows and columns of a
  // switched-off variable are zero, so it stays exactly zero.
  double m_phi[2][2] = {{0, 0}, {0, 0}};
  double m_g0[2] = {0, 0};
  double m_g1[2] = {0, 0};
  // Force at the end of the step from the state at its start:
  // F_{n+1} = fu1 u_{n+1} + fu0 u_n + fs s_n + fz z_n.
  double m_fu1 = 0.0, m_fu0 = 0.0, m_fs = 0.0, m_fz = 0.0;
};

}  // namespace subgrade::rheology
