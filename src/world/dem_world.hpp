#pragma once
/// The DEM world: bodies in flat arrays, Bullet for collision detection behind an adapter, penalty
/// contact laws of our own, pre-integration callbacks (Burgers supports, loads), velocity Verlet.
/// This header includes no Bullet header.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "rheology/contact_types.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "rheology/linear_contact.hpp"
#include "world/body_store.hpp"
#include "world/candidate_list.hpp"
#include "world/contact_geometry.hpp"
#include "world/contact_model.hpp"
#include "world/health.hpp"
#include "world/pair_loop.hpp"
#include "world/pair_partition.hpp"
#include "world/world_state.hpp"

namespace subgrade {
struct TriangleMesh;
}

namespace subgrade::world {

namespace bullet {
class CollisionAdapter;
}

struct SphereDef {
  Vec3 position = Vec3::Zero();          ///< centre [m]
  double radius = 0.01;                  ///< [m]
  double density = 2650.0;               ///< [kg/m^3]
  Vec3 velocity = Vec3::Zero();          ///< [m/s]
  Vec3 angular_velocity = Vec3::Zero();  ///< [rad/s]
  MaterialId material = 0;
  DofMask dofs = DofMask::free();
};

struct BoxDef {
  Vec3 position = Vec3::Zero();             ///< centre [m]
  Vec3 half_extents = Vec3::Constant(0.5);  ///< half sizes along the body axes [m]
  Quat orientation = Quat::Identity();      ///< body to world
  double mass = 1.0;                        ///< [kg]; ignored when dofs block everything
  MaterialId material = 0;
  DofMask dofs = DofMask::fixed();
};

struct MeshDef {
  const TriangleMesh* mesh =
      nullptr;  ///< closed mesh in body coordinates, origin at the centroid (copied)
  Vec3 position = Vec3::Zero();         ///< centroid [m]
  Quat orientation = Quat::Identity();  ///< body to world
  double mass = 1.0;                    ///< [kg]
  Mat3 inertia = Mat3::Identity();      ///< about the centroid, body axes [kg m^2]
  double bounding_radius = 0.0;         ///< largest vertex distance from the origin [m]
  MaterialId material = 0;
  DofMask dofs = DofMask::free();
};

struct WorldSettings {
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< [m/s^2]
  double dt = 1.0e-5;                ///< time step [s]
  /// Neighbour skin: candidate pairs are kept until some body has moved by half of it [m].
  double verlet_distance = 1.0e-3;
  int threads = 1;  ///< OpenMP threads for the per-pair and per-body loops
  /// Loops shorter than this run serially: below ~4000 items an OpenMP region's fork, join and
  /// barrier cost more than the work (measured with perf on the tiny plate-load preset) [-].
  int parallel_threshold = 4096;
  /// Health: an overlap above this fraction of the smaller radius stops the run [-].
  double max_overlap_fraction = 0.2;
  /// Health: how often (steps) the critical time step is estimated; 0 = never.
  int critical_dt_interval = 100;
  /// Bounds for the broadphase (sweep and prune); empty box (min > max) = from the bodies at
  /// the first step, enlarged [m].
  Vec3 domain_min = Vec3::Constant(1.0);
  Vec3 domain_max = Vec3::Constant(-1.0);
};

std::vector<std::string> validate(const WorldSettings& s);

/// Outcome of one step; anything but Ok must stop the caller.
struct StepReport {
  enum class Status { Ok, NonFinite, ExcessiveOverlap, TimeStepTooLarge };
  Status status = Status::Ok;
  BodyId body = kNoBody;  ///< the body concerned
  double value = 0.0;     ///< the offending value (overlap fraction, critical dt, ...)
  std::string message;    ///< human-readable, with the likely cause
  bool ok() const { return status == Status::Ok; }
};

class DemWorld;

/// Wall time spent in each phase of step(), summed since the world was made [s]: a profile that
/// costs a few clock reads per step (the README's performance section and `plate-load bench`).
struct StepTimes {
  double rebuild = 0.0;    ///< broadphase (Bullet sweep and prune) and candidate-pair rebuilds
  double pairs = 0.0;      ///< geometry, kinematics and contact law of every candidate pair
  double gather = 0.0;     ///< per body: gravity, persistent forces and its pairs' loads
  double callbacks = 0.0;  ///< pre-integration callbacks (Burgers supports, loads)
  double integrate = 0.0;  ///< velocity Verlet, finiteness and half-skin checks
  double observers = 0.0;  ///< observers (outputs)
  double health = 0.0;     ///< overlap and critical time step checks
  long steps = 0;
  long rebuilds = 0;
};

/// A client that adds forces after the contact forces and before integration (paper §2.1:
/// between steps (d) and (e)).
class PreIntegrationCallback {
 public:
  virtual ~PreIntegrationCallback() = default;
  /// Called once per step with the positions and velocities of the force evaluation time.
  virtual void apply(DemWorld& world) = 0;
  /// Adds the stiffness [N/m] the callback couples to each body (for the critical time step).
  virtual void addStiffness(std::vector<double>& /*per_body*/) const {}
};

/// One contact of the last force evaluation, for observers and outputs.
struct ContactInfo {
  BodyId a = kNoBody, b = kNoBody;
  Vec3 point = Vec3::Zero();   ///< [m]
  Vec3 normal = Vec3::Zero();  ///< from a to b [-]
  double overlap = 0.0;        ///< [m]
  Vec3 force = Vec3::Zero();   ///< force on b [N]
};

class DemWorld {
 public:
  explicit DemWorld(const WorldSettings& settings);  ///< throws InputError on invalid settings
  ~DemWorld();
  DemWorld(const DemWorld&) = delete;
  DemWorld& operator=(const DemWorld&) = delete;

  // --- set-up ---------------------------------------------------------------------------
  /// Bodies may be added at any time; the broadphase is rebuilt for them at the next step.
  BodyId addSphere(const SphereDef& def);
  BodyId addBox(const BoxDef& def);
  BodyId addMesh(const MeshDef& def);
  /// The contact model between two materials (symmetric). Pairs without one do not interact.
  void setContactModel(MaterialId a, MaterialId b, const ContactModel& model);
  /// Registers a callback; the world owns it and calls it every step in registration order.
  template <class T, class... Args>
  T& emplaceCallback(Args&&... args) {
    auto p = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *p;
    m_callbacks.push_back(std::move(p));
    return ref;
  }
  /// A lambda as a pre-integration callback.
  void addCallback(std::function<void(DemWorld&)> fn);
  /// Observers run after integration, every step.
  void addObserver(std::function<void(const DemWorld&)> fn);

  // --- stepping -------------------------------------------------------------------------
  /// One DEM step; the caller must check the report.
  [[nodiscard]] StepReport step();
  void setTimeStep(double dt);  ///< [s]
  double timeStep() const { return m_settings.dt; }
  /// Time of the current positions [s].
  double time() const { return m_time; }
  /// Time at which the forces of the last step were evaluated (= time() - dt after a step) [s].
  double forceTime() const { return m_force_time; }
  long stepCount() const { return m_steps; }

  // --- forces (valid inside callbacks; reset every step) --------------------------------
  void addForce(BodyId i, const Vec3& f) { m_bodies.force[i] += f; }  ///< [N]
  /// [N m]. Kept with the contact torque (the integration reads that sum); a body without pairs
  /// has it cleared at the next step. From one thread at a time, as the callbacks run (the bodies
  /// are listed for that clearing).
  void addTorque(BodyId i, const Vec3& t) {
    m_bodies.contact_torque[i] += t;
    m_bodies.torqued.push_back(i);
  }
  /// A force added every step until changed (e.g. the tiles' geostatic balance) [N].
  void setPersistentForce(BodyId i, const Vec3& f) { m_bodies.persistent_force[i] = f; }

  // --- state ----------------------------------------------------------------------------
  int bodyCount() const { return m_bodies.size(); }
  ShapeKind kind(BodyId i) const { return m_bodies.kind[i]; }
  const Vec3& position(BodyId i) const { return m_bodies.pos[i]; }  ///< at time() [m]
  /// Body to world. A sphere's stays the identity: no force depends on it, so it is not
  /// integrated (its angular velocity is).
  const Quat& orientation(BodyId i) const { return m_bodies.rot[i]; }
  /// Velocity at time() predicted from the last acceleration (what contact laws use) [m/s].
  Vec3 velocity(BodyId i) const {
    return m_bodies.vel_half[i] + 0.5 * m_settings.dt * m_bodies.acc[i];
  }
  /// Position at forceTime() [m].
  const Vec3& positionAtForces(BodyId i) const { return m_bodies.pos_prev[i]; }
  /// Velocity-Verlet velocity at forceTime() [m/s].
  Vec3 velocityAtForces(BodyId i) const {
    return m_bodies.vel_half[i] - 0.5 * m_settings.dt * m_bodies.acc[i];
  }
  Vec3 angularVelocity(BodyId i) const {
    return m_bodies.angvel_half[i];
  }  ///< at time() - dt/2 [rad/s]
  /// Total force of the last step (gravity, contacts, persistent, callbacks) [N].
  const Vec3& force(BodyId i) const { return m_bodies.force[i]; }
  /// Sum of contact forces on the body at the last step [N].
  const Vec3& contactForce(BodyId i) const { return m_bodies.contact_force[i]; }
  double mass(BodyId i) const { return m_bodies.mass[i]; }              ///< [kg]
  double radius(BodyId i) const { return m_bodies.radius[i]; }          ///< sphere radius, or 0 [m]
  const Vec3& halfExtents(BodyId i) const { return m_bodies.half[i]; }  ///< boxes [m]
  const DofMask& dofs(BodyId i) const { return m_bodies.dofs[i]; }
  void setPosition(BodyId i, const Vec3& x);  ///< teleport (set-up only) [m]
  void setVelocity(BodyId i, const Vec3& v);  ///< [m/s]
  void setDofs(BodyId i, const DofMask& d);  ///< also requests a candidate rebuild at the next step
  const Vec3& gravity() const { return m_settings.gravity; }
  void setGravity(const Vec3& g) { m_settings.gravity = g; }

  /// Contacts (overlap > 0) of the last force evaluation; geometry recomputed at its poses. After
  /// restoreState and before the next step: the restored pairs with their normals only.
  std::vector<ContactInfo> contacts() const;
  int activeContactCount() const { return m_pair_loop.activeContacts(); }
  /// Candidate pairs of the last rebuild: every pair that can touch before the next one.
  int candidatePairCount() const { return static_cast<int>(m_candidates.size()); }
  /// Sum of the contact force magnitudes of the last force evaluation (no allocation) [N].
  double contactForceMagnitudeSum() const;
  long broadphaseRuns() const;
  /// Bodies the current broadphase inserted one by one after its bulk build (O(N) each): bodies
  /// added later and first visits to the other half of the domain (see CollisionAdapter).
  long broadphaseLateInsertions() const;
  /// Wall time per phase since the world was made.
  const StepTimes& stepTimes() const { return m_times; }
  /// Kinetic energy at forceTime(): translation and rotation [J].
  double kineticEnergy() const;

  // --- checkpoints ----------------------------------------------------------------------
  /// The dynamic state: a world built with the same bodies continues bitwise identically from it.
  WorldState captureState() const;
  /// Restores a captured state into a world built with the same bodies (same count, kinds and
  /// radii, else InputError). Forces a broadphase rebuild; contact histories are re-attached.
  void restoreState(const WorldState& s);

 private:
  void prepareCandidates();
  void computePairLoads();
  void gatherForces();
  void runCallbacks();
  void integrate();
  void runObservers();
  StepReport checkHealth();
  void ensureBroadphase();
  void registerWithBroadphase(BodyId i);
  void rebuildCandidates();
  bool needsRebuild() const;
  /// Geometry of candidate pair k at the last force evaluation (requires m_pair_loop.valid()).
  ContactGeometry pairGeometry(size_t k) const {
    return m_pair_loop.pairGeometry(m_candidates, k, m_bodies, *m_collision);
  }
  HealthInputs healthInputs() const;
  BodyId pushBody(ShapeKind kind, const Vec3& x, const Quat& q, MaterialId mat, const DofMask& d);

  WorldSettings m_settings;
  double m_time = 0.0, m_force_time = 0.0;
  long m_steps = 0;
  bool m_started = false;

  // The parts of the step, each with one job (members, not heap objects: no indirection in the
  // hot loops).
  BodyStore m_bodies;          // per body: shape, mass, state, forces
  ContactModelTable m_models;  // per material pair: the contact law
  CandidateList m_candidates;  // the pairs that can touch, their histories and incidence
  PairPartition m_partition;   // the pair loop's chunks and each body's owner chunk
  PairLoop m_pair_loop;        // geometry, laws and loads per pair; the gather
  HealthCheck m_health;        // non-finite state, overlap, critical time step

  // The normals a restored checkpoint carried, per pair, until the next step (captureState
  // writes them back unchanged).
  std::vector<Vec3> m_restored_normal;
  bool m_pairs_need_rebuild = true;
  bool m_skin_exceeded = false;  // set by integrate: some body moved half a skin since the rebuild
  bool m_nonfinite = false;      // set by integrate: a position or velocity is not finite
  StepTimes m_times;

  std::vector<std::unique_ptr<PreIntegrationCallback>> m_callbacks;
  std::vector<std::function<void(const DemWorld&)>> m_observers;
  std::unique_ptr<bullet::CollisionAdapter> m_collision;
  long m_broadphase_runs_before = 0;  // runs of broadphases dropped for bodies added later
};

}  // namespace subgrade::world
