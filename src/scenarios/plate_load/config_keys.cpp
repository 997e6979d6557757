// The table of configuration keys (config_keys.hpp) and the TOML text of their values.
#include "scenarios/plate_load/config_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <type_traits>

#include "core/error.hpp"
#include "rheology/hertz_mindlin.hpp"

namespace subgrade::scenarios {

namespace detail {

FieldKind kindOf(const Binding& b) {
  return std::visit(
      [](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, int PlateLoadConfig::*>)
          return FieldKind::Int;
        else if constexpr (std::is_same_v<P, std::uint64_t PlateLoadConfig::*>)
          return FieldKind::UInt64;
        else if constexpr (std::is_same_v<P, std::string PlateLoadConfig::*>)
          return FieldKind::String;
        else if constexpr (std::is_same_v<P, bool PlateLoadConfig::*>)
          return FieldKind::Bool;
        else if constexpr (std::is_same_v<P, std::vector<double> PlateLoadConfig::*>)
          return FieldKind::DoubleArray;
        else if constexpr (std::is_same_v<P, double PlateLoadConfig::*> ||
                           std::is_same_v<P, MaterialField>)
          return FieldKind::Double;  // a plain double or a material's double
        else
          return FieldKind::Choice;
      },
      b.field);
}

double* doubleRef(const Binding& b, PlateLoadConfig& c) {
  if (const auto* p = std::get_if<double PlateLoadConfig::*>(&b.field)) return &(c.**p);
  const auto& m = std::get<MaterialField>(b.field);
  return &((c.*m.first).*m.second);
}
double doubleValue(const Binding& b, const PlateLoadConfig& c) {
  if (const auto* p = std::get_if<double PlateLoadConfig::*>(&b.field)) return c.**p;
  const auto& m = std::get<MaterialField>(b.field);
  return (c.*m.first).*m.second;
}

std::vector<double>* arrayRef(const Binding& b, PlateLoadConfig& c) {
  return &(c.*std::get<std::vector<double> PlateLoadConfig::*>(b.field));
}
const std::vector<double>& arrayValue(const Binding& b, const PlateLoadConfig& c) {
  return c.*std::get<std::vector<double> PlateLoadConfig::*>(b.field);
}
bool isUnset(const Binding& b, const PlateLoadConfig& c) {
  if (kindOf(b) == FieldKind::DoubleArray) return arrayValue(b, c).empty();
  return std::isnan(doubleValue(b, c));
}
void unset(const Binding& b, PlateLoadConfig& c) {
  if (kindOf(b) == FieldKind::DoubleArray)
    arrayRef(b, c)->clear();
  else
    *doubleRef(b, c) = std::numeric_limits<double>::quiet_NaN();
}

std::optional<std::vector<double>> parseNumberList(std::string_view text, std::string& why) {
  const auto blank = [](char ch) { return ch == ' ' || ch == '\t'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  if (!text.empty() && text.front() == '[') {
    if (text.back() != ']') {
      why = "an unclosed '['";
      return std::nullopt;
    }
    text = text.substr(1, text.size() - 2);
  }
  std::vector<double> out;
  const char* p = text.data();
  const char* end = p + text.size();
  const auto sep = [](char ch) { return ch == ',' || ch == ' ' || ch == '\t'; };
  while (p < end) {
    while (p < end && sep(*p)) ++p;
    if (p == end) break;
    const char* q = p;
    while (q < end && !sep(*q)) ++q;
    double v = 0.0;
    const auto r = std::from_chars(p, q, v);
    if (r.ec != std::errc() || r.ptr != q || std::isnan(v)) {
      why = "'" + std::string(p, q) + "' is not a number";
      return std::nullopt;
    }
    out.push_back(v);
    p = q;
  }
  return out;
}

std::string tomlArray(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + tomlDouble(v[i]);
  return s + "]";
}

void copyField(const Binding& b, PlateLoadConfig& dst, const PlateLoadConfig& src) {
  std::visit(
      [&dst, &src](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, MaterialField>)
          (dst.*p.first).*p.second = (src.*p.first).*p.second;
        else
          dst.*p = src.*p;
      },
      b.field);
}

namespace {

struct MaterialBinding {
  const char* section;
  const char* who;  // subject of the description
  MaterialConfig PlateLoadConfig::*member;
  bool has_density;
  const char* paper[4];  // Table 1's density, young, poisson, friction
};

std::vector<Binding> makeBindings() {
  using C = PlateLoadConfig;
  std::vector<Binding> b;
  auto add = [&b](const char* key, const char* unit, const char* description, FieldPtr f,
                  bool printed = true) {
    b.push_back(Binding{key, unit, description, f, printed});
  };

  add("geometry.box_size", "[m]",
      "inner side L of the square funnel of frictionless walls (paper: 1.0)", &C::box_size);
  add("geometry.tiles_nx", "[-]", "bottom tiles along x; footprint box_size / tiles_nx (paper: 40)",
      &C::tiles_nx);
  add("geometry.tiles_ny", "[-]", "bottom tiles along y; footprint box_size / tiles_ny (paper: 40)",
      &C::tiles_ny);
  add("geometry.tile_height", "[m]", "height of each bottom tile (paper: 0.05)", &C::tile_height);
  add("geometry.wall_thickness", "[m]", "thickness of the rigid walls (not in the paper)",
      &C::wall_thickness);

  add("particles.r_min", "[m]", "smallest radius; radii uniform in [r_min, r_max] (paper: 0.008)",
      &C::r_min);
  add("particles.r_max", "[m]", "largest particle radius (paper: 0.012)", &C::r_max);
  add("particles.layer_thickness", "[m]",
      "target settled layer thickness, sets the particle count (paper: about 0.4)",
      &C::layer_thickness);
  add("particles.porosity_estimate", "[-]", "porosity assumed to size the particle count",
      &C::porosity_estimate);
  add("particles.seed", "[-]", "random seed of the loose packing", &C::seed);
  add("particles.deposition_friction", "[-]",
      "Coulomb coefficient of the particles' contacts while the layer is deposited (t < t_plate; "
      "not in the paper; 0: frictionless deposition, a dense specimen)",
      &C::deposition_friction);
  add("particles.deposition_rolling_friction", "[-]",
      "rolling resistance while the layer is deposited: epsd2 mu_r, whatever "
      "materials.rolling_model "
      "(not in the paper; 0: none)",
      &C::deposition_rolling_friction);
  add("particles.packing", "[path]",
      "a packing file (x y z r [m] per line: an exported specimen.txt, Yade's export.textExt) "
      "placed at rest at t_plate instead of depositing; \"\" = deposit (relative to the working "
      "directory)",
      &C::packing);
  add("particles.settle_until", "[-]",
      "when the deposition ends: time (at t_plate) | rest (at the first check after "
      "rest_min_time where both rest thresholds hold; the layer is then put at rest and the clock "
      "moves on to t_plate, as for an imported specimen; not in the paper)",
      &C::settle_until);
  add("particles.rest_kinetic_energy", "[-]",
      "rest: kinetic energy of the particles (translation + rotation) over sum(m g r) below "
      "which they are at rest",
      &C::rest_kinetic_energy);
  add("particles.rest_unbalanced_force", "[-]",
      "rest: mean |net force on a particle| / mean |contact force| below which the layer is in "
      "balance",
      &C::rest_unbalanced_force);
  add("particles.rest_check_interval", "[s]", "rest: simulated time between two checks",
      &C::rest_check_interval);
  add("particles.rest_min_time", "[s]",
      "rest: no check before this time, so that the cloud has landed (<= t_plate)",
      &C::rest_min_time);
  add("particles.strike_off", "[m]",
      "strike-off of an imported specimen (needs particles.packing) before the plate is placed: "
      "the particles whose centres lie above (mean top surface) - strike_off within plate.diameter "
      "/ 2 + 2 r_max of the box's axis are removed, as a test spot is levelled (not in the paper; "
      "0: none)",
      &C::strike_off);

  add("materials.restitution", "[-]",
      "normal coefficient of restitution of every contact (not in the paper)", &C::restitution);
  add("materials.rolling_model", "[-]",
      "rolling/twisting law from t_plate on: yade (Yade's Mindlin with moments, kr ktw eta) | "
      "epsd2 "
      "(LIGGGHTS, mu_r = rolling_friction) | none",
      &C::rolling_model);
  add("materials.face_radius", "[-]",
      "Hertz radius of a sphere on a tile, wall or plate facet: hertz (R, the true value; default) "
      "| yade "
      "(Yade's R/2 on boxes, 2R/3 on facets)",
      &C::face_radius);
  add("materials.kr", "[N m/rad]",
      "yade: bending stiffness; 0 = kt Rbar^2 per contact (not in the paper)", &C::kr);
  add("materials.ktw", "[N m/rad]",
      "yade: twisting stiffness; 0 = kt Rbar^2 per contact (not in the paper)", &C::ktw);
  add("materials.eta", "[-]",
      "yade: bending moment cap eta Rbar |Fn|, Rbar = (Ra+Rb)/2 or R on a face; 0 = no cap (not in "
      "the paper)",
      &C::eta);
  const MaterialBinding materials[] = {
      {"materials.particles", "particles", &C::particles, true, {"2650", "1.0e9", "0.25", "0.577"}},
      {"materials.tiles", "bottom tiles", &C::tiles, true, {"2650", "1.0e9", "0.25", "0.577"}},
      {"materials.plate",
       "steel plate",
       &C::plate_material,
       true,
       {"7800", "210e9", "0.25", "none, the particles' 0.577"}},
      {"materials.walls", "walls", &C::walls, false, {"-", "210e9", "0.25", "0.000"}},
  };
  for (const auto& m : materials) {
    const std::string s = m.section;
    const std::string who = m.who;
    auto paper = [&m](int i) { return std::string(" (Table 1: ") + m.paper[i] + ")"; };
    if (m.has_density) {
      b.push_back({s + ".density", "[kg/m^3]", who + ": density rho" + paper(0),
                   MaterialField{m.member, &MaterialConfig::density}, true});
    }
    b.push_back({s + ".young", "[Pa]", who + ": Young's modulus E" + paper(1),
                 MaterialField{m.member, &MaterialConfig::young}, true});
    b.push_back({s + ".poisson", "[-]", who + ": Poisson's ratio nu" + paper(2),
                 MaterialField{m.member, &MaterialConfig::poisson}, true});
    b.push_back({s + ".friction", "[-]", who + ": Coulomb coefficient mu = tan(phi)" + paper(3),
                 MaterialField{m.member, &MaterialConfig::friction}, true});
    b.push_back({s + ".rolling_friction", "[-]",
                 who + ": epsd2 rolling/twisting resistance coefficient mu_r (not in the paper)",
                 MaterialField{m.member, &MaterialConfig::rolling_friction}, true});
  }

  add("plate.mesh", "[path]", "closed triangle mesh of the plate, centred, axis z", &C::plate_mesh);
  add("plate.mass", "[kg]", "prescribed plate mass (paper: 10)", &C::plate_mass);
  add("plate.diameter", "[m]", "plate diameter, checked against the mesh (paper: 0.3)",
      &C::plate_diameter);
  add("plate.dofs", "[-]", "guided (vertical + tilt, as under a jack; default) | free | vertical",
      &C::plate_dofs);

  add("foundation.k1", "[N/m]", "per-tile Maxwell spring; inf = rigid (paper: 12500)", &C::k1);
  add("foundation.c1", "[N s/m]", "per-tile Maxwell dashpot; negative = off (paper: off)", &C::c1);
  add("foundation.k2", "[N/m]", "per-tile Kelvin-Voigt spring (paper: 6250)", &C::k2);
  add("foundation.c2", "[N s/m]",
      "per-tile Kelvin-Voigt dashpot; negative = branch off (paper: 12500)", &C::c2);
  add("foundation.release_time", "[s]",
      "the layer's weight is handed over to the supports linearly over this time from t_ref; 0 = "
      "the "
      "paper's sudden release (the layer rings on its supports; not in the paper)",
      &C::release_time);
  add("foundation.kb1", "[N/m^3]",
      "bedding modulus, k1 = kb1 x tile top area; nan = unset (paper's values imply 2e7)", &C::kb1);
  add("foundation.kb2", "[N/m^3]",
      "bedding modulus, k2 = kb2 x tile top area; nan = unset (paper's values imply 1e7)", &C::kb2);
  add("foundation.cb1", "[N s/m^3]",
      "bedding damping, c1 = cb1 x tile top area; negative = off, nan = unset", &C::cb1);
  add("foundation.cb2", "[N s/m^3]",
      "bedding damping, c2 = cb2 x tile top area; negative = off, nan = unset (implied 2e7)",
      &C::cb2);
  add("foundation.rotational", "[-]",
      "true: tiles also tilt about x and y on a rotational Burgers support, k_theta = k sy^2/12 "
      "about x, k sx^2/12 about y (Winkler bedding over the top face; not in the paper)",
      &C::rotational);
  add("foundation.k1_rot", "[N m/rad]",
      "per-tile rotational Maxwell spring overriding k1 a^2/12; nan = derived", &C::k1_rot);
  add("foundation.c1_rot", "[N m s/rad]",
      "per-tile rotational Maxwell dashpot overriding c1 a^2/12; negative = off, nan = derived",
      &C::c1_rot);
  add("foundation.k2_rot", "[N m/rad]",
      "per-tile rotational Kelvin-Voigt spring overriding k2 a^2/12; nan = derived", &C::k2_rot);
  add("foundation.c2_rot", "[N m s/rad]",
      "per-tile rotational Kelvin-Voigt dashpot overriding c2 a^2/12; negative = off, nan = "
      "derived",
      &C::c2_rot);

  add("foundation.model", "[-]",
      "the tiles' vertical support: burgers (k1, c1, k2, c2; the paper's) | kelvin_chain "
      "(chain_k0 in series with chain_c0 and the units chain_k || chain_c; not in the paper)",
      &C::foundation_model);
  add("foundation.chain_k0", "[N/m]", "kelvin_chain: per-tile series spring, finite", &C::chain_k0);
  add("foundation.chain_c0", "[N s/m]", "kelvin_chain: per-tile Maxwell dashpot; negative = off",
      &C::chain_c0);
  add("foundation.chain_k", "[N/m]",
      "kelvin_chain: per-tile Kelvin-Voigt unit springs, an array of 1 to 8 numbers", &C::chain_k);
  add("foundation.chain_c", "[N s/m]",
      "kelvin_chain: per-tile unit dashpots, as many as chain_k; negative = unit off", &C::chain_c);
  add("foundation.chain_kb0", "[N/m^3]",
      "kelvin_chain: bedding form, chain_k0 = chain_kb0 x tile top area; nan = unset",
      &C::chain_kb0);
  add("foundation.chain_cb0", "[N s/m^3]",
      "kelvin_chain: bedding form, chain_c0 = chain_cb0 x tile top area; nan = unset",
      &C::chain_cb0);
  add("foundation.chain_kb", "[N/m^3]",
      "kelvin_chain: bedding forms, chain_k = chain_kb x tile top area; [] = unset", &C::chain_kb);
  add("foundation.chain_cb", "[N s/m^3]",
      "kelvin_chain: bedding forms, chain_c = chain_cb x tile top area; [] = unset", &C::chain_cb);

  add("loading.protocol", "[-]",
      "ramp (the paper's, default) | din18134 (DIN 18134 load cycles, Ev1 and Ev2) | cyclic "
      "(repeated haversine pulses, cycles.csv)",
      &C::protocol);
  add("loading.F_max", "[N]", "ramp: final vertical plate load (paper: 17715 = 250 kPa on 0.3 m)",
      &C::F_max);
  // An input only: resolved into F_max by each source, not printed (config.hpp's head).
  add("loading.sigma_max", "[Pa]",
      "ramp: final nominal stress instead of F_max, F_max = sigma_max x pi (plate.diameter/2)^2; "
      "nan = unset (not written to config.toml: its F_max is)",
      &C::sigma_max, false);
  add("loading.ramp_time", "[s]", "ramp: from the start of loading (t_ref) to F_max (paper: 1.78)",
      &C::ramp_time);
  add("loading.t_end", "[s]", "ramp: end of the hold at F_max (din18134: set by the schedule)",
      &C::t_end);
  add("loading.seating_stress", "[Pa]",
      "ramp: seating stress held for seating_time before the ramp goes on to F_max, settlement "
      "also read from there (DIN 18134's preload: 1e4); 0 = none (the paper's)",
      &C::seating_stress);
  add("loading.seating_time", "[s]", "ramp: hold at the seating stress", &C::seating_time);
  add("loading.din_preload", "[Pa]",
      "din18134: preload stress on the plate, settlement zeroed there (DIN: 0.01 MN/m^2)",
      &C::din_preload);
  add("loading.din_sigma_max", "[Pa]",
      "din18134: top stress of the first loading (paper: 250 kPa; DIN 18134: 0.5 MN/m^2)",
      &C::din_sigma_max);
  add("loading.din_steps", "[-]",
      "din18134: equal load steps of the first loading, >= 3 (DIN 18134: at least 6)",
      &C::din_steps);
  add("loading.din_change_time", "[s]", "din18134: linear change of the load to each step",
      &C::din_change_time);
  add("loading.din_hold", "[s]",
      "din18134: hold of each step; the settlement is read at its end (on site: minutes)",
      &C::din_hold);
  add("loading.din_failure_settlement", "[m]",
      "din18134: settlement since the preload that counts as the layer failing (10 % of 0.3 m)",
      &C::din_failure_settlement);
  add("loading.cyclic_seating_stress", "[Pa]",
      "cyclic: stress held between the pulses, reached over the first half of the seating time "
      "(AASHTO T 307: 10 % of the peak)",
      &C::cyclic_seating_stress);
  add("loading.cyclic_seating_time", "[s]",
      "cyclic: seating stage before the first pulse; permanent settlement counts from its end",
      &C::cyclic_seating_time);
  add("loading.cyclic_peak", "[Pa]", "cyclic: peak stress of every pulse (paper's load: 250 kPa)",
      &C::cyclic_peak);
  add("loading.cyclic_cycles", "[-]", "cyclic: number of pulses", &C::cyclic_cycles);
  add("loading.cyclic_pulse", "[s]", "cyclic: haversine pulse duration (AASHTO T 307: 0.1)",
      &C::cyclic_pulse);
  add("loading.cyclic_rest", "[s]", "cyclic: rest at the seating stress after each pulse (0.9)",
      &C::cyclic_rest);
  add("loading.cyclic_peaks", "[Pa]",
      "cyclic: stepped schedule, peak stresses [1e5, 2e5]; replaces cyclic_peak and "
      "cyclic_cycles; [] = one stage",
      &C::cyclic_peaks);
  add("loading.cyclic_counts", "[-]",
      "cyclic: pulses of each stage of cyclic_peaks, [50, 50] (as many as peaks)",
      &C::cyclic_counts);

  add("time.gravity", "[m/s^2]", "gravitational acceleration, downward (paper: 10)", &C::gravity);
  add("time.t_plate", "[s]", "the plate is placed on the layer", &C::t_plate);
  add("time.t_ref", "[s]",
      "reference positions stored, foundation switched, loading starts (paper: 2)", &C::t_ref);
  add("time.dt", "[s]", "time step; 0 = dt_fraction x Rayleigh time step of r_min", &C::dt);
  add("time.dt_fraction", "[-]", "fraction of the Rayleigh time step used when dt = 0",
      &C::dt_fraction);
  add("time.verlet_distance", "[m]", "neighbour skin; 0 = 0.25 r_min", &C::verlet_distance);

  add("output.sample_interval", "[s]", "simulated time between rows of timeseries.csv",
      &C::sample_interval);
  add("output.checkpoint_interval", "[s]", "simulated time between checkpoints; 0 = only at t_ref",
      &C::checkpoint_interval);
  add("output.vtk_interval", "[s]",
      "simulated time between ParaView frames (settling/, <scenario>/ *.pvd); 0 = none",
      &C::vtk_interval);
  add("output.progress_interval", "[s]", "wall-clock time between progress lines on stderr",
      &C::progress_interval);
  add("output.threads", "[-]", "OpenMP threads", &C::threads);
  add("output.scenario_jobs", "[-]",
      "scenarios at once: 2 = side by side, threads split between them (faster; about twice the "
      "peak "
      "memory: paper preset 997 MB against 464 MB), 1 = one after the other",
      &C::scenario_jobs);
  return b;
}

}  // namespace

const std::vector<Binding>& bindings() {
  static const std::vector<Binding> table = makeBindings();
  return table;
}

std::string sectionOf(const std::string& key) { return key.substr(0, key.rfind('.')); }
std::string leafOf(const std::string& key) { return key.substr(key.rfind('.') + 1); }

const Binding* findBinding(const std::string& key) {
  static const std::map<std::string, const Binding*> index = [] {
    std::map<std::string, const Binding*> m;
    for (const auto& b : bindings()) m.emplace(b.key, &b);
    return m;
  }();
  auto it = index.find(key);
  return it == index.end() ? nullptr : it->second;
}

const std::vector<std::string>& sections() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> s;
    for (const auto& b : bindings()) {
      std::string sec = sectionOf(b.key);
      if (std::find(s.begin(), s.end(), sec) == s.end()) s.push_back(sec);
    }
    return s;
  }();
  return list;
}
bool isSection(const std::string& path) {
  const auto& s = sections();
  return std::find(s.begin(), s.end(), path) != s.end();
}

const std::string& unitOf(const std::string& key) {
  const Binding* b = findBinding(key);
  SUBGRADE_ASSERT(b != nullptr, "validate() names a key that is not in the bindings table");
  return b->unit;
}

// ---------------------------------------------------------------------------------------------
// Value text in TOML syntax.

std::string tomlDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact round trip
  std::string s(buf, res.ptr);
  // "1e+09" -> "1e9", "5e-05" -> "5e-5": the same value, easier to read.
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent.front() == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    if (exponent.empty()) exponent = "0";
    s = s.substr(0, e + 1) + (negative ? "-" : "") + exponent;
  }
  // Keep doubles floats in TOML ("2650.0", not the integer "2650") so the file shows the type.
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}

std::string tomlString(const std::string& v) {
  std::string s = "\"";
  for (const char ch : v) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      s += '\\';
      s += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04X", static_cast<unsigned>(u));
      s += esc;
    } else {
      s += ch;
    }
  }
  return s + "\"";
}

std::string valueText(const Binding& b, const PlateLoadConfig& c) {
  switch (kindOf(b)) {
    case FieldKind::Double:
      return tomlDouble(doubleValue(b, c));
    case FieldKind::Int:
      return std::to_string(c.*std::get<int PlateLoadConfig::*>(b.field));
    case FieldKind::UInt64:
      return std::to_string(c.*std::get<std::uint64_t PlateLoadConfig::*>(b.field));
    case FieldKind::String:
      return tomlString(c.*std::get<std::string PlateLoadConfig::*>(b.field));
    case FieldKind::Choice:
      return tomlString(choiceName(b, c));
    case FieldKind::Bool:
      return c.*std::get<bool PlateLoadConfig::*>(b.field) ? "true" : "false";
    case FieldKind::DoubleArray:
      return tomlArray(arrayValue(b, c));
  }
  return {};
}

}  // namespace detail

}  // namespace subgrade::scenarios
