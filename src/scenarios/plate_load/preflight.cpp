// The checks before a plate-load run: everything that can fail on input fails before anything is
// written.
#include "scenarios/plate_load/preflight.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <system_error>
#include <unordered_map>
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
      "; recommended: time.dt = 0, i.e. time.dt_fraction = 0.15 of the Rayleigh step = " +
      g4(0.15 * dt_r) + " s";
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
    const auto pair = rheology::makeHertzMindlinPair(
        hertzMaterial(c.particles), hertzMaterial(q.material), c.restitution, rollingParams(c));
    // The pair's face_radius_factor is 1 here: with materials.face_radius = "yade" the world's
    // faces are softer (a smaller R*), so this estimate stays on the safe side.
    const double kc = world::criticalStiffness(
        pair, world::hertzEffectiveRadius(pair, q.radius, c.r_min), overlap);
    // The sphere's rotation row (tangential and rolling springs), as the health check counts it.
    const double R_star = world::hertzEffectiveRadius(pair, q.radius, c.r_min);
    const double kt =
        rheology::hertzNormalStiffness(pair, R_star, overlap) * 4.0 * pair.G_star / pair.E_star;
    const double kr =
        world::rollingStiffness(pair, kt, R_star, rheology::meanRadius(q.radius, c.r_min));
    const double I_p = 0.4 * m_p * c.r_min * c.r_min;
    const double dt_rot = world::criticalTimeStep(
        world::sphereRotationRow(kt, kr, c.r_min, m_p, I_p, q.mass, q.radius, I_p));
    const double dt_q = std::min(world::singleContactCriticalTimeStep(kc, m_p, q.mass), dt_rot);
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
    const double k = usesKelvinChain(c)
                         ? rheology::KelvinChainStepper(tileChainParams(c), dt).effectiveStiffness()
                         : rheology::BurgersStepper(tileBurgersParams(c), dt).effectiveStiffness();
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

namespace {

/// The lines of one kind of packing problem: the first few, then how many more.
class ProblemLines {
 public:
  static constexpr std::size_t kShown = 5;
  void add(std::string line) {
    if (m_lines.size() < kShown) m_lines.push_back(std::move(line));
    ++m_count;
  }
  void into(Problems& pr, const std::string& where, const char* what) const {
    for (const std::string& l : m_lines) pr.add(l);
    if (m_count > m_lines.size())
      pr.add(where + ": ... and " + std::to_string(m_count - m_lines.size()) + " more " + what);
  }

 private:
  std::vector<std::string> m_lines;
  std::size_t m_count = 0;
};

/// "x y z r = ... m" of a sphere, each in its shortest exact form.
std::string sphereText(const Sphere& s) {
  return "x y z r = " + formatValue(s.center.x()) + " " + formatValue(s.center.y()) + " " +
         formatValue(s.center.z()) + " " + formatValue(s.radius) + " m";
}

/// The grid cell of a coordinate, clamped so that any finite value has one (21 bits).
std::int64_t cellOf(double v, double cell) {
  return static_cast<std::int64_t>(std::clamp(std::floor(v / cell), -1048576.0, 1048575.0));
}

std::uint64_t cellKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  auto bits = [](std::int64_t i) { return static_cast<std::uint64_t>(i + 1048576) & 0x1fffffu; };
  return bits(ix) | bits(iy) << 21 | bits(iz) << 42;
}

}  // namespace

std::vector<std::string> packingProblems(const io::PackingFile& p, const PlateLoadConfig& cfg,
                                         const std::string& file) {
  const std::string where = "packing file '" + file + "'";
  const std::vector<Sphere>& sp = p.spheres;
  auto at = [&](std::size_t i) {
    return where + " line " + std::to_string(p.lines[i]) + ": " + sphereText(sp[i]);
  };
  double r_lo = kInf, r_hi = 0.0;
  for (const Sphere& s : sp) {
    r_lo = std::min(r_lo, s.radius);
    r_hi = std::max(r_hi, s.radius);
  }
  ProblemLines radius, box, tiles, overlap;
  const double L = cfg.box_size;
  // A resting sphere presses into the walls and the tiles (an exported specimen: up to 1e-4 of
  // its radius on the tiny preset), so a face is crossed only by more than the overlap the health
  // check accepts at the first step (20 % of the radius), plus 1e-9 m for the rounding.
  const double limit = world::WorldSettings{}.max_overlap_fraction;
  constexpr double kTolerance = 1e-9;
  const std::string allowed = "allowed an overlap of at most " + g4(limit * 100.0) +
                              " % of the radius, the health check's limit";
  double r_cell = 0.0;  // the largest radius in range: the overlap grid's cell is 2 r_cell
  for (std::size_t i = 0; i < sp.size(); ++i) {
    const Sphere& s = sp[i];
    if (s.radius < cfg.r_min || s.radius > cfg.r_max)
      radius.add(at(i) + ": radius outside [particles.r_min, particles.r_max] = [" +
                 formatValue(cfg.r_min) + ", " + formatValue(cfg.r_max) +
                 "] m; the packing's radii span [" + formatValue(r_lo) + ", " + formatValue(r_hi) +
                 "] m (the time step and the neighbour search use r_min and r_max: set them to "
                 "cover it)");
    else
      r_cell = std::max(r_cell, s.radius);
    const double slack = limit * s.radius + kTolerance;
    for (int k = 0; k < 2; ++k) {
      const char* axis = k == 0 ? "x" : "y";
      const double lo = s.center[k] - s.radius, hi = s.center[k] + s.radius;
      if (lo < -slack || hi > L + slack)
        box.add(at(i) + ": beyond the walls in " + axis + " (" + axis +
                (lo < -slack ? " - r = " : " + r = ") + formatValue(lo < -slack ? lo : hi) +
                " m; the walls' inner faces are at 0 and geometry.box_size = " + formatValue(L) +
                " m; " + allowed + ")");
    }
    if (s.center.z() - s.radius < -slack)
      tiles.add(at(i) + ": below the tiles' top (z - r = " + formatValue(s.center.z() - s.radius) +
                " m; the tiles' top faces are at z = 0; " + allowed + ")");
  }
  // Overlaps on a cell grid of side 2 r_cell: a pair closer than the sum of its radii lies in
  // neighbouring cells, so each sphere looks at 27 cells (O(N)).
  if (r_cell > 0.0) {
    const double cell = 2.0 * r_cell;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
    auto in_range = [&](const Sphere& s) { return s.radius >= cfg.r_min && s.radius <= cfg.r_max; };
    for (std::size_t i = 0; i < sp.size(); ++i)
      if (in_range(sp[i]))
        grid[cellKey(cellOf(sp[i].center.x(), cell), cellOf(sp[i].center.y(), cell),
                     cellOf(sp[i].center.z(), cell))]
            .push_back(i);
    for (std::size_t i = 0; i < sp.size(); ++i) {
      if (!in_range(sp[i])) continue;
      const std::int64_t cx = cellOf(sp[i].center.x(), cell), cy = cellOf(sp[i].center.y(), cell),
                         cz = cellOf(sp[i].center.z(), cell);
      for (std::int64_t dz = -1; dz <= 1; ++dz)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dx = -1; dx <= 1; ++dx) {
            const auto it = grid.find(cellKey(cx + dx, cy + dy, cz + dz));
            if (it == grid.end()) continue;
            for (const std::size_t j : it->second) {
              if (j <= i) continue;
              const double smaller = std::min(sp[i].radius, sp[j].radius);
              const double delta =
                  sp[i].radius + sp[j].radius - (sp[i].center - sp[j].center).norm();
              if (delta > limit * smaller)
                overlap.add(where + " lines " + std::to_string(p.lines[i]) + " and " +
                            std::to_string(p.lines[j]) + ": spheres " +
                            sphereText(sp[i]).substr(10) + " and " + sphereText(sp[j]).substr(10) +
                            " overlap by " + formatValue(delta) + " m, " +
                            g4(delta / smaller * 100.0) +
                            " % of the smaller radius: allowed at most " + g4(limit * 100.0) +
                            " % (the health check's limit)");
            }
          }
    }
  }
  Problems pr;
  radius.into(pr, where, "spheres with a radius out of range");
  box.into(pr, where, "spheres beyond the walls");
  tiles.into(pr, where, "spheres below the tiles' top");
  overlap.into(pr, where, "overlapping pairs");
  return pr.items();
}

std::vector<Sphere> loadPacking(const PlateLoadConfig& cfg) {
  io::PackingFile p = io::readPackingFileLines(cfg.packing);
  Problems pr;
  pr.addAll(packingProblems(p, cfg, cfg.packing));
  pr.throwIfAny();
  return std::move(p.spheres);
}

bool isCheckpointFile(const fs::path& file) {
  static constexpr char kMagic[] = "SUBGRADE-CKPT";  // io/checkpoint.cpp's first bytes
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) throw IoError("cannot read " + file.string() + ": " + std::strerror(errno));
  char head[sizeof kMagic - 1] = {};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  return n == sizeof head && std::memcmp(head, kMagic, sizeof head) == 0;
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
  if (!cfg.packing.empty()) in.packing_hash = io::packingHash(probe.particleSpheres());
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
  // An imported specimen starts at t_plate: nothing is deposited.
  const double settle_start = c.packing.empty() ? 0.0 : std::min(c.t_plate, settle_end);
  e.settle_steps = settles ? std::ceil((settle_end - settle_start) / in.dt) : 0.0;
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
    const double settle_frames = settles ? grid(settle_end - settle_start) + 1.0 : 0.0;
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
