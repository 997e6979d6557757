#pragma once
/// One scenario of a plate-load run (fixed or viscoelastic) from the settled specimen: resume from
/// its checkpoint, step the loading with samples, frames and checkpoints, write its results.
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "io/checkpoint.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/frame_series.hpp"
#include "scenarios/plate_load/metrics.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "scenarios/plate_load/run.hpp"

namespace subgrade::scenarios {

/// What the scenarios of a run share; read only while they run (side by side, on two threads).
struct ScenarioShared {
  const PlateLoadConfig& cfg;      ///< the run's configuration (its threads: the whole run's)
  const TriangleMesh& mesh;        ///< the plate mesh
  const PlateLoadRunOptions& opt;  ///< out_dir, resume, stop_at, progress, interrupt
  const io::Checkpoint& settled;   ///< the settled specimen every scenario starts from
  const std::string& fp;           ///< trajectoryFingerprint: the key of the scenario checkpoints
  const std::string& specimen_fp;  ///< specimenFingerprint, for summary.json
  const PlateLoadRunInfo&
      info;  ///< the settling's figures (layer, time steps, wall times, specimen)
  const std::atomic<bool>* abort;  ///< raised when a scenario running beside this one failed
};

/// What one scenario hands back to the run info.
struct ScenarioOutcome {
  PlateLoadRunInfo::Scenario si;     ///< what it did
  bool recorded = false;             ///< si belongs in info.scenarios
  bool interrupted = false;          ///< stopped by a signal or by the other scenario's failure
  double interrupted_at = 0.0;       ///< simulated time of the checkpoint then written [s]
  std::filesystem::path checkpoint;  ///< that checkpoint
};

/// One scenario: built at t_ref from the settled specimen, in out_dir/NAME. Call resume(), then
/// run(), then write() if run() returned true.
class ScenarioRun {
 public:
  /// Makes out_dir/NAME and builds the scene on `threads` threads, at t_ref of scenario s.
  ScenarioRun(const ScenarioShared& shared, PlateScenario s, int threads);
  // The simulation's load callback refers to it: it must stay where it was built.
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  /// With --resume, continues from this scenario's checkpoint when one matches and its saved rows
  /// reach it; otherwise starts at t_ref and clears the series of an earlier run.
  void resume();
  /// Steps the loading to its end or --stop-at, or until interrupted: then writes a checkpoint
  /// and returns false. Returns true when the loading completed.
  bool run();
  /// After a completed run: timeseries.csv, the final state, the DIN results, summary.json; then
  /// removes the checkpoint.
  void write();

  /// What it did so far.
  const ScenarioOutcome& outcome() const { return m_outcome; }

 private:
  void onStep();
  void writeCheckpoint();
  std::string summary(const ScenarioMetrics& m) const;

  ScenarioShared m_shared;
  PlateScenario m_scenario;
  int m_threads;
  std::string m_name;
  std::filesystem::path m_dir;
  PlateLoadSimulation m_sim;
  std::vector<TimeSeriesRow> m_rows;
  std::filesystem::path m_ck_file, m_ck_rows;
  double m_dt = 0.0;
  long m_ref_step = 0, m_every_sample = 1, m_every_ckpt = 0, m_end_step = 0, m_stop_step = 0;
  std::optional<FrameSeries> m_series;
  ScenarioOutcome m_outcome;
};

}  // namespace subgrade::scenarios
