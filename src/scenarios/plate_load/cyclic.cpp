// The cyclic protocol's schedule: parsing and checking the loading.cyclic_* keys, the load as a
// function of time.
#include "scenarios/plate_load/cyclic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/error.hpp"
#include "scenarios/plate_load/config_keys.hpp"

namespace subgrade::scenarios {

namespace {

constexpr long kMaxCycles = 10'000'000;

// The stage counts as integers; nullopt if any is not a whole number in the int range.
std::optional<std::vector<int>> wholeCounts(const std::vector<double>& v) {
  std::vector<int> out;
  for (const double x : v) {
    if (!(std::floor(x) == x && std::abs(x) <= 2.0e9)) return std::nullopt;
    out.push_back(static_cast<int>(x));
  }
  return out;
}

std::string problem(const std::string& key, const std::string& value, const std::string& allowed) {
  return key + " " + detail::unitOf(key) + " = " + value + " is invalid: allowed " + allowed;
}
std::string quoted(const std::vector<double>& v) { return detail::tomlArray(v); }

}  // namespace

long CyclicSchedule::cycles() const {
  long n = 0;
  for (const auto& s : stages) n += s.count;
  return n;
}

double CyclicSchedule::peakOf(long k) const {
  for (const auto& s : stages) {
    if (k < s.count) return s.peak;
    k -= s.count;
  }
  return seating;
}

double CyclicSchedule::stressAt(double tau) const {
  if (!(tau >= 0.0)) return 0.0;
  if (tau < 0.5 * seating_time) return seating * tau / (0.5 * seating_time);
  if (tau < seating_time) return seating;
  const double P = period();
  const double u = tau - seating_time;
  const auto k = static_cast<long>(std::floor(u / P));
  if (k >= cycles()) return seating;
  const double phase = u - static_cast<double>(k) * P;
  if (!(phase < pulse)) return seating;
  const double s = std::sin(std::numbers::pi * phase / pulse);
  return seating + (peakOf(k) - seating) * s * s;
}

CyclicSchedule cyclicSchedule(const PlateLoadConfig& c) {
  CyclicSchedule s;
  s.seating = c.cyclic_seating_stress;
  s.seating_time = c.cyclic_seating_time;
  s.pulse = c.cyclic_pulse;
  s.rest = c.cyclic_rest;
  const std::vector<double>& peaks = c.cyclic_peaks;
  const auto counts = wholeCounts(c.cyclic_counts);
  if (counts && !peaks.empty() && peaks.size() == counts->size()) {
    for (std::size_t i = 0; i < peaks.size(); ++i) s.stages.push_back({peaks[i], (*counts)[i]});
  } else {
    s.stages.push_back({c.cyclic_peak, c.cyclic_cycles});
  }
  return s;
}

std::vector<std::string> cyclicProblems(const PlateLoadConfig& c) {
  std::vector<std::string> out;
  const auto positiveTime = [&](const std::string& key, double v) {
    if (!(v > 0.0 && std::isfinite(v))) out.push_back(problem(key, formatValue(v), "finite > 0"));
  };
  positiveTime("loading.cyclic_pulse", c.cyclic_pulse);
  positiveTime("loading.cyclic_seating_time", c.cyclic_seating_time);
  if (!(c.cyclic_rest >= 0.0 && std::isfinite(c.cyclic_rest)))
    out.push_back(problem("loading.cyclic_rest", formatValue(c.cyclic_rest), "finite >= 0"));
  const double seat = c.cyclic_seating_stress;
  const bool seat_ok = seat >= 0.0 && std::isfinite(seat);
  if (!seat_ok)
    out.push_back(problem("loading.cyclic_seating_stress", formatValue(seat), "finite >= 0"));
  const std::string above =
      seat_ok ? "finite > loading.cyclic_seating_stress = " + formatValue(seat) : "finite";
  const auto peakOk = [&](double p) { return std::isfinite(p) && (!seat_ok || p > seat); };
  const std::string count_range = "an integer in [1, " + std::to_string(kMaxCycles) + "]";
  const bool stepped = !c.cyclic_peaks.empty() || !c.cyclic_counts.empty();
  long total = 0;
  if (!stepped) {
    if (!peakOk(c.cyclic_peak))
      out.push_back(problem("loading.cyclic_peak", formatValue(c.cyclic_peak), above));
    if (c.cyclic_cycles < 1 || c.cyclic_cycles > kMaxCycles)
      out.push_back(problem("loading.cyclic_cycles", std::to_string(c.cyclic_cycles), count_range));
    return out;
  }
  const std::vector<double>& peaks = c.cyclic_peaks;
  const auto counts = wholeCounts(c.cyclic_counts);
  if (peaks.empty())
    out.push_back(problem("loading.cyclic_peaks", quoted(c.cyclic_peaks),
                          "an array of one or more numbers, with loading.cyclic_counts"));
  if (!counts || counts->empty())
    out.push_back(problem("loading.cyclic_counts", quoted(c.cyclic_counts),
                          "an array of one or more integers, with loading.cyclic_peaks"));
  if (!counts || peaks.empty() || counts->empty()) return out;
  if (peaks.size() != counts->size()) {
    out.push_back(problem("loading.cyclic_counts", quoted(c.cyclic_counts),
                          "as many counts as loading.cyclic_peaks has peaks (" +
                              std::to_string(peaks.size()) + ", not " +
                              std::to_string(counts->size()) + ")"));
    return out;
  }
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    if (!peakOk(peaks[i]))
      out.push_back(problem("loading.cyclic_peaks", quoted(c.cyclic_peaks),
                            "each " + above + " (item " + std::to_string(i + 1) + " is " +
                                formatValue(peaks[i]) + ")"));
    if ((*counts)[i] < 1)
      out.push_back(problem("loading.cyclic_counts", quoted(c.cyclic_counts),
                            "each " + count_range + " (item " + std::to_string(i + 1) + " is " +
                                std::to_string((*counts)[i]) + ")"));
    else
      total += (*counts)[i];
  }
  if (total > kMaxCycles)
    out.push_back(problem("loading.cyclic_counts", quoted(c.cyclic_counts),
                          "at most " + std::to_string(kMaxCycles) + " cycles in all"));
  return out;
}

double effectiveSampleInterval(const PlateLoadConfig& c) {
  if (!isCyclic(c) || !(c.cyclic_pulse > 0.0)) return c.sample_interval;
  return std::min(c.sample_interval, c.cyclic_pulse / 20.0);
}

}  // namespace subgrade::scenarios
