// The results of a sweep folder: each row's state and outputs, sweep.csv and ensemble.csv.
#include "scenarios/sweep/sweep_results.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/output_file.hpp"
#include "scenarios/plate_load/output_folder.hpp"
#include "scenarios/sweep/ensemble.hpp"
#include "scenarios/sweep/sweep_jobs.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::optional<nlohmann::json> readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

/// A number at a JSON path ("plate", "creep_m"), NaN when absent or not a number (NaN is
/// written as null).
double number(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return kNaN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : kNaN;
}

/// The header's leading columns: preset or config when present, then the swept keys.
std::vector<size_t> describingColumns(const SweepTable& t, bool with_seed) {
  std::vector<size_t> cols;
  if (t.preset_column >= 0) cols.push_back(static_cast<size_t>(t.preset_column));
  if (t.config_column >= 0) cols.push_back(static_cast<size_t>(t.config_column));
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.isKeyColumn(static_cast<int>(i)) && (with_seed || t.columns[i] != kSeedKey))
      cols.push_back(i);
  return cols;
}

std::string unitsLine(const SweepTable& t) {
  const auto info = configKeys();
  std::string s = "# units:";
  bool first = true;
  for (const auto& k : t.keys()) {
    std::string unit;
    for (const auto& i : info)
      if (i.key == k) unit = i.unit;
    s += (first ? " " : ", ") + k + " " + unit;
    first = false;
  }
  return s + "\n";
}

}  // namespace

const char* rowStatusName(RowStatus s) {
  switch (s) {
    case RowStatus::Ok:
      return "ok";
    case RowStatus::Failed:
      return "failed";
    case RowStatus::Missing:
      return "missing";
  }
  return "missing";
}

fs::path rowFolder(const fs::path& dir, const SweepRow& row) { return dir / "runs" / row.name; }

fs::path specimenFolder(const fs::path& dir, const SweepRow& row) {
  return dir / "specimens" / row.specimen_fp;
}

bool rowFinished(const fs::path& folder, const PlateLoadConfig& cfg) {
  for (const char* s : kScenarioNames)
    if (!fs::exists(folder / s / "summary.json")) return false;
  std::string why;
  const auto saved = savedConfig(folder / "config.toml", why);
  if (!saved) return false;
  // savedConfig gives the mesh path in canonical form, as a run compares it.
  PlateLoadConfig here = cfg;
  std::error_code ec;
  const fs::path mesh = fs::weakly_canonical(here.plate_mesh, ec);
  if (!ec) here.plate_mesh = mesh.string();
  return trajectoryFingerprint(*saved) == trajectoryFingerprint(here);
}

std::optional<TaskStatus> readTaskStatus(const fs::path& folder) {
  std::ifstream in(folder / kTaskStatusFile);
  if (!in) return std::nullopt;
  TaskStatus s;
  bool have_code = false;
  std::string key;
  while (in >> key) {
    if (key == "exit_code" && (in >> s.exit_code)) have_code = true;
    if (key == "wall_s") in >> s.wall_s;
  }
  if (!have_code) return std::nullopt;
  return s;
}

void writeTaskStatus(const fs::path& folder, const TaskStatus& s) {
  io::OutputFile f(folder / kTaskStatusFile);
  f.printf("exit_code %d\nwall_s %s\n", s.exit_code, csvNumber(s.wall_s).c_str());
  f.commit();
}

std::string lastLogLine(const fs::path& folder) {
  std::ifstream in(folder / kRowLog);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

RowResult readRowResult(const fs::path& folder, const PlateLoadConfig& cfg) {
  RowResult r;
  r.outputs.fill(kNaN);
  const auto task = readTaskStatus(folder);
  if (task) r.exit_code = task->exit_code;
  if (!rowFinished(folder, cfg)) {
    r.status = task && task->exit_code != 0 ? RowStatus::Failed : RowStatus::Missing;
    return r;
  }
  r.status = RowStatus::Ok;
  if (!r.exit_code) r.exit_code = 0;
  if (task) r.wall_s = task->wall_s;
  for (size_t s = 0; s < std::size(kScenarioNames); ++s) {
    double* out = r.outputs.data() + s * kOutputsPerScenario;
    if (const auto j = readJson(folder / kScenarioNames[s] / "summary.json")) {
      out[0] = number(*j, {"plate", "settlement_at_F_max_m"});
      out[1] = number(*j, {"plate", "settlement_end_m"});
      out[2] = number(*j, {"plate", "creep_m"});
      out[3] = number(*j, {"balance", "hold_mean_relative_error"});
      out[4] = number(*j, {"tiles_force_cv_under_plate"});
      out[8] = number(*j, {"plate", "settlement_at_F_max_from_seating_m"});
      out[9] = number(*j, {"layer", "porosity"});
    }
    if (const auto ev = readJson(folder / kScenarioNames[s] / "ev.json")) {
      out[5] = number(*ev, {"Ev1"});
      out[6] = number(*ev, {"Ev2"});
      out[7] = number(*ev, {"Ev2_Ev1"});
    }
  }
  return r;
}

std::string outputColumn(size_t i) {
  return std::string(kScenarioNames[i / kOutputsPerScenario]) + "." +
         kOutputNames[i % kOutputsPerScenario];
}

std::string csvNumber(double v) {
  if (std::isnan(v)) return {};
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string sweepCsv(const SweepTable& t, const std::vector<RowResult>& results) {
  std::ostringstream s;
  s << "# subgrade sweep results, " << t.rows.size()
    << " runs; SI units; '<key> [unit]' for swept keys:\n"
    << unitsLine(t);
  const auto cols = describingColumns(t, true);
  s << "row,name,folder,status,exit_code";
  for (const size_t c : cols) s << "," << t.columns[c];
  for (size_t i = 0; i < kOutputCount; ++i) s << "," << outputColumn(i);
  s << ",wall_s\n";
  for (size_t k = 0; k < t.rows.size(); ++k) {
    const SweepRow& row = t.rows[k];
    const RowResult& r = results[k];
    s << row.row << "," << row.name << ",runs/" << row.name << "," << rowStatusName(r.status) << ","
      << (r.exit_code ? std::to_string(*r.exit_code) : "");
    for (const size_t c : cols) s << "," << row.values[c];
    for (const double v : r.outputs) s << "," << csvNumber(v);
    s << "," << csvNumber(r.wall_s) << "\n";
  }
  return s.str();
}

std::string ensembleCsv(const SweepTable& t, const std::vector<RowResult>& results) {
  const auto groups = ensembleGroups(t);
  std::ostringstream s;
  s << "# subgrade ensemble statistics, " << groups.size()
    << " groups of rows differing only in particles.seed; rows not ok left out; sd: sample "
       "standard deviation (n-1); SI units\n"
    << unitsLine(t);
  int seed_col = -1;
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == kSeedKey) seed_col = static_cast<int>(i);
  const auto cols = describingColumns(t, false);
  s << "group,n_runs,seeds";
  for (const size_t c : cols) s << "," << t.columns[c];
  s << ",output,mean,sd,min,max\n";
  for (size_t g = 0; g < groups.size(); ++g) {
    std::vector<size_t> ok;
    for (const size_t k : groups[g])
      if (results[k].status == RowStatus::Ok) ok.push_back(k);
    if (ok.empty()) continue;
    std::string seeds;
    for (const size_t k : ok)
      if (seed_col >= 0)
        seeds += (seeds.empty() ? "" : ";") + t.rows[k].values[static_cast<size_t>(seed_col)];
    std::string lead = std::to_string(g + 1) + "," + std::to_string(ok.size()) + "," + seeds;
    for (const size_t c : cols) lead += "," + t.rows[groups[g].front()].values[c];
    for (size_t i = 0; i < kOutputCount; ++i) {
      std::vector<double> v;
      for (const size_t k : ok) v.push_back(results[k].outputs[i]);
      const EnsembleStats st = ensembleStats(v);
      s << lead << "," << outputColumn(i) << "," << csvNumber(st.mean) << "," << csvNumber(st.sd)
        << "," << csvNumber(st.min) << "," << csvNumber(st.max) << "\n";
    }
  }
  return s.str();
}

}  // namespace subgrade::scenarios::sweep
