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
  Stepper(PlateLoadSimulation& sim, const PlateLoadConfig& cfg, std::FILE* progress, std::string label)
      : m_sim(sim), m_cfg(cfg), m_progress(progress), m_label(std::move(label)) {}

  /// Runs until world step count == target, calling on_step after each step.
  template <class OnStep>
  void runTo(long target, const char* phase, OnStep&& on_step) {
    const auto t0 = Clock::now();
    auto last = t0;
    const long start = m_sim.world().stepCount();
    for (long s = start; s < target; ++s) {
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
  }
  long steps() const { return m_steps; }

 private:
  PlateLoadSimulation& m_sim;
  const PlateLoadConfig& m_cfg;
  std::FILE* m_progress;
  std::string m_label;
  long m_steps = 0;
};

long stepIndex(double t, double dt) { return std::lround(t / dt); }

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

std::vector<TimeSeriesRow> readTimeSeries(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError("cannot read " + file.string());
  std::vector<TimeSeriesRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    TimeSeriesRow r;
    char* p = line.data();
    double* fields[] = {&r.t, &r.F, &r.plate_settlement, &r.tiles_force_z, &r.tiles_mean_uz, &r.tiles_max_uz,
                        &r.kinetic_energy, &r.unbalanced_force};
    for (double* f : fields) {
      char* end = nullptr;
      *f = std::strtod(p, &end);
      if (end == p) throw InputError({file.string() + ": malformed line '" + line + "'"});
      p = (*end == ',') ? end + 1 : end;
    }
    rows.push_back(r);
  }
  return rows;
}

bool readMatchingCheckpoint(const fs::path& file, const std::string& fp, const std::string& label,
                            io::Checkpoint& out, std::FILE* progress) {
  if (!fs::exists(file)) return false;
  io::Checkpoint c = io::readCheckpoint(file);
  if (c.config_fingerprint != fp || c.label != label) {
    if (progress)
      std::fprintf(progress, "plate-load: %s belongs to another configuration; not reused\n", file.c_str());
    return false;
  }
  out = std::move(c);
  return true;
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
  { PlateLoadSimulation probe(cfg, mesh); }

  const std::string fp = trajectoryFingerprint(cfg);
  io::makeDirectories(opt.out_dir);
  {
    io::OutputFile f(opt.out_dir / "config.toml");
    f.printf("%s", toToml(cfg).c_str());
    f.commit();
  }
  PlateLoadRunInfo info;
  const fs::path settled_file = opt.out_dir / "settled.ckpt";
  io::Checkpoint settled;
  const bool have_settled = readMatchingCheckpoint(settled_file, fp, "settled", settled, opt.progress);
  if (have_settled) {
    if (opt.progress) std::fprintf(opt.progress, "plate-load: reusing the settled state in %s\n", settled_file.c_str());
    PlateLoadSimulation sim(cfg, mesh);
    sim.restore(settled);
    info.layer = sim.measureLayer();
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
    Stepper st(sim, cfg, opt.progress, "settling");
    st.runTo(stepIndex(cfg.t_plate, sim.dt()), "settling under gravity", [] {});
    info.layer = sim.measureLayer();
    if (opt.progress)
      std::fprintf(opt.progress, "plate-load: settled layer %.4f m thick, porosity %.3f; placing the plate\n",
                   info.layer.thickness, info.layer.porosity);
    sim.placePlate();
    st.runTo(stepIndex(cfg.t_ref, sim.dt()), "plate settling", [] {});
    settled = sim.capture("settled", fp);
    io::writeCheckpoint(settled_file, settled);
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
    io::Checkpoint ck;
    if (opt.resume && readMatchingCheckpoint(ck_file, fp, name, ck, opt.progress) && fs::exists(ck_rows)) {
      sim.restore(ck);
      rows = readTimeSeries(ck_rows);
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [%s] resuming from t = %.4f s\n", name.c_str(), sim.time());
    }
    const double dt = sim.dt();
    const long ref_step = settled.world.steps;
    const long every_sample = std::max(1L, stepIndex(cfg.sample_interval, dt));
    const long every_ckpt = cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, dt)) : 0;
    const long end_step = ref_step + stepIndex(loadingEndTime(cfg) - cfg.t_ref, dt);
    const long stop_step = opt.stop_at > 0.0 ? std::min(end_step, stepIndex(opt.stop_at, dt)) : end_step;
    const auto t0 = Clock::now();
    Stepper st(sim, cfg, opt.progress, name);
    // Samples at t_ref + k * sample_interval: the sample of a step is taken at its force time.
    auto on_step = [&] {
      const long n = sim.world().stepCount() - 1 - ref_step;
      if (n % every_sample == 0) rows.push_back(sim.sample());
      const long done = sim.world().stepCount() - ref_step;
      if (every_ckpt > 0 && done % every_ckpt == 0 && sim.world().stepCount() < end_step) {
        writeTimeSeries(ck_rows, rows, true);
        io::writeCheckpoint(ck_file, sim.capture(name, fp));
      }
    };
    st.runTo(stop_step + (stop_step == end_step ? 1 : 0), "loading", on_step);
    PlateLoadRunInfo::Scenario si;
    si.name = name;
    si.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    si.steps = st.steps();
    si.particle_steps_per_second = static_cast<double>(si.steps) * sim.particleCount() / si.wall_seconds;
    if (stop_step < end_step) {
      writeTimeSeries(ck_rows, rows, true);
      io::writeCheckpoint(ck_file, sim.capture(name, fp));
      si.stopped_early = true;
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [%s] stopped at t = %.4f s; continue with --resume\n", name.c_str(),
                     sim.time());
      info.scenarios.push_back(si);
      continue;
    }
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
    // din18134: the load-settlement readings, their evaluation (load_settlement.csv, ev.json).
    if (cfg.protocol == "din18134") {
      si.din = true;
      si.din_result = writeDinResults(cfg, sim.dinReadings(), dir);
    }
    const TimeSeriesRow& fr = si.final_row;
    nlohmann::json summary = {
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
    summary["loading_protocol"] = cfg.protocol;
    if (si.din) summary["din18134"] = nlohmann::json::parse(si.din_result.ev_json);
    io::OutputFile f(dir / "summary.json");
    f.printf("%s\n", summary.dump(2).c_str());
    f.commit();
    std::error_code ec;
    fs::remove(ck_rows, ec);
    fs::remove(ck_file, ec);
    info.scenarios.push_back(si);
  }
  return info;
}

}  // namespace subgrade::scenarios
