#include "scenarios/plate_load/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <system_error>
#include <utility>
#include <variant>

#include <unistd.h>

#include "core/error.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "scenarios/din18134.hpp"

namespace subgrade::scenarios {

namespace {

// ---------------------------------------------------------------------------------------------
// The bindings: one row per key, the single source of truth for loading, overrides, listing,
// validation messages (units) and the fingerprint.

using MaterialField = std::pair<MaterialConfig PlateLoadConfig::*, double MaterialConfig::*>;
using FieldPtr =
    std::variant<double PlateLoadConfig::*, int PlateLoadConfig::*,
                 std::uint64_t PlateLoadConfig::*, std::string PlateLoadConfig::*, MaterialField>;

struct Binding {
  std::string key;          // "section.name"
  std::string unit;         // "[m]"
  std::string description;  // one line
  FieldPtr field;
};

enum class FieldKind { Double, Int, UInt64, String };

FieldKind kindOf(const Binding& b) {
  if (std::holds_alternative<int PlateLoadConfig::*>(b.field)) return FieldKind::Int;
  if (std::holds_alternative<std::uint64_t PlateLoadConfig::*>(b.field)) return FieldKind::UInt64;
  if (std::holds_alternative<std::string PlateLoadConfig::*>(b.field)) return FieldKind::String;
  return FieldKind::Double;  // a plain double or a material's double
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
  auto add = [&b](const char* key, const char* unit, const char* description, FieldPtr f) {
    b.push_back(Binding{key, unit, description, f});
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
      "rolling resistance while the layer is deposited: epsd2 mu_r, whatever materials.rolling_model "
      "(not in the paper; 0: none)",
      &C::deposition_rolling_friction);

  add("materials.restitution", "[-]",
      "normal coefficient of restitution of every contact (not in the paper)", &C::restitution);
  add("materials.rolling_model", "[-]",
      "rolling/twisting law from t_plate on: yade (Yade's Mindlin with moments, kr ktw eta) | epsd2 "
      "(LIGGGHTS, mu_r = rolling_friction) | none",
      &C::rolling_model);
  add("materials.face_radius", "[-]",
      "Hertz radius of a sphere on a tile, wall or plate facet: hertz (R, the true value; default) | yade "
      "(Yade's R/2 on boxes, 2R/3 on facets)",
      &C::face_radius);
  add("materials.kr", "[N m/rad]", "yade: bending stiffness; 0 = kt Rbar^2 per contact (not in the paper)",
      &C::kr);
  add("materials.ktw", "[N m/rad]", "yade: twisting stiffness; 0 = kt Rbar^2 per contact (not in the paper)",
      &C::ktw);
  add("materials.eta", "[-]",
      "yade: bending moment cap eta Rbar |Fn|, Rbar = (Ra+Rb)/2 or R on a face; 0 = no cap (not in the paper)",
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
                   MaterialField{m.member, &MaterialConfig::density}});
    }
    b.push_back({s + ".young", "[Pa]", who + ": Young's modulus E" + paper(1),
                 MaterialField{m.member, &MaterialConfig::young}});
    b.push_back({s + ".poisson", "[-]", who + ": Poisson's ratio nu" + paper(2),
                 MaterialField{m.member, &MaterialConfig::poisson}});
    b.push_back({s + ".friction", "[-]", who + ": Coulomb coefficient mu = tan(phi)" + paper(3),
                 MaterialField{m.member, &MaterialConfig::friction}});
    b.push_back({s + ".rolling_friction", "[-]",
                 who + ": epsd2 rolling/twisting resistance coefficient mu_r (not in the paper)",
                 MaterialField{m.member, &MaterialConfig::rolling_friction}});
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
      "the layer's weight is handed over to the supports linearly over this time from t_ref; 0 = the "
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

  add("loading.protocol", "[-]",
      "ramp (the paper's, default) | din18134 (DIN 18134 load cycles, Ev1 and Ev2)", &C::protocol);
  add("loading.F_max", "[N]", "ramp: final vertical plate load (paper: 17715 = 250 kPa on 0.3 m)",
      &C::F_max);
  add("loading.ramp_time", "[s]", "ramp: from the start of loading (t_ref) to F_max (paper: 1.78)",
      &C::ramp_time);
  add("loading.t_end", "[s]", "ramp: end of the hold at F_max (din18134: set by the schedule)",
      &C::t_end);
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
      "scenarios at once: 2 = side by side, threads split between them (faster; about twice the peak "
      "memory: paper preset 997 MB against 464 MB), 1 = one after the other",
      &C::scenario_jobs);
  return b;
}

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

// Sections in file order; "materials" also stands for its sub-tables' parent.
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
// Suggestions for unknown keys.

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// A key put in the wrong section is best answered with the same name elsewhere; otherwise the
// nearest candidate by edit distance (ties: the first in file order).
std::string suggestion(const std::string& wrong, const std::vector<std::string>& candidates) {
  const std::string leaf = leafOf(wrong);
  for (const auto& c : candidates) {
    if (c != wrong && leafOf(c) == leaf && wrong.find('.') != std::string::npos) return c;
  }
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(wrong, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::vector<std::string> allKeys() {
  std::vector<std::string> k;
  for (const auto& b : bindings()) k.push_back(b.key);
  return k;
}

std::string unknownKeyMessage(const std::string& key, const std::string& where) {
  return "unknown key '" + key + "' in " + where + " (did you mean '" + suggestion(key, allKeys()) +
         "'?)";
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
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Loading a file.

std::string location(const std::string& file, const toml::source_region& r) {
  if (r.begin.line == 0) return file;
  return file + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

const char* typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "date/time";
    default:
      return "none";
  }
}

std::string nodeText(const toml::node& n) {
  if (n.is_table()) return "{...}";
  if (const auto* s = n.as_string()) return tomlString(s->get());
  std::ostringstream os;
  n.visit([&os](const auto& v) { os << v; });
  return os.str();
}

// Assigns one TOML value to its field; returns the problem, or an empty string.
std::string assignNode(const Binding& b, const toml::node& n, PlateLoadConfig& c,
                       const std::string& where) {
  const std::string head = b.key + " " + b.unit + " = " + nodeText(n) + " in " + where;
  auto wrongType = [&](const char* expected) {
    return head + " has the wrong type (" + typeName(n) + "): expected " + expected;
  };
  switch (kindOf(b)) {
    case FieldKind::Double:
      if (const auto* f = n.as_floating_point()) {
        *doubleRef(b, c) = f->get();
      } else if (const auto* i = n.as_integer()) {
        *doubleRef(b, c) = static_cast<double>(i->get());
      } else {
        return wrongType("a number");
      }
      return {};
    case FieldKind::Int: {
      const auto* i = n.as_integer();
      if (i == nullptr) return wrongType("an integer");
      const std::int64_t v = i->get();
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
        return head + " is out of range: allowed an integer in [" +
               std::to_string(std::numeric_limits<int>::min()) + ", " +
               std::to_string(std::numeric_limits<int>::max()) + "]";
      }
      c.*std::get<int PlateLoadConfig::*>(b.field) = static_cast<int>(v);
      return {};
    }
    case FieldKind::UInt64: {
      const auto* i = n.as_integer();
      if (i == nullptr) return wrongType("an integer");
      if (i->get() < 0) return head + " is out of range: allowed an integer >= 0";
      c.*std::get<std::uint64_t PlateLoadConfig::*>(b.field) = static_cast<std::uint64_t>(i->get());
      return {};
    }
    case FieldKind::String: {
      const auto* s = n.as_string();
      if (s == nullptr) return wrongType("a string");
      c.*std::get<std::string PlateLoadConfig::*>(b.field) = s->get();
      return {};
    }
  }
  return {};
}

// A problem found in a file, at its position (toml++ tables iterate in key order, so problems
// are sorted back into file order before they are reported).
struct FileProblem {
  toml::source_position at;
  std::string message;
};

void walkTable(const toml::table& t, const std::string& prefix, const std::string& file,
               PlateLoadConfig& c, std::vector<FileProblem>& problems) {
  for (const auto& [k, node] : t) {
    const std::string path =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const toml::source_region& src = k.source().begin.line != 0 ? k.source() : node.source();
    const std::string where = location(file, src);
    auto add = [&problems, &src](std::string m) { problems.push_back({src.begin, std::move(m)}); };
    const Binding* b = findBinding(path);
    if (b != nullptr) {
      if (std::string p = assignNode(*b, node, c, where); !p.empty()) add(std::move(p));
    } else if (node.is_table()) {
      if (isSection(path)) {
        walkTable(*node.as_table(), path, file, c, problems);
      } else {
        add("unknown section '" + path + "' in " + where + " (did you mean '" +
            suggestion(path, sections()) + "'?)");
      }
    } else if (isSection(path)) {
      add("'" + path + "' in " + where + " is a section, not a key: write [" + path +
          "] and its keys below it");
    } else if (path == "materials.walls.density") {
      add("unknown key '" + path + "' in " + where +
          " (the walls are fixed: they have no density)");
    } else {
      add(unknownKeyMessage(path, where));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Overrides.

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// Parses and assigns one override; returns the problem, or an empty string.
std::string overrideProblem(PlateLoadConfig& c, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) {
    return "override '" + assignment + "' is not of the form key=value (e.g. loading.F_max=10000)";
  }
  const std::string key = trim(assignment.substr(0, eq));
  const std::string text = trim(assignment.substr(eq + 1));
  const Binding* b = findBinding(key);
  if (b == nullptr) {
    if (isSection(key)) {
      return "override '" + assignment + "': '" + key + "' is a section, not a key";
    }
    return unknownKeyMessage(key, "override '" + assignment + "'");
  }
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const std::string head = "override " + b->key + " " + b->unit + ": cannot parse '" + text + "'";
  switch (kindOf(*b)) {
    case FieldKind::Double: {
      double v = 0.0;
      const auto res = std::from_chars(first, last, v);
      if (res.ec == std::errc::result_out_of_range) return head + ": out of the range of a double";
      if (res.ec != std::errc() || res.ptr != last || text.empty()) return head + " as a number";
      *doubleRef(*b, c) = v;
      return {};
    }
    case FieldKind::Int: {
      int v = 0;
      const auto res = std::from_chars(first, last, v);
      if (res.ec == std::errc::result_out_of_range) return head + ": out of the range of an int";
      if (res.ec != std::errc() || res.ptr != last || text.empty()) return head + " as an integer";
      c.*std::get<int PlateLoadConfig::*>(b->field) = v;
      return {};
    }
    case FieldKind::UInt64: {
      std::uint64_t v = 0;
      const auto res = std::from_chars(first, last, v);
      if (res.ec == std::errc::result_out_of_range) return head + ": out of range";
      if (res.ec != std::errc() || res.ptr != last || text.empty()) {
        return head + " as an integer >= 0";
      }
      c.*std::get<std::uint64_t PlateLoadConfig::*>(b->field) = v;
      return {};
    }
    case FieldKind::String:
      c.*std::get<std::string PlateLoadConfig::*>(b->field) = text;
      return {};
  }
  return {};
}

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

bool bedding(Checker& ck, const std::string& key, double v, bool dashpot) {
  if (std::isnan(v)) return true;  // unset
  if (dashpot) {
    if (std::isfinite(v) && v != 0.0) return true;
    ck.fail(key, v, "finite > 0, negative (off) or nan (unset)");
  } else {
    if (std::isfinite(v) && v > 0.0) return true;
    ck.fail(key, v, "finite > 0 or nan (unset)");
  }
  return false;
}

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
    ck.fail("loading.din_steps", std::to_string(c.din_steps),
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
            "> loading.din_preload = " + formatValue(c.din_preload) + " (the test loads above its preload)");
  } else if (steps_ok && !(c.din_sigma_max / c.din_steps > c.din_preload && c.din_sigma_max / 4.0 > c.din_preload)) {
    const double need = std::max(c.din_steps, 4) * c.din_preload;
    ck.fail("loading.din_sigma_max", c.din_sigma_max,
            "> max(loading.din_steps, 4) x loading.din_preload = " + formatValue(need) +
                " (the first load step and the unloading to 25 % must lie above the preload)");
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::vector<ConfigKeyInfo> configKeys() {
  const PlateLoadConfig defaults{};
  std::vector<ConfigKeyInfo> keys;
  for (const auto& b : bindings()) {
    keys.push_back({b.key, b.unit, b.description, valueText(b, defaults)});
  }
  return keys;
}

PlateLoadConfig loadPlateLoadConfig(const std::filesystem::path& file, PlateLoadConfig base) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file)) {
    throw IoError("cannot read the config file '" + name + "'");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("cannot read the config file '" + name + "'");

  toml::table root;
  try {
    root = toml::parse(text.str(), name);
  } catch (const toml::parse_error& e) {
    throw InputError(
        {location(name, e.source()) + ": TOML syntax error: " + std::string(e.description())});
  }
  std::vector<FileProblem> found;
  walkTable(root, "", name, base, found);
  std::stable_sort(found.begin(), found.end(), [](const FileProblem& a, const FileProblem& b) {
    return a.at.line != b.at.line ? a.at.line < b.at.line : a.at.column < b.at.column;
  });
  Problems problems;
  for (auto& f : found) problems.add(std::move(f.message));
  problems.throwIfAny();
  return base;
}

void applyOverride(PlateLoadConfig& c, const std::string& assignment) {
  PlateLoadConfig next = c;
  if (std::string p = overrideProblem(next, assignment); !p.empty()) throw InputError({p});
  c = std::move(next);
}

void applyOverrides(PlateLoadConfig& c, const std::vector<std::string>& assignments) {
  PlateLoadConfig next = c;
  Problems problems;
  for (const auto& a : assignments) {
    if (std::string p = overrideProblem(next, a); !p.empty()) problems.add(p);
  }
  problems.throwIfAny();
  c = std::move(next);
}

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
  const bool porosity_ok = ck.openInterval("particles.porosity_estimate", c.porosity_estimate, 0.0, 1.0);
  // Sizes the broadphase must span: each at most kMaxSpanInRadii smallest radii.
  if (rmin_ok) {
    const double span = kMaxSpanInRadii * c.r_min;
    for (const auto& [key, v] : {std::pair<const char*, double>{"geometry.box_size", c.box_size},
                                 {"geometry.tile_height", c.tile_height},
                                 {"geometry.wall_thickness", c.wall_thickness},
                                 {"particles.layer_thickness", c.layer_thickness}}) {
      if (std::isfinite(v) && v > span) {
        ck.fail(key, v,
                "at most " + formatValue(kMaxSpanInRadii) + " particles.r_min = " + formatValue(span) +
                    " m (the sweep-and-prune broadphase quantises its domain into 2^32 cells; beyond this a cell "
                    "exceeds 1e-3 r_min)");
      }
    }
  }
  // The particle count the configuration asks for must fit this machine.
  if (box_ok && rmin_ok && rmax_ok && porosity_ok && std::isfinite(c.layer_thickness) && c.layer_thickness > 0.0) {
    const double n = estimatedParticleCount(c);
    const double memory = physicalMemory();
    const bool side_by_side = c.scenario_jobs >= 2;
    const double per_particle = side_by_side ? kBytesPerParticleSideBySide : kBytesPerParticle;
    const double by_memory = memory > 0.0 ? memory / per_particle : kMaxParticlesHard;
    const double limit = std::min(kMaxParticlesHard, by_memory);
    if (!(n <= limit)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g", n);
      problems.add("particles.layer_thickness x geometry.box_size^2 with r in [particles.r_min, particles.r_max] "
                   "gives about " + std::string(buf) + " particles: allowed at most " + formatValue(std::floor(limit)) +
                   (limit == by_memory && memory > 0.0
                        ? " (this machine's " + formatValue(std::round(memory / 1e8) / 10) + " GB of memory at ~" +
                              (side_by_side ? std::string("18 kB per particle with output.scenario_jobs = 2 (measured: "
                                                          "997 MB for the paper preset's 56,928); 8 kB with 1")
                                            : std::string("8 kB per particle, measured: 426 MB for the paper preset's 55,092")) +
                              ")"
                        : " (32-bit body ids and broadphase handles)"));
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
    if (!rheology::validPoisson(m->poisson)) ck.fail(s + ".poisson", m->poisson, rheology::kPoissonRange);
    ck.nonNegative(s + ".friction", m->friction);
    ck.nonNegative(s + ".rolling_friction", m->rolling_friction);
  }
  ck.nonNegative("particles.deposition_friction", c.deposition_friction);
  ck.nonNegative("particles.deposition_rolling_friction", c.deposition_rolling_friction);
  if (!parseRollingModel(c.rolling_model))
    ck.fail("materials.rolling_model", "\"" + c.rolling_model + "\"", "yade, epsd2 or none");
  if (c.face_radius != "hertz" && c.face_radius != "yade")
    ck.fail("materials.face_radius", "\"" + c.face_radius + "\"", "hertz or yade");
  ck.nonNegative("materials.kr", c.kr);
  ck.nonNegative("materials.ktw", c.ktw);
  ck.nonNegative("materials.eta", c.eta);

  // [plate]
  if (c.plate_mesh.empty()) ck.fail("plate.mesh", "\"\"", "a non-empty path");
  ck.positive("plate.mass", c.plate_mass);
  if (c.plate_dofs != "guided" && c.plate_dofs != "free" && c.plate_dofs != "vertical")
    ck.fail("plate.dofs", "\"" + c.plate_dofs + "\"", "guided, free or vertical");
  if (ck.positive("plate.diameter", c.plate_diameter) && box_ok &&
      !(c.plate_diameter < c.box_size)) {
    ck.fail(
        "plate.diameter", c.plate_diameter,
        "< geometry.box_size = " + formatValue(c.box_size) + " (the plate must fit the funnel)");
  }

  // [foundation]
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

  // [loading], [time]
  const bool ramp = c.protocol == "ramp";
  const bool din = c.protocol == "din18134";
  if (!ramp && !din) ck.fail("loading.protocol", "\"" + c.protocol + "\"", "ramp or din18134");
  ck.nonNegative("loading.F_max", c.F_max);
  const bool ramp_ok = ck.positive("loading.ramp_time", c.ramp_time);
  if (din) validateDin(ck, c);
  ck.positive("time.gravity", c.gravity);
  const bool tp_ok = ck.positive("time.t_plate", c.t_plate);
  const bool tr_ok = ck.finite("time.t_ref", c.t_ref);
  // din18134 ends where its schedule ends: t_end is the ramp protocol's only.
  const bool te_ok = !din && ck.finite("loading.t_end", c.t_end);
  const std::string order = " (times must be ordered 0 < t_plate < t_ref < t_end)";
  if (tp_ok && tr_ok && !(c.t_ref > c.t_plate)) {
    ck.fail("time.t_ref", c.t_ref, "> time.t_plate = " + formatValue(c.t_plate) + order);
  }
  if (tr_ok && te_ok) {
    if (!(c.t_end > c.t_ref)) {
      ck.fail("loading.t_end", c.t_end, "> time.t_ref = " + formatValue(c.t_ref) + order);
    } else if (ramp_ok && !(c.t_end >= c.t_ref + c.ramp_time)) {
      ck.fail("loading.t_end", c.t_end,
              ">= time.t_ref + loading.ramp_time = " + formatValue(c.t_ref + c.ramp_time) +
                  " (the load must reach F_max before the end)");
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

std::string toToml(const PlateLoadConfig& c) {
  std::vector<std::pair<std::string, std::string>> lines;  // "key = value", comment
  std::size_t width = 0;
  for (const auto& b : bindings()) {
    lines.emplace_back(leafOf(b.key) + " = " + valueText(b, c), b.unit + " " + b.description);
    width = std::max(width, lines.back().first.size());
  }
  std::string out =
      "# subgrade plate-load test configuration (paper 2.3, Table 1): every key, SI units.\n"
      "# Comments give the unit and meaning; values print in shortest exact form.\n";
  std::string section;
  const auto& table = bindings();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::string sec = sectionOf(table[i].key);
    if (sec != section) {
      out += "\n[" + sec + "]\n";
      section = sec;
    }
    out += lines[i].first + std::string(width + 2 - lines[i].first.size(), ' ') + "# " +
           lines[i].second + "\n";
  }
  return out;
}

std::string configFingerprint(const PlateLoadConfig& c) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  auto feed = [&h](const std::string& s) {
    for (const char ch : s) {
      h ^= static_cast<unsigned char>(ch);
      h *= 1099511628211ull;  // FNV-1a 64 prime
    }
  };
  for (const auto& b : bindings()) feed(b.key + " = " + valueText(b, c) + "\n");
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::optional<rheology::RollingModel> parseRollingModel(const std::string& name) {
  for (auto m : {rheology::RollingModel::YadeMindlin, rheology::RollingModel::Epsd2, rheology::RollingModel::None})
    if (name == rheology::rollingModelName(m)) return m;
  return std::nullopt;
}

rheology::RollingParams rollingParams(const PlateLoadConfig& c) {
  rheology::RollingParams r;
  r.model = parseRollingModel(c.rolling_model).value_or(rheology::RollingModel::YadeMindlin);
  r.kr = c.kr;
  r.ktw = c.ktw;
  r.eta = c.eta;
  return r;
}

}  // namespace subgrade::scenarios
