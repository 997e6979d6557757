#include "scenarios/din18134.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace subgrade::scenarios::din18134 {

bool isValid(const Protocol& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  return positive(p.sigma_pre) && positive(p.sigma_max) && positive(p.change_time) &&
         positive(p.hold) && p.steps >= kMinSteps && p.sigma_max / p.steps > p.sigma_pre &&
         p.sigma_max / 4.0 > p.sigma_pre;
}

std::vector<Step> schedule(const Protocol& p) {
  SUBGRADE_ASSERT(isValid(p),
                  "DIN 18134 schedule from an invalid protocol (validate the config first)");
  std::vector<Step> out;
  double t = 0.0;
  const auto add = [&](int cycle, int branch, double sigma, bool preload = false) {
    Step s;
    s.cycle = cycle;
    s.branch = branch;
    s.preload = preload;
    s.sigma = sigma;
    s.t_change = t;
    s.t_hold = t + p.change_time;
    s.t_read = s.t_hold + p.hold;
    t = s.t_read;
    out.push_back(s);
  };
  const auto level = [&p](int k) {
    return p.sigma_max * k / p.steps;
  };  // k = steps gives sigma_max exactly
  add(1, 0, p.sigma_pre, true);
  for (int k = 1; k <= p.steps; ++k) add(1, 0, level(k));
  // Unloading to 50 %, 25 % of the maximum and to the preload.
  add(1, 1, 0.5 * p.sigma_max);
  add(1, 1, 0.25 * p.sigma_max);
  add(1, 1, p.sigma_pre);
  // Reloading to the last-but-one step of the first loading.
  for (int k = 1; k < p.steps; ++k) add(2, 0, level(k));
  return out;
}

double duration(const std::vector<Step>& s) { return s.empty() ? 0.0 : s.back().t_read; }

double stressAt(const std::vector<Step>& s, double t) {
  double prev = 0.0;
  for (const Step& st : s) {
    if (t < st.t_change) return prev;
    if (t < st.t_hold)
      return prev + (st.sigma - prev) * (t - st.t_change) / (st.t_hold - st.t_change);
    if (t <= st.t_read) return st.sigma;
    prev = st.sigma;
  }
  return prev;
}

BranchFit fitBranch(const std::vector<double>& sigma, const std::vector<double>& settlement,
                    double r) {
  SUBGRADE_ASSERT(sigma.size() == settlement.size(), "one settlement per stress");
  SUBGRADE_ASSERT(sigma.size() >= 3, "a parabola needs three points");
  const double smax = *std::max_element(sigma.begin(), sigma.end());
  SUBGRADE_ASSERT(smax > 0.0, "a loading branch reaches a positive stress");
  // s = b0 + b1 x + b2 x^2 with x = sigma / smax in [0, 1]: a well-conditioned Vandermonde matrix.
  const Eigen::Index n = static_cast<Eigen::Index>(sigma.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = sigma[static_cast<size_t>(i)] / smax;
    A(i, 0) = 1.0;
    A(i, 1) = x;
    A(i, 2) = x * x;
    y(i) = settlement[static_cast<size_t>(i)];
  }
  const auto qr = A.colPivHouseholderQr();
  SUBGRADE_ASSERT(qr.rank() == 3, "a parabola needs three distinct stresses");
  const Eigen::Vector3d b = qr.solve(y);
  BranchFit f;
  f.a0 = b(0);
  f.a1 = b(1) / smax;
  f.a2 = b(2) / (smax * smax);
  f.sigma_max = smax;
  // DIN 18134: Ev = 1.5 r / (a1 + a2 sigma_max) = 1.5 r smax / (b1 + b2).
  f.Ev = 1.5 * r * smax / (b(1) + b(2));
  f.points = static_cast<int>(n);
  return f;
}

Evaluation evaluate(const std::vector<Reading>& readings, double r) {
  std::vector<double> s1, u1, s2, u2;
  const Reading* last_unloading = nullptr;
  for (const Reading& q : readings) {
    if (q.cycle == 1 && q.branch == 0) {
      s1.push_back(q.sigma);
      u1.push_back(q.settlement);
    } else if (q.cycle == 1 && q.branch == 1) {
      last_unloading = &q;
    } else if (q.cycle == 2 && q.branch == 0) {
      if (s2.empty() && last_unloading != nullptr) {
        s2.push_back(last_unloading->sigma);  // the reloading starts where the unloading ended
        u2.push_back(last_unloading->settlement);
      }
      s2.push_back(q.sigma);
      u2.push_back(q.settlement);
    }
  }
  Evaluation e;
  e.first = fitBranch(s1, u1, r);
  e.reload = fitBranch(s2, u2, r);
  e.ratio = e.reload.Ev / e.first.Ev;
  e.permanent_settlement = last_unloading != nullptr ? last_unloading->settlement : 0.0;
  return e;
}

}  // namespace subgrade::scenarios::din18134
