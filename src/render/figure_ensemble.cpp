// The load-settlement ensembles of a sweep: mean, +-1 sd band, min and max over the seeds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "render/figure_parts.hpp"
#include "render/figure_sweep.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

using namespace detail;

namespace {

// Opacity of the +-1 sd band: light enough that the other scenario's band shows through it.
constexpr double kBandAlpha = 0.25;

// The data area and the top of the legend inside one panel's cell.
struct PanelLayout {
  PixelRect frame;
  double legend_top = 0.0;
};

PanelLayout layoutCell(const PixelRect& cell) {
  PanelLayout l;
  l.frame = {cell.left + 160, cell.top + 80, cell.right - 50, cell.bottom - 300};
  l.legend_top = l.frame.bottom + 125;
  return l;
}

std::string spreadText(const SpreadStats& st, double scale, const char* unit) {
  if (st.n == 0) return "n/a";
  const double m = st.mean * scale, sd = st.sd * scale;
  // Mean and sd with the same decimals: two significant digits of the sd.
  const int decimals =
      sd > 0.0 ? std::clamp(1 - static_cast<int>(std::floor(std::log10(sd))), 0, 6) : 2;
  const auto fixed = [&](double v) {
    char f[16];
    std::snprintf(f, sizeof f, "%%.%df", decimals);
    return fmt(f, v);
  };
  std::string s = st.n > 1 ? fixed(m) : fmt("%.3g", m);
  if (st.n > 1) {
    s += " \u00b1 " + fixed(sd);
    s += std::string(" ") + unit;
    if (st.mean != 0.0) s += " (CV " + fmt("%.1f", 100.0 * st.sd / std::abs(st.mean)) + " %)";
  } else {
    s += std::string(" ") + unit + " (one run)";
  }
  return s;
}

// The data range shared by all panels, so that ensembles compare at a glance: load [kN] on x,
// settlement [mm] growing downward (as in Fig. 8 and the standard's report) on y.
Axes sharedAxes(const std::vector<EnsemblePanel>& panels) {
  double f_hi = 0.0, s_lo = 0.0, s_hi = 0.0;  // [kN], [mm]
  for (const auto& panel : panels) {
    for (const auto& b : panel.bands) {
      for (std::size_t j = 0; j < b.F.size(); ++j) {
        const auto& q = b.s[j];
        if (q.n == 0) continue;
        f_hi = std::max(f_hi, b.F[j] / 1e3);
        s_lo = std::min({s_lo, (q.mean - q.sd) * 1e3, q.min * 1e3});
        s_hi = std::max({s_hi, (q.mean + q.sd) * 1e3, q.max * 1e3});
      }
    }
  }
  if (!(f_hi > 0.0)) f_hi = 1.0;
  if (!(s_hi > s_lo)) s_hi = s_lo + 1.0;
  const double pad = 0.06 * (s_hi - s_lo);
  return {{}, 0.0, 1.06 * f_hi, s_hi + pad, s_lo - pad};
}

void drawPanel(Canvas& cv, const PixelRect& cell, const EnsemblePanel& panel, const Axes& range,
               const PlotStyle& st, std::vector<Axes>& axes_out) {
  const PanelLayout lay = layoutCell(cell);
  Axes ax = range;
  ax.frame = lay.frame;
  axes_out.push_back(ax);
  const auto xt = niceTicks(ax.x0, ax.x1, 8);
  const auto yt = niceTicks(ax.y1, ax.y0, 7);
  drawGrid(cv, ax, xt, yt, st);

  cv.clip(lay.frame);
  for (const auto& b : panel.bands) {
    if (b.runs < 2) continue;
    const Rgb c = loadSettlementColor(b.scenario);
    // Trapezoids between neighbouring loads: each convex, sharing exact edges (no double blend).
    for (std::size_t j = 0; j + 1 < b.F.size(); ++j) {
      const auto &q0 = b.s[j], &q1 = b.s[j + 1];
      if (q0.n == 0 || q1.n == 0) continue;
      const double x0 = ax.px(b.F[j] / 1e3), x1 = ax.px(b.F[j + 1] / 1e3);
      cv.fillConvex({{x0, ax.py((q0.mean - q0.sd) * 1e3)},
                     {x1, ax.py((q1.mean - q1.sd) * 1e3)},
                     {x1, ax.py((q1.mean + q1.sd) * 1e3)},
                     {x0, ax.py((q0.mean + q0.sd) * 1e3)}},
                    c, kBandAlpha);
    }
  }
  const auto line = [&](const EnsembleBand& b, auto&& value) {
    std::vector<Point> pts;
    for (std::size_t j = 0; j < b.F.size(); ++j)
      if (b.s[j].n > 0) pts.push_back({ax.px(b.F[j] / 1e3), ax.py(value(b.s[j]) * 1e3)});
    return pts;
  };
  for (const auto& b : panel.bands) {
    if (b.runs < 2) continue;
    const Rgb c = loadSettlementColor(b.scenario);
    cv.polyline(line(b, [](const SpreadStats& q) { return q.min; }), 1.4, c);
    cv.polyline(line(b, [](const SpreadStats& q) { return q.max; }), 1.4, c);
  }
  // The means last, over both bands.
  for (const auto& b : panel.bands)
    cv.polyline(line(b, [](const SpreadStats& q) { return q.mean; }), 3.6,
                loadSettlementColor(b.scenario));
  cv.unclip();
  drawAxes(cv, ax, xt, yt, true, "plate load F [kN]", "plate settlement s [mm]", st);
  // A long title (several keys, ten seeds) goes on two lines at its "; " and, if still too wide,
  // in a smaller font: it must not run into the next panel.
  std::string l1 = panel.title, l2;
  const int room = static_cast<int>(cell.right - lay.frame.left) - 20;
  int size = st.label_font;
  if (cv.measure(l1, size).width > room) {
    const auto k = l1.find("; ");
    if (k != std::string::npos) {
      l2 = l1.substr(k + 2);
      l1.resize(k);
    }
  }
  const auto widest = [&](int px) {
    return std::max(cv.measure(l1, px).width, l2.empty() ? 0 : cv.measure(l2, px).width);
  };
  while (size > 14 && widest(size) > room) size -= 2;
  if (l2.empty()) {
    cv.text(l1, lay.frame.left, cell.top + 45, size, kInk);
  } else {
    cv.text(l1, lay.frame.left, cell.top + 45 - 0.6 * size, size, kInk);
    cv.text(l2, lay.frame.left, cell.top + 45 + 0.6 * size, size, kInk);
  }

  double y = lay.legend_top;
  const double lx = lay.frame.left;
  for (const auto& b : panel.bands) {
    const Rgb c = loadSettlementColor(b.scenario);
    cv.fillRect({lx, y - 12, lx + 50, y + 12}, ensembleBandColor(b.scenario));
    cv.fillRect({lx, y - 2, lx + 50, y + 2}, c);
    const std::string what = b.runs > 1
                                 ? b.scenario + ": mean \u00b1 sd over " + std::to_string(b.runs) +
                                       " seeds (shaded), min and max (thin)"
                                 : b.scenario + ": one run";
    cv.text(what, lx + 64, y, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
    y += 38;
    const double f_max = b.F.empty() ? 0.0 : b.F.back();
    cv.text("settlement at F_{max} = " + fmt("%.3g", f_max / 1e3) +
                " kN: " + spreadText(b.at_F_max, 1e3, "mm"),
            lx + 64, y, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
    y += 50;
  }
}

}  // namespace

Rgb ensembleBandColor(const std::string& scenario) {
  const Rgb c = loadSettlementColor(scenario);
  // GL blends with the alpha byte, not with kBandAlpha itself.
  const double a = std::round(kBandAlpha * 255.0) / 255.0;
  const auto mix = [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - a) + v * a));
  };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

PanelFigure renderEnsembleLoadSettlement(const std::vector<EnsemblePanel>& panels,
                                         const std::string& subtitle) {
  SUBGRADE_ASSERT(!panels.empty() && panels.size() <= 4, "the ensemble figure has 1 to 4 panels");
  PlotStyle st;
  const bool one = panels.size() == 1;
  const int W = one ? 1700 : 2400, H = one ? 1250 : (panels.size() > 2 ? 2000 : 1055);
  Canvas cv(W, H, kSupersample);
  const double header = 110;
  PanelFigure out;
  const Axes range = sharedAxes(panels);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double cw = one ? W : W / 2.0, ch = one ? H - header : 945.0;
    const double cx = static_cast<double>(k % 2) * cw,
                 cy = header + static_cast<double>(k / 2) * ch;
    drawPanel(cv, {cx, cy, cx + cw, cy + ch}, panels[k], range, st, out.axes);
  }
  cv.text(
      "Plate load test: load-settlement curves during the ramp, ensembles over the particle "
      "seeds",
      160, 50, st.title_font, kInk);
  cv.text(subtitle, 160, 90, st.tick_font - 4, {80, 80, 80});
  out.image = cv.finish();
  return out;
}

}  // namespace subgrade::render
