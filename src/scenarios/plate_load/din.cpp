// The plate load test's DIN 18134 protocol: its parameters from the config, the end of the
// loading, and the outputs of one scenario (load_settlement.csv, ev.json).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.hpp"
#include "io/output_file.hpp"
#include "io/result_schema.hpp"
#include "scenarios/plate_load/cyclic.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

namespace {
bool isDin(const PlateLoadConfig& c) { return c.protocol == LoadingProtocol::Din18134; }

std::string kPa(double sigma) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g kPa", sigma / 1e3);
  return buf;
}
std::string mm(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g mm", s * 1e3);
  return buf;
}

nlohmann::json fitJson(const din18134::BranchFit& f) {
  return {{"a0", f.a0}, {"a1", f.a1},        {"a2", f.a2}, {"sigma_max", f.sigma_max},
          {"Ev", f.Ev}, {"points", f.points}};
}
}  // namespace

din18134::Protocol dinProtocol(const PlateLoadConfig& c) {
  din18134::Protocol p;
  p.sigma_pre = c.din_preload;
  p.sigma_max = c.din_sigma_max;
  p.steps = c.din_steps;
  p.change_time = c.din_change_time;
  p.hold = c.din_hold;
  return p;
}

double plateArea(const PlateLoadConfig& c) {
  const double r = 0.5 * c.plate_diameter;
  return std::numbers::pi * r * r;
}

double loadingEndTime(const PlateLoadConfig& c) {
  if (isCyclic(c)) return c.t_ref + cyclicSchedule(c).duration();
  if (!isDin(c)) return c.t_end;
  return c.t_ref + din18134::duration(din18134::schedule(dinProtocol(c)));
}

double rampPlateLoad(const PlateLoadConfig& c, double t) {
  if (t < c.t_ref) return 0.0;
  if (c.seating_stress > 0.0) {
    // Up at the ramp's rate to the seating load, held, then on at the same rate to F_max.
    const double rate = c.F_max / c.ramp_time, tau = t - c.t_ref;
    const double F_seat = c.seating_stress * plateArea(c);
    const double t_rise = F_seat / rate;
    if (tau < t_rise) return rate * tau;
    if (tau < t_rise + c.seating_time) return F_seat;
    return std::min(c.F_max, rate * (tau - c.seating_time));
  }
  return c.F_max * std::min(1.0, (t - c.t_ref) / c.ramp_time);
}

double seatingReadTime(const PlateLoadConfig& c) {
  if (isCyclic(c)) return c.t_ref + c.cyclic_seating_time;
  if (isDin(c) || !(c.seating_stress > 0.0)) return c.t_ref;
  const double rate = c.F_max / c.ramp_time;
  return c.t_ref + c.seating_stress * plateArea(c) / rate + c.seating_time;
}

double finalPlateLoad(const PlateLoadConfig& c) {
  if (isCyclic(c)) return c.cyclic_seating_stress * plateArea(c);  // held after the last pulse
  if (!isDin(c)) return c.F_max;
  return din18134::schedule(dinProtocol(c)).back().sigma * plateArea(c);
}

double finalHoldStart(const PlateLoadConfig& c) {
  if (isCyclic(c)) {
    const CyclicSchedule s = cyclicSchedule(c);
    return c.t_ref + s.cycleStart(s.cycles() - 1) + s.pulse;  // the last rest
  }
  if (!isDin(c)) return c.t_ref + c.ramp_time + (c.seating_stress > 0.0 ? c.seating_time : 0.0);
  return c.t_ref + din18134::schedule(dinProtocol(c)).back().t_hold;
}

DinResult writeDinResults(const PlateLoadConfig& c, const std::vector<din18134::Reading>& readings,
                          const std::filesystem::path& dir) {
  DinResult res;
  res.readings = readings;
  const auto steps = din18134::schedule(dinProtocol(c));
  res.complete = readings.size() == steps.size();
  const double r = 0.5 * c.plate_diameter;
  if (res.complete) res.ev = din18134::evaluate(readings, r);
  // The layer fails when the plate sinks past the failure settlement during the first loading:
  // the rest of the schedule still runs and is written, but its Ev values describe a failed layer.
  for (size_t k = 1; k < readings.size(); ++k) {
    const auto& q = readings[k];
    if (q.cycle != 1 || q.branch != 0 || !(q.settlement > c.din_failure_settlement)) continue;
    res.failed = true;
    res.failure = "the layer failed before loading.din_sigma_max = " + kPa(c.din_sigma_max) +
                  ": settlement " + mm(q.settlement) +
                  " > loading.din_failure_settlement = " + mm(c.din_failure_settlement) +
                  " at sigma = " + kPa(q.sigma) + " (first loading, step " + std::to_string(k) +
                  " of " + std::to_string(c.din_steps) + ")";
    break;
  }
  if (!res.complete)
    res.failure = "incomplete: " + std::to_string(readings.size()) + " of " +
                  std::to_string(steps.size()) + " readings";
  // A parabola that does not rise at the branch's maximum gives no modulus (JSON null).
  for (const auto* f : {&res.ev.first, &res.ev.reload}) {
    if (!res.complete || (std::isfinite(f->Ev) && f->Ev > 0.0)) continue;
    res.failure +=
        std::string(res.failure.empty() ? "" : "; ") + (f == &res.ev.first ? "Ev1" : "Ev2") +
        " is not a positive number: the fitted settlement does not grow at the branch's sigma_max";
  }

  io::makeDirectories(dir);
  {
    io::OutputFile f(dir / io::LoadSettlementCsv::file);
    f.printf("%s\n", io::csvHeader(io::LoadSettlementCsv::columns).c_str());
    for (const auto& q : readings)
      f.printf("%d,%d,%.9g,%.9g,%.9g\n", q.cycle, q.branch, q.sigma, q.settlement, q.t);
    f.commit();
  }
  nlohmann::json j = {{"protocol", loadingProtocolName(LoadingProtocol::Din18134)},
                      {"units",
                       {{"Ev1", "Pa"},
                        {"Ev2", "Pa"},
                        {"a0", "m"},
                        {"a1", "m/Pa"},
                        {"a2", "m/Pa^2"},
                        {"sigma_max", "Pa"},
                        {"permanent_settlement", "m"}}},
                      {"plate_radius", r},
                      {"schedule",
                       {{"sigma_preload", c.din_preload},
                        {"sigma_max", c.din_sigma_max},
                        {"steps", c.din_steps},
                        {"change_time", c.din_change_time},
                        {"hold", c.din_hold},
                        {"readings", steps.size()}}},
                      {"complete", res.complete},
                      {"failed", res.failed},
                      {"failure", res.failure}};
  if (res.complete) {
    j["Ev1"] = res.ev.first.Ev;
    j["Ev2"] = res.ev.reload.Ev;
    j["Ev2_Ev1"] = res.ev.ratio;
    j["first_loading"] = fitJson(res.ev.first);
    j["reloading"] = fitJson(res.ev.reload);
    j["permanent_settlement"] = res.ev.permanent_settlement;
  }
  res.ev_json = j.dump(2);
  io::OutputFile f(dir / "ev.json");
  f.printf("%s\n", res.ev_json.c_str());
  f.commit();
  return res;
}

}  // namespace subgrade::scenarios
