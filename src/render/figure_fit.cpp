// fit-foundation's figure: the measured displacement against time with the fitted creep curve,
// and the residual below it on the same time axis.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "render/figure_parts.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

using namespace detail;

namespace {

constexpr int kW = 1600, kH = 1200;
const PixelRect kTop{190, 130, 1270, 770};
const PixelRect kBottom{190, 850, 1270, 1080};

// [lo, hi] of finite values times scale, padded by 6 %; [0, 1] when there is none.
std::pair<double, double> range(const std::vector<const std::vector<double>*>& series, double scale,
                                bool with_zero) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto* s : series)
    for (const double v : *s)
      if (std::isfinite(v)) lo = std::min(lo, v * scale), hi = std::max(hi, v * scale);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (with_zero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  if (!(hi > lo)) hi = lo + (lo == 0.0 ? 1.0 : std::abs(lo));
  const double pad = 0.06 * (hi - lo);
  return {lo - pad, hi + pad};
}

}  // namespace

RenderedFigure renderCreepFit(const CreepFitFigure& d) {
  SUBGRADE_ASSERT(d.t.size() == d.u.size() && d.t.size() == d.u_fit.size() && !d.t.empty(),
                  "the creep-fit figure needs equal, non-empty series");
  PlotStyle st;
  Canvas cv(kW, kH, kSupersample);
  std::vector<double> residual(d.t.size());
  for (std::size_t j = 0; j < d.t.size(); ++j) residual[j] = d.u[j] - d.u_fit[j];
  // Displacements in mm, the residual in micrometres: it is a few orders smaller.
  const double t_hi = std::max(d.t.back(), d.t.front() + 1e-12);
  const double t_lo = std::min(0.0, d.t.front());
  const auto [u_lo, u_hi] = range({&d.u, &d.u_fit}, 1e3, true);
  const auto [r_lo, r_hi] = range({&residual}, 1e6, true);
  const Axes top{kTop, t_lo, t_hi, u_lo, u_hi};
  const Axes bottom{kBottom, t_lo, t_hi, r_lo, r_hi};
  const auto xt = niceTicks(t_lo, t_hi, 7);
  const auto yt = niceTicks(u_lo, u_hi, 7);
  const auto rt = niceTicks(r_lo, r_hi, 4);
  drawGrid(cv, top, xt, yt, st);
  drawGrid(cv, bottom, xt, rt, st);

  cv.clip(kTop);
  // Data as small squares (every sample, thinned to about 400 marks), the fit as a line.
  const std::size_t every = std::max<std::size_t>(1, d.t.size() / 400);
  for (std::size_t j = 0; j < d.t.size(); j += every) {
    const Point p{top.px(d.t[j]), top.py(d.u[j] * 1e3)};
    cv.fillRect({p.x - 4, p.y - 4, p.x + 4, p.y + 4}, kDemColor);
  }
  std::vector<Point> fit;
  for (std::size_t j = 0; j < d.t.size(); ++j)
    fit.push_back({top.px(d.t[j]), top.py(d.u_fit[j] * 1e3)});
  cv.polyline(fit, 4.0, kRefColor);
  cv.unclip();

  cv.clip(kBottom);
  cv.polyline({{kBottom.left, bottom.py(0.0)}, {kBottom.right, bottom.py(0.0)}}, 2.0,
              {150, 150, 150});
  std::vector<Point> res;
  for (std::size_t j = 0; j < d.t.size(); ++j)
    res.push_back({bottom.px(d.t[j]), bottom.py(residual[j] * 1e6)});
  cv.polyline(res, 2.5, kDemColor);
  cv.unclip();

  drawAxes(cv, top, xt, yt, false, "", "displacement [mm]", st);
  drawAxes(cv, bottom, xt, rt, true, "time t [s]", "residual [\u00b5m]", st);
  cv.text(d.title, kTop.left, 60, st.title_font, kInk);
  cv.text(d.subtitle, kTop.left, 100, st.tick_font - 4, {80, 80, 80});
  // Legend, right of the upper panel.
  double y = kTop.top + 20;
  cv.fillRect({kTop.right + 30, y - 5, kTop.right + 42, y + 7}, kDemColor);
  cv.text("data", kTop.right + 60, y, st.label_font, kInk, HAlign::Left, VAlign::Middle);
  y += 50;
  cv.polyline({{kTop.right + 22, y}, {kTop.right + 50, y}}, 4.0, kRefColor);
  cv.text("fit", kTop.right + 60, y, st.label_font, kInk, HAlign::Left, VAlign::Middle);
  y += 50;
  for (const std::string& line : d.notes) {
    cv.text(line, kTop.right + 22, y, st.tick_font - 4, kInk, HAlign::Left, VAlign::Middle);
    y += 34;
  }
  RenderedFigure out{cv.finish(), kTop, {}};
  out.x_left = top.x0;
  out.x_right = top.x1;
  out.y_bottom = top.y0;
  out.y_top = top.y1;
  return out;
}

}  // namespace subgrade::render
