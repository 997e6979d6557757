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

// ---------------------------------------------------------------- overview

namespace {

void lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 sv = f.cross(up).normalized();
  const Vec3 u = sv.cross(f);
  const double m[16] = {sv.x(), u.x(), -f.x(), 0, sv.y(),       u.y(),       -f.y(),     0,
                        sv.z(), u.z(), -f.z(), 0, -sv.dot(eye), -u.dot(eye), f.dot(eye), 1};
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
  // Camera in front of the x = L, y = 0 corner: the walls x = 0 and y = L stay, the near two are
  // cut away.
  const Vec3 target(0.5 * L, 0.5 * L, 0.35 * z_top);
  const double az = 38.0 * std::numbers::pi / 180.0, el = 30.0 * std::numbers::pi / 180.0,
               dist = 2.55 * L;
  const Vec3 eye =
      target + dist * Vec3(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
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
  const double pz0 = s.plate_center[2] - s.plate_thickness / 2,
               pz1 = s.plate_center[2] + s.plate_thickness / 2;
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
  cv.text("Plate-load set-up (" + s.scenario + " scenario, t = " + fmt("%.2f", s.t) + " s)", 60, 80,
          st.title_font, kInk);
  cv.text(std::to_string(sc.particles.size()) + " spheres on " + std::to_string(s.tiles_nx) +
              " x " + std::to_string(s.tiles_ny) + " bottom elements, " + std::to_string(ne) +
              "-sided plate of diameter " + fmt("%.2f", 2 * R) + " m; front walls cut away",
          60, 122, st.tick_font, {80, 80, 80});
  return cv.finish();
}

}  // namespace subgrade::render
