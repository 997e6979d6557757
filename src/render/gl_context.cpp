#include "render/gl_context.hpp"

#include <GL/osmesa.h>

#include <algorithm>

#include "core/error.hpp"

namespace subgrade::render {

namespace {
// One OSMesa context and colour buffer per thread, reused by consecutive figures that fit in it
// (remade at the new size when one does not): allocating and page-faulting a fresh 100+ MB of
// buffers per figure costs more than rendering a small one. Deliberately
// never destroyed (reachable from a static, so not a leak), which keeps it clear of Mesa's own
// teardown order at exit.
struct CachedContext {
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;
  int width = 0;   // size the context was made current with [px]; a smaller figure uses its
  int height = 0;  // upper-left part, so that Mesa keeps its depth buffer
  bool in_use = false;
};
thread_local CachedContext* t_cache = nullptr;
}  // namespace

struct OffscreenContext::Impl {
  CachedContext* owned =
      nullptr;                    // a context of its own (another one was alive), destroyed with it
  CachedContext* used = nullptr;  // the one in use, cached or owned
};

OffscreenContext::OffscreenContext(int width, int height)
    : m_width(width), m_height(height), m_impl(std::make_unique<Impl>()) {
  SUBGRADE_ASSERT(width > 0 && height > 0, "context size must be positive");
  if (t_cache == nullptr) t_cache = new CachedContext();
  CachedContext* c = t_cache;
  if (c->in_use) {
    m_impl->owned = new CachedContext();
    c = m_impl->owned;
  }
  if (c->width < width || c->height < height) {
    // Too small: a new context at exactly this size. Growing the old one in place kept Mesa's
    // buffers of every size used: rendering the paper preset's figures peaked at 512 MB that way,
    // 401 MB remaking it at the union of the sizes and 359 MB at each figure's own size
    // (`/usr/bin/time -v plate-load render`), for 3 s more on the 10 s.
    if (c->ctx != nullptr) OSMesaDestroyContext(c->ctx);
    c->ctx = nullptr;
    std::vector<std::uint8_t>().swap(c->buffer);  // freed before the new one is allocated
    c->width = width;
    c->height = height;
    c->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  }
  if (c->ctx == nullptr) {
    c->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (c->ctx == nullptr) {
      delete m_impl->owned;
      throw IoError("OSMesa: cannot create an off-screen context");
    }
  }
  if (!OSMesaMakeCurrent(c->ctx, c->buffer.data(), GL_UNSIGNED_BYTE, c->width, c->height)) {
    if (m_impl->owned != nullptr) {
      OSMesaDestroyContext(c->ctx);
      delete m_impl->owned;
    }
    throw IoError("OSMesa: cannot make a " + std::to_string(width) + " x " +
                  std::to_string(height) + " px buffer current");
  }
  c->in_use = true;
  m_impl->used = c;
  glViewport(0, yOffset(), width, height);
}

int OffscreenContext::yOffset() const { return m_impl->used->height - m_height; }

OffscreenContext::~OffscreenContext() {
  if (!m_impl || m_impl->used == nullptr) return;
  if (m_impl->owned != nullptr) {
    OSMesaDestroyContext(m_impl->owned->ctx);
    delete m_impl->owned;
  } else {
    m_impl->used->in_use = false;
  }
}

Image OffscreenContext::read() const { return readDownsampled(1); }

Image OffscreenContext::readDownsampled(int factor) const {
  SUBGRADE_ASSERT(factor >= 1 && m_width % factor == 0 && m_height % factor == 0,
                  "buffer size must be a multiple of the downsampling factor");
  glFinish();
  const int w = m_width / factor, h = m_height / factor;
  Image img(w, h);
  auto& out = img.bytes();
  // RGBA, bottom row first (OSMesa's Y-up default); the figure is the upper-left m_width x
  // m_height.
  const std::uint8_t* in = m_impl->used->buffer.data();
  const std::size_t stride = static_cast<std::size_t>(m_impl->used->width) * 4;
  const int n = factor * factor;
  std::vector<int> sum(static_cast<std::size_t>(w) * 3);
  for (int y = 0; y < h; ++y) {
    std::fill(sum.begin(), sum.end(), 0);
    for (int sy = 0; sy < factor; ++sy) {
      const std::size_t row =
          static_cast<std::size_t>(m_impl->used->height - 1 - (y * factor + sy)) * stride;
      for (int x = 0; x < m_width; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x) * 4;
        const std::size_t o = static_cast<std::size_t>(x / factor) * 3;
        sum[o] += in[i];
        sum[o + 1] += in[i + 1];
        sum[o + 2] += in[i + 2];
      }
    }
    // Integer rounding keeps a uniform block exactly its colour (tile colours are tested exactly).
    const std::size_t dst = static_cast<std::size_t>(y) * w * 3;
    for (std::size_t k = 0; k < sum.size(); ++k)
      out[dst + k] = static_cast<std::uint8_t>((sum[k] + n / 2) / n);
  }
  return img;
}

}  // namespace subgrade::render
