#pragma once
/// Plot primitives: a supersampled OSMesa canvas addressed in final-image pixels, with deferred
/// FreeType text, axes with "nice" ticks, and a colour bar.
#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/text.hpp"

namespace subgrade::render {

/// A point in final-image pixels (x to the right, y down) [px].
struct Point {
  double x = 0.0;  ///< [px]
  double y = 0.0;  ///< [px]
};

/// An axis-aligned rectangle in final-image pixels, left/top inclusive [px].
struct PixelRect {
  double left = 0.0;                              ///< [px]
  double top = 0.0;                               ///< [px]
  double right = 0.0;                             ///< [px]
  double bottom = 0.0;                            ///< [px]
  double width() const { return right - left; }   ///< [px]
  double height() const { return bottom - top; }  ///< [px]
};

/// White canvas of width x height final pixels, drawn by GL at `supersample` times the resolution
/// and box-filtered down in finish(); text is drawn on the final image with FreeType.
class Canvas {
 public:
  /// width x height [px] final size; supersample in 1..4 (anti-aliasing factor per axis).
  Canvas(int width, int height, int supersample = 3);

  int width() const { return m_width; }     ///< final width [px]
  int height() const { return m_height; }   ///< final height [px]
  int supersample() const { return m_ss; }  ///< factor per axis
  Font& font() { return m_font; }           ///< the text face

  /// Back to 2D drawing in final pixels over the whole canvas (no depth, no lighting, blending on).
  void begin2d();
  /// Sets the GL viewport to `r` (final px) for a 3D pass and clears its depth; matrices are the
  /// caller's.
  void beginViewport(const PixelRect& r);
  /// Restricts 2D drawing to `r` (final px) until unclip().
  void clip(const PixelRect& r);
  void unclip();

  /// Fills rectangle `r` [px] with colour c at opacity alpha in [0, 1].
  void fillRect(const PixelRect& r, Rgb c, double alpha = 1.0);
  /// Outlines rectangle `r` [px] with a line of width w [px], drawn inside-centred on its edges.
  void strokeRect(const PixelRect& r, double w, Rgb c);
  /// Fills a convex polygon [px].
  void fillConvex(const std::vector<Point>& pts, Rgb c, double alpha = 1.0);
  /// Opaque polyline of width w [px] with round joins; dash = {on, off} [px] lengths, empty for
  /// solid.
  void polyline(const std::vector<Point>& pts, double w, Rgb c,
                const std::vector<double>& dash = {}, bool closed = false);
  /// Queues text for the final image (see Font::draw).
  void text(const std::string& s, double x, double y, int size_px, Rgb c, HAlign h = HAlign::Left,
            VAlign v = VAlign::Baseline, bool vertical = false);
  /// Extent of s at size_px [px].
  TextExtent measure(const std::string& s, int size_px) { return m_font.measure(s, size_px); }

  /// Reads the GL buffer, downsamples it and draws the queued text.
  Image finish();

 private:
  void segmentQuad(Point a, Point b, double w);
  void disc(Point c, double radius);

  struct TextItem {
    std::string s;
    double x, y;
    int size;
    Rgb c;
    HAlign h;
    VAlign v;
    bool vertical;
  };
  int m_width;
  int m_height;
  int m_ss;
  OffscreenContext m_gl;
  Font m_font;
  std::vector<TextItem> m_texts;
};

/// "Nice" tick values (1, 2, 2.5 or 5 times a power of ten) inside [lo, hi], about `target` of
/// them.
std::vector<double> niceTicks(double lo, double hi, int target = 6);
/// Tick label of v for ticks spaced `step` apart: just enough decimals, a real minus sign.
std::string tickLabel(double v, double step);

/// A 2D data frame: maps data (x, y) into the pixel rectangle `frame` (y up on screen).
struct Axes {
  PixelRect frame;  ///< plot area [px]
  double x0 = 0.0;  ///< data x at the left edge
  double x1 = 1.0;  ///< data x at the right edge
  double y0 = 0.0;  ///< data y at the bottom edge
  double y1 = 1.0;  ///< data y at the top edge
  double px(double x) const { return frame.left + (x - x0) / (x1 - x0) * frame.width(); }  ///< [px]
  double py(double y) const {
    return frame.bottom - (y - y0) / (y1 - y0) * frame.height();
  }  ///< [px]
};

/// Style shared by the figures (sizes in final pixels).
struct PlotStyle {
  int tick_font = 26;          ///< tick label size [px]
  int label_font = 30;         ///< axis label size [px]
  int title_font = 32;         ///< panel title size [px]
  double frame_width = 2.0;    ///< axes frame line [px]
  double tick_length = 9.0;    ///< [px]
  Rgb ink = {30, 30, 30};      ///< frame, ticks and text
  Rgb grid = {226, 226, 226};  ///< grid lines
};

/// Light grid lines at the ticks (draw before the data).
void drawGrid(Canvas& cv, const Axes& ax, const std::vector<double>& xticks,
              const std::vector<double>& yticks, const PlotStyle& st = {});
/// Draws the frame, outward ticks at xticks/yticks, their labels (x labels only if x_labels) and
/// the axis labels (empty for none).
void drawAxes(Canvas& cv, const Axes& ax, const std::vector<double>& xticks,
              const std::vector<double>& yticks, bool x_labels, const std::string& xlabel,
              const std::string& ylabel, const PlotStyle& st = {});

/// Vertical colour bar in `r` [px] (its height rounded to whole pixels): the bottom pixel row is
/// the map's start viridis(0), the top row its end viridis(1); ticks and `label` on the right.
void drawColorBar(Canvas& cv, const PixelRect& r, const ColorScale& scale, const std::string& label,
                  const PlotStyle& st = {});

}  // namespace subgrade::render
