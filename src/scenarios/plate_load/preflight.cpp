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

namespace {

// The rate of the paper preset's whole run alone on the machine, two threads, both scenarios in
// turn (docs/performance.md, "Wall time"; commit a95d085): 453,802 steps of 55,092 particles in
// 1 h 16 min 33 s are 5.4e6 particle-steps/s, its phases 5.5e6 to 6.0e6. Smaller scenes and a
// shared machine run slower (the tiny preset: 2.6e6 at one thread).
constexpr double kParticleStepsPerSecond = 5.4e6;

// Sizes measured on the outputs of the tiny (331 particles, 400 tiles) and quick (3,526
// particles, 1,600 tiles) presets, fitted as bytes per item plus a fixed header; the quick
// preset's folder, 139.2 MB, is predicted within 0.1 %. Frames (32-bit values, constant in time):
// particles_*.vtp 18,524 / 184,672 bytes, tiles_*.vtu 57,504 / 226,710, plate_*.vtp 2,605 (797
// before t_plate).
constexpr double kFrameBytesPerParticle = 52.0, kFrameParticleHeader = 1312.0;
constexpr double kFrameBytesPerTile = 141.0, kFrameTileHeader = 1104.0;
constexpr double kFramePlateBytes = 2605.0;
// settled.ckpt: 235,999 / 2,075,970 bytes (each particle's state and contact history, each tile's
// state and support).
constexpr double kCheckpointBytesPerParticle = 514.0, kCheckpointBytesPerTile = 165.0;
// The final files of one scenario: particles.csv and particles.vtk 128 + 96 bytes per particle,
// tiles.csv and tiles.vtk 27 + 248 per tile (timeseries.csv and the rest: tens of kB).
constexpr double kResultBytesPerParticle = 224.0, kResultBytesPerTile = 275.0;

}  // namespace

RunEstimate estimateRun(const CheckedInput& in, const CheckedFolder& f,
                        const PlateLoadRunOptions& opt) {
  const PlateLoadConfig& c = in.cfg;
  RunEstimate e;
  const double n = in.particles;
  const double tiles = static_cast<double>(c.tiles_nx) * static_cast<double>(c.tiles_ny);
  const bool stop = opt.stop_at > 0.0;
  const double end = stop ? std::min(opt.stop_at, loadingEndTime(c)) : loadingEndTime(c);
  const bool settles = f.specimen_from.empty();
  const double settle_end = stop ? std::min(opt.stop_at, c.t_ref) : c.t_ref;
  e.settle_steps = settles ? std::ceil(settle_end / in.dt) : 0.0;
  e.scenario_steps = std::max(0.0, std::ceil((end - c.t_ref) / in.dt));
  e.scenarios = static_cast<int>(opt.scenarios.size());
  e.particle_steps = n * (e.settle_steps + e.scenarios * e.scenario_steps);
  e.rate = kParticleStepsPerSecond;
  e.wall_seconds = e.particle_steps / e.rate;
  // Frames on the grid of vtk_interval from 0 (settling) and from t_ref, and each scenario's
  // last state (measured: tiny 25 + 2 x 26 frames, quick 81 + 2 x 122); the grid is one of steps,
  // so a quotient a rounding below an integer (0.6 / 0.025) still counts that frame.
  if (c.vtk_interval > 0.0) {
    auto grid = [&c](double span) { return std::floor(span / c.vtk_interval + 1e-6); };
    const double settle_frames = settles ? grid(settle_end) + 1.0 : 0.0;
    const double scenario_frames = end > c.t_ref ? grid(end - c.t_ref) + 2.0 : 0.0;
    e.frames = settle_frames + e.scenarios * scenario_frames;
  }
  e.frame_bytes = kFrameBytesPerParticle * n + kFrameParticleHeader + kFrameBytesPerTile * tiles +
                  kFrameTileHeader + kFramePlateBytes;
  e.checkpoint_bytes = kCheckpointBytesPerParticle * n + kCheckpointBytesPerTile * tiles;
  e.result_bytes = e.scenarios * (kResultBytesPerParticle * n + kResultBytesPerTile * tiles);
  e.total_bytes = e.frames * e.frame_bytes + e.checkpoint_bytes + e.result_bytes;
  // settling.ckpt or, side by side, every scenario's checkpoint.ckpt, each with its .prev.
  const int at_once = c.scenario_jobs >= 2 ? e.scenarios : 1;
  e.peak_bytes = e.total_bytes + 2.0 * std::max(at_once, 1) * e.checkpoint_bytes;
  return e;
}

}  // namespace subgrade::scenarios
