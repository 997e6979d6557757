#include "scenarios/plate_load/plate_load.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "core/sphere.hpp"
#include "io/output_file.hpp"
#include "io/result_schema.hpp"
#include "io/vtk_writer.hpp"
#include "io/vtk_xml.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "scenarios/materials.hpp"
#include "scenarios/packing.hpp"
#include "scenarios/plate_load/checkpoint_files.hpp"
#include "scenarios/plate_load/preflight.hpp"
#include "scenarios/plate_load/strike_off.hpp"

namespace subgrade::scenarios {

namespace {}  // namespace

const char* scenarioName(PlateScenario s) {
  return s == PlateScenario::Fixed ? "fixed" : "viscoelastic";
}

PlateLoadSimulation::PlateLoadSimulation(const PlateLoadConfig& cfg, const TriangleMesh& plate_mesh)
    : m_cfg(cfg) {
  Problems pr;
  pr.addAll(validate(cfg));
  pr.addAll(checkClosed(plate_mesh), "plate.mesh " + cfg.plate_mesh + ": ");
  pr.throwIfAny();

  // The plate: centroid at the origin, mass prescribed (paper: 10 kg), geometry from the mesh.
  const MeshMassProperties unit = computeMassProperties(plate_mesh, 1.0);
  m_mesh = translated(plate_mesh, -unit.centroid);
  m_plate_inertia = scaledToMass(unit, cfg.plate_mass).inertia;
  const Aabb bb = boundingBox(m_mesh);
  m_plate_thickness = bb.max.z() - bb.min.z();
  for (const Vec3& v : m_mesh.vertices)
    m_plate_radius = std::max(m_plate_radius, v.head<2>().norm());
  if (std::abs(2.0 * m_plate_radius - cfg.plate_diameter) > 0.01 * cfg.plate_diameter)
    pr.add("plate.mesh " + cfg.plate_mesh + " has a diameter of " +
           formatValue(2.0 * m_plate_radius) +
           " m but plate.diameter = " + formatValue(cfg.plate_diameter) + " m: allowed within 1 %");
  if (2.0 * m_plate_radius >= cfg.box_size)
    pr.add("plate.mesh " + cfg.plate_mesh +
           " does not fit in the box (geometry.box_size = " + formatValue(cfg.box_size) + " m)");
  pr.throwIfAny();

  // Time step: a fraction of the Rayleigh time step of the smallest particle.
  m_dt_rayleigh = rheology::rayleighTimeStep(cfg.r_min, cfg.particles.density, cfg.particles.young,
                                             cfg.particles.poisson);
  const double dt = cfg.dt > 0.0 ? cfg.dt : cfg.dt_fraction * m_dt_rayleigh;

  // The loose packing above the tiles (top faces at z = 0), sized to the target layer; or the
  // imported specimen, checked against this scene.
  const double L = cfg.box_size;
  std::vector<Sphere> spheres;
  if (cfg.packing.empty()) {
    LoosePackingParams pp;
    pp.r_min = cfg.r_min;
    pp.r_max = cfg.r_max;
    pp.box_min = Vec3(0, 0, 0);
    pp.count = static_cast<int>(std::lround(estimatedParticleCount(cfg)));
    pp.seed = cfg.seed;
    pp.box_max = Vec3(L, L, 1.0);
    pp.box_max.z() = requiredHeight(pp);
    pr.addAll(validate(pp), "packing: ");
    pr.throwIfAny();
    spheres = generateLoosePacking(pp);
  } else {
    spheres = loadPacking(cfg);
    // The levelled test spot: the struck particles are never placed.
    if (cfg.strike_off > 0.0) spheres = strikeOff(spheres, cfg).kept;
  }
  double z_top = 0.0;
  for (const Sphere& s : spheres) z_top = std::max(z_top, s.center.z() + s.radius);

  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -cfg.gravity);
  ws.dt = dt;
  ws.threads = cfg.threads;
  ws.verlet_distance = cfg.verlet_distance > 0.0 ? cfg.verlet_distance : 0.25 * cfg.r_min;
  ws.domain_min = Vec3(-0.2 * L, -0.2 * L, -cfg.tile_height - 0.5 * L);
  ws.domain_max = Vec3(1.2 * L, 1.2 * L, z_top + 0.5 * L);
  m_world = std::make_unique<world::DemWorld>(ws);
  world::DemWorld& w = *m_world;
  setPlateLoadContactModels(w, cfg, GranularPhase::Deposition);

  m_walls = addSquareFunnel(w, L, -cfg.tile_height, z_top + 0.1 * L, cfg.wall_thickness);
  // Tiles: dynamic boxes held fixed until t_ref, each carrying a permanent upward force equal to
  // its own weight (the geostatic balance of the paper).
  const double sx = L / cfg.tiles_nx, sy = L / cfg.tiles_ny;
  for (int j = 0; j < cfg.tiles_ny; ++j) {
    for (int i = 0; i < cfg.tiles_nx; ++i) {
      world::BoxDef b;
      b.position = Vec3((i + 0.5) * sx, (j + 0.5) * sy, -0.5 * cfg.tile_height);
      b.half_extents = Vec3(0.5 * sx, 0.5 * sy, 0.5 * cfg.tile_height);
      b.mass = cfg.tiles.density * sx * sy * cfg.tile_height;
      b.material = kTiles;
      b.dofs = world::DofMask::fixed();
      const BodyId id = w.addBox(b);
      w.setPersistentForce(id, Vec3(0, 0, b.mass * cfg.gravity));
      m_tiles.push_back(id);
    }
  }
  m_first_particle = w.bodyCount();
  for (const Sphere& s : spheres) {
    world::SphereDef d;
    d.position = s.center;
    d.radius = s.radius;
    d.density = cfg.particles.density;
    d.material = kParticles;
    w.addSphere(d);
  }
  m_n_particles = static_cast<int>(spheres.size());
  w.addCallback([this](world::DemWorld& wd) { applyLoad(wd); });
}

void PlateLoadSimulation::placePlate() {
  SUBGRADE_ASSERT(!hasPlate(), "the plate is placed once");
  world::DemWorld& w = *m_world;
  // Specimen preparation ends here: the materials' own friction and rolling law from now on.
  setPlateLoadContactModels(w, m_cfg, GranularPhase::Material);
  const Vec3 c(0.5 * m_cfg.box_size, 0.5 * m_cfg.box_size, 0.0);
  double z_top = 0.0;
  for (int k = 0; k < m_n_particles; ++k) {
    const BodyId i = m_first_particle + k;
    const Vec3& x = w.position(i);
    if ((x - c).head<2>().norm() < m_plate_radius + w.radius(i))
      z_top = std::max(z_top, x.z() + w.radius(i));
  }
  world::MeshDef md;
  md.mesh = &m_mesh;
  md.position = Vec3(c.x(), c.y(), z_top + 0.05 * m_cfg.r_min + 0.5 * m_plate_thickness);
  md.mass = m_cfg.plate_mass;
  md.inertia = m_plate_inertia;
  for (const Vec3& v : m_mesh.vertices) md.bounding_radius = std::max(md.bounding_radius, v.norm());
  md.material = kPlate;
  // A plate load test's jack holds the plate centred and its ball seat lets it tilt ("guided").
  switch (m_cfg.plate_dofs) {
    case PlateDofs::Free:
      md.dofs = world::DofMask::free();
      break;
    case PlateDofs::Vertical:
      md.dofs = world::DofMask::verticalOnly();
      break;
    case PlateDofs::Guided:
      md.dofs = world::DofMask{Vec3(0, 0, 1), Vec3::Ones()};
      break;
  }
  m_plate = w.addMesh(md);
}

void PlateLoadSimulation::placeAtRest(long steps) {
  world::WorldState s = atRest(m_world->captureState());
  s.steps = steps;
  // The world adds dt once per step: the same sum gives the time a deposition reaches there.
  s.time = 0.0;
  for (long k = 0; k < steps; ++k) s.time += s.dt;
  m_world->restoreState(s);
}

std::vector<Sphere> PlateLoadSimulation::particleSpheres() const {
  std::vector<Sphere> out(static_cast<size_t>(m_n_particles));
  for (int k = 0; k < m_n_particles; ++k)
    out[k] = Sphere{m_world->position(m_first_particle + k), m_world->radius(m_first_particle + k)};
  return out;
}

void PlateLoadSimulation::beginScenario(PlateScenario s) {
  SUBGRADE_ASSERT(!m_started_scenario, "one scenario per simulation");
  world::DemWorld& w = *m_world;
  m_scenario = s;
  m_started_scenario = true;
  m_reference.resize(static_cast<size_t>(w.bodyCount()));
  for (int i = 0; i < w.bodyCount(); ++i) m_reference[i] = w.position(i);
  if (s == PlateScenario::Viscoelastic) {
    // Rotational foundation: the tiles also tilt about x and y, on their moment supports.
    const world::DofMask tile_dofs = m_cfg.rotational ? world::DofMask{Vec3(0, 0, 1), Vec3(1, 1, 0)}
                                                      : world::DofMask::verticalOnly();
    for (BodyId t : m_tiles) w.setDofs(t, tile_dofs);
    m_support = usesKelvinChain(m_cfg)
                    ? &w.emplaceCallback<world::BurgersSupport>(w, m_tiles, tileChainParams(m_cfg),
                                                                world::kVerticalAxis)
                    : &w.emplaceCallback<world::BurgersSupport>(
                          w, m_tiles, tileBurgersParams(m_cfg), world::kVerticalAxis);
    if (m_cfg.rotational) {
      const rheology::BurgersParams about_x = tileRotationalParams(m_cfg, 0);
      m_rot_support = &w.emplaceCallback<world::RotationalBurgersSupport>(
          w, m_tiles,
          std::array<rheology::BurgersParams, 3>{about_x, tileRotationalParams(m_cfg, 1), about_x},
          world::kTiltAxes);
    }
    if (m_cfg.release_time > 0.0) {
      m_release_pending = true;
      w.addCallback([this](world::DemWorld& wd) { applyRelease(wd); });
    }
  }
  if (isCyclic(m_cfg)) m_cyclic = cyclicSchedule(m_cfg);
  if (m_cfg.protocol == LoadingProtocol::Din18134) {
    m_schedule = din18134::schedule(dinProtocol(m_cfg));
    // The settlement is read at the end of each hold: the first step whose force time reaches it
    // (within half a step: the reading times are not multiples of dt).
    w.addObserver([this](const world::DemWorld& wd) {
      if (m_readings.size() >= m_schedule.size() || !hasPlate()) return;
      const din18134::Step& st = m_schedule[m_readings.size()];
      const double t = wd.forceTime();
      if (t < m_cfg.t_ref + st.t_read - 0.5 * wd.timeStep()) return;
      const double settlement = m_reference[m_plate].z() - wd.positionAtForces(m_plate).z();
      m_readings.push_back({st.cycle, st.branch, st.sigma, settlement, t});
    });
  }
}

double PlateLoadSimulation::plateLoad(double t) const {
  if (!m_started_scenario || t < m_cfg.t_ref) return 0.0;
  if (!m_schedule.empty())
    return din18134::stressAt(m_schedule, t - m_cfg.t_ref) * plateArea(m_cfg);
  if (!m_cyclic.stages.empty()) return m_cyclic.stressAt(t - m_cfg.t_ref) * plateArea(m_cfg);
  return rampPlateLoad(m_cfg, t);
}

std::vector<din18134::Reading> PlateLoadSimulation::dinReadings() const {
  std::vector<din18134::Reading> out = m_readings;
  const double zero = out.empty() ? 0.0 : out.front().settlement;  // the preload reading
  for (auto& r : out) r.settlement -= zero;
  return out;
}

void PlateLoadSimulation::applyLoad(world::DemWorld& w) {
  if (m_plate == kNoBody) return;
  // Called in the pre-integration phase: time() is the force-evaluation time.
  const double F = plateLoad(w.time());
  if (F > 0.0) w.addForce(m_plate, Vec3(0, 0, -F));
}

void PlateLoadSimulation::applyRelease(world::DemWorld& w) {
  // Pre-integration: the contact forces are this step's. At the first step after t_ref each tile
  // is held by exactly what the layer puts on it, so nothing moves at the switch; the holding
  // force then decreases linearly and the supports take the weight over without a step load.
  if (m_release_pending) {
    m_release_hold.resize(m_tiles.size());
    for (size_t k = 0; k < m_tiles.size(); ++k) m_release_hold[k] = -w.contactForce(m_tiles[k]).z();
    m_release_pending = false;
  }
  const double s = releaseFraction(w.time());
  if (s <= 0.0) return;
  for (size_t k = 0; k < m_tiles.size(); ++k)
    w.addForce(m_tiles[k], Vec3(0, 0, s * m_release_hold[k]));
}

double PlateLoadSimulation::releaseFraction(double t) const {
  if (m_release_hold.empty() || m_cfg.release_time <= 0.0) return 0.0;
  return std::clamp(1.0 - (t - m_cfg.t_ref) / m_cfg.release_time, 0.0, 1.0);
}

double PlateLoadSimulation::releaseHeldTotal() const {
  double sum = 0.0;
  for (double f : m_release_hold) sum += f;
  return sum;
}

Vec3 PlateLoadSimulation::referencePosition(BodyId i) const {
  return m_reference.empty() ? m_world->positionAtForces(i) : m_reference[i];
}

TimeSeriesRow PlateLoadSimulation::sample() const {
  const world::DemWorld& w = *m_world;
  TimeSeriesRow r;
  r.t = w.forceTime();
  r.F = plateLoad(r.t);
  if (hasPlate()) {
    r.plate_settlement = referencePosition(m_plate).z() - w.positionAtForces(m_plate).z();
    // The orientation is the step's end (one step after forceTime(): a tilt rate of 1e-3 rad/s
    // moves it by 1e-8 rad); atan2 keeps small angles exact, where acos(n_z) would not.
    const Vec3 axis = w.orientation(m_plate) * Vec3::UnitZ();
    r.plate_tilt = std::atan2(std::hypot(axis.x(), axis.y()), std::abs(axis.z()));
  }
  double sum_uz = 0.0;
  for (BodyId t : m_tiles) {
    r.tiles_force_z += -w.contactForce(t).z();
    const double uz = w.positionAtForces(t).z() - referencePosition(t).z();
    sum_uz += uz;
    if (std::abs(uz) > std::abs(r.tiles_max_uz)) r.tiles_max_uz = uz;
  }
  r.tiles_mean_uz = m_tiles.empty() ? 0.0 : sum_uz / static_cast<double>(m_tiles.size());
  r.kinetic_energy = w.kineticEnergy();
  double net = 0.0;
  for (int k = 0; k < m_n_particles; ++k) net += w.force(m_first_particle + k).norm();
  // Sampled inside the time loop: the world sums the contact forces in place (no allocation).
  const double contact = w.contactForceMagnitudeSum();
  const int n_contacts = w.activeContactCount();
  r.unbalanced_force =
      (n_contacts == 0 || contact == 0.0) ? 0.0 : (net / m_n_particles) / (contact / n_contacts);
  return r;
}

LayerInfo PlateLoadSimulation::measureLayer() const {
  const world::DemWorld& w = *m_world;
  LayerInfo info;
  info.particles = m_n_particles;
  const double L = m_cfg.box_size, cell = 2.0 * m_cfg.r_max;
  const int n = std::max(1, static_cast<int>(L / cell));
  std::vector<double> top(static_cast<size_t>(n * n), -kInf);
  double volume = 0.0;
  for (int k = 0; k < m_n_particles; ++k) {
    const BodyId i = m_first_particle + k;
    const Vec3& x = w.position(i);
    const int cx = std::clamp(static_cast<int>(x.x() / L * n), 0, n - 1);
    const int cy = std::clamp(static_cast<int>(x.y() / L * n), 0, n - 1);
    top[cx + n * cy] = std::max(top[cx + n * cy], x.z() + w.radius(i));
    volume += sphereVolume(w.radius(i));
  }
  double sum = 0.0;
  int used = 0;
  for (double t : top)
    if (std::isfinite(t)) {
      sum += t;
      ++used;
    }
  // Tile tops are at z = 0 until the foundation moves.
  info.thickness = used ? sum / used : 0.0;
  info.porosity = info.thickness > 0.0 ? 1.0 - volume / (L * L * info.thickness) : 0.0;
  // Coordination from the contacts of the last force evaluation (none before the first step).
  long ends = 0;
  const BodyId last = m_first_particle + m_n_particles;
  for (const world::ContactInfo& c : w.contacts()) {
    ends += (c.a >= m_first_particle && c.a < last) ? 1 : 0;
    ends += (c.b >= m_first_particle && c.b < last) ? 1 : 0;
  }
  info.coordination = m_n_particles ? static_cast<double>(ends) / m_n_particles : 0.0;
  return info;
}

io::Checkpoint PlateLoadSimulation::capture(const std::string& label,
                                            const std::string& fingerprint) const {
  io::Checkpoint c;
  c.label = label;
  c.config_fingerprint = fingerprint;
  c.world = m_world->captureState();
  if (m_support) {
    for (int k = 0; k < m_support->size(); ++k)
      c.support_reference.push_back(m_support->reference(k));
    c.support_states = m_support->states();
    if (m_support->isKelvinChain())
      c.arrays.emplace_back("kelvin_chain_support_state", m_support->chainStateArray());
  }
  if (m_rot_support) {  // per tile: reference quaternion (x, y, z, w), then s, z, u_prev per axis
    std::vector<double> ref, state;
    for (int k = 0; k < m_rot_support->size(); ++k) {
      const Quat& q = m_rot_support->reference(k);
      ref.insert(ref.end(), {q.x(), q.y(), q.z(), q.w()});
      for (const rheology::BurgersState& s : m_rot_support->states()[static_cast<size_t>(k)])
        state.insert(state.end(), {s.s, s.z, s.u_prev});
    }
    c.arrays.emplace_back("rotational_support_reference", std::move(ref));
    c.arrays.emplace_back("rotational_support_state", std::move(state));
  }
  c.scalars.emplace_back("has_plate", hasPlate() ? 1.0 : 0.0);
  // The release of the tiles (viscoelastic, release_time > 0): pending, or each tile's hold.
  if (m_support && m_cfg.release_time > 0.0) {
    c.scalars.emplace_back("release_pending", m_release_pending ? 1.0 : 0.0);
    if (!m_release_hold.empty())
      c.arrays.emplace_back(std::string(io::kReleaseHoldArray), m_release_hold);
  }
  // din18134: the readings taken so far (settlement since t_ref and time of each).
  if (!m_schedule.empty())
    c.scalars.emplace_back("din_readings", static_cast<double>(m_readings.size()));
  for (size_t k = 0; k < m_readings.size(); ++k) {
    c.scalars.emplace_back("din_reading_" + std::to_string(k) + "_settlement",
                           m_readings[k].settlement);
    c.scalars.emplace_back("din_reading_" + std::to_string(k) + "_t", m_readings[k].t);
  }
  return c;
}

void PlateLoadSimulation::restore(const io::Checkpoint& c) {
  const io::ScalarTable scalars(c);  // the DIN readings: one lookup each, not a search each
  const auto has_plate = scalars.find("has_plate");
  if (has_plate && *has_plate > 0.5 && !hasPlate()) placePlate();
  m_world->restoreState(c.world);
  if (m_support) {
    if (c.support_states.size() != static_cast<size_t>(m_support->size()))
      throw InputError({"checkpoint '" + c.label + "' has no foundation state for " +
                        std::to_string(m_support->size()) + " tiles"});
    m_support->restore(c.support_reference, c.support_states);
    if (m_support->isKelvinChain()) {
      const std::vector<double>* chain = io::findArray(c, "kelvin_chain_support_state");
      if (!chain || !m_support->restoreChainState(*chain))
        throw InputError({"checkpoint '" + c.label + "' has no Kelvin-chain foundation state for " +
                          std::to_string(m_support->size()) + " tiles"});
    }
    if (m_rot_support) {
      const size_t n = static_cast<size_t>(m_rot_support->size());
      const std::vector<double>* ref = io::findArray(c, "rotational_support_reference");
      const std::vector<double>* state = io::findArray(c, "rotational_support_state");
      if (!ref || !state || ref->size() != 4 * n || state->size() != 9 * n)
        throw InputError({"checkpoint '" + c.label + "' has no rotational foundation state for " +
                          std::to_string(n) + " tiles"});
      std::vector<Quat> q(n);
      std::vector<std::array<rheology::BurgersState, 3>> st(n);
      for (size_t k = 0; k < n; ++k) {
        const double* r = ref->data() + 4 * k;
        q[k] = Quat(r[3], r[0], r[1], r[2]);
        for (size_t ax = 0; ax < 3; ++ax) {
          const double* s = state->data() + 9 * k + 3 * ax;
          st[k][ax] = rheology::BurgersState{s[0], s[1], s[2]};
        }
      }
      m_rot_support->restore(std::move(q), std::move(st));
    }
    if (m_cfg.release_time > 0.0) {
      const auto pending = scalars.find("release_pending");
      if (!pending)
        throw InputError({"checkpoint '" + c.label + "' has no state of the tiles' release"});
      m_release_pending = *pending > 0.5;
      m_release_hold.clear();
      if (!m_release_pending) {
        const std::vector<double>* hold = io::findArray(c, io::kReleaseHoldArray);
        if (!hold || hold->size() != m_tiles.size())
          throw InputError({"checkpoint '" + c.label + "' has " +
                            (hold ? std::to_string(hold->size()) : std::string("no")) +
                            " release holds for " + std::to_string(m_tiles.size()) + " tiles"});
        m_release_hold = *hold;
      }
    }
  }
  m_readings.clear();
  const auto n = scalars.find("din_readings");
  if (n && !m_schedule.empty()) {
    if (*n > static_cast<double>(m_schedule.size()))
      throw InputError(
          {"checkpoint '" + c.label + "' has more DIN 18134 readings than the schedule has steps"});
    for (size_t k = 0; k < static_cast<size_t>(*n); ++k) {
      const auto s = scalars.find("din_reading_" + std::to_string(k) + "_settlement");
      const auto t = scalars.find("din_reading_" + std::to_string(k) + "_t");
      if (!s || !t)
        throw InputError(
            {"checkpoint '" + c.label + "' lacks DIN 18134 reading " + std::to_string(k)});
      const din18134::Step& st = m_schedule[k];
      m_readings.push_back({st.cycle, st.branch, st.sigma, *s, *t});
    }
  }
}

namespace {
void writeCsvRows(const std::filesystem::path& file, const std::string& header,
                  const std::function<void(io::OutputFile&)>& rows) {
  io::OutputFile f(file);
  f.printf("%s\n", header.c_str());
  rows(f);
  f.commit();
}
}  // namespace

void PlateLoadSimulation::writeState(const std::filesystem::path& dir) const {
  const world::DemWorld& w = *m_world;
  io::makeDirectories(dir);
  const std::vector<double> fz = tileForces();
  const TileGeometry tiles = tileGeometry();
  writeCsvRows(dir / io::TilesCsv::file, io::csvHeader(io::TilesCsv::columns),
               [&](io::OutputFile& f) {
                 for (size_t k = 0; k < m_tiles.size(); ++k)
                   f.printf("%d,%d,%.9g,%.9g,%.9g,%.9g\n", static_cast<int>(k) % m_cfg.tiles_nx,
                            static_cast<int>(k) / m_cfg.tiles_nx, tiles.centre[k].x(),
                            tiles.centre[k].y(), fz[k],
                            0.0 - tiles.uz[k]);  // settlement, positive down; never -0
               });
  if (m_rot_support) {  // foundation.rotational: each tile's tilt and the moment of its support
    writeCsvRows(dir / io::TilesRotationCsv::file, io::csvHeader(io::TilesRotationCsv::columns),
                 [&](io::OutputFile& f) {
                   for (int k = 0; k < m_rot_support->size(); ++k) {
                     const Vec3& th = m_rot_support->rotation(k);
                     const Vec3& m = m_rot_support->moment(k);
                     f.printf("%d,%d,%.9g,%.9g,%.9g,%.9g\n", k % m_cfg.tiles_nx, k / m_cfg.tiles_nx,
                              th.x(), th.y(), m.x(), m.y());
                   }
                 });
  }
  std::vector<Vec3> pos(static_cast<size_t>(m_n_particles)), disp(pos.size()), vel(pos.size());
  std::vector<double> rad(pos.size()), dmag(pos.size());
  std::vector<std::int32_t> ids(pos.size());
  for (int k = 0; k < m_n_particles; ++k) {
    const BodyId i = m_first_particle + k;
    pos[k] = w.positionAtForces(i);
    disp[k] = pos[k] - referencePosition(i);
    vel[k] = w.velocityAtForces(i);
    rad[k] = w.radius(i);
    dmag[k] = disp[k].norm();
    ids[k] = i;
  }
  writeCsvRows(dir / io::ParticlesCsv::file, io::csvHeader(io::ParticlesCsv::columns),
               [&](io::OutputFile& f) {
                 for (int k = 0; k < m_n_particles; ++k)
                   f.printf("%d,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                            m_first_particle + k, pos[k].x(), pos[k].y(), pos[k].z(), rad[k],
                            disp[k].x(), disp[k].y(), disp[k].z(), vel[k].x(), vel[k].y(),
                            vel[k].z());
               });
  io::writeVtkPoints(
      dir / "particles.vtk", pos, {{"radius", rad}, {"displacement_magnitude", dmag}},
      {{"displacement", disp}, {"velocity", vel}},
      std::string("subgrade plate-load particles, scenario ") + scenarioName(m_scenario),
      {{"id", ids}});  // the arrays of the frames (writeFrame), and displacement_magnitude
  io::writeVtkBoxes(dir / "tiles.vtk", tiles.centre, tiles.half_extents,
                    {{"Fz", fz}, {"uz", tiles.uz}},
                    std::string("subgrade plate-load tiles, scenario ") + scenarioName(m_scenario));
  nlohmann::json plate = nullptr;
  if (hasPlate()) {
    const Vec3 pc = w.positionAtForces(m_plate);
    const Quat q = w.orientation(m_plate);
    std::vector<Vec3> verts;
    for (const Vec3& v : m_mesh.vertices) verts.push_back(pc + q * v);
    io::writeVtkMesh(dir / "plate.vtk", verts, m_mesh.triangles, "subgrade plate-load plate");
    int side_vertices = 0;  // a right prism: the vertices not on the axis, two per edge
    for (const Vec3& v : m_mesh.vertices) side_vertices += v.head<2>().norm() > 1e-9 ? 1 : 0;
    plate = {{"center", {pc.x(), pc.y(), pc.z()}},
             {"radius", m_plate_radius},
             {"thickness", m_plate_thickness},
             {"edges", side_vertices / 2}};
  }
  double mean_d = 0.0;
  for (double r : rad) mean_d += 2.0 * r;
  mean_d /= std::max(1, m_n_particles);
  const nlohmann::json scene = {{"scenario", scenarioName(m_scenario)},
                                {"box_size", m_cfg.box_size},
                                {"tiles_nx", m_cfg.tiles_nx},
                                {"tiles_ny", m_cfg.tiles_ny},
                                {"tile_size", m_cfg.box_size / m_cfg.tiles_nx},
                                {"tile_height", m_cfg.tile_height},
                                {"tile_top_z", 0.0},
                                {"plate", plate},
                                {"t", w.forceTime()},
                                {"t_ref", m_cfg.t_ref},
                                {"mean_diameter", mean_d}};
  io::OutputFile f(dir / "scene.json");
  f.printf("%s\n", scene.dump(2).c_str());
  f.commit();
}

PlateLoadSimulation::FrameFiles PlateLoadSimulation::writeFrame(const std::filesystem::path& dir,
                                                                int index) const {
  const world::DemWorld& w = *m_world;
  const double t = w.forceTime();
  char num[16];
  std::snprintf(num, sizeof num, "%06d", index);
  io::makeDirectories(dir / "frames");
  FrameFiles files;
  files.particles = std::string("frames/particles_") + num + ".vtp";
  files.tiles = std::string("frames/tiles_") + num + ".vtu";
  std::vector<Vec3> pos(static_cast<size_t>(m_n_particles)), disp(pos.size()), vel(pos.size());
  std::vector<double> rad(pos.size());
  std::vector<std::int32_t> ids(pos.size());
  for (int k = 0; k < m_n_particles; ++k) {
    const BodyId i = m_first_particle + k;
    pos[k] = w.positionAtForces(i);
    disp[k] = pos[k] - referencePosition(i);
    vel[k] = w.velocityAtForces(i);
    rad[k] = w.radius(i);
    ids[k] = i;
  }
  io::writeVtpPoints(dir / files.particles, pos, {{"radius", rad}},
                     {{"displacement", disp}, {"velocity", vel}}, {{"id", ids}}, t);
  const TileGeometry tiles = tileGeometry();
  io::writeVtuBoxes(dir / files.tiles, tiles.centre, tiles.half_extents,
                    {{"Fz", tileForces()}, {"uz", tiles.uz}}, t);
  // Before t_plate an empty plate: ParaView would otherwise show the first plate frame at every
  // earlier time, hovering over the falling packing.
  files.plate = std::string("frames/plate_") + num + ".vtp";
  std::vector<Vec3> verts;
  if (hasPlate()) {
    const Vec3 pc = w.positionAtForces(m_plate);
    const Quat q = w.orientation(m_plate);
    for (const Vec3& v : m_mesh.vertices) verts.push_back(pc + q * v);
  }
  io::writeVtpMesh(dir / files.plate, verts,
                   hasPlate() ? m_mesh.triangles : std::vector<std::array<int, 3>>{}, t);
  return files;
}

std::vector<double> PlateLoadSimulation::tileForces() const {
  std::vector<double> fz;
  for (BodyId t : m_tiles) fz.push_back(-m_world->contactForce(t).z());
  return fz;
}

PlateLoadSimulation::TileGeometry PlateLoadSimulation::tileGeometry() const {
  TileGeometry g;
  g.centre = tileCentres();
  g.half_extents.resize(m_tiles.size());
  g.uz.resize(m_tiles.size());
  for (size_t k = 0; k < m_tiles.size(); ++k) {
    g.uz[k] = g.centre[k].z() - referencePosition(m_tiles[k]).z();
    g.half_extents[k] = m_world->halfExtents(m_tiles[k]);
  }
  return g;
}

std::vector<Vec3> PlateLoadSimulation::tileCentres() const {
  std::vector<Vec3> c;
  for (BodyId t : m_tiles) c.push_back(m_world->positionAtForces(t));
  return c;
}

double PlateLoadSimulation::particleWeight() const {
  double m = 0.0;
  for (int k = 0; k < m_n_particles; ++k) m += m_world->mass(m_first_particle + k);
  return m * m_cfg.gravity;
}

double footprintForceCv(const std::vector<double>& fz, const std::vector<Vec3>& centres,
                        const Vec3& plate_centre, double plate_radius) {
  double s = 0.0, s2 = 0.0;
  int n = 0;
  for (size_t k = 0; k < fz.size(); ++k) {
    if ((centres[k] - plate_centre).head<2>().norm() > plate_radius) continue;
    s += fz[k];
    s2 += fz[k] * fz[k];
    ++n;
  }
  if (n < 2 || s == 0.0) return 0.0;
  const double mean = s / n;
  return std::sqrt(std::max(0.0, s2 / n - mean * mean)) / mean;
}

}  // namespace subgrade::scenarios
