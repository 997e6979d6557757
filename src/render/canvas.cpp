#include "render/canvas.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"

namespace subgrade::render {

namespace {
void color(Rgb c, double alpha) {
  glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(std::clamp(alpha, 0.0, 1.0) * 255.0)));
}
}  // namespace

Canvas::Canvas(int width, int height, int supersample)
    : m_width(width),
      m_height(height),
      m_ss(supersample),
      m_gl(width * supersample, height * supersample) {
  SUBGRADE_ASSERT(supersample >= 1 && supersample <= 4, "supersampling factor must be in 1..4");
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  begin2d();
}

void Canvas::begin2d() {
  glViewport(0, m_gl.yOffset(), m_width * m_ss, m_height * m_ss);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, m_width, m_height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void Canvas::beginViewport(const PixelRect& r) {
  const int x0 = static_cast<int>(std::lround(r.left * m_ss));
  const int x1 = static_cast<int>(std::lround(r.right * m_ss));
  const int y0 = static_cast<int>(std::lround((m_height - r.bottom) * m_ss)) + m_gl.yOffset();
  const int y1 = static_cast<int>(std::lround((m_height - r.top) * m_ss)) + m_gl.yOffset();
  glViewport(x0, y0, x1 - x0, y1 - y0);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, x1 - x0, y1 - y0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

void Canvas::clip(const PixelRect& r) {
  const int x0 = static_cast<int>(std::lround(r.left * m_ss));
  const int x1 = static_cast<int>(std::lround(r.right * m_ss));
  const int y0 = static_cast<int>(std::lround((m_height - r.bottom) * m_ss)) + m_gl.yOffset();
  const int y1 = static_cast<int>(std::lround((m_height - r.top) * m_ss)) + m_gl.yOffset();
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, x1 - x0, y1 - y0);
}

void Canvas::unclip() { glDisable(GL_SCISSOR_TEST); }

void Canvas::fillRect(const PixelRect& r, Rgb c, double alpha) {
  color(c, alpha);
  glBegin(GL_QUADS);
  glVertex2d(r.left, r.top);
  glVertex2d(r.right, r.top);
  glVertex2d(r.right, r.bottom);
  glVertex2d(r.left, r.bottom);
  glEnd();
}

void Canvas::strokeRect(const PixelRect& r, double w, Rgb c) {
  const double h = w / 2.0;
  fillRect({r.left - h, r.top - h, r.right + h, r.top + h}, c);
  fillRect({r.left - h, r.bottom - h, r.right + h, r.bottom + h}, c);
  fillRect({r.left - h, r.top + h, r.left + h, r.bottom - h}, c);
  fillRect({r.right - h, r.top + h, r.right + h, r.bottom - h}, c);
}

void Canvas::fillConvex(const std::vector<Point>& pts, Rgb c, double alpha) {
  color(c, alpha);
  glBegin(GL_POLYGON);
  for (const auto& p : pts) glVertex2d(p.x, p.y);
  glEnd();
}

void Canvas::segmentQuad(Point a, Point b, double w) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len <= 0.0) return;
  const double nx = -dy / len * w / 2.0, ny = dx / len * w / 2.0;
  glVertex2d(a.x + nx, a.y + ny);
  glVertex2d(b.x + nx, b.y + ny);
  glVertex2d(b.x - nx, b.y - ny);
  glVertex2d(a.x + nx, a.y + ny);
  glVertex2d(b.x - nx, b.y - ny);
  glVertex2d(a.x - nx, a.y - ny);
}

void Canvas::disc(Point c, double radius) {
  // Enough sides that the polygon is round at the supersampled resolution.
  const int n = std::clamp(static_cast<int>(radius * m_ss * 2.0), 8, 48);
  Point prev{c.x + radius, c.y};
  for (int k = 1; k <= n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    const Point p{c.x + radius * std::cos(a), c.y + radius * std::sin(a)};
    glVertex2d(c.x, c.y);
    glVertex2d(prev.x, prev.y);
    glVertex2d(p.x, p.y);
    prev = p;
  }
}

void Canvas::polyline(const std::vector<Point>& pts_in, double w, Rgb c,
                      const std::vector<double>& dash, bool closed) {
  std::vector<Point> pts = pts_in;
  if (closed && !pts.empty()) pts.push_back(pts.front());
  if (pts.size() < 2) return;
  // Opaque: overlapping joins of a translucent line would show darker spots.
  color(c, 1.0);
  std::vector<std::vector<Point>> pieces;
  if (dash.size() < 2) {
    pieces.push_back(pts);
  } else {
    // Split by arc length into "on" pieces of dash[0] px separated by dash[1] px.
    bool on = true;
    double left = dash[0];
    pieces.push_back({pts[0]});
    for (std::size_t i = 1; i < pts.size(); ++i) {
      Point a = pts[i - 1];
      const Point b = pts[i];
      double seg = std::hypot(b.x - a.x, b.y - a.y);
      while (seg > left) {
        const double f = left / seg;
        const Point m{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
        if (on) {
          pieces.back().push_back(m);
        } else {
          pieces.push_back({m});
        }
        on = !on;
        seg -= left;
        a = m;
        left = on ? dash[0] : dash[1];
      }
      left -= seg;
      if (on) pieces.back().push_back(b);
    }
  }
  glBegin(GL_TRIANGLES);
  for (const auto& piece : pieces) {
    if (piece.size() < 2) continue;
    for (std::size_t i = 1; i < piece.size(); ++i) segmentQuad(piece[i - 1], piece[i], w);
    // Round joins only where the direction changes noticeably (dense curves need none elsewhere).
    for (std::size_t i = 0; i < piece.size(); ++i) {
      bool need = (i == 0 || i + 1 == piece.size()) ? dash.size() < 2 : false;
      if (i > 0 && i + 1 < piece.size()) {
        const double ax = piece[i].x - piece[i - 1].x, ay = piece[i].y - piece[i - 1].y;
        const double bx = piece[i + 1].x - piece[i].x, by = piece[i + 1].y - piece[i].y;
        const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
        need = la > 0.0 && lb > 0.0 && (ax * bx + ay * by) / (la * lb) < 0.999;
      }
      if (need) disc(piece[i], w / 2.0);
    }
  }
  glEnd();
}

void Canvas::text(const std::string& s, double x, double y, int size_px, Rgb c, HAlign h, VAlign v,
                  bool vertical) {
  m_texts.push_back({s, x, y, size_px, c, h, v, vertical});
}

Image Canvas::finish() {
  Image img = m_gl.readDownsampled(m_ss);
  for (const auto& t : m_texts) m_font.draw(img, t.s, t.x, t.y, t.size, t.c, t.h, t.v, t.vertical);
  return img;
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int k = 0;; ++k) {
    const double v = first + k * step;
    if (v > hi + step * 1e-9) break;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

std::string tickLabel(double v, double step) {
  int decimals = 0;
  if (step > 0.0) {
    // Enough decimals for the step (2.5 needs one more than 2 or 5).
    double s = step;
    while (decimals < 6 && std::abs(s - std::round(s)) > 1e-6 * std::max(1.0, std::abs(s))) {
      s *= 10.0;
      ++decimals;
    }
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v));
  std::string out = buf;
  bool zero = out.find_first_not_of("0.") == std::string::npos;
  if (v < 0.0 && !zero) out = "\u2212" + out;
  return out;
}

void drawGrid(Canvas& cv, const Axes& ax, const std::vector<double>& xticks,
              const std::vector<double>& yticks, const PlotStyle& st) {
  for (double x : xticks) {
    const double p = ax.px(x);
    cv.fillRect({p - 0.75, ax.frame.top, p + 0.75, ax.frame.bottom}, st.grid);
  }
  for (double y : yticks) {
    const double p = ax.py(y);
    cv.fillRect({ax.frame.left, p - 0.75, ax.frame.right, p + 0.75}, st.grid);
  }
}

void drawAxes(Canvas& cv, const Axes& ax, const std::vector<double>& xticks,
              const std::vector<double>& yticks, bool x_labels, const std::string& xlabel,
              const std::string& ylabel, const PlotStyle& st) {
  const auto& f = ax.frame;
  cv.strokeRect(f, st.frame_width, st.ink);
  const double xstep = xticks.size() > 1 ? xticks[1] - xticks[0] : 1.0;
  const double ystep = yticks.size() > 1 ? yticks[1] - yticks[0] : 1.0;
  const double hw = st.frame_width / 2.0;
  for (double x : xticks) {
    const double p = ax.px(x);
    cv.fillRect({p - hw, f.bottom, p + hw, f.bottom + st.tick_length}, st.ink);
    if (x_labels) {
      cv.text(tickLabel(x, xstep), p, f.bottom + st.tick_length + 6, st.tick_font, st.ink,
              HAlign::Center, VAlign::Top);
    }
  }
  int widest = 0;
  for (double y : yticks) {
    const double p = ax.py(y);
    cv.fillRect({f.left - st.tick_length, p - hw, f.left, p + hw}, st.ink);
    const std::string s = tickLabel(y, ystep);
    widest = std::max(widest, cv.measure(s, st.tick_font).width);
    cv.text(s, f.left - st.tick_length - 7, p, st.tick_font, st.ink, HAlign::Right, VAlign::Middle);
  }
  if (!xlabel.empty() && x_labels) {
    cv.text(xlabel, (f.left + f.right) / 2.0, f.bottom + st.tick_length + 16 + st.tick_font * 1.25,
            st.label_font, st.ink, HAlign::Center, VAlign::Top);
  }
  if (!ylabel.empty()) {
    cv.text(ylabel, f.left - st.tick_length - 20 - widest - st.label_font * 0.45,
            (f.top + f.bottom) / 2.0, st.label_font, st.ink, HAlign::Center, VAlign::Middle, true);
  }
}

void drawColorBar(Canvas& cv, const PixelRect& r_in, const ColorScale& scale,
                  const std::string& label, const PlotStyle& st) {
  const PixelRect r{std::round(r_in.left), std::round(r_in.top), std::round(r_in.right),
                    std::round(r_in.bottom)};
  const int rows = static_cast<int>(r.height());
  SUBGRADE_ASSERT(rows >= 2, "colour bar needs at least two pixel rows");
  for (int k = 0; k < rows; ++k) {
    // Whole pixel rows of one colour each, so the end rows are exactly the map's ends.
    const double s = 1.0 - static_cast<double>(k) / (rows - 1);
    cv.fillRect({r.left, r.top + k, r.right, r.top + k + 1}, viridis(s));
  }
  const double lw = 1.5;
  cv.strokeRect({r.left - lw / 2, r.top - lw / 2, r.right + lw / 2, r.bottom + lw / 2}, lw, st.ink);
  const auto ticks = niceTicks(scale.lo(), scale.hi(), 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  int widest = 0;
  for (double v : ticks) {
    const double y = r.top + (1.0 - scale.normalized(v)) * (rows - 1) + 0.5;
    cv.fillRect({r.right + lw, y - 1.0, r.right + lw + st.tick_length, y + 1.0}, st.ink);
    const std::string s = tickLabel(v, step);
    widest = std::max(widest, cv.measure(s, st.tick_font).width);
    cv.text(s, r.right + lw + st.tick_length + 6, y, st.tick_font, st.ink, HAlign::Left,
            VAlign::Middle);
  }
  if (!label.empty()) {
    cv.text(label, r.right + st.tick_length + 22 + widest + st.label_font * 0.5,
            (r.top + r.bottom) / 2.0, st.label_font, st.ink, HAlign::Center, VAlign::Middle, true);
  }
}

}  // namespace subgrade::render
