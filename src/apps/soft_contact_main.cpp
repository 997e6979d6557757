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
#include "render/figures.hpp"
#include "scenarios/rotational_soft_contact.hpp"
#include "scenarios/soft_contact.hpp"

namespace fs = std::filesystem;
using namespace subgrade;

namespace {

// soft-contact --rotational: the tilting tile against its reference; CSV, summary, figure.
int runRotational(const scenarios::RotationalSoftContactConfig& cfg, const std::string& out_dir,
                  bool render, const std::string& renders_dir) {
  {
    const auto problems = scenarios::validate(cfg);
    if (!problems.empty()) throw InputError(problems);
  }
  std::fprintf(stderr, "soft-contact --rotational: DEM, dt = %g s, t-end = %g s (%ld steps) ...\n",
               cfg.dt, cfg.t_end, std::lround(cfg.t_end / cfg.dt));
  const auto dem = scenarios::runRotationalSoftContactDem(cfg);
  std::fprintf(stderr,
               "soft-contact --rotational: reference ODE (Boost.Odeint, adaptive, events located) "
               "...\n");
  const auto ref = scenarios::runRotationalSoftContactReference(cfg);
  const auto cmp = scenarios::compare(dem, ref, cfg);

  io::makeDirectories(out_dir);
  using Csv = render::RotationalSoftContactCsv;
  const fs::path csv = fs::path(out_dir) / Csv::file;
  io::OutputFile f(csv);
  f.printf("%s\n", io::csvHeader(Csv::columns).c_str());
  const double axis_z = -0.5 * cfg.tile_z;  // the reference measures heights from the tilt axis
  for (size_t i = 0; i < dem.rows.size() && i < ref.samples.size(); ++i) {
    const auto& d = dem.rows[i];
    const auto& r = ref.samples[i];
    f.printf("%.6f,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e\n", d.t, d.z,
             d.theta, d.normal_force, d.contact_moment, d.support_moment, r.u + axis_z, r.theta,
             r.normal_force, r.contact_moment, r.support_moment);
  }
  f.commit();

  std::printf("soft-contact --rotational summary (dt = %g s, 0..%g s)\n", cfg.dt, cfg.t_end);
  std::printf("  max |z_dem - z_ref|          %.3e m at t = %.3f s\n", cmp.max_abs_dz,
              cmp.t_max_abs_dz);
  std::printf("  max |theta_dem - theta_ref|  %.3e rad at t = %.3f s\n", cmp.max_abs_dtheta,
              cmp.t_max_abs_dtheta);
  std::printf("  largest |theta| (reference)  %.4e rad (%.3f degrees)\n", cmp.max_abs_theta,
              cmp.max_abs_theta * 180.0 / 3.14159265358979323846);
  for (size_t k = 0; k < 3; ++k) {
    if (k < cmp.peaks_dem.size() && k < cmp.peaks_ref.size())
      std::printf(
          "  force peak %zu                DEM %.3f N at %.4f s | ref %.3f N at %.4f s (%+.4f "
          "%%)\n",
          k + 1, cmp.peaks_dem[k].R, cmp.peaks_dem[k].t, cmp.peaks_ref[k].R, cmp.peaks_ref[k].t,
          100.0 * (cmp.peaks_dem[k].R / cmp.peaks_ref[k].R - 1.0));
  }
  std::printf("  contact episodes             DEM %d | ref %d\n", cmp.episodes_dem,
              cmp.episodes_ref);
  std::printf("  DEM throughput               %.3g steps/s (%ld steps in %.2f s, 1 thread)\n",
              static_cast<double>(dem.steps) / dem.wall_seconds, dem.steps, dem.wall_seconds);
  std::printf("  wrote %s\n", csv.c_str());
  if (render) {
    const fs::path dir = renders_dir.empty() ? fs::path(out_dir) : fs::path(renders_dir);
    std::printf("  wrote %s\n", render::renderRotationalSoftContactFigure(csv, dir).c_str());
  }
  return apps::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  scenarios::SoftContactConfig cfg;
  scenarios::RotationalSoftContactConfig rot;
  std::string out_dir = "out/soft-contact";
  bool rotational = false, no_render = false;
  std::string renders_dir;
  CLI::App app{
      "soft-contact: a sphere (r = 0.1 m, 1000 kg/m^3) dropped 0.9 m onto a 0.001 kg box held by a "
      "Zener support (k1 = k2 = 1e4 N/m, c2 = 1e3 N s/m), linear contact k3 = 1e4 N/m, g = 10 "
      "m/s^2 "
      "(paper §2.2.2). Runs the DEM and the independent reference DAE (Boost.Odeint), writes "
      "DIR/soft_contact.csv (t [s], x and y [m] positive down, R [N]) every 1 ms and prints a "
      "summary. With --rotational: the rotational soft contact instead, a sphere (same size) "
      "guided vertically and dropped 0.05 m onto a 0.4 x 0.4 x 0.02 m, 2 kg tile at 0.1 m from its "
      "tilt axis x; the tile's centre is fixed and it tilts on a rotational Zener support (k1 = k2 "
      "= 840 N m/rad, c2 = 42 N m s/rad), linear contact k3 = 1e4 N/m; DEM against an independent "
      "reference ODE (Boost.Odeint), writes DIR/rotational_soft_contact.csv and, unless "
      "--no-render, DIR/fig_rotational_soft_contact.png."};
  double dt = 0.0, t_end = 0.0;
  app.add_option("--dt", dt, "DEM time step [s] (default 1e-05)");
  app.add_option("--t-end", t_end, "simulated time [s] (default 10; --rotational: 2)");
  app.add_option("--out", out_dir,
                 "output directory (default out/soft-contact; --rotational: "
                 "out/rotational-soft-contact)");
  app.add_flag("--rotational", rotational,
               "the rotational soft contact (a tilting tile) instead of the paper's case");
  app.add_flag("--no-render", no_render, "--rotational: do not draw the figure");
  app.add_option("--renders", renders_dir, "--rotational: folder of the figure (default: --out)");
  app.footer(apps::exitStatusHelp(false));
  if (const auto status = apps::parseCommandLine(app, argc, argv, "soft-contact", " (see --help)"))
    return *status;
  const bool out_given = app.count("--out") > 0;
  if (app.count("--dt") > 0) cfg.dt = rot.dt = dt;
  if (app.count("--t-end") > 0) cfg.t_end = rot.t_end = t_end;
  if (rotational && !out_given) out_dir = "out/rotational-soft-contact";
  if (rotational)
    return apps::guardedMain("soft-contact",
                             [&] { return runRotational(rot, out_dir, !no_render, renders_dir); });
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
