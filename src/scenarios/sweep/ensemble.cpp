// Ensemble statistics over the finite values of one output.
#include "scenarios/sweep/ensemble.hpp"

#include <algorithm>
#include <cmath>

namespace subgrade::scenarios::sweep {

EnsembleStats ensembleStats(std::span<const double> values) {
  EnsembleStats s;
  double sum = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    if (s.n == 0) s.min = s.max = v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    sum += v;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  // The deviations from the mean, not the sum of squares minus n mean^2, which cancels badly for
  // settlements of a few mm that differ in the last digits.
  double sq = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) sq += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(sq / (s.n - 1));
  return s;
}

}  // namespace subgrade::scenarios::sweep
