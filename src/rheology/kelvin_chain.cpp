#include "rheology/kelvin_chain.hpp"

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/error.hpp"
#include "core/types.hpp"

namespace subgrade::rheology {

namespace {

constexpr double kMinTimeScale = 1e-12;  // [s], as for the Burgers element

// A dashpot is valid when finite and non-zero: > 0 on, < 0 (also -inf) off (the Burgers rule).
void checkDashpot(std::vector<std::string>& problems, const std::string& name, double c,
                  const char* part) {
  if (std::isnan(c) || c == 0.0 || c == kInf) {
    problems.push_back(name + " [N s/m] = " + formatValue(c) + " is invalid: allowed finite > 0 (" +
                       part + " on) or < 0 (" + part +
                       " off; use a negative value to switch it off)");
  }
}

void checkTimeScale(std::vector<std::string>& problems, const std::string& c_name, double c,
                    const std::string& k_name, double k) {
  if (!(c / k >= kMinTimeScale))
    problems.push_back(c_name + " [N s/m] = " + formatValue(c) + " is invalid: its time scale " +
                       c_name + "/" + k_name + " = " + formatValue(c / k) + " s is below " +
                       formatValue(kMinTimeScale) + " s; allowed " + c_name +
                       " >= " + formatValue(kMinTimeScale * k) + " N s/m, or < 0 to switch it off");
}

// The propagator from exp of the augmented (m+2) x (m+2) matrix, m = N + 1 internal variables,
// at a fixed size per N so that N = 1 runs the very arithmetic of the Burgers stepper's Matrix4d.
template <int D>
void propagate(const Eigen::Matrix<double, D, D>& n, int m, double (*phi)[kMaxKelvinUnits + 1],
               double* g0, double* g1, const bool* on) {
  const Eigen::Matrix<double, D, D> e = n.exp();
  for (int i = 0; i < m; ++i) {
    if (!on[i]) continue;
    for (int j = 0; j < m; ++j)
      if (on[j]) phi[i][j] = e(i, j);
    g1[i] = e(i, m + 1);
    g0[i] = e(i, m) - e(i, m + 1);
  }
}

template <int D>
void propagateFixed(const Eigen::MatrixXd& n, int m, double (*phi)[kMaxKelvinUnits + 1], double* g0,
                    double* g1, const bool* on) {
  const Eigen::Matrix<double, D, D> nf = n;
  propagate<D>(nf, m, phi, g0, g1, on);
}

}  // namespace

void KelvinChainParams::addUnit(double k_i, double c_i) {
  if (n >= kMaxKelvinUnits) {
    ++n;  // validate() reports it
    return;
  }
  k[static_cast<size_t>(n)] = k_i;
  c[static_cast<size_t>(n)] = c_i;
  ++n;
}

KelvinChainParams fromBurgers(const BurgersParams& p) {
  KelvinChainParams q;
  q.k0 = p.k1;
  q.c0 = p.c1;
  q.addUnit(p.k2, p.c2);
  return q;
}

std::vector<std::string> validate(const KelvinChainParams& p) {
  std::vector<std::string> problems;
  if (!(p.k0 > 0.0 && std::isfinite(p.k0)))  // written so that NaN fails too
    problems.push_back("k0 [N/m] = " + formatValue(p.k0) +
                       " is invalid: allowed finite > 0 (a rigid series spring is the Burgers "
                       "element's k1 = inf)");
  checkDashpot(problems, "c0", p.c0, "Maxwell dashpot");
  if (p.n < 0 || p.n > kMaxKelvinUnits) {
    problems.push_back("number of Kelvin-Voigt units = " + std::to_string(p.n) +
                       " is invalid: allowed 0.." + std::to_string(kMaxKelvinUnits));
    return problems;
  }
  for (int i = 0; i < p.n; ++i) {
    const std::string idx = std::to_string(i + 1);
    const double k = p.k[static_cast<size_t>(i)], c = p.c[static_cast<size_t>(i)];
    checkDashpot(problems, "c" + idx + " (unit " + idx + ")", c, "Kelvin-Voigt unit");
    if (c > 0.0 && !(k > 0.0 && std::isfinite(k)))
      problems.push_back("k" + idx + " (unit " + idx + ") [N/m] = " + formatValue(k) +
                         " is invalid while the unit is on (c" + idx + " > 0): allowed finite > 0");
  }
  if (!problems.empty()) return problems;
  // Time scales below 1e-12 s make the propagator overflow: such a dashpot is no dashpot.
  if (p.maxwellDashpotOn()) checkTimeScale(problems, "c0", p.c0, "k0", p.k0);
  for (int i = 0; i < p.n; ++i) {
    if (!p.unitOn(i)) continue;
    const std::string idx = std::to_string(i + 1);
    const double k = p.k[static_cast<size_t>(i)];
    const bool k0_stiffer = p.k0 > k;  // the stiffer of the two springs it meets sets its scale
    checkTimeScale(problems, "c" + idx, p.c[static_cast<size_t>(i)], k0_stiffer ? "k0" : "k" + idx,
                   k0_stiffer ? p.k0 : k);
  }
  return problems;
}

double creepCompliance(const KelvinChainParams& p, double t) {
  double j = 1.0 / p.k0;
  if (p.maxwellDashpotOn()) j += t / p.c0;
  for (int i = 0; i < p.n; ++i) {
    if (!p.unitOn(i)) continue;
    const double k = p.k[static_cast<size_t>(i)], c = p.c[static_cast<size_t>(i)];
    j += -std::expm1(-k * t / c) / k;
  }
  return j;
}

std::complex<double> complexStiffness(const KelvinChainParams& p, double omega) {
  using C = std::complex<double>;
  C j(1.0 / p.k0, 0.0);
  if (p.maxwellDashpotOn()) j += 1.0 / C(0.0, omega * p.c0);
  for (int i = 0; i < p.n; ++i) {
    if (!p.unitOn(i)) continue;
    j += 1.0 / C(p.k[static_cast<size_t>(i)], omega * p.c[static_cast<size_t>(i)]);
  }
  return 1.0 / j;
}

KelvinChainStepper::KelvinChainStepper(const KelvinChainParams& p, double dt) : m_p(p), m_dt(dt) {
  Problems problems;
  problems.addAll(validate(p));
  if (!(dt > 0.0 && std::isfinite(dt)))
    problems.add("dt [s] = " + formatValue(dt) + " is invalid: allowed finite > 0");
  problems.throwIfAny();

  const int m = p.n + 1;
  bool on[kDim] = {};
  on[0] = p.maxwellDashpotOn();
  bool any = on[0];
  for (int i = 0; i < p.n; ++i) any |= on[i + 1] = p.unitOn(i);
  if (!any) {
    m_fu1 = p.k0;  // elastic: F = k0 u
    return;
  }
  // x = [s, z_1..z_N]:  s' = (k0/c0) (u - s - sum z),  z_i' = (k0/c_i) (u - s - sum z) - (k_i/c_i)
  // z_i. Switched-off variables get zero rows and columns. In normalised time theta = t/dt with
  // u linear over the step, the augmented [x, u, w]' = N [x, u, w], w = du/dtheta, gives x_{n+1} =
  // Phi x_n + E2 u_n + E3 (u_{n+1} - u_n) from exp(N) (Van Loan); entries of N are of order dt/tau.
  Eigen::MatrixXd nm = Eigen::MatrixXd::Zero(m + 2, m + 2);
  for (int i = 0; i < m; ++i) {
    if (!on[i]) continue;
    const double c = i == 0 ? p.c0 : p.c[static_cast<size_t>(i - 1)];
    const double r = p.k0 / c * dt;
    for (int j = 0; j < m; ++j)
      if (on[j]) nm(i, j) = -r;
    if (i > 0) nm(i, i) = -r - p.k[static_cast<size_t>(i - 1)] / c * dt;
    nm(i, m) = r;
  }
  nm(m, m + 1) = 1.0;
  switch (m + 2) {
    case 3:
      propagateFixed<3>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 4:
      propagateFixed<4>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 5:
      propagateFixed<5>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 6:
      propagateFixed<6>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 7:
      propagateFixed<7>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 8:
      propagateFixed<8>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 9:
      propagateFixed<9>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 10:
      propagateFixed<10>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    case 11:
      propagateFixed<11>(nm, m, m_phi, m_g0, m_g1, on);
      break;
    default:
      SUBGRADE_ASSERT(false, "Kelvin chain size out of range");
  }
  // F_{n+1} = k0 (u_{n+1} - s_{n+1} - sum z_{n+1}), expanded in the state at the start of the
  // step; the sums run in the order of the Burgers stepper's.
  double g1 = 1.0, g0 = 0.0;
  for (int i = 0; i < m; ++i) g1 -= m_g1[i];
  for (int i = 0; i < m; ++i) g0 = i == 0 ? m_g0[0] : g0 + m_g0[i];
  m_fu1 = p.k0 * g1;
  m_fu0 = -p.k0 * g0;
  for (int j = 0; j < m; ++j) {
    double col = m_phi[0][j];
    for (int i = 1; i < m; ++i) col += m_phi[i][j];
    m_fx[j] = -p.k0 * col;
  }
  for (int i = 0; i < m; ++i) {
    SUBGRADE_ASSERT(std::isfinite(m_g0[i]) && std::isfinite(m_g1[i]) && std::isfinite(m_fx[i]),
                    "Kelvin chain propagator is not finite");
    for (int j = 0; j < m; ++j)
      SUBGRADE_ASSERT(std::isfinite(m_phi[i][j]), "Kelvin chain propagator is not finite");
  }
  SUBGRADE_ASSERT(std::isfinite(m_fu1) && std::isfinite(m_fu0),
                  "Kelvin chain propagator is not finite");
}

}  // namespace subgrade::rheology
