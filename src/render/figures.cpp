#include "render/figures.hpp"

#include "core/error.hpp"

namespace subgrade::render {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- file-level API

namespace {

void ensureDir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw IoError("cannot create the output folder " + dir.string());
}

}  // namespace

fs::path renderSoftContactFigure(const fs::path& csv, const fs::path& out_dir) {
  const SoftContactSeries s = readSoftContactCsv(csv);  // throws before anything is written
  const Image img = renderSoftContact(s);
  ensureDir(out_dir);
  const fs::path out = out_dir / "fig5_soft_contact.png";
  writePng(img, out);
  return out;
}

std::vector<fs::path> renderPlateLoadFigures(const fs::path& results_dir, const fs::path& out_dir) {
  const auto all = readPlateLoadResults(results_dir);  // throws before anything is written
  const ColorScale u_scale = displacementScaleMm(all);
  const ColorScale f_scale = tileForceScale(all);
  const SectionRange range = sectionRange(all);
  std::vector<std::pair<fs::path, Image>> images;
  for (const auto& sc : all) {
    const bool fixed = sc.scene.scenario == "fixed";
    const std::string tag = fixed ? "a_fixed" : "b_viscoelastic";
    const std::string what =
        fixed ? "bottom elements fixed" : "bottom elements on the viscoelastic boundary condition";
    images.emplace_back(
        out_dir / ("fig6" + tag + ".png"),
        renderSection(sc, u_scale, range,
                      std::string(fixed ? "(a) " : "(b) ") + "Displacement of particles, " + what)
            .image);
    images.emplace_back(out_dir / ("fig7" + tag + ".png"),
                        renderTileForces(sc, f_scale,
                                         std::string(fixed ? "(a) " : "(b) ") +
                                             "Reaction forces on bottom elements, " +
                                             (fixed ? "fixed" : "viscoelastic"))
                            .image);
  }
  images.emplace_back(out_dir / "overview.png", renderOverview(all.front()));
  bool any_din = false;
  for (const auto& sc : all)
    any_din = any_din || (sc.has_load_settlement && !sc.load_settlement.readings.empty());
  if (any_din)
    images.emplace_back(out_dir / "fig8_load_settlement.png", renderLoadSettlement(all).image);
  const auto cycles = readCycleResults(results_dir);
  if (!loopCycles(cycles).empty()) {
    images.emplace_back(out_dir / "cyclic_permanent.png", renderCyclePermanent(cycles).image);
    images.emplace_back(out_dir / "cyclic_loops.png", renderCycleLoops(cycles).image);
    images.emplace_back(out_dir / "cyclic_modulus.png", renderCycleModulus(cycles).image);
  }
  ensureDir(out_dir);
  std::vector<fs::path> written;
  for (const auto& [path, img] : images) {
    writePng(img, path);
    written.push_back(path);
  }
  return written;
}

}  // namespace subgrade::render
