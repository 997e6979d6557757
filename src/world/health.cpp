#include "world/health.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "world/critical_time_step.hpp"
#include "world/dem_world.hpp"
#include "world/integrator.hpp"
#include "world/rotational_support.hpp"

namespace subgrade::world {

void HealthCheck::addRotationalSupportRows(const HealthInputs& in,
                                           std::vector<double>& lambda_rot) const {
  // The rows of a body turning on a rotational support (a tilting tile): the support's moment
  // stiffness over the body's smallest inertia about the constrained axes, and each touching
  // contact's stiffness at the lever arm of the body's bounding radius (a bound on the distance
  // to the contact point), coupled as a tangential spring on a sphere is. Nothing is added, and
  // nothing is read, without such a support.
  const BodyStore& b = in.bodies;
  bool any = false;
  for (const auto& cb : in.callbacks) {
    const auto* rs = dynamic_cast<const RotationalBurgersSupport*>(cb.get());
    if (!rs) continue;
    if (!any) m_rot_supported.assign(static_cast<size_t>(b.size()), 0);
    any = true;
    const double k = rs->rotationalStiffness();
    for (int j = 0; j < rs->size(); ++j) {
      const BodyId i = rs->body(j);
      if (b.inv_inertia_body[i].isZero()) continue;
      double inertia = kInf;
      for (int ax = 0; ax < 3; ++ax)
        if (rs->axes()[ax]) inertia = std::min(inertia, b.inertia_body[i](ax, ax));
      lambda_rot[i] += k / inertia;
      m_rot_supported[i] = 1;
    }
  }
  if (!any) return;
  const CandidateList::Pairs& pairs = in.list.pairs();
  const std::vector<std::uint8_t>& touch = in.list.touch();
  const bool evaluated = in.pair_loop.valid();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!touch[k]) continue;
    const BodyId a = pairs[k].a, bb = pairs[k].b;
    if (!m_rot_supported[a] && !m_rot_supported[bb]) continue;
    const ContactModel& model = in.models.at(b.material[a], b.material[bb]);
    double R_star = 0.0, overlap = 0.0;
    if (model.kind == ContactModel::Kind::HertzMindlin) {
      const double ra = b.kind[a] == ShapeKind::Sphere ? b.radius[a] : kInf;
      R_star = hertzEffectiveRadius(model.hertz, ra, b.radius[bb]);
      overlap = evaluated ? in.pair_loop.pairGeometry(in.list, k, b, *in.collision).overlap : 0.0;
    }
    const double kc = criticalStiffness(model, R_star, overlap);
    for (int side = 0; side < 2; ++side) {
      const BodyId i = side ? bb : a, j = side ? a : bb;
      if (!m_rot_supported[i] || b.inv_inertia_body[i].isZero()) continue;
      const double inertia = std::min(b.inertia_body[i](0, 0), b.inertia_body[i](1, 1));
      const bool movable = b.inv_mass[j] > 0.0, sphere = b.kind[j] == ShapeKind::Sphere;
      lambda_rot[i] += sphereRotationRow(kc, 0.0, b.bound_radius[i], b.mass[i], inertia,
                                         movable ? b.mass[j] : kInf, sphere ? b.radius[j] : kInf,
                                         sphere ? b.inertia_body[j](0, 0) : kInf);
    }
  }
}

double HealthCheck::estimateCriticalTimeStep(const HealthInputs& in, BodyId& worst) const {
  // Gershgorin bound on the largest eigenvalue of M^-1/2 K M^-1/2: the translation rows (with the
  // rotation coupling of a tangential spring on a sphere: 1/m + r^2/I = 3.5/m) and a sphere's
  // rotation rows (below).
  const BodyStore& b = in.bodies;
  const CandidateList::Pairs& pairs = in.list.pairs();
  const std::vector<std::uint8_t>& touch = in.list.touch();
  const int n = b.size();
  std::vector<double>& k_body = m_k_body;
  std::vector<double>& lambda = m_lambda;
  k_body.assign(static_cast<size_t>(n), 0.0);  // reuses capacity: no allocation once sized
  lambda.assign(static_cast<size_t>(n), 0.0);
  std::vector<double>& lambda_rot = m_lambda_rot;
  lambda_rot.assign(static_cast<size_t>(n), 0.0);
  const bool evaluated = in.pair_loop.valid();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!touch[k]) continue;
    const BodyId a = pairs[k].a, bb = pairs[k].b;
    const ContactModel& model = in.models.at(b.material[a], b.material[bb]);
    double R_star = 0.0, overlap = 0.0;
    if (model.kind == ContactModel::Kind::HertzMindlin) {
      const double ra = b.kind[a] == ShapeKind::Sphere ? b.radius[a] : kInf;
      R_star = hertzEffectiveRadius(model.hertz, ra, b.radius[bb]);
      // Not yet evaluated (after a restore): no overlap known, no Hertz stiffness counted.
      overlap = evaluated ? in.pair_loop.pairGeometry(in.list, k, b, *in.collision).overlap : 0.0;
    }
    const double kc = criticalStiffness(model, R_star, overlap);
    for (int side = 0; side < 2; ++side) {
      const BodyId i = side ? bb : a, j = side ? a : bb;
      if (b.inv_mass[i] == 0.0) continue;
      lambda[i] += kc / b.mass[i];
      if (b.inv_mass[j] > 0.0) lambda[i] += kc / std::sqrt(b.mass[i] * b.mass[j]);
    }
    if (model.kind != ContactModel::Kind::HertzMindlin || !(overlap > 0.0)) continue;
    // The rows of a sphere's rotation: the tangential spring at the lever arm r and the rolling
    // (or twisting) spring, coupled to both bodies' translation and to the other sphere's
    // rotation. With Yade's derived kr = kt Rbar^2 such a row is about twice a translation row.
    const double kn = rheology::hertzNormalStiffness(model.hertz, R_star, overlap);
    const double kt = kn * 4.0 * model.hertz.G_star / model.hertz.E_star;
    const double r_a = b.kind[a] == ShapeKind::Sphere ? b.radius[a] : kInf;
    const double kr =
        rollingStiffness(model.hertz, kt, R_star, rheology::meanRadius(r_a, b.radius[bb]));
    for (int side = 0; side < 2; ++side) {
      const BodyId i = side ? bb : a, j = side ? a : bb;
      if (b.inv_mass[i] == 0.0 || b.kind[i] != ShapeKind::Sphere) continue;
      const bool movable = b.inv_mass[j] > 0.0, sphere = b.kind[j] == ShapeKind::Sphere;
      lambda_rot[i] += sphereRotationRow(kt, kr, b.radius[i], b.mass[i], b.inertia_body[i](0, 0),
                                         movable ? b.mass[j] : kInf, sphere ? b.radius[j] : kInf,
                                         sphere ? b.inertia_body[j](0, 0) : kInf);
    }
  }
  for (const auto& cb : in.callbacks) cb->addStiffness(k_body);
  addRotationalSupportRows(in, lambda_rot);
  double lmax = 0.0;
  worst = kNoBody;
  for (int i = 0; i < n; ++i) {
    if (b.inv_mass[i] == 0.0) continue;
    const double l = std::max(lambda[i] + k_body[i] / b.mass[i], lambda_rot[i]);
    if (l > lmax) {
      lmax = l;
      worst = i;
    }
  }
  return criticalTimeStep(lmax);
}

StepReport HealthCheck::check(const HealthInputs& in) const {
  StepReport r;
  const WorldSettings& s = in.settings;
  const int n = in.bodies.size();
  if (in.nonfinite) {  // flagged by integrate; find the first such body
    for (int i = 0; i < n; ++i) {
      if (!isFiniteBody(in.bodies, i)) {
        r.status = StepReport::Status::NonFinite;
        r.body = i;
        r.message = "body " + std::to_string(i) +
                    ": position or velocity is not finite at t = " + formatValue(in.time) +
                    " s; likely cause: time step dt = " + formatValue(s.dt) +
                    " s above the critical one, or a non-finite force from a callback";
        return r;
      }
    }
  }
  const double max_overlap_fraction = in.pair_loop.maxOverlapFraction();
  if (max_overlap_fraction > s.max_overlap_fraction) {
    r.status = StepReport::Status::ExcessiveOverlap;
    r.value = max_overlap_fraction;
    r.message = "an overlap reached " + formatValue(std::round(max_overlap_fraction * 1000) / 10) +
                " % of the smaller radius (limit " + formatValue(s.max_overlap_fraction * 100) +
                " %) at t = " + formatValue(in.force_time) +
                " s; likely cause: time step too large for the impact speed, or a load beyond what "
                "the contact stiffness can carry";
    return r;
  }
  const int every = s.critical_dt_interval;
  if (every > 0 && (in.steps % every == 1 || every == 1)) {
    BodyId worst = kNoBody;
    const double dt_crit = estimateCriticalTimeStep(in, worst);
    if (s.dt > dt_crit) {
      r.status = StepReport::Status::TimeStepTooLarge;
      r.body = worst;
      r.value = dt_crit;
      r.message = "time step dt = " + formatValue(s.dt) + " s is above the critical time step " +
                  formatValue(dt_crit) + " s (stiffest body " + std::to_string(worst) +
                  " at t = " + formatValue(in.force_time) +
                  " s); reduce dt below the critical value";
      return r;
    }
  }
  return r;
}

}  // namespace subgrade::world
