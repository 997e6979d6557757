// Micro-benchmarks of the hot kernels (Google Benchmark). Run: ./build/subgrade-microbench
// Whole-scene throughput is `plate-load bench` (see the README).
#include <benchmark/benchmark.h>

#include <random>

#include "rheology/burgers.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;

static void BM_HertzMindlinContact(benchmark::State& state) {
  const rheology::HertzMaterial m;
  const auto pair = rheology::makeHertzMindlinPair(m, m, 0.5);
  rheology::ContactKinematics k;
  k.normal = Vec3(0.1, 0.2, 1.0).normalized();
  k.overlap = 1e-5;
  k.rel_velocity = Vec3(0.01, -0.02, -0.03);
  k.rel_angular_velocity = Vec3(0.5, 0.1, -0.2);
  k.dt = 1e-5;
  rheology::ContactHistory h;
  for (auto _ : state) {
    auto load = rheology::hertzMindlin(pair, 0.005, 0.01, 0.01, k, h);
    benchmark::DoNotOptimize(load);
  }
}
BENCHMARK(BM_HertzMindlinContact);

static void BM_BurgersStep(benchmark::State& state) {
  const rheology::BurgersStepper st({12500.0, -1.0, 6250.0, 12500.0}, 1e-5);
  rheology::BurgersState s;
  double u = 0.0;
  for (auto _ : state) {
    u += 1e-9;
    benchmark::DoNotOptimize(st.step(s, u));
  }
}
BENCHMARK(BM_BurgersStep);

/// One DEM step of N spheres resting in a box on a floor (Hertz-Mindlin), per thread count.
static void BM_WorldStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -10);
  ws.dt = 1e-5;
  ws.threads = static_cast<int>(state.range(1));
  ws.verlet_distance = 2e-3;
  world::DemWorld w(ws);
  const rheology::HertzMaterial m;
  w.setContactModel(0, 0, world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(m, m, 0.5)));
  w.setContactModel(0, 1, world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(m, m, 0.5)));
  world::BoxDef floor;
  floor.half_extents = Vec3(1, 1, 0.05);
  floor.position = Vec3(0, 0, -0.05);
  floor.material = 1;
  w.addBox(floor);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  const int side = static_cast<int>(std::ceil(std::sqrt(n / 10.0)));
  for (int i = 0; i < n; ++i) {
    world::SphereDef s;
    s.radius = 0.0099;
    s.position = Vec3(0.02 * (i % side) + jitter(rng), 0.02 * ((i / side) % side) + jitter(rng),
                      0.0099 + 0.0198 * (i / (side * side)));
    w.addSphere(s);
  }
  for (int k = 0; k < 2000; ++k) (void)w.step();  // let contacts form
  for (auto _ : state) benchmark::DoNotOptimize(w.step());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts"] = w.activeContactCount();
}
BENCHMARK(BM_WorldStep)->Args({5000, 1})->Args({5000, 2})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
