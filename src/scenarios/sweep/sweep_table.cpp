// Sweep tables: parsing, the row names and the validation of every row's configuration.
#include "scenarios/sweep/sweep_table.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "scenarios/plate_load/run.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios::sweep {

namespace {

constexpr const char* kDescription = "description";
constexpr const char* kPreset = "preset";
constexpr const char* kConfig = "config";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitFields(const std::string& line, bool csv) {
  std::vector<std::string> out;
  if (csv) {
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) out.push_back(trim(field));
    if (!line.empty() && line.back() == ',') out.emplace_back();
  } else {
    std::istringstream in(line);
    std::string field;
    while (in >> field) out.push_back(field);
  }
  return out;
}

/// Edit distance, for the nearest known key of an unknown column.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearestKey(const std::string& column, const std::vector<ConfigKeyInfo>& keys) {
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& k : keys) {
    const size_t d = editDistance(column, k.key);
    if (d < best_d) best_d = d, best = k.key;
  }
  return best;
}

std::string columnList(const std::vector<std::string>& columns) {
  std::string s;
  for (const auto& c : columns) s += (s.empty() ? "" : " ") + c;
  return s;
}

/// The row's configuration: preset or config file, then the overrides, validated. Adds one
/// problem per fault, prefixed with `where`.
void buildConfig(SweepRow& r, const PresetResolver& presets, const std::string& where,
                 Problems& pr) {
  fs::path file;
  if (!r.preset.empty()) {
    file = presets(r.preset);
    if (file.empty()) {
      pr.add(where + "preset '" + r.preset + "' is unknown: allowed paper, quick, tiny");
      return;
    }
  } else {
    file = r.config;
  }
  try {
    r.cfg = loadPlateLoadConfig(file);
    applyOverrides(r.cfg, r.overrides);
  } catch (const InputError& e) {
    pr.addAll(e.problems(), where);
    return;
  } catch (const IoError& e) {
    pr.add(where + e.what());
    return;
  }
  const auto problems = validate(r.cfg);
  if (!problems.empty()) {
    pr.addAll(problems, where);
    return;
  }
  const auto dt_problems = timeStepProblems(r.cfg, true);
  if (!dt_problems.empty()) {
    pr.addAll(dt_problems, where);
    return;
  }
  r.specimen_fp = specimenFingerprint(r.cfg);
}

}  // namespace

bool SweepTable::isKeyColumn(int i) const {
  return i != description_column && i != preset_column && i != config_column;
}

std::vector<std::string> SweepTable::keys() const {
  std::vector<std::string> k;
  for (int i = 0; i < static_cast<int>(columns.size()); ++i)
    if (isKeyColumn(i)) k.push_back(columns[static_cast<size_t>(i)]);
  return k;
}

const SweepRow* SweepTable::findRow(int row) const {
  for (const auto& r : rows)
    if (r.row == row) return &r;
  return nullptr;
}

std::string hashedRowName(const std::vector<std::string>& columns,
                          const std::vector<std::string>& values, int description_column) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](const std::string& s) {
    for (const unsigned char ch : s) {
      h ^= ch;
      h *= 1099511628211ULL;
    }
  };
  for (size_t i = 0; i < columns.size() && i < values.size(); ++i) {
    if (static_cast<int>(i) == description_column) continue;
    add(columns[i] + "=" + values[i] + "\n");
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "r%08llx", static_cast<unsigned long long>(h >> 32));
  return buf;
}

bool isValidRowName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name == kReservedName) return false;
  if (!std::isalnum(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-' ||
           ch == '+';
  });
}

std::vector<std::string> plateLoadArguments(const SweepRow& row) {
  std::vector<std::string> a;
  if (!row.preset.empty())
    a = {"--preset", row.preset};
  else
    a = {"--config", row.config.string()};
  for (const auto& o : row.overrides) {
    a.push_back("--set");
    a.push_back(o);
  }
  return a;
}

SweepTable parseSweepTable(const std::string& text, const std::string& source,
                           const PresetResolver& presets) {
  Problems pr;
  SweepTable t;
  const std::vector<ConfigKeyInfo> keys = configKeys();
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool csv = false, have_header = false, header_ok = true;
  struct Pending {
    int line;
    std::vector<std::string> values;
  };
  std::vector<Pending> pending;
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    if (!have_header) {
      have_header = true;
      csv = line.find(',') != std::string::npos;
      t.columns = splitFields(line, csv);
      std::set<std::string> seen;
      for (int i = 0; i < static_cast<int>(t.columns.size()); ++i) {
        const std::string& c = t.columns[static_cast<size_t>(i)];
        const std::string where = source + ":" + std::to_string(line_no) + ": ";
        if (!seen.insert(c).second) {
          pr.add(where + "column '" + c + "' appears twice: allowed each key once");
          header_ok = false;
        }
        if (c == kDescription)
          t.description_column = i;
        else if (c == kPreset)
          t.preset_column = i;
        else if (c == kConfig)
          t.config_column = i;
        else if (std::none_of(keys.begin(), keys.end(),
                              [&](const ConfigKeyInfo& k) { return k.key == c; })) {
          pr.add(where + "column '" + c + "' is not a configuration key (did you mean '" +
                 nearestKey(c, keys) +
                 "'?): allowed description, preset, config or a key of plate-load --help");
          header_ok = false;
        }
      }
      if (t.preset_column >= 0 && t.config_column >= 0) {
        pr.add(source + ":" + std::to_string(line_no) +
               ": columns 'preset' and 'config' both given: allowed one of them");
        header_ok = false;
      }
      continue;
    }
    pending.push_back({line_no, splitFields(line, csv)});
  }
  if (!have_header) {
    pr.add(source +
           " has no header: allowed a line of column names (configuration keys, "
           "description, preset or config), then one run per line");
    pr.throwIfAny();
  }
  if (pending.empty())
    pr.add(source + " has no rows: allowed a header line, then one run per line");

  std::map<std::string, int> name_line;
  int row_no = 0;
  for (auto& p : pending) {
    const std::string where = source + ":" + std::to_string(p.line) + ": ";
    ++row_no;
    if (p.values.size() != t.columns.size()) {
      pr.add(where + std::to_string(p.values.size()) + " values for " +
             std::to_string(t.columns.size()) + " columns (" + columnList(t.columns) +
             "): allowed one value per column ('" + kUnsetValue + "' for the preset's value)");
      continue;
    }
    bool values_ok = true;
    for (const auto& v : p.values)
      if (v.find_first_of(",\"'") != std::string::npos) {
        pr.add(where + "value '" + v + "' holds ',' or a quote: allowed neither");
        values_ok = false;
      }
    if (!values_ok || !header_ok) continue;
    SweepRow r;
    r.row = row_no;
    r.line = p.line;
    r.values = p.values;
    for (int i = 0; i < static_cast<int>(t.columns.size()); ++i) {
      const std::string& v = r.values[static_cast<size_t>(i)];
      const bool unset = v.empty() || v == kUnsetValue;
      if (i == t.description_column) {
        if (!unset) r.name = v;
      } else if (i == t.preset_column) {
        if (!unset) r.preset = v;
      } else if (i == t.config_column) {
        if (!unset) r.config = v;
      } else if (!unset) {
        r.overrides.push_back(t.columns[static_cast<size_t>(i)] + "=" + v);
      }
    }
    if (r.preset.empty() && r.config.empty()) {
      if (t.config_column >= 0) {
        pr.add(where + "no config file given: allowed a TOML file in column 'config'");
        continue;
      }
      r.preset = kDefaultPreset;
    }
    if (r.name.empty()) r.name = hashedRowName(t.columns, r.values, t.description_column);
    if (!isValidRowName(r.name)) {
      pr.add(where + "description '" + r.name +
             "' cannot name a folder: allowed 1 to 100 of A-Z a-z 0-9 . _ + -, starting with a "
             "letter or digit, and not '" +
             kReservedName + "'");
      continue;
    }
    const auto [it, fresh] = name_line.emplace(r.name, p.line);
    if (!fresh) {
      if (t.description_column >= 0 &&
          r.values[static_cast<size_t>(t.description_column)] == r.name)
        pr.add(where + "description '" + r.name + "' repeats line " + std::to_string(it->second) +
               "'s: allowed a distinct description per row");
      else
        pr.add(where + "the same settings as line " + std::to_string(it->second) + " (name " +
               r.name + "): allowed distinct rows, or distinct descriptions");
      continue;
    }
    buildConfig(r, presets, where, pr);
    t.rows.push_back(std::move(r));
  }
  pr.throwIfAny();
  return t;
}

SweepTable readSweepTable(const fs::path& file, const PresetResolver& presets) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({"cannot read the sweep table " + file.string() + ": no such file"});
  std::ostringstream s;
  s << in.rdbuf();
  return parseSweepTable(s.str(), file.string(), presets);
}

}  // namespace subgrade::scenarios::sweep
