#pragma once
/// Figures of a parameter sweep (the folder `plate-load sweep` writes, with sweep.csv from
/// `plate-load collect`): the load-settlement ensembles of the seeds of one recipe, with their
/// spread, and the main outputs against the swept keys. Reads result files only.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "render/canvas.hpp"
#include "render/image.hpp"

namespace subgrade::render {

/// The two plate-load scenarios, in the column order of sweep.csv.
inline constexpr std::array<const char*, 2> kSweepScenarios = {"fixed", "viscoelastic"};

/// The outputs of sweep.csv the figures draw, per scenario.
enum class SweepOutput { SettlementFMax, SettlementEnd, Ev2 };
inline constexpr std::array<SweepOutput, 3> kSweepOutputs = {
    SweepOutput::SettlementFMax, SweepOutput::SettlementEnd, SweepOutput::Ev2};

/// The column of `out` for `scenario` in sweep.csv, e.g. "fixed.settlement_F_max_m".
std::string sweepOutputColumn(const std::string& scenario, SweepOutput out);

/// The key of sweep.csv whose values tell the runs of one ensemble apart.
inline const std::string kSeedKey = "particles.seed";

/// One row of sweep.csv.
struct SweepRun {
  int row = 0;                      ///< 1-based row of the sweep table [-]
  std::string name;                 ///< the run's name
  std::string folder;               ///< its result folder, relative to the sweep folder
  std::string status;               ///< "ok", "failed" or "missing"
  std::vector<std::string> values;  ///< the values of SweepTable::keys, as given
  /// outputs[scenario][output] as in kSweepScenarios x kSweepOutputs, NaN where empty [m] or [Pa]
  std::array<std::array<double, 3>, 2> outputs{};
};

/// sweep.csv of a sweep folder.
struct SweepTable {
  std::filesystem::path dir;                 ///< the sweep folder
  std::vector<std::string> keys;             ///< swept key columns (with preset/config), file order
  std::map<std::string, std::string> units;  ///< unit of a key from the '# units:' line, e.g. "N/m"
  std::vector<SweepRun> runs;                ///< the rows in file order
  /// Index of `key` in keys, or -1.
  int keyIndex(const std::string& key) const;
};

/// Reads dir/sweep.csv; throws InputError naming the file and every problem (missing file or
/// column, a row with another field count, an unknown status, a number that is not one).
SweepTable readSweepTable(const std::filesystem::path& dir);

/// The runs with status ok grouped by the values of every key but particles.seed, groups in the
/// order of their first run; each group lists indices into table.runs.
std::vector<std::vector<std::size_t>> sweepEnsembles(const SweepTable& table);

/// A load-settlement curve during the ramp: loads increasing to F_max.
struct RampCurve {
  std::vector<double> F;  ///< plate load [N], non-decreasing
  std::vector<double> s;  ///< plate settlement, positive down [m]
};

/// The rows of timeseries.csv (t, F, plate_settlement) up to the first that reaches its largest
/// load F_max; adds problems (missing file, bad field, no positive load) to `problems`.
RampCurve readRampCurve(const std::filesystem::path& timeseries_csv, Problems& problems);

/// Settlement [m] at load `F` [N] on the curve: linear between the rows either side of the first
/// row reaching F, the first row's settlement below it, NaN above the curve's F_max.
double settlementAtLoad(const RampCurve& c, double F);

/// Mean, sample standard deviation (n - 1; 0 for one value), min and max of the finite values.
struct SpreadStats {
  int n = 0;          ///< finite values [-]
  double mean = 0.0;  ///< same unit as the values
  double sd = 0.0;    ///< sample standard deviation
  double min = 0.0;   ///< smallest value
  double max = 0.0;   ///< largest value
};
/// The statistics of the finite entries of v (n = 0 when there is none).
SpreadStats spreadStats(const std::vector<double>& v);

/// The curves of one scenario over the seeds of one ensemble, on a common load grid.
struct EnsembleBand {
  std::string scenario;        ///< "fixed" or "viscoelastic"
  int runs = 0;                ///< curves averaged [-]
  std::vector<double> F;       ///< load grid, 0 to the smallest F_max of the curves [N]
  std::vector<SpreadStats> s;  ///< settlement over the runs at each load [m]
  SpreadStats at_F_max;        ///< settlement at F_max over the runs, from sweep.csv [m]
};
/// The band of `curves` on `points` loads from 0 to their smallest F_max; at_F_max from
/// `at_f_max` [m] (sweep.csv), or the curves' last grid point where sweep.csv has no value.
EnsembleBand ensembleBand(const std::string& scenario, const std::vector<RampCurve>& curves,
                          const std::vector<double>& at_f_max, int points = 50);

/// One ensemble for the load-settlement figure: a title and the bands of the scenarios that ran.
struct EnsemblePanel {
  std::string title;                ///< e.g. "foundation.k1 = 1e7" or "3 seeds"
  std::vector<EnsembleBand> bands;  ///< one per scenario present
};

/// A figure made of panels and where each panel's data area is.
struct PanelFigure {
  Image image;             ///< the figure
  std::vector<Axes> axes;  ///< per panel: its frame [px] and data range (settlement [mm] grows
                           ///< downward in the ensemble figure: y0 > y1)
};

/// Colour of a scenario's shaded +-1 sd band as it shows over white.
Rgb ensembleBandColor(const std::string& scenario);

/// The load-settlement ensembles, one panel per entry (1 to 4): per scenario the mean curve, a
/// +-1 sd band, thin min and max curves, plate load [kN] on x, settlement [mm] downward, a legend
/// with N and the settlement at F_max as mean +- sd (CV); all panels on the same axes. 1700 x 1250
/// px for one panel, 2400 x 1055 px for two, 2400 x 2000 px for three or four.
PanelFigure renderEnsembleLoadSettlement(const std::vector<EnsemblePanel>& panels,
                                         const std::string& subtitle);

/// The outputs of sweep.csv (settlement at F_max and at the end [mm], Ev2 [MN/m^2] when present)
/// against each swept key but the seed (panels outputs x keys, at most 6), a point per run and
/// mean +- sd bars per ensemble; with the seed the only swept key, against the seed with mean and
/// +-sd lines. Axes are in panel order, row by row (outputs down, keys across).
PanelFigure renderSweepOutputs(const SweepTable& table);

/// What the sweep figures are drawn from: sweep.csv and the ensembles' ramps.
struct SweepFigureInputs {
  std::filesystem::path dir;          ///< the sweep folder
  SweepTable table;                   ///< dir/sweep.csv
  std::vector<EnsemblePanel> panels;  ///< the first (up to 4) ensembles
  std::string subtitle;               ///< folder, ensembles, runs left out
};

/// Reads dir/sweep.csv and the ramps of dir/<folder>/{fixed,viscoelastic}/timeseries.csv of the
/// ok runs of the first 4 ensembles; throws InputError naming every problem (a missing or
/// malformed file, no ok run).
SweepFigureInputs readSweepFigureInputs(const std::filesystem::path& dir);

/// Reads dir/sweep.csv and the ramps of dir/<folder>/{fixed,viscoelastic}/timeseries.csv of its ok
/// runs, then writes dir/ensemble_load_settlement.png and dir/sweep.png, each atomically (a
/// temporary name renamed). Throws InputError (nothing written) for a missing or malformed
/// sweep.csv or time series, or when no run is ok; IoError when a PNG cannot be written.
void drawSweepFigures(const std::filesystem::path& dir);

}  // namespace subgrade::render
