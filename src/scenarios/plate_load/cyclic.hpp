#pragma once
/// loading.protocol = "cyclic": repeated haversine pulses on the plate after a seating stage, the
/// way repeated-load triaxial tests (AASHTO T 307, EN 13286-7) load a specimen. The load is a
/// pure function of time, so a checkpoint taken mid-pulse resumes bitwise.
///
/// Timeline, tau = t - t_ref: the stress rises linearly from 0 to the seating stress over
/// [0, T_s / 2] and is held to T_s (the seating stage, T_s = cyclic_seating_time); cycle k (0 from
/// the start) occupies [T_s + k P, T_s + (k + 1) P), P = pulse + rest: a haversine pulse
/// sigma_s + (sigma_peak,k - sigma_s) sin^2(pi phase / pulse) for phase < pulse, then the seating
/// stress for the rest. After the last rest the loading ends.
#include <string>
#include <vector>

#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios {

/// One stage of a stepped schedule.
struct CyclicStage {
  double peak = 0.0;  ///< peak stress of its pulses [Pa]
  int count = 0;      ///< number of pulses [-]
};

/// The parsed cyclic schedule (stresses on the plate's nominal area).
struct CyclicSchedule {
  double seating = 0.0;             ///< stress between the pulses [Pa]
  double seating_time = 0.0;        ///< seating stage before the first pulse [s]
  double pulse = 0.0;               ///< haversine pulse duration [s]
  double rest = 0.0;                ///< rest after each pulse [s]
  std::vector<CyclicStage> stages;  ///< in order; one stage unless cyclic_peaks is set

  /// Pulse plus rest [s].
  double period() const { return pulse + rest; }
  /// All pulses of all stages [-].
  long cycles() const;
  /// Start of cycle k (0-based) after t_ref [s].
  double cycleStart(long k) const { return seating_time + static_cast<double>(k) * period(); }
  /// The whole loading after t_ref: seating plus every cycle [s].
  double duration() const { return cycleStart(cycles()); }
  /// Peak stress of cycle k (0-based) [Pa].
  double peakOf(long k) const;
  /// Nominal stress under the plate at tau = t - t_ref [Pa]; 0 for tau < 0. Does not allocate.
  double stressAt(double tau) const;
};

/// The schedule of the loading.cyclic_* keys (they must be valid: cyclicProblems() empty).
CyclicSchedule cyclicSchedule(const PlateLoadConfig& c);

/// Every problem of the loading.cyclic_* keys, one line each ("key [unit] = value is invalid:
/// allowed ..."): times NaN, infinite or not > 0 (rest >= 0), seating stress < 0, a peak not above
/// the seating stress, a count < 1, lists that do not parse or differ in length, more than 1e7
/// cycles. Checked by validate() when loading.protocol = cyclic.
std::vector<std::string> cyclicProblems(const PlateLoadConfig& c);

/// The time-series interval of a cyclic run: output.sample_interval, but at most pulse / 20 so
/// that every pulse has 20 samples [s]; other protocols: output.sample_interval.
double effectiveSampleInterval(const PlateLoadConfig& c);

/// loading.protocol = cyclic.
inline bool isCyclic(const PlateLoadConfig& c) { return c.protocol == LoadingProtocol::Cyclic; }

}  // namespace subgrade::scenarios
