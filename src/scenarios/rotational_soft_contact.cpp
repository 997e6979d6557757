#include "scenarios/rotational_soft_contact.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "world/dem_world.hpp"
#include "world/rotational_support.hpp"

namespace subgrade::scenarios {

namespace {
long roundRatio(double a, double b) { return std::lround(a / b); }

double sphereMass(const RotationalSoftContactConfig& c) {
  return c.density * 4.0 / 3.0 * std::numbers::pi * c.radius * c.radius * c.radius;
}
}  // namespace

std::vector<std::string> validate(const RotationalSoftContactConfig& c) {
  Problems pr;
  requirePositive(pr, "dt [s]", c.dt);
  requirePositive(pr, "t-end [s]", c.t_end);
  requirePositive(pr, "sample_dt [s]", c.sample_dt);
  requirePositive(pr, "radius [m]", c.radius);
  requirePositive(pr, "density [kg/m^3]", c.density);
  requirePositive(pr, "drop [m]", c.drop);
  requirePositive(pr, "tile_x [m]", c.tile_x);
  requirePositive(pr, "tile_y [m]", c.tile_y);
  requirePositive(pr, "tile_z [m]", c.tile_z);
  requirePositive(pr, "tile_mass [kg]", c.tile_mass);
  requirePositive(pr, "k3 [N/m]", c.k3);
  requirePositive(pr, "g [m/s^2]", c.g);
  if (!std::isfinite(c.eccentricity) ||
      (std::isfinite(c.tile_y) && std::abs(c.eccentricity) >= 0.5 * c.tile_y))
    pr.add("eccentricity [m] = " + formatValue(c.eccentricity) +
           " is invalid: allowed |e| < tile_y / 2 (the sphere must land on the face)");
  pr.addAll(rheology::validate(rheology::BurgersParams{c.k1, c.c1, c.k2, c.c2}),
            "rotational support (k [N m/rad], c [N m s/rad] for [N/m], [N s/m]): ");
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

RotationalSoftContactDem runRotationalSoftContactDem(const RotationalSoftContactConfig& c) {
  Problems pr;
  pr.addAll(validate(c));
  pr.throwIfAny();

  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -c.g);
  ws.dt = c.dt;
  ws.verlet_distance = 0.1 * c.radius;
  ws.threads = 1;
  // A soft contact, as in the paper's case: overlaps of a few tenths of r are intended.
  ws.max_overlap_fraction = 0.95;
  world::DemWorld w(ws);
  constexpr world::MaterialId kTileMat = 0, kSphereMat = 1;
  w.setContactModel(kTileMat, kSphereMat,
                    world::ContactModel::makeLinear({.kn = c.k3, .cn = 0.0, .kt = 0.0, .mu = 0.0}));
  // The tile's top face is level at z = 0; its centre cannot move (translations blocked by the
  // mask, not by a stiff spring), it may only tilt about x.
  world::BoxDef tile;
  tile.position = Vec3(0, 0, -0.5 * c.tile_z);
  tile.half_extents = Vec3(0.5 * c.tile_x, 0.5 * c.tile_y, 0.5 * c.tile_z);
  tile.mass = c.tile_mass;
  tile.material = kTileMat;
  tile.dofs = world::DofMask{Vec3::Zero(), Vec3(1, 0, 0)};
  const BodyId tile_id = w.addBox(tile);
  // The sphere is guided vertically: only z is free, so the face's normal force has no sideways
  // effect and the problem stays a plane one.
  world::SphereDef sph;
  sph.position = Vec3(0, c.eccentricity, c.drop + c.radius);
  sph.radius = c.radius;
  sph.density = c.density;
  sph.material = kSphereMat;
  sph.dofs = world::DofMask::verticalOnly();
  const BodyId sphere_id = w.addSphere(sph);
  std::array<rheology::BurgersParams, 3> params{};
  params[0] = rheology::BurgersParams{c.k1, c.c1, c.k2, c.c2};
  params[1] = params[0];
  params[2] = params[0];
  auto& support = w.emplaceCallback<world::RotationalBurgersSupport>(
      w, std::vector<BodyId>{tile_id}, params, world::AxisMask{true, false, false});

  RotationalSoftContactDem out;
  const long every = roundRatio(c.sample_dt, c.dt);
  const long n_samples = static_cast<long>(std::floor(c.t_end / c.sample_dt + 1e-9)) + 1;
  const long n_steps = (n_samples - 1) * every + 1;  // the last step evaluates forces at t_end
  out.rows.reserve(static_cast<size_t>(n_samples));
  bool touching = false;
  w.addObserver([&](const world::DemWorld& wd) {
    const bool now = wd.activeContactCount() > 0;
    if (now && !touching) ++out.episodes;
    touching = now;
    const long n = wd.stepCount() - 1;  // index of the force-evaluation time
    if (n % every != 0) return;
    RotationalSoftContactRow row;
    row.t = static_cast<double>(n) * c.dt;
    const Vec3& xs = wd.positionAtForces(sphere_id);
    const Vec3& f = wd.contactForce(sphere_id);
    row.z = xs.z();
    // The support read the orientation the contact forces used: the tilt at the force time.
    row.theta = support.rotation(0).x();
    row.normal_force = f.norm();
    // Frictionless: the force on the tile acts along the normal through the sphere's centre, so
    // its moment about the tile's centre is that of -f applied at the sphere's centre.
    row.contact_moment = (xs - wd.positionAtForces(tile_id)).cross(-f).x();
    row.support_moment = support.moment(0).x();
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

reference::RotationalSoftContactParams referenceParams(const RotationalSoftContactConfig& c) {
  reference::RotationalSoftContactParams p;
  p.m = sphereMass(c);
  p.r = c.radius;
  // A solid box about its centre: I_x = m (l_y^2 + l_z^2) / 12.
  p.I = c.tile_mass * (c.tile_y * c.tile_y + c.tile_z * c.tile_z) / 12.0;
  p.h = 0.5 * c.tile_z;
  p.half_width = 0.5 * c.tile_y;
  p.e = c.eccentricity;
  p.k1 = c.k1;
  p.k2 = c.k2;
  p.c2 = c.c2;
  p.k3 = c.k3;
  p.g = c.g;
  p.u0 = c.drop + c.radius + 0.5 * c.tile_z;  // the axis is half a tile below the level face
  p.geometry = reference::TiltGeometry::Exact;
  return p;
}

reference::RotationalSoftContactSolution runRotationalSoftContactReference(
    const RotationalSoftContactConfig& c) {
  if (c.c1 > 0.0 || !std::isfinite(c.k1) || c.c2 == 0.0)
    throw InputError({"the reference solves a Zener (or spring) support only: c1 < 0, finite k1"});
  return reference::solveRotationalSoftContact(referenceParams(c), c.t_end, c.sample_dt);
}

RotationalSoftContactComparison compare(const RotationalSoftContactDem& dem,
                                        const reference::RotationalSoftContactSolution& ref,
                                        const RotationalSoftContactConfig& c) {
  RotationalSoftContactComparison cmp;
  const double axis_z = -0.5 * c.tile_z;
  const size_t n = std::min(dem.rows.size(), ref.samples.size());
  std::vector<double> t(n), fd(n), fr(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& d = dem.rows[i];
    const auto& r = ref.samples[i];
    SUBGRADE_ASSERT(std::abs(d.t - r.t) < 1e-9, "sample times differ");
    const double dz = std::abs(d.z - (r.u + axis_z));
    if (dz > cmp.max_abs_dz) {
      cmp.max_abs_dz = dz;
      cmp.t_max_abs_dz = d.t;
    }
    const double dth = std::abs(d.theta - r.theta);
    if (dth > cmp.max_abs_dtheta) {
      cmp.max_abs_dtheta = dth;
      cmp.t_max_abs_dtheta = d.t;
    }
    cmp.max_abs_theta = std::max(cmp.max_abs_theta, std::abs(r.theta));
    t[i] = d.t;
    fd[i] = d.normal_force;
    fr[i] = r.normal_force;
  }
  cmp.peaks_dem = forcePeaks(t, fd);
  cmp.peaks_ref = forcePeaks(t, fr);
  cmp.episodes_dem = dem.episodes;
  cmp.episodes_ref = ref.contactEpisodes();
  return cmp;
}

}  // namespace subgrade::scenarios
