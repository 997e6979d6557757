#include "render/image.hpp"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <fstream>

#include "core/error.hpp"

namespace subgrade::render {

Image::Image(int width, int height, Rgb fill) : m_width(width), m_height(height) {
  SUBGRADE_ASSERT(width > 0 && height > 0, "image size must be positive");
  m_data.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < m_data.size(); i += 3) {
    m_data[i] = fill.r;
    m_data[i + 1] = fill.g;
    m_data[i + 2] = fill.b;
  }
}

Rgb Image::at(int x, int y) const {
  SUBGRADE_ASSERT(x >= 0 && y >= 0 && x < m_width && y < m_height, "pixel index outside the image");
  const std::size_t i = (static_cast<std::size_t>(y) * m_width + x) * 3;
  return {m_data[i], m_data[i + 1], m_data[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= m_width || y >= m_height) return;
  const std::size_t i = (static_cast<std::size_t>(y) * m_width + x) * 3;
  m_data[i] = c.r;
  m_data[i + 1] = c.g;
  m_data[i + 2] = c.b;
}

void Image::blend(int x, int y, Rgb c, double alpha) {
  if (x < 0 || y < 0 || x >= m_width || y >= m_height || alpha <= 0.0) return;
  if (alpha >= 1.0) {
    set(x, y, c);
    return;
  }
  const std::size_t i = (static_cast<std::size_t>(y) * m_width + x) * 3;
  const auto mix = [alpha](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>(std::lround(dst + (src - dst) * alpha));
  };
  m_data[i] = mix(m_data[i], c.r);
  m_data[i + 1] = mix(m_data[i + 1], c.g);
  m_data[i + 2] = mix(m_data[i + 2], c.b);
}

bool Image::hasPixelOtherThan(Rgb c) const {
  for (std::size_t i = 0; i < m_data.size(); i += 3) {
    if (m_data[i] != c.r || m_data[i + 1] != c.g || m_data[i + 2] != c.b) return true;
  }
  return false;
}

Image downsample(const Image& src, int factor) {
  SUBGRADE_ASSERT(factor >= 1, "downsampling factor must be at least 1");
  SUBGRADE_ASSERT(src.width() % factor == 0 && src.height() % factor == 0,
                  "image size must be a multiple of the downsampling factor");
  if (factor == 1) return src;
  Image out(src.width() / factor, src.height() / factor);
  const auto& in = src.bytes();
  auto& dst = out.bytes();
  const int n = factor * factor;
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      int sum[3] = {0, 0, 0};
      for (int sy = 0; sy < factor; ++sy) {
        const std::size_t row =
            (static_cast<std::size_t>(y * factor + sy) * src.width() + x * factor) * 3;
        for (int sx = 0; sx < factor * 3; sx += 3) {
          sum[0] += in[row + sx];
          sum[1] += in[row + sx + 1];
          sum[2] += in[row + sx + 2];
        }
      }
      const std::size_t o = (static_cast<std::size_t>(y) * out.width() + x) * 3;
      // Integer rounding keeps a uniform block exactly its colour (tile colours are tested
      // exactly).
      for (int c = 0; c < 3; ++c) dst[o + c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

namespace {
void pngWriteToVector(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}
void pngFlush(png_structp) {}

// libpng reports errors by longjmp; nothing with a destructor lives between setjmp and the writes.
bool encodeInto(const Image& img, std::vector<std::uint8_t>& out, png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, pngWriteToVector, pngFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width()),
               static_cast<png_uint_32>(img.height()), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  const std::uint8_t* data = img.bytes().data();
  const std::size_t stride = static_cast<std::size_t>(img.width()) * 3;
  for (int y = 0; y < img.height(); ++y)
    png_write_row(png, data + static_cast<std::size_t>(y) * stride);
  png_write_end(png, nullptr);
  return true;
}
}  // namespace

std::vector<std::uint8_t> encodePng(const Image& img) {
  SUBGRADE_ASSERT(img.width() > 0 && img.height() > 0, "cannot encode an empty image");
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) throw IoError("libpng: cannot create a write struct");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw IoError("libpng: cannot create an info struct");
  }
  const bool ok = encodeInto(img, out, png, info);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw IoError("libpng: PNG encoding failed");
  return out;
}

void writePng(const Image& img, const std::filesystem::path& path) {
  const auto bytes = encodePng(img);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw IoError("cannot open " + path.string() + " for writing");
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw IoError("cannot write " + path.string());
}

}  // namespace subgrade::render
