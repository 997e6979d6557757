#pragma once
/// An OSMesa off-screen OpenGL context (legacy fixed-function GL, no display, no GPU).
#include <cstdint>
#include <memory>
#include <vector>

#include "render/image.hpp"

namespace subgrade::render {

/// An OSMesa RGBA context with a depth buffer, current while alive (a per-thread context and buffer
/// are reused by consecutive instances; one made while another is alive gets its own).
class OffscreenContext {
 public:
  /// A width x height [px] context, made current; throws IoError if OSMesa cannot provide it.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return m_width; }    ///< [px]
  int height() const { return m_height; }  ///< [px]
  /// GL window row [px] of the figure's bottom row. The figure sits in the upper-left corner of a
  /// possibly larger reused buffer, where llvmpipe (origin top-left inside) rasterizes it
  /// identically whatever the buffer's height: add this to every glViewport / glScissor y.
  int yOffset() const;
  /// Finishes GL and returns the colour buffer, row 0 at the top.
  Image read() const;
  /// Finishes GL and returns the colour buffer box-filtered down by `factor` (a divisor of both
  /// sizes).
  Image readDownsampled(int factor) const;

 private:
  struct Impl;
  int m_width;
  int m_height;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace subgrade::render
