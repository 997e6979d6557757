#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "core/types.hpp"
#include "render/figure_parts.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

using namespace detail;

namespace {

struct Range {
  double lo, hi;
};

Range dataRange(const std::vector<double>& t, const std::vector<const std::vector<double>*>& ys,
                double t0, double t1, double scale) {
  double lo = kInf, hi = -kInf;
  for (const auto* y : ys) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < t0 || t[k] > t1) continue;
      lo = std::min(lo, (*y)[k] * scale);
      hi = std::max(hi, (*y)[k] * scale);
    }
  }
  if (!(hi > lo)) {
    lo -= 1.0;
    hi += 1.0;
  }
  const double pad = 0.06 * (hi - lo);
  return {lo - pad, hi + pad};
}

// First contact: from the first sample with R > 0 to the first later sample where both R are zero
// again.
Range firstImpactWindow(const SoftContactSeries& s) {
  double rmax = 0.0;
  for (std::size_t k = 0; k < s.t.size(); ++k) rmax = std::max({rmax, s.r_dem[k], s.r_ref[k]});
  const double eps = 1e-6 * rmax;
  std::size_t k0 = s.t.size();
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    if (std::max(s.r_dem[k], s.r_ref[k]) > eps) {
      k0 = k;
      break;
    }
  }
  if (rmax <= 0.0 || k0 == s.t.size())
    return {0.42, 0.52};  // the paper's first impact (no contact in the data)
  std::size_t k1 = s.t.size() - 1;
  for (std::size_t k = k0; k < s.t.size(); ++k) {
    if (std::max(s.r_dem[k], s.r_ref[k]) <= eps) {
      k1 = k;
      break;
    }
  }
  const double t0 = s.t[k0 > 0 ? k0 - 1 : 0], t1 = s.t[k1];
  const double pad = 0.15 * std::max(t1 - t0, 1e-3);
  return {std::max(s.t.front(), t0 - pad), std::min(s.t.back(), t1 + pad)};
}

void drawSeriesPanel(Canvas& cv, const Axes& ax, const SoftContactSeries& s,
                     const std::vector<double>& dem, const std::vector<double>& ref, double scale,
                     bool x_labels, const std::string& ylabel, const Range* mark,
                     const PlotStyle& st) {
  const auto xt = niceTicks(ax.x0, ax.x1, ax.frame.width() > 600 ? 6 : 4);
  const auto yt = niceTicks(ax.y0, ax.y1, 5);
  drawGrid(cv, ax, xt, yt, st);
  if (mark != nullptr) {
    cv.fillRect({ax.px(mark->lo), ax.frame.top, ax.px(mark->hi), ax.frame.bottom}, kShade, 0.16);
  }
  cv.clip(ax.frame);
  cv.polyline(curve(ax, s.t, ref, scale, ax.x0, ax.x1), 5.0, kRefColor);
  cv.polyline(curve(ax, s.t, dem, scale, ax.x0, ax.x1), 2.4, kDemColor, {13.0, 8.0});
  cv.unclip();
  drawAxes(cv, ax, xt, yt, x_labels, "time t [s]", ylabel, st);
}

}  // namespace

Image renderSoftContact(const SoftContactSeries& s) {
  SUBGRADE_ASSERT(s.t.size() >= 2, "soft-contact series needs two samples");
  const int W = 1800, H = 1150;
  Canvas cv(W, H, kSupersample);
  PlotStyle st;
  const Range zoom = firstImpactWindow(s);
  const double t0 = s.t.front(), t1 = s.t.back();
  const double mm = 1000.0;

  const PixelRect main_top{165, 90, 1130, 500}, main_bot{165, 600, 1130, 1010};
  const PixelRect zoom_top{1330, 90, 1750, 500}, zoom_bot{1330, 600, 1750, 1010};
  const Range xr = dataRange(s.t, {&s.x_dem, &s.x_ref}, t0, t1, mm);
  const Range rr = dataRange(s.t, {&s.r_dem, &s.r_ref}, t0, t1, 1.0);
  const Range xz = dataRange(s.t, {&s.x_dem, &s.x_ref}, zoom.lo, zoom.hi, mm);
  const Range rz = dataRange(s.t, {&s.r_dem, &s.r_ref}, zoom.lo, zoom.hi, 1.0);

  const Axes a{main_top, t0, t1, xr.lo, xr.hi}, b{main_bot, t0, t1, rr.lo, rr.hi};
  const Axes az{zoom_top, zoom.lo, zoom.hi, xz.lo, xz.hi},
      bz{zoom_bot, zoom.lo, zoom.hi, rz.lo, rz.hi};
  drawSeriesPanel(cv, a, s, s.x_dem, s.x_ref, mm, false, "position x of m_{I} [mm]", &zoom, st);
  drawSeriesPanel(cv, b, s, s.r_dem, s.r_ref, 1.0, true, "contact force R [N]", &zoom, st);
  drawSeriesPanel(cv, az, s, s.x_dem, s.x_ref, mm, false, "x [mm]", nullptr, st);
  drawSeriesPanel(cv, bz, s, s.r_dem, s.r_ref, 1.0, true, "R [N]", nullptr, st);

  cv.text("(a) position of mass m_{I} (positive down)", main_top.left, main_top.top - 22,
          st.title_font, kInk);
  cv.text("(b) contact force R", main_bot.left, main_bot.top - 22, st.title_font, kInk);
  cv.text("(c) zoom: first impact", zoom_top.left, zoom_top.top - 22, st.title_font, kInk);
  cv.text("(d) zoom: first impact", zoom_bot.left, zoom_bot.top - 22, st.title_font, kInk);

  // Legend in the lower right of (a), where x(t) has settled near zero and the area is free.
  const std::string ref_label = "reference (analytic formulation, ODE)",
                    dem_label = "DEM simulation";
  const int text_w = std::max(cv.measure(ref_label, st.tick_font).width,
                              cv.measure(dem_label, st.tick_font).width);
  const PixelRect lg{main_top.right - 22 - 135 - text_w, main_top.bottom - 130, main_top.right - 22,
                     main_top.bottom - 22};
  cv.fillRect(lg, {255, 255, 255}, 0.92);
  cv.strokeRect(lg, 1.5, {150, 150, 150});
  const double ly0 = lg.top + 34, ly1 = lg.top + 76;
  cv.polyline({{lg.left + 20, ly0}, {lg.left + 95, ly0}}, 5.0, kRefColor);
  cv.polyline({{lg.left + 20, ly1}, {lg.left + 95, ly1}}, 2.4, kDemColor, {13.0, 8.0});
  cv.text(ref_label, lg.left + 110, ly0, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
  cv.text(dem_label, lg.left + 110, ly1, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
  return cv.finish();
}
}  // namespace subgrade::render
