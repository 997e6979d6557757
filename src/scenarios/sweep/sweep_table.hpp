#pragma once
/// A sweep table: one plate-load run per row, the columns being configuration keys (any key
/// `--set` accepts) plus an optional `description` and a `preset` or `config` column. Parsed and
/// validated in full before anything runs: every problem of the table at once, one line each.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios::sweep {

/// The preset used by a row without a `preset` or `config` column (plate-load's default) [-].
inline constexpr const char* kDefaultPreset = "quick";
/// A value that leaves its key at the preset's value (and a description at the hashed name) [-].
inline constexpr const char* kUnsetValue = "-";
/// A name no row may take: DIR/runs/logs/ holds the Slurm array's per-task logs [-].
inline constexpr const char* kReservedName = "logs";

/// One row of the table: one plate-load run.
struct SweepRow {
  int row = 0;                         ///< 1-based row number among the table's rows [-]
  int line = 0;                        ///< line of the table file it came from [-]
  std::string name;                    ///< its folder under DIR/runs/: description or "r" + 8 hex
  std::vector<std::string> values;     ///< the values as given, one per column
  std::string preset;                  ///< the preset name (empty when a config file is given)
  std::filesystem::path config;        ///< the TOML file of a `config` column (else empty)
  std::vector<std::string> overrides;  ///< "key=value" of every key column with a value
  PlateLoadConfig cfg;                 ///< the row's configuration, validated
  std::string specimen_fp;  ///< specimenFingerprint(cfg): rows sharing it share one specimen
};

/// The whole table, validated.
struct SweepTable {
  std::vector<std::string> columns;  ///< the header, in order
  int description_column = -1;       ///< index of `description`, or -1
  int preset_column = -1;            ///< index of `preset`, or -1
  int config_column = -1;            ///< index of `config`, or -1
  std::vector<SweepRow> rows;        ///< in table order

  /// Whether column i is a configuration key (not description, preset or config).
  bool isKeyColumn(int i) const;
  /// The configuration keys of the header, in order.
  std::vector<std::string> keys() const;
  /// The row whose 1-based number is `row`, or nullptr.
  const SweepRow* findRow(int row) const;
};

/// Where a preset's TOML file is, or an empty path for a preset that does not exist.
using PresetResolver = std::function<std::filesystem::path(const std::string& name)>;

/// Parses a table's text. `source` names it in messages ("sweeps/a.table"). Lines that are blank
/// or start with '#' are skipped; the first other line is the header. A header with a ',' makes
/// a CSV table (fields trimmed), otherwise fields are separated by whitespace. A `config` path is
/// read as `--config` reads it (relative to the working directory). Throws InputError listing
/// every problem, one line each: no header or no rows, an unknown or repeated column, both
/// `preset` and `config`, a row with another number of values than columns, a value with ',' or
/// a quote, an unknown preset, an unreadable config file, a value the key refuses (applyOverride,
/// validate, timeStepProblems), a name that is not a folder name, a repeated name.
SweepTable parseSweepTable(const std::string& text, const std::string& source,
                           const PresetResolver& presets);

/// Reads and parses a table file; an unreadable file is one InputError line naming it.
SweepTable readSweepTable(const std::filesystem::path& file, const PresetResolver& presets);

/// The hashed name of a row without a description: "r" + the first 8 hex digits of FNV-1a 64
/// over "column=value\n" of every other column in header order [-].
std::string hashedRowName(const std::vector<std::string>& columns,
                          const std::vector<std::string>& values, int description_column);

/// Whether `name` may be a row's folder: 1..100 characters of [A-Za-z0-9._+-], starting with a
/// letter or digit, and not kReservedName.
bool isValidRowName(const std::string& name);

/// The command-line arguments of the row's configuration for plate-load: --preset P or
/// --config FILE, then --set key=value for each override.
std::vector<std::string> plateLoadArguments(const SweepRow& row);

}  // namespace subgrade::scenarios::sweep
