#include "rheology/creep_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unsupported/Eigen/NonLinearOptimization>

#include "core/error.hpp"

namespace subgrade::rheology {

namespace {

// Parameters of the compliance model in log form: x = [log a0, (log b0), log a_i.., (log tau_i..)]
// with a0 = 1/k0, b0 = 1/c0, a_i = 1/k_i: positive by construction.
struct Layout {
  int n_units = 1;
  bool maxwell = true;
  bool free_times = true;
  int size() const { return 1 + (maxwell ? 1 : 0) + n_units * (free_times ? 2 : 1); }
  int a(int i) const { return 1 + (maxwell ? 1 : 0) + i; }
  int tau(int i) const { return 1 + (maxwell ? 1 : 0) + n_units + i; }
};

// The terms of the compliance: 1 (elastic, a0), t (Maxwell, b0), 1 - exp(-t/tau) (a unit, a_i)
// and that unit's derivative with respect to tau.
enum class Term { Elastic, Maxwell, Unit, UnitDTau };

// The creep function g(x) of a term for x = t - t' >= 0 and its integral G(x) = int_0^x g.
double creepOf(Term k, double x, double tau) {
  switch (k) {
    case Term::Elastic:
      return 1.0;
    case Term::Maxwell:
      return x;
    case Term::Unit:
      return -std::expm1(-x / tau);
    case Term::UnitDTau:
      return -x / (tau * tau) * std::exp(-x / tau);
  }
  return 0.0;
}
double integralOf(Term k, double x, double tau) {
  switch (k) {
    case Term::Elastic:
      return x;
    case Term::Maxwell:
      return 0.5 * x * x;
    case Term::Unit:
      return x + tau * std::expm1(-x / tau);
    case Term::UnitDTau:
      return std::expm1(-x / tau) + x / tau * std::exp(-x / tau);
  }
  return 0.0;
}

// The response at sample j of one term to the load F sampled at t, linear between samples and
// zero before the first: the step F_0 at t_0 gives F_0 g(t_j - t_0), each segment m of rate r_m
// gives r_m (G(t_j - t_m) - G(t_j - t_{m+1})), exact (Boltzmann superposition).
double historyResponse(const std::vector<double>& t, const std::vector<double>& F, int j, Term k,
                       double tau) {
  const auto sj = static_cast<size_t>(j);
  const double tj = t[sj];
  double v = F[0] * creepOf(k, tj - t[0], tau);
  for (size_t m = 0; m < sj; ++m) {
    const double r = (F[m + 1] - F[m]) / (t[m + 1] - t[m]);
    if (r != 0.0) v += r * (integralOf(k, tj - t[m], tau) - integralOf(k, tj - t[m + 1], tau));
  }
  return v;
}

// Levenberg-Marquardt functor: residuals (J(t_j) - y_j) / scale, analytic Jacobian.
struct ComplianceFunctor {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const std::vector<double>* t;
  const Eigen::VectorXd* y;
  Layout lay;
  const std::vector<double>* fixed_tau;
  double scale;
  // The load at each sample for a load history (piecewise linear between the samples, zero
  // before the first); nullptr: a constant load, y = u / load.
  const std::vector<double>* F = nullptr;

  int inputs() const { return lay.size(); }
  int values() const { return static_cast<int>(y->size()); }
  double tauOf(const Eigen::VectorXd& x, int i) const {
    return lay.free_times ? std::exp(x[lay.tau(i)]) : (*fixed_tau)[static_cast<size_t>(i)];
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    if (F != nullptr) return historyValues(x, f);
    for (int j = 0; j < values(); ++j) {
      const double tj = (*t)[static_cast<size_t>(j)];
      double v = std::exp(x[0]);
      if (lay.maxwell) v += std::exp(x[1]) * tj;
      for (int i = 0; i < lay.n_units; ++i)
        v += std::exp(x[lay.a(i)]) * -std::expm1(-tj / tauOf(x, i));
      f[j] = (v - (*y)[j]) / scale;
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) const {
    if (F != nullptr) return historyJacobian(x, jac);
    for (int j = 0; j < values(); ++j) {
      const double tj = (*t)[static_cast<size_t>(j)];
      jac(j, 0) = std::exp(x[0]) / scale;
      if (lay.maxwell) jac(j, 1) = std::exp(x[1]) * tj / scale;
      for (int i = 0; i < lay.n_units; ++i) {
        const double tau = tauOf(x, i), ai = std::exp(x[lay.a(i)]), e = std::exp(-tj / tau);
        jac(j, lay.a(i)) = ai * (1.0 - e) / scale;
        if (lay.free_times) jac(j, lay.tau(i)) = -ai * e * tj / tau / scale;
      }
    }
    return 0;
  }
  // Under a load history u(t_j) = sum over the terms of coefficient x response, each response
  // the superposition of historyResponse (above).
  int historyValues(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    for (int j = 0; j < values(); ++j) {
      double v = std::exp(x[0]) * historyResponse(*t, *F, j, Term::Elastic, 0.0);
      if (lay.maxwell) v += std::exp(x[1]) * historyResponse(*t, *F, j, Term::Maxwell, 0.0);
      for (int i = 0; i < lay.n_units; ++i)
        v += std::exp(x[lay.a(i)]) * historyResponse(*t, *F, j, Term::Unit, tauOf(x, i));
      f[j] = (v - (*y)[j]) / scale;
    }
    return 0;
  }
  int historyJacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) const {
    for (int j = 0; j < values(); ++j) {
      jac(j, 0) = std::exp(x[0]) * historyResponse(*t, *F, j, Term::Elastic, 0.0) / scale;
      if (lay.maxwell)
        jac(j, 1) = std::exp(x[1]) * historyResponse(*t, *F, j, Term::Maxwell, 0.0) / scale;
      for (int i = 0; i < lay.n_units; ++i) {
        const double tau = tauOf(x, i), ai = std::exp(x[lay.a(i)]);
        jac(j, lay.a(i)) = ai * historyResponse(*t, *F, j, Term::Unit, tau) / scale;
        // d/d(log tau) = tau d/dtau.
        if (lay.free_times)
          jac(j, lay.tau(i)) = ai * tau * historyResponse(*t, *F, j, Term::UnitDTau, tau) / scale;
      }
    }
    return 0;
  }
};

// The warnings of CreepFit: units that carry almost none of the compliance at t_max, and
// parameters whose standard error exceeds their value.
void noteUndetermined(CreepFit& fit, double t_max, bool maxwell) {
  const KelvinChainParams& p = fit.params;
  const double j_end = creepCompliance(p, t_max);
  char buf[256];
  const auto loose = [&](const char* name, double v, double se, const char* unit) {
    if (!(se <= std::abs(v))) {
      std::snprintf(buf, sizeof buf,
                    "%s = %.4g %s is not determined by the data: its standard error %.3g %s "
                    "exceeds it",
                    name, v, unit, se, unit);
      fit.warnings.emplace_back(buf);
    }
  };
  if (maxwell) loose("c0", p.c0, fit.se_c0, "N s/m");
  for (int i = 0; i < p.n; ++i) {
    const double k = p.k[static_cast<size_t>(i)], c = p.c[static_cast<size_t>(i)];
    const double share = -std::expm1(-t_max * k / c) / k / j_end;
    if (share < kNegligibleShare) {
      std::snprintf(buf, sizeof buf,
                    "unit %d (k%d = %.4g N/m, c%d = %.4g N s/m) carries %.2g of the compliance at "
                    "the last sample (t = %.4g s): the data need fewer units",
                    i + 1, i + 1, k, i + 1, c, share, t_max);
      fit.warnings.emplace_back(buf);
      continue;
    }
    const std::string ki = "k" + std::to_string(i + 1), ci = "c" + std::to_string(i + 1);
    loose(ki.c_str(), k, fit.se_k[static_cast<size_t>(i)], "N/m");
    loose(ci.c_str(), c, fit.se_c[static_cast<size_t>(i)], "N s/m");
  }
}

std::vector<double> logSpacedTimes(int n, double t_max) {
  // From a fiftieth to a third of the record: the times a record of that length resolves.
  const double lo = t_max / 50.0, hi = t_max / 3.0;
  std::vector<double> tau(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    tau[static_cast<size_t>(i)] =
        n == 1 ? std::sqrt(lo * hi) : lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
  return tau;
}

}  // namespace

CreepData readCreepCsv(const std::filesystem::path& file, bool load_history) {
  std::ifstream in(file);
  if (!in) throw IoError("cannot read " + file.string());
  Problems pr;
  const std::string name = file.string();
  std::string line;
  if (!std::getline(in, line))
    throw InputError({name + ": empty file: expected the header "
                             "t_s,displacement_m,load_N"});
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t_s,displacement_m,load_N")
    throw InputError({name + ": header '" + line +
                      "' is invalid: allowed exactly t_s,displacement_m,load_N (SI units)"});
  CreepData d;
  std::vector<double> loads;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    double v[3];
    const char* p = line.data();
    const char* end = line.data() + line.size();
    bool ok = true;
    for (int c = 0; c < 3 && ok; ++c) {
      const auto res = std::from_chars(p, end, v[c]);
      ok = res.ec == std::errc() && std::isfinite(v[c]);
      p = res.ptr;
      if (ok && c < 2) ok = p < end && *p++ == ',';
    }
    if (!ok || p != end) {
      pr.add(name + " line " + std::to_string(row) + ": '" + line +
             "' is invalid: allowed three finite numbers t_s,displacement_m,load_N");
      continue;
    }
    if (v[0] < 0.0)
      pr.add(name + " line " + std::to_string(row) + ": t_s = " + formatValue(v[0]) +
             " is invalid: allowed >= 0 (the load is applied at t = 0)");
    if (!d.t.empty() && !(v[0] > d.t.back()))
      pr.add(name + " line " + std::to_string(row) + ": t_s = " + formatValue(v[0]) +
             " is invalid: allowed > the previous time " + formatValue(d.t.back()) +
             " (strictly increasing)");
    d.t.push_back(v[0]);
    d.u.push_back(v[1]);
    loads.push_back(v[2]);
  }
  if (pr.empty()) {
    if (d.t.size() < 2)
      pr.add(name + ": " + std::to_string(d.t.size()) +
             " data rows are too few: allowed at least 2 (more than the fitted parameters)");
    else if (load_history) {
      if (std::all_of(loads.begin(), loads.end(), [](double f) { return f == 0.0; }))
        pr.add(name +
               ": load_N = 0 on every row is invalid: allowed a load history that is "
               "not zero throughout");
      d.F = loads;
    } else if (!(loads[0] != 0.0))
      pr.add(name + ": load_N = 0 is invalid: allowed a non-zero constant load");
    else
      for (size_t k = 1; k < loads.size(); ++k)
        if (std::abs(loads[k] - loads[0]) > 1e-6 * std::abs(loads[0])) {
          pr.add(name + ": load_N = " + formatValue(loads[k]) + " at t_s = " + formatValue(d.t[k]) +
                 " differs from the first row's " + formatValue(loads[0]) +
                 ": allowed a constant load (a creep test)");
          break;
        }
  }
  pr.throwIfAny();
  d.load = loads[0];
  return d;
}

std::vector<std::string> validate(const CreepFitOptions& o, const CreepData& d) {
  std::vector<std::string> problems;
  if (o.units < 1 || o.units > kMaxKelvinUnits)
    problems.push_back("--units = " + std::to_string(o.units) + " is invalid: allowed 1.." +
                       std::to_string(kMaxKelvinUnits));
  const Layout lay{std::clamp(o.units, 1, kMaxKelvinUnits), o.maxwell, o.free_times};
  if (static_cast<int>(d.t.size()) <= lay.size())
    problems.push_back(std::to_string(d.t.size()) + " data rows are too few for " +
                       std::to_string(lay.size()) + " parameters: allowed more rows than that");
  return problems;
}

CreepFit fitCreep(const CreepData& data, const CreepFitOptions& o) {
  Problems pr;
  pr.addAll(validate(o, data));
  pr.throwIfAny();
  const int n = static_cast<int>(data.t.size());
  // A load history fits the displacement itself; a constant load the compliance u / load.
  const bool history = !data.F.empty();
  const double per_load = history ? 1.0 : data.load;
  Eigen::VectorXd y(n);
  for (int j = 0; j < n; ++j) y[j] = data.u[static_cast<size_t>(j)] / per_load;
  const double scale = std::max(y.cwiseAbs().maxCoeff(), 1e-300);
  const std::vector<double> tau0 = logSpacedTimes(o.units, data.t.back());

  // Linear least squares on the fixed times: y = a0 + b0 t + sum a_i (1 - e^{-t/tau_i}).
  const Layout fixed{o.units, o.maxwell, false};
  Eigen::MatrixXd a(n, fixed.size());
  for (int j = 0; j < n; ++j) {
    const double tj = data.t[static_cast<size_t>(j)];
    if (history) {
      a(j, 0) = historyResponse(data.t, data.F, j, Term::Elastic, 0.0);
      if (o.maxwell) a(j, 1) = historyResponse(data.t, data.F, j, Term::Maxwell, 0.0);
      for (int i = 0; i < o.units; ++i)
        a(j, fixed.a(i)) =
            historyResponse(data.t, data.F, j, Term::Unit, tau0[static_cast<size_t>(i)]);
      continue;
    }
    a(j, 0) = 1.0;
    if (o.maxwell) a(j, 1) = tj;
    for (int i = 0; i < o.units; ++i)
      a(j, fixed.a(i)) = -std::expm1(-tj / tau0[static_cast<size_t>(i)]);
  }
  const Eigen::VectorXd coef = a.colPivHouseholderQr().solve(y);

  const Layout lay{o.units, o.maxwell, o.free_times};
  Eigen::VectorXd x(lay.size());
  // Start from the linear fit, with a term that came out non-positive set to a small share.
  const double floor_term = 1e-3 * scale;
  for (int i = 0; i < fixed.size(); ++i) x[i] = std::log(std::max(coef[i], floor_term));
  if (o.maxwell) x[1] = std::log(std::max(coef[1], floor_term / data.t.back()));
  if (o.free_times)
    for (int i = 0; i < o.units; ++i) x[lay.tau(i)] = std::log(tau0[static_cast<size_t>(i)]);

  ComplianceFunctor f{&data.t, &y, lay, &tau0, scale, history ? &data.F : nullptr};
  Eigen::LevenbergMarquardt<ComplianceFunctor> lm(f);
  lm.parameters.xtol = 1e-14;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 2000 * lay.size();
  lm.minimize(x);

  CreepFit fit;
  fit.iterations = static_cast<int>(lm.iter);
  Eigen::VectorXd r(n);
  f(x, r);
  Eigen::MatrixXd jac(n, lay.size());
  f.df(x, jac);
  // Covariance of x from the residual variance and the normal matrix (both in units of scale).
  const double dof = static_cast<double>(n - lay.size());
  const double s2 = r.squaredNorm() / dof;
  const Eigen::MatrixXd cov = s2 * (jac.transpose() * jac).inverse();
  const auto sd = [&](int i) { return std::sqrt(std::max(cov(i, i), 0.0)); };

  KelvinChainParams& p = fit.params;
  p.k0 = std::exp(-x[0]);
  fit.se_k0 = p.k0 * sd(0);
  p.c0 = -1.0;
  if (o.maxwell) {
    p.c0 = std::exp(-x[1]);
    fit.se_c0 = p.c0 * sd(1);
  }
  for (int i = 0; i < o.units; ++i) {
    const double ki = std::exp(-x[lay.a(i)]), tau = f.tauOf(x, i);
    p.addUnit(ki, ki * tau);
    fit.se_k.push_back(ki * sd(lay.a(i)));
    // log c = log tau - log a: the variances add less twice their covariance.
    double var = cov(lay.a(i), lay.a(i));
    if (o.free_times) var += cov(lay.tau(i), lay.tau(i)) - 2.0 * cov(lay.a(i), lay.tau(i));
    fit.se_c.push_back(ki * tau * std::sqrt(std::max(var, 0.0)));
  }
  fit.u_fit.resize(static_cast<size_t>(n));
  double ss = 0.0;
  for (int j = 0; j < n; ++j) {
    fit.u_fit[static_cast<size_t>(j)] = (r[j] * scale + y[j]) * per_load;
    const double e = fit.u_fit[static_cast<size_t>(j)] - data.u[static_cast<size_t>(j)];
    ss += e * e;
  }
  fit.rms_residual = std::sqrt(ss / n);
  noteUndetermined(fit, data.t.back(), o.maxwell);
  const std::vector<std::string> bad = validate(p);
  if (!bad.empty()) {
    Problems q;
    q.addAll(bad, "the fitted chain is not valid (too few or too noisy data?): ");
    q.throwIfAny();
  }
  return fit;
}

}  // namespace subgrade::rheology
