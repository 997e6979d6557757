#pragma once
/// Readers of the result files the figures are made from (soft-contact CSV, plate-load folder).
/// Every problem is collected; the readers throw subgrade::InputError naming the file and the
/// problem.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace subgrade::render {

/// Soft-contact time series (one row per output time).
struct SoftContactSeries {
  std::vector<double> t;      ///< time [s]
  std::vector<double> x_dem;  ///< position of m_I, DEM, positive down [m]
  std::vector<double> y_dem;  ///< position of m_II, DEM, positive down [m]
  std::vector<double> r_dem;  ///< contact force R, DEM [N]
  std::vector<double> x_ref;  ///< position of m_I, reference solution [m]
  std::vector<double> y_ref;  ///< position of m_II, reference solution [m]
  std::vector<double> r_ref;  ///< contact force R, reference solution [N]
};

/// One particle of particles.csv.
struct ParticleRecord {
  long id = 0;                ///< body id
  std::array<double, 3> x{};  ///< centre [m]
  double r = 0.0;             ///< radius [m]
  std::array<double, 3> u{};  ///< displacement since the reference time [m]
  std::array<double, 3> v{};  ///< velocity [m/s]
};

/// One tile of tiles.csv.
struct TileRecord {
  int i = 0;        ///< index along x, 0..tiles_nx-1
  int j = 0;        ///< index along y, 0..tiles_ny-1
  double x = 0.0;   ///< centre x [m]
  double y = 0.0;   ///< centre y [m]
  double fz = 0.0;  ///< vertical force from the granular layer, positive pushing down [N]
  double uz = 0.0;  ///< vertical displacement since the reference time, negative down [m]
};

/// scene.json of one plate-load scenario.
struct SceneInfo {
  std::string scenario;                  ///< "fixed" or "viscoelastic"
  double box_size = 1.0;                 ///< side of the square box [m]
  int tiles_nx = 0;                      ///< tiles along x
  int tiles_ny = 0;                      ///< tiles along y
  double tile_size = 0.0;                ///< tile side [m]
  double tile_height = 0.0;              ///< tile height [m]
  double tile_top_z = 0.0;               ///< reference height of the tiles' top faces [m]
  std::array<double, 3> plate_center{};  ///< centre of the plate [m]
  double plate_radius = 0.0;             ///< circumradius of the plate polygon [m]
  double plate_thickness = 0.0;          ///< [m]
  int plate_edges = 0;                   ///< sides of the plate polygon
  double t = 0.0;                        ///< time of the snapshot [s]
  double t_ref = 2.0;  ///< reference time of the displacements (optional key, paper: 2 s) [s]
  double mean_diameter = 0.0;  ///< mean particle diameter [m]
};

/// One settlement reading of load_settlement.csv (DIN 18134 protocol).
struct LoadSettlementRecord {
  int cycle = 1;            ///< 1 = first loading and its unloading, 2 = reloading
  int branch = 0;           ///< 0 = loading, 1 = unloading
  double sigma = 0.0;       ///< nominal stress under the plate [Pa]
  double settlement = 0.0;  ///< since the preload, positive down [m]
  double t = 0.0;           ///< end of the hold [s]
};

/// The parabola s = a0 + a1 sigma + a2 sigma^2 of one loading branch in ev.json.
struct BranchFitRecord {
  double a0 = 0.0;         ///< [m]
  double a1 = 0.0;         ///< [m/Pa]
  double a2 = 0.0;         ///< [m/Pa^2]
  double sigma_max = 0.0;  ///< [Pa]
  double Ev = 0.0;         ///< [Pa]
};

/// load_settlement.csv and ev.json of a scenario run with loading.protocol = din18134.
struct LoadSettlementResult {
  std::vector<LoadSettlementRecord> readings;  ///< in schedule order
  bool complete = false;                       ///< ev.json "complete": the fits below exist
  BranchFitRecord first;                       ///< first loading (Ev1)
  BranchFitRecord reload;                      ///< reloading (Ev2)
  double ratio = 0.0;                          ///< Ev2 / Ev1 [-]
  bool failed = false;                         ///< the layer failed before sigma_max
};

/// The files of one plate-load scenario folder.
struct PlateLoadScenario {
  std::filesystem::path dir;              ///< folder it was read from
  SceneInfo scene;                        ///< scene.json
  std::vector<ParticleRecord> particles;  ///< particles.csv
  std::vector<TileRecord> tiles;          ///< tiles.csv
  bool has_load_settlement = false;       ///< load_settlement.csv is present (then ev.json must be)
  LoadSettlementResult load_settlement;   ///< load_settlement.csv, ev.json
};

/// Reads a soft-contact CSV (header t,x_dem,y_dem,R_dem,x_ref,y_ref,R_ref); throws InputError.
SoftContactSeries readSoftContactCsv(const std::filesystem::path& csv);

/// Reads one scenario folder (particles.csv, tiles.csv, scene.json, and load_settlement.csv with
/// ev.json when load_settlement.csv exists), adding every problem to `problems`.
PlateLoadScenario readPlateLoadScenario(const std::filesystem::path& dir, Problems& problems);

/// Reads results_dir/fixed and/or results_dir/viscoelastic (at least one must exist); throws
/// InputError.
std::vector<PlateLoadScenario> readPlateLoadResults(const std::filesystem::path& results_dir);

}  // namespace subgrade::render
