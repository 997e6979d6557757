// plate-load: the plate load test of paper §2.3 (the main job), its peer benchmark, and the
// figures (renders from saved results, never inside the physics step).
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>

#include "apps/exit_codes.hpp"
#include "apps/guarded_main.hpp"
#include "apps/openmp_wait.hpp"
#include "apps/sweep_command.hpp"
#include "bench/bench_scene.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "render/figures.hpp"
#include "scenarios/plate_load/plate_load.hpp"
#include "scenarios/plate_load/preflight.hpp"

namespace fs = std::filesystem;
using namespace subgrade;

namespace {

/// A data file (a preset, the plate mesh) by findDataFile; saying so on stderr when the source
/// tree's copy is the one used (a build-tree binary run elsewhere). An empty path is left to the
/// configuration's checks.
fs::path resolveAsset(const fs::path& p, const char* what) {
  if (p.empty()) return p;
  const DataFile f = locateDataFile(p, what);
  if (f.origin == DataFileOrigin::SourceTree)
    std::fprintf(stderr,
                 "plate-load: %s: %s is not in the working directory; using the source tree's %s\n",
                 what, p.c_str(), f.path.c_str());
  return f.path;
}

/// The preset's file; an unknown name is an error listing the presets and where it was looked for.
fs::path presetPath(const std::string& preset) {
  try {
    return resolveAsset("assets/presets/" + preset + ".toml", "--preset");
  } catch (const InputError& e) {
    throw InputError({"--preset " + preset + " is unknown: allowed paper, quick, tiny (" +
                      e.problems().front() + ")"});
  }
}

/// Raised by SIGINT/SIGTERM: the run stops after the current step with a checkpoint.
volatile std::sig_atomic_t g_interrupt = 0;
extern "C" void onInterrupt(int sig) { g_interrupt = sig; }

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal ends the program at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

/// The command line again, with --resume (for the line that says how to continue).
std::string resumeCommand(int argc, char** argv) {
  std::string s;
  bool has_resume = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    has_resume = has_resume || a == "--resume";
    const bool plain = a.find_first_of(" \t'\"$\\`") == std::string::npos && !a.empty();
    s += (i ? " " : "") + (plain ? a : "'" + a + "'");
  }
  return has_resume ? s : s + " --resume";
}

std::string keysHelp() {
  std::string s =
      "\nParameters (override with --set section.key=value; the defaults are the paper's):\n";
  for (const auto& k : scenarios::configKeys()) {
    char line[512];
    std::snprintf(line, sizeof line, "  %-32s %-12s %-14s %s\n", k.key.c_str(), k.unit.c_str(),
                  k.default_value.c_str(), k.description.c_str());
    s += line;
  }
  return s;
}

std::vector<fs::path> renderAll(const fs::path& plate_results, const fs::path& soft_contact_csv,
                                const fs::path& out) {
  std::vector<fs::path> written;
  if (!soft_contact_csv.empty() && fs::exists(soft_contact_csv))
    written.push_back(render::renderSoftContactFigure(soft_contact_csv, out));
  else if (!soft_contact_csv.empty())
    std::fprintf(
        stderr,
        "plate-load: Fig. 5 skipped: %s not found (run ./build/soft-contact first, or pass "
        "--soft-contact-csv FILE)\n",
        soft_contact_csv.c_str());
  if (!plate_results.empty()) {
    for (const auto& p : render::renderPlateLoadFigures(plate_results, out)) written.push_back(p);
  }
  return written;
}

/// The DIN 18134 result of one scenario: Ev in MN/m^2 as the standard's report gives it.
void printDinResult(const std::string& name, const scenarios::DinResult& d) {
  if (d.complete)
    std::printf(
        "  %-13s DIN 18134: Ev1 = %.4g MN/m^2, Ev2 = %.4g MN/m^2, Ev2/Ev1 = %.3f, settlement after "
        "unloading %.3f mm (load_settlement.csv, ev.json)\n",
        name.c_str(), d.ev.first.Ev / 1e6, d.ev.reload.Ev / 1e6, d.ev.ratio,
        d.ev.permanent_settlement * 1e3);
  if (!d.failure.empty()) std::printf("  %-13s DIN 18134: %s\n", name.c_str(), d.failure.c_str());
}

/// Wall time in words: "2.5 s", "40 s", "12 min", "1.3 h".
std::string duration(double s) {
  char buf[32];
  if (s < 10.0)
    std::snprintf(buf, sizeof buf, "%.2g s", s);
  else if (s < 120.0)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200.0)
    std::snprintf(buf, sizeof buf, "%.0f min", s / 60.0);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600.0);
  return buf;
}

/// What --check estimates a run costs (scenarios::estimateRun).
void printEstimate(const scenarios::RunEstimate& e, const scenarios::CheckedFolder& f) {
  const std::string settling =
      e.settle_steps > 0.0
          ? std::to_string(static_cast<long long>(e.settle_steps)) + " steps of settling, "
          : f.specimen_from.string() + " reused, no settling, ";
  std::printf(
      "plate-load: estimated wall time %s: %.4g particle-steps (%s%d x %.4g steps of the "
      "scenarios) at %.2g particle-steps/s, the rate measured on the paper preset with 2 threads "
      "alone on the machine (docs/performance.md; a shared machine runs slower)\n",
      duration(e.wall_seconds).c_str(), e.particle_steps, settling.c_str(), e.scenarios,
      e.scenario_steps, e.rate);
  std::printf(
      "plate-load: estimated disk use %.3g MB (%.3g MB during the run): %.0f ParaView frames of "
      "%.3g kB (%.3g MB), checkpoints of %.3g MB each, final CSV and VTK files %.3g MB; sizes per "
      "particle and per tile measured on the tiny and quick presets' outputs\n",
      e.total_bytes / 1e6, e.peak_bytes / 1e6, e.frames, e.frame_bytes / 1e3,
      e.frames * e.frame_bytes / 1e6, e.checkpoint_bytes / 1e6, e.result_bytes / 1e6);
}

}  // namespace

int main(int argc, char** argv) {
  apps::useShortOpenMpSpin(argv);
  // plate-load sweep | sweep-task | collect: parameter studies (apps/sweep_command.hpp).
  if (const auto status = apps::sweepCommand(argc, argv)) return *status;
  CLI::App app{
      "plate-load: DEM plate load test (paper §2.3): a ~0.4 m granular layer in a 1 m x 1 m funnel "
      "of "
      "frictionless walls on 40 x 40 bottom tiles, fixed or held by Burgers supports, loaded "
      "through a faceted "
      "steel plate to 250 kPa. Writes DIR/<scenario>/{timeseries.csv, tiles.csv, particles.csv, "
      "particles.vtk, "
      "tiles.vtk, plate.vtk, scene.json, summary.json}, ParaView series (DIR/settling/ and "
      "DIR/<scenario>/: "
      "particles.pvd, tiles.pvd, plate.pvd) and renders the figures. Refuses to overwrite the "
      "results of another "
      "configuration (--out NEW or --force); reuses DIR/settled.ckpt or --specimen FILE when only "
      "the loading, "
      "foundation or outputs differ. Parameter studies: plate-load sweep TABLE (GNU parallel or "
      "--slurm) and plate-load collect DIR; each has its own --help."};
  app.require_subcommand(0, 1);
  std::string preset = "quick", config_file, scenario = "both", out_dir = "out/plate-load",
              renders = "renders";
  std::string soft_contact_csv = "out/soft-contact/soft_contact.csv";
  std::vector<std::string> overrides;
  std::string specimen;
  bool resume = false, no_render = false, force = false, check = false, config_reference = false;
  double stop_at = 0.0;
  int threads = 0;
  auto* preset_opt =
      app.add_option("--preset", preset, "paper | quick | tiny (assets/presets/NAME.toml)")
          ->capture_default_str();
  app.add_option("--config", config_file, "a TOML config file instead of a preset")
      ->excludes(preset_opt);
  app.add_option("--scenario", scenario,
                 "fixed | viscoelastic | both | none (none: settle or reuse the specimen, write "
                 "config.toml, settled.ckpt and specimen.txt, run no scenario)")
      ->capture_default_str();
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.add_option("--set", overrides, "override a parameter: section.key=value (repeatable)");
  auto* threads_opt = app.add_option(
      "--threads", threads,
      "OpenMP threads, 0 = all cores (overrides output.threads; results do not depend on it)");
  app.add_flag("--resume", resume, "continue from the checkpoints in the output directory");
  app.add_flag(
      "--force", force,
      "replace the results of another configuration in the output directory (refused without it)");
  app.add_option("--specimen", specimen,
                 "start from this settled.ckpt (same geometry, particles, materials, plate, "
                 "gravity, time step and times to t_ref; loading, foundation and outputs may "
                 "differ), or from a packing file (x y z r [m] per line: a specimen.txt, Yade's "
                 "export.textExt), which means --set particles.packing=FILE");
  app.add_option("--stop-at", stop_at,
                 "stop with a checkpoint at this simulated time [s] (resume later)");
  app.add_option("--renders", renders, "where the figures go")->capture_default_str();
  app.add_option("--soft-contact-csv", soft_contact_csv,
                 "soft-contact results to render as Fig. 5 if present")
      ->capture_default_str();
  app.add_flag("--no-render", no_render, "do not render figures");
  app.add_flag(
      "--check", check,
      "validate the configuration, the plate mesh and the scene, then exit writing nothing");
  app.add_flag("--config-reference", config_reference,
               "print docs/config-reference.md (every key as Markdown) and exit");
  app.footer(keysHelp() + apps::exitStatusHelp(true));

  bench::BenchConfig bench;
  auto* bench_cmd = app.add_subcommand("bench",
                                       "Peer benchmark: a packing file (x y z r per line, SI) in "
                                       "[0,L]^2 with frictionless walls and a rigid "
                                       "floor, Table 1 particles, e = 0.5, mu_r = 0.1, g = 10 "
                                       "m/s^2; prints particle-steps per second of the "
                                       "timed steps and contacts per particle");
  bench_cmd->add_option("--packing", bench.packing, "packing file (x y z r per line) [m]")
      ->required();
  bench_cmd->add_option("--box", bench.box, "box side L [m]")->capture_default_str();
  bench_cmd->add_option("--warmup", bench.warmup, "warm-up steps W (not timed)")
      ->capture_default_str();
  bench_cmd->add_option("--steps", bench.steps, "timed steps T")->capture_default_str();
  bench_cmd->add_option("--threads", bench.threads, "OpenMP threads")->capture_default_str();
  bench_cmd->add_option("--dt", bench.dt, "time step [s]")->capture_default_str();
  bench_cmd->add_option("--skin", bench.verlet_distance, "neighbour skin [m]; 0 = 0.25 r_min")
      ->capture_default_str();

  std::string render_from, render_out = "renders", render_sc;
  auto* render_cmd = app.add_subcommand(
      "render", "Re-render the figures from a results folder, without simulating");
  render_cmd->add_option("--from", render_from,
                         "plate-load results folder (holding fixed/ and/or viscoelastic/)");
  render_cmd->add_option("--soft-contact-csv", render_sc, "soft_contact.csv for Fig. 5");
  render_cmd->add_option("--out", render_out, "where the figures go")->capture_default_str();

  if (const auto status = apps::parseCommandLine(app, argc, argv, "plate-load", " (see --help)"))
    return *status;
  return apps::guardedMain("plate-load", [&] {
    if (config_reference) {
      std::fputs(scenarios::configReferenceMarkdown().c_str(), stdout);
      return apps::kExitSuccess;
    }
    if (*bench_cmd) {
      const auto r = bench::runBench(bench, stderr);
      std::printf(
          "bench: %d particles, L = %g m, %d thread(s), dt = %g s, W = %ld, T = %ld, threads "
          "wait: %s\n",
          r.particles, bench.box, bench.threads, bench.dt, bench.warmup, bench.steps,
          apps::openMpWaitPolicy().c_str());
      std::printf(
          "bench: %.4g particle-steps/s (timed %.2f s), %.2f contacts per particle, %ld broadphase "
          "runs "
          "in the timed steps, warm-up %.1f s, %d candidate pairs at the end, %ld bodies inserted "
          "into "
          "a half of the broadphase after its build\n",
          r.particle_steps_per_second, r.timed_seconds, r.contacts_per_particle,
          r.broadphase_runs_timed, r.warmup_seconds, r.candidate_pairs, r.late_insertions);
      auto phases = [](const char* name, const world::StepTimes& ph) {
        const double per = 1e3 / static_cast<double>(std::max(1L, ph.steps));
        std::printf(
            "bench: per %s step [ms]: rebuild %.3f (%ld rebuilds), pairs %.3f, gather %.3f, "
            "integrate %.3f, "
            "health %.3f\n",
            name, ph.rebuild * per, ph.rebuilds, ph.pairs * per, ph.gather * per,
            ph.integrate * per, ph.health * per);
      };
      if (r.warmup_phases.steps > 0) phases("warm-up", r.warmup_phases);
      phases("timed", r.timed_phases);
      return apps::kExitSuccess;
    }
    if (*render_cmd) {
      if (render_from.empty() && render_sc.empty())
        throw InputError({"render: give --from DIR and/or --soft-contact-csv FILE"});
      if (!render_sc.empty() && !fs::exists(render_sc))
        throw InputError({"render: --soft-contact-csv " + render_sc + " does not exist"});
      for (const auto& p : renderAll(render_from, render_sc, render_out))
        std::printf("wrote %s\n", p.c_str());
      return apps::kExitSuccess;
    }
    // The simulation.
    scenarios::PlateLoadConfig cfg;
    const fs::path file = config_file.empty() ? presetPath(preset) : fs::path(config_file);
    cfg = scenarios::loadPlateLoadConfig(file);
    scenarios::applyOverrides(cfg, overrides);
    if (threads_opt->count() > 0) {
      if (threads < 0)
        throw InputError({"--threads = " + std::to_string(threads) +
                          " is invalid: allowed 0 (all cores) or 1..256"});
      // 0: every online core, within output.threads' range 1..256.
      cfg.threads = threads > 0
                        ? threads
                        : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 256);
    }
    cfg.plate_mesh = resolveAsset(cfg.plate_mesh, "plate.mesh").string();
    scenarios::PlateLoadRunOptions opt;
    opt.out_dir = out_dir;
    opt.resume = resume;
    opt.force = force;
    if (!specimen.empty()) {
      // A checkpoint by its content (the magic), anything else is read as a packing file.
      std::error_code ec;
      if (!fs::is_regular_file(specimen, ec))
        throw InputError({"--specimen " + specimen +
                          " is not a file: allowed a settled.ckpt or a packing file (x y z r [m] "
                          "per line)"});
      if (scenarios::isCheckpointFile(specimen))
        opt.specimen = specimen;
      else if (!cfg.packing.empty() && cfg.packing != specimen)
        throw InputError({"--specimen " + specimen + " is a packing file but particles.packing = " +
                          cfg.packing + ": allowed one of them"});
      else
        cfg.packing = specimen;
    }
    opt.stop_at = stop_at;
    opt.interrupt = &g_interrupt;
    opt.check_only = check;
    installInterruptHandlers();
    if (scenario == "fixed")
      opt.scenarios = {scenarios::PlateScenario::Fixed};
    else if (scenario == "viscoelastic")
      opt.scenarios = {scenarios::PlateScenario::Viscoelastic};
    else if (scenario == "none")
      opt.scenarios.clear();  // the specimen only
    else if (scenario != "both")
      throw InputError(
          {"--scenario " + scenario + " is unknown: allowed fixed, viscoelastic, both, none"});
    if (check) {
      // The same checks as a run, in the same order (runPlateLoad), and nothing written.
      const scenarios::CheckedInput in = scenarios::checkInput(cfg, opt);
      const scenarios::CheckedFolder f = scenarios::checkFolder(in.cfg, opt);
      const scenarios::RunEstimate e = scenarios::estimateRun(in, f, opt);
      std::printf("plate-load: %s is valid: %d particles, dt = %.4g s, %.4g steps to the end\n",
                  config_file.empty() ? file.c_str() : config_file.c_str(), in.particles, in.dt,
                  scenarios::loadingEndTime(in.cfg) / in.dt);
      printEstimate(e, f);
      return apps::kExitSuccess;
    }
    const auto info = scenarios::runPlateLoad(cfg, opt);
    if (info.interrupted) {
      std::fprintf(stderr,
                   "plate-load: interrupted by %s at t = %.6g s; checkpoint written to %s\n"
                   "plate-load: resume with: %s\n",
                   g_interrupt == SIGTERM ? "SIGTERM" : "SIGINT", info.interrupted_at,
                   info.checkpoint.c_str(), resumeCommand(argc, argv).c_str());
      return apps::exitInterrupted(static_cast<int>(g_interrupt));
    }
    std::printf(
        "plate-load (%s): %d particles, layer %.4f m thick, porosity %.3f, coordination number "
        "%.2f, "
        "dt = %.4g s\n",
        config_file.empty() ? preset.c_str() : config_file.c_str(), info.layer.particles,
        info.layer.thickness, info.layer.porosity, info.layer.coordination, info.dt);
    bool complete = true;
    for (const auto& s : info.scenarios) {
      if (s.stopped_early) {
        complete = false;
        std::printf("  %-13s stopped early (checkpoint written; --resume continues)\n",
                    s.name.c_str());
        continue;
      }
      const double expected =
          s.final_row.tiles_force_z;  // printed beside its reference in summary.json
      std::printf(
          "  %-13s plate settlement %.3f mm, tiles carry %.1f N, tile settlement mean %.3f mm, "
          "max %.3f mm, tile-force CV under the plate %.3f, %.3g particle-steps/s, %.1f s\n",
          s.name.c_str(), s.final_row.plate_settlement * 1e3, expected,
          // settlements positive down, as in the CSV files (0.0 - x never prints -0)
          (0.0 - s.final_row.tiles_mean_uz) * 1e3, (0.0 - s.final_row.tiles_max_uz) * 1e3,
          s.tiles_force_cv_footprint, s.particle_steps_per_second, s.wall_seconds);
      if (s.din) printDinResult(s.name, s.din_result);
    }
    if (opt.scenarios.empty())
      std::printf("  no scenario run (--scenario none): the settled specimen is %s\n",
                  (fs::path(out_dir) / "settled.ckpt").c_str());
    std::printf("  outputs in %s\n", out_dir.c_str());
    if (complete && !no_render && !opt.scenarios.empty()) {
      // The simulation's worlds are gone, but glibc keeps part of their freed heap mapped: hand it
      // back before the renderer allocates its own (measured on a shortened paper-preset run: peak
      // resident size 469,416 kB without, 420,168 kB with; the renderer alone peaks at 358,816 kB).
      malloc_trim(0);
      for (const auto& p : renderAll(out_dir, soft_contact_csv, renders))
        std::printf("  wrote %s\n", p.c_str());
    }
    return apps::kExitSuccess;
  });
}
