#include "rheology/burgers.hpp"

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/error.hpp"
#include "core/types.hpp"

namespace subgrade::rheology {

namespace {

// A dashpot value is valid when it is finite and non-zero: > 0 switches the part on, < 0 (also
// -inf) off. Zero is ambiguous (a dashpot of zero viscosity would carry no force, which is not what
// "off" means here: off = locked), and +inf is a locked dashpot, which a negative value expresses.
constexpr double kMinTimeScale = 1e-12;  // [s]

void checkDashpot(std::vector<std::string>& problems, const char* name, double c,
                  const char* part) {
  if (std::isnan(c) || c == 0.0 || c == kInf) {
    problems.push_back(std::string(name) + " [N s/m] = " + formatValue(c) +
                       " is invalid: allowed finite > 0 (" + part + " on) or < 0 (" + part +
                       " off; use a negative value to switch it off)");
  }
}

}  // namespace

std::vector<std::string> validate(const BurgersParams& p) {
  std::vector<std::string> problems;
  if (!(p.k1 > 0.0)) {  // written so that NaN fails too
    problems.push_back("k1 [N/m] = " + formatValue(p.k1) +
                       " is invalid: allowed > 0 (inf for a rigid Maxwell spring)");
  }
  checkDashpot(problems, "c1", p.c1, "Maxwell dashpot");
  checkDashpot(problems, "c2", p.c2, "Kelvin-Voigt branch");
  if (p.kelvinVoigtOn() && !(p.k2 > 0.0 && std::isfinite(p.k2))) {
    problems.push_back(
        "k2 [N/m] = " + formatValue(p.k2) +
        " is invalid while the Kelvin-Voigt branch is on (c2 > 0): allowed finite > 0");
  }
  // A dashpot so small against a spring that its time scale c/k vanishes makes the propagator
  // overflow (c2 = 5e-324 gives k2/c2 = inf): below 1e-12 s a dashpot is no dashpot.
  const auto checkTimeScale = [&](const char* c_name, double c, const char* k_name, double k) {
    if (!(c > 0.0) || !(k > 0.0) || std::isinf(k) || std::isinf(c)) return;
    if (!(c / k >= kMinTimeScale))
      problems.push_back(std::string(c_name) + " [N s/m] = " + formatValue(c) +
                         " is invalid: its time scale " + c_name + "/" + k_name + " = " +
                         formatValue(c / k) + " s is below " + formatValue(kMinTimeScale) +
                         " s; allowed " + c_name + " >= " + formatValue(kMinTimeScale * k) +
                         " N s/m, or < 0 to switch it off");
  };
  if (problems.empty()) {
    checkTimeScale("c1", p.c1, "k1", p.k1);
    if (p.kelvinVoigtOn()) {  // the stiffer of the two springs it meets sets its time scale
      const bool k1_stiffer = !std::isinf(p.k1) && p.k1 > p.k2;
      checkTimeScale("c2", p.c2, k1_stiffer ? "k1" : "k2", k1_stiffer ? p.k1 : p.k2);
    }
  }
  if (p.k1 == kInf && p.c1 < 0.0 && p.c2 < 0.0) {
    problems.push_back("k1 [N/m] = inf is invalid with both dashpots off (c1 = " +
                       formatValue(p.c1) + ", c2 = " + formatValue(p.c2) +
                       "): that is a rigid constraint; allowed finite > 0 (elastic support), or "
                       "inf with c1 > 0 or c2 > 0");
  }
  return problems;
}

BurgersModel classify(const BurgersParams& p) {
  if (p.maxwellDashpotOn())
    return p.kelvinVoigtOn() ? BurgersModel::Burgers : BurgersModel::Maxwell;
  if (p.kelvinVoigtOn()) return std::isinf(p.k1) ? BurgersModel::KelvinVoigt : BurgersModel::Zener;
  return BurgersModel::Elastic;
}

const char* modelName(BurgersModel m) {
  switch (m) {
    case BurgersModel::Elastic:
      return "elastic";
    case BurgersModel::Maxwell:
      return "maxwell";
    case BurgersModel::KelvinVoigt:
      return "kelvin-voigt";
    case BurgersModel::Zener:
      return "zener";
    case BurgersModel::Burgers:
      return "burgers";
  }
  return "unknown";
}

BurgersStepper::BurgersStepper(const BurgersParams& p, double dt)
    : m_p(p), m_dt(dt), m_model(classify(p)) {
  Problems problems;
  problems.addAll(validate(p));
  if (!(dt > 0.0 && std::isfinite(dt))) {
    problems.add("dt [s] = " + formatValue(dt) + " is invalid: allowed finite > 0");
  }
  problems.throwIfAny();

  const bool on_s = p.maxwellDashpotOn();
  const bool on_z = p.kelvinVoigtOn();

  if (std::isinf(p.k1)) {
    // Rigid Maxwell spring: u = s + z, and the rate over the step v = (u_{n+1} - u_n)/dt is
    // constant for linear u, so each sub-case has a closed form.
    if (on_s && !on_z) {
      // Pure dashpot: s = u, F = c1 v.
      m_g1[0] = 1.0;
      m_fu1 = p.c1 / dt;
      m_fu0 = -p.c1 / dt;
    } else if (!on_s && on_z) {
      // Kelvin-Voigt: z = u, F = k2 u + c2 v.
      m_g1[1] = 1.0;
      m_fu1 = p.k2 + p.c2 / dt;
      m_fu0 = -p.c2 / dt;
    } else {
      // Dashpot c1 in series with Kelvin-Voigt: c1 s' = k2 z + c2 z' and s' + z' = v give
      //   z' = (c1 v - k2 z) / (c1 + c2),   F = c1 (k2 z + c2 v) / (c1 + c2),
      // solved exactly over the step for constant v: z_{n+1} = e z_n + g (u_{n+1} - u_n).
      const double csum = p.c1 + p.c2;
      const double e = std::exp(-p.k2 * dt / csum);
      const double g = -std::expm1(-p.k2 * dt / csum) * p.c1 / (p.k2 * dt);
      m_phi[1][1] = e;
      m_g0[1] = -g;
      m_g1[1] = g;
      // s_{n+1} = u_{n+1} - z_{n+1}
      m_phi[0][1] = -e;
      m_g0[0] = g;
      m_g1[0] = 1.0 - g;
      const double w = p.c1 / csum;
      m_fz = w * p.k2 * e;
      m_fu1 = w * (p.k2 * g + p.c2 / dt);
      m_fu0 = -m_fu1;
    }
  } else if (!on_s && !on_z) {
    // Elastic/Winkler: F = k1 u.
    m_fu1 = p.k1;
  } else {
    // x = [s, z]:  s' = (k1/c1) (u - s - z),  z' = (k1/c2) (u - s - z) - (k2/c2) z.
    // Switched-off variables get zero rows and columns. With normalised time theta = t/dt and
    // u(theta) = u_n + theta (u_{n+1} - u_n), the augmented system [x, u, w]' = N [x, u, w], w =
    // du/dtheta,
    //   N = [[A dt, b dt, 0], [0, 0, 1], [0, 0, 0]],
    // gives exp(N) = [[Phi, E2, E3], ...] and x_{n+1} = Phi x_n + E2 u_n + E3 (u_{n+1} - u_n)
    // (Van Loan's block formula). The scaling keeps all entries of N of order dt/tau.
    Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
    if (on_s) {
      const double r = p.k1 / p.c1 * dt;
      n(0, 0) = -r;
      if (on_z) n(0, 1) = -r;
      n(0, 2) = r;
    }
    if (on_z) {
      const double r = p.k1 / p.c2 * dt;
      if (on_s) n(1, 0) = -r;
      n(1, 1) = -r - p.k2 / p.c2 * dt;
      n(1, 2) = r;
    }
    n(2, 3) = 1.0;
    const Eigen::Matrix4d e = n.exp();
    const bool on[2] = {on_s, on_z};
    for (int i = 0; i < 2; ++i) {
      if (!on[i]) continue;
      for (int j = 0; j < 2; ++j) {
        if (on[j]) m_phi[i][j] = e(i, j);
      }
      m_g1[i] = e(i, 3);
      m_g0[i] = e(i, 2) - e(i, 3);
    }
    // F_{n+1} = k1 (u_{n+1} - s_{n+1} - z_{n+1}), expanded in the state at the start of the step.
    m_fu1 = p.k1 * (1.0 - m_g1[0] - m_g1[1]);
    m_fu0 = -p.k1 * (m_g0[0] + m_g0[1]);
    m_fs = -p.k1 * (m_phi[0][0] + m_phi[1][0]);
    m_fz = -p.k1 * (m_phi[0][1] + m_phi[1][1]);
  }

  const double all[] = {m_phi[0][0], m_phi[0][1], m_phi[1][0], m_phi[1][1], m_g0[0], m_g0[1],
                        m_g1[0],     m_g1[1],     m_fu1,       m_fu0,       m_fs,    m_fz};
  for (double v : all) SUBGRADE_ASSERT(std::isfinite(v), "Burgers propagator is not finite");
}

}  // namespace subgrade::rheology
