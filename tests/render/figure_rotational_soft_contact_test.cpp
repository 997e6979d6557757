// The rotational soft contact's figure: drawn from a synthetic CSV, bad CSVs refused with nothing
// written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "render/figures.hpp"

using namespace subgrade;
using namespace subgrade::render;
namespace fs = std::filesystem;

namespace {

fs::path freshDir() {
  const fs::path p =
      fs::temp_directory_path() / ("subgrade_render_rotsoft_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
}

std::string header() {
  std::string h;
  for (const auto c : RotationalSoftContactCsv::columns)
    h += (h.empty() ? "" : ",") + std::string(c);
  return h + "\n";
}

}  // namespace

TEST(RotationalSoftContactFigure, RendersTheFigureAndRejectsBadCsv) {
  const fs::path dir = freshDir();
  // A fall, a half sine of force with its moments and tilt: enough for the layout.
  std::string csv = header();
  for (int k = 0; k <= 500; ++k) {
    const double t = 0.001 * k;
    const double f = (t > 0.1 && t < 0.2) ? 200.0 * std::sin((t - 0.1) / 0.1 * 3.14159265) : 0.0;
    const double z = 0.15 - 5.0 * t * t, th = -f / 5000.0, m = -0.1 * f;
    std::string row = std::to_string(t);
    for (int rep = 0; rep < 2; ++rep)
      row += "," + std::to_string(z) + "," + std::to_string(th) + "," + std::to_string(f) + "," +
             std::to_string(m) + "," + std::to_string(-m);
    csv += row + "\n";
  }
  writeFile(dir / RotationalSoftContactCsv::file, csv);
  const auto s = readRotationalSoftContactCsv(dir / RotationalSoftContactCsv::file);
  ASSERT_EQ(s.col[0].size(), 501u);
  const Image img = renderRotationalSoftContact(s);
  EXPECT_EQ(img.width(), 1800);
  EXPECT_EQ(img.height(), 1210);
  EXPECT_TRUE(img.hasPixelOtherThan({255, 255, 255}));
  const fs::path png =
      renderRotationalSoftContactFigure(dir / RotationalSoftContactCsv::file, dir / "out");
  EXPECT_EQ(png, dir / "out" / "fig_rotational_soft_contact.png");
  EXPECT_TRUE(fs::is_regular_file(png));

  // A missing column, then time going backwards: InputError naming the file, nothing written.
  const fs::path out2 = dir / "out2";
  writeFile(dir / "bad.csv", "t_s,z_sphere_m\n0,0\n0.1,0\n");
  try {
    renderRotationalSoftContactFigure(dir / "bad.csv", out2);
    ADD_FAILURE() << "a CSV without the columns was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("theta_tile_rad"), std::string::npos) << e.what();
  }
  std::string backwards = header();
  for (const char* t : {"0.1", "0"}) {
    backwards += t;
    for (int k = 1; k < 11; ++k) backwards += ",0";
    backwards += "\n";
  }
  writeFile(dir / "bad.csv", backwards);
  try {
    renderRotationalSoftContactFigure(dir / "bad.csv", out2);
    ADD_FAILURE() << "a CSV with decreasing time was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must increase"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out2));
  fs::remove_all(dir);
}
