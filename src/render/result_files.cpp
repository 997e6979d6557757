#include "render/result_files.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/csv_reader.hpp"
#include "io/result_schema.hpp"

namespace subgrade::render {

namespace fs = std::filesystem;

namespace {

// Beyond this many bad fields in one file the rest are counted, not listed.
constexpr int kMaxListed = 5;

bool isInteger(double v) { return std::abs(v - std::round(v)) == 0.0 && std::abs(v) < 1e15; }

using Columns = std::map<std::string, std::vector<double>>;

// A column that readNumericCsv was asked for (it is there when the file read without problems).
const std::vector<double>& column(const Columns& cols, std::string_view name) {
  return cols.at(std::string(name));
}

}  // namespace

SoftContactSeries readSoftContactCsv(const fs::path& csv) {
  Problems problems;
  using Csv = io::SoftContactCsv;
  const Columns cols = io::readNumericCsv(csv, io::columnNames(Csv::columns), problems);
  if (problems.empty()) {
    const auto& t = column(cols, Csv::t);
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (!(t[k] > t[k - 1])) {
        problems.add(csv.string() + ": column '" + std::string(Csv::t) +
                     "' must increase, but row " + std::to_string(k + 1) +
                     " has t = " + formatValue(t[k]) + " after t = " + formatValue(t[k - 1]));
        break;
      }
    }
    if (t.size() < 2) problems.add(csv.string() + ": needs at least two rows to draw curves");
  }
  problems.throwIfAny();
  return {column(cols, Csv::t),     column(cols, Csv::x_dem), column(cols, Csv::y_dem),
          column(cols, Csv::R_dem), column(cols, Csv::x_ref), column(cols, Csv::y_ref),
          column(cols, Csv::R_ref)};
}

namespace {

SceneInfo readScene(const fs::path& path, Problems& problems) {
  SceneInfo s;
  const std::string name = path.string();
  if (!fs::is_regular_file(path)) {
    problems.add(name + ": file not found");
    return s;
  }
  nlohmann::json j;
  try {
    std::ifstream f(path);
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    problems.add(name + ": not valid JSON (" + e.what() + ")");
    return s;
  }
  if (!j.is_object()) {
    problems.add(name + ": expected a JSON object");
    return s;
  }
  const auto number = [&](const nlohmann::json& obj, const std::string& key,
                          const std::string& shown, double& out, bool positive) {
    if (!obj.contains(key)) {
      problems.add(name + ": missing key '" + shown + "'");
    } else if (!obj[key].is_number()) {
      problems.add(name + ": '" + shown + "' must be a number, got " + obj[key].dump());
    } else {
      out = obj[key].get<double>();
      if (!std::isfinite(out) || (positive && !(out > 0.0))) {
        problems.add(name + ": '" + shown + "' = " + formatValue(out) + " must be " +
                     (positive ? "positive" : "finite"));
      }
    }
  };
  const auto integer = [&](const nlohmann::json& obj, const std::string& key,
                           const std::string& shown, int& out, int lo) {
    double v = 0.0;
    number(obj, key, shown, v, false);
    if (obj.contains(key) && obj[key].is_number()) {
      if (!isInteger(v) || v < lo || v > 1e6) {
        problems.add(name + ": '" + shown + "' = " + formatValue(v) + " must be an integer in " +
                     std::to_string(lo) + "..1000000");
      } else {
        out = static_cast<int>(v);
      }
    }
  };
  if (!j.contains("scenario") || !j["scenario"].is_string()) {
    problems.add(name + ": missing string 'scenario' (\"fixed\" or \"viscoelastic\")");
  } else {
    s.scenario = j["scenario"].get<std::string>();
    if (s.scenario != "fixed" && s.scenario != "viscoelastic") {
      problems.add(name + ": unknown scenario '" + s.scenario + "' (allowed: fixed, viscoelastic)");
    }
  }
  number(j, "box_size", "box_size", s.box_size, true);
  integer(j, "tiles_nx", "tiles_nx", s.tiles_nx, 1);
  integer(j, "tiles_ny", "tiles_ny", s.tiles_ny, 1);
  number(j, "tile_size", "tile_size", s.tile_size, true);
  number(j, "tile_height", "tile_height", s.tile_height, true);
  number(j, "tile_top_z", "tile_top_z", s.tile_top_z, false);
  number(j, "t", "t", s.t, false);
  if (j.contains("t_ref")) number(j, "t_ref", "t_ref", s.t_ref, false);
  number(j, "mean_diameter", "mean_diameter", s.mean_diameter, true);
  if (!j.contains("plate") || !j["plate"].is_object()) {
    problems.add(name + ": missing object 'plate'");
  } else {
    const auto& p = j["plate"];
    if (!p.contains("center") || !p["center"].is_array() || p["center"].size() != 3) {
      problems.add(name + ": 'plate.center' must be an array of 3 numbers");
    } else {
      for (int k = 0; k < 3; ++k) {
        const auto& e = p["center"][static_cast<std::size_t>(k)];
        if (!e.is_number() || !std::isfinite(e.get<double>())) {
          problems.add(name + ": 'plate.center' must be an array of 3 finite numbers, got " +
                       p["center"].dump());
          break;
        }
        s.plate_center[static_cast<std::size_t>(k)] = e.get<double>();
      }
    }
    number(p, "radius", "plate.radius", s.plate_radius, true);
    number(p, "thickness", "plate.thickness", s.plate_thickness, true);
    integer(p, "edges", "plate.edges", s.plate_edges, 3);
  }
  return s;
}

}  // namespace

namespace {

void readLoadSettlement(const fs::path& dir, LoadSettlementResult& out, Problems& problems) {
  using Csv = io::LoadSettlementCsv;
  const fs::path csv = dir / Csv::file;
  const Columns c = io::readNumericCsv(csv, io::columnNames(Csv::columns), problems);
  if (!c.empty()) {
    const auto &cycle = column(c, Csv::cycle), &branch = column(c, Csv::branch);
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      const double cy = cycle[k], br = branch[k];
      if (!(cy == 1.0 || cy == 2.0) || !(br == 0.0 || br == 1.0)) {
        problems.add(csv.string() + ": line " + std::to_string(k + 2) + ": cycle " +
                     formatValue(cy) + ", branch " + formatValue(br) +
                     " (allowed cycle 1 or 2, branch 0 or 1)");
        break;
      }
      out.readings.push_back({static_cast<int>(cy), static_cast<int>(br), column(c, Csv::sigma)[k],
                              column(c, Csv::settlement)[k], column(c, Csv::t)[k]});
    }
  }
  const fs::path ev = dir / "ev.json";
  const std::string name = ev.string();
  if (!fs::is_regular_file(ev)) {
    problems.add(name + ": file not found (it belongs to load_settlement.csv)");
    return;
  }
  nlohmann::json j;
  try {
    std::ifstream f(ev);
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    problems.add(name + ": not valid JSON (" + e.what() + ")");
    return;
  }
  if (!j.is_object() || !j.contains("complete") || !j["complete"].is_boolean()) {
    problems.add(name + ": expected an object with the boolean 'complete'");
    return;
  }
  out.complete = j["complete"].get<bool>();
  out.failed = j.value("failed", false);
  if (!out.complete) return;
  // A modulus may be null (JSON's NaN or infinity: a branch whose parabola does not rise).
  const auto number = [&](const nlohmann::json& o, const std::string& key, const std::string& shown,
                          double& v) {
    const bool modulus = key == "Ev" || key == "Ev2_Ev1";
    if (modulus && o.contains(key) && o[key].is_null()) {
      v = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    if (!o.contains(key) || !o[key].is_number() || !std::isfinite(o[key].get<double>())) {
      problems.add(name + ": '" + shown + "' must be a finite number");
      return;
    }
    v = o[key].get<double>();
  };
  for (const auto& [key, rec] :
       {std::pair<const char*, BranchFitRecord*>{"first_loading", &out.first},
        std::pair<const char*, BranchFitRecord*>{"reloading", &out.reload}}) {
    const std::string k = key;
    if (!j.contains(k) || !j[k].is_object()) {
      problems.add(name + ": missing object '" + k + "'");
      continue;
    }
    number(j[k], "a0", k + ".a0", rec->a0);
    number(j[k], "a1", k + ".a1", rec->a1);
    number(j[k], "a2", k + ".a2", rec->a2);
    number(j[k], "sigma_max", k + ".sigma_max", rec->sigma_max);
    number(j[k], "Ev", k + ".Ev", rec->Ev);
  }
  number(j, "Ev2_Ev1", "Ev2_Ev1", out.ratio);
}

}  // namespace

PlateLoadScenario readPlateLoadScenario(const fs::path& dir, Problems& problems) {
  PlateLoadScenario out;
  out.dir = dir;
  const std::size_t before = problems.items().size();
  out.scene = readScene(dir / "scene.json", problems);
  const bool scene_ok = problems.items().size() == before;
  const std::string folder = dir.filename().string();
  if (scene_ok && out.scene.scenario != folder) {
    problems.add((dir / "scene.json").string() + ": scenario '" + out.scene.scenario +
                 "' does not match its folder '" + folder + "'");
  }

  using Pcsv = io::ParticlesCsv;
  const fs::path pcsv = dir / Pcsv::file;
  const Columns p = io::readNumericCsv(pcsv, io::columnNames(Pcsv::columns), problems);
  if (!p.empty()) {
    const auto col = [&p](std::string_view name) -> const std::vector<double>& {
      return column(p, name);
    };
    const std::size_t n = col(Pcsv::id).size();
    out.particles.resize(n);
    int bad_r = 0;
    for (std::size_t k = 0; k < n; ++k) {
      auto& q = out.particles[k];
      q.id = static_cast<long>(col(Pcsv::id)[k]);
      q.x = {col(Pcsv::x)[k], col(Pcsv::y)[k], col(Pcsv::z)[k]};
      q.r = col(Pcsv::r)[k];
      q.u = {col(Pcsv::ux)[k], col(Pcsv::uy)[k], col(Pcsv::uz)[k]};
      q.v = {col(Pcsv::vx)[k], col(Pcsv::vy)[k], col(Pcsv::vz)[k]};
      if (!(q.r > 0.0) && bad_r++ == 0) {
        problems.add(pcsv.string() + ": line " + std::to_string(k + 2) +
                     ": radius r = " + formatValue(q.r) + " must be positive");
      }
    }
  }

  using Tcsv = io::TilesCsv;
  const fs::path tcsv = dir / Tcsv::file;
  const Columns t = io::readNumericCsv(tcsv, io::columnNames(Tcsv::columns), problems);
  if (!t.empty()) {
    const auto col = [&t](std::string_view name) -> const std::vector<double>& {
      return column(t, name);
    };
    const std::size_t n = col(Tcsv::i).size();
    std::set<std::pair<int, int>> seen;
    int bad = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double i = col(Tcsv::i)[k], jj = col(Tcsv::j)[k];
      const bool in_range = isInteger(i) && isInteger(jj) && i >= 0 && jj >= 0 &&
                            (!scene_ok || (i < out.scene.tiles_nx && jj < out.scene.tiles_ny));
      if (!in_range) {
        if (bad++ < kMaxListed) {
          problems.add(tcsv.string() + ": line " + std::to_string(k + 2) +
                       ": tile index (i, j) = (" + formatValue(i) + ", " + formatValue(jj) +
                       ") must be integers in 0..tiles_nx-1, 0..tiles_ny-1");
        }
        continue;
      }
      TileRecord r{static_cast<int>(i),
                   static_cast<int>(jj),
                   col(Tcsv::x)[k],
                   col(Tcsv::y)[k],
                   col(Tcsv::force)[k],
                   0.0 - col(Tcsv::settlement)[k]};  // the file's settlement is positive down
      if (!seen.insert({r.i, r.j}).second && bad++ < kMaxListed) {
        problems.add(tcsv.string() + ": line " + std::to_string(k + 2) + ": tile (" +
                     std::to_string(r.i) + ", " + std::to_string(r.j) + ") appears twice");
      }
      out.tiles.push_back(r);
    }
    if (scene_ok && bad == 0 &&
        out.tiles.size() != static_cast<std::size_t>(out.scene.tiles_nx) *
                                static_cast<std::size_t>(out.scene.tiles_ny)) {
      problems.add(tcsv.string() + ": has " + std::to_string(out.tiles.size()) +
                   " tiles, scene.json says " + std::to_string(out.scene.tiles_nx) + " x " +
                   std::to_string(out.scene.tiles_ny));
    }
  }
  if (fs::exists(dir / io::LoadSettlementCsv::file)) {
    out.has_load_settlement = true;
    readLoadSettlement(dir, out.load_settlement, problems);
  }
  return out;
}

std::vector<PlateLoadScenario> readPlateLoadResults(const fs::path& results_dir) {
  Problems problems;
  std::vector<PlateLoadScenario> out;
  if (!fs::is_directory(results_dir)) {
    problems.add(results_dir.string() + ": results folder not found");
    problems.throwIfAny();
  }
  for (const char* name : {"fixed", "viscoelastic"}) {
    const fs::path dir = results_dir / name;
    if (fs::is_directory(dir)) out.push_back(readPlateLoadScenario(dir, problems));
  }
  if (out.empty() && problems.empty()) {
    problems.add(results_dir.string() +
                 ": holds neither fixed/ nor viscoelastic/ (plate-load results folder expected)");
  }
  problems.throwIfAny();
  return out;
}

}  // namespace subgrade::render
