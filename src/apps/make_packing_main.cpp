// make-packing: writes a loose, non-overlapping sphere packing file ("x y z r" per line, SI units)
// for the peer benchmark (14,000 spheres in L = 0.5 m, 56,000 in L = 1.0 m).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>

#include "apps/exit_codes.hpp"
#include "apps/guarded_main.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/packing_file.hpp"
#include "scenarios/packing.hpp"
#include "world/dem_world.hpp"

namespace sc = subgrade::scenarios;

int main(int argc, char** argv) {
  sc::LoosePackingParams p;
  double box = 0.5;
  double height = 0.0;
  std::string out;
  int count = 14000;

  CLI::App app{
      "Writes a loose packing of spheres without overlaps in [0,L] x [0,L] x [0,H]: a cubic "
      "lattice "
      "of spacing 2 r_max (1 + gap), radii uniform in [r_min, r_max], centres jittered inside "
      "their "
      "cells, lowest layers filled first. Output: '#' header lines, then 'x y z r' [m] per line.",
      "make-packing"};
  app.add_option("--count", count, "number of spheres [-] (0 = fill the region, needs --height)")
      ->capture_default_str();
  app.add_option("--box", box, "side L of the square footprint [m]")->capture_default_str();
  auto* height_opt = app.add_option(
      "--height", height,
      "height H of the region [m] (default: the fewest whole layers that hold --count)");
  app.add_option("--seed", p.seed, "seed of the std::mt19937_64 stream [-]")->capture_default_str();
  app.add_option("--r-min", p.r_min, "smallest radius [m]")->capture_default_str();
  app.add_option("--r-max", p.r_max, "largest radius [m]")->capture_default_str();
  app.add_option("--gap", p.gap, "relative gap: lattice spacing = 2 r_max (1 + gap) [-]")
      ->capture_default_str();
  app.add_option("--jitter", p.jitter,
                 "centre displacement as a fraction of the free room in the cell, [0, 1] [-]")
      ->capture_default_str();
  app.add_option("--out", out, "packing file to write")->required();
  std::string from_checkpoint;
  app.add_option("--from-checkpoint", from_checkpoint,
                 "instead of a loose lattice, write the spheres of a plate-load checkpoint (e.g. "
                 "OUT/settled.ckpt: the settled bed, floor at z = 0, walls at 0 and L) for "
                 "`plate-load bench`");
  app.footer(subgrade::apps::exitStatusHelp(false));
  if (const auto status = subgrade::apps::parseCommandLine(app, argc, argv, "make-packing"))
    return *status;
  return subgrade::apps::guardedMain("make-packing", [&] {
    if (!from_checkpoint.empty()) {
      std::vector<subgrade::Sphere> spheres;
      const subgrade::io::Checkpoint ck = subgrade::io::readCheckpoint(from_checkpoint);
      for (const auto& b : ck.world.bodies)
        if (b.kind == static_cast<std::uint8_t>(subgrade::world::ShapeKind::Sphere))
          spheres.push_back({b.position, b.radius});
      if (spheres.empty())
        throw subgrade::InputError({from_checkpoint + ": the checkpoint holds no spheres"});
      subgrade::io::writePackingFile(out, spheres);
      std::printf("wrote %s: %zu spheres of the checkpoint %s\n", out.c_str(), spheres.size(),
                  from_checkpoint.c_str());
      return subgrade::apps::kExitSuccess;
    }

    p.count = count;
    p.box_min = subgrade::Vec3::Zero();
    p.box_max = subgrade::Vec3(box, box, height);
    std::vector<std::string> problems;
    if (height_opt->count() == 0) {
      if (count <= 0)
        problems.push_back("--count = " + std::to_string(count) +
                           " needs --height; give a count >= 1 or a height");
      // Validate the footprint with a one-layer region first: the height is derived from it.
      sc::LoosePackingParams footprint = p;
      footprint.count = 0;
      footprint.box_max.z() = footprint.box_min.z() + 2.0 * sc::latticeSpacing(p);
      const auto fp = sc::validate(footprint);
      problems.insert(problems.end(), fp.begin(), fp.end());
      if (problems.empty()) p.box_max.z() = sc::requiredHeight(p);
    }
    if (problems.empty()) problems = sc::validate(p);
    if (!problems.empty()) throw subgrade::InputError(problems);

    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const auto spheres = sc::generateLoosePacking(p);
    const auto t1 = Clock::now();
    subgrade::io::writePackingFile(out, spheres);
    const auto t2 = Clock::now();
    const auto cells = sc::latticeCells(p);
    const int layers =
        static_cast<int>((spheres.size() + cells[0] * cells[1] - 1) / (cells[0] * cells[1]));
    double top = 0.0;
    for (const auto& s : spheres) top = std::max(top, s.center.z() + s.radius);
    const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    std::printf(
        "wrote %s: %zu spheres, r in [%g, %g] m, region [0, %g] x [0, %g] x [0, %.6g] m, lattice "
        "spacing %.6g m, %d x %d cells per layer, %d layers used, top of the highest sphere "
        "%.6g m; generated in %.1f ms, written in %.1f ms\n",
        out.c_str(), spheres.size(), p.r_min, p.r_max, box, box, p.box_max.z(),
        sc::latticeSpacing(p), cells[0], cells[1], layers, top, ms(t1 - t0), ms(t2 - t1));
    return subgrade::apps::kExitSuccess;
  });
}
