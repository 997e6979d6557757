// fit-foundation: fits a Burgers element or an N-unit Kelvin chain to a creep curve (t_s,
// displacement_m, load_N under a constant load) and writes the parameters with their standard
// errors, the bedding moduli per area of a tile, a config fragment for plate-load --config, the
// data against the fit as CSV and its figure (fit.png).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "apps/exit_codes.hpp"
#include "apps/guarded_main.hpp"
#include "core/error.hpp"
#include "io/output_file.hpp"
#include "render/figures.hpp"
#include "render/image.hpp"
#include "rheology/creep_fit.hpp"

namespace rh = subgrade::rheology;

int main(int argc, char** argv) {
  std::string creep, out = "out/fit-foundation";
  rh::CreepFitOptions o;
  bool no_maxwell = false, fixed_times = false, no_render = false, history = false;
  double tile_area = 0.025 * 0.025;
  CLI::App app{
      "Fits the creep compliance J(t) = 1/k0 + t/c0 + sum (1 - exp(-k_i t/c_i))/k_i of a "
      "Burgers element (--units 1) or a Kelvin chain to a creep curve under a constant "
      "load, by least squares: a linear fit on log-spaced retardation times, then "
      "Levenberg-Marquardt (Eigen) on free ones unless --fixed-times. Writes OUT/fit.txt "
      "(parameters +- standard errors, bedding moduli), OUT/foundation.toml (a [foundation] "
      "fragment for plate-load --config: Burgers keys for one unit, foundation.model = "
      "kelvin_chain for more), OUT/creep_fit.csv and OUT/fit.png (data against fit, residual).",
      "fit-foundation"};
  app.add_option("--creep", creep, "CSV with the header t_s,displacement_m,load_N (SI)")
      ->required();
  app.add_option("--units", o.units, "Kelvin-Voigt units N (1 = Burgers) [-]")
      ->capture_default_str();
  app.add_flag("--load-history", history,
               "load_N is a load history (linear between rows, zero before the first), e.g. a "
               "plate test's ramp and hold: the fit superposes J over its increments");
  app.add_flag("--no-maxwell", no_maxwell, "no Maxwell dashpot c0 (a bounded creep: Zener, chain)");
  app.add_flag("--fixed-times", fixed_times,
               "keep the log-spaced retardation times (t_end/50 .. t_end/3): a linear fit");
  app.add_option("--tile-area", tile_area, "top area of one tile for the bedding moduli [m^2]")
      ->capture_default_str();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_flag("--no-render", no_render, "do not draw fit.png");
  app.footer(subgrade::apps::exitStatusHelp(false));
  if (const auto status = subgrade::apps::parseCommandLine(app, argc, argv, "fit-foundation"))
    return *status;
  return subgrade::apps::guardedMain("fit-foundation", [&] {
    o.maxwell = !no_maxwell;
    o.free_times = !fixed_times;
    if (!(tile_area > 0.0 && std::isfinite(tile_area)))
      throw subgrade::InputError({"--tile-area [m^2] = " + subgrade::formatValue(tile_area) +
                                  " is invalid: allowed finite > 0"});
    const rh::CreepData d = rh::readCreepCsv(creep, history);
    const rh::CreepFit f = rh::fitCreep(d, o);
    const rh::KelvinChainParams& p = f.params;
    std::filesystem::create_directories(out);

    subgrade::io::OutputFile txt(std::filesystem::path(out) / "fit.txt");
    const auto line = [&](const char* name, double v, double se, const char* unit, double area) {
      txt.printf("%-4s = %.6g +- %.3g %s   (per area: %.6g +- %.3g %s/m^2)\n", name, v, se, unit,
                 v / area, se / area, unit);
    };
    double peak = std::abs(d.load);
    for (const double load_n : d.F) peak = std::max(peak, std::abs(load_n));
    txt.printf("# fit-foundation: %s, %zu rows, %s %.6g N, %d unit(s)%s, %s times\n", creep.c_str(),
               d.t.size(), history ? "load history, peak" : "load", peak, o.units,
               o.maxwell ? " + Maxwell dashpot" : "", o.free_times ? "free" : "fixed log-spaced");
    txt.printf("# rms residual %.4g m (%.3g %% of the largest displacement), %d LM iterations\n",
               f.rms_residual, 100.0 * f.rms_residual / std::abs(d.u.back()), f.iterations);
    for (const std::string& w : f.warnings) txt.printf("# warning: %s\n", w.c_str());
    line("k0", p.k0, f.se_k0, "N/m", tile_area);
    if (o.maxwell) line("c0", p.c0, f.se_c0, "N s/m", tile_area);
    for (int i = 0; i < p.n; ++i) {
      const std::string ki = "k" + std::to_string(i + 1), ci = "c" + std::to_string(i + 1);
      line(ki.c_str(), p.k[static_cast<size_t>(i)], f.se_k[static_cast<size_t>(i)], "N/m",
           tile_area);
      line(ci.c_str(), p.c[static_cast<size_t>(i)], f.se_c[static_cast<size_t>(i)], "N s/m",
           tile_area);
    }
    txt.commit();

    subgrade::io::OutputFile csv(std::filesystem::path(out) / "creep_fit.csv");
    csv.printf("t_s,displacement_m,fit_displacement_m,residual_m\n");
    for (size_t j = 0; j < d.t.size(); ++j)
      csv.printf("%.9g,%.9g,%.9g,%.9g\n", d.t[j], d.u[j], f.u_fit[j], d.u[j] - f.u_fit[j]);
    csv.commit();

    {
      subgrade::io::OutputFile toml(std::filesystem::path(out) / "foundation.toml");
      toml.printf("# fitted by fit-foundation from %s; per tile of %.6g m^2\n[foundation]\n",
                  creep.c_str(), tile_area);
      if (p.n == 1) {  // one unit: the Burgers element's keys, the plate test's default model
        toml.printf("k1 = %.17g\nc1 = %.17g\nk2 = %.17g\nc2 = %.17g\n", p.k0, p.c0, p.k[0], p.c[0]);
      } else {
        toml.printf("model = \"kelvin_chain\"\nchain_k0 = %.17g\nchain_c0 = %.17g\n", p.k0, p.c0);
        for (const auto& [key, v] : {std::pair{"chain_k", &p.k}, std::pair{"chain_c", &p.c}}) {
          toml.printf("%s = [", key);
          for (int i = 0; i < p.n; ++i)
            toml.printf("%s%.17g", i ? ", " : "", (*v)[static_cast<size_t>(i)]);
          toml.printf("]\n");
        }
      }
      toml.commit();
    }
    if (!no_render) {
      subgrade::render::CreepFitFigure fig;
      fig.t = d.t;
      fig.u = d.u;
      fig.u_fit = f.u_fit;
      fig.title = "Creep fit: " + std::filesystem::path(creep).filename().string();
      fig.subtitle =
          (p.n == 1 ? std::string("Burgers element") : std::to_string(p.n) + "-unit Kelvin chain") +
          (o.maxwell ? " with Maxwell dashpot" : "") +
          (history ? ", load history to " : ", load ") + subgrade::formatValue(peak) +
          " N, rms residual ";
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.3g m", f.rms_residual);
      fig.subtitle += buf;
      std::snprintf(buf, sizeof buf, "k0 = %.4g N/m", p.k0);
      fig.notes.push_back(buf);
      if (o.maxwell) {
        std::snprintf(buf, sizeof buf, "c0 = %.4g N s/m", p.c0);
        fig.notes.push_back(buf);
      }
      for (int i = 0; i < p.n; ++i) {
        std::snprintf(buf, sizeof buf, "k%d = %.4g N/m", i + 1, p.k[static_cast<size_t>(i)]);
        fig.notes.push_back(buf);
        std::snprintf(buf, sizeof buf, "c%d = %.4g N s/m", i + 1, p.c[static_cast<size_t>(i)]);
        fig.notes.push_back(buf);
      }
      subgrade::render::writePng(subgrade::render::renderCreepFit(fig).image,
                                 std::filesystem::path(out) / "fit.png");
    }
    for (const std::string& w : f.warnings)
      std::fprintf(stderr, "fit-foundation: warning: %s\n", w.c_str());
    std::printf("%s", "fit-foundation: ");
    std::printf("k0 = %.6g N/m, c0 = %.6g N s/m", p.k0, p.c0);
    for (int i = 0; i < p.n; ++i)
      std::printf(", k%d = %.6g N/m, c%d = %.6g N s/m", i + 1, p.k[static_cast<size_t>(i)], i + 1,
                  p.c[static_cast<size_t>(i)]);
    std::printf("; rms residual %.4g m; outputs in %s\n", f.rms_residual, out.c_str());
    return subgrade::apps::kExitSuccess;
  });
}
