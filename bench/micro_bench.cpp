// Micro-benchmarks of the hot kernels (Google Benchmark). Run: ./build/subgrade-microbench
// Whole-scene throughput is `plate-load bench` (see the README).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "rheology/burgers.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "world/contact_geometry.hpp"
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

// Geometry kernels: the exact sphere-sphere and box-sphere tests of every candidate pair.
static void BM_SphereSphereGeometry(benchmark::State& state) {
  const Vec3 a(0.0, 0.0, 0.0);
  Vec3 b(0.0195, 0.001, -0.002);
  for (auto _ : state) {
    b.x() += 1e-12;
    benchmark::DoNotOptimize(world::sphereSphere(a, 0.01, b, 0.01));
  }
}
BENCHMARK(BM_SphereSphereGeometry);

static void BM_BoxSphereGeometry(benchmark::State& state) {
  const Quat q(Eigen::AngleAxisd(0.1, Vec3(0, 1, 0)));
  Vec3 c(0.003, 0.004, 0.0345);
  for (auto _ : state) {
    c.z() += 1e-12;
    benchmark::DoNotOptimize(
        world::boxSphere(Vec3::Zero(), q, Vec3(0.0125, 0.0125, 0.025), c, 0.01));
  }
}
BENCHMARK(BM_BoxSphereGeometry);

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

namespace {
/// N spheres resting in a bed on a floor (Hertz-Mindlin), contacts formed.
std::unique_ptr<world::DemWorld> restingBed(int n, int threads) {
  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -10);
  ws.dt = 1e-5;
  ws.threads = threads;
  ws.verlet_distance = 2e-3;
  auto w = std::make_unique<world::DemWorld>(ws);
  const rheology::HertzMaterial m;
  w->setContactModel(0, 0,
                     world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(m, m, 0.5)));
  w->setContactModel(0, 1,
                     world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(m, m, 0.5)));
  world::BoxDef floor;
  floor.half_extents = Vec3(1, 1, 0.05);
  floor.position = Vec3(0, 0, -0.05);
  floor.material = 1;
  w->addBox(floor);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  const int side = static_cast<int>(std::ceil(std::sqrt(n / 10.0)));
  for (int i = 0; i < n; ++i) {
    world::SphereDef s;
    s.radius = 0.0099;
    s.position = Vec3(0.02 * (i % side) + jitter(rng), 0.02 * ((i / side) % side) + jitter(rng),
                      0.0099 + 0.0198 * (i / (side * side)));
    w->addSphere(s);
  }
  for (int k = 0; k < 2000; ++k) (void)w->step();  // let contacts form
  return w;
}

/// Per-step wall time of each phase over the benchmark's iterations, as counters [ms/step].
void phaseCounters(benchmark::State& state, const world::StepTimes& a, const world::StepTimes& b) {
  const double per = 1e3 / static_cast<double>(std::max(1L, b.steps - a.steps));
  state.counters["rebuild_ms"] = (b.rebuild - a.rebuild) * per;
  state.counters["pairs_ms"] = (b.pairs - a.pairs) * per;
  state.counters["gather_ms"] = (b.gather - a.gather) * per;
  state.counters["integrate_ms"] = (b.integrate - a.integrate) * per;
  state.counters["health_ms"] = (b.health - a.health) * per;
  state.counters["rebuilds"] = static_cast<double>(b.rebuilds - a.rebuilds);
}
}  // namespace

/// One DEM step of N resting spheres, per thread count, with the wall time of each phase
/// (pairs = geometry + contact law of every candidate pair; gather; integrate; rebuild).
static void BM_WorldStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto w = restingBed(n, static_cast<int>(state.range(1)));
  const world::StepTimes t0 = w->stepTimes();
  for (auto _ : state) benchmark::DoNotOptimize(w->step());
  phaseCounters(state, t0, w->stepTimes());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["contacts"] = w->activeContactCount();
}
BENCHMARK(BM_WorldStep)
    ->Args({5000, 1})
    ->Args({5000, 2})
    ->Args({50000, 1})
    ->Unit(benchmark::kMillisecond);

/// The candidate rebuild alone: every step is forced to rebuild (Bullet's sweep and prune over
/// all AABBs, the candidate list sorted and merged with the histories, the incidence lists).
static void BM_WorldRebuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto w = restingBed(n, 1);
  const world::StepTimes t0 = w->stepTimes();
  for (auto _ : state) {
    w->setPosition(1, w->position(1));  // a teleport, even by zero, requests a rebuild
    benchmark::DoNotOptimize(w->step());
  }
  phaseCounters(state, t0, w->stepTimes());
}
BENCHMARK(BM_WorldRebuild)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);

/// Building Bullet's sweep and prune for N resting spheres (the first step of a world, or of a
/// world restored from a checkpoint): the bulk build sorts the axes once, O(N log N), where
/// Bullet's one-by-one insertion made O(N^2) swaps. Timed: the first step of a fresh world.
static void BM_BroadphaseBuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    world::WorldSettings ws;
    ws.gravity = Vec3(0, 0, -10);
    ws.dt = 1e-5;
    ws.verlet_distance = 2e-3;
    auto w = std::make_unique<world::DemWorld>(ws);
    const rheology::HertzMaterial m;
    w->setContactModel(0, 0,
                       world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(m, m, 0.5)));
    const int side = static_cast<int>(std::ceil(std::sqrt(n / 10.0)));
    for (int i = 0; i < n; ++i) {
      world::SphereDef s;
      s.radius = 0.0099;
      s.position = Vec3(0.02 * (i % side), 0.02 * ((i / side) % side),
                        0.0099 + 0.0198 * (i / (side * side)));
      w->addSphere(s);
    }
    state.ResumeTiming();
    benchmark::DoNotOptimize(w->step());
    state.PauseTiming();
    w.reset();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_BroadphaseBuild)
    ->Arg(5000)
    ->Arg(20000)
    ->Arg(57000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
