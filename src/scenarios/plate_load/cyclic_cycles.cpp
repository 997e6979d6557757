// Cycle detection on a cyclic run's time series, cycles.csv and the summary block.
#include "scenarios/plate_load/cyclic_cycles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/output_file.hpp"
#include "io/result_schema.hpp"

namespace subgrade::scenarios {

namespace {
constexpr double kEdge = 1e-9;  // [s] sample times at a cycle boundary belong to the later cycle
}

std::vector<CycleRow> detectCycles(std::span<const TimeSeriesRow> rows, const CyclicSchedule& s,
                                   double t_ref, double plate_radius, double sample_interval) {
  std::vector<CycleRow> out;
  const long n = s.cycles();
  std::size_t i = 0;
  // The end of seating: the last row before the first cycle.
  double s_seat = 0.0;
  const TimeSeriesRow* prev = nullptr;
  while (i < rows.size() && rows[i].t < t_ref + s.cycleStart(0) - kEdge) {
    prev = &rows[i];
    s_seat = rows[i].plate_settlement;
    ++i;
  }
  for (long k = 0; k < n && i < rows.size(); ++k) {
    const double t0 = t_ref + s.cycleStart(k), t1 = t_ref + s.cycleStart(k + 1);
    const std::size_t first = i;
    while (i < rows.size() && rows[i].t < t1 - kEdge) ++i;
    if (i == first) break;
    const TimeSeriesRow& last = rows[i - 1];
    if (last.t < t1 - 1.01 * sample_interval - kEdge) break;  // the series ends inside the cycle
    CycleRow c;
    c.cycle = k + 1;
    c.t_start = t0;
    c.t_end = t1;
    c.stress_peak = s.peakOf(k);
    c.settlement_peak = -std::numeric_limits<double>::infinity();
    double energy = 0.0;
    for (std::size_t j = first; j < i; ++j) {
      c.settlement_peak = std::max(c.settlement_peak, rows[j].plate_settlement);
      const TimeSeriesRow* a = j == first ? prev : &rows[j - 1];
      if (a) energy += 0.5 * (a->F + rows[j].F) * (rows[j].plate_settlement - a->plate_settlement);
    }
    c.settlement_min = last.plate_settlement;
    c.settlement_permanent = last.plate_settlement - s_seat;
    c.settlement_resilient = c.settlement_peak - c.settlement_min;
    c.resilient_modulus =
        c.settlement_resilient > 0.0
            ? 1.5 * plate_radius * (c.stress_peak - s.seating) / c.settlement_resilient
            : std::numeric_limits<double>::quiet_NaN();
    c.energy = energy;
    // The series' tile displacements are negative down.
    c.tiles_settlement_mean = 0.0 - last.tiles_mean_uz;  // 0.0 - x: no "-0" for x = 0
    c.tiles_settlement_max = 0.0 - last.tiles_max_uz;
    out.push_back(c);
    prev = &last;
  }
  return out;
}

std::vector<CycleRow> runCycles(const PlateLoadConfig& c, std::span<const TimeSeriesRow> rows) {
  return detectCycles(rows, cyclicSchedule(c), c.t_ref, 0.5 * c.plate_diameter,
                      effectiveSampleInterval(c));
}

void writeCyclesCsv(const std::filesystem::path& dir, const std::vector<CycleRow>& cycles) {
  io::OutputFile f(dir / io::CyclesCsv::file);
  f.printf("%s\n", io::csvHeader(io::CyclesCsv::columns).c_str());
  for (const auto& c : cycles)
    f.printf("%ld,%.6f,%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", c.cycle, c.t_start,
             c.t_end, c.stress_peak, c.settlement_peak, c.settlement_min, c.settlement_permanent,
             c.settlement_resilient, c.resilient_modulus, c.energy, c.tiles_settlement_mean,
             c.tiles_settlement_max);
  f.commit();
}

std::string cyclicSummaryJson(const PlateLoadConfig& c, const std::vector<CycleRow>& cycles) {
  const CyclicSchedule s = cyclicSchedule(c);
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& st : s.stages) stages.push_back({{"peak_Pa", st.peak}, {"cycles", st.count}});
  nlohmann::json perm = nlohmann::json::object();
  for (const long n : {1L, 10L, 100L, 1000L, 10000L})
    if (static_cast<long>(cycles.size()) >= n)
      perm[std::to_string(n)] = cycles[static_cast<std::size_t>(n - 1)].settlement_permanent;
  // JSON has no NaN: a missing modulus is null.
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json j = {{"seating_stress_Pa", s.seating},
                      {"seating_time_s", s.seating_time},
                      {"pulse_s", s.pulse},
                      {"rest_s", s.rest},
                      {"stages", stages},
                      {"sample_interval_s", effectiveSampleInterval(c)},
                      {"cycles_scheduled", s.cycles()},
                      {"cycles_run", cycles.size()},
                      {"permanent_settlement_after_m", perm}};
  if (!cycles.empty()) {
    const CycleRow& l = cycles.back();
    j["last_cycle"] = {{"cycle", l.cycle},
                       {"settlement_permanent_m", l.settlement_permanent},
                       {"settlement_resilient_m", l.settlement_resilient},
                       {"resilient_modulus_Pa", num(l.resilient_modulus)},
                       {"energy_J", l.energy}};
  }
  return j.dump();
}

}  // namespace subgrade::scenarios
