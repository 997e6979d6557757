// The cyclic protocol's figures: permanent settlement and resilient modulus against the cycle
// count (log axis), and the load-settlement loops of selected cycles.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "render/figure_parts.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

using namespace detail;

namespace {

constexpr int kW = 1700, kH = 1100;
const PixelRect kFrame{170, 130, 1250, 960};

std::size_t maxCycles(const std::vector<CyclesScenario>& all) {
  std::size_t n = 0;
  for (const auto& sc : all) n = std::max(n, sc.cycle.size());
  return n;
}

// A value against log10 N for every scenario, markers at each cycle; legend on the right.
RenderedFigure perCycle(const std::vector<CyclesScenario>& all, const std::string& title,
                        const std::string& subtitle, const std::string& ylabel,
                        std::vector<double> CyclesScenario::*field, double scale, bool down) {
  const std::size_t n = maxCycles(all);
  SUBGRADE_ASSERT(n > 0, "the cyclic figures need a scenario with a cycle");
  PlotStyle st;
  Canvas cv(kW, kH, kSupersample);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& sc : all)
    for (const double v : sc.*field)
      if (std::isfinite(v)) lo = std::min(lo, v * scale), hi = std::max(hi, v * scale);
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  lo = std::min(lo, 0.0);
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.06 * (hi - lo);
  const double decades = std::max(1.0, std::ceil(std::log10(static_cast<double>(n)) - 1e-9));
  // Settlement grows downward, as in Fig. 8; the modulus upward.
  const Axes ax = down ? Axes{kFrame, -0.05, decades + 0.05, hi + pad, lo}
                       : Axes{kFrame, -0.05, decades + 0.05, lo, hi + pad};
  std::vector<double> xt;
  for (int d = 0; d <= static_cast<int>(decades); ++d) xt.push_back(d);
  const auto yt = down ? niceTicks(ax.y1, ax.y0, 7) : niceTicks(ax.y0, ax.y1, 7);
  drawGrid(cv, ax, {}, yt, st);
  // Minor grid lines at 2..9 of each decade.
  for (int d = 0; d < static_cast<int>(decades); ++d)
    for (int m = 1; m <= 9; ++m) {
      const double x = ax.px(d + std::log10(static_cast<double>(m)));
      cv.polyline({{x, kFrame.top}, {x, kFrame.bottom}}, m == 1 ? 1.6 : 1.0, st.grid);
    }
  cv.clip(kFrame);
  for (const auto& sc : all) {
    const Rgb c = loadSettlementColor(sc.scenario);
    std::vector<Point> pts;
    const auto& v = sc.*field;
    for (std::size_t k = 0; k < v.size(); ++k)
      if (std::isfinite(v[k]) && sc.cycle[k] >= 1)
        pts.push_back({ax.px(std::log10(sc.cycle[k])), ax.py(v[k] * scale)});
    cv.polyline(pts, 3.0, c);
    for (const auto& p : pts) cv.fillRect({p.x - 5, p.y - 5, p.x + 5, p.y + 5}, c);
  }
  cv.unclip();
  drawAxes(cv, ax, {}, yt, false, "", ylabel, st);
  for (const double d : xt)
    cv.text(fmt("%.0f", std::pow(10.0, d)), ax.px(d), kFrame.bottom + 40, st.tick_font, kInk,
            HAlign::Center, VAlign::Middle);
  cv.text("number of load cycles N (log scale)", 0.5 * (kFrame.left + kFrame.right),
          kFrame.bottom + 95, st.label_font, kInk, HAlign::Center, VAlign::Middle);
  cv.text(title, kFrame.left, 60, st.title_font, kInk);
  cv.text(subtitle, kFrame.left, 100, st.tick_font - 4, {80, 80, 80});
  double y = kFrame.top + 20;
  for (const auto& sc : all) {
    const Rgb c = loadSettlementColor(sc.scenario);
    cv.fillRect({kFrame.right + 40, y - 8, kFrame.right + 84, y + 8}, c);
    cv.text(sc.scenario, kFrame.right + 98, y, st.label_font, kInk, HAlign::Left, VAlign::Middle);
    y += 40;
    const auto& v = sc.*field;
    if (!v.empty())
      cv.text("N = " + fmt("%.0f", sc.cycle.back()) + ": " + fmt("%.4g", v.back() * scale),
              kFrame.right + 40, y, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
    y += 70;
  }
  RenderedFigure out{cv.finish(), kFrame, {}};
  out.x_left = ax.x0;
  out.x_right = ax.x1;
  out.y_bottom = ax.y0;
  out.y_top = ax.y1;
  return out;
}

}  // namespace

RenderedFigure renderCyclePermanent(const std::vector<CyclesScenario>& all) {
  return perCycle(all, "Permanent settlement under repeated plate loading",
                  "plate settlement at the end of each rest, from the end of seating",
                  "permanent settlement [mm]", &CyclesScenario::permanent, 1e3, true);
}

RenderedFigure renderCycleModulus(const std::vector<CyclesScenario>& all) {
  return perCycle(all, "Resilient modulus of the plate per cycle",
                  "M_{r} = 1.5 r \u0394\u03c3 / s_{res}, \u0394\u03c3 = peak - seating stress",
                  "resilient modulus M_{r} [MPa]", &CyclesScenario::modulus, 1e-6, false);
}

RenderedFigure renderCycleLoops(const std::vector<CyclesScenario>& all) {
  SUBGRADE_ASSERT(maxCycles(all) > 0, "the cyclic figures need a scenario with a cycle");
  const std::vector<int> pick = loopCycles(all);
  PlotStyle st;
  Canvas cv(kW, kH, kSupersample);
  // The samples of the picked cycles, from the end of the previous rest (closes the loop).
  struct Loop {
    const CyclesScenario* sc;
    int cycle;
    std::vector<double> F, s;  // [kN], [mm]
  };
  std::vector<Loop> loops;
  double f_hi = 0.0, s_lo = std::numeric_limits<double>::infinity(), s_hi = -s_lo;
  for (const auto& sc : all)
    for (const int k : pick) {
      if (k > static_cast<int>(sc.cycle.size())) continue;
      const double t0 = sc.t_start[static_cast<std::size_t>(k - 1)];
      const double t1 = sc.t_end[static_cast<std::size_t>(k - 1)];
      Loop l{&sc, k, {}, {}};
      for (std::size_t i = 0; i < sc.t.size(); ++i) {
        const bool next_inside = i + 1 < sc.t.size() && sc.t[i + 1] >= t0 - 1e-9;
        if ((sc.t[i] >= t0 - 1e-9 || next_inside) && sc.t[i] < t1 - 1e-9) {
          l.F.push_back(sc.F[i] / 1e3);
          l.s.push_back(sc.settlement[i] * 1e3);
          f_hi = std::max(f_hi, l.F.back());
          s_lo = std::min(s_lo, l.s.back());
          s_hi = std::max(s_hi, l.s.back());
        }
      }
      loops.push_back(std::move(l));
    }
  if (!std::isfinite(s_lo)) s_lo = 0.0, s_hi = 1.0;
  if (!(f_hi > 0.0)) f_hi = 1.0;
  if (!(s_hi > s_lo)) s_hi = s_lo + 1.0;
  const double pad = 0.06 * (s_hi - s_lo);
  const Axes ax{kFrame, 0.0, 1.06 * f_hi, s_hi + pad, s_lo - pad};
  const auto xt = niceTicks(ax.x0, ax.x1, 8);
  const auto yt = niceTicks(ax.y1, ax.y0, 7);
  drawGrid(cv, ax, xt, yt, st);
  // Line style per picked cycle: solid, long dash, short dash, dots.
  const std::vector<std::vector<double>> dashes = {{}, {22.0, 10.0}, {10.0, 8.0}, {4.0, 7.0}};
  const auto dashOf = [&](int k) {
    const auto it = std::find(pick.begin(), pick.end(), k);
    return dashes[static_cast<std::size_t>(it - pick.begin()) % dashes.size()];
  };
  cv.clip(kFrame);
  for (const auto& l : loops) {
    std::vector<Point> pts;
    for (std::size_t i = 0; i < l.F.size(); ++i) pts.push_back({ax.px(l.F[i]), ax.py(l.s[i])});
    cv.polyline(pts, 2.6, loadSettlementColor(l.sc->scenario), dashOf(l.cycle));
  }
  cv.unclip();
  drawAxes(cv, ax, xt, yt, true, "plate load F [kN]", "plate settlement s [mm]", st);
  cv.text("Load-settlement loops of selected cycles", kFrame.left, 60, st.title_font, kInk);
  cv.text(
      "settlement since t_{ref}, downward; one loop per cycle from the end of the previous rest",
      kFrame.left, 100, st.tick_font - 4, {80, 80, 80});
  double y = kFrame.top + 20;
  const double lx = kFrame.right + 40;
  for (const auto& sc : all) {
    cv.fillRect({lx, y - 8, lx + 44, y + 8}, loadSettlementColor(sc.scenario));
    cv.text(sc.scenario, lx + 58, y, st.label_font, kInk, HAlign::Left, VAlign::Middle);
    y += 50;
  }
  y += 20;
  for (const int k : pick) {
    cv.polyline({{lx, y}, {lx + 80, y}}, 2.6, kInk, dashOf(k));
    cv.text("N = " + std::to_string(k), lx + 96, y, st.tick_font, kInk, HAlign::Left,
            VAlign::Middle);
    y += 44;
  }
  RenderedFigure out{cv.finish(), kFrame, {}};
  out.x_left = ax.x0;
  out.x_right = ax.x1;
  out.y_bottom = ax.y0;
  out.y_top = ax.y1;
  return out;
}

}  // namespace subgrade::render
