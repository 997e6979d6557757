#pragma once
/// plate-load's parameter studies: `plate-load sweep TABLE` (runs a table through GNU parallel or
/// writes a Slurm array script), `plate-load sweep-task DIR ROW` (one row: its shared specimen,
/// then its run; the command both engines execute) and `plate-load collect DIR` (sweep.csv,
/// ensemble.csv). docs/parameter-studies.md describes them.
#include <optional>

namespace subgrade::apps {

/// Runs the subcommand named by argv[1] when it is sweep, sweep-task or collect and returns its
/// exit status (apps/exit_codes.hpp); nullopt for any other command line.
std::optional<int> sweepCommand(int argc, char** argv);

}  // namespace subgrade::apps
