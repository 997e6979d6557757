// render-figures: the paper's Figs. 5-7 and an overview from saved result files (no simulation).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "render/figures.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Render the paper's figures off-screen (OSMesa) from result files into PNGs."};
  std::string soft_contact;
  std::string plate_load;
  std::string out;
  app.add_option("--soft-contact", soft_contact, "soft-contact CSV (t,x_dem,y_dem,R_dem,x_ref,y_ref,R_ref): Fig. 5");
  app.add_option("--plate-load", plate_load, "plate-load results folder holding fixed/ and/or viscoelastic/: Figs. 6, 7, overview");
  app.add_option("--out", out, "output folder for the PNGs")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "render-figures: %s\n", e.what());
    return 2;
  }
  if (soft_contact.empty() && plate_load.empty()) {
    std::fprintf(stderr, "render-figures: nothing to render: give --soft-contact CSV and/or --plate-load DIR\n");
    return 2;
  }
  // Read and check every input before the first PNG is written; report the problems of all of them.
  std::vector<std::string> problems;
  const auto check = [&](auto&& read) {
    try {
      read();
    } catch (const subgrade::InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  };
  if (!soft_contact.empty()) check([&] { (void)subgrade::render::readSoftContactCsv(soft_contact); });
  if (!plate_load.empty()) check([&] { (void)subgrade::render::readPlateLoadResults(plate_load); });
  if (!problems.empty()) {
    for (const auto& p : problems) std::fprintf(stderr, "render-figures: %s\n", p.c_str());
    return 2;
  }
  try {
    if (!soft_contact.empty()) {
      const auto p = subgrade::render::renderSoftContactFigure(soft_contact, out);
      std::printf("wrote %s\n", p.string().c_str());
    }
    if (!plate_load.empty()) {
      for (const auto& p : subgrade::render::renderPlateLoadFigures(plate_load, out)) {
        std::printf("wrote %s\n", p.string().c_str());
      }
    }
  } catch (const subgrade::InputError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "render-figures: %s\n", p.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render-figures: %s\n", e.what());
    return 2;
  }
  return 0;
}
