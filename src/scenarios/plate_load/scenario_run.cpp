// One plate-load scenario: resume, the loading, the results and summary.json.
#include "scenarios/plate_load/scenario_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <system_error>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/output_file.hpp"
#include "scenarios/plate_load/checkpoint_files.hpp"
#include "scenarios/plate_load/cyclic_cycles.hpp"
#include "scenarios/plate_load/foundation_chain.hpp"
#include "scenarios/plate_load/preflight.hpp"
#include "scenarios/plate_load/stepper.hpp"
#include "scenarios/plate_load/strike_off.hpp"
#include "scenarios/plate_load/time_series_csv.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

namespace {

/// Wall time per step phase, for summary.json's performance block [s].
nlohmann::json phaseJson(const world::StepTimes& t) {
  return {{"rebuild", t.rebuild},     {"pairs", t.pairs},         {"gather", t.gather},
          {"callbacks", t.callbacks}, {"integrate", t.integrate}, {"observers", t.observers},
          {"health", t.health},       {"steps", t.steps},         {"rebuilds", t.rebuilds}};
}

/// out_dir/name, made.
fs::path madeDirectory(const fs::path& out_dir, const std::string& name) {
  const fs::path dir = out_dir / name;
  io::makeDirectories(dir);
  return dir;
}

/// The same physics; only the threads of this scenario's world differ.
PlateLoadConfig withThreads(const PlateLoadConfig& cfg, int threads) {
  PlateLoadConfig c = cfg;
  c.threads = threads;
  return c;
}

// summary.json's foundation.tile_supports: one set when every tile shares it, else each value's
// range; the bedding moduli null where the per-tile value was given (JSON has no NaN).
nlohmann::json tileSupportsJson(const TileSupportSummary& s) {
  auto value = [&s](double rheology::BurgersParams::*f) -> nlohmann::json {
    if (s.shared) return s.min.*f;
    return {{"min", s.min.*f}, {"max", s.max.*f}};
  };
  auto modulus = [](double v) -> nlohmann::json {
    return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  using P = rheology::BurgersParams;
  return {
      {"tiles", s.tiles},
      {"shared_by_all_tiles", s.shared},
      {"tile_top_area_m2", s.tile_top_area},
      {"k1_N_per_m", value(&P::k1)},
      {"c1_N_s_per_m", value(&P::c1)},
      {"k2_N_per_m", value(&P::k2)},
      {"c2_N_s_per_m", value(&P::c2)},
      {"dashpots", "c1 < 0: the Maxwell dashpot is off; c2 < 0: the Kelvin-Voigt branch is off"},
      {"from_bedding_moduli",
       {{"kb1_N_per_m3", modulus(s.kb1)},
        {"cb1_N_s_per_m3", modulus(s.cb1)},
        {"kb2_N_per_m3", modulus(s.kb2)},
        {"cb2_N_s_per_m3", modulus(s.cb2)},
        {"note",
         "per-tile value = modulus x tile_top_area_m2; null: the per-tile value was "
         "given (foundation.k1, c1, k2, c2)"}}}};
}

}  // namespace

ScenarioRun::ScenarioRun(const ScenarioShared& shared, PlateScenario s, int threads)
    : m_shared(shared),
      m_scenario(s),
      m_threads(threads),
      m_name(scenarioName(s)),
      m_dir(madeDirectory(shared.opt.out_dir, m_name)),
      m_sim(withThreads(shared.cfg, threads), shared.mesh) {
  const PlateLoadConfig& cfg = m_shared.cfg;
  m_sim.restore(m_shared.settled);
  m_sim.beginScenario(s);
  m_ck_file = m_dir / "checkpoint.ckpt";
  m_ck_rows = m_dir / "checkpoint_timeseries.csv";
  m_dt = m_sim.dt();
  m_ref_step = m_shared.settled.world.steps;
  m_series.emplace(m_dir, cfg.vtk_interval, m_dt, m_ref_step);
  m_every_sample = std::max(1L, stepIndex(effectiveSampleInterval(cfg), m_dt));
  m_every_ckpt =
      cfg.checkpoint_interval > 0 ? std::max(1L, stepIndex(cfg.checkpoint_interval, m_dt)) : 0;
  m_end_step = m_ref_step + stepIndex(loadingEndTime(cfg) - cfg.t_ref, m_dt);
  m_stop_step = m_shared.opt.stop_at > 0.0
                    ? std::min(m_end_step, stepIndex(m_shared.opt.stop_at, m_dt))
                    : m_end_step;
}

void ScenarioRun::resume() {
  const PlateLoadRunOptions& opt = m_shared.opt;
  io::Checkpoint ck;
  bool resumed = false;
  if (opt.resume && fs::exists(m_ck_rows) &&
      readResumable(m_ck_file, m_shared.fp, m_name, ck, opt.progress)) {
    // The rows are written before each checkpoint, so they reach at least its step: keep
    // those sampled up to it (samples at steps ref_step + 1 + k every_sample).
    std::vector<TimeSeriesRow> saved;
    try {
      saved = readTimeSeries(m_ck_rows);
    } catch (const InputError& e) {
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: %s is damaged and not used (%s)\n",
                     m_ck_rows.c_str(), e.problems().empty() ? "" : e.problems().front().c_str());
    }
    const long after = ck.world.steps - m_ref_step;  // steps done since t_ref
    const std::size_t want =
        after > 0 ? static_cast<std::size_t>((after - 1) / m_every_sample + 1) : 0;
    if (after > 0 && saved.size() >= want) {
      saved.resize(want);
      m_rows = std::move(saved);
      m_sim.restore(ck);
      resumed = true;
      if (opt.progress)
        std::fprintf(opt.progress, "plate-load: [%s] resuming from t = %.4f s\n", m_name.c_str(),
                     m_sim.time());
    } else if (after > 0 && opt.progress) {
      std::fprintf(opt.progress,
                   "plate-load: [%s] %s does not reach the checkpoint; starting from t_ref\n",
                   m_name.c_str(), m_ck_rows.c_str());
    }
  }
  if (resumed)
    m_series->resumeBefore(m_sim.time(), m_dt);
  else
    m_series->reset();
}

void ScenarioRun::writeCheckpoint() {
  writeTimeSeries(m_ck_rows, m_rows, true);  // first: the rows never lag the checkpoint
  writeRotatedCheckpoint(m_ck_file, m_sim.capture(m_name, m_shared.fp));
}

// Samples at t_ref + k * sample_interval: the sample of a step is taken at its force time.
void ScenarioRun::onStep() {
  const long n = m_sim.world().stepCount() - 1 - m_ref_step;
  if (n % m_every_sample == 0) m_rows.push_back(m_sim.sample());
  m_series->onStep(m_sim);
  const long done = m_sim.world().stepCount() - m_ref_step;
  if (m_every_ckpt > 0 && done % m_every_ckpt == 0 && m_sim.world().stepCount() < m_end_step)
    writeCheckpoint();
}

bool ScenarioRun::run() {
  const PlateLoadRunOptions& opt = m_shared.opt;
  const auto t0 = Clock::now();
  Stepper st(m_sim, m_shared.cfg, opt.progress, m_name, opt.interrupt, m_shared.abort);
  const long target = m_stop_step + (m_stop_step == m_end_step ? 1 : 0);
  ProgressNotifier notifier(opt, m_shared.cfg.progress_interval, m_name, m_sim.world().stepCount(),
                            target, m_dt);
  const bool completed = st.runTo(target, "loading", [this, &notifier] {
    onStep();
    notifier.onStep(m_sim.world().stepCount(), m_sim.time());
  });
  if (completed) notifier.finish(m_sim.world().stepCount(), m_sim.time());
  PlateLoadRunInfo::Scenario& si = m_outcome.si;
  si.name = m_name;
  si.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  si.steps = st.steps();
  si.particle_steps_per_second =
      static_cast<double>(si.steps) * m_sim.particleCount() / si.wall_seconds;
  si.phases = m_sim.world().stepTimes();
  if (completed && m_stop_step == m_end_step) return true;
  writeCheckpoint();
  si.stopped_early = true;
  m_outcome.recorded = true;
  if (!completed) {
    m_outcome.interrupted = true;
    m_outcome.interrupted_at = m_sim.time();
    m_outcome.checkpoint = m_ck_file;
    return false;
  }
  if (opt.progress)
    std::fprintf(opt.progress, "plate-load: [%s] stopped at t = %.4f s; continue with --resume\n",
                 m_name.c_str(), m_sim.time());
  return false;
}

void ScenarioRun::write() {
  const PlateLoadConfig& cfg = m_shared.cfg;
  PlateLoadRunInfo::Scenario& si = m_outcome.si;
  m_series->finish(m_sim);
  si.final_row = m_rows.empty() ? m_sim.sample() : m_rows.back();
  writeTimeSeries(m_dir / "timeseries.csv", m_rows, false);
  m_sim.writeState(m_dir);
  // Smoothness of the reaction map: coefficient of variation of the tile forces under the plate.
  si.tiles_force_cv_footprint =
      footprintForceCv(m_sim.tileForces(), m_sim.tileCentres(),
                       Vec3(0.5 * cfg.box_size, 0.5 * cfg.box_size, 0), 0.5 * cfg.plate_diameter);
  const ScenarioMetrics m = scenarioMetrics(m_rows, si.final_row, cfg, m_dt, m_sim.particleWeight(),
                                            m_shared.info.layer.thickness);
  si.expected_tiles_force = m.expected_tiles_force;
  si.hold_mean_tiles_force = m.hold_mean_tiles_force;
  // din18134: the load-settlement readings, their evaluation (load_settlement.csv, ev.json).
  if (cfg.protocol == LoadingProtocol::Din18134) {
    si.din = true;
    si.din_result = writeDinResults(cfg, m_sim.dinReadings(), m_dir);
  }
  if (isCyclic(cfg)) writeCyclesCsv(m_dir, runCycles(cfg, m_rows));
  si.settlement_at_F_max = m.settlement_at_F_max;
  si.creep_end_of_hold = m.creep_end_of_hold;
  io::OutputFile f(m_dir / "summary.json");
  f.printf("%s\n", summary(m).c_str());
  f.commit();
  std::error_code ec;
  fs::remove(m_ck_rows, ec);
  removeCheckpoint(m_ck_file);
  m_outcome.recorded = true;
}

std::string ScenarioRun::summary(const ScenarioMetrics& m) const {
  const PlateLoadConfig& cfg = m_shared.cfg;
  const PlateLoadRunInfo& info = m_shared.info;
  const PlateLoadRunInfo::Scenario& si = m_outcome.si;
  const TimeSeriesRow& fr = si.final_row;
  nlohmann::json summary = {
      {"scenario", m_name},
      {"parameters_toml", toToml(cfg)},
      {"config_fingerprint", m_shared.fp},
      {"specimen", {{"fingerprint", m_shared.specimen_fp}}},
      {"counts",
       {{"particles", m_sim.particleCount()},
        {"tiles", cfg.tiles_nx * cfg.tiles_ny},
        {"bodies", m_sim.world().bodyCount()},
        {"contacts_at_end", m_sim.world().activeContactCount()}}},
      {"layer",
       {{"thickness_m", info.layer.thickness},
        {"porosity", info.layer.porosity},
        {"coordination_number", info.layer.coordination},
        {"measured_at_s", cfg.t_plate},
        {"preparation",
         {{"deposition_friction", cfg.deposition_friction},
          {"deposition_rolling_friction", cfg.deposition_rolling_friction},
          {"rolling_model", rheology::rollingModelName(cfg.rolling_model)}}}}},
      {"time_step", {{"dt_s", m_dt}, {"rayleigh_dt_s", info.dt_rayleigh}}},
      {"final",
       {{"t_s", fr.t},
        {"F_N", fr.F},
        {"plate_settlement_m", fr.plate_settlement},
        {"tiles_force_z_N", fr.tiles_force_z},
        // Settlements positive down, as in timeseries.csv.
        {"tiles_mean_settlement_m", 0.0 - fr.tiles_mean_uz},
        {"tiles_max_settlement_m", 0.0 - fr.tiles_max_uz},
        {"kinetic_energy_J", fr.kinetic_energy},
        {"unbalanced_force", fr.unbalanced_force}}},
      {"balance",
       {{"tiles_force_z_N", fr.tiles_force_z},
        {"weight_particles_plate_plus_F_max_N", m.expected_tiles_force},
        {"relative_error", m.relative_error},
        {"hold_mean_tiles_force_z_N", m.hold_mean_tiles_force},
        {"hold_mean_relative_error", m.hold_mean_relative_error}}},
      {"tiles_force_cv_under_plate", si.tiles_force_cv_footprint},
      {"plate",
       {{"settlement_at_F_max_m", m.settlement_at_F_max},
        {"seating_read_at_s", m.seating_read_at},
        {"seating_settlement_m", m.seating_settlement},
        {"settlement_at_F_max_from_seating_m", m.settlement_at_F_max - m.seating_settlement},
        {"final_load_N", finalPlateLoad(cfg)},
        {"final_load_reached_at_s", m.final_load_reached_at},
        {"settlement_end_m", fr.plate_settlement},
        {"tilt_end_rad", fr.plate_tilt},
        {"creep_window_s", m.creep_window},
        {"creep_m", m.creep_end_of_hold},
        {"settlement_over_layer_thickness", m.settlement_over_layer_thickness}}},
      {"performance",
       {{"wall_seconds", si.wall_seconds},
        {"steps", si.steps},
        {"particle_steps_per_second", si.particle_steps_per_second},
        {"threads", cfg.threads},
        {"scenario_threads", m_threads},
        {"phase_seconds", phaseJson(si.phases)},
        {"settle_phase_seconds", phaseJson(info.settle_phases)},
        {"settle_wall_seconds", info.settle_wall_seconds},
        // How this run got its specimen (a resumed or repeated run reuses its own).
        {"specimen_reused_from", info.specimen_from.string()}}}};
  if (!cfg.packing.empty()) {
    // An imported specimen: the file as given and the hash of its spheres (its specimen key).
    summary["specimen"]["packing"] = cfg.packing;
    summary["specimen"]["packing_hash"] = info.packing_hash;
  }
  if (cfg.strike_off > 0.0) {
    // particles.strike_off: what the levelling took from the imported specimen (the layer above
    // is measured after it).
    const StrikeOff so = strikeOff(loadPacking(cfg), cfg);
    summary["layer"]["preparation"]["strike_off"] = {
        {"depth_m", cfg.strike_off},
        {"mean_top_surface_before_m", so.surface},
        {"z_cut_m", so.z_cut},
        {"footprint_radius_m", so.footprint_radius},
        {"particles_before", static_cast<int>(so.kept.size()) + so.removed},
        {"removed", so.removed}};
  }
  if (info.deposition.rest_mode) {
    // particles.settle_until = "rest": when and why the deposition ended (absent for "time").
    const DepositionEnd& d = info.deposition;
    summary["layer"]["preparation"]["deposition"] = {{"settle_until", "rest"},
                                                     {"at_rest", d.at_rest},
                                                     {"ended_at_s", d.end_time},
                                                     {"end_step", d.end_step},
                                                     {"t_plate_step", d.plate_step},
                                                     {"steps_saved", d.stepsSaved()},
                                                     {"reason", d.reason(cfg)},
                                                     {"kinetic_over_mgr", d.last.kinetic_ratio},
                                                     {"unbalanced_force", d.last.unbalanced_mean}};
  }
  summary["subgrade_version"] = version();
  summary["loading_protocol"] = loadingProtocolName(cfg.protocol);
  if (m_scenario == PlateScenario::Viscoelastic)
    summary["foundation"] = {
        {"release_time_s", cfg.release_time},
        {"release_held_total_N", m_sim.releaseHeldTotal()},
        // One support holds every tile with tileBurgersParams(cfg) (plate_load.cpp).
        {"tile_supports", tileSupportsJson(tileSupportSummary(
                              cfg, std::vector<rheology::BurgersParams>(
                                       static_cast<std::size_t>(cfg.tiles_nx * cfg.tiles_ny),
                                       tileBurgersParams(cfg))))}};
  if (m_scenario == PlateScenario::Viscoelastic) {  // the support model and, for a chain, its set
    if (usesKelvinChain(cfg))
      summary["foundation"]["tile_supports"] = nlohmann::json::parse(kelvinChainSupportsJson(cfg));
    else
      summary["foundation"]["tile_supports"]["model"] = "burgers";
  }
  if (si.din) summary["din18134"] = nlohmann::json::parse(si.din_result.ev_json);
  if (isCyclic(cfg))
    summary["cyclic"] = nlohmann::json::parse(cyclicSummaryJson(cfg, runCycles(cfg, m_rows)));
  return summary.dump(2);
}

}  // namespace subgrade::scenarios
