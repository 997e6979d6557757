#pragma once
/// The paper's Figs. 5-7 and an overview, rendered off-screen (OSMesa) from result files.
/// Rendering reads files only; it never runs inside the physics step.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "render/canvas.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"
#include "render/result_files.hpp"

namespace subgrade::render {

/// A rendered figure and where its data area and colour bar are (final pixels).
struct RenderedFigure {
  Image image;         ///< the figure
  PixelRect plot;      ///< data area: for the tile map, x in [0, box] left to right, y in [0, box]
                       ///< bottom to top
  PixelRect colorbar;  ///< colour bar: bottom pixel row viridis(0), top row viridis(1)
  /// Data values at the plot's left, right, bottom and top edges (Fig. 8: stress [kPa] left to
  /// right, settlement [mm] growing downward: y_bottom > y_top).
  double x_left = 0.0, x_right = 1.0, y_bottom = 0.0, y_top = 1.0;
};

/// Vertical extent shared by the cross-sections of several scenarios [m].
struct SectionRange {
  double z_lo = 0.0;  ///< bottom of the drawn region [m]
  double z_hi = 1.0;  ///< top of the drawn region [m]
};

/// Fig. 5: x(t) and R(t), DEM against the reference, with a zoom on the first impact (1800 x 1150
/// px).
Image renderSoftContact(const SoftContactSeries& s);

/// Particles drawn in the cross-section: centres within one mean diameter of the plane y = plate
/// centre y.
std::vector<ParticleRecord> sectionParticles(const PlateLoadScenario& sc);
/// Common colour scale of |u| [mm] over the section particles of all scenarios (0 to the largest).
ColorScale displacementScaleMm(const std::vector<PlateLoadScenario>& all);
/// Common colour scale of the tile force Fz [N] over all scenarios (min(0, smallest) to the
/// largest).
ColorScale tileForceScale(const std::vector<PlateLoadScenario>& all);
/// Common vertical extent of the cross-sections of all scenarios [m].
SectionRange sectionRange(const std::vector<PlateLoadScenario>& all);

/// Fig. 6: cross-section through the plate centre, particles shaded and coloured by |u| on
/// `scale_mm`.
RenderedFigure renderSection(const PlateLoadScenario& sc, const ColorScale& scale_mm,
                             const SectionRange& range, const std::string& title);
/// Fig. 7: the tiles from above, each filled with scale(Fz) exactly, the plate's outline, a colour
/// bar.
RenderedFigure renderTileForces(const PlateLoadScenario& sc, const ColorScale& scale_n,
                                const std::string& title);
/// Fig. 8: the load-settlement curves of the scenarios with load_settlement.csv (DIN 18134
/// protocol): readings at the ends of the holds joined in test order (filled squares loading,
/// open diamonds unloading), the fitted parabolas of the first loading and the reloading
/// (dashed), settlement downward as in the standard's report, Ev1, Ev2 and Ev2/Ev1 per scenario
/// (1700 x 1150 px). Asserts at least one such scenario.
RenderedFigure renderLoadSettlement(const std::vector<PlateLoadScenario>& all);
/// Line colour of a scenario in Fig. 8 ("fixed" blue, otherwise orange).
Rgb loadSettlementColor(const std::string& scenario);
/// Overview: perspective, lit, walls cut away: spheres, tiles and the polygonal plate (1600 x 1200
/// px).
Image renderOverview(const PlateLoadScenario& sc);

/// fit-foundation's data and fit: samples at times t of the measured and fitted displacement.
struct CreepFitFigure {
  std::vector<double> t;           ///< [s]
  std::vector<double> u;           ///< measured displacement, positive along the load [m]
  std::vector<double> u_fit;       ///< fitted displacement at the same times [m]
  std::string title;               ///< first line ("Creep fit: data.csv")
  std::string subtitle;            ///< second line (model, load, rms residual)
  std::vector<std::string> notes;  ///< short lines beside the legend (fitted parameters)
};
/// fit-foundation's figure (1600 x 1200 px): data (squares) against the fit (line) in mm over
/// t [s], the residual data - fit in micrometres below on the same time axis; the plot rectangle
/// and data range returned are the upper panel's.
RenderedFigure renderCreepFit(const CreepFitFigure& d);

/// One scenario of a cyclic run (loading.protocol = cyclic): its cycles.csv and the load and
/// plate settlement of its timeseries.csv.
struct CyclesScenario {
  std::string scenario;                  ///< "fixed" or "viscoelastic"
  std::vector<double> cycle;             ///< 1-based index [-]
  std::vector<double> t_start, t_end;    ///< the cycle's pulse start and rest end [s]
  std::vector<double> permanent;         ///< settlement at the end of the rest since seating [m]
  std::vector<double> resilient;         ///< peak minus end-of-rest settlement [m]
  std::vector<double> modulus;           ///< resilient modulus of the plate [Pa]
  std::vector<double> t, F, settlement;  ///< the series: [s], plate load [N], positive down [m]
};
/// The scenarios under results_dir (fixed/, viscoelastic/) that hold a cycles.csv; throws
/// InputError for a malformed cycles.csv or timeseries.csv.
std::vector<CyclesScenario> readCycleResults(const std::filesystem::path& results_dir);
/// The cycles whose loops are drawn: 1, 10, 100 and the last, those reached [-].
std::vector<int> loopCycles(const std::vector<CyclesScenario>& all);
/// Permanent settlement [mm] against the cycle count on a log axis, every scenario (1700 x 1100
/// px). Asserts at least one scenario with a cycle.
RenderedFigure renderCyclePermanent(const std::vector<CyclesScenario>& all);
/// Load-settlement loops of the cycles of loopCycles(), settlement downward (1700 x 1100 px).
RenderedFigure renderCycleLoops(const std::vector<CyclesScenario>& all);
/// Resilient modulus of the plate [MPa] against the cycle count on a log axis (1700 x 1100 px).
RenderedFigure renderCycleModulus(const std::vector<CyclesScenario>& all);

/// Fig. 5 from a soft_contact.csv; writes out_dir/fig5_soft_contact.png and returns the path.
/// Throws InputError (nothing written) for a missing or malformed CSV.
std::filesystem::path renderSoftContactFigure(const std::filesystem::path& csv,
                                              const std::filesystem::path& out_dir);

/// rotational_soft_contact.csv of `soft-contact --rotational`: one row per output time, DEM then
/// reference. Heights are of the sphere centre with the level face at z = 0; tilts about x,
/// positive where the +y side rises; moments on the tile about x.
struct RotationalSoftContactCsv {
  static constexpr std::string_view file = "rotational_soft_contact.csv";
  static constexpr std::array<std::string_view, 11> columns = {
      "t_s",                    // time [s]
      "z_sphere_m",             // sphere centre height, DEM [m]
      "theta_tile_rad",         // tile tilt, DEM [rad]
      "contact_force_N",        // normal contact force, DEM [N]
      "contact_moment_Nm",      // contact moment on the tile, DEM [N m]
      "support_moment_Nm",      // support moment on the tile, DEM [N m]
      "z_sphere_ref_m",         // sphere centre height, reference [m]
      "theta_tile_ref_rad",     // tile tilt, reference [rad]
      "contact_force_ref_N",    // normal contact force, reference [N]
      "contact_moment_ref_Nm",  // contact moment on the tile, reference [N m]
      "support_moment_ref_Nm"   // support moment on the tile, reference [N m]
  };
};
/// The rotational soft contact's series, one vector per column of RotationalSoftContactCsv.
struct RotationalSoftContactSeries {
  std::array<std::vector<double>, RotationalSoftContactCsv::columns.size()> col;  ///< SI units
};
/// Reads a rotational_soft_contact.csv; throws InputError (every problem) for a missing or
/// malformed file.
RotationalSoftContactSeries readRotationalSoftContactCsv(const std::filesystem::path& csv);
/// The rotational soft contact: sphere height, tile tilt, contact force and the moments on the
/// tile against time, DEM dashed over the reference (1800 x 1210 px).
Image renderRotationalSoftContact(const RotationalSoftContactSeries& s);
/// Reads the CSV and writes out_dir/fig_rotational_soft_contact.png; returns its path. Throws
/// InputError (nothing written) for a missing or malformed CSV.
std::filesystem::path renderRotationalSoftContactFigure(const std::filesystem::path& csv,
                                                        const std::filesystem::path& out_dir);

/// Figs. 6, 7, the overview and, when a scenario holds load_settlement.csv, Fig. 8
/// (fig8_load_settlement.png), when a scenario holds cycles.csv the cyclic figures
/// (cyclic_permanent.png, cyclic_loops.png, cyclic_modulus.png) from a plate-load results folder
/// holding fixed/ and/or viscoelastic/; returns written paths. Throws InputError (nothing written)
/// for a missing or malformed folder.
std::vector<std::filesystem::path> renderPlateLoadFigures(const std::filesystem::path& results_dir,
                                                          const std::filesystem::path& out_dir);

}  // namespace subgrade::render
