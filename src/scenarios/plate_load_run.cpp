// The plate-load driver: settle once, run each scenario from the same settled state, checkpoints,
// progress with ETA, outputs.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/mesh_loader.hpp"
#include "io/output_file.hpp"
#include "scenarios/plate_load.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

namespace {

using Clock = std::chrono::steady_clock;

/// The configuration that determines the trajectory: [output] keys (threads included: results do
/// not depend on the thread count) are left out, so a resumed run may change them.
std::string trajectoryFingerprint(const PlateLoadConfig& c) {
  PlateLoadConfig t = c;
  const PlateLoadConfig d;
  t.sample_interval = d.sample_interval;
  t.checkpoint_interval = d.checkpoint_interval;
  t.progress_interval = d.progress_interval;
  t.threads = d.threads;
  return configFingerprint(t);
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
          const volatile std::sig_atomic_t* interrupt)
      : m_sim(sim), m_cfg(cfg), m_progress(progress), m_label(std::move(label)), m_interrupt(interrupt) {}

  /// Runs until world step count == target, calling on_step after each step. Returns false if
  /// the interrupt flag stopped it earlier (after a complete step and its on_step).
  template <class OnStep>
  bool runTo(long target, const char* phase, OnStep&& on_step) {
    const auto t0 = Clock::now();
    auto last = t0;
    const long start = m_sim.world().stepCount();
    for (long s = start; s < target; ++s) {
      if (m_interrupt && *m_interrupt) return false;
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
  return c;
}

LayerInfo layerOf(const io::Checkpoint& c, LayerInfo fallback) {
  const auto n = io::findScalar(c, "layer_particles"), t = io::findScalar(c, "layer_thickness"),
             p = io::findScalar(c, "layer_porosity");
  if (!n || !t || !p) return fallback;
  fallback.particles = static_cast<int>(*n);
  fallback.thickness = *t;
  fallback.porosity = *p;
  return fallback;
}

}  // namespace

PlateLoadRunInfo runPlateLoad(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt) {
  {
    Problems pr;
    pr.addAll(validate(cfg));
    if (opt.stop_at < 0.0 || !std::isfinite(opt.stop_at))
      pr.add("--stop-at [s] = " + formatValue(opt.stop_at) + " is invalid: allowed >= 0 (0 = run to the end)");
    pr.throwIfAny();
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
  io::makeDirectories(opt.out_dir);
  {
    io::OutputFile f(opt.out_dir / "config.toml");
    f.printf("%s", toToml(cfg).c_str());
    f.commit();
  }
  PlateLoadRunInfo info;
  auto interrupted = [&](const PlateLoadSimulation& sim, const fs::path& written) {
    info.interrupted = true;
    info.interrupted_at = sim.time();
    info.checkpoint = written;
  };
  const fs::path settled_file = opt.out_dir / "settled.ckpt";
  const fs::path settling_file = opt.out_dir / "settling.ckpt";
  io::Checkpoint settled;
  const bool have_settled = readMatchingCheckpoint(settled_file, fp, "settled", settled, opt.progress);
  if (have_settled) {
    if (opt.progress) std::fprintf(opt.progress, "plate-load: reusing the settled state in %s\n", settled_file.c_str());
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
    io::Checkpoint part;
    if (opt.resume && readResumable(settling_file, fp, "settling", part, opt.progress)) {
      sim.restore(part);
      info.layer = layerOf(part, info.layer);
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [settling] resuming from t = %.4f s\n", sim.time());
    }
    const long ref_step = stepIndex(cfg.t_ref, sim.dt());
    const long every_ckpt = cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, sim.dt())) : 0;
    auto on_step = [&] {
      const long n = sim.world().stepCount();
      if (every_ckpt > 0 && n % every_ckpt == 0 && n < ref_step)
        writeRotatedCheckpoint(settling_file, captureSettling(sim, fp, info.layer));
    };
    Stepper st(sim, cfg, opt.progress, "settling", opt.interrupt);
    bool done = st.runTo(stepIndex(cfg.t_plate, sim.dt()), "settling under gravity", on_step);
    if (done && !sim.hasPlate()) {
      info.layer = sim.measureLayer();
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: settled layer %.4f m thick, porosity %.3f; placing the plate\n",
                     info.layer.thickness, info.layer.porosity);
      sim.placePlate();
    }
    done = done && st.runTo(ref_step, "plate settling", on_step);
    if (!done) {
      writeRotatedCheckpoint(settling_file, captureSettling(sim, fp, info.layer));
      interrupted(sim, settling_file);
      return info;
    }
    settled = captureSettling(sim, fp, info.layer);
    settled.label = "settled";
    io::writeCheckpoint(settled_file, settled);
    removeCheckpoint(settling_file);
    info.settle_wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }

  for (const PlateScenario s : opt.scenarios) {
    const std::string name = scenarioName(s);
    const fs::path dir = opt.out_dir / name;
    io::makeDirectories(dir);
    PlateLoadSimulation sim(cfg, mesh);
    sim.restore(settled);
    sim.beginScenario(s);
    std::vector<TimeSeriesRow> rows;
    const fs::path ck_file = dir / "checkpoint.ckpt", ck_rows = dir / "checkpoint_timeseries.csv";
    const double dt = sim.dt();
    const long ref_step = settled.world.steps;
    const long every_sample = std::max(1L, stepIndex(cfg.sample_interval, dt));
    const long every_ckpt = cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, dt)) : 0;
    const long end_step = ref_step + stepIndex(cfg.t_end - cfg.t_ref, dt);
    const long stop_step = opt.stop_at > 0.0 ? std::min(end_step, stepIndex(opt.stop_at, dt)) : end_step;
    io::Checkpoint ck;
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
        if (opt.progress)
          std::fprintf(opt.progress, "plate-load: [%s] resuming from t = %.4f s\n", name.c_str(), sim.time());
      } else if (after > 0 && opt.progress) {
        std::fprintf(opt.progress, "plate-load: [%s] %s does not reach the checkpoint; starting from t_ref\n",
                     name.c_str(), ck_rows.c_str());
      }
    }
    auto write_checkpoint = [&] {
      writeTimeSeries(ck_rows, rows, true);  // first: the rows never lag the checkpoint
      writeRotatedCheckpoint(ck_file, sim.capture(name, fp));
    };
    const auto t0 = Clock::now();
    Stepper st(sim, cfg, opt.progress, name, opt.interrupt);
    // Samples at t_ref + k * sample_interval: the sample of a step is taken at its force time.
    auto on_step = [&] {
      const long n = sim.world().stepCount() - 1 - ref_step;
      if (n % every_sample == 0) rows.push_back(sim.sample());
      const long done = sim.world().stepCount() - ref_step;
      if (every_ckpt > 0 && done % every_ckpt == 0 && sim.world().stepCount() < end_step) write_checkpoint();
    };
    const bool completed = st.runTo(stop_step + (stop_step == end_step ? 1 : 0), "loading", on_step);
    PlateLoadRunInfo::Scenario si;
    si.name = name;
    si.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    si.steps = st.steps();
    si.particle_steps_per_second = static_cast<double>(si.steps) * sim.particleCount() / si.wall_seconds;
    if (!completed || stop_step < end_step) {
      write_checkpoint();
      si.stopped_early = true;
      info.scenarios.push_back(si);
      if (!completed) {
        interrupted(sim, ck_file);
        return info;
      }
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [%s] stopped at t = %.4f s; continue with --resume\n", name.c_str(),
                     sim.time());
      continue;
    }
    si.final_row = rows.empty() ? sim.sample() : rows.back();
    writeTimeSeries(dir / "timeseries.csv", rows, false);
    sim.writeState(dir);
    // Smoothness of the reaction map: coefficient of variation of the tile forces under the plate.
    si.tiles_force_cv_footprint = footprintForceCv(sim.tileForces(), sim.tileCentres(),
                                                   Vec3(0.5 * cfg.box_size, 0.5 * cfg.box_size, 0), 0.5 * cfg.plate_diameter);
    const double expected = sim.particleWeight() + cfg.plate_mass * cfg.gravity + cfg.F_max;
    si.expected_tiles_force = expected;
    {
      // Quasi-static balance, averaged over the second half of the hold (the ringing of a stiff
      // granular column averages out; a single sample does not).
      const double t_from = 0.5 * (cfg.t_ref + cfg.ramp_time + cfg.t_end);
      double sum = 0.0;
      int n = 0;
      for (const auto& r : rows)
        if (r.t >= t_from) {
          sum += r.tiles_force_z;
          ++n;
        }
      si.hold_mean_tiles_force = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
    }
    const TimeSeriesRow& fr = si.final_row;
    const nlohmann::json summary = {
        {"scenario", name},
        {"parameters_toml", toToml(cfg)},
        {"config_fingerprint", fp},
        {"counts", {{"particles", sim.particleCount()}, {"tiles", cfg.tiles_nx * cfg.tiles_ny},
                    {"bodies", sim.world().bodyCount()}, {"contacts_at_end", sim.world().activeContactCount()}}},
        {"layer", {{"thickness_m", info.layer.thickness}, {"porosity", info.layer.porosity}}},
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
        {"performance", {{"wall_seconds", si.wall_seconds}, {"steps", si.steps},
                         {"particle_steps_per_second", si.particle_steps_per_second}, {"threads", cfg.threads},
                         {"settle_wall_seconds", info.settle_wall_seconds}}}};
    io::OutputFile f(dir / "summary.json");
    f.printf("%s\n", summary.dump(2).c_str());
    f.commit();
    std::error_code ec;
    fs::remove(ck_rows, ec);
    removeCheckpoint(ck_file);
    info.scenarios.push_back(si);
  }
  return info;
}

}  // namespace subgrade::scenarios
