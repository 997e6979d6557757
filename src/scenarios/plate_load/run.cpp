// The plate-load driver: settle once, run each scenario from the same settled state, checkpoints,
// progress with ETA, outputs.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/mesh_loader.hpp"
#include "io/output_file.hpp"
#include "io/vtk_xml.hpp"
#include "rheology/burgers.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "scenarios/materials.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

namespace {

using Clock = std::chrono::steady_clock;

using Sections = std::span<const std::string_view>;
/// Sections that do not change the trajectory: [output] (threads included: results do not depend
/// on the thread count), so a resumed run may change them.
constexpr std::string_view kNotTrajectory[] = {"output"};
/// Sections that do not change the settled specimen: everything that acts from t_ref on.
constexpr std::string_view kNotSpecimen[] = {"loading", "foundation", "output"};

bool inSections(const std::string& key, Sections sections) {
  return std::any_of(sections.begin(), sections.end(), [&key](std::string_view s) {
    return key.size() > s.size() && key.compare(0, s.size(), s) == 0 && key[s.size()] == '.';
  });
}

/// c with every key of the given sections reset to its default, through the same key table as
/// --set: keys added to those sections later are reset without being named here.
PlateLoadConfig withSectionsAtDefaults(const PlateLoadConfig& c, Sections sections) {
  PlateLoadConfig t = c;
  for (const ConfigKeyInfo& k : configKeys()) {
    if (!inSections(k.key, sections)) continue;
    std::string v = k.default_value;
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);  // a TOML string
    SUBGRADE_ASSERT(v.find('\\') == std::string::npos, "a default string with an escape cannot be reset");
    applyOverride(t, k.key + "=" + v);
  }
  return t;
}

/// The configuration that determines the trajectory.
std::string trajectoryFingerprint(const PlateLoadConfig& c) {
  return configFingerprint(withSectionsAtDefaults(c, kNotTrajectory));
}

/// "section.key" -> value text, from toToml() ("[section]" lines, "key = value  # [unit] ...").
std::map<std::string, std::string> keyValues(const PlateLoadConfig& c) {
  std::map<std::string, std::string> m;
  std::istringstream in(toToml(c));
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    std::string value = line.substr(eq + 3, line.rfind("  # [") - eq - 3);
    value.erase(value.find_last_not_of(' ') + 1);
    m[section + "." + line.substr(0, eq)] = value;
  }
  return m;
}

/// The keys (outside `ignored`) whose values differ: "key = there / here", at most 6 named.
std::string differingKeys(const PlateLoadConfig& there, const PlateLoadConfig& here, Sections ignored) {
  const auto a = keyValues(there), b = keyValues(here);
  std::vector<std::string> diff;
  for (const auto& [key, value] : b) {
    if (inSections(key, ignored)) continue;
    const auto it = a.find(key);
    if (it == a.end() || it->second != value)
      diff.push_back(key + " = " + (it == a.end() ? std::string("?") : it->second) + " there, " + value + " here");
  }
  std::string s;
  for (std::size_t i = 0; i < diff.size() && i < 6; ++i) s += (i ? "; " : "") + diff[i];
  if (diff.size() > 6) s += "; and " + std::to_string(diff.size() - 6) + " more";
  return s.empty() ? "no key differs, but the fingerprints do" : s;
}

/// The configuration saved beside a result (DIR/config.toml), or a reason why there is none.
std::optional<PlateLoadConfig> savedConfig(const fs::path& file, std::string& why) {
  try {
    PlateLoadConfig c = loadPlateLoadConfig(file);
    std::error_code ec;
    const fs::path mesh = fs::weakly_canonical(c.plate_mesh, ec);
    if (!ec) c.plate_mesh = mesh.string();
    return c;
  } catch (const InputError& e) {
    why = file.string() + " does not read as a configuration of this version (" + e.problems().front() + ")";
  } catch (const IoError& e) {
    why = e.what();
  }
  return std::nullopt;
}

enum class Folder { Fresh, SameConfiguration, ReplaceOther };

/// A run never overwrites the results of another configuration: out_dir's config.toml must have
/// the same trajectory fingerprint, unless opt.force. Reads only; throws InputError (one line).
Folder inspectOutputFolder(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt) {
  const fs::path file = opt.out_dir / "config.toml";
  if (!fs::exists(file)) return Folder::Fresh;
  std::string why;
  if (const auto old = savedConfig(file, why)) {
    if (trajectoryFingerprint(*old) == trajectoryFingerprint(cfg)) return Folder::SameConfiguration;
    why = "differs in " + differingKeys(*old, cfg, kNotTrajectory);
  }
  if (opt.force) {
    if (opt.progress)
      std::fprintf(opt.progress, "plate-load: --force: replacing the results of another configuration in %s (%s)\n",
                   opt.out_dir.c_str(), why.c_str());
    return Folder::ReplaceOther;
  }
  throw InputError({opt.out_dir.string() + " holds the results of another configuration (" + why +
                    "); nothing was changed" + (opt.resume ? ", nothing to resume" : "") +
                    ": write this run elsewhere with --out NEW_DIR, or replace those results with --force"});
}

/// Ticks off the frames of a ParaView series: a frame every `interval` of simulated time from
/// first_step on (force times first_step dt + k interval), one .pvd per object rewritten
/// (atomically) after each frame, so a killed run leaves a series readable to its last frame.
class FrameSeries {
 public:
  FrameSeries(fs::path dir, double interval, double dt, long first_step)
      : m_dir(std::move(dir)), m_every(interval > 0.0 ? std::max(1L, std::lround(interval / dt)) : 0),
        m_first(first_step) {}

  /// Starts afresh: removes the frames and collections of an earlier run in dir.
  void reset() {
    if (m_every == 0) return;
    std::error_code ec;
    fs::remove_all(m_dir / "frames", ec);
    for (const char* k : kKinds) fs::remove(m_dir / (std::string(k) + ".pvd"), ec);
  }
  /// Continues a resumed run: keeps the frames listed before simulated time t (later ones were
  /// written after the checkpoint and will be written again, identically).
  void resumeBefore(double t, double dt) {
    if (m_every == 0) return;
    for (int k = 0; k < 3; ++k) {
      const fs::path pvd = m_dir / (std::string(kKinds[k]) + ".pvd");
      if (!fs::exists(pvd)) continue;
      for (const io::PvdEntry& e : io::readPvd(pvd))
        if (e.time < t - 0.5 * dt) m_entries[k].push_back(e);
    }
  }
  /// After a step: a frame if its force time is on the grid.
  void onStep(const PlateLoadSimulation& sim) {
    const long n = sim.world().stepCount() - 1 - m_first;
    if (m_every > 0 && n >= 0 && n % m_every == 0) write(sim, static_cast<int>(n / m_every));
  }
  /// At the end of a run: a last frame of the final state if the grid missed it.
  void finish(const PlateLoadSimulation& sim) {
    const long n = sim.world().stepCount() - 1 - m_first;
    if (m_every > 0 && n % m_every != 0) write(sim, static_cast<int>(n / m_every + 1));
  }

 private:
  static constexpr const char* kKinds[3] = {"particles", "tiles", "plate"};
  void write(const PlateLoadSimulation& sim, int index) {
    const auto files = sim.writeFrame(m_dir, index);
    const double t = sim.world().forceTime();
    const std::string* names[3] = {&files.particles, &files.tiles, &files.plate};
    for (int k = 0; k < 3; ++k) {
      if (names[k]->empty()) continue;
      m_entries[k].push_back({t, *names[k]});
      io::writePvd(m_dir / (std::string(kKinds[k]) + ".pvd"), m_entries[k]);
    }
  }
  fs::path m_dir;
  long m_every, m_first;
  std::vector<io::PvdEntry> m_entries[3];
};

/// Four significant digits, for the time step messages.
std::string g4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// Wall time per step phase, for summary.json's performance block [s].
nlohmann::json phaseJson(const world::StepTimes& t) {
  return {{"rebuild", t.rebuild}, {"pairs", t.pairs},         {"gather", t.gather},
          {"callbacks", t.callbacks}, {"integrate", t.integrate}, {"observers", t.observers},
          {"health", t.health},   {"steps", t.steps},         {"rebuilds", t.rebuilds}};
}

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[64];
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

/// Steps a simulation to a target step count, reporting progress and stopping on bad health.
class Stepper {
 public:
  Stepper(PlateLoadSimulation& sim, const PlateLoadConfig& cfg, std::FILE* progress, std::string label,
          const volatile std::sig_atomic_t* interrupt, const std::atomic<bool>* abort = nullptr)
      : m_sim(sim), m_cfg(cfg), m_progress(progress), m_label(std::move(label)), m_interrupt(interrupt),
        m_abort(abort) {}

  /// Runs until world step count == target, calling on_step after each step. Returns false if
  /// the interrupt flag stopped it earlier (after a complete step and its on_step).
  template <class OnStep>
  bool runTo(long target, const char* phase, OnStep&& on_step) {
    const auto t0 = Clock::now();
    auto last = t0;
    const long start = m_sim.world().stepCount();
    for (long s = start; s < target; ++s) {
      if ((m_interrupt && *m_interrupt) || (m_abort && m_abort->load(std::memory_order_relaxed))) return false;
      const world::StepReport r = m_sim.step();
      if (!r.ok())
        throw std::runtime_error("[" + m_label + "] " + phase + ": the run became unhealthy at t = " +
                                 formatValue(m_sim.world().forceTime()) + " s: " + r.message);
      on_step();
      ++m_steps;
      if (m_progress && ((s - start) & 63) == 0) {
        const auto now = Clock::now();
        const double since = std::chrono::duration<double>(now - last).count();
        if (since >= m_cfg.progress_interval) {
          last = now;
          const double el = std::chrono::duration<double>(now - t0).count();
          const double done = static_cast<double>(s + 1 - start);
          const double rate = done / el;
          std::fprintf(m_progress, "plate-load: [%s] %s t = %.4f s (to %.3f s), %.3g particle-steps/s, ETA %s\n",
                       m_label.c_str(), phase, m_sim.world().time(),
                       static_cast<double>(target) * m_sim.dt(), rate * m_sim.particleCount(),
                       formatDuration(static_cast<double>(target - s - 1) / rate).c_str());
        }
      }
    }
    if (m_progress && target > start) {
      const double el = std::chrono::duration<double>(Clock::now() - t0).count();
      std::fprintf(m_progress, "plate-load: [%s] %s done: %ld steps in %.1f s, %.3g particle-steps/s, %d contacts\n",
                   m_label.c_str(), phase, target - start, el,
                   static_cast<double>(target - start) * m_sim.particleCount() / el,
                   m_sim.world().activeContactCount());
    }
    return true;
  }
  long steps() const { return m_steps; }

 private:
  PlateLoadSimulation& m_sim;
  const PlateLoadConfig& m_cfg;
  std::FILE* m_progress;
  std::string m_label;
  const volatile std::sig_atomic_t* m_interrupt;
  const std::atomic<bool>* m_abort;  // set when a scenario running beside this one failed
  long m_steps = 0;
};

long stepIndex(double t, double dt) { return std::lround(t / dt); }

/// At most this many steps in a run: ~1e6 particle-steps/s make 1e9 steps of a few hundred
/// particles last days, and step indices stay far inside a long.
constexpr double kMaxSteps = 1e9;

void writeTimeSeries(const fs::path& file, const std::vector<TimeSeriesRow>& rows, bool exact) {
  io::OutputFile f(file);
  f.printf("t,F,plate_settlement,tiles_force_z,tiles_mean_uz,tiles_max_uz,kinetic_energy,unbalanced_force\n");
  const char* fmt = exact ? "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n"
                          : "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g\n";
  for (const auto& r : rows)
    f.printf(fmt, r.t, r.F, r.plate_settlement, r.tiles_force_z, r.tiles_mean_uz, r.tiles_max_uz, r.kinetic_energy,
             r.unbalanced_force);
  f.commit();
}

/// Reads the exact rows of a checkpoint (written by writeTimeSeries with exact = true).
std::vector<TimeSeriesRow> readTimeSeries(const fs::path& file) {
  static const std::vector<std::string> kColumns = {"t", "F", "plate_settlement", "tiles_force_z", "tiles_mean_uz",
                                                    "tiles_max_uz", "kinetic_energy", "unbalanced_force"};
  Problems pr;
  auto cols = io::readNumericCsv(file, kColumns, pr, {.allow_non_finite = true, .allow_empty = true});
  pr.throwIfAny();
  std::vector<TimeSeriesRow> rows(cols["t"].size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    TimeSeriesRow& r = rows[k];
    double* fields[] = {&r.t, &r.F, &r.plate_settlement, &r.tiles_force_z, &r.tiles_mean_uz, &r.tiles_max_uz,
                        &r.kinetic_energy, &r.unbalanced_force};
    for (std::size_t c = 0; c < kColumns.size(); ++c) *fields[c] = cols[kColumns[c]][k];
  }
  return rows;
}

fs::path previousOf(const fs::path& file) {
  fs::path p = file;
  p += ".prev";
  return p;
}

/// Reads `file` if it exists and belongs to this configuration and phase. A damaged file (bad
/// checksum, truncated) is reported and treated as absent.
bool readMatchingCheckpoint(const fs::path& file, const std::string& fp, const std::string& label,
                            io::Checkpoint& out, std::FILE* progress) {
  if (!fs::exists(file)) return false;
  io::Checkpoint c;
  try {
    c = io::readCheckpoint(file);
  } catch (const InputError& e) {
    if (progress) {
      std::string why;
      for (const auto& p : e.problems()) why += (why.empty() ? "" : "; ") + p;
      std::fprintf(progress, "plate-load: %s is damaged and not used (%s)\n", file.c_str(), why.c_str());
    }
    return false;
  }
  if (c.config_fingerprint != fp || c.label != label) {
    if (progress)
      std::fprintf(progress, "plate-load: %s belongs to another configuration; not reused\n", file.c_str());
    return false;
  }
  out = std::move(c);
  return true;
}

/// The newest usable checkpoint of a phase: `file`, else the one it replaced (`file`.prev), with
/// a message saying which was used.
bool readResumable(const fs::path& file, const std::string& fp, const std::string& label, io::Checkpoint& out,
                   std::FILE* progress) {
  if (readMatchingCheckpoint(file, fp, label, out, progress)) return true;
  const fs::path prev = previousOf(file);
  if (!readMatchingCheckpoint(prev, fp, label, out, progress)) return false;
  if (progress)
    std::fprintf(progress, "plate-load: using the previous checkpoint %s (t = %.6g s) instead of %s\n", prev.c_str(),
                 out.world.time, file.c_str());
  return true;
}

/// Writes a checkpoint and keeps the one it replaces as `file`.prev: killed at any moment, one of
/// the two is whole (each is renamed into place only once written; the checksum catches a file
/// damaged later), and readResumable falls back to the older one.
void writeRotatedCheckpoint(const fs::path& file, const io::Checkpoint& c) {
  std::error_code ec;
  if (fs::exists(file)) {
    fs::rename(file, previousOf(file), ec);
    if (ec) throw IoError("cannot rename " + file.string() + " to " + previousOf(file).string() + ": " + ec.message());
  }
  io::writeCheckpoint(file, c);
}

void removeCheckpoint(const fs::path& file) {
  std::error_code ec;
  fs::remove(file, ec);
  fs::remove(previousOf(file), ec);
}

/// The settling phase's checkpoint: the world plus the layer measured before the plate was placed.
io::Checkpoint captureSettling(const PlateLoadSimulation& sim, const std::string& fp, const LayerInfo& layer) {
  io::Checkpoint c = sim.capture("settling", fp);
  c.scalars.emplace_back("layer_particles", layer.particles);
  c.scalars.emplace_back("layer_thickness", layer.thickness);
  c.scalars.emplace_back("layer_porosity", layer.porosity);
  c.scalars.emplace_back("layer_coordination", layer.coordination);
  return c;
}

LayerInfo layerOf(const io::Checkpoint& c, LayerInfo fallback) {
  const auto n = io::findScalar(c, "layer_particles"), t = io::findScalar(c, "layer_thickness"),
             p = io::findScalar(c, "layer_porosity");
  if (!n || !t || !p) return fallback;
  fallback.particles = static_cast<int>(*n);
  fallback.thickness = *t;
  fallback.porosity = *p;
  if (const auto z = io::findScalar(c, "layer_coordination")) fallback.coordination = *z;
  return fallback;
}

}  // namespace

std::string specimenFingerprint(const PlateLoadConfig& cfg) {
  return configFingerprint(withSectionsAtDefaults(cfg, kNotSpecimen));
}

std::vector<std::string> timeStepProblems(const PlateLoadConfig& c, bool foundation) {
  Problems pr;
  const double dt_r = rheology::rayleighTimeStep(c.r_min, c.particles.density, c.particles.young, c.particles.poisson);
  const bool automatic = !(c.dt > 0.0);
  const double dt = automatic ? c.dt_fraction * dt_r : c.dt;
  const std::string what = automatic ? "time.dt_fraction [-] = " + g4(c.dt_fraction) + " gives dt = " +
                                           g4(dt) + " s, which"
                                     : "time.dt [s] = " + g4(dt);
  const std::string advice = "; recommended: time.dt = 0, i.e. time.dt_fraction = 0.25 of the Rayleigh step = " +
                             g4(0.25 * dt_r) + " s";
  if (dt > dt_r) {
    pr.add(what + " is above the Rayleigh time step " + g4(dt_r) + " s of the smallest particle (r = " +
           g4(c.r_min) + " m, " + g4(dt / dt_r) + " times it): allowed at most that" + advice);
    return pr.items();  // the estimates below are stricter still
  }
  // The health check's Gershgorin estimate (DemWorld::estimateCriticalTimeStep) for one contact of
  // an r_min particle at the overlap the health check still accepts: the stiffest single contact a
  // run may meet. Translation with the rotation coupling of a sphere: kc = max(kn, 3.5 kt).
  const double overlap = world::WorldSettings{}.max_overlap_fraction * c.r_min;
  const double m_p = c.particles.density * 4.0 / 3.0 * std::numbers::pi * c.r_min * c.r_min * c.r_min;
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
    const auto pair = rheology::makeHertzMindlinPair(hertzMaterial(c.particles), hertzMaterial(q.material), c.restitution);
    const double kn = rheology::hertzNormalStiffness(pair, rheology::effectiveRadius(c.r_min, q.radius), overlap);
    const double kc = std::max(kn, 3.5 * kn * 4.0 * pair.G_star / pair.E_star);
    const double lambda = kc / m_p + (std::isfinite(q.mass) ? kc / std::sqrt(m_p * q.mass) : 0.0);
    if (2.0 / std::sqrt(lambda) < dt_c) {
      dt_c = 2.0 / std::sqrt(lambda);
      worst = q.name;
    }
  }
  if (dt > dt_c)
    pr.add(what + " is above the critical time step " + g4(dt_c) + " s (" + g4(dt_c / dt_r) +
           " of the Rayleigh step) of one particle-" + worst + " contact at the overlap limit of the health check (" +
           g4(overlap / c.r_min * 100.0) + " % of r_min = " + g4(c.r_min) +
           " m): allowed at most that" + advice);
  if (foundation) {
    const double k = rheology::BurgersStepper(tileBurgersParams(c), dt).effectiveStiffness();
    const double dt_s = 2.0 / std::sqrt(k / m_tile);
    if (dt > dt_s)
      pr.add(what + " is above the critical time step " + g4(dt_s) + " s of a tile (" + g4(m_tile) +
             " kg) on its Burgers support (stiffness " + g4(k) +
             " N/m per step at this dt, the health check's estimate): allowed at most that; reduce time.dt or the "
             "foundation's stiffness or damping (a rigid k1 makes the Kelvin-Voigt dashpot act as c2/dt)");
  }
  return pr.items();
}

PlateLoadRunInfo runPlateLoad(const PlateLoadConfig& cfg_in, const PlateLoadRunOptions& opt) {
  PlateLoadConfig cfg = cfg_in;
  {
    Problems pr;
    pr.addAll(validate(cfg));
    if (opt.stop_at < 0.0 || !std::isfinite(opt.stop_at))
      pr.add("--stop-at [s] = " + formatValue(opt.stop_at) + " is invalid: allowed >= 0 (0 = run to the end)");
    if (pr.empty()) {
      const bool foundation = std::find(opt.scenarios.begin(), opt.scenarios.end(), PlateScenario::Viscoelastic) !=
                              opt.scenarios.end();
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
  const TriangleMesh mesh = io::loadMesh(cfg.plate_mesh);
  {
    PlateLoadSimulation probe(cfg, mesh);
    // The step count must stay countable and finite in time.
    const double steps = cfg.t_end / probe.dt();
    if (!(steps <= kMaxSteps))
      throw InputError({"loading.t_end / dt = " + formatValue(cfg.t_end) + " s / " + formatValue(probe.dt()) +
                        " s = " + formatValue(steps) + " steps is invalid: allowed at most " + formatValue(kMaxSteps) +
                        " (weeks of wall time; raise time.dt or time.dt_fraction)"});
    if (opt.check_only) {
      PlateLoadRunInfo checked;
      checked.layer.particles = probe.particleCount();
      checked.dt = probe.dt();
      checked.dt_rayleigh = probe.rayleighTimeStep();
      return checked;
    }
  }

  const std::string fp = trajectoryFingerprint(cfg);
  const std::string specimen_fp = specimenFingerprint(cfg);
  const fs::path settled_file = opt.out_dir / "settled.ckpt";
  io::Checkpoint settled;
  PlateLoadRunInfo info;
  if (!opt.specimen.empty()) {
    settled = io::readCheckpoint(opt.specimen);
    if (settled.label != "settled" || settled.config_fingerprint != specimen_fp) {
      std::string why, diff = "its specimen key " + settled.config_fingerprint + ", this run's " + specimen_fp;
      if (const auto there = savedConfig(opt.specimen.parent_path() / "config.toml", why))
        diff = differingKeys(*there, cfg, kNotSpecimen);
      throw InputError({"--specimen " + opt.specimen.string() +
                        (settled.label != "settled" ? " is not a settled state (label '" + settled.label + "')"
                                                    : " holds another specimen (" + diff + ")") +
                        ": allowed a settled.ckpt of the same geometry, particles, materials, plate, gravity, time "
                        "step and times up to t_ref (the loading, foundation and outputs may differ)"});
    }
    info.specimen_from = opt.specimen;
  }
  const Folder folder = inspectOutputFolder(cfg, opt);
  if (fs::exists(settled_file)) {
    io::Checkpoint c = io::readCheckpoint(settled_file);
    if (c.label == "settled" && c.config_fingerprint == specimen_fp) {
      if (info.specimen_from.empty()) {
        settled = std::move(c);
        info.specimen_from = settled_file;
      }
    } else if (folder == Folder::Fresh && !opt.force) {
      // No config.toml to compare with, but a settled state that a new one would replace.
      throw InputError({settled_file.string() + " holds another specimen (label '" + c.label + "', key " +
                        c.config_fingerprint + ", this run's " + specimen_fp +
                        "); nothing was changed: write this run elsewhere with --out NEW_DIR, or replace it with "
                        "--force"});
    } else if (opt.progress) {
      std::fprintf(opt.progress, "plate-load: %s holds another specimen; settling anew\n", settled_file.c_str());
    }
  }

  // Input checked: from here on the folder is written.
  io::makeDirectories(opt.out_dir);
  if (folder == Folder::ReplaceOther) {
    std::error_code ec;
    for (const char* d : {"fixed", "viscoelastic"}) fs::remove_all(opt.out_dir / d, ec);
  }
  {
    io::OutputFile f(opt.out_dir / "config.toml");
    f.printf("%s", toToml(cfg).c_str());
    f.commit();
  }
  auto interrupted = [&](const PlateLoadSimulation& sim, const fs::path& written) {
    info.interrupted = true;
    info.interrupted_at = sim.time();
    info.checkpoint = written;
  };
  const fs::path settling_file = opt.out_dir / "settling.ckpt";
  if (!info.specimen_from.empty()) {
    if (opt.progress)
      std::fprintf(opt.progress,
                   "plate-load: reusing the settled specimen of %s (same geometry, particles, materials, plate, "
                   "gravity, time step and times to t_ref)\n",
                   info.specimen_from.c_str());
    std::error_code ec;
    if (!fs::equivalent(info.specimen_from, settled_file, ec)) io::writeCheckpoint(settled_file, settled);
    PlateLoadSimulation sim(cfg, mesh);
    sim.restore(settled);
    info.layer = layerOf(settled, sim.measureLayer());
    info.dt = sim.dt();
    info.dt_rayleigh = sim.rayleighTimeStep();
  } else {
    const auto t0 = Clock::now();
    PlateLoadSimulation sim(cfg, mesh);
    info.dt = sim.dt();
    info.dt_rayleigh = sim.rayleighTimeStep();
    if (opt.progress)
      std::fprintf(opt.progress,
                   "plate-load: %d particles, r in [%g, %g] m, dt = %.4g s (%.3g of the Rayleigh step %.4g s), "
                   "%d threads\n",
                   sim.particleCount(), cfg.r_min, cfg.r_max, sim.dt(), sim.dt() / sim.rayleighTimeStep(),
                   sim.rayleighTimeStep(), cfg.threads);
    FrameSeries series(opt.out_dir / "settling", cfg.vtk_interval, sim.dt(), 0);
    io::Checkpoint part;
    if (opt.resume && readResumable(settling_file, specimen_fp, "settling", part, opt.progress)) {
      sim.restore(part);
      info.layer = layerOf(part, info.layer);
      series.resumeBefore(sim.time(), sim.dt());
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [settling] resuming from t = %.4f s\n", sim.time());
    } else {
      series.reset();
    }
    const long ref_step = stepIndex(cfg.t_ref, sim.dt());
    const long every_ckpt = cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, sim.dt())) : 0;
    auto on_step = [&] {
      series.onStep(sim);
      const long n = sim.world().stepCount();
      if (every_ckpt > 0 && n % every_ckpt == 0 && n < ref_step)
        writeRotatedCheckpoint(settling_file, captureSettling(sim, specimen_fp, info.layer));
    };
    Stepper st(sim, cfg, opt.progress, "settling", opt.interrupt);
    bool done = st.runTo(stepIndex(cfg.t_plate, sim.dt()), "settling under gravity", on_step);
    if (done && !sim.hasPlate()) {
      info.layer = sim.measureLayer();
      if (opt.progress)
        std::fprintf(opt.progress,
                     "plate-load: settled layer %.4f m thick, porosity %.3f, coordination number %.2f; switching to "
                     "the materials' friction and rolling law (%s), placing the plate\n",
                     info.layer.thickness, info.layer.porosity, info.layer.coordination, cfg.rolling_model.c_str());
      sim.placePlate();
    }
    done = done && st.runTo(ref_step, "plate settling", on_step);
    if (!done) {
      writeRotatedCheckpoint(settling_file, captureSettling(sim, specimen_fp, info.layer));
      interrupted(sim, settling_file);
      return info;
    }
    // The layer as deposited (at t_plate) is kept with the specimen so that a reuse reports it.
    settled = captureSettling(sim, specimen_fp, info.layer);
    settled.label = "settled";
    io::writeCheckpoint(settled_file, settled);
    removeCheckpoint(settling_file);
    info.settle_wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    info.settle_phases = sim.world().stepTimes();
  }

  // One scenario from the settled specimen. Returns what the run info needs; never touches info.
  struct Outcome {
    PlateLoadRunInfo::Scenario si;
    bool recorded = false;     // si belongs in info.scenarios
    bool interrupted = false;  // stopped by a signal or by the other scenario's failure
    double interrupted_at = 0.0;
    fs::path checkpoint;
  };
  std::atomic<bool> abort_all{false};
  auto run_scenario = [&](const PlateScenario s, const int threads) -> Outcome {
    Outcome out;
    const std::string name = scenarioName(s);
    const fs::path dir = opt.out_dir / name;
    io::makeDirectories(dir);
    PlateLoadConfig cfg_s = cfg;  // the same physics; only the threads of this scenario's world differ
    cfg_s.threads = threads;
    PlateLoadSimulation sim(cfg_s, mesh);
    sim.restore(settled);
    sim.beginScenario(s);
    std::vector<TimeSeriesRow> rows;
    const fs::path ck_file = dir / "checkpoint.ckpt", ck_rows = dir / "checkpoint_timeseries.csv";
    const double dt = sim.dt();
    const long ref_step = settled.world.steps;
    FrameSeries series(dir, cfg.vtk_interval, dt, ref_step);
    const long every_sample = std::max(1L, stepIndex(cfg.sample_interval, dt));
    const long every_ckpt = cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, dt)) : 0;
    const long end_step = ref_step + stepIndex(loadingEndTime(cfg) - cfg.t_ref, dt);
    const long stop_step = opt.stop_at > 0.0 ? std::min(end_step, stepIndex(opt.stop_at, dt)) : end_step;
    io::Checkpoint ck;
    bool resumed = false;
    if (opt.resume && fs::exists(ck_rows) && readResumable(ck_file, fp, name, ck, opt.progress)) {
      // The rows are written before each checkpoint, so they reach at least its step: keep
      // those sampled up to it (samples at steps ref_step + 1 + k every_sample).
      std::vector<TimeSeriesRow> saved;
      try {
        saved = readTimeSeries(ck_rows);
      } catch (const InputError& e) {
        if (opt.progress)
          std::fprintf(opt.progress, "plate-load: %s is damaged and not used (%s)\n", ck_rows.c_str(),
                       e.problems().empty() ? "" : e.problems().front().c_str());
      }
      const long after = ck.world.steps - ref_step;  // steps done since t_ref
      const std::size_t want = after > 0 ? static_cast<std::size_t>((after - 1) / every_sample + 1) : 0;
      if (after > 0 && saved.size() >= want) {
        saved.resize(want);
        rows = std::move(saved);
        sim.restore(ck);
        resumed = true;
        if (opt.progress)
          std::fprintf(opt.progress, "plate-load: [%s] resuming from t = %.4f s\n", name.c_str(), sim.time());
      } else if (after > 0 && opt.progress) {
        std::fprintf(opt.progress, "plate-load: [%s] %s does not reach the checkpoint; starting from t_ref\n",
                     name.c_str(), ck_rows.c_str());
      }
    }
    if (resumed) series.resumeBefore(sim.time(), dt);
    else series.reset();
    auto write_checkpoint = [&] {
      writeTimeSeries(ck_rows, rows, true);  // first: the rows never lag the checkpoint
      writeRotatedCheckpoint(ck_file, sim.capture(name, fp));
    };
    const auto t0 = Clock::now();
    Stepper st(sim, cfg, opt.progress, name, opt.interrupt, &abort_all);
    // Samples at t_ref + k * sample_interval: the sample of a step is taken at its force time.
    auto on_step = [&] {
      const long n = sim.world().stepCount() - 1 - ref_step;
      if (n % every_sample == 0) rows.push_back(sim.sample());
      series.onStep(sim);
      const long done = sim.world().stepCount() - ref_step;
      if (every_ckpt > 0 && done % every_ckpt == 0 && sim.world().stepCount() < end_step) write_checkpoint();
    };
    const bool completed = st.runTo(stop_step + (stop_step == end_step ? 1 : 0), "loading", on_step);
    PlateLoadRunInfo::Scenario si;
    si.name = name;
    si.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    si.steps = st.steps();
    si.particle_steps_per_second = static_cast<double>(si.steps) * sim.particleCount() / si.wall_seconds;
    si.phases = sim.world().stepTimes();
    if (!completed || stop_step < end_step) {
      write_checkpoint();
      si.stopped_early = true;
      out.si = si;
      out.recorded = true;
      if (!completed) {
        out.interrupted = true;
        out.interrupted_at = sim.time();
        out.checkpoint = ck_file;
        return out;
      }
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [%s] stopped at t = %.4f s; continue with --resume\n", name.c_str(),
                     sim.time());
      return out;
    }
    series.finish(sim);
    si.final_row = rows.empty() ? sim.sample() : rows.back();
    writeTimeSeries(dir / "timeseries.csv", rows, false);
    sim.writeState(dir);
    // Smoothness of the reaction map: coefficient of variation of the tile forces under the plate.
    si.tiles_force_cv_footprint = footprintForceCv(sim.tileForces(), sim.tileCentres(),
                                                   Vec3(0.5 * cfg.box_size, 0.5 * cfg.box_size, 0), 0.5 * cfg.plate_diameter);
    const double expected = sim.particleWeight() + cfg.plate_mass * cfg.gravity + finalPlateLoad(cfg);
    si.expected_tiles_force = expected;
    {
      // Quasi-static balance, averaged over the second half of the hold (the ringing of a stiff
      // granular column averages out; a single sample does not).
      const double t_from = 0.5 * (finalHoldStart(cfg) + loadingEndTime(cfg));
      double sum = 0.0;
      int n = 0;
      for (const auto& r : rows)
        if (r.t >= t_from) {
          sum += r.tiles_force_z;
          ++n;
        }
      si.hold_mean_tiles_force = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
    }
    // Settlement when F_max is first reached, and the creep over the last 0.5 s of the hold (a
    // plate still sinking there is failing slowly, not indenting).
    double s_at_fmax = std::numeric_limits<double>::quiet_NaN(), s_before_end = s_at_fmax;
    // The final load is reached at finalHoldStart: t_ref + ramp_time for the ramp, the start of
    // the last hold for din18134 (whose final load is its last step's, not F_max).
    const double t_final_load = finalHoldStart(cfg);
    const double t_creep = std::max(t_final_load, loadingEndTime(cfg) - 0.5);
    for (const auto& r : rows) {
      if (std::isnan(s_at_fmax) && r.t >= t_final_load - 0.5 * dt) s_at_fmax = r.plate_settlement;
      if (std::isnan(s_before_end) && r.t >= t_creep - 0.5 * dt) s_before_end = r.plate_settlement;
    }
    // din18134: the load-settlement readings, their evaluation (load_settlement.csv, ev.json).
    if (cfg.protocol == "din18134") {
      si.din = true;
      si.din_result = writeDinResults(cfg, sim.dinReadings(), dir);
    }
    const TimeSeriesRow& fr = si.final_row;
    si.settlement_at_F_max = s_at_fmax;
    si.creep_end_of_hold = fr.plate_settlement - s_before_end;
    nlohmann::json summary = {
        {"scenario", name},
        {"parameters_toml", toToml(cfg)},
        {"config_fingerprint", fp},
        {"specimen", {{"fingerprint", specimen_fp}}},
        {"counts", {{"particles", sim.particleCount()}, {"tiles", cfg.tiles_nx * cfg.tiles_ny},
                    {"bodies", sim.world().bodyCount()}, {"contacts_at_end", sim.world().activeContactCount()}}},
        {"layer", {{"thickness_m", info.layer.thickness}, {"porosity", info.layer.porosity},
                   {"coordination_number", info.layer.coordination},
                   {"measured_at_s", cfg.t_plate},
                   {"preparation", {{"deposition_friction", cfg.deposition_friction},
                                    {"deposition_rolling_friction", cfg.deposition_rolling_friction},
                                    {"rolling_model", cfg.rolling_model}}}}},
        {"time_step", {{"dt_s", dt}, {"rayleigh_dt_s", info.dt_rayleigh}}},
        {"final", {{"t_s", fr.t}, {"F_N", fr.F}, {"plate_settlement_m", fr.plate_settlement},
                   {"tiles_force_z_N", fr.tiles_force_z}, {"tiles_mean_uz_m", fr.tiles_mean_uz},
                   {"tiles_max_uz_m", fr.tiles_max_uz}, {"kinetic_energy_J", fr.kinetic_energy},
                   {"unbalanced_force", fr.unbalanced_force}}},
        {"balance", {{"tiles_force_z_N", fr.tiles_force_z}, {"weight_particles_plate_plus_F_max_N", expected},
                     {"relative_error", fr.tiles_force_z / expected - 1.0},
                     {"hold_mean_tiles_force_z_N", si.hold_mean_tiles_force},
                     {"hold_mean_relative_error", si.hold_mean_tiles_force / expected - 1.0}}},
        {"tiles_force_cv_under_plate", si.tiles_force_cv_footprint},
        {"plate", {{"settlement_at_F_max_m", s_at_fmax}, {"final_load_N", finalPlateLoad(cfg)},
                   {"final_load_reached_at_s", t_final_load}, {"settlement_end_m", fr.plate_settlement},
                   {"creep_window_s", fr.t - t_creep}, {"creep_m", si.creep_end_of_hold},
                   {"settlement_over_layer_thickness", fr.plate_settlement / info.layer.thickness}}},
        {"performance", {{"wall_seconds", si.wall_seconds}, {"steps", si.steps},
                         {"particle_steps_per_second", si.particle_steps_per_second}, {"threads", cfg.threads},
                         {"scenario_threads", threads},
                         {"phase_seconds", phaseJson(si.phases)},
                         {"settle_phase_seconds", phaseJson(info.settle_phases)},
                         {"settle_wall_seconds", info.settle_wall_seconds},
                         // How this run got its specimen (a resumed or repeated run reuses its own).
                         {"specimen_reused_from", info.specimen_from.string()}}}};
    summary["loading_protocol"] = cfg.protocol;
    if (s == PlateScenario::Viscoelastic)
      summary["foundation"] = {{"release_time_s", cfg.release_time}, {"release_held_total_N", sim.releaseHeldTotal()}};
    if (si.din) summary["din18134"] = nlohmann::json::parse(si.din_result.ev_json);
    io::OutputFile f(dir / "summary.json");
    f.printf("%s\n", summary.dump(2).c_str());
    f.commit();
    std::error_code ec;
    fs::remove(ck_rows, ec);
    removeCheckpoint(ck_file);
    out.si = si;
    out.recorded = true;
    return out;
  };

  // Both scenarios start from the same specimen and share nothing mutable: with two or more
  // threads they run side by side, each on threads / 2 (task parallelism scales better than the
  // pair loops of one world: measured in the README). Each world is bitwise independent of its
  // thread count, so the results are the same either way.
  const int n_scen = static_cast<int>(opt.scenarios.size());
  std::vector<Outcome> outcomes(static_cast<size_t>(n_scen));
  if (n_scen >= 2 && cfg.threads >= 2 && cfg.scenario_jobs >= 2) {
    const int per = std::max(1, cfg.threads / n_scen);
    if (opt.progress)
      std::fprintf(opt.progress, "plate-load: running %d scenarios side by side, %d thread(s) each\n", n_scen, per);
    std::vector<std::exception_ptr> errors(static_cast<size_t>(n_scen));
    std::vector<std::thread> workers;
    for (int i = 0; i < n_scen; ++i)
      workers.emplace_back([&, i] {
        try {
          outcomes[i] = run_scenario(opt.scenarios[i], per);
        } catch (...) {
          errors[i] = std::current_exception();
          abort_all = true;  // the other scenario stops at its next step and writes a checkpoint
        }
      });
    for (auto& w : workers) w.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  } else {
    for (int i = 0; i < n_scen; ++i) {
      outcomes[i] = run_scenario(opt.scenarios[i], cfg.threads);
      if (outcomes[i].interrupted) break;
    }
  }
  for (const Outcome& o : outcomes) {
    if (o.recorded) info.scenarios.push_back(o.si);
    if (o.interrupted && !info.interrupted) {
      info.interrupted = true;
      info.interrupted_at = o.interrupted_at;
      info.checkpoint = o.checkpoint;
    }
  }
  return info;
}

}  // namespace subgrade::scenarios
