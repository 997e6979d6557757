// The deposition's rest criterion: sampling the layer, the check schedule, the log and the end.
#include "scenarios/plate_load/deposition_rest.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/error.hpp"
#include "io/output_file.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "scenarios/plate_load/stepper.hpp"

namespace subgrade::scenarios {

RestSample sampleRest(const PlateLoadSimulation& sim) {
  SUBGRADE_ASSERT(!sim.hasPlate(), "the rest criterion samples the deposition, before the plate");
  const world::DemWorld& w = sim.world();
  const int n = sim.particleCount();
  const BodyId first = w.bodyCount() - n;  // the particles are the last bodies until the plate
  RestSample s;
  s.t = w.forceTime();
  const double g = w.gravity().norm();
  double mgr = 0.0, net_sum = 0.0, net_max = 0.0, top = 0.0;
  for (int k = 0; k < n; ++k) {
    const BodyId i = first + k;
    const double m = w.mass(i), r = w.radius(i);
    s.kinetic_translational += 0.5 * m * w.velocityAtForces(i).squaredNorm();
    // A solid sphere; the angular velocity is the half-step one (what kineticEnergy() uses).
    s.kinetic_rotational += 0.5 * 0.4 * m * r * r * w.angularVelocity(i).squaredNorm();
    mgr += m * g * r;
    const double f = w.force(i).norm();
    net_sum += f;
    net_max = std::max(net_max, f);
    top = std::max(top, w.positionAtForces(i).z() + r);
  }
  s.kinetic_ratio = mgr > 0.0 ? (s.kinetic_translational + s.kinetic_rotational) / mgr : 0.0;
  const double contact = w.contactForceMagnitudeSum();
  const int n_contacts = w.activeContactCount();
  // As TimeSeriesRow::unbalanced_force; no contact at all (the cloud in the air) is no balance.
  const double mean_contact = n_contacts > 0 ? contact / n_contacts : 0.0;
  s.unbalanced_mean = mean_contact > 0.0 ? (net_sum / n) / mean_contact : kInf;
  s.unbalanced_max = mean_contact > 0.0 ? net_max / mean_contact : kInf;
  s.layer_top = top;
  const LayerInfo layer = sim.measureLayer();
  s.thickness = layer.thickness;
  s.porosity = layer.porosity;
  s.coordination = layer.coordination;
  return s;
}

bool atRest(const PlateLoadConfig& cfg, const RestSample& s) {
  return s.kinetic_ratio < cfg.rest_kinetic_energy && s.unbalanced_mean < cfg.rest_unbalanced_force;
}

long RestSchedule::nextAfter(long n) const {
  const long from = std::max(first, n + 1);
  const long k = (from + every - 1) / every * every;  // the first multiple of `every` >= from
  return std::min(k, last);
}

RestSchedule restSchedule(const PlateLoadConfig& cfg, double dt) {
  RestSchedule s;
  s.every = std::max(1L, stepIndex(cfg.rest_check_interval, dt));
  s.first = std::max(1L, stepIndex(cfg.rest_min_time, dt));
  s.last = stepIndex(cfg.t_plate, dt);
  return s;
}

std::string DepositionEnd::reason(const PlateLoadConfig& cfg) const {
  char buf[256];
  if (at_rest)
    std::snprintf(buf, sizeof buf,
                  "at rest at t = %.4f s (kinetic energy / sum(m g r) %.3g < %.3g, unbalanced "
                  "force %.3g < %.3g)",
                  end_time, last.kinetic_ratio, cfg.rest_kinetic_energy, last.unbalanced_mean,
                  cfg.rest_unbalanced_force);
  else
    std::snprintf(buf, sizeof buf, "t_plate = %.4f s reached before the layer came to rest",
                  end_time);
  return buf;
}

namespace {

// The log's columns: name in the checkpoint (deposition_NAME) and deposition.csv's header.
using Field = double RestSample::*;
constexpr std::array<std::pair<const char*, Field>, 10> kColumns = {{
    {"t_s", &RestSample::t},
    {"kinetic_translational_J", &RestSample::kinetic_translational},
    {"kinetic_rotational_J", &RestSample::kinetic_rotational},
    {"kinetic_over_mgr_1", &RestSample::kinetic_ratio},
    {"unbalanced_mean_1", &RestSample::unbalanced_mean},
    {"unbalanced_max_1", &RestSample::unbalanced_max},
    {"layer_top_m", &RestSample::layer_top},
    {"thickness_m", &RestSample::thickness},
    {"porosity_1", &RestSample::porosity},
    {"coordination_1", &RestSample::coordination},
}};

}  // namespace

void addDepositionScalars(io::Checkpoint& c, const RestLog& log, const DepositionEnd* end) {
  for (const auto& [name, field] : kColumns) {
    std::vector<double> col;
    col.reserve(log.size());
    for (const RestSample& s : log) col.push_back(s.*field);
    c.arrays.emplace_back(std::string("deposition_") + name, std::move(col));
  }
  if (!end) return;
  c.scalars.emplace_back("deposition_at_rest", end->at_rest ? 1.0 : 0.0);
  c.scalars.emplace_back("deposition_end_step", static_cast<double>(end->end_step));
  c.scalars.emplace_back("deposition_plate_step", static_cast<double>(end->plate_step));
  c.scalars.emplace_back("deposition_end_time", end->end_time);
}

RestLog restLogOf(const io::Checkpoint& c) {
  RestLog log;
  for (const auto& [name, field] : kColumns) {
    const std::vector<double>* col = io::findArray(c, std::string("deposition_") + name);
    if (!col) return {};
    if (log.empty()) log.resize(col->size());
    if (col->size() != log.size()) return {};
    for (std::size_t k = 0; k < col->size(); ++k) log[k].*field = (*col)[k];
  }
  return log;
}

std::optional<DepositionEnd> depositionEndOf(const io::Checkpoint& c) {
  const auto at = io::findScalar(c, "deposition_at_rest"),
             end = io::findScalar(c, "deposition_end_step"),
             plate = io::findScalar(c, "deposition_plate_step"),
             time = io::findScalar(c, "deposition_end_time");
  if (!at || !end || !plate || !time) return std::nullopt;
  DepositionEnd d;
  d.rest_mode = true;
  d.at_rest = *at != 0.0;
  d.end_step = std::lround(*end);
  d.plate_step = std::lround(*plate);
  d.end_time = *time;
  const RestLog log = restLogOf(c);
  if (!log.empty()) d.last = log.back();
  return d;
}

void writeRestLog(const std::filesystem::path& file, const PlateLoadConfig& cfg,
                  const RestLog& log) {
  io::OutputFile f(file);
  for (std::size_t k = 0; k < kColumns.size(); ++k)
    f.printf("%s%s", k ? "," : "", kColumns[k].first);
  f.printf(",at_rest\n");
  for (const RestSample& s : log) {
    for (std::size_t k = 0; k < kColumns.size(); ++k)
      f.printf("%s%.17g", k ? "," : "", s.*kColumns[k].second);
    f.printf(",%d\n", atRest(cfg, s) ? 1 : 0);
  }
  f.commit();
}

}  // namespace subgrade::scenarios
