#pragma once
/// Ensemble statistics: the spread of one output over the runs of an ensemble (rows that differ
/// only in particles.seed).
#include <limits>
#include <span>

namespace subgrade::scenarios::sweep {

/// The configuration key whose values make an ensemble's members [-].
inline constexpr const char* kSeedKey = "particles.seed";

/// Mean, sample standard deviation, minimum and maximum of the finite values (in the values'
/// unit); NaN where undefined: all four with no value, sd with fewer than two.
struct EnsembleStats {
  int n = 0;                                               ///< finite values used [-]
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< arithmetic mean
  double sd = std::numeric_limits<double>::quiet_NaN();    ///< sample sd, divisor n - 1
  double min = std::numeric_limits<double>::quiet_NaN();   ///< smallest value
  double max = std::numeric_limits<double>::quiet_NaN();   ///< largest value
};

/// The statistics of `values`, skipping NaN (an output that does not exist for a run); two
/// passes in the given order (mean, then the squared deviations), so the result is exactly
/// reproducible.
EnsembleStats ensembleStats(std::span<const double> values);

}  // namespace subgrade::scenarios::sweep
