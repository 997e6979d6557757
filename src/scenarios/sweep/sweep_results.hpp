#pragma once
/// The results of a sweep folder DIR: the state of each row's run, its outputs read from
/// summary.json and ev.json, and the merged files DIR/sweep.csv and DIR/ensemble.csv (their
/// columns: docs/parameter-studies.md).
#include <array>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/sweep/sweep_table.hpp"

namespace subgrade::scenarios::sweep {

/// The scenarios every row runs, in the column order of sweep.csv.
inline constexpr const char* kScenarioNames[] = {"fixed", "viscoelastic"};
/// The outputs of one scenario, as the suffix of its sweep.csv columns ("fixed.ev1_Pa").
inline constexpr const char* kOutputNames[] = {
    "settlement_F_max_m", "settlement_end_m", "creep_hold_m", "balance_rel", "tile_force_cv",
    "ev1_Pa", "ev2_Pa", "ev2_ev1",
    // since the end of the seating hold (loading.seating_stress; equal to settlement_F_max_m
    // without one), and the specimen's porosity as deposited
    "settlement_F_max_seated_m", "porosity"};
inline constexpr size_t kOutputsPerScenario = std::size(kOutputNames);
/// Every output column of sweep.csv: scenario-major [-].
inline constexpr size_t kOutputCount = std::size(kScenarioNames) * kOutputsPerScenario;

/// The file the per-row task writes into the row's folder once its run ended: "exit_code N" and
/// "wall_s S", one per line [-].
inline constexpr const char* kTaskStatusFile = "sweep_task.txt";
/// A row's stdout and stderr [-].
inline constexpr const char* kRowLog = "log.txt";

/// Where a row stands.
enum class RowStatus { Ok, Failed, Missing };
/// "ok", "failed", "missing".
const char* rowStatusName(RowStatus s);

/// The folder of a row's run: DIR/runs/<name>.
std::filesystem::path rowFolder(const std::filesystem::path& dir, const SweepRow& row);
/// The shared specimen folder of a row: DIR/specimens/<fp16>.
std::filesystem::path specimenFolder(const std::filesystem::path& dir, const SweepRow& row);

/// Whether a row's run is finished: both scenarios' summary.json exist and the folder's
/// config.toml holds the trajectory of `cfg` (the row's configuration as the run resolved it).
bool rowFinished(const std::filesystem::path& folder, const PlateLoadConfig& cfg);

/// What a row's task recorded (kTaskStatusFile), if it ended.
struct TaskStatus {
  int exit_code = 0;                                         ///< plate-load's status [-]
  double wall_s = std::numeric_limits<double>::quiet_NaN();  ///< its wall time [s]
};
/// Reads kTaskStatusFile of a row folder; nullopt when absent or unreadable.
std::optional<TaskStatus> readTaskStatus(const std::filesystem::path& folder);
/// Writes kTaskStatusFile atomically.
void writeTaskStatus(const std::filesystem::path& folder, const TaskStatus& s);
/// The last non-empty line of a row's log, or empty.
std::string lastLogLine(const std::filesystem::path& folder);

/// One row of sweep.csv.
struct RowResult {
  RowStatus status = RowStatus::Missing;  ///< ok: finished; failed: its task ended non-zero
  std::optional<int> exit_code;           ///< the task's status, when it ended
  /// kOutputCount outputs, scenario-major; NaN where the value does not exist.
  std::array<double, kOutputCount> outputs{};
  double wall_s = std::numeric_limits<double>::quiet_NaN();  ///< wall time of the run [s]
};

/// Reads a row's result from its folder; `cfg` as for rowFinished.
RowResult readRowResult(const std::filesystem::path& folder, const PlateLoadConfig& cfg);

/// The name of output column i ("viscoelastic.creep_hold_m").
std::string outputColumn(size_t i);

/// sweep.csv's text (the contract of docs/parameter-studies.md): comment lines, header, one
/// line per row in table order. `results` has one entry per table row.
std::string sweepCsv(const SweepTable& t, const std::vector<RowResult>& results);
/// ensemble.csv's text: per ensemble group (ensembleGroups) with at least one row ok, one line
/// per output with its mean, sd, min and max over the group's ok rows.
std::string ensembleCsv(const SweepTable& t, const std::vector<RowResult>& results);

/// A double as sweep.csv writes it: the shortest text that reads back to the same value; empty
/// for NaN.
std::string csvNumber(double v);

}  // namespace subgrade::scenarios::sweep
