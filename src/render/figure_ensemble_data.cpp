// The data of the sweep figures: sweep.csv, the ensembles of seeds, the ramps of the time series
// and their statistics on a common load grid.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "io/csv_reader.hpp"
#include "io/result_schema.hpp"
#include "render/figure_sweep.hpp"

namespace subgrade::render {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Beyond this many bad fields the rest are counted, not listed.
constexpr int kMaxListed = 5;

// One CSV line split at commas; a field in double quotes may hold commas and "" for a quote.
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        cur.push_back('"');
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur.push_back(c);
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto a = s.find_first_not_of(" \t");
    const auto b = s.find_last_not_of(" \t");
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

bool parseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(first, s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && std::isfinite(v);
}

bool isOutputColumn(const std::string& c) {
  for (const char* sc : kSweepScenarios)
    if (c.rfind(std::string(sc) + ".", 0) == 0) return true;
  return false;
}

// "# units: particles.seed [-], foundation.k1 [N/m]" -> {particles.seed: -, foundation.k1: N/m}
void parseUnits(const std::string& line, std::map<std::string, std::string>& units) {
  const auto at = line.find("units:");
  if (at == std::string::npos) return;
  std::string rest = line.substr(at + 6);
  std::size_t pos = 0;
  while (pos < rest.size()) {
    const auto open = rest.find('[', pos);
    if (open == std::string::npos) break;
    const auto close = rest.find(']', open);
    if (close == std::string::npos) break;
    std::string key = rest.substr(pos, open - pos);
    const auto a = key.find_first_not_of(" ,\t");
    const auto b = key.find_last_not_of(" \t");
    if (a != std::string::npos)
      units[key.substr(a, b - a + 1)] = rest.substr(open + 1, close - open - 1);
    pos = close + 1;
  }
}

}  // namespace

std::string sweepOutputColumn(const std::string& scenario, SweepOutput out) {
  switch (out) {
    case SweepOutput::SettlementFMax:
      return scenario + ".settlement_F_max_m";
    case SweepOutput::SettlementEnd:
      return scenario + ".settlement_end_m";
    case SweepOutput::Ev2:
      return scenario + ".ev2_Pa";
  }
  return {};
}

int SweepTable::keyIndex(const std::string& key) const {
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k] == key) return static_cast<int>(k);
  return -1;
}

SweepTable readSweepTable(const fs::path& dir) {
  SweepTable table;
  table.dir = dir;
  const fs::path file = dir / "sweep.csv";
  const std::string name = file.string();
  Problems problems;
  if (!fs::is_regular_file(file)) {
    problems.add(name + ": file not found (write it with `plate-load collect " + dir.string() +
                 "`)");
    problems.throwIfAny();
  }
  std::ifstream f(file);
  if (!f) {
    problems.add(name + ": cannot be opened for reading");
    problems.throwIfAny();
  }
  std::string line;
  std::vector<std::string> header;
  long line_no = 0;
  while (std::getline(f, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      parseUnits(line, table.units);
      continue;
    }
    header = splitFields(line);
    break;
  }
  if (header.empty()) {
    problems.add(name + ": no header line (expected row,name,folder,status,exit_code,...)");
    problems.throwIfAny();
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < header.size(); ++k) index[header[k]] = k;
  std::vector<std::string> required = {"row", "name", "folder", "status"};
  for (const char* sc : kSweepScenarios)
    for (SweepOutput o : kSweepOutputs) required.push_back(sweepOutputColumn(sc, o));
  for (const auto& c : required)
    if (!index.count(c)) problems.add(name + ": missing column '" + c + "' in the header");
  problems.throwIfAny();
  static const std::set<std::string> kNotKeys = {"row",    "name",      "folder",
                                                 "status", "exit_code", "wall_s"};
  std::vector<std::size_t> key_cols;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (kNotKeys.count(header[k]) || isOutputColumn(header[k])) continue;
    table.keys.push_back(header[k]);
    key_cols.push_back(k);
  }
  int bad = 0;
  const auto report = [&](const std::string& p) {
    if (bad++ < kMaxListed) problems.add(name + ": line " + std::to_string(line_no) + ": " + p);
  };
  while (std::getline(f, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto fields = splitFields(line);
    if (fields.size() != header.size()) {
      report(std::to_string(fields.size()) + " fields, the header has " +
             std::to_string(header.size()));
      continue;
    }
    SweepRun run;
    const auto& row_s = fields[index["row"]];
    double row = 0.0;
    if (!parseNumber(row_s, row) || row < 1.0 || row != std::floor(row) || row > 1e9) {
      report("column 'row': '" + row_s + "' is not a row number (allowed: integer >= 1)");
    } else {
      run.row = static_cast<int>(row);
    }
    run.name = fields[index["name"]];
    run.folder = fields[index["folder"]];
    run.status = fields[index["status"]];
    if (run.status != "ok" && run.status != "failed" && run.status != "missing")
      report("column 'status': '" + run.status + "' is unknown (allowed: ok, failed, missing)");
    if (run.status == "ok" && run.folder.empty()) report("column 'folder' is empty for an ok run");
    for (std::size_t k : key_cols) run.values.push_back(fields[k]);
    for (std::size_t s = 0; s < kSweepScenarios.size(); ++s) {
      for (std::size_t o = 0; o < kSweepOutputs.size(); ++o) {
        const std::string col = sweepOutputColumn(kSweepScenarios[s], kSweepOutputs[o]);
        const auto& v = fields[index[col]];
        double x = kNaN;
        if (!v.empty() && !parseNumber(v, x)) {
          report("column '" + col + "': '" + v + "' is not a finite number (or empty)");
          x = kNaN;
        }
        run.outputs[s][o] = x;
      }
    }
    table.runs.push_back(std::move(run));
  }
  if (bad > kMaxListed) problems.add(name + ": " + std::to_string(bad - kMaxListed) + " more");
  if (problems.empty() && table.runs.empty()) problems.add(name + ": no rows");
  problems.throwIfAny();
  return table;
}

std::vector<std::vector<std::size_t>> sweepEnsembles(const SweepTable& table) {
  const int seed = table.keyIndex(kSeedKey);
  std::vector<std::vector<std::string>> group_keys;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t r = 0; r < table.runs.size(); ++r) {
    const SweepRun& run = table.runs[r];
    if (run.status != "ok") continue;
    std::vector<std::string> key = run.values;
    if (seed >= 0) key.erase(key.begin() + seed);
    const auto it = std::find(group_keys.begin(), group_keys.end(), key);
    if (it == group_keys.end()) {
      group_keys.push_back(key);
      groups.push_back({r});
    } else {
      groups[static_cast<std::size_t>(it - group_keys.begin())].push_back(r);
    }
  }
  return groups;
}

RampCurve readRampCurve(const fs::path& csv, Problems& problems) {
  using Ts = io::TimeSeriesCsv;
  const std::vector<std::string> names = {std::string(Ts::t), std::string(Ts::F),
                                          std::string(Ts::plate_settlement)};
  Problems own;
  auto cols = io::readNumericCsv(csv, names, own);
  RampCurve c;
  if (!own.empty()) {
    problems.addAll(own.items());
    return c;
  }
  const auto& F = cols[std::string(Ts::F)];
  const auto& s = cols[std::string(Ts::plate_settlement)];
  const double f_max = F.empty() ? 0.0 : *std::max_element(F.begin(), F.end());
  if (!(f_max > 0.0)) {
    problems.add(csv.string() + ": the load F never exceeds 0: no ramp to draw");
    return c;
  }
  double running = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < F.size(); ++k) {
    // Keep the loads non-decreasing (a dip of the controlled load would fold the curve back).
    running = std::max(running, F[k]);
    c.F.push_back(running);
    c.s.push_back(s[k]);
    if (F[k] >= f_max) break;
  }
  return c;
}

double settlementAtLoad(const RampCurve& c, double F) {
  if (c.F.empty() || F > c.F.back()) return kNaN;
  const auto it = std::lower_bound(c.F.begin(), c.F.end(), F);
  const auto k = static_cast<std::size_t>(it - c.F.begin());
  if (k == 0) return c.s.front();
  const double f0 = c.F[k - 1], f1 = c.F[k];
  const double w = (F - f0) / (f1 - f0);  // f0 < F <= f1
  return c.s[k - 1] + w * (c.s[k] - c.s[k - 1]);
}

SpreadStats spreadStats(const std::vector<double>& v) {
  SpreadStats st;
  double sum = 0.0;
  st.min = std::numeric_limits<double>::infinity();
  st.max = -st.min;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    ++st.n;
    sum += x;
    st.min = std::min(st.min, x);
    st.max = std::max(st.max, x);
  }
  if (st.n == 0) return {};
  st.mean = sum / st.n;
  double ss = 0.0;
  for (double x : v)
    if (std::isfinite(x)) ss += (x - st.mean) * (x - st.mean);
  st.sd = st.n > 1 ? std::sqrt(ss / (st.n - 1)) : 0.0;
  return st;
}

EnsembleBand ensembleBand(const std::string& scenario, const std::vector<RampCurve>& curves,
                          const std::vector<double>& at_f_max, int points) {
  EnsembleBand b;
  b.scenario = scenario;
  b.runs = static_cast<int>(curves.size());
  if (curves.empty() || points < 2) return b;
  double f_top = std::numeric_limits<double>::infinity();
  for (const auto& c : curves) f_top = std::min(f_top, c.F.empty() ? 0.0 : c.F.back());
  std::vector<double> at(curves.size());
  for (int j = 0; j < points; ++j) {
    const double F = f_top * j / (points - 1);
    for (std::size_t k = 0; k < curves.size(); ++k) at[k] = settlementAtLoad(curves[k], F);
    b.F.push_back(F);
    b.s.push_back(spreadStats(at));
  }
  b.at_F_max = spreadStats(at_f_max);
  if (b.at_F_max.n == 0) {
    for (std::size_t k = 0; k < curves.size(); ++k) at[k] = settlementAtLoad(curves[k], f_top);
    b.at_F_max = spreadStats(at);
  }
  return b;
}

}  // namespace subgrade::render
