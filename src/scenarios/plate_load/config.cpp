// The plate-load configuration: loading TOML files, command-line overrides, the TOML text and
// fingerprint of a configuration, and resetting sections to their defaults.
#include "scenarios/plate_load/config.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "scenarios/plate_load/config_keys.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

using namespace detail;

namespace {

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
  if (const auto* a = n.as_array()) {  // on one line, as written: [1.0e4, "x"]
    std::string t = "[";
    for (std::size_t i = 0; i < a->size(); ++i) t += (i ? ", " : "") + nodeText(*a->get(i));
    return t + "]";
  }
  std::ostringstream os;
  n.visit([&os](const auto& v) { os << v; });
  return os.str();
}

// Assigns a TOML array of numbers (no NaN) to an array key; returns the problem, or "".
template <class WrongType>
std::string assignArray(const Binding& b, const toml::node& n, PlateLoadConfig& c,
                        const std::string& head, const WrongType& wrongType) {
  const auto* a = n.as_array();
  const auto* legacy = n.as_string();
  if (legacy != nullptr && (b.key == "loading.cyclic_peaks" || b.key == "loading.cyclic_counts")) {
    // 0.4.0 wrote these as strings of numbers ("1e5, 2e5", "" for none): still read.
    std::string why;
    auto v = parseNumberList(legacy->get(), why);
    if (!v) return head + " is invalid (" + why + "): allowed an array of numbers, e.g. [1e5, 2e5]";
    *arrayRef(b, c) = std::move(*v);
    return {};
  }
  if (a == nullptr) return wrongType("an array of numbers, e.g. [1.0e4, 2.0e4]");
  std::vector<double> v;
  for (const toml::node& e : *a) {
    if (const auto* f = e.as_floating_point()) {
      v.push_back(f->get());
    } else if (const auto* i = e.as_integer()) {
      v.push_back(static_cast<double>(i->get()));
    } else {
      return head + " has an element of the wrong type (" + typeName(e) +
             "): allowed an array of numbers";
    }
    if (std::isnan(v.back())) return head + " has a nan element: allowed an array of numbers";
  }
  *arrayRef(b, c) = std::move(v);
  return {};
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
    case FieldKind::Choice: {
      const auto* s = n.as_string();
      if (s == nullptr) return wrongType("a string");
      if (!setChoice(b, c, s->get())) return head + " is invalid: allowed " + choicesAllowed(b);
      return {};
    }
    case FieldKind::Bool: {
      const auto* v = n.as_boolean();
      if (v == nullptr) return wrongType("a boolean (true or false)");
      c.*std::get<bool PlateLoadConfig::*>(b.field) = v->get();
      return {};
    }
    case FieldKind::DoubleArray:
      return assignArray(b, n, c, head, wrongType);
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
    case FieldKind::Choice:
      // The message validate() gave while the choices were strings: scripts match it.
      if (!setChoice(*b, c, text))
        return b->key + " " + b->unit + " = \"" + text + "\" is invalid: allowed " +
               choicesAllowed(*b);
      return {};
    case FieldKind::Bool:
      if (text != "true" && text != "false") return head + " as a boolean: allowed true or false";
      c.*std::get<bool PlateLoadConfig::*>(b->field) = text == "true";
      return {};
    case FieldKind::DoubleArray: {
      std::string why;
      auto v = parseNumberList(text, why);
      if (!v) return head + " as an array of numbers (" + why + "): allowed e.g. [1e4,2e4]";
      *arrayRef(*b, c) = std::move(*v);
      return {};
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Sources: the keys a file or the overrides of one call give.

// The keys a file gives, its sub-tables included (the file has no problems left).
std::vector<std::string> givenIn(const toml::table& t, const std::string& prefix) {
  std::vector<std::string> keys;
  for (const auto& [k, node] : t) {
    const std::string path =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (findBinding(path) != nullptr) {
      keys.push_back(path);
    } else if (const auto* sub = node.as_table()) {
      for (std::string& s : givenIn(*sub, path)) keys.push_back(std::move(s));
    }
  }
  return keys;
}

bool contains(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

void forget(std::vector<std::string>& keys, const std::string& key) {
  keys.erase(std::remove(keys.begin(), keys.end(), key), keys.end());
}

// Records the keys one source gave (in `layer`, assigned to c) and settles the keys that exclude
// each other (config.hpp's head): within the source both stay recorded for validate() to report;
// one of a pair replaces the earlier sources' other. Then resolves sigma_max into F_max.
void finishSource(PlateLoadConfig& c, const std::vector<std::string>& layer) {
  // A NaN alternative (kb1 = nan, as a preset writes it) is not given.
  auto given = [&c, &layer](const std::string& key) {
    if (!contains(layer, key)) return false;
    const Binding* b = findBinding(key);
    const FieldKind k = kindOf(*b);
    return (k != FieldKind::Double && k != FieldKind::DoubleArray) || !isUnset(*b, c);
  };
  for (const ExclusivePair& p : kExclusivePairs) {
    const bool direct = given(p.direct), alternative = given(p.alternative);
    if (direct && !alternative) {
      unset(*findBinding(p.alternative), c);
      forget(c.given_keys, p.alternative);
    } else if (alternative && !direct) {
      forget(c.given_keys, p.direct);  // its value stays, unused
    }
  }
  for (const std::string& key : layer) {
    if (!given(key)) {
      forget(c.given_keys, key);
    } else if (!contains(c.given_keys, key)) {
      c.given_keys.push_back(key);
    }
  }
  if (!std::isnan(c.sigma_max)) c.F_max = c.sigma_max * plateArea(c);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::vector<ConfigKeyInfo> configKeys() {
  const PlateLoadConfig defaults{};
  std::vector<ConfigKeyInfo> keys;
  for (const auto& b : bindings()) {
    keys.push_back({b.key, b.unit, b.description, valueText(b, defaults), b.printed});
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
  finishSource(base, givenIn(root, ""));
  return base;
}

void applyOverride(PlateLoadConfig& c, const std::string& assignment) {
  applyOverrides(c, {assignment});
}

void applyOverrides(PlateLoadConfig& c, const std::vector<std::string>& assignments) {
  PlateLoadConfig next = c;
  Problems problems;
  std::vector<std::string> layer;
  for (const auto& a : assignments) {
    if (std::string p = overrideProblem(next, a); !p.empty()) problems.add(p);
    layer.push_back(trim(a.substr(0, a.find('='))));
  }
  problems.throwIfAny();
  finishSource(next, layer);
  c = std::move(next);
}

bool inSections(std::string_view key, std::span<const std::string_view> sections) {
  return std::any_of(sections.begin(), sections.end(), [key](std::string_view s) {
    return key.size() > s.size() && key.compare(0, s.size(), s) == 0 && key[s.size()] == '.';
  });
}

PlateLoadConfig withSectionsReset(const PlateLoadConfig& c,
                                  std::span<const std::string_view> sections) {
  const PlateLoadConfig defaults{};
  PlateLoadConfig t = c;
  for (const Binding& b : bindings()) {
    if (inSections(b.key, sections)) copyField(b, t, defaults);
  }
  // As a source giving the defaults would: a sigma_max kept sets F_max from the plate's diameter.
  if (!std::isnan(t.sigma_max)) t.F_max = t.sigma_max * plateArea(t);
  return t;
}

namespace {

// The key whose value replaces b's (foundation.kb1 for foundation.k1) when that key is set, else
// nullptr: b's own value is then unused.
const char* replacedBy(const Binding& b, const PlateLoadConfig& c) {
  for (const ExclusivePair& p : kExclusivePairs) {
    if (b.key != p.direct) continue;
    const Binding* alt = findBinding(p.alternative);
    if (alt->printed && !isUnset(*alt, c)) return p.alternative;
  }
  return nullptr;
}

}  // namespace

std::string toToml(const PlateLoadConfig& c) {
  std::vector<std::pair<std::string, std::string>> lines;  // "key = value", comment
  std::size_t width = 0;
  std::vector<const Binding*> printed;
  for (const auto& b : bindings()) {
    if (!b.printed) continue;
    printed.push_back(&b);
    // An unused per-tile value is left out (commented), so that the file read back gives one key
    // of the pair, as validate() requires, and the same configuration (configFingerprint).
    if (const char* by = replacedBy(b, c)) {
      lines.emplace_back("# " + leafOf(b.key) + " not written: " + leafOf(by) + " gives it",
                         b.unit + " " + b.description);
    } else {
      lines.emplace_back(leafOf(b.key) + " = " + valueText(b, c), b.unit + " " + b.description);
    }
    width = std::max(width, lines.back().first.size());
  }
  std::string out =
      "# subgrade plate-load test configuration (paper 2.3, Table 1): every key, SI units.\n"
      "# Comments give the unit and meaning; values print in shortest exact form.\n";
  std::string section;
  for (std::size_t i = 0; i < printed.size(); ++i) {
    const std::string sec = sectionOf(printed[i]->key);
    if (sec != section) {
      out += "\n[" + sec + "]\n";
      section = sec;
    }
    out += lines[i].first + std::string(width + 2 - lines[i].first.size(), ' ') + "# " +
           lines[i].second + "\n";
  }
  return out;
}

namespace {

// The paper's value as a key's description gives it: "(paper: X)", "(Table 1: X)", "(paper's
// values imply X)" or "not in the paper"; empty where it says nothing.
std::string papersValue(const std::string& description) {
  for (const char* open : {"(paper: ", "(Table 1: ", "(paper's values imply "}) {
    const std::size_t at = description.find(open);
    if (at == std::string::npos) continue;
    const std::size_t from = at + std::string_view(open).size();
    std::string v = description.substr(from, description.find(')', from) - from);
    if (std::string_view(open) == "(paper's values imply ") v = "implied: " + v;
    return v;
  }
  return description.find("not in the paper") != std::string::npos ? "not in the paper" : "";
}

// Text for a Markdown table cell: '|' escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (const char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

std::string configReferenceMarkdown() {
  std::string out =
      "# Configuration reference\n\n"
      "<!-- Generated by `plate-load --config-reference > docs/config-reference.md` from the\n"
      "     bindings table (src/scenarios/plate_load/config_keys.cpp); do not edit by hand. -->\n\n"
      "Every key of a plate-load configuration file (TOML) and of `--set section.key=value`, in "
      "file order, with its unit (SI), the default (`PlateLoadConfig{}`, the paper's test) and the "
      "paper's value where the table names one. Presets (assets/presets/) and config files give "
      "some of them; the rest keep these defaults. Keys that exclude each other: a per-tile "
      "value and its bedding modulus (`foundation.k1` and `kb1`, `c1` and `cb1`, `k2` and `kb2`, "
      "`c2` and `cb2`; for the Kelvin chain `chain_k0` and `chain_kb0`, `chain_c0` and "
      "`chain_cb0`, "
      "`chain_k` and `chain_kb`, `chain_c` and `chain_cb`), and `loading.F_max` and "
      "`loading.sigma_max`: one of each pair per file or "
      "command line. A config.toml written by a run holds every key but the input-only ones, and "
      "leaves out a per-tile value whose bedding modulus is set.\n";
  std::string section;
  for (const auto& k : configKeys()) {
    const std::string sec = k.key.substr(0, k.key.rfind('.'));
    if (sec != section) {
      out += "\n## [" + sec +
             "]\n\n| Key | Unit | Default | Paper | Description |\n|---|---|---|---|"
             "---|\n";
      section = sec;
    }
    out += "| `" + k.key + "` | " + cell(k.unit) + " | `" + cell(k.default_value) + "` | " +
           cell(papersValue(k.description)) + " | " + cell(k.description) +
           (k.printed ? "" : " (an input only: not written to config.toml)") + " |\n";
  }
  return out;
}

std::string configFingerprint(const PlateLoadConfig& c) {
  static const PlateLoadConfig defaults{};
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  auto feed = [&h](const std::string& s) {
    for (const char ch : s) {
      h ^= static_cast<unsigned char>(ch);
      h *= 1099511628211ull;  // FNV-1a 64 prime
    }
  };
  for (const auto& b : bindings()) {
    if (!b.printed) continue;
    // particles.packing came after the fingerprints of existing folders: at its default ("") it
    // is left out, so that those folders and their settled.ckpt keep their keys.
    if (b.key == "particles.packing" && c.packing.empty()) continue;
    // The rest criterion came later too: with settle_until = "time" its keys change nothing.
    if (c.settle_until == SettleUntil::Time &&
        (b.key == "particles.settle_until" || b.key.rfind("particles.rest_", 0) == 0))
      continue;
    // particles.strike_off came later as well: at its default (0) it is left out.
    if (b.key == "particles.strike_off" && c.strike_off == 0.0) continue;
    // The Kelvin-chain keys came after them too: at their defaults they are left out as well.
    if ((b.key == "foundation.model" || b.key.starts_with("foundation.chain_")) &&
        valueText(b, c) == valueText(b, defaults))
      continue;
    // The cyclic schedule's arrays were strings in 0.4.0: empty, they hash as the "" they were.
    if ((b.key == "loading.cyclic_peaks" || b.key == "loading.cyclic_counts") &&
        arrayValue(b, c).empty()) {
      feed(b.key + " = \"\"\n");
      continue;
    }
    // An unused per-tile value (its bedding modulus is set) counts as its default: toToml()
    // leaves it out, and the file read back has the default there.
    feed(b.key + " = " + valueText(b, replacedBy(b, c) ? defaults : c) + "\n");
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace subgrade::scenarios
