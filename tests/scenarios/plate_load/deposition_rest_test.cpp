// The deposition's rest criterion (particles.settle_until = "rest") on the tiny preset: the stop
// happens at the first check that holds, the layer is then at rest with the clock at t_plate (as
// an imported specimen), the same at 1 and 2 threads and after an interrupt and --resume; bad
// thresholds are refused; "time" ignores the criterion's keys.
#include "scenarios/plate_load/deposition_rest.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "io/checkpoint.hpp"
#include "io/mesh_loader.hpp"
#include "scenarios/plate_load/output_folder.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace subgrade;
using namespace subgrade::scenarios;
using namespace subgrade::scenarios::testing;

namespace {

/// The tiny preset depositing to rest. Its thin layer is still moving at t_plate = 0.4 s
/// (kinetic energy / sum(m g r) 0.05 at 0.36 s, unbalanced force 0.7): thresholds that it meets
/// at 0.36 s, so that the stop comes before t_plate; the mechanism is what is tested here.
PlateLoadConfig restConfig(int threads) {
  PlateLoadConfig c = tinyConfig(threads);
  c.settle_until = SettleUntil::Rest;
  c.rest_kinetic_energy = 0.05;
  c.rest_unbalanced_force = 0.9;
  c.rest_min_time = 0.1;
  c.rest_check_interval = 0.01;
  return c;
}

/// Settles only (no scenario) into dir.
PlateLoadRunInfo settleInto(const PlateLoadConfig& cfg, const fs::path& dir) {
  PlateLoadRunOptions opt = quietOptions(dir);
  opt.scenarios = {};
  return runPlateLoad(cfg, opt);
}

/// Whether two world states are the same bit for bit: the clock and the state of the bodies from
/// `first` on (0: all; the walls of an imported specimen's scene are as high as its layer, not
/// the cloud).
::testing::AssertionResult sameWorld(const world::WorldState& a, const world::WorldState& b,
                                     std::size_t first = 0) {
  if (a.steps != b.steps || std::memcmp(&a.time, &b.time, sizeof a.time) != 0)
    return ::testing::AssertionFailure()
           << "clock " << a.steps << " " << a.time << " vs " << b.steps << " " << b.time;
  if (a.bodies.size() != b.bodies.size()) return ::testing::AssertionFailure() << "body count";
  for (std::size_t i = first; i < a.bodies.size(); ++i) {
    const world::BodyState &x = a.bodies[i], &y = b.bodies[i];
    const bool same = x.position == y.position && x.velocity_half == y.velocity_half &&
                      x.angular_velocity_half == y.angular_velocity_half &&
                      x.acceleration == y.acceleration;
    if (!same) return ::testing::AssertionFailure() << "body " << i << " differs";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(DepositionRest, StopsAtTheFirstCheckThatHoldsAndPutsTheLayerAtRestAtTPlate) {
  const PlateLoadConfig cfg = restConfig(1);
  const fs::path dir = freshDir("rest_stop");
  const PlateLoadRunInfo info = settleInto(cfg, dir);
  const DepositionEnd& d = info.deposition;
  ASSERT_TRUE(d.rest_mode);
  ASSERT_TRUE(d.at_rest) << d.reason(cfg);
  const long plate_step = std::lround(cfg.t_plate / info.dt);
  EXPECT_EQ(d.plate_step, plate_step);
  EXPECT_GT(d.stepsSaved(), 0);
  EXPECT_LT(d.last.kinetic_ratio, cfg.rest_kinetic_energy);
  EXPECT_LT(d.last.unbalanced_mean, cfg.rest_unbalanced_force);
  EXPECT_GT(info.layer.coordination, 2.0);  // measured at the check, not after the reset
  ASSERT_TRUE(fs::exists(dir / "deposition.csv"));

  // The same by hand: the deposition stepped to the stop, where the check holds and the one
  // before did not; put at rest at t_plate (velocities zero, the clock of t_plate's step), the
  // plate placed, settled to t_ref: the run's settled.ckpt bit for bit.
  const TriangleMesh mesh = io::loadMesh(cfg.plate_mesh);
  PlateLoadSimulation sim(cfg, mesh);
  const RestSchedule sched = restSchedule(cfg, sim.dt());
  long checked = 0;
  while (sim.world().stepCount() < d.end_step) {
    ASSERT_TRUE(sim.step().ok());
    const long n = sim.world().stepCount();
    if (n == sched.nextAfter(checked)) {
      checked = n;
      EXPECT_EQ(atRest(cfg, sampleRest(sim)), n == d.end_step) << "check at step " << n;
    }
  }
  ASSERT_EQ(checked, d.end_step);
  sim.placeAtRest(plate_step);
  EXPECT_EQ(sim.world().stepCount(), plate_step);
  EXPECT_NEAR(sim.time(), cfg.t_plate, 0.5 * sim.dt());
  for (int i = 0; i < sim.world().bodyCount(); ++i) {
    ASSERT_EQ(sim.world().velocity(i), Vec3::Zero()) << "body " << i;
    ASSERT_EQ(sim.world().angularVelocity(i), Vec3::Zero()) << "body " << i;
  }
  sim.placePlate();
  while (sim.world().stepCount() < std::lround(cfg.t_ref / sim.dt())) ASSERT_TRUE(sim.step().ok());
  const io::Checkpoint a = io::readCheckpoint(dir / "settled.ckpt");
  EXPECT_TRUE(sameWorld(a.world, sim.world().captureState()));
  // And the end is kept with the specimen, for a run that reuses it.
  const auto kept = depositionEndOf(a);
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->end_step, d.end_step);
  EXPECT_TRUE(kept->at_rest);
  fs::remove_all(dir);
}

TEST(DepositionRest, TheSameAtOneAndTwoThreads) {
  const fs::path d1 = freshDir("rest_t1"), d2 = freshDir("rest_t2");
  const PlateLoadRunInfo i1 = settleInto(restConfig(1), d1);
  const PlateLoadRunInfo i2 = settleInto(restConfig(2), d2);
  ASSERT_TRUE(i1.deposition.at_rest);
  EXPECT_EQ(i1.deposition.end_step, i2.deposition.end_step);
  EXPECT_TRUE(sameWorld(io::readCheckpoint(d1 / "settled.ckpt").world,
                        io::readCheckpoint(d2 / "settled.ckpt").world));
  EXPECT_EQ(slurp(d1 / "deposition.csv"), slurp(d2 / "deposition.csv"));
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST(DepositionRest, AnInterruptedDepositionResumesBitwise) {
  PlateLoadConfig cfg = restConfig(1);
  cfg.progress_interval = 1e-9;  // a progress call every 64 steps
  const fs::path whole = freshDir("rest_whole"), dir = freshDir("rest_resumed");
  const PlateLoadRunInfo straight = settleInto(cfg, whole);
  ASSERT_TRUE(straight.deposition.at_rest);

  // Interrupted between two checks, after some were logged, then resumed.
  volatile std::sig_atomic_t stop = 0;
  PlateLoadRunOptions opt = quietOptions(dir);
  opt.scenarios = {};
  opt.interrupt = &stop;
  const double stop_after = 0.5 * (cfg.rest_min_time + straight.deposition.end_time);
  opt.on_progress = [&](const RunProgress& p) {
    if (p.t > stop_after) stop = 1;
  };
  const PlateLoadRunInfo first = runPlateLoad(cfg, opt);
  ASSERT_TRUE(first.interrupted);
  ASSERT_LT(first.interrupted_at, straight.deposition.end_time);
  stop = 0;
  opt.on_progress = nullptr;
  opt.resume = true;
  const PlateLoadRunInfo resumed = runPlateLoad(cfg, opt);
  ASSERT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.deposition.end_step, straight.deposition.end_step);
  EXPECT_TRUE(sameWorld(io::readCheckpoint(dir / "settled.ckpt").world,
                        io::readCheckpoint(whole / "settled.ckpt").world));
  EXPECT_EQ(slurp(dir / "deposition.csv"), slurp(whole / "deposition.csv"));
  EXPECT_EQ(slurp(dir / "specimen.txt"), slurp(whole / "specimen.txt"));
  fs::remove_all(whole);
  fs::remove_all(dir);
}

TEST(DepositionRest, TheScheduleChecksEveryIntervalFromTheMinimumTimeBeforeTPlate) {
  PlateLoadConfig cfg = tinyConfig(1);  // t_plate 0.4 s
  cfg.rest_check_interval = 0.02;
  cfg.rest_min_time = 0.1;
  const RestSchedule s = restSchedule(cfg, 0.001);
  EXPECT_EQ(s.every, 20);
  EXPECT_EQ(s.nextAfter(0), 100);
  EXPECT_EQ(s.nextAfter(100), 120);
  EXPECT_EQ(s.nextAfter(101), 120);
  EXPECT_EQ(s.nextAfter(390), 400);  // none left: t_plate's step
  EXPECT_EQ(s.nextAfter(400), 400);
}

TEST(DepositionRest, BadKeysAreEachReportedWithTheirValue) {
  PlateLoadConfig c = tinyConfig(1);
  c.settle_until = SettleUntil::Rest;
  c.rest_kinetic_energy = -1.0;
  c.rest_unbalanced_force = std::numeric_limits<double>::quiet_NaN();
  c.rest_check_interval = 0.0;
  c.rest_min_time = 2.0 * c.t_plate;
  const std::vector<std::string> p = validate(c);
  auto has = [&p](const std::string& key, const std::string& what) {
    for (const std::string& s : p)
      if (s.find(key) != std::string::npos && s.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("particles.rest_kinetic_energy", "-1")) << ::testing::PrintToString(p);
  EXPECT_TRUE(has("particles.rest_unbalanced_force", "nan")) << ::testing::PrintToString(p);
  EXPECT_TRUE(has("particles.rest_check_interval", "0")) << ::testing::PrintToString(p);
  EXPECT_TRUE(has("particles.rest_min_time", "t_plate")) << ::testing::PrintToString(p);
  EXPECT_EQ(p.size(), 4u) << ::testing::PrintToString(p);
}

TEST(DepositionRest, TimeIgnoresTheCriterionsKeysAndKeepsTheFingerprint) {
  const PlateLoadConfig base = tinyConfig(1);
  PlateLoadConfig other = base;
  other.rest_kinetic_energy = 0.5;
  other.rest_min_time = 0.2;
  EXPECT_EQ(configFingerprint(base), configFingerprint(other));
  PlateLoadConfig rest = base;
  rest.settle_until = SettleUntil::Rest;
  EXPECT_NE(specimenFingerprint(base), specimenFingerprint(rest));
}
