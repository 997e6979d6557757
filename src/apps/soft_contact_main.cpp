// soft-contact: the paper's validation case (§2.2, Fig. 5), DEM against the reference DAE.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "apps/exit_codes.hpp"
#include "apps/guarded_main.hpp"
#include "core/error.hpp"
#include "io/output_file.hpp"
#include "io/result_schema.hpp"
#include "scenarios/soft_contact.hpp"

namespace fs = std::filesystem;
using namespace subgrade;

int main(int argc, char** argv) {
  scenarios::SoftContactConfig cfg;
  std::string out_dir = "out/soft-contact";
  CLI::App app{
      "soft-contact: a sphere (r = 0.1 m, 1000 kg/m^3) dropped 0.9 m onto a 0.001 kg box held by a "
      "Zener support (k1 = k2 = 1e4 N/m, c2 = 1e3 N s/m), linear contact k3 = 1e4 N/m, g = 10 "
      "m/s^2 "
      "(paper §2.2.2). Runs the DEM and the independent reference DAE (Boost.Odeint), writes "
      "DIR/soft_contact.csv (t [s], x and y [m] positive down, R [N]) every 1 ms and prints a "
      "summary."};
  app.add_option("--dt", cfg.dt, "DEM time step [s]")->capture_default_str();
  app.add_option("--t-end", cfg.t_end, "simulated time [s]")->capture_default_str();
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  app.footer(apps::exitStatusHelp(false));
  if (const auto status = apps::parseCommandLine(app, argc, argv, "soft-contact", " (see --help)"))
    return *status;
  return apps::guardedMain("soft-contact", [&] {
    {
      const auto problems = scenarios::validate(cfg);
      if (!problems.empty()) throw InputError(problems);
    }
    std::fprintf(stderr, "soft-contact: DEM, dt = %g s, t-end = %g s (%ld steps) ...\n", cfg.dt,
                 cfg.t_end, std::lround(cfg.t_end / cfg.dt));
    const auto dem = scenarios::runSoftContactDem(cfg);
    std::fprintf(stderr,
                 "soft-contact: reference DAE (Boost.Odeint, adaptive, events located) ...\n");
    const auto ref = scenarios::runSoftContactReference(cfg);
    const auto cmp = scenarios::compare(dem, ref, cfg);

    io::makeDirectories(out_dir);
    const fs::path csv = fs::path(out_dir) / io::SoftContactCsv::file;
    io::OutputFile f(csv);
    f.printf("%s\n", io::csvHeader(io::SoftContactCsv::columns).c_str());
    for (size_t i = 0; i < dem.rows.size() && i < ref.samples.size(); ++i) {
      const auto& d = dem.rows[i];
      const auto& r = ref.samples[i];
      f.printf("%.6f,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e\n", d.t, d.x, d.y, d.R, r.x, r.y, r.R);
    }
    f.commit();

    std::printf("soft-contact summary (dt = %g s, 0..%g s)\n", cfg.dt, cfg.t_end);
    std::printf("  max |x_dem - x_ref|      %.3e m at t = %.3f s\n", cmp.max_abs_dx,
                cmp.t_max_abs_dx);
    for (size_t k = 0; k < 3; ++k) {
      if (k < cmp.peaks_dem.size() && k < cmp.peaks_ref.size())
        std::printf(
            "  force peak %zu            DEM %.3f N at %.4f s | ref %.3f N at %.4f s (%+.4f %%)\n",
            k + 1, cmp.peaks_dem[k].R, cmp.peaks_dem[k].t, cmp.peaks_ref[k].R, cmp.peaks_ref[k].t,
            100.0 * (cmp.peaks_dem[k].R / cmp.peaks_ref[k].R - 1.0));
    }
    std::printf("  contact episodes         DEM %d | ref %d\n", cmp.episodes_dem, cmp.episodes_ref);
    std::printf("  x at t-end               DEM %.6f mm | ref %.6f mm | static %.6f mm\n",
                cmp.x_end_dem * 1e3, cmp.x_end_ref * 1e3, cmp.x_static * 1e3);
    std::printf("  DEM throughput           %.3g steps/s (%ld steps in %.2f s, 1 thread)\n",
                static_cast<double>(dem.steps) / dem.wall_seconds, dem.steps, dem.wall_seconds);
    std::printf("  wrote %s\n", csv.c_str());
    return apps::kExitSuccess;
  });
}
