#include "render/figures.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "core/types.hpp"

namespace subgrade::render {

namespace fs = std::filesystem;

namespace {

constexpr int kSupersample = 3;  // 3 x 3 samples per pixel, box-filtered

const Rgb kInk{30, 30, 30};
const Rgb kDemColor{31, 78, 140};    // dark blue, dashed
const Rgb kRefColor{242, 142, 43};   // orange, wide solid
const Rgb kShade{90, 120, 200};      // zoom window marker
const Rgb kTileFill{214, 214, 214};
const Rgb kTileEdge{95, 95, 95};
const Rgb kWallFill{190, 190, 190};
const Rgb kPlateFill{120, 128, 140};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double norm3(const std::array<double, 3>& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// ---------------------------------------------------------------- Fig. 5

struct Range {
  double lo, hi;
};

Range dataRange(const std::vector<double>& t, const std::vector<const std::vector<double>*>& ys, double t0, double t1,
                double scale) {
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

std::vector<Point> curve(const Axes& ax, const std::vector<double>& t, const std::vector<double>& y, double scale,
                         double t0, double t1) {
  std::vector<Point> pts;
  for (std::size_t k = 0; k < t.size(); ++k) {
    // One sample either side of the window so the line runs to the frame.
    const bool inside = t[k] >= t0 && t[k] <= t1;
    const bool next_in = k + 1 < t.size() && t[k + 1] >= t0 && t[k] < t0;
    const bool prev_in = k > 0 && t[k - 1] <= t1 && t[k] > t1;
    if (inside || next_in || prev_in) pts.push_back({ax.px(t[k]), ax.py(y[k] * scale)});
  }
  return pts;
}

// First contact: from the first sample with R > 0 to the first later sample where both R are zero again.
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
  if (rmax <= 0.0 || k0 == s.t.size()) return {0.42, 0.52};  // the paper's first impact (no contact in the data)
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

void drawSeriesPanel(Canvas& cv, const Axes& ax, const SoftContactSeries& s, const std::vector<double>& dem,
                     const std::vector<double>& ref, double scale, bool x_labels, const std::string& ylabel,
                     const Range* mark, const PlotStyle& st) {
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
  const Axes az{zoom_top, zoom.lo, zoom.hi, xz.lo, xz.hi}, bz{zoom_bot, zoom.lo, zoom.hi, rz.lo, rz.hi};
  drawSeriesPanel(cv, a, s, s.x_dem, s.x_ref, mm, false, "position x of m_{I} [mm]", &zoom, st);
  drawSeriesPanel(cv, b, s, s.r_dem, s.r_ref, 1.0, true, "contact force R [N]", &zoom, st);
  drawSeriesPanel(cv, az, s, s.x_dem, s.x_ref, mm, false, "x [mm]", nullptr, st);
  drawSeriesPanel(cv, bz, s, s.r_dem, s.r_ref, 1.0, true, "R [N]", nullptr, st);

  cv.text("(a) position of mass m_{I} (positive down)", main_top.left, main_top.top - 22, st.title_font, kInk);
  cv.text("(b) contact force R", main_bot.left, main_bot.top - 22, st.title_font, kInk);
  cv.text("(c) zoom: first impact", zoom_top.left, zoom_top.top - 22, st.title_font, kInk);
  cv.text("(d) zoom: first impact", zoom_bot.left, zoom_bot.top - 22, st.title_font, kInk);

  // Legend in the lower right of (a), where x(t) has settled near zero and the area is free.
  const std::string ref_label = "reference (analytic formulation, ODE)", dem_label = "DEM simulation";
  const int text_w = std::max(cv.measure(ref_label, st.tick_font).width, cv.measure(dem_label, st.tick_font).width);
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

// Unit sphere as a display list (normals = positions), lat-long tessellation.
GLuint sphereList(int slices, int stacks) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  const auto vtx = [&](int i, int j) {
    const double th = std::numbers::pi * i / stacks;
    const double ph = 2.0 * std::numbers::pi * j / slices;
    const double x = std::sin(th) * std::cos(ph), y = std::sin(th) * std::sin(ph), z = std::cos(th);
    glNormal3d(x, y, z);
    glVertex3d(x, y, z);
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      vtx(i, j);
      vtx(i + 1, j);
      vtx(i + 1, j + 1);
      vtx(i, j);
      vtx(i + 1, j + 1);
      vtx(i, j + 1);
    }
  }
  glEnd();
  glEndList();
  return list;
}

void setupLight(const std::array<float, 4>& dir, float ambient, float diffuse, float specular) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float amb[4] = {ambient, ambient, ambient, 1.0f};
  const float dif[4] = {diffuse, diffuse, diffuse, 1.0f};
  const float spe[4] = {specular, specular, specular, 1.0f};
  const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spe);
  glLightfv(GL_LIGHT0, GL_POSITION, dir.data());  // w = 0: directional, in eye space (identity modelview)
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 48.0f);
  glEnable(GL_RESCALE_NORMAL);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
}

void drawSphere(GLuint list, const std::array<double, 3>& c, double r) {
  glPushMatrix();
  glTranslated(c[0], c[1], c[2]);
  glScaled(r, r, r);
  glCallList(list);
  glPopMatrix();
}

/// Rasterises what has been drawn every `every` spheres: Mesa's software rasteriser bins a whole
/// frame's triangles before drawing them. Rendering the paper preset's figures (57,000 spheres)
/// peaked at 753 MB without flushing, 627 MB flushing every 4096 and 526 MB every 512 spheres
/// (`/usr/bin/time -v plate-load render`). Depth-tested opaque drawing: the PNGs are byte-identical.
void flushEvery(std::size_t k, std::size_t every = 512) {
  if ((k + 1) % every == 0) glFlush();
}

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

RenderedFigure renderSection(const PlateLoadScenario& sc, const ColorScale& scale_mm, const SectionRange& range,
                             const std::string& title) {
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
  const double pz0 = s.plate_center[2] - s.plate_thickness / 2, pz1 = s.plate_center[2] + s.plate_thickness / 2;
  const PixelRect plate{ax.px(s.plate_center[0] - s.plate_radius), ax.py(pz1), ax.px(s.plate_center[0] + s.plate_radius),
                        ax.py(pz0)};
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
  const PixelRect bar{frame.right + 60, frame.top + 0.08 * plot_h, frame.right + 100, frame.bottom - 0.08 * plot_h};
  drawColorBar(cv, bar, scale_mm, "displacement |u| [mm]", st);
  cv.text(title, frame.left, 52, st.title_font, kInk);
  cv.text("section y = " + fmt("%.3f", yc) + " m; particles with centres within " +
              fmt("%.0f", s.mean_diameter * 1000.0) + " mm of it (" + std::to_string(parts.size()) +
              "); t = " + fmt("%.2f", s.t) + " s; displacement since t = " + fmt("%.2f", s.t_ref) + " s",
          frame.left, 92, st.tick_font - 2, {80, 80, 80});
  RenderedFigure out{cv.finish(), frame, {}};
  out.colorbar = {std::round(bar.left), std::round(bar.top), std::round(bar.right), std::round(bar.bottom)};
  return out;
}

// ---------------------------------------------------------------- Fig. 7

RenderedFigure renderTileForces(const PlateLoadScenario& sc, const ColorScale& scale_n, const std::string& title) {
  const SceneInfo& s = sc.scene;
  PlotStyle st;
  const int W = 1400, H = 1200;
  Canvas cv(W, H, kSupersample);
  const PixelRect frame{150, 110, 1110, 1070};  // 960 px: 24 px per tile for 40 tiles
  const Axes ax{frame, 0.0, s.box_size, 0.0, s.box_size};
  cv.fillRect(frame, {245, 245, 245});
  for (const auto& t : sc.tiles) {
    const PixelRect r{ax.px(t.x - s.tile_size / 2), ax.py(t.y + s.tile_size / 2), ax.px(t.x + s.tile_size / 2),
                      ax.py(t.y - s.tile_size / 2)};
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
  cv.text(std::to_string(s.tiles_nx) + " x " + std::to_string(s.tiles_ny) + " bottom elements; sum of F_{z} = " +
              fmt("%.0f", total) + " N; t = " + fmt("%.2f", s.t) + " s; white: plate outline",
          frame.left, 88, st.tick_font - 2, {80, 80, 80});
  RenderedFigure out{cv.finish(), frame, {}};
  out.colorbar = {std::round(bar.left), std::round(bar.top), std::round(bar.right), std::round(bar.bottom)};
  return out;
}

// ---------------------------------------------------------------- Fig. 8

Rgb loadSettlementColor(const std::string& scenario) { return scenario == "fixed" ? kDemColor : kRefColor; }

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
    for (const auto& q : ls.readings) path.push_back({ax.px(q.sigma / 1e3), ax.py(q.settlement * 1e3)});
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
        cv.fillConvex({{p.x, p.y - 5}, {p.x + 5, p.y}, {p.x, p.y + 5}, {p.x - 5, p.y}}, {255, 255, 255});
      }
    }
  }
  cv.unclip();
  drawAxes(cv, ax, xt, yt, true, "nominal stress under the plate \u03c3_{0} [kPa]", "settlement s [mm]", st);

  const double plate_mm = 2.0 * din.front()->scene.plate_radius * 1000.0;
  cv.text("Load-settlement curves, static plate load test (DIN 18134 protocol, plate " + fmt("%.0f", plate_mm) +
              " mm)",
          frame.left, 60, st.title_font, kInk);
  cv.text("readings at the ends of the holds: \u25a0 loading, \u25c7 unloading; dashed: fitted parabolas "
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
      const auto value = [](const char* f, double v) { return std::isfinite(v) ? fmt(f, v) : std::string("n/a"); };
      cv.text("E_{v1} = " + value("%.4g", ls.first.Ev / 1e6) + " MN/m^{2}", lx, y, st.tick_font, kInk,
              HAlign::Left, VAlign::Middle);
      y += 40;
      cv.text("E_{v2} = " + value("%.4g", ls.reload.Ev / 1e6) + " MN/m^{2}", lx, y, st.tick_font, kInk,
              HAlign::Left, VAlign::Middle);
      y += 40;
      cv.text("E_{v2}/E_{v1} = " + value("%.3g", ls.ratio), lx, y, st.tick_font, kInk, HAlign::Left,
              VAlign::Middle);
      y += 40;
    } else {
      cv.text("incomplete: no E_{v}", lx, y, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
      y += 40;
    }
    if (ls.failed) {
      cv.text("failed before \u03c3_{max}", lx, y, st.tick_font, {170, 30, 30}, HAlign::Left, VAlign::Middle);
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

// ---------------------------------------------------------------- overview

namespace {

void lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 sv = f.cross(up).normalized();
  const Vec3 u = sv.cross(f);
  const double m[16] = {sv.x(), u.x(), -f.x(), 0, sv.y(), u.y(), -f.y(), 0, sv.z(), u.z(), -f.z(), 0,
                        -sv.dot(eye), -u.dot(eye), f.dot(eye), 1};
  glMultMatrixd(m);
}

void box(const Vec3& lo, const Vec3& hi) {
  const auto quad = [](const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    glNormal3d(n.x(), n.y(), n.z());
    glVertex3d(a.x(), a.y(), a.z());
    glVertex3d(b.x(), b.y(), b.z());
    glVertex3d(c.x(), c.y(), c.z());
    glVertex3d(d.x(), d.y(), d.z());
  };
  const double x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  quad({0, 0, 1}, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1});
  quad({0, 0, -1}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0});
  quad({1, 0, 0}, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1});
  quad({-1, 0, 0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0});
  quad({0, 1, 0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0});
  quad({0, -1, 0}, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1});
}

}  // namespace

Image renderOverview(const PlateLoadScenario& sc) {
  const SceneInfo& s = sc.scene;
  PlotStyle st;
  const int W = 1600, H = 1200;
  Canvas cv(W, H, kSupersample);
  double z_top = s.plate_center[2] + s.plate_thickness / 2;
  for (const auto& p : sc.particles) z_top = std::max(z_top, p.x[2] + p.r);
  const double L = s.box_size;
  const double wall_h = z_top + 0.15 * L;

  const PixelRect view{0, 0, static_cast<double>(W), static_cast<double>(H)};
  cv.beginViewport(view);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double fovy = 30.0 * std::numbers::pi / 180.0, aspect = static_cast<double>(W) / H;
  const double n = 0.05 * L, f = 20.0 * L, top = n * std::tan(fovy / 2);
  glFrustum(-top * aspect, top * aspect, -top, top, n, f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  setupLight({-0.45f, 0.65f, 0.62f, 0.0f}, 0.38f, 0.70f, 0.20f);
  // Camera in front of the x = L, y = 0 corner: the walls x = 0 and y = L stay, the near two are cut away.
  const Vec3 target(0.5 * L, 0.5 * L, 0.35 * z_top);
  const double az = 38.0 * std::numbers::pi / 180.0, el = 30.0 * std::numbers::pi / 180.0, dist = 2.55 * L;
  const Vec3 eye = target + dist * Vec3(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
  lookAt(eye, target, {0, 0, 1});

  // Far walls, a floor slab under the tiles, tiles.
  const double zb = s.tile_top_z - s.tile_height;
  const double wt = 0.01 * L;
  // Walls unlit in two light greys: a quiet backdrop that does not compete with the grains.
  glDisable(GL_LIGHTING);
  glBegin(GL_QUADS);
  glColor3ub(222, 224, 230);
  box({-wt, 0, zb - wt}, {0, L, wall_h});
  glColor3ub(236, 237, 241);
  box({-wt, L, zb - wt}, {L, L + wt, wall_h});
  glEnd();
  glEnable(GL_LIGHTING);
  glBegin(GL_QUADS);
  glColor3ub(200, 200, 204);
  box({-wt, -wt, zb - 3 * wt}, {L, L + wt, zb - wt});
  glEnd();
  glBegin(GL_QUADS);
  for (const auto& t : sc.tiles) {
    // Checkerboard shades so the individual bottom elements are visible.
    const bool odd = ((t.i + t.j) % 2) != 0;
    glColor3ub(odd ? 168 : 184, odd ? 160 : 176, odd ? 150 : 166);
    const double ztop = s.tile_top_z + t.uz;
    const double h = s.tile_size / 2 * 0.985;
    box({t.x - h, t.y - h, ztop - s.tile_height}, {t.x + h, t.y + h, ztop});
  }
  glEnd();

  // Spheres: sand colours varied per id (deterministic), so the packing reads as grains.
  const GLuint list = sphereList(16, 10);
  for (std::size_t k = 0; k < sc.particles.size(); ++k) {
    const auto& p = sc.particles[k];
    const unsigned hsh = static_cast<unsigned>(p.id) * 2654435761u;
    const double v = ((hsh >> 16) & 0xFF) / 255.0;
    glColor3ub(static_cast<GLubyte>(196 + 30 * v), static_cast<GLubyte>(160 + 28 * v),
               static_cast<GLubyte>(108 + 22 * v));
    drawSphere(list, p.x, p.r);
    flushEvery(k);
  }
  glDeleteLists(list, 1);

  // The plate: a right prism over the polygon (vertex k at angle 2 pi k / edges).
  const double pz0 = s.plate_center[2] - s.plate_thickness / 2, pz1 = s.plate_center[2] + s.plate_thickness / 2;
  const double cx = s.plate_center[0], cy = s.plate_center[1], R = s.plate_radius;
  const int ne = s.plate_edges;
  glColor3ub(140, 152, 170);
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < ne; ++k) {
    const double a0 = 2.0 * std::numbers::pi * k / ne, a1 = 2.0 * std::numbers::pi * (k + 1) / ne;
    const double x0 = cx + R * std::cos(a0), y0 = cy + R * std::sin(a0);
    const double x1 = cx + R * std::cos(a1), y1 = cy + R * std::sin(a1);
    glNormal3d(0, 0, 1);
    glVertex3d(cx, cy, pz1);
    glVertex3d(x0, y0, pz1);
    glVertex3d(x1, y1, pz1);
    const double am = (a0 + a1) / 2;
    glNormal3d(std::cos(am), std::sin(am), 0);
    glVertex3d(x0, y0, pz0);
    glVertex3d(x1, y1, pz0);
    glVertex3d(x1, y1, pz1);
    glVertex3d(x0, y0, pz0);
    glVertex3d(x1, y1, pz1);
    glVertex3d(x0, y0, pz1);
  }
  glEnd();
  cv.begin2d();
  cv.text("Plate-load set-up (" + s.scenario + " scenario, t = " + fmt("%.2f", s.t) + " s)", 60, 80, st.title_font,
          kInk);
  cv.text(std::to_string(sc.particles.size()) + " spheres on " + std::to_string(s.tiles_nx) + " x " +
              std::to_string(s.tiles_ny) + " bottom elements, " + std::to_string(ne) + "-sided plate of diameter " +
              fmt("%.2f", 2 * R) + " m; front walls cut away",
          60, 122, st.tick_font, {80, 80, 80});
  return cv.finish();
}

// ---------------------------------------------------------------- file-level API

namespace {

void ensureDir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw IoError("cannot create the output folder " + dir.string());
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
    const std::string what = fixed ? "bottom elements fixed" : "bottom elements on the viscoelastic boundary condition";
    images.emplace_back(out_dir / ("fig6" + tag + ".png"),
                        renderSection(sc, u_scale, range, std::string(fixed ? "(a) " : "(b) ") +
                                                              "Displacement of particles, " + what).image);
    images.emplace_back(out_dir / ("fig7" + tag + ".png"),
                        renderTileForces(sc, f_scale, std::string(fixed ? "(a) " : "(b) ") +
                                                          "Reaction forces on bottom elements, " +
                                                          (fixed ? "fixed" : "viscoelastic")).image);
  }
  images.emplace_back(out_dir / "overview.png", renderOverview(all.front()));
  bool any_din = false;
  for (const auto& sc : all) any_din = any_din || (sc.has_load_settlement && !sc.load_settlement.readings.empty());
  if (any_din) images.emplace_back(out_dir / "fig8_load_settlement.png", renderLoadSettlement(all).image);
  ensureDir(out_dir);
  std::vector<fs::path> written;
  for (const auto& [path, img] : images) {
    writePng(img, path);
    written.push_back(path);
  }
  return written;
}

}  // namespace subgrade::render
