#pragma once
/// The generalized Kelvin (Prony) element: a spring k0 in series with an optional Maxwell dashpot
/// c0 and N Kelvin-Voigt units (k_i || c_i). Scalar, displacement-driven, no Bullet. The Burgers
/// element (burgers.hpp) is the case N = 1 with k1 = k0, c1 = c0, k2 = k_1, c2 = c_1.
///
/// Internal variables: s = displacement of dashpot c0, z_i = displacement of Kelvin-Voigt unit i;
/// the total displacement u is the input and the element force is
///   F = k0 (u - s - sum z_i) = c0 ds/dt = k_i z_i + c_i dz_i/dt   (every i).
/// Negative dashpots switch parts off as in the Burgers element: c0 < 0 locks the Maxwell dashpot
/// (s = 0), c_i < 0 removes unit i (z_i = 0, k_i ignored). Unlike the Burgers element, k0 must be
/// finite (the rigid-spring limits are the Burgers stepper's).
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "rheology/burgers.hpp"

namespace subgrade::rheology {

/// The most Kelvin-Voigt units a chain may have [-] (fixed so that a state is a plain value).
inline constexpr int kMaxKelvinUnits = 8;

/// Parameters of a chain. Negative dashpots switch parts off.
struct KelvinChainParams {
  double k0 = 1.0e4;  ///< series spring stiffness [N/m], finite > 0
  double c0 = -1.0;   ///< Maxwell dashpot [N s/m]; negative: off (locked)
  int n = 0;          ///< number of Kelvin-Voigt units in use, 0..kMaxKelvinUnits [-]
  std::array<double, kMaxKelvinUnits> k{};  ///< unit spring stiffnesses k_i [N/m]
  std::array<double, kMaxKelvinUnits> c{};  ///< unit dashpots c_i [N s/m]; negative: unit off

  bool maxwellDashpotOn() const { return c0 > 0.0; }
  bool unitOn(int i) const { return c[static_cast<size_t>(i)] > 0.0; }
  /// Appends a unit k [N/m], c [N s/m]; the caller keeps n <= kMaxKelvinUnits (validate checks).
  void addUnit(double k_i, double c_i);
};

/// The chain with N = 1 that is the same element as a Burgers parameter set with finite k1.
KelvinChainParams fromBurgers(const BurgersParams& p);

/// Every problem with a parameter set, one message each naming the parameter, its value and the
/// allowed range (empty: valid).
std::vector<std::string> validate(const KelvinChainParams& p);

/// Creep compliance J(t) = u(t)/F0 under a force F0 applied at t = 0 to the relaxed element:
/// 1/k0 + t/c0 + sum (1 - exp(-k_i t / c_i)) / k_i over the parts that are on [m/N].
double creepCompliance(const KelvinChainParams& p, double t);

/// Complex stiffness K*(omega) = F/u in steady harmonic motion at angular frequency omega [rad/s]
/// (> 0): the reciprocal of the series compliance 1/k0 + 1/(i omega c0) + sum 1/(k_i + i omega
/// c_i) [N/m].
std::complex<double> complexStiffness(const KelvinChainParams& p, double omega);

/// Internal state of one chain between steps. The zero state is the element relaxed at u = 0.
struct KelvinChainState {
  double s = 0.0;                           ///< displacement of Maxwell dashpot c0 [m]
  std::array<double, kMaxKelvinUnits> z{};  ///< displacements of the units [m]
  double u_prev = 0.0;                      ///< total displacement at the previous step [m]
};

/// Discrete propagator of one chain at a fixed time step, exact when the total displacement varies
/// linearly over the step and stable for any dt: x = [s, z_1..z_N] obeys x' = A x + b u(t), and
/// x_{n+1} = Phi x_n + G0 u_n + G1 u_{n+1} with Phi = exp(A dt) from Van Loan's block formula, as
/// the Burgers stepper does. Immutable after construction; step() does not allocate.
class KelvinChainStepper {
 public:
  /// Throws InputError if the parameters are invalid or dt <= 0 (every problem listed).
  KelvinChainStepper(const KelvinChainParams& p, double dt);

  /// Advances the state from u_prev to u over one step and returns the element force [N]
  /// (positive when the element is extended, i.e. the reaction on the body is -force).
  double step(KelvinChainState& st, double u) const {
    const double f = peek(st, u);
    constexpr int kDim = kMaxKelvinUnits + 1;
    double x[kDim] = {};
    const int m = m_p.n + 1;
    for (int i = 0; i < m; ++i) {
      // The same order of operations as BurgersStepper::step for N = 1.
      double v = m_phi[i][0] * st.s;
      for (int j = 1; j < m; ++j) v += m_phi[i][j] * st.z[static_cast<size_t>(j - 1)];
      x[i] = v + m_g0[i] * st.u_prev + m_g1[i] * u;
    }
    st.s = x[0];
    for (int j = 1; j < m; ++j) st.z[static_cast<size_t>(j - 1)] = x[j];
    st.u_prev = u;
    return f;
  }

  /// Force the element would carry at displacement u after one step from st, without advancing [N].
  double peek(const KelvinChainState& st, double u) const {
    double f = m_fu1 * u + m_fu0 * st.u_prev + m_fx[0] * st.s;
    for (int j = 1; j <= m_p.n; ++j) f += m_fx[j] * st.z[static_cast<size_t>(j - 1)];
    return f;
  }

  /// dF/du for one step: the stiffness the integrator sees (for the critical time step) [N/m].
  double effectiveStiffness() const { return m_fu1; }
  /// The (validated) parameters [N/m, N s/m].
  const KelvinChainParams& params() const { return m_p; }
  /// The time step the propagator was built for [s].
  double dt() const { return m_dt; }

 private:
  static constexpr int kDim = kMaxKelvinUnits + 1;
  KelvinChainParams m_p;
  double m_dt;
  // Discrete update of x = [s, z_1..z_N]; rows and columns of a switched-off variable are zero.
  double m_phi[kDim][kDim] = {};
  double m_g0[kDim] = {};
  double m_g1[kDim] = {};
  // F_{n+1} = fu1 u_{n+1} + fu0 u_n + sum_j fx_j x_j(n).
  double m_fu1 = 0.0, m_fu0 = 0.0;
  double m_fx[kDim] = {};
};

}  // namespace subgrade::rheology
