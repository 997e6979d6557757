// Why subgrade integrates itself (README, design notes): Bullet's btDiscreteDynamicsWorld with
// every collision pair filtered out, against subgrade's whole DEM step, on the same N spheres.
// Run: ./build/subgrade-bullet-dynamics-bench (one thread; compare the ms per step).
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "world/dem_world.hpp"

using namespace subgrade;

namespace {

/// N spheres of r = 0.0099 m on a 0.02 m lattice (no two touch), as in the settled bed's count.
std::vector<Vec3> lattice(int n) {
  std::vector<Vec3> x;
  const int side = 40;
  for (int i = 0; i < n; ++i)
    x.emplace_back(0.02 * (i % side), 0.02 * ((i / side) % side),
                   0.02 * (i / (side * side)) + 0.01);
  return x;
}

}  // namespace

/// One btDiscreteDynamicsWorld::stepSimulation(dt, 1, dt): exactly one fixed substep, bodies never
/// sleep, no collision pair (filter mask 0), so the cost is Bullet's bookkeeping (broadphase AABB
/// update, islands, empty solver) plus its per-body integration.
static void BM_BulletStepSimulationNoPairs(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -10));
  btSphereShape shape(0.0099);
  btVector3 inertia;
  const btScalar mass = 2650.0 * 4.0 / 3.0 * SIMD_PI * 0.0099 * 0.0099 * 0.0099;
  shape.calculateLocalInertia(mass, inertia);
  std::vector<std::unique_ptr<btDefaultMotionState>> motion;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  for (const Vec3& x : lattice(n)) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(x.x(), x.y(), x.z()));
    motion.push_back(std::make_unique<btDefaultMotionState>(t));
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion.back().get(), &shape, inertia);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get(), 1, 0);  // group 1, mask 0: no pair is ever made
  }
  const btScalar dt = 1e-5;
  for (int k = 0; k < 3; ++k)
    world.stepSimulation(dt, 1, dt);  // the first steps build the broadphase
  for (auto _ : state) world.stepSimulation(dt, 1, dt);
  state.counters["bodies"] = n;
  for (auto& b : bodies) world.removeRigidBody(b.get());
}
BENCHMARK(BM_BulletStepSimulationNoPairs)
    ->Arg(55000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);

/// subgrade's whole DemWorld::step on the same spheres: reset forces, sweep-and-prune candidates
/// (rebuilt when a sphere moved half the skin), contact geometry, forces, callbacks, velocity
/// Verlet, health check. One thread.
static void BM_DemWorldStepNoPairs(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -10);
  ws.dt = 1e-5;
  ws.threads = 1;
  ws.verlet_distance = 2e-3;
  world::DemWorld w(ws);
  const rheology::HertzMaterial m;
  w.setContactModel(0, 0,
                    world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(m, m, 0.5)));
  for (const Vec3& x : lattice(n)) {
    world::SphereDef s;
    s.radius = 0.0099;
    s.position = x;
    w.addSphere(s);
  }
  for (int k = 0; k < 3; ++k) (void)w.step();  // the first step builds the broadphase
  for (auto _ : state) benchmark::DoNotOptimize(w.step());
  state.counters["bodies"] = n;
  state.counters["contacts"] = w.activeContactCount();
}
BENCHMARK(BM_DemWorldStepNoPairs)->Arg(55000)->Unit(benchmark::kMillisecond)->Iterations(50);

BENCHMARK_MAIN();
