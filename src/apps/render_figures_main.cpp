// render-figures: the paper's Figs. 5-8, an overview and the sweep figures from saved result files
// (no simulation).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/exit_codes.hpp"
#include "apps/guarded_main.hpp"
#include "core/error.hpp"
#include "render/figure_sweep.hpp"
#include "render/figures.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Render the paper's figures and a sweep's ensemble figures off-screen (OSMesa) from result "
      "files into PNGs."};
  std::string soft_contact;
  std::string plate_load;
  std::string sweep;
  std::string out;
  app.add_option("--soft-contact", soft_contact,
                 "soft-contact CSV (t,x_dem,y_dem,R_dem,x_ref,y_ref,R_ref): Fig. 5");
  app.add_option(
      "--plate-load", plate_load,
      "plate-load results folder holding fixed/ and/or viscoelastic/: Figs. 6, 7, overview");
  app.add_option("--sweep", sweep,
                 "sweep folder with sweep.csv (plate-load collect): ensemble_load_settlement.png "
                 "and sweep.png, written into that folder");
  app.add_option("--out", out,
                 "output folder for the PNGs of --soft-contact and --plate-load (required with "
                 "them; --sweep writes into its own folder)");
  app.footer(subgrade::apps::exitStatusHelp(false));
  if (const auto status = subgrade::apps::parseCommandLine(app, argc, argv, "render-figures"))
    return *status;
  return subgrade::apps::guardedMain("render-figures", [&] {
    if (soft_contact.empty() && plate_load.empty() && sweep.empty())
      throw subgrade::InputError(
          {"nothing to render: give --soft-contact CSV, --plate-load DIR and/or --sweep DIR"});
    if ((!soft_contact.empty() || !plate_load.empty()) && out.empty())
      throw subgrade::InputError({"--out is required"});
    // Read and check every input before the first PNG is written; report the problems of all of
    // them.
    std::vector<std::string> problems;
    const auto check = [&](auto&& read) {
      try {
        read();
      } catch (const subgrade::InputError& e) {
        problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      }
    };
    if (!soft_contact.empty())
      check([&] { (void)subgrade::render::readSoftContactCsv(soft_contact); });
    if (!plate_load.empty())
      check([&] { (void)subgrade::render::readPlateLoadResults(plate_load); });
    if (!sweep.empty()) check([&] { (void)subgrade::render::readSweepFigureInputs(sweep); });
    if (!problems.empty()) throw subgrade::InputError(problems);
    if (!soft_contact.empty()) {
      const auto p = subgrade::render::renderSoftContactFigure(soft_contact, out);
      std::printf("wrote %s\n", p.string().c_str());
    }
    if (!plate_load.empty()) {
      for (const auto& p : subgrade::render::renderPlateLoadFigures(plate_load, out)) {
        std::printf("wrote %s\n", p.string().c_str());
      }
    }
    if (!sweep.empty()) {
      subgrade::render::drawSweepFigures(sweep);
      for (const char* f : {"ensemble_load_settlement.png", "sweep.png"})
        std::printf("wrote %s\n", (std::filesystem::path(sweep) / f).string().c_str());
    }
    return subgrade::apps::kExitSuccess;
  });
}
