#pragma once
/// The columns of the CSV result files, in file order, shared by the code that writes them and
/// the code that reads them back (render/result_files, the resumed time series): a column renamed
/// here is renamed for both. Each file's struct names its columns; `columns` is the header order.
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace subgrade::io {

// Column names carry their SI unit as a suffix (_s, _N, _m, _Pa, _J, _m_per_s; _1 dimensionless,
// none for a count or an index). Settlements of the plate and the tiles are positive down;
// particle coordinates, displacements and velocities are components along the z-up axes.

/// timeseries.csv of a plate-load scenario: one row per output.sample_interval.
struct TimeSeriesCsv {
  static constexpr std::string_view file = "timeseries.csv";
  static constexpr std::string_view t = "t_s";  ///< force time [s]
  static constexpr std::string_view F = "F_N";  ///< plate load, positive down [N]
  static constexpr std::string_view plate_settlement =
      "plate_settlement_m";  ///< since t_ref, positive down [m]
  static constexpr std::string_view tiles_force =
      "tiles_force_N";  ///< vertical force on the tiles from the layer, positive down [N]
  static constexpr std::string_view tiles_mean_settlement =
      "tiles_mean_settlement_m";  ///< mean over the tiles since t_ref, positive down [m]
  /// Of the tile that moved most since t_ref (largest |displacement|), positive down [m]
  static constexpr std::string_view tiles_max_settlement = "tiles_max_settlement_m";
  static constexpr std::string_view kinetic_energy = "kinetic_energy_J";  ///< of all bodies [J]
  static constexpr std::string_view unbalanced_force =
      "unbalanced_force_1";  ///< mean net / mean contact force [-]
  /// Angle of the plate's axis from the vertical [rad]: DIN 18134 assumes a level plate
  static constexpr std::string_view plate_tilt = "plate_tilt_rad";
  static constexpr std::array<std::string_view, 9> columns = {t,
                                                              F,
                                                              plate_settlement,
                                                              tiles_force,
                                                              tiles_mean_settlement,
                                                              tiles_max_settlement,
                                                              kinetic_energy,
                                                              unbalanced_force,
                                                              plate_tilt};
};

/// tiles.csv of a plate-load scenario: one row per bottom tile.
struct TilesCsv {
  static constexpr std::string_view file = "tiles.csv";
  static constexpr std::string_view i = "i";    ///< index along x, 0..tiles_nx-1 [-]
  static constexpr std::string_view j = "j";    ///< index along y, 0..tiles_ny-1 [-]
  static constexpr std::string_view x = "x_m";  ///< centre x [m]
  static constexpr std::string_view y = "y_m";  ///< centre y [m]
  static constexpr std::string_view force =
      "force_N";  ///< vertical, from the layer, positive down [N]
  static constexpr std::string_view settlement =
      "settlement_m";  ///< vertical displacement since t_ref, positive down [m]
  static constexpr std::array<std::string_view, 6> columns = {i, j, x, y, force, settlement};
};

/// particles.csv of a plate-load scenario: one row per particle (z-up components).
struct ParticlesCsv {
  static constexpr std::string_view file = "particles.csv";
  static constexpr std::string_view id = "id";          ///< body id [-]
  static constexpr std::string_view x = "x_m";          ///< centre x [m]
  static constexpr std::string_view y = "y_m";          ///< centre y [m]
  static constexpr std::string_view z = "z_m";          ///< centre z, up [m]
  static constexpr std::string_view r = "r_m";          ///< radius [m]
  static constexpr std::string_view ux = "ux_m";        ///< displacement since t_ref, x [m]
  static constexpr std::string_view uy = "uy_m";        ///< displacement since t_ref, y [m]
  static constexpr std::string_view uz = "uz_m";        ///< displacement since t_ref, z up [m]
  static constexpr std::string_view vx = "vx_m_per_s";  ///< velocity x [m/s]
  static constexpr std::string_view vy = "vy_m_per_s";  ///< velocity y [m/s]
  static constexpr std::string_view vz = "vz_m_per_s";  ///< velocity z, up [m/s]
  static constexpr std::array<std::string_view, 11> columns = {id, x,  y,  z,  r, ux,
                                                               uy, uz, vx, vy, vz};
};

/// load_settlement.csv of a din18134 scenario: one row per reading at the end of a hold.
struct LoadSettlementCsv {
  static constexpr std::string_view file = "load_settlement.csv";
  static constexpr std::string_view cycle =
      "cycle";  ///< 1 first loading and unloading, 2 reloading [-]
  static constexpr std::string_view branch = "branch";   ///< 0 loading, 1 unloading [-]
  static constexpr std::string_view sigma = "sigma_Pa";  ///< nominal stress under the plate [Pa]
  static constexpr std::string_view settlement =
      "settlement_m";                           ///< since the preload, positive down [m]
  static constexpr std::string_view t = "t_s";  ///< time of the reading [s]
  static constexpr std::array<std::string_view, 5> columns = {cycle, branch, sigma, settlement, t};
};

/// soft_contact.csv of the soft-contact case: one row per output time, DEM and reference.
struct SoftContactCsv {
  static constexpr std::string_view file = "soft_contact.csv";
  static constexpr std::string_view t = "t_s";  ///< time [s]
  static constexpr std::string_view x_dem =
      "x_dem_m";  ///< displacement of m_I, DEM, positive down [m]
  static constexpr std::string_view y_dem =
      "y_dem_m";  ///< displacement of m_II, DEM, positive down [m]
  static constexpr std::string_view R_dem = "R_dem_N";  ///< contact force, DEM [N]
  static constexpr std::string_view x_ref = "x_ref_m";  ///< displacement of m_I, reference [m]
  static constexpr std::string_view y_ref = "y_ref_m";  ///< displacement of m_II, reference [m]
  static constexpr std::string_view R_ref = "R_ref_N";  ///< contact force, reference [N]
  static constexpr std::array<std::string_view, 7> columns = {t,     x_dem, y_dem, R_dem,
                                                              x_ref, y_ref, R_ref};
};

/// cycles.csv of a cyclic plate-load scenario: one row per load pulse.
struct CyclesCsv {
  static constexpr std::string_view file = "cycles.csv";
  static constexpr std::string_view cycle = "cycle";        ///< pulse number, from 1 [-]
  static constexpr std::string_view t_start = "t_start_s";  ///< start of its pulse [s]
  static constexpr std::string_view t_end = "t_end_s";      ///< end of its rest [s]
  static constexpr std::string_view stress_peak =
      "stress_peak_Pa";  ///< the schedule's peak stress [Pa]
  static constexpr std::string_view settlement_peak =
      "settlement_peak_m";  ///< largest plate settlement of the cycle, positive down [m]
  static constexpr std::string_view settlement_min =
      "settlement_min_m";  ///< plate settlement at the end of the rest, positive down [m]
  static constexpr std::string_view settlement_permanent =
      "settlement_permanent_m";  ///< settlement_min minus that at the end of seating [m]
  static constexpr std::string_view settlement_resilient =
      "settlement_resilient_m";  ///< settlement_peak minus settlement_min [m]
  static constexpr std::string_view resilient_modulus =
      "resilient_modulus_Pa";  ///< 1.5 r (peak - seating stress) / resilient [Pa]
  static constexpr std::string_view energy = "energy_J";  ///< area of the load-settlement loop [J]
  static constexpr std::string_view tiles_settlement_mean =
      "tiles_settlement_mean_m";  ///< tiles' mean at the end of the rest, positive down [m]
  static constexpr std::string_view tiles_settlement_max =
      "tiles_settlement_max_m";  ///< tiles' largest at the end of the rest, positive down [m]
  static constexpr std::array<std::string_view, 12> columns = {cycle,
                                                               t_start,
                                                               t_end,
                                                               stress_peak,
                                                               settlement_peak,
                                                               settlement_min,
                                                               settlement_permanent,
                                                               settlement_resilient,
                                                               resilient_modulus,
                                                               energy,
                                                               tiles_settlement_mean,
                                                               tiles_settlement_max};
};

/// tiles_rotation.csv of a plate-load scenario with foundation.rotational: one row per tile.
struct TilesRotationCsv {
  static constexpr std::string_view file = "tiles_rotation.csv";
  static constexpr std::string_view i = "i";  ///< index along x, 0..tiles_nx-1 [-]
  static constexpr std::string_view j = "j";  ///< index along y, 0..tiles_ny-1 [-]
  static constexpr std::string_view theta_x =
      "theta_x_rad";  ///< rotation about x since t_ref [rad]
  static constexpr std::string_view theta_y =
      "theta_y_rad";                               ///< rotation about y since t_ref [rad]
  static constexpr std::string_view Mx = "Mx_Nm";  ///< support moment about x [N m]
  static constexpr std::string_view My = "My_Nm";  ///< support moment about y [N m]
  static constexpr std::array<std::string_view, 6> columns = {i, j, theta_x, theta_y, Mx, My};
};

/// The header line of a CSV with these columns, comma-separated, without the newline.
std::string csvHeader(std::span<const std::string_view> columns);

/// The columns as readNumericCsv takes them.
std::vector<std::string> columnNames(std::span<const std::string_view> columns);

}  // namespace subgrade::io
