#pragma once
/// The peer benchmark against LIGGGHTS: a packing file in a box [0, L]^2 with frictionless vertical
/// walls and a rigid floor at z = 0 of the particles' material; Table 1 particles, restitution 0.5,
/// rolling friction 0.1, g = 10 m/s^2, dt = 1e-5 s; W warm-up steps, then T timed steps.
#include <filesystem>
#include <string>
#include <vector>

#include "world/dem_world.hpp"

namespace subgrade::bench {

struct BenchConfig {
  std::filesystem::path packing;  ///< `x y z r` per line, SI units
  double box = 0.5;               ///< L [m]
  long warmup = 30000;            ///< W steps (not timed)
  long steps = 5000;              ///< T timed steps
  int threads = 2;                ///< OpenMP threads
  double dt = 1e-5;               ///< [s]
  double verlet_distance = 0.0;   ///< neighbour skin [m]; 0 = 0.25 * smallest radius
};

std::vector<std::string> validate(const BenchConfig& c);

struct BenchResult {
  int particles = 0;
  double timed_seconds = 0.0;              ///< wall time of the T timed steps [s]
  double warmup_seconds = 0.0;             ///< [s]
  double particle_steps_per_second = 0.0;  ///< N T / timed_seconds
  double contacts_per_particle = 0.0;      ///< 2 * contacts / N at the end
  int candidate_pairs = 0;         ///< candidate pairs of the last rebuild (the Verlet list)
  long broadphase_runs_timed = 0;  ///< broadphase rebuilds during the timed steps
  long late_insertions = 0;        ///< bodies the broadphase inserted one by one (whole run)
  world::StepTimes warmup_phases;  ///< wall time per phase of the warm-up steps [s]
  world::StepTimes timed_phases;   ///< wall time per phase of the timed steps [s]
};

/// Runs the benchmark; progress lines go to `progress` if not null.
BenchResult runBench(const BenchConfig& c, std::FILE* progress = nullptr);

}  // namespace subgrade::bench
