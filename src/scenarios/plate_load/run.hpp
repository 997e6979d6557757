#pragma once
/// Running the plate load test: settle once, run each scenario from the same settled state, write
/// every output (runPlateLoad), and the checks made before a run.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/deposition_rest.hpp"
// The scene's types (TimeSeriesRow, LayerInfo, DinResult); plate_load.hpp includes this header at
// its end, so either may be included first.
#include "scenarios/plate_load/plate_load.hpp"
#include "world/dem_world.hpp"

namespace subgrade::scenarios {

/// What a whole run did, for summary.json.
struct PlateLoadRunInfo {
  LayerInfo layer;  ///< the settled layer as deposited, before the plate was placed
  double dt = 0.0, dt_rayleigh = 0.0;  ///< [s]
  double settle_wall_seconds = 0.0;    ///< wall time of the settling (zero if reused) [s]
  world::StepTimes settle_phases;  ///< wall time per step phase of the settling (zero if reused)
  DepositionEnd deposition;        ///< how the deposition ended (rest_mode false: at t_plate)
  /// What one scenario did.
  struct Scenario {
    std::string name;           ///< "fixed" or "viscoelastic"
    double wall_seconds = 0.0;  ///< wall time of its loading [s]
    world::StepTimes phases;    ///< wall time per step phase of the loading
    long steps = 0;             ///< steps taken by this run (not those before a resume) [-]
    double particle_steps_per_second = 0.0;  ///< particles times steps over wall_seconds [1/s]
    TimeSeriesRow final_row;                 ///< the last sample of the loading
    double expected_tiles_force = 0.0;       ///< weight of particles and plate plus F_max [N]
    double hold_mean_tiles_force =
        0.0;  ///< tiles_force_z averaged over the second half of the hold [N]
    double tiles_force_cv_footprint =
        0.0;  ///< coefficient of variation of tile forces under the plate [-]
    double settlement_at_F_max = 0.0;  ///< plate settlement when F_max is first reached [m]
    double creep_end_of_hold = 0.0;    ///< plate settlement over the last 0.5 s of the hold [m]
    bool stopped_early = false;        ///< --stop-at reached or interrupted: resumable
    bool din = false;                  ///< protocol din18134: `din` holds its result
    DinResult din_result;              ///< the DIN 18134 evaluation (protocol din18134)
  };
  std::vector<Scenario>
      scenarios;  ///< in the order of PlateLoadRunOptions::scenarios, those that ran
  /// The settled.ckpt whose specimen was reused (this folder's or --specimen); empty: settled here.
  std::filesystem::path specimen_from;
  /// io::packingHash of particles.packing (an imported specimen); empty when deposited.
  std::string packing_hash;
  bool interrupted =
      false;  ///< PlateLoadRunOptions::interrupt was raised: stopped with a checkpoint
  double interrupted_at = 0.0;       ///< simulated time of that checkpoint [s]
  std::filesystem::path checkpoint;  ///< the checkpoint written when interrupted
};

/// Where a run is, for PlateLoadRunOptions::on_progress.
struct RunProgress {
  std::string label;         ///< "settling", "fixed" or "viscoelastic"
  double t = 0.0;            ///< simulated time [s]
  double t_end = 0.0;        ///< simulated time this part ends at [s]
  double fraction = 0.0;     ///< share of this part's steps done, 0..1 [-]
  double eta_seconds = 0.0;  ///< estimated wall time to the end of this part [s]
  long steps = 0;            ///< steps taken by this part so far [-]
  bool done = false;         ///< the part has reached t_end
};

/// How runPlateLoad runs: where it writes, what it continues from, when it stops.
struct PlateLoadRunOptions {
  std::filesystem::path out_dir = "out/plate-load";  ///< the result folder
  /// The scenarios to run, each from the same settled specimen.
  std::vector<PlateScenario> scenarios{PlateScenario::Fixed, PlateScenario::Viscoelastic};
  bool resume = false;   ///< continue from the checkpoints in out_dir when they match
  double stop_at = 0.0;  ///< stop (with a checkpoint) at this simulated time [s]; 0 = run to t_end
  /// Replace the results of another configuration in out_dir (without it such a run is refused).
  bool force = false;
  /// A settled.ckpt to start from (it must hold the same specimen); empty = out_dir's or settle.
  std::filesystem::path specimen;
  std::FILE* progress = stderr;  ///< where progress lines go; nullptr = nowhere
  /// Raised (e.g. by a SIGINT/SIGTERM handler) to stop after the current step with a checkpoint
  /// that --resume continues from; nullptr = never.
  const volatile std::sig_atomic_t* interrupt = nullptr;
  bool check_only =
      false;  ///< validate everything (config, mesh, scene) and return without writing
  /// Called from the stepping thread at the progress lines' cadence (at most once per
  /// output.progress_interval of wall time) and once when a part is done; empty = never.
  std::function<void(const RunProgress&)> on_progress;
};

/// Calls PlateLoadRunOptions::on_progress for one part of a run (settling or a scenario), steps
/// first_step..last_step, checking the clock every 64 steps.
class ProgressNotifier {
 public:
  /// interval: output.progress_interval [s]; dt the time step [s].
  ProgressNotifier(const PlateLoadRunOptions& opt, double interval, std::string label,
                   long first_step, long last_step, double dt);
  /// After each step: `step` the world's step count, t its time [s].
  void onStep(long step, double t) {
    if (!m_fn || (++m_calls & 63) != 0) return;
    notify(step, t, false);
  }
  /// Once at the end of the part (completed).
  void finish(long step, double t) {
    if (m_fn) notify(step, t, true);
  }

 private:
  void notify(long step, double t, bool done);
  const std::function<void(const RunProgress&)>& m_fn;
  double m_interval;
  std::string m_label;
  long m_first, m_last;
  double m_dt;
  long m_calls = 0;
  std::chrono::steady_clock::time_point m_t0, m_last_call;
};

/// Settles (or reuses a settled.ckpt of the same specimen: out_dir's or opt.specimen), runs each
/// scenario from the same settled state, writes every output and the ParaView series. Throws
/// InputError / IoError before anything is written for bad input, a time step above the critical
/// one (timeStepProblems), an opt.specimen of another specimen, or an out_dir holding the results
/// of another configuration (unless opt.force); std::runtime_error for an unhealthy step.
PlateLoadRunInfo runPlateLoad(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt);

/// The time step checked before a run (cfg valid): the dt used (time.dt, or time.dt_fraction x
/// the Rayleigh step) must not exceed the Rayleigh time step of particles.r_min, nor the critical
/// step the health check's Gershgorin estimate gives for one contact of an r_min particle with a
/// particle, a tile, the plate or a wall at the overlap limit (WorldSettings::max_overlap_fraction
/// of r_min), nor, when `foundation` (a viscoelastic scenario runs), that of a tile on its Burgers
/// support. One problem per limit exceeded, with the value, the limit and the recommended dt.
std::vector<std::string> timeStepProblems(const PlateLoadConfig& cfg, bool foundation);

/// The settled specimen's key: configFingerprint() with every [loading], [foundation] and
/// [output] key at its default, so that a run changing only those reuses a settled.ckpt. With
/// particles.packing set, importedSpecimenFingerprint of the file's spheres (read here; IoError
/// or InputError if it cannot be).
std::string specimenFingerprint(const PlateLoadConfig& cfg);

/// Coefficient of variation (std / mean) of the tile forces whose centres lie under the plate.
double footprintForceCv(const std::vector<double>& fz, const std::vector<Vec3>& centres,
                        const Vec3& plate_centre, double plate_radius);

}  // namespace subgrade::scenarios
