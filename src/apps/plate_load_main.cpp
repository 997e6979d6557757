// plate-load: the plate load test of paper §2.3 (and its peer benchmark).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "core/error.hpp"
#include "scenarios/bench.hpp"

using namespace subgrade;

int main(int argc, char** argv) {
  CLI::App app{"plate-load: DEM plate load test on a granular layer over fixed or Burgers-supported tiles"};
  app.require_subcommand(0, 1);
  scenarios::BenchConfig bench;
  auto* bench_cmd = app.add_subcommand(
      "bench",
      "Peer benchmark: a packing file (x y z r per line, SI) in [0,L]^2 with frictionless walls and a rigid "
      "floor, Table 1 particles, e = 0.5, mu_r = 0.1, g = 10 m/s^2; prints particle-steps per second of the "
      "timed steps and contacts per particle");
  bench_cmd->add_option("--packing", bench.packing, "packing file (x y z r per line) [m]")->required();
  bench_cmd->add_option("--box", bench.box, "box side L [m]")->capture_default_str();
  bench_cmd->add_option("--warmup", bench.warmup, "warm-up steps W (not timed)")->capture_default_str();
  bench_cmd->add_option("--steps", bench.steps, "timed steps T")->capture_default_str();
  bench_cmd->add_option("--threads", bench.threads, "OpenMP threads")->capture_default_str();
  bench_cmd->add_option("--dt", bench.dt, "time step [s]")->capture_default_str();
  bench_cmd->add_option("--skin", bench.verlet_distance, "neighbour skin [m]; 0 = 0.25 r_min")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "plate-load: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    if (*bench_cmd) {
      const auto r = scenarios::runBench(bench, stderr);
      std::printf("bench: %d particles, L = %g m, %d thread(s), dt = %g s, W = %ld, T = %ld\n", r.particles, bench.box,
                  bench.threads, bench.dt, bench.warmup, bench.steps);
      std::printf("bench: %.4g particle-steps/s (timed %.2f s), %.2f contacts per particle, %ld broadphase runs "
                  "in the timed steps, warm-up %.1f s\n",
                  r.particle_steps_per_second, r.timed_seconds, r.contacts_per_particle, r.broadphase_runs_timed,
                  r.warmup_seconds);
      return 0;
    }
    std::fprintf(stderr, "plate-load: the simulation is not wired yet (issue 4)\n");
    return 2;
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "plate-load: %s\n", p.c_str());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "plate-load: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plate-load: %s\n", e.what());
    return 3;
  }
}
