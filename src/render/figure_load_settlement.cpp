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

// ---------------------------------------------------------------- Fig. 8

Rgb loadSettlementColor(const std::string& scenario) {
  return scenario == "fixed" ? kDemColor : kRefColor;
}

RenderedFigure renderLoadSettlement(const std::vector<PlateLoadScenario>& all) {
  std::vector<const PlateLoadScenario*> din;
  for (const auto& sc : all)
    if (sc.has_load_settlement && !sc.load_settlement.readings.empty()) din.push_back(&sc);
  SUBGRADE_ASSERT(!din.empty(), "Fig. 8 needs a scenario with load-settlement readings");
  PlotStyle st;
  const int W = 1700, H = 1150;
  Canvas cv(W, H, kSupersample);
  const PixelRect frame{170, 130, 1150, 1000};
  double sig_hi = 0.0, s_lo = 0.0, s_hi = 0.0;  // [kPa], [mm]
  for (const auto* sc : din)
    for (const auto& q : sc->load_settlement.readings) {
      sig_hi = std::max(sig_hi, q.sigma / 1e3);
      s_lo = std::min(s_lo, q.settlement * 1e3);
      s_hi = std::max(s_hi, q.settlement * 1e3);
    }
  if (!(sig_hi > 0.0)) sig_hi = 1.0;
  if (!(s_hi > s_lo)) s_hi = s_lo + 1.0;
  const double pad = 0.06 * (s_hi - s_lo);
  // Settlement grows downward: the bottom edge is the largest settlement.
  const Axes ax{frame, 0.0, 1.06 * sig_hi, s_hi + pad, s_lo - pad};
  const auto xt = niceTicks(ax.x0, ax.x1, 8);
  const auto yt = niceTicks(ax.y1, ax.y0, 7);
  drawGrid(cv, ax, xt, yt, st);

  const auto parabola = [&](const BranchFitRecord& f, double from_pa) {
    std::vector<Point> pts;
    for (int k = 0; k <= 80; ++k) {
      const double x = from_pa + (f.sigma_max - from_pa) * k / 80.0;
      pts.push_back({ax.px(x / 1e3), ax.py((f.a0 + f.a1 * x + f.a2 * x * x) * 1e3)});
    }
    return pts;
  };
  cv.clip(frame);
  for (const auto* sc : din) {
    const auto& ls = sc->load_settlement;
    const Rgb c = loadSettlementColor(sc->scene.scenario);
    std::vector<Point> path;
    for (const auto& q : ls.readings)
      path.push_back({ax.px(q.sigma / 1e3), ax.py(q.settlement * 1e3)});
    cv.polyline(path, 1.6, c);
    if (ls.complete) {
      double start = ls.readings.front().sigma;  // both branches start at the preload
      cv.polyline(parabola(ls.first, start), 3.2, c, {14.0, 8.0});
      cv.polyline(parabola(ls.reload, start), 3.2, c, {14.0, 8.0});
    }
  }
  // Markers last, so the readings stay visible over the lines.
  for (const auto* sc : din) {
    const Rgb c = loadSettlementColor(sc->scene.scenario);
    for (const auto& q : sc->load_settlement.readings) {
      const Point p{ax.px(q.sigma / 1e3), ax.py(q.settlement * 1e3)};
      if (q.branch == 0) {
        cv.fillRect({p.x - 7, p.y - 7, p.x + 7, p.y + 7}, c);
      } else {
        cv.fillConvex({{p.x, p.y - 10}, {p.x + 10, p.y}, {p.x, p.y + 10}, {p.x - 10, p.y}}, c);
        cv.fillConvex({{p.x, p.y - 5}, {p.x + 5, p.y}, {p.x, p.y + 5}, {p.x - 5, p.y}},
                      {255, 255, 255});
      }
    }
  }
  cv.unclip();
  drawAxes(cv, ax, xt, yt, true, "nominal stress under the plate \u03c3_{0} [kPa]",
           "settlement s [mm]", st);

  const double plate_mm = 2.0 * din.front()->scene.plate_radius * 1000.0;
  cv.text("Load-settlement curves, static plate load test (DIN 18134 protocol, plate " +
              fmt("%.0f", plate_mm) + " mm)",
          frame.left, 60, st.title_font, kInk);
  cv.text(
      "readings at the ends of the holds: \u25a0 loading, \u25c7 unloading; dashed: fitted "
      "parabolas "
      "s = a_{0} + a_{1}\u03c3 + a_{2}\u03c3^{2}",
      frame.left, 100, st.tick_font - 4, {80, 80, 80});
  // The moduli, one block per scenario, beside the plot.
  double y = frame.top + 20;
  const double lx = frame.right + 40;
  for (const auto* sc : din) {
    const auto& ls = sc->load_settlement;
    const Rgb c = loadSettlementColor(sc->scene.scenario);
    cv.fillRect({lx, y - 8, lx + 44, y + 8}, c);
    cv.text(sc->scene.scenario, lx + 58, y, st.label_font, kInk, HAlign::Left, VAlign::Middle);
    y += 50;
    if (ls.complete) {
      const auto value = [](const char* f, double v) {
        return std::isfinite(v) ? fmt(f, v) : std::string("n/a");
      };
      cv.text("E_{v1} = " + value("%.4g", ls.first.Ev / 1e6) + " MN/m^{2}", lx, y, st.tick_font,
              kInk, HAlign::Left, VAlign::Middle);
      y += 40;
      cv.text("E_{v2} = " + value("%.4g", ls.reload.Ev / 1e6) + " MN/m^{2}", lx, y, st.tick_font,
              kInk, HAlign::Left, VAlign::Middle);
      y += 40;
      cv.text("E_{v2}/E_{v1} = " + value("%.3g", ls.ratio), lx, y, st.tick_font, kInk, HAlign::Left,
              VAlign::Middle);
      y += 40;
    } else {
      cv.text("incomplete: no E_{v}", lx, y, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
      y += 40;
    }
    if (ls.failed) {
      cv.text("failed before \u03c3_{max}", lx, y, st.tick_font, {170, 30, 30}, HAlign::Left,
              VAlign::Middle);
      y += 40;
    }
    y += 40;
  }
  RenderedFigure out{cv.finish(), frame, {}};
  out.x_left = ax.x0;
  out.x_right = ax.x1;
  out.y_bottom = ax.y0;
  out.y_top = ax.y1;
  return out;
}

}  // namespace subgrade::render
