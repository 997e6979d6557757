#pragma once
/// What the figures share (internal to render/): the palette, number formatting, the sampled
/// curve of a series, and the legacy-GL helpers that draw lit spheres.
#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/result_files.hpp"

namespace subgrade::render::detail {

inline constexpr int kSupersample = 3;  // 3 x 3 samples per pixel, box-filtered

inline const Rgb kInk{30, 30, 30};
inline const Rgb kDemColor{31, 78, 140};   // dark blue, dashed
inline const Rgb kRefColor{242, 142, 43};  // orange, wide solid
inline const Rgb kShade{90, 120, 200};     // zoom window marker
inline const Rgb kTileFill{214, 214, 214};
inline const Rgb kTileEdge{95, 95, 95};
inline const Rgb kWallFill{190, 190, 190};
inline const Rgb kPlateFill{120, 128, 140};

/// printf-style formatting of one number.
std::string fmt(const char* f, double v);

/// Euclidean length of a 3-vector.
double norm3(const std::array<double, 3>& a);

/// The points of series (t, y scale) inside [t0, t1] on the axes, with one sample either side of
/// the window so the line runs to the frame.
std::vector<Point> curve(const Axes& ax, const std::vector<double>& t, const std::vector<double>& y,
                         double scale, double t0, double t1);

/// Unit sphere as a display list (normals = positions), lat-long tessellation.
GLuint sphereList(int slices, int stacks);

/// One directional light in eye space, coloured material, depth test, smooth shading.
void setupLight(const std::array<float, 4>& dir, float ambient, float diffuse, float specular);

/// The display list `list` scaled to radius r at centre c [m].
void drawSphere(GLuint list, const std::array<double, 3>& c, double r);

/// Rasterises what has been drawn every `every` spheres (bounds Mesa's memory; see the .cpp).
void flushEvery(std::size_t k, std::size_t every = 512);

}  // namespace subgrade::render::detail
