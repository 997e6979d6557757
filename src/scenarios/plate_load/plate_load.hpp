#pragma once
/// The plate load test of paper §2.3: a granular layer in a 1 m x 1 m funnel of frictionless
/// walls on 40 x 40 bottom tiles (fixed, or held by Burgers supports from t_ref on), a faceted
/// steel plate loaded to F_max. Used by the plate-load executable and the tests.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/sphere.hpp"
#include "io/checkpoint.hpp"
#include "scenarios/din18134.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/cyclic.hpp"
#include "world/burgers_support.hpp"
#include "world/dem_world.hpp"
#include "world/rotational_support.hpp"

namespace subgrade::scenarios {

enum class PlateScenario { Fixed, Viscoelastic };
const char* scenarioName(PlateScenario s);

/// One row of timeseries.csv.
struct TimeSeriesRow {
  double t = 0.0;                 ///< [s]
  double F = 0.0;                 ///< load applied to the plate (downward) [N]
  double plate_settlement = 0.0;  ///< plate displacement since t_ref, positive down [m]
  double tiles_force_z =
      0.0;  ///< sum of the vertical forces the tiles receive from the layer, positive down [N]
  double tiles_mean_uz = 0.0;  ///< mean tile displacement since t_ref, negative down [m]
  double tiles_max_uz =
      0.0;  ///< displacement of the tile that moved most (signed, negative down) [m]
  double kinetic_energy = 0.0;    ///< of all bodies [J]
  double unbalanced_force = 0.0;  ///< mean |net force| on particles / mean |contact force| [-]
  /// Angle of the plate's axis from the vertical [rad] (0 without a plate; NaN in rows of a run
  /// resumed from a time series that had no such column)
  double plate_tilt = 0.0;
};

/// Measured properties of the settled layer.
struct LayerInfo {
  int particles = 0;
  double thickness = 0.0;  ///< mean height of the top surface above the tiles [m]
  double porosity = 0.0;   ///< 1 - particle volume / (L^2 thickness) [-]
  /// Mean coordination number: contacts per particle at the last force evaluation, every contact
  /// (particle, tile, wall) counted, a particle-particle contact for both particles [-]
  double coordination = 0.0;
};

/// The scene and its state; one instance per run (settling, or one scenario).
class PlateLoadSimulation {
 public:
  /// Builds walls, tiles and the loose packing, or the spheres of particles.packing (no plate
  /// yet). Throws InputError on a bad config, a plate mesh that does not match plate.diameter or
  /// a packing that does not fit the scene (packingProblems); IoError on an unreadable packing.
  PlateLoadSimulation(const PlateLoadConfig& cfg, const TriangleMesh& plate_mesh);
  // The world's load callback refers to this object: it must stay where it was built.
  PlateLoadSimulation(const PlateLoadSimulation&) = delete;
  PlateLoadSimulation& operator=(const PlateLoadSimulation&) = delete;

  /// Places the plate on the layer: centred on the box, its lowest face a hair above the highest
  /// particle under its footprint.
  void placePlate();
  bool hasPlate() const { return m_plate != kNoBody; }

  /// An imported specimen (particles.packing): every body at rest (atRest) at the time and step
  /// count of `steps` steps of dt from 0, as if the run had stepped there.
  void placeAtRest(long steps);
  /// The particles at time() [m], in body order: what specimen.txt holds.
  std::vector<Sphere> particleSpheres() const;

  /// Switches to a scenario at t_ref: stores every position as the reference; for viscoelastic
  /// the tiles are released vertically onto Burgers supports; the plate load ramps from here.
  void beginScenario(PlateScenario s);

  [[nodiscard]] world::StepReport step() { return m_world->step(); }
  double time() const { return m_world->time(); }
  double dt() const { return m_world->timeStep(); }
  const world::DemWorld& world() const { return *m_world; }
  int particleCount() const { return m_n_particles; }

  /// The load on the plate at time t [N]: 0 before t_ref; ramp: linear to F_max in ramp_time,
  /// then F_max; din18134: the schedule's nominal stress at t - t_ref times plateArea().
  double plateLoad(double t) const;
  /// din18134: the settlements read so far at the ends of the holds, zeroed at the preload
  /// reading (empty for the ramp protocol or before the preload reading).
  std::vector<din18134::Reading> dinReadings() const;
  TimeSeriesRow sample() const;
  LayerInfo measureLayer() const;

  /// Snapshot for a checkpoint, and the reverse into a freshly built simulation.
  io::Checkpoint capture(const std::string& label, const std::string& fingerprint) const;
  void restore(const io::Checkpoint& c);

  /// Writes tiles.csv, particles.csv, particles.vtk, tiles.vtk, plate.vtk and scene.json into dir.
  void writeState(const std::filesystem::path& dir) const;

  /// The files of one frame of a ParaView series, relative to the series folder.
  struct FrameFiles {
    std::string particles, tiles, plate;
  };
  /// Writes frame `index` of a series at forceTime() into dir/frames/ (each file atomically):
  /// particles_NNNNNN.vtp (point arrays radius [m], displacement since t_ref [m] (zero before
  /// t_ref), velocity [m/s], id), tiles_NNNNNN.vtu (cell arrays Fz [N, positive down], uz [m]) and
  /// plate_NNNNNN.vtp (the plate's triangles where it is; no points before it is placed).
  FrameFiles writeFrame(const std::filesystem::path& dir, int index) const;

  double rayleighTimeStep() const { return m_dt_rayleigh; }
  /// Vertical force each tile receives from the layer at the last step, positive down [N].
  std::vector<double> tileForces() const;
  /// Tile centres at the last force evaluation [m].
  std::vector<Vec3> tileCentres() const;
  /// What the tile outputs draw, per tile: centre [m], half extents [m] and vertical displacement
  /// since t_ref [m, negative down].
  struct TileGeometry {
    std::vector<Vec3> centre, half_extents;
    std::vector<double> uz;
  };
  TileGeometry tileGeometry() const;
  /// Total weight of the particles [N].
  double particleWeight() const;
  PlateScenario scenario() const { return m_scenario; }
  /// Viscoelastic scenario: the total force that holds the tiles at t_ref, handed over to their
  /// supports linearly over foundation.release_time (0 before the first step after t_ref and for
  /// a sudden release) [N], and the part of it still held at time t.
  double releaseHeldTotal() const;
  double releaseFraction(double t) const;

 private:
  void applyLoad(world::DemWorld& w);
  void applyRelease(world::DemWorld& w);
  Vec3 referencePosition(BodyId i) const;

  PlateLoadConfig m_cfg;
  TriangleMesh m_mesh;  // centroid at the origin
  Mat3 m_plate_inertia = Mat3::Identity();
  double m_plate_thickness = 0.0, m_plate_radius = 0.0;
  std::unique_ptr<world::DemWorld> m_world;
  std::vector<BodyId> m_tiles, m_walls;
  BodyId m_first_particle = 0;
  int m_n_particles = 0;
  BodyId m_plate = kNoBody;
  double m_dt_rayleigh = 0.0;
  world::BurgersSupport* m_support = nullptr;
  world::RotationalBurgersSupport* m_rot_support = nullptr;  // foundation.rotational only
  // Release of the tiles onto their supports: each tile's force at t_ref, taken at the first
  // force evaluation of the scenario (m_release_pending until then).
  std::vector<double> m_release_hold;
  bool m_release_pending = false;
  PlateScenario m_scenario = PlateScenario::Fixed;
  bool m_started_scenario = false;
  std::vector<Vec3> m_reference;              // every body at t_ref (empty before)
  std::vector<din18134::Step> m_schedule;     // din18134 only
  std::vector<din18134::Reading> m_readings;  // settlement since t_ref, in schedule order
  CyclicSchedule m_cyclic;                    // cyclic only: parsed once, read every step
};

/// The DIN 18134 parameters of the [loading] keys, plate radius aside.
din18134::Protocol dinProtocol(const PlateLoadConfig& c);
/// Nominal contact area of the plate pi (plate.diameter / 2)^2 [m^2] (DIN's sigma_0 = F / area).
double plateArea(const PlateLoadConfig& c);
/// End of the loading [s]: ramp: t_end; din18134: t_ref plus the schedule's duration.
double loadingEndTime(const PlateLoadConfig& c);
/// Load held at the end of the loading [N]: ramp: F_max; din18134: the last reloading step's.
double finalPlateLoad(const PlateLoadConfig& c);
/// Start of the last constant-load stretch [s]: ramp: t_ref + ramp_time; din18134: the last hold.
double finalHoldStart(const PlateLoadConfig& c);
/// The ramp protocol's plate load at time t [N]: 0 before t_ref, then linear to F_max in
/// ramp_time and held; with loading.seating_stress, up at that rate to the seating load, held for
/// seating_time, then on at the same rate to F_max.
double rampPlateLoad(const PlateLoadConfig& c, double t);
/// ramp with loading.seating_stress: the end of the seating hold, where the settlement is read
/// from; t_ref otherwise [s].
double seatingReadTime(const PlateLoadConfig& c);

/// The DIN 18134 result of one scenario (load_settlement.csv, ev.json).
struct DinResult {
  std::vector<din18134::Reading> readings;  ///< in schedule order, settlement since the preload
  din18134::Evaluation ev;                  ///< fits, Ev1, Ev2, Ev2/Ev1
  bool complete = false;                    ///< every reading of the schedule was taken
  bool failed = false;                      ///< the layer failed before din_sigma_max
  std::string failure;                      ///< what failed, in words (empty if not)
  std::string ev_json;                      ///< the text of ev.json
};

/// Evaluates the readings of a din18134 run and writes dir/load_settlement.csv and dir/ev.json;
/// returns the result (also for summary.json and the console).
DinResult writeDinResults(const PlateLoadConfig& c, const std::vector<din18134::Reading>& readings,
                          const std::filesystem::path& dir);

}  // namespace subgrade::scenarios

// The run API (runPlateLoad, its options and what it reports) is declared in run.hpp; included
// here so that a caller of the scene sees it too.
#include "scenarios/plate_load/run.hpp"
