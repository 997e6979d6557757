#include "bench/bench_scene.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"
#include "io/packing_file.hpp"
#include "scenarios/materials.hpp"
#include "scenarios/packing.hpp"

namespace subgrade::bench {

std::vector<std::string> validate(const BenchConfig& c) {
  Problems pr;
  requirePositive(pr, "--box [m]", c.box);
  if (c.warmup < 0) pr.add("--warmup = " + std::to_string(c.warmup) + " is invalid: allowed >= 0");
  if (c.steps < 1) pr.add("--steps = " + std::to_string(c.steps) + " is invalid: allowed >= 1");
  if (c.threads < 1 || c.threads > 256)
    pr.add("--threads = " + std::to_string(c.threads) + " is invalid: allowed 1..256");
  requirePositive(pr, "--dt [s]", c.dt);
  if (!(std::isfinite(c.verlet_distance) && c.verlet_distance >= 0.0))
    pr.add("--skin [m] = " + formatValue(c.verlet_distance) +
           " is invalid: allowed >= 0 (0 = auto)");
  return pr.items();
}

namespace {
world::StepTimes difference(const world::StepTimes& a, const world::StepTimes& b) {
  world::StepTimes d;
  d.rebuild = a.rebuild - b.rebuild;
  d.pairs = a.pairs - b.pairs;
  d.gather = a.gather - b.gather;
  d.callbacks = a.callbacks - b.callbacks;
  d.integrate = a.integrate - b.integrate;
  d.observers = a.observers - b.observers;
  d.health = a.health - b.health;
  d.steps = a.steps - b.steps;
  d.rebuilds = a.rebuilds - b.rebuilds;
  return d;
}
}  // namespace

BenchResult runBench(const BenchConfig& c, std::FILE* progress) {
  Problems pr;
  pr.addAll(validate(c));
  pr.throwIfAny();
  const std::vector<Sphere> spheres = io::readPackingFile(c.packing);
  double r_min = kInf, z_top = 0.0;
  // A settled bed touches the floor and the walls: a sphere may cross them by up to the health
  // check's overlap limit (a fraction of its radius), as it may overlap its neighbours (the first
  // step's health check reports those).
  const double allowed = world::WorldSettings{}.max_overlap_fraction;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    const double r = s.radius * (1.0 - allowed);
    if (s.center.x() - r < 0.0 || s.center.y() - r < 0.0 || s.center.x() + r > c.box ||
        s.center.y() + r > c.box || s.center.z() - r < 0.0) {
      pr.add(c.packing.string() + ": sphere " + std::to_string(i + 1) + " at (" +
             formatValue(s.center.x()) + ", " + formatValue(s.center.y()) + ", " +
             formatValue(s.center.z()) + ") r = " + formatValue(s.radius) +
             " does not fit in the box [0, " + formatValue(c.box) +
             "]^2 above z = 0 (allowed: crossing the floor "
             "or a wall by at most " +
             formatValue(allowed * 100) + " % of the radius)");
      if (pr.items().size() >= 10) break;
    }
    r_min = std::min(r_min, s.radius);
    z_top = std::max(z_top, s.center.z() + s.radius);
  }
  if (spheres.empty()) pr.add(c.packing.string() + ": no spheres");
  pr.throwIfAny();

  world::WorldSettings ws;
  ws.gravity = Vec3(0, 0, -10.0);
  ws.dt = c.dt;
  ws.threads = c.threads;
  ws.verlet_distance = c.verlet_distance > 0.0 ? c.verlet_distance : 0.25 * r_min;
  ws.domain_min = Vec3(-0.2 * c.box, -0.2 * c.box, -0.2 * c.box);
  ws.domain_max = Vec3(1.2 * c.box, 1.2 * c.box, z_top + 0.2 * c.box);
  world::DemWorld w(ws);
  scenarios::MaterialConfig particle;  // Table 1: rho 2650, E 1 GPa, nu 0.25, mu 0.577; mu_r 0.1
  scenarios::MaterialConfig walls{0.0, 210.0e9, 0.25, 0.0, 0.0};
  scenarios::setGranularContactModels(w, particle, particle, particle, walls, 0.5);
  world::BoxDef floor;
  floor.position = Vec3(0.5 * c.box, 0.5 * c.box, -0.05);
  floor.half_extents = Vec3(0.5 * c.box, 0.5 * c.box, 0.05);
  floor.material = scenarios::kTiles;  // the particles' material
  w.addBox(floor);
  scenarios::addSquareFunnel(w, c.box, -0.1, z_top + 0.1, 0.1);
  for (const Sphere& s : spheres) {
    world::SphereDef d;
    d.position = s.center;
    d.radius = s.radius;
    d.density = particle.density;
    d.material = scenarios::kParticles;
    w.addSphere(d);
  }
  BenchResult r;
  r.particles = static_cast<int>(spheres.size());
  auto run = [&](long n, const char* phase) {
    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    for (long k = 0; k < n; ++k) {
      const world::StepReport rep = w.step();
      if (!rep.ok()) throw std::runtime_error("bench: " + rep.message);
      if (progress && (k & 255) == 0) {
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last).count() > 2.0) {
          last = now;
          const double el = std::chrono::duration<double>(now - t0).count();
          std::fprintf(progress, "bench: %s step %ld/%ld, %.3g particle-steps/s, ETA %.0f s\n",
                       phase, k, n, r.particles * static_cast<double>(k) / el,
                       el * static_cast<double>(n - k) / static_cast<double>(k));
        }
      }
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  r.warmup_seconds = run(c.warmup, "warm-up");
  const long runs0 = w.broadphaseRuns();
  const world::StepTimes before = w.stepTimes();
  r.timed_seconds = run(c.steps, "timed");
  const world::StepTimes& after = w.stepTimes();
  r.warmup_phases = before;
  r.timed_phases = difference(after, before);
  r.broadphase_runs_timed = w.broadphaseRuns() - runs0;
  r.late_insertions = w.broadphaseLateInsertions();
  r.particle_steps_per_second = r.particles * static_cast<double>(c.steps) / r.timed_seconds;
  r.contacts_per_particle = 2.0 * w.activeContactCount() / r.particles;
  r.candidate_pairs = w.candidatePairCount();
  return r;
}

}  // namespace subgrade::bench
