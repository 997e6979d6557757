#pragma once
/// Every parameter of the plate load test (paper §2.3, Table 1), SI units, with the paper's
/// values as defaults (= the `paper` preset). Config files (TOML, assets/presets/) use the same
/// names as sections and keys: [section] key = value.
///
/// Keys ("section.name"; configKeys() lists them all with unit, description and default):
///   [geometry]   box_size tiles_nx tiles_ny tile_height wall_thickness
///   [particles]  r_min r_max layer_thickness porosity_estimate seed deposition_friction
///                deposition_rolling_friction packing
///   [materials]  restitution rolling_model kr ktw eta
///   [materials.particles] [materials.tiles] [materials.plate]
///                density young poisson friction rolling_friction
///   [materials.walls]  young poisson friction rolling_friction (no density: the walls are fixed)
///   [plate]      mesh mass diameter               (fields plate_mesh, plate_mass, plate_diameter)
///   [foundation] k1 c1 k2 c2 kb1 kb2 cb1 cb2 ... model chain_k0 chain_c0 chain_k chain_c
///                chain_kb0 chain_cb0 chain_kb chain_cb (arrays: TOML arrays of numbers)
///   [loading]    protocol F_max sigma_max ramp_time t_end (protocol "ramp")
///                din_preload din_sigma_max din_steps din_change_time din_hold
///                din_failure_settlement (protocol "din18134", scenarios/din18134.hpp)
///                cyclic_seating_stress cyclic_seating_time cyclic_peak cyclic_cycles
///                cyclic_pulse cyclic_rest cyclic_peaks cyclic_counts (protocol "cyclic",
///                plate_load/cyclic.hpp)
///   [time]       gravity t_plate t_ref dt dt_fraction verlet_distance
///   [output]     sample_interval checkpoint_interval vtk_interval progress_interval threads
/// Doubles accept TOML integers and floats (inf and nan too, which validate() then reports);
/// integers accept TOML integers only. Relative paths (plate.mesh) are kept as written: the
/// caller resolves them (particles.packing too).
///
/// Bedding moduli (paper §2.3): the paper's text gives k_b1 = 20 N/m^3, k_b2 = 10 N/m^3,
/// c_b2 = 10 N s/m^3, "multiplied by the top wall area (0.025 x 0.025 m^2)", but the per-tile
/// values it then uses, k1 = 12500 N/m, k2 = 6250 N/m, c2 = 12500 N s/m, imply kb1 = 20 MN/m^3, kb2
/// = 10 MN/m^3 and cb2 = 20 MN s/m^3 (12500 / 0.025^2 = 2.0e7). The defaults are the per-tile
/// values; setting kb1 = 2.0e7, kb2 = 1.0e7, cb2 = 2.0e7 reproduces them exactly.
///
/// Keys that exclude each other: a per-tile value and its bedding modulus (k1 and kb1, k2 and
/// kb2, c1 and cb1, c2 and cb2), and loading.F_max and loading.sigma_max, the ramp's load as a
/// stress. Within one source (a file, or the overrides of one applyOverrides call) at most one of
/// each pair may be given, a NaN bedding modulus or sigma_max counting as not given; validate()
/// reports both. A later source that gives one of a pair replaces the earlier source's other:
/// a per-tile value or F_max resets the bedding modulus or sigma_max to NaN, a bedding modulus or
/// sigma_max takes over from the per-tile value or F_max (which then stays unused).
/// loading.sigma_max is an input only: each source resolves it into F_max = sigma_max pi
/// (plate.diameter / 2)^2, and toToml() and configFingerprint() leave it out, so that a
/// configuration's text and fingerprint are those of the F_max it gives.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rheology/burgers.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "rheology/kelvin_chain.hpp"

namespace subgrade::scenarios {

/// loading.protocol: how the plate is loaded from t_ref on.
enum class LoadingProtocol {
  Ramp,      ///< "ramp": the paper's, linear to F_max in ramp_time, held to t_end
  Din18134,  ///< "din18134": the load cycles of DIN 18134 (scenarios/din18134.hpp)
  Cyclic     ///< "cyclic": haversine pulses after a seating stage (plate_load/cyclic.hpp)
};

/// plate.dofs: the degrees of freedom of the plate.
enum class PlateDofs {
  Guided,   ///< "guided": vertical translation and free tilt, as under a jack with a ball seat
  Free,     ///< "free": all six
  Vertical  ///< "vertical": vertical translation only
};

/// materials.face_radius: the Hertz radius of a sphere on a flat face (tile, wall, plate facet).
enum class FaceRadius {
  Hertz,  ///< "hertz": R, the true sphere-plane value
  Yade    ///< "yade": Yade's refR convention, R/2 on a box and 2R/3 on a facet (softer contacts)
};

/// particles.settle_until: when the deposition ends.
enum class SettleUntil {
  Time,  ///< "time": at t_plate (the paper's)
  Rest   ///< "rest": at the first rest check where both thresholds hold (deposition_rest.hpp)
};

/// foundation.model: the tiles' vertical support.
enum class FoundationModel {
  Burgers,     ///< "burgers": k1, c1, k2, c2 (the paper's)
  KelvinChain  ///< "kelvin_chain": chain_k0 with chain_c0 in series with chain_k || chain_c
};

/// The name config files use for a choice ("ramp", "din18134").
const char* loadingProtocolName(LoadingProtocol p);
/// The name config files use for a choice ("guided", "free", "vertical").
const char* plateDofsName(PlateDofs d);
/// The name config files use for a choice ("hertz", "yade").
const char* faceRadiusName(FaceRadius f);

/// The name config files use for a choice ("time", "rest").
const char* settleUntilName(SettleUntil s);
/// The name config files use for a choice ("burgers", "kelvin_chain").
const char* foundationModelName(FoundationModel m);

/// The protocol named by loading.protocol ("ramp", "din18134"), or nullopt.
std::optional<LoadingProtocol> parseLoadingProtocol(std::string_view name);
/// The degrees of freedom named by plate.dofs ("guided", "free", "vertical"), or nullopt.
std::optional<PlateDofs> parsePlateDofs(std::string_view name);
/// The convention named by materials.face_radius ("hertz", "yade"), or nullopt.
std::optional<FaceRadius> parseFaceRadius(std::string_view name);

/// One material of Table 1.
struct MaterialConfig {
  double density = 2650.0;        ///< [kg/m^3]
  double young = 1.0e9;           ///< Young's modulus E [Pa]
  double poisson = 0.25;          ///< Poisson's ratio nu [-]
  double friction = 0.577;        ///< Coulomb coefficient mu = tan(phi) [-]
  double rolling_friction = 0.1;  ///< rolling/twisting resistance coefficient mu_r [-]
};

struct PlateLoadConfig {
  // [geometry]
  double box_size = 1.0;         ///< inner side of the square funnel L [m]
  int tiles_nx = 40;             ///< bottom tiles along x [-]
  int tiles_ny = 40;             ///< bottom tiles along y [-]
  double tile_height = 0.05;     ///< tile height [m] (tile footprint: box_size / tiles_n)
  double wall_thickness = 0.05;  ///< thickness of the rigid walls [m]

  // [particles]
  double r_min = 0.008;          ///< smallest particle radius [m]
  double r_max = 0.012;          ///< largest particle radius [m]
  double layer_thickness = 0.4;  ///< target settled layer thickness [m] (sets the particle count)
  double porosity_estimate = 0.38;  ///< porosity assumed to size the particle count [-]
  std::uint64_t seed = 1;           ///< random seed of the packing [-]
  /// Specimen preparation (not in the paper): the particles' Coulomb coefficient with every
  /// body while the layer is deposited, t < t_plate; the materials' own values from t_plate on [-]
  double deposition_friction = 0.0;
  /// Rolling resistance while the layer is deposited: an epsd2 coefficient mu_r (0: none),
  /// whatever rolling_model says [-]
  double deposition_rolling_friction = 0.0;
  /// A packing file (x y z r [m] per line) placed at rest at t_plate instead of the deposition;
  /// "" = deposit. Relative to the working directory, kept as written [path]
  std::string packing;
  /// When the deposition ends (not in the paper): "time" = at t_plate; "rest" = at the first
  /// check after rest_min_time where both rest thresholds hold, the layer then put at rest and
  /// the clock moved on to t_plate (as an imported specimen) [-]
  SettleUntil settle_until = SettleUntil::Time;
  /// "rest": kinetic energy of the particles over sum(m g r) below which they count as at rest [-]
  double rest_kinetic_energy = 1.0e-4;
  /// "rest": mean |net force| / mean |contact force| below which the layer is in balance [-]
  double rest_unbalanced_force = 0.01;
  double rest_check_interval = 0.02;  ///< "rest": simulated time between two checks [s]
  double rest_min_time = 0.3;         ///< "rest": no check before this time (the cloud lands) [s]
  /// Strike-off of an imported specimen (particles.packing) before the plate is placed: the
  /// particles whose centres lie above (mean top surface) - strike_off within plate.diameter / 2
  /// + 2 r_max of the box's axis are removed (strike_off.hpp); 0 = none [m]
  double strike_off = 0.0;

  // [materials.particles], [materials.tiles], [materials.plate], [materials.walls]
  MaterialConfig particles{};
  MaterialConfig tiles{};
  MaterialConfig plate_material{7800.0, 210.0e9, 0.25, 0.577, 0.1};  ///< friction: the particles'
  MaterialConfig walls{0.0, 210.0e9, 0.25, 0.0, 0.0};  ///< frictionless; density unused
  /// [materials] restitution: normal coefficient of restitution of every contact [-] (paper:
  /// none given)
  double restitution = 0.5;
  /// [materials] rolling_model: "yade" (Yade's Hertz-Mindlin with moments: kr, ktw, eta), "epsd2"
  /// (LIGGGHTS: the materials' rolling_friction) or "none" [-]
  rheology::RollingModel rolling_model = rheology::RollingModel::YadeMindlin;
  /// Hertz radius of a sphere on a flat face (tile, wall, plate facet): "hertz" (R, the true
  /// sphere-plane value; default) or "yade" (Yade's refR convention: R/2 on a box, 2R/3 on a
  /// facet, softer contacts; for the cross-check with Yade) [-].
  FaceRadius face_radius = FaceRadius::Hertz;
  double kr = 0.0;   ///< [materials] yade bending stiffness [N m/rad]; 0 = kt Rbar^2 per contact
  double ktw = 0.0;  ///< [materials] yade twisting stiffness [N m/rad]; 0 = kt Rbar^2 per contact
  double eta =
      0.3;  ///< [materials] yade bending cap coefficient, |Mr| <= eta Rbar Fn [-]; 0 = no cap

  // [plate]
  std::string plate_mesh = "assets/plate.obj";  ///< closed triangle mesh, centred, axis z [path]
  double plate_mass = 10.0;                     ///< prescribed mass [kg]
  double plate_diameter = 0.3;                  ///< checked against the mesh [m]
  /// Degrees of freedom of the plate: "guided" (vertical translation and free tilt, as under a
  /// jack with a ball seat; not in the paper), "free" (all six), "vertical" (vertical only) [-].
  PlateDofs plate_dofs = PlateDofs::Guided;

  // [foundation]: per-tile Burgers parameters, or bedding moduli times the tile's top area.
  double k1 = 12500.0;  ///< Maxwell spring [N/m]
  double c1 = -1.0;     ///< Maxwell dashpot [N s/m]; negative: off
  double k2 = 6250.0;   ///< Kelvin-Voigt spring [N/m]
  double c2 = 12500.0;  ///< Kelvin-Voigt dashpot [N s/m]; negative: branch off
  /// Bedding moduli; when any is set (not NaN) it replaces the per-tile value: k1 = kb1 * A etc.
  double kb1 = std::numeric_limits<double>::quiet_NaN();  ///< [N/m^3]; NaN = unset
  double kb2 = std::numeric_limits<double>::quiet_NaN();  ///< [N/m^3]; NaN = unset
  double cb1 = std::numeric_limits<double>::quiet_NaN();  ///< [N s/m^3]; NaN = unset
  double cb2 = std::numeric_limits<double>::quiet_NaN();  ///< [N s/m^3]; NaN = unset
  /// Time over which the layer's weight is handed over to the supports from t_ref [s]. Each tile
  /// is first held by a force equal to what it carries at t_ref, removed linearly over this time,
  /// so the supports take the weight gradually. 0 = the paper's sudden release: the whole weight
  /// is a step load on unloaded supports and the layer rings on them at its mass-on-k1 frequency
  /// (18 Hz in the quick preset), which the Kelvin-Voigt dashpot hardly damps (c2 omega >> k1):
  /// the tiles' force swings between 0.35 and 1.87 of the weight plus the load during the ramp
  /// (measured, quick preset; README "Release onto the supports"). Not in the paper.
  double release_time = 0.2;
  /// Whether the tiles may tilt about x and y on a rotational Burgers support (not in the paper):
  /// the Winkler integral of the bedding over a tile's top face, sx x sy, gives the moment
  /// stiffness k1 sy^2 / 12 about x and k1 sx^2 / 12 about y (k_b a^4 / 12 for a square tile of
  /// side a, k1 = k_b a^2), and the same for k2, c1, c2. false: the tiles move vertically only.
  bool rotational = false;
  /// Per-tile rotational values overriding that form on both tilt axes when set (not NaN).
  double k1_rot = std::numeric_limits<double>::quiet_NaN();  ///< [N m/rad]; NaN = derived
  double c1_rot = std::numeric_limits<double>::quiet_NaN();  ///< [N m s/rad]; negative = off
  double k2_rot = std::numeric_limits<double>::quiet_NaN();  ///< [N m/rad]; NaN = derived
  double c2_rot = std::numeric_limits<double>::quiet_NaN();  ///< [N m s/rad]; negative = off
  /// The tiles' vertical support: "burgers" (k1, c1, k2, c2 above; the paper's) or
  /// "kelvin_chain" (a spring chain_k0 in series with an optional Maxwell dashpot chain_c0 and
  /// the Kelvin-Voigt units chain_k[i] || chain_c[i], rheology/kelvin_chain.hpp) [-].
  FoundationModel foundation_model = FoundationModel::Burgers;
  double chain_k0 = 12500.0;             ///< kelvin_chain: series spring [N/m]
  double chain_c0 = -1.0;                ///< kelvin_chain: Maxwell dashpot [N s/m]; negative: off
  std::vector<double> chain_k{6250.0};   ///< kelvin_chain: unit springs, 1..8 of them [N/m]
  std::vector<double> chain_c{12500.0};  ///< kelvin_chain: unit dashpots, as many [N s/m]
  /// kelvin_chain bedding forms, times the tile top area; NaN or empty = unset; a set one
  /// replaces its per-tile key (chain_k0, chain_c0, chain_k, chain_c).
  double chain_kb0 = std::numeric_limits<double>::quiet_NaN();  ///< [N/m^3]; NaN = unset
  double chain_cb0 = std::numeric_limits<double>::quiet_NaN();  ///< [N s/m^3]; NaN = unset
  std::vector<double> chain_kb;                                 ///< [N/m^3]; empty = unset
  std::vector<double> chain_cb;                                 ///< [N s/m^3]; empty = unset

  // [loading]
  /// "ramp" (the paper's: linear to F_max in ramp_time, held to t_end) or "din18134" (load
  /// cycles of DIN 18134 on the nominal stress F / (pi (diameter/2)^2); the schedule sets the end
  /// of the run, F_max, ramp_time and t_end are not used) [-].
  LoadingProtocol protocol = LoadingProtocol::Ramp;
  double F_max = 17715.0;  ///< ramp: final plate load (250 kPa on 0.3 m) [N]
  /// ramp: final nominal stress on the plate [Pa]; NaN = unset. An input only: where it is set
  /// loadPlateLoadConfig() and applyOverride(s) set F_max = sigma_max pi (plate_diameter / 2)^2;
  /// toToml() does not write it.
  double sigma_max = std::numeric_limits<double>::quiet_NaN();
  double ramp_time = 1.78;  ///< ramp: time from the start of loading to F_max [s]
  double t_end = 5.0;       ///< ramp: end of the hold [s]
  /// ramp: a seating stage as DIN 18134's preload: the load rises at the ramp's rate to this
  /// stress on the plate's nominal area, is held for seating_time, then rises on to F_max at the
  /// same rate; the settlement is also read from the end of that hold [Pa]; 0 = none.
  double seating_stress = 0.0;
  double seating_time = 0.3;  ///< ramp: hold at seating_stress [s]
  double din_preload =
      1.0e4;  ///< din18134: preload, settlement zeroed there [Pa] (DIN: 0.01 MN/m^2)
  double din_sigma_max =
      2.5e5;          ///< din18134: top of the first loading [Pa] (paper: 250 kPa; DIN: 0.5 MN/m^2)
  int din_steps = 6;  ///< din18134: equal steps of the first loading [-] (DIN: >= 6)
  double din_change_time = 0.1;  ///< din18134: linear change to each step [s]
  double din_hold = 0.2;         ///< din18134: hold of each step, settlement read at its end [s]
  /// din18134: a settlement since the preload above this during the first loading is reported as
  /// the layer failing before din_sigma_max [m] (10 % of the 0.3 m plate: the usual bearing-failure
  /// settlement of plate and footing tests)
  double din_failure_settlement = 0.03;
  /// cyclic: the stress held between the pulses, reached by a linear rise over the first half
  /// of cyclic_seating_time and held for the second half [Pa] (10 % of the peak: the contact
  /// stress of AASHTO T 307)
  double cyclic_seating_stress = 2.5e4;
  /// cyclic: the seating stage before the first pulse; permanent settlement counts from its end
  /// [s] (0.6 s: longer than the foundation's release_time)
  double cyclic_seating_time = 0.6;
  double cyclic_peak = 2.5e5;  ///< cyclic: peak stress of every pulse (the paper's 250 kPa) [Pa]
  int cyclic_cycles = 100;     ///< cyclic: number of pulses [-]
  double cyclic_pulse = 0.1;   ///< cyclic: haversine pulse duration (AASHTO T 307) [s]
  double cyclic_rest = 0.9;    ///< cyclic: rest at the seating stress after each pulse [s]
  /// cyclic: a stepped schedule, peak stresses ([1e5, 2e5]; a 0.4.0 string "1e5, 2e5" is read
  /// too); when set it replaces cyclic_peak and cyclic_cycles [Pa]; empty = one stage
  std::vector<double> cyclic_peaks;
  /// cyclic: the pulses of each stage of cyclic_peaks, as many integers as it has [-]
  std::vector<double> cyclic_counts;

  // [time]
  double gravity = 10.0;  ///< [m/s^2]
  double t_plate = 1.5;   ///< the plate is placed on the layer [s]
  double t_ref = 2.0;     ///< reference positions stored, foundation switched, loading starts [s]
  double dt = 0.0;        ///< time step [s]; 0 = dt_fraction * Rayleigh step of r_min
  double dt_fraction =
      0.15;  ///< fraction of the Rayleigh time step [-] (why 0.15: docs/validation.md)
  double verlet_distance = 0.0;  ///< neighbour skin [m]; 0 = 0.25 * r_min

  // [output]
  double sample_interval = 0.01;  ///< time series interval [s]
  /// checkpoint every this much simulated time [s]; 0 = only at t_ref
  double checkpoint_interval = 0.5;
  /// a ParaView frame (VTK XML) of settling and of each scenario every this much simulated time
  /// [s]; 0 = no series. 0.025 s: about 130 MB for the whole quick run
  double vtk_interval = 0.025;
  double progress_interval = 2.0;  ///< progress line on stderr every this many wall seconds [s]
  int threads = 2;                 ///< OpenMP threads [-]
  /// Scenarios run at once: 2 = side by side, threads split between them (about twice the peak
  /// memory); 1 = one after the other [-].
  int scenario_jobs = 2;

  /// Not configuration: the keys ("section.name") given by the config files and overrides this
  /// configuration was read from, for validate()'s check of keys that exclude each other (see the
  /// file's head); filled by loadPlateLoadConfig() and applyOverride(s). toToml(),
  /// configFingerprint() and withSectionsReset() ignore it [-].
  std::vector<std::string> given_keys;
};

/// Every problem (non-finite, out of range, inconsistent), naming the key with its section and
/// unit, the value and the allowed range; empty: valid. Checks: every dimensional field finite
/// and positive (dt, verlet_distance, checkpoint_interval, F_max >= 0), r_min <= r_max,
/// 1 <= tiles_n and tiles_nx * tiles_ny <= 1e6, box_size > 2 r_max and > plate.diameter,
/// layer_thickness > 2 r_max, porosity_estimate in (0, 1), poisson in (-1, 0.5), friction and
/// rolling_friction >= 0, restitution in [0.01, 1] (Hertz-Mindlin damping needs e >= 0.01),
/// bedding moduli NaN (unset) or finite (kb1, kb2 > 0; cb1, cb2 > 0 or negative = off), the
/// per-tile Burgers parameters of tileBurgersParams() by rheology::validate (prefix
/// "foundation."), kb1 and kb2 >= 1e4 N/m^3 when set (the paper prints MN/m^3 values as N/m^3),
/// no per-tile value given with its bedding modulus, at most one of F_max and sigma_max given,
/// F_max at most 1.4e7 Pa on the plate (a stress typed as a force; sigma_max likewise, and
/// unset under din18134), 0 < t_plate < t_ref; ramp: t_ref < t_end,
/// t_end >= t_ref + ramp_time (F_max is reached); din18134 (scenarios/din18134.hpp): din_steps
/// >= 3, din_hold, din_change_time, din_preload, din_failure_settlement > 0, din_sigma_max >
/// din_preload and each of its steps (din_sigma_max / din_steps, / 4) above the preload;
/// cyclic: cyclicProblems() (plate_load/cyclic.hpp);
/// 0 < dt_fraction <= 1, vtk_interval >= 0, threads 1..256, seed <= 2^63 - 1 (TOML integers are
/// signed 64-bit), plate.mesh non-empty. Does not open the mesh file (the scene builder does), and
/// does not depend on the machine: hostProblems() compares the particle count with this machine's
/// memory. The choices (loading.protocol, plate.dofs, materials.face_radius,
/// materials.rolling_model) are enums, checked where they are parsed (loadPlateLoadConfig,
/// applyOverride).
std::vector<std::string> validate(const PlateLoadConfig& c);

/// What this machine cannot run (c valid): the particle count estimatedParticleCount() gives
/// must fit its physical memory at the measured bytes per particle (about 8 kB, 18 kB with
/// output.scenario_jobs = 2). Checked before a run, beside validate(); empty when the memory is
/// unknown or the count already exceeds validate()'s machine-independent limit.
std::vector<std::string> hostProblems(const PlateLoadConfig& c);

/// One configuration key, for --help listings and the README.
struct ConfigKeyInfo {
  std::string key;            ///< "section.name", e.g. "particles.r_min"
  std::string unit;           ///< "[m]", "[N s/m^3]", "[-]" dimensionless, "[path]"
  std::string description;    ///< one line
  std::string default_value;  ///< the paper's value, as written in TOML
  /// Written by toToml(); false for an input resolved into another key (loading.sigma_max) [-]
  bool printed = true;
};

/// Every key in file order (sections as listed above), with the defaults of PlateLoadConfig{};
/// the inputs that toToml() leaves out (loading.sigma_max) too.
std::vector<ConfigKeyInfo> configKeys();

/// docs/config-reference.md: every key of configKeys() as Markdown tables, one per section, with
/// its unit, default, the paper's value where its description names one, and the description
/// (plate-load --config-reference prints it; a test compares it with the file).
std::string configReferenceMarkdown();

/// Reads a TOML file over `base` (keys absent from the file keep base's values). Throws IoError
/// naming the path when the file cannot be read; InputError for a TOML syntax error
/// ("FILE:line:column: ..." with toml++'s description) or, listing every problem of the file at
/// once, for unknown keys or sections (with the nearest known key as a suggestion), values of
/// the wrong type or out of an integer's range, and a choice's name it does not allow ("KEY [-] =
/// "NAME" in FILE:line:column is invalid: allowed ..."). Does not call validate(). The file is one
/// source for the keys that exclude each other (see the file's head): it records the keys it
/// gives in given_keys and resolves loading.sigma_max into F_max.
PlateLoadConfig loadPlateLoadConfig(const std::filesystem::path& file, PlateLoadConfig base = {});

/// Applies one command-line override "key=value" (e.g. "loading.F_max=10000",
/// "plate.mesh=assets/plate.obj"; spaces around key and value are ignored). Numbers are parsed
/// strictly (the whole text, std::from_chars; "inf" and "nan" are accepted so that validate()
/// rejects them with the key's range). Throws InputError for a missing '=', an unknown key (with
/// a suggestion), a value that does not parse as the key's type, or a choice's name it does not
/// allow ("loading.protocol [-] = "astm" is invalid: allowed ramp, din18134 or cyclic"); `c` is
/// then unchanged.
void applyOverride(PlateLoadConfig& c, const std::string& assignment);

/// Applies every override in order; throws one InputError listing the problems of all of them
/// (then `c` is unchanged). The overrides are one source for the keys that exclude each other
/// (applyOverride: the one override), like a file (loadPlateLoadConfig).
void applyOverrides(PlateLoadConfig& c, const std::vector<std::string>& assignments);

/// Whether `key` ("section.name") lies in one of the sections ("materials" covers
/// "materials.plate.friction").
bool inSections(std::string_view key, std::span<const std::string_view> sections);

/// c with every key of the listed sections ("output", "loading", ...; a section also covers its
/// sub-tables: "materials" covers "materials.plate") copied from PlateLoadConfig{}, member by
/// member through the key table, so keys added to those sections later are reset too.
PlateLoadConfig withSectionsReset(const PlateLoadConfig& c,
                                  std::span<const std::string_view> sections);

/// The rolling law named by materials.rolling_model ("yade", "epsd2", "none"), or nullopt; the
/// names are rheology::rollingModelName's.
std::optional<rheology::RollingModel> parseRollingModel(std::string_view name);

/// The rolling parameters of the material phase (t >= t_plate): model, kr, ktw, eta.
rheology::RollingParams rollingParams(const PlateLoadConfig& c);

/// Top area of one tile (box_size / tiles_nx) * (box_size / tiles_ny) [m^2].
double tileTopArea(const PlateLoadConfig& c);

/// The Burgers parameters of each tile's support [N/m, N s/m]: foundation.k1, c1, k2, c2, each
/// replaced by its bedding modulus times tileTopArea() where that modulus is set (not NaN). A
/// negative cb1 or cb2 stays negative (part off).
rheology::BurgersParams tileBurgersParams(const PlateLoadConfig& c);

/// The rotational Burgers parameters of each tile's support about world axis 0 (x) or 1 (y)
/// [N m/rad, N m s/rad]: tileBurgersParams() times the tile's side across the axis squared / 12
/// (sy about x, sx about y; the sign of a switched-off dashpot kept), each replaced by
/// foundation.k1_rot, c1_rot, k2_rot, c2_rot where set (not NaN).
rheology::BurgersParams tileRotationalParams(const PlateLoadConfig& c, int axis);

/// The Kelvin-chain parameters of each tile's vertical support (foundation.model =
/// "kelvin_chain") [N/m, N s/m]: chain_k0, chain_c0, chain_k, chain_c, each replaced by its
/// bedding form times tileTopArea() where that is set (a negative dashpot stays negative).
rheology::KelvinChainParams tileChainParams(const PlateLoadConfig& c);

/// Whether the tiles' vertical supports are Kelvin chains (foundation.model = "kelvin_chain").
bool usesKelvinChain(const PlateLoadConfig& c);

/// Particle count that fills the layer: layer_thickness * box_size^2 * (1 - porosity_estimate)
/// divided by the mean sphere volume (4/3) pi E[r^3], E[r^3] = (r_max^4 - r_min^4) /
/// (4 (r_max - r_min)) for radii uniform in [r_min, r_max] (r_min^3 when they are equal) [-].
double estimatedParticleCount(const PlateLoadConfig& c);

/// The whole configuration as TOML: every key with its value (doubles in shortest round-trip
/// form), unit and description as a comment, grouped by section. Loading it back gives the same
/// configuration bit for bit.
std::string toToml(const PlateLoadConfig& c);

/// A stable 16-hex-digit hash (FNV-1a 64) of every "key = value" line of toToml() (comments
/// excluded, so rewording a description does not change it): checks that a checkpoint belongs
/// to the configuration of a resumed run.
std::string configFingerprint(const PlateLoadConfig& c);

}  // namespace subgrade::scenarios
