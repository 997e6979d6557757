// The sweep and prune's bulk build (the bodies registered before the first query, sorted at once)
// must leave Bullet's broadphase in the state its one-by-one insertions reach: the same candidate
// pairs at the first query, and the same pairs after the bodies move (the incremental updates
// start from the bulk-built axes).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "world/bullet/collision_adapter.hpp"

namespace subgrade::world::bullet {
namespace {

using Pairs = std::vector<std::pair<BodyId, BodyId>>;

struct Scene {
  std::vector<Vec3> pos;
  std::vector<double> radius;
  std::vector<Vec3> box_half;  // zero for spheres
};

// Spheres of radius 0.008..0.012 m jittered in a 0.3 m box over a floor of 10 x 10 tiles and two
// walls: sphere-sphere, sphere-tile and sphere-wall candidates, and boxes that span the domain.
Scene makeScene(int spheres, unsigned seed) {
  Scene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      s.pos.emplace_back(0.015 + 0.03 * i, 0.015 + 0.03 * j, -0.025);
      s.radius.push_back(0.0);
      s.box_half.emplace_back(0.015, 0.015, 0.025);
    }
  s.pos.emplace_back(-0.025, 0.15, 0.15);
  s.radius.push_back(0.0);
  s.box_half.emplace_back(0.025, 0.2, 0.2);
  s.pos.emplace_back(0.15, -0.025, 0.15);
  s.radius.push_back(0.0);
  s.box_half.emplace_back(0.2, 0.025, 0.2);
  for (int k = 0; k < spheres; ++k) {
    s.pos.emplace_back(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
    s.radius.push_back(0.008 + 0.004 * u(rng));
    s.box_half.push_back(Vec3::Zero());
  }
  return s;
}

void add(CollisionAdapter& c, const Scene& s, int from, int to) {
  for (int i = from; i < to; ++i) {
    if (s.radius[i] > 0.0)
      c.addSphere(i, s.radius[i], s.pos[i]);
    else
      c.addBox(i, s.box_half[i], s.pos[i], Quat::Identity());
  }
}

Pairs query(CollisionAdapter& c, const Scene& s, double margin, int threads = 1) {
  for (int i = 0; i < static_cast<int>(s.pos.size()); ++i) c.setPose(i, s.pos[i], Quat::Identity());
  Pairs p;
  c.candidatePairs(margin, p, threads);
  std::sort(p.begin(), p.end());
  return p;
}

// Every pair whose inflated boxes overlap, without pairs of two boxes (the filter groups).
Pairs bruteForce(const Scene& s, double margin) {
  Pairs out;
  const int n = static_cast<int>(s.pos.size());
  auto half = [&](int i) {
    return s.radius[i] > 0.0 ? Vec3::Constant(s.radius[i]) : s.box_half[i];
  };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (s.radius[a] == 0.0 && s.radius[b] == 0.0) continue;
      const Vec3 gap =
          (s.pos[a] - s.pos[b]).cwiseAbs() - half(a) - half(b) - Vec3::Constant(2 * margin);
      if ((gap.array() < 0.0).all()) out.emplace_back(a, b);
    }
  return out;
}

TEST(BulkBroadphase, FirstQueryGivesThePairsOfOneByOneInsertion) {
  const Scene s = makeScene(3000, 7);
  const int n = static_cast<int>(s.pos.size());
  const Vec3 lo = Vec3::Constant(-1.0), hi = Vec3::Constant(1.5);
  const double margin = 0.001;
  CollisionAdapter bulk(lo, hi, 2 * n);
  add(bulk, s, 0, n);
  const Pairs from_bulk = query(bulk, s, margin);

  // Bullet's own insertions: one body builds the axes, every further one is inserted alone.
  CollisionAdapter incremental(lo, hi, 2 * n);
  add(incremental, s, 0, 1);
  Pairs ignored;
  incremental.candidatePairs(margin, ignored);
  add(incremental, s, 1, n);
  const Pairs one_by_one = query(incremental, s, margin);

  EXPECT_GT(from_bulk.size(), 2000u);
  EXPECT_EQ(from_bulk, one_by_one);
  // The sweep and prune quantises the boxes outwards: it may report a pair whose boxes only just
  // miss, never miss one that overlaps.
  const Pairs exact = bruteForce(s, margin);
  EXPECT_TRUE(std::includes(from_bulk.begin(), from_bulk.end(), exact.begin(), exact.end()));
  EXPECT_LT(from_bulk.size(), exact.size() + exact.size() / 100 + 10);
}

TEST(BulkBroadphase, IncrementalUpdatesFromTheBulkBuildMatchBullets) {
  Scene s = makeScene(2000, 11);
  const int n = static_cast<int>(s.pos.size());
  const Vec3 lo = Vec3::Constant(-1.0), hi = Vec3::Constant(1.5);
  const double margin = 0.001;
  CollisionAdapter bulk(lo, hi, 2 * n);
  add(bulk, s, 0, n);
  CollisionAdapter incremental(lo, hi, 2 * n);
  add(incremental, s, 0, 1);
  Pairs ignored;
  incremental.candidatePairs(margin, ignored);
  add(incremental, s, 1, n);
  ASSERT_EQ(query(bulk, s, margin), query(incremental, s, margin));
  // Move the spheres by up to a radius, three times; the pairs must follow in both.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < n; ++i)
      if (s.radius[i] > 0.0) s.pos[i] += Vec3(u(rng), u(rng), u(rng));
    const Pairs a = query(bulk, s, margin), b = query(incremental, s, margin);
    EXPECT_EQ(a, b) << "round " << round;
    const Pairs exact = bruteForce(s, margin);
    EXPECT_TRUE(std::includes(a.begin(), a.end(), exact.begin(), exact.end())) << "round " << round;
  }
}

// The broadphase is two sweeps and prunes, one per half of the domain along x (split at 0.25 m
// here, inside the scene). Spheres carried across the split and back, far enough to leave a half
// (parked there) and to enter one they never visited (inserted), must give every round the pairs a
// broadphase built afresh at those positions gives, each pair once, on one thread or two.
TEST(BulkBroadphase, HalvesFollowBodiesAcrossTheSplit) {
  Scene s = makeScene(2000, 5);
  const int n = static_cast<int>(s.pos.size());
  const Vec3 lo = Vec3::Constant(-1.0), hi = Vec3::Constant(1.5);
  const double margin = 0.001;
  CollisionAdapter one(lo, hi, 2 * n), two(lo, hi, 2 * n);
  add(one, s, 0, n);
  add(two, s, 0, n);
  ASSERT_EQ(query(one, s, margin, 1), query(two, s, margin, 2));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.004, 0.004);
  const double shifts[] = {0.08, 0.08, -0.12, -0.1, 0.14, 0.0};
  long last_inserted = 0;
  for (int round = 0; round < 6; ++round) {
    for (int i = 0; i < n; ++i)
      if (s.radius[i] > 0.0) s.pos[i] += Vec3(shifts[round] + u(rng), u(rng), u(rng));
    const Pairs a = query(one, s, margin, 1), b = query(two, s, margin, 2);
    CollisionAdapter fresh(lo, hi, 2 * n);
    add(fresh, s, 0, n);
    const Pairs c = query(fresh, s, margin);
    EXPECT_EQ(a, c) << "round " << round;
    EXPECT_EQ(b, c) << "round " << round;
    EXPECT_TRUE(std::adjacent_find(a.begin(), a.end()) == a.end())
        << "round " << round << ": a pair twice";
    const Pairs exact = bruteForce(s, margin);
    EXPECT_TRUE(std::includes(a.begin(), a.end(), exact.begin(), exact.end())) << "round " << round;
    if (round == 0) last_inserted = one.lateInsertions();
  }
  // The shifts did carry spheres into a half they had never visited, and back.
  EXPECT_GT(last_inserted, 100);
  EXPECT_GT(one.lateInsertions(), last_inserted);
}

}  // namespace
}  // namespace subgrade::world::bullet
