// The plate-load driver: check, settle once (or reuse the specimen), run each scenario from the
// same settled state, write. The pieces: preflight (the checks), output_folder (fingerprints),
// checkpoint_files, frame_series, stepper, scenario_run, metrics.
#include "scenarios/plate_load/run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/output_file.hpp"
#include "io/packing_file.hpp"
#include "scenarios/plate_load/checkpoint_files.hpp"
#include "scenarios/plate_load/frame_series.hpp"
#include "scenarios/plate_load/output_folder.hpp"
#include "scenarios/plate_load/preflight.hpp"
#include "scenarios/plate_load/scenario_run.hpp"
#include "scenarios/plate_load/stepper.hpp"
#include "scenarios/plate_load/strike_off.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

namespace {

/// Input checked: from here on the folder is written. Clears another configuration's results
/// (when replacing them) and saves this run's config.toml.
void prepareFolder(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt,
                   OutputFolder folder) {
  io::makeDirectories(opt.out_dir);
  if (folder == OutputFolder::ReplaceOther) {
    std::error_code ec;
    for (const char* d : {"fixed", "viscoelastic"}) fs::remove_all(opt.out_dir / d, ec);
  }
  io::OutputFile f(opt.out_dir / "config.toml");
  f.printf("%s", toToml(cfg).c_str());
  f.commit();
}

/// particles.strike_off > 0: what it removed from the imported specimen, in words.
std::string strikeOffText(const PlateLoadConfig& cfg) {
  const StrikeOff so = strikeOff(loadPacking(cfg), cfg);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "strike-off %.6g m: %d of %zu particles removed (centres above z = %.6g m, the "
                "mean top surface %.6g m - %.6g m, within %.6g m of the plate's axis)",
                cfg.strike_off, so.removed, so.kept.size() + static_cast<size_t>(so.removed),
                so.z_cut, so.surface, cfg.strike_off, so.footprint_radius);
  return buf;
}

/// The specimen as a packing file, beside settled.ckpt.
constexpr const char* kSpecimenFile = "specimen.txt";

/// Writes DIR/specimen.txt at t_plate: the particles (x y z r [m], 17 digits) under a header
/// saying what they are.
void writeSpecimenFile(const PlateLoadConfig& cfg, const PlateLoadSimulation& sim,
                       const LayerInfo& layer, const DepositionEnd& dep,
                       const std::string& specimen_fp, const std::filesystem::path& file) {
  auto num = [](const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  std::vector<std::string> header = {
      "subgrade specimen: the settled layer at t_plate, before the plate is placed",
      std::string("program plate-load, subgrade ") + version(),
      "specimen fingerprint " + specimen_fp};
  header.push_back(cfg.packing.empty() ? "seed " + std::to_string(cfg.seed)
                                       : "imported from " + cfg.packing + " (nothing deposited)");
  if (dep.rest_mode) header.push_back("deposition ended " + dep.reason(cfg));
  if (cfg.strike_off > 0.0) header.push_back(strikeOffText(cfg));
  header.push_back("t_plate " + formatValue(cfg.t_plate) + " s");
  header.push_back("particles " + std::to_string(sim.particleCount()));
  header.push_back("layer thickness " + num("%.6g", layer.thickness) + " m");
  header.push_back("porosity " + num("%.6g", layer.porosity));
  header.push_back("x y z r [m]");
  io::writePackingFile(file, sim.particleSpheres(), header);
}

/// Copies the specimen.txt beside a reused settled.ckpt (atomically), or says there is none.
void copySpecimenFile(const fs::path& from, const fs::path& to, std::FILE* progress) {
  std::error_code ec;
  if (!fs::is_regular_file(from, ec)) {
    if (progress)
      std::fprintf(progress, "plate-load: no %s beside the reused specimen; %s not written\n",
                   from.c_str(), to.c_str());
    return;
  }
  fs::path tmp = to;
  tmp += ".tmp";
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(tmp, to, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
  }
}

/// Reuses the settled specimen of f.specimen_from: copies it into out_dir/settled.ckpt (unless it
/// is that file) and fills the layer and time steps of info.
void reuseSpecimen(const PlateLoadConfig& cfg, const TriangleMesh& mesh,
                   const PlateLoadRunOptions& opt, const CheckedFolder& f, PlateLoadRunInfo& info) {
  const fs::path settled_file = opt.out_dir / "settled.ckpt";
  if (opt.progress)
    std::fprintf(opt.progress,
                 "plate-load: reusing the settled specimen of %s (same geometry, particles, "
                 "materials, plate, "
                 "gravity, time step and times to t_ref)\n",
                 info.specimen_from.c_str());
  std::error_code ec;
  if (!fs::equivalent(info.specimen_from, settled_file, ec)) {
    io::writeCheckpoint(settled_file, f.settled);
    copySpecimenFile(info.specimen_from.parent_path() / kSpecimenFile, opt.out_dir / kSpecimenFile,
                     opt.progress);
  }
  PlateLoadSimulation sim(cfg, mesh);
  sim.restore(f.settled);
  info.layer = layerOf(f.settled, sim.measureLayer());
  if (const auto dep = depositionEndOf(f.settled)) info.deposition = *dep;
  info.dt = sim.dt();
  info.dt_rayleigh = sim.rayleighTimeStep();
}

/// Settles the specimen to t_ref (continuing out_dir/settling.ckpt with --resume): under gravity
/// to t_plate, the layer measured, the plate placed, then settling under the plate. Writes
/// settled.ckpt into `settled` and the out_dir and returns true; interrupted, writes
/// settling.ckpt, marks info interrupted and returns false.
bool settle(const PlateLoadConfig& cfg, const TriangleMesh& mesh, const PlateLoadRunOptions& opt,
            const std::string& specimen_fp, io::Checkpoint& settled, PlateLoadRunInfo& info) {
  const fs::path settled_file = opt.out_dir / "settled.ckpt";
  const fs::path settling_file = opt.out_dir / "settling.ckpt";
  const auto t0 = Clock::now();
  PlateLoadSimulation sim(cfg, mesh);
  info.dt = sim.dt();
  info.dt_rayleigh = sim.rayleighTimeStep();
  if (opt.progress)
    std::fprintf(opt.progress,
                 "plate-load: %d particles, r in [%g, %g] m, dt = %.4g s (%.3g of the Rayleigh "
                 "step %.4g s), "
                 "%d threads\n",
                 sim.particleCount(), cfg.r_min, cfg.r_max, sim.dt(),
                 sim.dt() / sim.rayleighTimeStep(), sim.rayleighTimeStep(), cfg.threads);
  FrameSeries series(opt.out_dir / "settling", cfg.vtk_interval, sim.dt(), 0);
  const long plate_step = stepIndex(cfg.t_plate, sim.dt());
  // particles.settle_until = "rest": the checks run inside the step loop (after the step, before
  // its checkpoint), so that a checkpoint holds every check up to its step and a resumed run
  // checks where a straight one does; `rest_stop` ends the stepping after the check that held.
  DepositionEnd& dep = info.deposition;
  dep.rest_mode = cfg.packing.empty() && cfg.settle_until == SettleUntil::Rest;
  dep.plate_step = plate_step;
  const RestSchedule schedule = restSchedule(cfg, sim.dt());
  RestLog rest_log;
  std::atomic<bool> rest_stop{false};
  auto capture = [&] {
    io::Checkpoint c = captureSettling(sim, specimen_fp, info.layer);
    if (dep.rest_mode) addDepositionScalars(c, rest_log, sim.hasPlate() ? &dep : nullptr);
    return c;
  };
  io::Checkpoint part;
  if (opt.resume && readResumable(settling_file, specimen_fp, "settling", part, opt.progress)) {
    sim.restore(part);
    info.layer = layerOf(part, info.layer);
    if (dep.rest_mode) {
      rest_log = restLogOf(part);
      if (const auto end = depositionEndOf(part)) dep = *end;
      // Stopped at the check that held, before its end was recorded: it ends here again.
      if (!sim.hasPlate() && !rest_log.empty() && atRest(cfg, rest_log.back())) rest_stop = true;
    }
    series.resumeBefore(sim.time(), sim.dt());
    if (opt.progress)
      std::fprintf(opt.progress, "plate-load: [settling] resuming from t = %.4f s\n", sim.time());
  } else {
    series.reset();
    if (!cfg.packing.empty()) {
      // An imported specimen starts at rest at t_plate: nothing is deposited.
      sim.placeAtRest(stepIndex(cfg.t_plate, sim.dt()));
      if (opt.progress)
        std::fprintf(opt.progress,
                     "plate-load: specimen %s (%d spheres) placed at rest at t_plate = %.6g s; "
                     "nothing deposited\n",
                     cfg.packing.c_str(), sim.particleCount(), sim.time());
      if (opt.progress && cfg.strike_off > 0.0)
        std::fprintf(opt.progress, "plate-load: %s\n", strikeOffText(cfg).c_str());
    }
  }
  const long ref_step = stepIndex(cfg.t_ref, sim.dt());
  const long every_ckpt =
      cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, sim.dt())) : 0;
  long next_check = schedule.nextAfter(sim.world().stepCount());
  auto on_step = [&] {
    series.onStep(sim);
    const long n = sim.world().stepCount();
    if (dep.rest_mode && n == next_check && n < plate_step && !sim.hasPlate()) {
      rest_log.push_back(sampleRest(sim));
      const RestSample& r = rest_log.back();
      if (atRest(cfg, r)) rest_stop = true;
      next_check = schedule.nextAfter(n);
      if (opt.progress)
        std::fprintf(opt.progress,
                     "plate-load: [settling] rest check t = %.4f s: kinetic energy / sum(m g r) "
                     "%.3g (< %.3g?), unbalanced force mean %.3g (< %.3g?), max %.3g, top %.4f "
                     "m, porosity %.3f%s\n",
                     r.t, r.kinetic_ratio, cfg.rest_kinetic_energy, r.unbalanced_mean,
                     cfg.rest_unbalanced_force, r.unbalanced_max, r.layer_top, r.porosity,
                     rest_stop ? ": at rest" : "");
    }
    if (every_ckpt > 0 && n % every_ckpt == 0 && n < ref_step)
      writeRotatedCheckpoint(settling_file, capture());
  };
  ProgressNotifier notifier(opt, cfg.progress_interval, "settling", sim.world().stepCount(),
                            ref_step, sim.dt());
  auto on_step_notify = [&] {
    on_step();
    notifier.onStep(sim.world().stepCount(), sim.time());
  };
  Stepper st(sim, cfg, opt.progress, "settling", opt.interrupt, &rest_stop);
  bool done = rest_stop || st.runTo(plate_step, "settling under gravity", on_step_notify);
  if (rest_stop && !sim.hasPlate()) {
    // The layer as the check measured it (the contacts of its step: a state put at rest or
    // restored from a checkpoint has none), then at rest at t_plate as an imported specimen.
    const RestSample& r = rest_log.back();
    info.layer.particles = sim.particleCount();
    info.layer.thickness = r.thickness;
    info.layer.porosity = r.porosity;
    info.layer.coordination = r.coordination;
    dep.at_rest = true;
    dep.end_step = sim.world().stepCount();
    dep.end_time = sim.time();
    dep.last = r;
    sim.placeAtRest(plate_step);
    rest_stop = false;  // the stepper's stop flag: the plate settling steps on
    done = true;
  } else if (done && !sim.hasPlate() && dep.rest_mode) {
    dep.end_step = plate_step;
    dep.end_time = sim.time();
    if (!rest_log.empty()) dep.last = rest_log.back();
  }
  if (dep.rest_mode && done && !sim.hasPlate()) {
    writeRestLog(opt.out_dir / "deposition.csv", cfg, rest_log);
    if (opt.progress)
      std::fprintf(opt.progress,
                   "plate-load: [settling] deposition ended %s after %ld steps (%ld steps of the "
                   "%ld to t_plate saved); the clock moves on to t_plate = %.4f s\n",
                   dep.reason(cfg).c_str(), dep.end_step, dep.stepsSaved(), plate_step, sim.time());
  }
  if (done && !sim.hasPlate()) {
    if (!dep.at_rest) info.layer = sim.measureLayer();
    if (opt.progress)
      std::fprintf(opt.progress,
                   "plate-load: settled layer %.4f m thick, porosity %.3f, coordination number "
                   "%.2f; switching to "
                   "the materials' friction and rolling law (%s), placing the plate\n",
                   info.layer.thickness, info.layer.porosity, info.layer.coordination,
                   rheology::rollingModelName(cfg.rolling_model));
    writeSpecimenFile(cfg, sim, info.layer, dep, specimen_fp, opt.out_dir / kSpecimenFile);
    sim.placePlate();
  }
  done = done && st.runTo(ref_step, "plate settling", on_step_notify);
  if (!done) {
    writeRotatedCheckpoint(settling_file, capture());
    info.interrupted = true;
    info.interrupted_at = sim.time();
    info.checkpoint = settling_file;
    return false;
  }
  notifier.finish(sim.world().stepCount(), sim.time());
  // The layer as deposited (at t_plate) is kept with the specimen so that a reuse reports it.
  settled = capture();
  settled.label = "settled";
  io::writeCheckpoint(settled_file, settled);
  removeCheckpoint(settling_file);
  info.settle_wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  info.settle_phases = sim.world().stepTimes();
  return true;
}

/// One scenario from the settled specimen. Returns what the run info needs; never touches info.
ScenarioOutcome runScenario(const ScenarioShared& shared, PlateScenario s, int threads) {
  ScenarioRun run(shared, s, threads);
  run.resume();
  if (run.run()) run.write();
  return run.outcome();
}

/// Runs opt.scenarios, each from the settled specimen f.settled, and records their outcomes in
/// info.
void runScenarios(const PlateLoadConfig& cfg, const TriangleMesh& mesh,
                  const PlateLoadRunOptions& opt, const CheckedFolder& f, PlateLoadRunInfo& info) {
  std::atomic<bool> abort_all{false};
  const ScenarioShared shared{cfg, mesh, opt, f.settled, f.fp, f.specimen_fp, info, &abort_all};
  // Both scenarios start from the same specimen and share nothing mutable: with two or more
  // threads they run side by side, each on threads / 2 (task parallelism scales better than the
  // pair loops of one world: measured in the README). Each world is bitwise independent of its
  // thread count, so the results are the same either way.
  const int n_scen = static_cast<int>(opt.scenarios.size());
  std::vector<ScenarioOutcome> outcomes(static_cast<size_t>(n_scen));
  if (n_scen >= 2 && cfg.threads >= 2 && cfg.scenario_jobs >= 2) {
    const int per = std::max(1, cfg.threads / n_scen);
    if (opt.progress)
      std::fprintf(opt.progress,
                   "plate-load: running %d scenarios side by side, %d thread(s) each\n", n_scen,
                   per);
    std::vector<std::exception_ptr> errors(static_cast<size_t>(n_scen));
    std::vector<std::thread> workers;
    for (int i = 0; i < n_scen; ++i)
      workers.emplace_back([&, i] {
        try {
          outcomes[i] = runScenario(shared, opt.scenarios[i], per);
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
      outcomes[i] = runScenario(shared, opt.scenarios[i], cfg.threads);
      if (outcomes[i].interrupted) break;
    }
  }
  for (const ScenarioOutcome& o : outcomes) {
    if (o.recorded) info.scenarios.push_back(o.si);
    if (o.interrupted && !info.interrupted) {
      info.interrupted = true;
      info.interrupted_at = o.interrupted_at;
      info.checkpoint = o.checkpoint;
    }
  }
}

}  // namespace

ProgressNotifier::ProgressNotifier(const PlateLoadRunOptions& opt, double interval,
                                   std::string label, long first_step, long last_step, double dt)
    : m_fn(opt.on_progress),
      m_interval(interval),
      m_label(std::move(label)),
      m_first(first_step),
      m_last(last_step),
      m_dt(dt),
      m_t0(Clock::now()),
      m_last_call(m_t0) {}

void ProgressNotifier::notify(long step, double t, bool done) {
  const auto now = Clock::now();
  if (!done && std::chrono::duration<double>(now - m_last_call).count() < m_interval) return;
  m_last_call = now;
  RunProgress p;
  p.label = m_label;
  p.t = t;
  p.t_end = static_cast<double>(m_last) * m_dt;
  p.steps = step - m_first;
  const long total = m_last - m_first;
  p.fraction = total > 0
                   ? std::clamp(static_cast<double>(p.steps) / static_cast<double>(total), 0.0, 1.0)
                   : 1.0;
  const double el = std::chrono::duration<double>(now - m_t0).count();
  p.eta_seconds =
      p.steps > 0 ? el / static_cast<double>(p.steps) * static_cast<double>(m_last - step) : 0.0;
  p.done = done;
  m_fn(p);
}

PlateLoadRunInfo runPlateLoad(const PlateLoadConfig& cfg_in, const PlateLoadRunOptions& opt) {
  const CheckedInput in = checkInput(cfg_in, opt);
  if (opt.check_only) {
    PlateLoadRunInfo checked;
    checked.layer.particles = in.particles;
    checked.dt = in.dt;
    checked.dt_rayleigh = in.dt_rayleigh;
    return checked;
  }
  const PlateLoadConfig& cfg = in.cfg;
  CheckedFolder f = checkFolder(cfg, opt);
  PlateLoadRunInfo info;
  info.specimen_from = f.specimen_from;
  info.packing_hash = in.packing_hash;

  prepareFolder(cfg, opt, f.folder);
  if (!info.specimen_from.empty())
    reuseSpecimen(cfg, in.mesh, opt, f, info);
  else if (!settle(cfg, in.mesh, opt, f.specimen_fp, f.settled, info))
    return info;
  runScenarios(cfg, in.mesh, opt, f, info);
  return info;
}

}  // namespace subgrade::scenarios
