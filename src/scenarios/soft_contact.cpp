#include "scenarios/soft_contact.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "world/burgers_support.hpp"
#include "world/dem_world.hpp"

namespace subgrade::scenarios {

namespace {
long roundRatio(double a, double b) { return std::lround(a / b); }

double sphereMass(const SoftContactConfig& c) {
  return c.density * 4.0 / 3.0 * std::numbers::pi * c.radius * c.radius * c.radius;
}
}  // namespace

std::vector<std::string> validate(const SoftContactConfig& c) {
  Problems pr;
  requirePositive(pr, "dt [s]", c.dt);
  requirePositive(pr, "t-end [s]", c.t_end);
  requirePositive(pr, "sample_dt [s]", c.sample_dt);
  requirePositive(pr, "radius [m]", c.radius);
  requirePositive(pr, "density [kg/m^3]", c.density);
  requirePositive(pr, "drop [m]", c.drop);
  requirePositive(pr, "box_x [m]", c.box_x);
  requirePositive(pr, "box_y [m]", c.box_y);
  requirePositive(pr, "box_z [m]", c.box_z);
  requirePositive(pr, "m_II [kg]", c.m_II);
  requirePositive(pr, "k3 [N/m]", c.k3);
  requirePositive(pr, "g [m/s^2]", c.g);
  rheology::BurgersParams bp{c.k1, c.c1, c.k2, c.c2};
  pr.addAll(rheology::validate(bp), "support: ");
  if (pr.empty()) {
    if (c.dt > c.sample_dt)
      pr.add("dt [s] = " + formatValue(c.dt) + " is invalid: allowed <= the output interval " +
             formatValue(c.sample_dt) + " s");
    else if (std::abs(c.sample_dt / c.dt - static_cast<double>(roundRatio(c.sample_dt, c.dt))) >
             1e-6)
      pr.add("dt [s] = " + formatValue(c.dt) +
             " is invalid: allowed values divide the output interval " + formatValue(c.sample_dt) +
             " s into a whole number of steps");
    if (c.t_end < c.sample_dt)
      pr.add("t-end [s] = " + formatValue(c.t_end) +
             " is invalid: allowed >= the output interval " + formatValue(c.sample_dt) + " s");
  }
  return pr.items();
}

SoftContactDem runSoftContactDem(const SoftContactConfig& c) {
  Problems pr;
  pr.addAll(validate(c));
  pr.throwIfAny();

  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -c.g);
  ws.dt = c.dt;
  ws.verlet_distance = 0.1 * c.radius;
  ws.threads = 1;
  // The paper's contact is deliberately soft: k3 = 1e4 N/m stops a 4.19 kg sphere arriving at
  // 4.24 m/s with an overlap of about 0.06 m (60 % of r). Allow it, but not a sphere passing
  // through.
  ws.max_overlap_fraction = 0.95;
  world::DemWorld w(ws);
  constexpr world::MaterialId kBoxMat = 0, kSphereMat = 1;
  w.setContactModel(kBoxMat, kSphereMat,
                    world::ContactModel::makeLinear({.kn = c.k3, .cn = 0.0, .kt = 0.0, .mu = 0.0}));
  // The box's top face is at z = 0; it may move only vertically (paper §2.2.2).
  world::BoxDef box;
  box.position = Vec3(0, 0, -0.5 * c.box_z);
  box.half_extents = Vec3(0.5 * c.box_x, 0.5 * c.box_y, 0.5 * c.box_z);
  box.mass = c.m_II;
  box.material = kBoxMat;
  box.dofs = world::DofMask::verticalOnly();
  const BodyId box_id = w.addBox(box);
  world::SphereDef sph;
  sph.position = Vec3(0, 0, c.drop + c.radius);
  sph.radius = c.radius;
  sph.density = c.density;
  sph.material = kSphereMat;
  const BodyId sphere_id = w.addSphere(sph);
  w.emplaceCallback<world::BurgersSupport>(w, std::vector<BodyId>{box_id},
                                           rheology::BurgersParams{c.k1, c.c1, c.k2, c.c2},
                                           world::kVerticalAxis);

  SoftContactDem out;
  out.m_I = w.mass(sphere_id);
  const long every = roundRatio(c.sample_dt, c.dt);
  const long n_samples = static_cast<long>(std::floor(c.t_end / c.sample_dt + 1e-9)) + 1;
  const long n_steps = (n_samples - 1) * every + 1;  // the last step evaluates forces at t_end
  out.rows.reserve(static_cast<size_t>(n_samples));
  const double box_ref = box.position.z();
  bool touching = false;
  w.addObserver([&](const world::DemWorld& wd) {
    const bool now = wd.activeContactCount() > 0;
    if (now && !touching) ++out.episodes;
    touching = now;
    const long n = wd.stepCount() - 1;  // index of the force-evaluation time
    if (n % every != 0) return;
    SoftContactRow row;
    row.t = static_cast<double>(n) * c.dt;
    row.x = -(wd.positionAtForces(sphere_id).z() - c.radius);
    row.y = -(wd.positionAtForces(box_id).z() - box_ref);
    row.R = wd.contactForce(sphere_id).z();
    out.rows.push_back(row);
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < n_steps; ++s) {
    const world::StepReport rep = w.step();
    if (!rep.ok()) throw std::runtime_error("DEM step failed: " + rep.message);
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.steps = n_steps;
  return out;
}

reference::SoftContactParams referenceParams(const SoftContactConfig& c) {
  reference::SoftContactParams p;
  p.m_I = sphereMass(c);
  p.m_II = c.m_II;
  p.k1 = c.k1;
  p.k2 = c.k2;
  p.c2 = c.c2;
  p.k3 = c.k3;
  p.g = c.g;
  p.x0 = -c.drop;
  return p;
}

reference::SoftContactSolution runSoftContactReference(const SoftContactConfig& c) {
  if (c.c1 > 0.0 || !std::isfinite(c.k1) || c.c2 <= 0.0)
    throw InputError(
        {"the reference solves the paper's Zener case only: c1 < 0, finite k1, c2 > 0"});
  return reference::solveSoftContact(referenceParams(c), c.t_end, c.sample_dt);
}

std::vector<Peak> forcePeaks(const std::vector<double>& t, const std::vector<double>& R) {
  std::vector<Peak> peaks;
  const size_t n = R.size();
  size_t i = 0;
  while (i < n) {
    if (R[i] <= 0.0) {
      ++i;
      continue;
    }
    size_t best = i;
    size_t j = i;
    for (; j < n && R[j] > 0.0; ++j)
      if (R[j] > R[best]) best = j;
    Peak p{t[best], R[best]};
    if (best > i && best + 1 < j) {
      // Parabola through three equally spaced samples.
      const double y0 = R[best - 1], y1 = R[best], y2 = R[best + 1];
      const double denom = y0 - 2.0 * y1 + y2;
      if (denom < 0.0) {
        const double s = 0.5 * (y0 - y2) / denom;
        const double h = t[best + 1] - t[best];
        p.t = t[best] + s * h;
        p.R = y1 - 0.25 * (y0 - y2) * s;
      }
    }
    peaks.push_back(p);
    i = j;
  }
  return peaks;
}

SoftContactComparison compare(const SoftContactDem& dem, const reference::SoftContactSolution& ref,
                              const SoftContactConfig& c) {
  SoftContactComparison cmp;
  const size_t n = std::min(dem.rows.size(), ref.samples.size());
  std::vector<double> t(n), rd(n), rr(n);
  for (size_t i = 0; i < n; ++i) {
    SUBGRADE_ASSERT(std::abs(dem.rows[i].t - ref.samples[i].t) < 1e-9, "sample times differ");
    const double dx = std::abs(dem.rows[i].x - ref.samples[i].x);
    if (dx > cmp.max_abs_dx) {
      cmp.max_abs_dx = dx;
      cmp.t_max_abs_dx = dem.rows[i].t;
    }
    t[i] = dem.rows[i].t;
    rd[i] = dem.rows[i].R;
    rr[i] = ref.samples[i].R;
  }
  cmp.peaks_dem = forcePeaks(t, rd);
  cmp.peaks_ref = forcePeaks(t, rr);
  cmp.episodes_dem = dem.episodes;
  cmp.episodes_ref = ref.contactEpisodes();
  if (n > 0) {
    cmp.x_end_dem = dem.rows[n - 1].x;
    cmp.x_end_ref = ref.samples[n - 1].x;
  }
  cmp.x_static = reference::staticDisplacement(referenceParams(c));
  return cmp;
}

}  // namespace subgrade::scenarios
