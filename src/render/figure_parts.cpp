#include "render/figure_parts.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace subgrade::render::detail {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double norm3(const std::array<double, 3>& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

std::vector<Point> curve(const Axes& ax, const std::vector<double>& t, const std::vector<double>& y,
                         double scale, double t0, double t1) {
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
  glLightfv(GL_LIGHT0, GL_POSITION,
            dir.data());  // w = 0: directional, in eye space (identity modelview)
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
/// (`/usr/bin/time -v plate-load render`). Depth-tested opaque drawing: the PNGs are
/// byte-identical.
void flushEvery(std::size_t k, std::size_t every) {
  if ((k + 1) % every == 0) glFlush();
}

}  // namespace subgrade::render::detail
