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

// ---------------------------------------------------------------- plate-load helpers

std::vector<ParticleRecord> sectionParticles(const PlateLoadScenario& sc) {
  std::vector<ParticleRecord> out;
  const double yc = sc.scene.plate_center[1];
  for (const auto& p : sc.particles) {
    if (std::abs(p.x[1] - yc) <= sc.scene.mean_diameter) out.push_back(p);
  }
  return out;
}

ColorScale displacementScaleMm(const std::vector<PlateLoadScenario>& all) {
  double hi = 0.0;
  for (const auto& sc : all) {
    for (const auto& p : sectionParticles(sc)) hi = std::max(hi, norm3(p.u) * 1000.0);
  }
  return {0.0, hi};
}

ColorScale tileForceScale(const std::vector<PlateLoadScenario>& all) {
  double lo = 0.0, hi = -kInf;
  for (const auto& sc : all) {
    for (const auto& t : sc.tiles) {
      lo = std::min(lo, t.fz);
      hi = std::max(hi, t.fz);
    }
  }
  return {lo, std::isfinite(hi) ? hi : lo};
}

SectionRange sectionRange(const std::vector<PlateLoadScenario>& all) {
  double lo = kInf, hi = -kInf;
  for (const auto& sc : all) {
    const auto& s = sc.scene;
    double min_uz = 0.0;
    for (const auto& t : sc.tiles) min_uz = std::min(min_uz, t.uz);
    lo = std::min(lo, s.tile_top_z - s.tile_height + min_uz);
    hi = std::max(hi, s.plate_center[2] + s.plate_thickness / 2.0);
    for (const auto& p : sc.particles) hi = std::max(hi, p.x[2] + p.r);
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.04 * (hi - lo);
  return {lo - pad, hi + 2.0 * pad};
}

namespace {

std::vector<Point> platePolygon(const SceneInfo& s, const Axes& ax) {
  // Vertex k at angle 2 pi k / edges from the x axis (the convention of the plate mesh).
  std::vector<Point> pts;
  for (int k = 0; k < s.plate_edges; ++k) {
    const double a = 2.0 * std::numbers::pi * k / s.plate_edges;
    pts.push_back({ax.px(s.plate_center[0] + s.plate_radius * std::cos(a)),
                   ax.py(s.plate_center[1] + s.plate_radius * std::sin(a))});
  }
  return pts;
}

}  // namespace

// ---------------------------------------------------------------- Fig. 6

RenderedFigure renderSection(const PlateLoadScenario& sc, const ColorScale& scale_mm,
                             const SectionRange& range, const std::string& title) {
  const SceneInfo& s = sc.scene;
  PlotStyle st;
  const double wall_t = 0.015 * s.box_size;
  const double x_lo = -wall_t - 0.02 * s.box_size, x_hi = s.box_size + wall_t + 0.02 * s.box_size;
  const double plot_w = 1300.0;
  const double px_per_m = plot_w / (x_hi - x_lo);
  const double plot_h = std::round(std::clamp((range.z_hi - range.z_lo) * px_per_m, 200.0, 1600.0));
  const double top = 120.0, left = 150.0;
  const int W = 1750;
  const int H = static_cast<int>(top + plot_h + 120.0);
  Canvas cv(W, H, kSupersample);
  const PixelRect frame{left, top, left + plot_w, top + plot_h};
  // Equal scales in x and z: the z extent follows from the frame height.
  const double z_hi = range.z_lo + plot_h / px_per_m;
  const Axes ax{frame, x_lo, x_hi, range.z_lo, z_hi};
  const double yc = s.plate_center[1];

  // Tiles of the row the plane cuts, walls, then shaded particles, then the plate on top.
  double best = kInf;
  for (const auto& t : sc.tiles) best = std::min(best, std::abs(t.y - yc));
  cv.clip(frame);
  for (const auto& t : sc.tiles) {
    if (std::abs(std::abs(t.y - yc) - best) > 1e-9 * s.box_size) continue;
    const double ztop = s.tile_top_z + t.uz;
    const PixelRect r{ax.px(t.x - s.tile_size / 2), ax.py(ztop), ax.px(t.x + s.tile_size / 2),
                      ax.py(ztop - s.tile_height)};
    cv.fillRect(r, kTileFill);
    cv.strokeRect(r, 1.2, kTileEdge);
  }
  const double wall_bottom = s.tile_top_z - s.tile_height;
  for (const double wx : {-wall_t, s.box_size}) {
    const PixelRect r{ax.px(wx), ax.py(z_hi) - 10, ax.px(wx + wall_t), ax.py(wall_bottom)};
    cv.fillRect(r, kWallFill);
    cv.strokeRect(r, 1.5, {70, 70, 70});
  }
  cv.unclip();

  // 3D pass: orthographic view along +y, eye coordinates (x, z, -(y - yc)).
  const auto parts = sectionParticles(sc);
  cv.beginViewport(frame);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(x_lo, x_hi, range.z_lo, z_hi, -10.0 * s.box_size, 10.0 * s.box_size);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  setupLight({-0.35f, 0.55f, 0.76f, 0.0f}, 0.50f, 0.52f, 0.18f);
  const double view[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, yc, 1};
  glMultMatrixd(view);
  const GLuint list = sphereList(28, 18);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const auto& p = parts[k];
    const Rgb c = scale_mm(norm3(p.u) * 1000.0);
    glColor3ub(c.r, c.g, c.b);
    drawSphere(list, p.x, p.r);
    flushEvery(k);
  }
  glDeleteLists(list, 1);
  cv.begin2d();

  // Plate: the prism cut through its centre along x (vertices on the x axis: full circumradius).
  const double pz0 = s.plate_center[2] - s.plate_thickness / 2,
               pz1 = s.plate_center[2] + s.plate_thickness / 2;
  const PixelRect plate{ax.px(s.plate_center[0] - s.plate_radius), ax.py(pz1),
                        ax.px(s.plate_center[0] + s.plate_radius), ax.py(pz0)};
  cv.clip(frame);
  cv.fillRect(plate, kPlateFill);
  cv.strokeRect(plate, 2.0, kInk);
  // Load arrow F onto the plate centre.
  const double acx = ax.px(s.plate_center[0]);
  const double ay1 = plate.top - 6, ay0 = std::max(frame.top + 8, ay1 - 70);
  cv.fillRect({acx - 2.5, ay0, acx + 2.5, ay1 - 16}, kInk);
  cv.fillConvex({{acx - 11, ay1 - 18}, {acx + 11, ay1 - 18}, {acx, ay1}}, kInk);
  cv.unclip();
  cv.text("F", acx + 16, (ay0 + ay1) / 2, st.label_font, kInk, HAlign::Left, VAlign::Middle);

  const auto xt = niceTicks(0.0, s.box_size, 10);
  const auto zt = niceTicks(range.z_lo, z_hi, 5);
  drawAxes(cv, ax, xt, zt, true, "x [m]", "z [m]", st);
  const PixelRect bar{frame.right + 60, frame.top + 0.08 * plot_h, frame.right + 100,
                      frame.bottom - 0.08 * plot_h};
  drawColorBar(cv, bar, scale_mm, "displacement |u| [mm]", st);
  cv.text(title, frame.left, 52, st.title_font, kInk);
  cv.text("section y = " + fmt("%.3f", yc) + " m; particles with centres within " +
              fmt("%.0f", s.mean_diameter * 1000.0) + " mm of it (" + std::to_string(parts.size()) +
              "); t = " + fmt("%.2f", s.t) + " s; displacement since t = " + fmt("%.2f", s.t_ref) +
              " s",
          frame.left, 92, st.tick_font - 2, {80, 80, 80});
  RenderedFigure out{cv.finish(), frame, {}};
  out.colorbar = {std::round(bar.left), std::round(bar.top), std::round(bar.right),
                  std::round(bar.bottom)};
  return out;
}

// ---------------------------------------------------------------- Fig. 7

RenderedFigure renderTileForces(const PlateLoadScenario& sc, const ColorScale& scale_n,
                                const std::string& title) {
  const SceneInfo& s = sc.scene;
  PlotStyle st;
  const int W = 1400, H = 1200;
  Canvas cv(W, H, kSupersample);
  const PixelRect frame{150, 110, 1110, 1070};  // 960 px: 24 px per tile for 40 tiles
  const Axes ax{frame, 0.0, s.box_size, 0.0, s.box_size};
  cv.fillRect(frame, {245, 245, 245});
  for (const auto& t : sc.tiles) {
    const PixelRect r{ax.px(t.x - s.tile_size / 2), ax.py(t.y + s.tile_size / 2),
                      ax.px(t.x + s.tile_size / 2), ax.py(t.y - s.tile_size / 2)};
    cv.fillRect(r, scale_n(t.fz));
  }
  // Plate outline: a dark line under a white one reads on every colour of the map.
  cv.clip(frame);
  const auto poly = platePolygon(s, ax);
  cv.polyline(poly, 6.0, kInk, {}, true);
  cv.polyline(poly, 2.5, {255, 255, 255}, {}, true);
  cv.unclip();
  const auto ticks = niceTicks(0.0, s.box_size, 5);
  drawAxes(cv, ax, ticks, ticks, true, "x [m]", "y [m]", st);
  const PixelRect bar{frame.right + 45, frame.top, frame.right + 90, frame.bottom};
  drawColorBar(cv, bar, scale_n, "vertical force on tile F_{z} [N]", st);
  cv.text(title, frame.left, 50, st.title_font, kInk);
  double total = 0.0;
  for (const auto& t : sc.tiles) total += t.fz;
  cv.text(std::to_string(s.tiles_nx) + " x " + std::to_string(s.tiles_ny) +
              " bottom elements; sum of F_{z} = " + fmt("%.0f", total) +
              " N; t = " + fmt("%.2f", s.t) + " s; white: plate outline",
          frame.left, 88, st.tick_font - 2, {80, 80, 80});
  RenderedFigure out{cv.finish(), frame, {}};
  out.colorbar = {std::round(bar.left), std::round(bar.top), std::round(bar.right),
                  std::round(bar.bottom)};
  return out;
}

}  // namespace subgrade::render
