// The rotational soft contact's figure: sphere height, tile tilt, contact force and the moments on
// the tile, DEM against the Boost.Odeint reference.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/csv_reader.hpp"
#include "render/figure_parts.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

using namespace detail;
namespace fs = std::filesystem;

namespace {

using Csv = RotationalSoftContactCsv;
enum Col : std::size_t {
  kT,
  kZ,
  kTheta,
  kForce,
  kContactMoment,
  kSupportMoment,
  kZRef,
  kThetaRef,
  kForceRef,
  kContactMomentRef,
  kSupportMomentRef
};

const Rgb kSupportRefColor{120, 190, 120};  // light green, wide solid
const Rgb kSupportDemColor{40, 110, 50};    // dark green, dashed

struct Range {
  double lo, hi;
};

Range dataRange(const std::vector<const std::vector<double>*>& ys, double scale) {
  double lo = kInf, hi = -kInf;
  for (const auto* y : ys)
    for (const double v : *y) {
      lo = std::min(lo, v * scale);
      hi = std::max(hi, v * scale);
    }
  if (!(hi > lo)) {
    lo -= 1.0;
    hi += 1.0;
  }
  const double pad = 0.06 * (hi - lo);
  return {lo - pad, hi + pad};
}

struct Pair {
  std::size_t dem, ref;
  Rgb dem_color, ref_color;
};

void drawPanel(Canvas& cv, const PixelRect& frame, const RotationalSoftContactSeries& s,
               const std::vector<Pair>& pairs, double scale, bool x_labels,
               const std::string& ylabel, const std::string& title, const PlotStyle& st) {
  std::vector<const std::vector<double>*> ys;
  for (const auto& p : pairs) {
    ys.push_back(&s.col[p.dem]);
    ys.push_back(&s.col[p.ref]);
  }
  const Range yr = dataRange(ys, scale);
  const auto& t = s.col[kT];
  const Axes ax{frame, t.front(), t.back(), yr.lo, yr.hi};
  const auto xt = niceTicks(ax.x0, ax.x1, 5);
  const auto yt = niceTicks(ax.y0, ax.y1, 5);
  drawGrid(cv, ax, xt, yt, st);
  cv.clip(ax.frame);
  for (const auto& p : pairs)
    cv.polyline(curve(ax, t, s.col[p.ref], scale, ax.x0, ax.x1), 5.0, p.ref_color);
  for (const auto& p : pairs)
    cv.polyline(curve(ax, t, s.col[p.dem], scale, ax.x0, ax.x1), 2.4, p.dem_color, {13.0, 8.0});
  cv.unclip();
  drawAxes(cv, ax, xt, yt, x_labels, "time t [s]", ylabel, st);
  cv.text(title, frame.left, frame.top - 22, st.title_font, kInk);
}

// One row of legend entries centred under the panels: (label, colour, dashed).
struct LegendEntry {
  std::string label;
  Rgb color;
  bool dashed;
};

void legendRow(Canvas& cv, double y, int width, const std::vector<LegendEntry>& entries,
               const PlotStyle& st) {
  constexpr double kLine = 75.0, kGap = 15.0, kSpace = 60.0;
  double total = 0.0;
  for (const auto& e : entries)
    total += kLine + kGap + cv.measure(e.label, st.tick_font).width + kSpace;
  total -= kSpace;
  double x = 0.5 * (width - total);
  for (const auto& e : entries) {
    if (e.dashed)
      cv.polyline({{x, y}, {x + kLine, y}}, 2.4, e.color, {13.0, 8.0});
    else
      cv.polyline({{x, y}, {x + kLine, y}}, 5.0, e.color);
    x += kLine + kGap;
    cv.text(e.label, x, y, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
    x += cv.measure(e.label, st.tick_font).width + kSpace;
  }
}

}  // namespace

RotationalSoftContactSeries readRotationalSoftContactCsv(const fs::path& csv) {
  Problems problems;
  std::vector<std::string> names(Csv::columns.begin(), Csv::columns.end());
  auto cols = io::readNumericCsv(csv, names, problems);
  RotationalSoftContactSeries s;
  if (problems.empty()) {
    for (std::size_t k = 0; k < names.size(); ++k) s.col[k] = std::move(cols[names[k]]);
    const auto& t = s.col[kT];
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (!(t[k] > t[k - 1])) {
        problems.add(csv.string() + ": column '" + names[kT] + "' must increase, but row " +
                     std::to_string(k + 1) + " has t = " + formatValue(t[k]) +
                     " after t = " + formatValue(t[k - 1]));
        break;
      }
    }
    if (t.size() < 2) problems.add(csv.string() + ": needs at least two rows to draw curves");
  }
  problems.throwIfAny();
  return s;
}

Image renderRotationalSoftContact(const RotationalSoftContactSeries& s) {
  SUBGRADE_ASSERT(s.col[kT].size() >= 2, "rotational soft-contact series needs two samples");
  const int W = 1800, H = 1210;
  Canvas cv(W, H, kSupersample);
  PlotStyle st;
  const PixelRect a{165, 90, 860, 500}, b{1040, 90, 1735, 500};
  const PixelRect c{165, 600, 860, 1010}, d{1040, 600, 1735, 1010};
  const std::vector<Pair> main{{kZ, kZRef, kDemColor, kRefColor}};
  drawPanel(cv, a, s, main, 1000.0, false, "height z [mm]", "(a) sphere centre height", st);
  drawPanel(cv, b, s, {{kTheta, kThetaRef, kDemColor, kRefColor}}, 1000.0, false,
            "tilt theta [mrad]", "(b) tile tilt about x", st);
  drawPanel(cv, c, s, {{kForce, kForceRef, kDemColor, kRefColor}}, 1.0, true, "normal force [N]",
            "(c) contact force", st);
  drawPanel(cv, d, s,
            {{kContactMoment, kContactMomentRef, kDemColor, kRefColor},
             {kSupportMoment, kSupportMomentRef, kSupportDemColor, kSupportRefColor}},
            1.0, true, "moment [N m]", "(d) moments on the tile", st);
  legendRow(cv, 1165.0, W,
            {{"reference (ODE, Boost.Odeint)", kRefColor, false},
             {"DEM simulation", kDemColor, true},
             {"(d) support moment: reference", kSupportRefColor, false},
             {"DEM", kSupportDemColor, true}},
            st);
  return cv.finish();
}

fs::path renderRotationalSoftContactFigure(const fs::path& csv, const fs::path& out_dir) {
  const RotationalSoftContactSeries s = readRotationalSoftContactCsv(csv);  // throws first
  const Image img = renderRotationalSoftContact(s);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw IoError("cannot create the output folder " + out_dir.string());
  const fs::path out = out_dir / "fig_rotational_soft_contact.png";
  writePng(img, out);
  return out;
}

}  // namespace subgrade::render
