// The checks before a plate-load run: everything that can fail on input fails before anything is
// written.
#include "scenarios/plate_load/preflight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "io/mesh_loader.hpp"
#include "rheology/burgers.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "scenarios/materials.hpp"
#include "world/critical_time_step.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

namespace {

/// Four significant digits, for the time step messages.
std::string g4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::vector<std::string> timeStepProblems(const PlateLoadConfig& c, bool foundation) {
  Problems pr;
  const double dt_r = rheology::rayleighTimeStep(c.r_min, c.particles.density, c.particles.young,
                                                 c.particles.poisson);
  const bool automatic = !(c.dt > 0.0);
  const double dt = automatic ? c.dt_fraction * dt_r : c.dt;
  const std::string what = automatic ? "time.dt_fraction [-] = " + g4(c.dt_fraction) +
                                           " gives dt = " + g4(dt) + " s, which"
                                     : "time.dt [s] = " + g4(dt);
  const std::string advice =
      "; recommended: time.dt = 0, i.e. time.dt_fraction = 0.25 of the Rayleigh step = " +
      g4(0.25 * dt_r) + " s";
  if (dt > dt_r) {
    pr.add(what + " is above the Rayleigh time step " + g4(dt_r) +
           " s of the smallest particle (r = " + g4(c.r_min) + " m, " + g4(dt / dt_r) +
           " times it): allowed at most that" + advice);
    return pr.items();  // the estimates below are stricter still
  }
  // The health check's estimate (world/critical_time_step.hpp, the functions it uses) for one
  // contact of an r_min particle at the overlap the health check still accepts: the stiffest
  // single contact a run may meet.
  const double overlap = world::WorldSettings{}.max_overlap_fraction * c.r_min;
  const double m_p =
      c.particles.density * 4.0 / 3.0 * std::numbers::pi * c.r_min * c.r_min * c.r_min;
  const double m_tile = c.tiles.density * tileTopArea(c) * c.tile_height;
  struct Partner {
    const char* name;
    const MaterialConfig& material;
    double radius, mass;  // kInf: a flat face, an immovable body
  };
  const Partner partners[] = {{"particle", c.particles, c.r_min, m_p},
                              {"tile", c.tiles, kInf, m_tile},
                              {"plate", c.plate_material, kInf, c.plate_mass},
                              {"wall", c.walls, kInf, kInf}};
  double dt_c = kInf;
  const char* worst = "";
  for (const Partner& q : partners) {
    const auto pair = rheology::makeHertzMindlinPair(hertzMaterial(c.particles),
                                                     hertzMaterial(q.material), c.restitution);
    // The pair's face_radius_factor is 1 here: with materials.face_radius = "yade" the world's
    // faces are softer (a smaller R*), so this estimate stays on the safe side.
    const double kc = world::criticalStiffness(
        pair, world::hertzEffectiveRadius(pair, q.radius, c.r_min), overlap);
    const double dt_q = world::singleContactCriticalTimeStep(kc, m_p, q.mass);
    if (dt_q < dt_c) {
      dt_c = dt_q;
      worst = q.name;
    }
  }
  if (dt > dt_c)
    pr.add(what + " is above the critical time step " + g4(dt_c) + " s (" + g4(dt_c / dt_r) +
           " of the Rayleigh step) of one particle-" + worst +
           " contact at the overlap limit of the health check (" + g4(overlap / c.r_min * 100.0) +
           " % of r_min = " + g4(c.r_min) + " m): allowed at most that" + advice);
  if (foundation) {
    const double k = rheology::BurgersStepper(tileBurgersParams(c), dt).effectiveStiffness();
    const double dt_s = world::criticalTimeStep(k / m_tile);
    if (dt > dt_s)
      pr.add(what + " is above the critical time step " + g4(dt_s) + " s of a tile (" + g4(m_tile) +
             " kg) on its Burgers support (stiffness " + g4(k) +
             " N/m per step at this dt, the health check's estimate): allowed at most that; reduce "
             "time.dt or the "
             "foundation's stiffness or damping (a rigid k1 makes the Kelvin-Voigt dashpot act as "
             "c2/dt)");
  }
  return pr.items();
}

CheckedInput checkInput(const PlateLoadConfig& cfg_in, const PlateLoadRunOptions& opt) {
  CheckedInput in;
  in.cfg = cfg_in;
  PlateLoadConfig& cfg = in.cfg;
  {
    Problems pr;
    pr.addAll(validate(cfg));
    pr.addAll(hostProblems(cfg));
    if (opt.stop_at < 0.0 || !std::isfinite(opt.stop_at))
      pr.add("--stop-at [s] = " + formatValue(opt.stop_at) +
             " is invalid: allowed >= 0 (0 = run to the end)");
    if (pr.empty()) {
      const bool foundation = std::find(opt.scenarios.begin(), opt.scenarios.end(),
                                        PlateScenario::Viscoelastic) != opt.scenarios.end();
      pr.addAll(timeStepProblems(cfg, foundation));
    }
    pr.throwIfAny();
  }
  // The same mesh file by another path is the same configuration.
  if (std::error_code ec; fs::exists(cfg.plate_mesh, ec)) {
    const fs::path canonical = fs::weakly_canonical(cfg.plate_mesh, ec);
    if (!ec) cfg.plate_mesh = canonical.string();
  }
  // Everything that can fail on input is checked before anything is written.
  in.mesh = io::loadMesh(cfg.plate_mesh);
  PlateLoadSimulation probe(cfg, in.mesh);
  // The step count must stay countable and finite in time.
  const double steps = cfg.t_end / probe.dt();
  if (!(steps <= kMaxSteps))
    throw InputError({"loading.t_end / dt = " + formatValue(cfg.t_end) + " s / " +
                      formatValue(probe.dt()) + " s = " + formatValue(steps) +
                      " steps is invalid: allowed at most " + formatValue(kMaxSteps) +
                      " (weeks of wall time; raise time.dt or time.dt_fraction)"});
  in.particles = probe.particleCount();
  in.dt = probe.dt();
  in.dt_rayleigh = probe.rayleighTimeStep();
  return in;
}

CheckedFolder checkFolder(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt) {
  CheckedFolder f;
  f.fp = trajectoryFingerprint(cfg);
  f.specimen_fp = specimenFingerprint(cfg);
  const std::string& specimen_fp = f.specimen_fp;
  const fs::path settled_file = opt.out_dir / "settled.ckpt";
  if (!opt.specimen.empty()) {
    f.settled = io::readCheckpoint(opt.specimen);
    const io::Checkpoint& settled = f.settled;
    if (settled.label != "settled" || settled.config_fingerprint != specimen_fp) {
      std::string why,
          diff = "its specimen key " + settled.config_fingerprint + ", this run's " + specimen_fp;
      if (const auto there = savedConfig(opt.specimen.parent_path() / "config.toml", why))
        diff = differingKeys(*there, cfg, kNotSpecimen);
      throw InputError(
          {"--specimen " + opt.specimen.string() +
           (settled.label != "settled" ? " is not a settled state (label '" + settled.label + "')"
                                       : " holds another specimen (" + diff + ")") +
           ": allowed a settled.ckpt of the same geometry, particles, materials, plate, gravity, "
           "time "
           "step and times up to t_ref (the loading, foundation and outputs may differ)"});
    }
    f.specimen_from = opt.specimen;
  }
  f.folder = inspectOutputFolder(cfg, opt);
  if (fs::exists(settled_file)) {
    io::Checkpoint c = io::readCheckpoint(settled_file);
    if (c.label == "settled" && c.config_fingerprint == specimen_fp) {
      if (f.specimen_from.empty()) {
        f.settled = std::move(c);
        f.specimen_from = settled_file;
      }
    } else if (f.folder == OutputFolder::Fresh && !opt.force) {
      // No config.toml to compare with, but a settled state that a new one would replace.
      throw InputError({settled_file.string() + " holds another specimen (label '" + c.label +
                        "', key " + c.config_fingerprint + ", this run's " + specimen_fp +
                        "); nothing was changed: write this run elsewhere with --out NEW_DIR, or "
                        "replace it with "
                        "--force"});
    } else if (opt.progress) {
      std::fprintf(opt.progress, "plate-load: %s holds another specimen; settling anew\n",
                   settled_file.c_str());
    }
  }
  return f;
}

}  // namespace subgrade::scenarios
