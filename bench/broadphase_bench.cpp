// Which Bullet broadphase for the Verlet-list rebuilds (README, "Speed"): the sweep and prune the
// world uses (bt32BitAxisSweep3) against Bullet's dynamic AABB tree (btDbvtBroadphase), timing
// what a rebuild asks of them: every body's padded AABB set again, then the overlapping pairs.
// Scene: the committed loose 14k packing (assets/bench), each body moved by up to 0.6 mm per axis
// (about the half skin a rebuild follows) with a fraction of the bodies moving (range(0), in %).
// Run from the repository root: ./build/subgrade-broadphase-bench
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <exception>
#include <random>
#include <string>
#include <vector>

#include "io/packing_file.hpp"
#include "scenarios/packing.hpp"

extern btScalar gDbvtMargin;  // Bullet's global fattening of the tree's leaves [m]

namespace {

using subgrade::Sphere;

const char* const kPacking = "assets/bench/packing_14k_L0.5.txt";
constexpr double kHalfSkin = 0.001;  // [m], the world's default verlet_distance / 2

void aabb(const Sphere& q, btVector3& lo, btVector3& hi) {
  const double e = q.radius + kHalfSkin;
  lo = btVector3(q.center.x() - e, q.center.y() - e, q.center.z() - e);
  hi = btVector3(q.center.x() + e, q.center.y() + e, q.center.z() + e);
}

/// Inserts the packing, then per iteration moves range(0) % of the bodies and times the update.
void runRebuilds(benchmark::State& state, btBroadphaseInterface& bp) {
  std::vector<Sphere> s;
  try {
    s = subgrade::io::readPackingFile(kPacking);
  } catch (const std::exception& e) {
    state.SkipWithError((std::string(e.what()) + " (run from the repository root)").c_str());
    return;
  }
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  std::vector<btBroadphaseProxy*> proxies(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    btVector3 lo, hi;
    aabb(s[i], lo, hi);
    proxies[i] = bp.createProxy(lo, hi, SPHERE_SHAPE_PROXYTYPE, nullptr, 1, 1, &dispatcher);
  }
  bp.calculateOverlappingPairs(&dispatcher);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> step(-0.0006, 0.0006), pick(0.0, 100.0);
  const double percent = static_cast<double>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    for (auto& q : s)
      if (pick(rng) < percent) {
        q.center.x() += step(rng);
        q.center.y() += step(rng);
        q.center.z() += step(rng);
      }
    state.ResumeTiming();
    for (size_t i = 0; i < s.size(); ++i) {
      btVector3 lo, hi;
      aabb(s[i], lo, hi);
      bp.setAabb(proxies[i], lo, hi, &dispatcher);
    }
    bp.calculateOverlappingPairs(&dispatcher);
  }
  state.counters["pairs"] = bp.getOverlappingPairCache()->getNumOverlappingPairs();
  for (btBroadphaseProxy* p : proxies) bp.destroyProxy(p, &dispatcher);
}

}  // namespace

/// The world's choice: Bullet's 32-bit sweep and prune (the world bulk-builds it; here one by one).
static void BM_SweepAndPruneRebuild(benchmark::State& state) {
  bt32BitAxisSweep3 bp(btVector3(-1, -1, -1), btVector3(2, 2, 2), 32768, nullptr, true);
  runRebuilds(state, bp);
}
BENCHMARK(BM_SweepAndPruneRebuild)
    ->Arg(10)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

/// Bullet's dynamic AABB tree, leaves not fattened (range(1) = 0) or by the half skin (1), every
/// stale pair cleaned at each query (m_cupdates = 100 %) as a Verlet list needs.
static void BM_DbvtRebuild(benchmark::State& state) {
  gDbvtMargin = state.range(1) ? kHalfSkin : 0.0;
  btDbvtBroadphase bp;
  bp.m_cupdates = 100;
  runRebuilds(state, bp);
}
BENCHMARK(BM_DbvtRebuild)
    ->Args({10, 0})
    ->Args({100, 0})
    ->Args({100, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

BENCHMARK_MAIN();
