#pragma once
/// RGB8 image buffer, box-filter downsampling and deterministic PNG encoding (libpng).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace subgrade::render {

/// One 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0;  ///< red [0, 255]
  std::uint8_t g = 0;  ///< green [0, 255]
  std::uint8_t b = 0;  ///< blue [0, 255]
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// A width x height RGB image, row 0 at the top.
class Image {
 public:
  Image() = default;
  /// A width x height [px] image filled with `fill`.
  Image(int width, int height, Rgb fill = {255, 255, 255});

  int width() const { return m_width; }    ///< [px]
  int height() const { return m_height; }  ///< [px]
  /// Pixel at column x, row y [px] (row 0 at the top); asserts the index is inside.
  Rgb at(int x, int y) const;
  /// Sets pixel (x, y) [px]; ignored outside the image.
  void set(int x, int y, Rgb c);
  /// Mixes `c` into pixel (x, y) [px] with coverage alpha in [0, 1]; ignored outside the image.
  void blend(int x, int y, Rgb c, double alpha);
  /// Raw bytes, RGB interleaved, row-major from the top row.
  const std::vector<std::uint8_t>& bytes() const { return m_data; }
  std::vector<std::uint8_t>& bytes() { return m_data; }
  /// True if any pixel differs from `c`.
  bool hasPixelOtherThan(Rgb c) const;

 private:
  int m_width = 0;
  int m_height = 0;
  std::vector<std::uint8_t> m_data;
};

/// Box-filter downsampling by an integer factor (anti-aliasing of a supersampled render); width and
/// height must be multiples of `factor`.
Image downsample(const Image& src, int factor);

/// Encodes as an 8-bit RGB PNG with no time or text chunks: the same image gives the same bytes.
std::vector<std::uint8_t> encodePng(const Image& img);

/// Writes encodePng(img) to `path`; throws IoError if the file cannot be written.
void writePng(const Image& img, const std::filesystem::path& path);

}  // namespace subgrade::render
