// The peer benchmark accepts a settled bed (spheres touching the floor, the walls and each other,
// overlaps up to the health threshold) and rejects a sphere that crosses the floor or a wall by
// more.
#include "bench/bench_scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

using namespace subgrade;
namespace fs = std::filesystem;

namespace {
fs::path writePacking(const std::string& name, const std::string& lines) {
  const fs::path p = fs::temp_directory_path() / ("subgrade_bench_test_" + name + ".txt");
  std::ofstream(p) << "# test packing\n" << lines;
  return p;
}

bench::BenchConfig shortBench(const fs::path& packing) {
  bench::BenchConfig c;
  c.packing = packing;
  c.box = 0.1;
  c.warmup = 0;
  c.steps = 2;  // the overlaps push the spheres apart within a millisecond: look at the first steps
  c.threads = 1;
  return c;
}
}  // namespace

TEST(Bench, AcceptsASettledBedTouchingTheFloorWallsAndEachOther) {
  // r = 0.01: one sphere 5 % into the floor and 5 % into the wall x = 0, its neighbour overlapping
  // it by 3.5 % of r and resting 1 % into the floor.
  const fs::path p = writePacking("settled",
                                  "0.0095 0.05 0.0095 0.01\n"
                                  "0.0288 0.05 0.0099 0.01\n");
  const bench::BenchResult r = bench::runBench(shortBench(p));
  EXPECT_EQ(r.particles, 2);
  // Both touch the floor and each other from the first step; the first also touches a wall.
  EXPECT_DOUBLE_EQ(r.contacts_per_particle, 2.0 * 4 / 2);
  EXPECT_EQ(r.candidate_pairs, 4);  // the same four: nothing else is within a skin
  fs::remove(p);
}

TEST(Bench, RejectsASphereCrossingTheFloorByMoreThanTheHealthThreshold) {
  const fs::path p = writePacking("sunk", "0.05 0.05 0.0075 0.01\n");  // 25 % of r below z = 0
  try {
    (void)bench::runBench(shortBench(p));
    FAIL() << "a sphere 25 % into the floor was accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_NE(e.problems().front().find("sphere 1"), std::string::npos) << e.problems().front();
    EXPECT_NE(e.problems().front().find("20 %"), std::string::npos) << e.problems().front();
  }
  fs::remove(p);
}

TEST(Bench, ReportsTheWarmUpAndTheTimedPhasesSeparately) {
  // A sphere falling from 0.03 m above the floor: the warm-up's 2000 steps (0.02 s, 2 mm of fall)
  // and the timed 200 are counted apart, and so are their rebuilds (the sphere moves half a skin,
  // 1.25 mm, during the warm-up).
  const fs::path p = writePacking("phases", "0.05 0.05 0.04 0.01\n");
  bench::BenchConfig c = shortBench(p);
  c.warmup = 2000;
  c.steps = 200;
  const bench::BenchResult r = bench::runBench(c);
  EXPECT_EQ(r.warmup_phases.steps, 2000);
  EXPECT_EQ(r.timed_phases.steps, 200);
  EXPECT_GT(r.warmup_phases.rebuilds, 1);  // the first list, then at least one half-skin rebuild
  EXPECT_GE(r.timed_phases.rebuilds, 0);
  EXPECT_GT(r.warmup_phases.pairs, 0.0);
  EXPECT_GT(r.timed_phases.integrate, 0.0);
  fs::remove(p);
}
