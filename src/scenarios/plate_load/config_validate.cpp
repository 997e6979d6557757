// Validation of the plate-load configuration: validate() (machine-independent), hostProblems()
// (this machine's memory), and the quantities derived from the configuration.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>

#include "core/error.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "scenarios/din18134.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/config_keys.hpp"
#include "scenarios/plate_load/cyclic.hpp"
#include "scenarios/plate_load/foundation_chain.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

namespace {

// Times typed in decimal (t_end = 3.78 for t_ref 2.0 + ramp_time 1.78) must pass comparisons of
// sums that round up by an ulp; 1 ns is far below any time step.
constexpr double kTimeTolerance = 1e-9;  // [s]

using detail::unitOf;

// ---------------------------------------------------------------------------------------------
// Validation helpers: every message is "key [unit] = value is invalid: allowed ...".

class Checker {
 public:
  explicit Checker(Problems& problems) : m_problems(problems) {}

  void fail(const std::string& key, const std::string& value, const std::string& allowed) {
    m_problems.add(key + " " + unitOf(key) + " = " + value + " is invalid: allowed " + allowed);
  }
  void fail(const std::string& key, double value, const std::string& allowed) {
    fail(key, formatValue(value), allowed);
  }
  // Each returns whether the value passed, so that dependent checks can be skipped.
  bool positive(const std::string& key, double v) {
    if (v > 0.0 && std::isfinite(v)) return true;  // NaN fails the comparison
    fail(key, v, "finite > 0");
    return false;
  }
  bool nonNegative(const std::string& key, double v, const std::string& note = {}) {
    if (v >= 0.0 && std::isfinite(v)) return true;
    fail(key, v, "finite >= 0" + note);
    return false;
  }
  bool finite(const std::string& key, double v) {
    if (std::isfinite(v)) return true;
    fail(key, v, "finite");
    return false;
  }
  bool openInterval(const std::string& key, double v, double lo, double hi) {
    if (v > lo && v < hi) return true;
    fail(key, v, "in (" + formatValue(lo) + ", " + formatValue(hi) + ")");
    return false;
  }
  bool intRange(const std::string& key, long long v, long long lo, long long hi) {
    if (v >= lo && v <= hi) return true;
    fail(key, std::to_string(v),
         "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return false;
  }

 private:
  Problems& m_problems;
};

// The softest soils' bedding moduli are a few MN/m^3 (loose sand, soft clay: about 5 to 20
// MN/m^3); 1e4 N/m^3 = 0.01 MN/m^3 lies hundreds of times below them, while the paper's printed
// "kb1 = 20, kb2 = 10 N/m^3" (MN/m^3 values under the wrong unit) lie below it.
constexpr double kMinBeddingModulus = 1e4;

bool bedding(Checker& ck, const std::string& key, double v, bool dashpot) {
  if (std::isnan(v)) return true;  // unset
  if (dashpot) {
    // No floor: a weak dashpot is a physical choice, whatever the paper prints for cb2.
    if (std::isfinite(v) && v != 0.0) return true;
    ck.fail(key, v, "finite > 0, negative (off) or nan (unset)");
  } else {
    if (std::isfinite(v) && v >= kMinBeddingModulus) return true;
    if (std::isfinite(v) && v > 0.0) {
      const std::string k = key.substr(key.rfind('.') + 1);
      ck.fail(key, v,
              ">= 1e4 or nan (unset): bedding moduli are in N/m^3, and the softest soils' are a "
              "few MN/m^3 = 1e6 N/m^3; the paper's printed kb1 = 20, kb2 = 10 N/m^3 are MN/m^3 "
              "(its per-tile k1 = 12500 N/m on a 0.025 m tile is 2e7 N/m^3): write " +
                  k + " = " + formatValue(v * 1e6) + " for " + formatValue(v) + " MN/m^3");
    } else {
      ck.fail(key, v, "finite > 0 or nan (unset)");
    }
  }
  return false;
}

bool given(const PlateLoadConfig& c, const std::string& key) {
  return std::find(c.given_keys.begin(), c.given_keys.end(), key) != c.given_keys.end();
}

// Keys that exclude each other, given by the same source (config.hpp's head): one line a pair.
void exclusiveKeys(Problems& problems, const PlateLoadConfig& c) {
  for (const detail::ExclusivePair& p : detail::kExclusivePairs) {
    if (!given(c, p.direct) || !given(c, p.alternative)) continue;
    const detail::Binding& d = *detail::findBinding(p.direct);
    const detail::Binding& a = *detail::findBinding(p.alternative);
    const std::string dk = detail::leafOf(d.key), ak = detail::leafOf(a.key);
    const bool load = d.key == "loading.F_max";
    auto text = [&c](const detail::Binding& b) {
      if (detail::kindOf(b) == detail::FieldKind::DoubleArray)
        return detail::tomlArray(detail::arrayValue(b, c));
      return formatValue(detail::doubleValue(b, c));
    };
    problems.add(d.key + " " + d.unit + " = " + text(d) + " and " + a.key + " " + a.unit + " = " +
                 text(a) + " are both given: allowed one of them (" +
                 (load ? "F_max = sigma_max x pi (plate.diameter / 2)^2"
                       : dk + " = " + ak + " x tile top area, " + ak + " replacing " + dk) +
                 "): remove " + dk + " or " + ak + " from the file or the --set options");
  }
}

// A plate stress beyond any plate load test: 14 MPa, 56 times the paper's 250 kPa and 28 times
// DIN 18134's 0.5 MN/m^2 (1e6 N on the 0.3 m plate): a stress typed into F_max.
constexpr double kMaxPlateStress = 1.4e7;

constexpr long long kMaxTiles = 1'000'000;

// Upper bounds for finite but absurd sizes.
// Memory per particle of a run, measured: the paper preset, 55,092 particles, peaks at 426 MB
// (7.7 kB each: state, contacts, broadphase proxies, packing, checkpoint buffers).
constexpr double kBytesPerParticle = 8e3;
// With both scenarios side by side (output.scenario_jobs = 2) two worlds live at once: measured
// 997 MB for the paper preset's 56,928 particles (17.5 kB each).
constexpr double kBytesPerParticleSideBySide = 18e3;
// Body ids are 32-bit and the sweep-and-prune broadphase (bt32BitAxisSweep3) holds 2 handles per
// body: a hard limit independent of the machine.
constexpr double kMaxParticlesHard = 1e9;
// The broadphase quantises its domain into 2^32 cells per axis; beyond this many smallest radii
// a cell exceeds 1e-3 r_min and every AABB grows by the rounding.
constexpr double kMaxSpanInRadii = 4.0e6;

/// Physical memory of this machine [bytes]; 0 if unknown.
double physicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// The DIN 18134 keys, one line per problem: a stress check that depends on another key is made
// only when that key is valid, and the preload comparisons only when sigma_max exceeds it.
void validateDin(Checker& ck, const PlateLoadConfig& c) {
  const bool steps_ok = c.din_steps >= din18134::kMinSteps && c.din_steps <= 10000;
  if (!steps_ok) {
    ck.fail(
        "loading.din_steps", std::to_string(c.din_steps),
        "an integer in [" + std::to_string(din18134::kMinSteps) +
            ", 10000] (the reloading, to the last-but-one step, needs its start and two steps for "
            "its parabola; DIN 18134 asks for at least 6)");
  }
  ck.positive("loading.din_change_time", c.din_change_time);
  ck.positive("loading.din_hold", c.din_hold);
  ck.positive("loading.din_failure_settlement", c.din_failure_settlement);
  const bool pre_ok = ck.positive("loading.din_preload", c.din_preload);
  if (!ck.positive("loading.din_sigma_max", c.din_sigma_max) || !pre_ok) return;
  if (!(c.din_sigma_max > c.din_preload)) {
    ck.fail("loading.din_sigma_max", c.din_sigma_max,
            "> loading.din_preload = " + formatValue(c.din_preload) +
                " (the test loads above its preload)");
  } else if (steps_ok && !(c.din_sigma_max / c.din_steps > c.din_preload &&
                           c.din_sigma_max / 4.0 > c.din_preload)) {
    const double need = std::max(c.din_steps, 4) * c.din_preload;
    ck.fail("loading.din_sigma_max", c.din_sigma_max,
            "> max(loading.din_steps, 4) x loading.din_preload = " + formatValue(need) +
                " (the first load step and the unloading to 25 % must lie above the preload)");
  }
}

// Whether the keys estimatedParticleCount() reads are valid (validate() reports them otherwise).
bool countable(const PlateLoadConfig& c) {
  return c.box_size > 0.0 && std::isfinite(c.box_size) && c.r_min > 0.0 && std::isfinite(c.r_min) &&
         c.r_max > 0.0 && std::isfinite(c.r_max) && c.porosity_estimate > 0.0 &&
         c.porosity_estimate < 1.0 && std::isfinite(c.layer_thickness) && c.layer_thickness > 0.0;
}

std::string countText(double n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

constexpr const char* kCountKeys =
    "particles.layer_thickness x geometry.box_size^2 with r in [particles.r_min, particles.r_max] "
    "gives about ";

}  // namespace

double tileTopArea(const PlateLoadConfig& c) {
  return (c.box_size / c.tiles_nx) * (c.box_size / c.tiles_ny);
}

rheology::BurgersParams tileBurgersParams(const PlateLoadConfig& c) {
  const double a = tileTopArea(c);
  // Paper 2.3: "bedding moduli ... multiplied by the top wall area" of each tile.
  auto pick = [a](double per_tile, double modulus) {
    return std::isnan(modulus) ? per_tile : modulus * a;
  };
  rheology::BurgersParams p;
  p.k1 = pick(c.k1, c.kb1);
  p.c1 = pick(c.c1, c.cb1);
  p.k2 = pick(c.k2, c.kb2);
  p.c2 = pick(c.c2, c.cb2);
  return p;
}

rheology::BurgersParams tileRotationalParams(const PlateLoadConfig& c, int axis) {
  // The Winkler integral over the top face sx x sy: a tilt theta about x moves the point at y by
  // theta y, and int k_b y^2 dA = k_b sx sy^3 / 12 = (k_b sx sy) sy^2 / 12.
  const double across = c.box_size / (axis == 0 ? c.tiles_ny : c.tiles_nx);
  const double f = across * across / 12.0;
  auto pick = [f](double translational, double override_value) {
    return std::isnan(override_value) ? translational * f : override_value;
  };
  const rheology::BurgersParams t = tileBurgersParams(c);
  rheology::BurgersParams p;
  p.k1 = pick(t.k1, c.k1_rot);
  p.c1 = pick(t.c1, c.c1_rot);
  p.k2 = pick(t.k2, c.k2_rot);
  p.c2 = pick(t.c2, c.c2_rot);
  return p;
}

double estimatedParticleCount(const PlateLoadConfig& c) {
  const double a = c.r_min;
  const double b = c.r_max;
  // E[r^3] for r uniform in [a, b]: the integral of r^3 over [a, b] divided by (b - a).
  const double mean_r3 = b > a ? (b * b * b * b - a * a * a * a) / (4.0 * (b - a)) : a * a * a;
  const double mean_volume = 4.0 / 3.0 * std::numbers::pi * mean_r3;
  return c.layer_thickness * c.box_size * c.box_size * (1.0 - c.porosity_estimate) / mean_volume;
}

std::vector<std::string> validate(const PlateLoadConfig& c) {
  Problems problems;
  Checker ck(problems);

  // [geometry]
  const bool box_ok = ck.positive("geometry.box_size", c.box_size);
  const bool nx_ok = ck.intRange("geometry.tiles_nx", c.tiles_nx, 1, kMaxTiles);
  const bool ny_ok = ck.intRange("geometry.tiles_ny", c.tiles_ny, 1, kMaxTiles);
  if (nx_ok && ny_ok && static_cast<long long>(c.tiles_nx) * c.tiles_ny > kMaxTiles) {
    problems.add("geometry.tiles_nx x geometry.tiles_ny [-] = " + std::to_string(c.tiles_nx) +
                 " x " + std::to_string(c.tiles_ny) + " is invalid: allowed at most " +
                 std::to_string(kMaxTiles) + " tiles");
  }
  const bool tiles_ok = box_ok && nx_ok && ny_ok;
  ck.positive("geometry.tile_height", c.tile_height);
  ck.positive("geometry.wall_thickness", c.wall_thickness);

  // [particles]
  const bool rmin_ok = ck.positive("particles.r_min", c.r_min);
  const bool rmax_ok = ck.positive("particles.r_max", c.r_max);
  if (rmin_ok && rmax_ok && c.r_min > c.r_max) {
    problems.add("particles.r_min [m] = " + formatValue(c.r_min) + " > particles.r_max [m] = " +
                 formatValue(c.r_max) + ": radius range inverted; allowed r_min <= r_max");
  }
  if (rmax_ok && box_ok && !(c.box_size > 2.0 * c.r_max)) {
    ck.fail("geometry.box_size", c.box_size,
            "> 2 particles.r_max = " + formatValue(2.0 * c.r_max) +
                " (a particle must fit between the walls)");
  }
  if (ck.positive("particles.layer_thickness", c.layer_thickness) && rmax_ok &&
      !(c.layer_thickness > 2.0 * c.r_max)) {
    ck.fail("particles.layer_thickness", c.layer_thickness,
            "> 2 particles.r_max = " + formatValue(2.0 * c.r_max));
  }
  const bool porosity_ok =
      ck.openInterval("particles.porosity_estimate", c.porosity_estimate, 0.0, 1.0);
  // Sizes the broadphase must span: each at most kMaxSpanInRadii smallest radii.
  if (rmin_ok) {
    const double span = kMaxSpanInRadii * c.r_min;
    for (const auto& [key, v] : {std::pair<const char*, double>{"geometry.box_size", c.box_size},
                                 {"geometry.tile_height", c.tile_height},
                                 {"geometry.wall_thickness", c.wall_thickness},
                                 {"particles.layer_thickness", c.layer_thickness}}) {
      if (std::isfinite(v) && v > span) {
        ck.fail(key, v,
                "at most " + formatValue(kMaxSpanInRadii) +
                    " particles.r_min = " + formatValue(span) +
                    " m (the sweep-and-prune broadphase quantises its domain into 2^32 cells; "
                    "beyond this a cell "
                    "exceeds 1e-3 r_min)");
      }
    }
  }
  // Body ids are 32-bit: a limit independent of the machine (hostProblems() adds its memory).
  if (box_ok && rmin_ok && rmax_ok && porosity_ok && std::isfinite(c.layer_thickness) &&
      c.layer_thickness > 0.0) {
    const double n = estimatedParticleCount(c);
    if (!(n <= kMaxParticlesHard)) {
      problems.add(kCountKeys + countText(n) + " particles: allowed at most " +
                   formatValue(std::floor(kMaxParticlesHard)) +
                   " (32-bit body ids and broadphase handles)");
    }
  }
  if (c.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    ck.fail("particles.seed", std::to_string(c.seed),
            "an integer in [0, 9223372036854775807] (TOML integers are signed 64-bit)");
  }

  // [materials]
  if (!(c.restitution >= 0.01 && c.restitution <= 1.0)) {
    ck.fail("materials.restitution", c.restitution,
            "in [0.01, 1] (the Hertz-Mindlin damping needs e >= 0.01)");
  }
  const std::pair<const char*, const MaterialConfig*> materials[] = {
      {"materials.particles", &c.particles},
      {"materials.tiles", &c.tiles},
      {"materials.plate", &c.plate_material},
      {"materials.walls", &c.walls}};
  for (const auto& [section, m] : materials) {
    const std::string s = section;
    if (m != &c.walls) ck.positive(s + ".density", m->density);  // the walls are fixed
    ck.positive(s + ".young", m->young);
    if (!rheology::validPoisson(m->poisson))
      ck.fail(s + ".poisson", m->poisson, rheology::kPoissonRange);
    ck.nonNegative(s + ".friction", m->friction);
    ck.nonNegative(s + ".rolling_friction", m->rolling_friction);
  }
  ck.nonNegative("particles.deposition_friction", c.deposition_friction);
  ck.nonNegative("particles.deposition_rolling_friction", c.deposition_rolling_friction);
  ck.nonNegative("particles.rest_kinetic_energy", c.rest_kinetic_energy);
  ck.nonNegative("particles.rest_unbalanced_force", c.rest_unbalanced_force);
  ck.positive("particles.rest_check_interval", c.rest_check_interval);
  // rest_min_time matters only if the deposition may end at rest: with "time" any t_plate is fine.
  if (ck.nonNegative("particles.rest_min_time", c.rest_min_time) &&
      c.settle_until != SettleUntil::Time && std::isfinite(c.t_plate) &&
      c.rest_min_time > c.t_plate)
    ck.fail("particles.rest_min_time", c.rest_min_time,
            "<= time.t_plate = " + formatValue(c.t_plate));
  if (ck.nonNegative("particles.strike_off", c.strike_off) && c.strike_off > 0.0) {
    // A levelling takes off the top grains, not the layer: at most half its target thickness.
    if (std::isfinite(c.layer_thickness) && c.strike_off > 0.5 * c.layer_thickness)
      ck.fail("particles.strike_off", c.strike_off,
              "<= particles.layer_thickness / 2 = " + formatValue(0.5 * c.layer_thickness));
    if (c.packing.empty())
      ck.fail("particles.strike_off", c.strike_off,
              "0 unless particles.packing is set (the strike-off levels a settled specimen: "
              "deposit it with --scenario none, then import its specimen.txt)");
  }
  ck.nonNegative("materials.kr", c.kr);
  ck.nonNegative("materials.ktw", c.ktw);
  ck.nonNegative("materials.eta", c.eta);

  // [plate]
  if (c.plate_mesh.empty()) ck.fail("plate.mesh", "\"\"", "a non-empty path");
  ck.positive("plate.mass", c.plate_mass);
  if (ck.positive("plate.diameter", c.plate_diameter) && box_ok &&
      !(c.plate_diameter < c.box_size)) {
    ck.fail(
        "plate.diameter", c.plate_diameter,
        "< geometry.box_size = " + formatValue(c.box_size) + " (the plate must fit the funnel)");
  }

  // [foundation] (its pairs of exclusive keys with the loading's below)
  ck.nonNegative("foundation.release_time", c.release_time);
  bool moduli_ok = bedding(ck, "foundation.kb1", c.kb1, false);
  moduli_ok = bedding(ck, "foundation.kb2", c.kb2, false) && moduli_ok;
  moduli_ok = bedding(ck, "foundation.cb1", c.cb1, true) && moduli_ok;
  moduli_ok = bedding(ck, "foundation.cb2", c.cb2, true) && moduli_ok;
  const bool any_modulus =
      !std::isnan(c.kb1) || !std::isnan(c.kb2) || !std::isnan(c.cb1) || !std::isnan(c.cb2);
  if (!any_modulus) {
    problems.addAll(rheology::validate(tileBurgersParams(c)), "foundation.");
  } else if (moduli_ok && tiles_ok) {
    const std::string note = " (bedding moduli set: per-tile value = modulus x tile top area " +
                             formatValue(tileTopArea(c)) + " m^2)";
    for (const auto& p : rheology::validate(tileBurgersParams(c))) {
      problems.add("foundation." + p + note);
    }
  }
  problems.addAll(validateFoundationModel(c));
  if (c.rotational && tiles_ok && box_ok) {
    // The tilt supports: k in [N m/rad] and c in [N m s/rad] where the messages say [N/m], [N s/m].
    for (int axis = 0; axis < 2; ++axis)
      for (const auto& p : rheology::validate(tileRotationalParams(c, axis)))
        problems.add(std::string("foundation (rotational = true, tilt about ") +
                     (axis == 0 ? "x" : "y") +
                     "; k1_rot, c1_rot, k2_rot, c2_rot or the form k sy^2/12, sx^2/12, units "
                     "[N m/rad], [N m s/rad]): " +
                     p);
  }

  // [loading], [time]
  const bool din = c.protocol == LoadingProtocol::Din18134;
  const bool diameter_ok = std::isfinite(c.plate_diameter) && c.plate_diameter > 0.0;
  const bool force_ok = ck.nonNegative("loading.F_max", c.F_max);
  exclusiveKeys(problems, c);
  if (!std::isnan(c.sigma_max)) {
    if (din) {
      ck.fail("loading.sigma_max", c.sigma_max,
              "nan (unset) with loading.protocol = \"din18134\" (the ramp's stress; the DIN "
              "schedule's top stress is loading.din_sigma_max)");
    } else if (ck.nonNegative("loading.sigma_max", c.sigma_max)) {
      if (!(c.sigma_max <= kMaxPlateStress)) {
        ck.fail("loading.sigma_max", c.sigma_max,
                "at most " + formatValue(kMaxPlateStress) +
                    " (14 MPa, 56 times the paper's 250 kPa: no plate load test goes near it)");
      } else if (diameter_ok && force_ok && !given(c, "loading.F_max") &&
                 c.F_max != c.sigma_max * plateArea(c)) {
        // Fields set directly after a source resolved sigma_max (a source keeps them in step).
        ck.fail("loading.F_max", c.F_max,
                "loading.sigma_max x pi (plate.diameter / 2)^2 = " +
                    formatValue(c.sigma_max * plateArea(c)) +
                    " with loading.sigma_max set: give one of them");
      }
    }
  } else if (force_ok && diameter_ok && !(c.F_max <= kMaxPlateStress * plateArea(c))) {
    ck.fail("loading.F_max", c.F_max,
            "at most " + formatValue(std::round(kMaxPlateStress * plateArea(c))) +
                " on the plate of plate.diameter = " + formatValue(c.plate_diameter) +
                " m (a stress of 14 MPa, 56 times the paper's 250 kPa): a stress typed as a "
                "force? give it as loading.sigma_max [Pa] = " +
                formatValue(c.F_max) + " in place of F_max");
  }
  const bool ramp_ok = ck.positive("loading.ramp_time", c.ramp_time);
  if (din) validateDin(ck, c);
  if (isCyclic(c)) problems.addAll(cyclicProblems(c));
  if (ck.nonNegative("loading.seating_stress", c.seating_stress) && c.seating_stress > 0.0) {
    const double sigma_max = c.F_max / plateArea(c);
    if (din)
      ck.fail("loading.seating_stress", c.seating_stress,
              "= 0 with loading.protocol = din18134 (its preload is loading.din_preload)");
    else if (std::isfinite(sigma_max) && !(c.seating_stress < sigma_max))
      ck.fail("loading.seating_stress", c.seating_stress,
              "< the final stress F_max / plate area = " + formatValue(sigma_max) + " Pa");
    ck.positive("loading.seating_time", c.seating_time);
  }
  ck.positive("time.gravity", c.gravity);
  const bool tp_ok = ck.positive("time.t_plate", c.t_plate);
  const bool tr_ok = ck.finite("time.t_ref", c.t_ref);
  // din18134 ends where its schedule ends: t_end is the ramp protocol's only.
  const bool te_ok = !din && !isCyclic(c) && ck.finite("loading.t_end", c.t_end);
  const std::string order = " (times must be ordered 0 < t_plate < t_ref < t_end)";
  if (tp_ok && tr_ok && !(c.t_ref > c.t_plate)) {
    ck.fail("time.t_ref", c.t_ref, "> time.t_plate = " + formatValue(c.t_plate) + order);
  }
  if (tr_ok && te_ok) {
    if (!(c.t_end > c.t_ref)) {
      ck.fail("loading.t_end", c.t_end, "> time.t_ref = " + formatValue(c.t_ref) + order);
    } else if (ramp_ok && !(c.t_end >= finalHoldStart(c) - kTimeTolerance)) {
      ck.fail("loading.t_end", c.t_end,
              ">= time.t_ref + loading.ramp_time" +
                  std::string(c.seating_stress > 0.0 ? " + loading.seating_time" : "") + " = " +
                  formatValue(finalHoldStart(c)) + " (the load must reach F_max before the end)");
    }
  }
  ck.nonNegative("time.dt", c.dt, " (0 = auto)");
  if (!(c.dt_fraction > 0.0 && c.dt_fraction <= 1.0)) {
    ck.fail("time.dt_fraction", c.dt_fraction, "in (0, 1]");
  }
  ck.nonNegative("time.verlet_distance", c.verlet_distance, " (0 = 0.25 r_min)");

  // [output]
  ck.positive("output.sample_interval", c.sample_interval);
  ck.nonNegative("output.checkpoint_interval", c.checkpoint_interval, " (0 = only at t_ref)");
  ck.nonNegative("output.vtk_interval", c.vtk_interval, " (0 = no series)");
  ck.positive("output.progress_interval", c.progress_interval);
  ck.intRange("output.threads", c.threads, 1, 256);
  ck.intRange("output.scenario_jobs", c.scenario_jobs, 1, 2);
  return problems.items();
}

std::vector<std::string> hostProblems(const PlateLoadConfig& c) {
  if (!countable(c)) return {};
  const double n = estimatedParticleCount(c);
  const double memory = physicalMemory();
  // Beyond the hard limit validate() reports the count; unknown memory: nothing to compare.
  if (!(n <= kMaxParticlesHard) || !(memory > 0.0)) return {};
  const bool side_by_side = c.scenario_jobs >= 2;
  const double per_particle = side_by_side ? kBytesPerParticleSideBySide : kBytesPerParticle;
  const double by_memory = memory / per_particle;
  if (n <= by_memory) return {};
  return {kCountKeys + countText(n) + " particles: allowed at most " +
          formatValue(std::floor(by_memory)) + " (this machine's " +
          formatValue(std::round(memory / 1e8) / 10) + " GB of memory at ~" +
          (side_by_side
               ? std::string("18 kB per particle with output.scenario_jobs = 2 (measured: "
                             "997 MB for the paper preset's 56,928); 8 kB with 1")
               : std::string("8 kB per particle, measured: 426 MB for the paper preset's 55,092")) +
          ")"};
}

rheology::RollingParams rollingParams(const PlateLoadConfig& c) {
  rheology::RollingParams r;
  r.model = c.rolling_model;
  r.kr = c.kr;
  r.ktw = c.ktw;
  r.eta = c.eta;
  return r;
}

}  // namespace subgrade::scenarios
