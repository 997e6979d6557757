#pragma once
/// Text through FreeType (anti-aliased coverage composited onto an Image).
#include <filesystem>
#include <memory>
#include <string>

#include "render/image.hpp"

namespace subgrade::render {

/// The font every figure uses (Debian fonts-dejavu-core).
inline const std::filesystem::path kDefaultFontPath =
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Horizontal anchor of a text's reference point.
enum class HAlign { Left, Center, Right };
/// Vertical anchor: top of the capitals, their middle, the baseline.
enum class VAlign { Top, Middle, Baseline };

/// Width [px] and height above / below the baseline [px] of a laid-out string.
struct TextExtent {
  int width = 0;    ///< advance width [px]
  int ascent = 0;   ///< pixels above the baseline [px]
  int descent = 0;  ///< pixels below the baseline [px]
};

/// A FreeType face. Strings are UTF-8; "_{...}" sets a subscript and "^{...}" a superscript.
class Font {
 public:
  /// Loads the face at `path`; throws IoError if FreeType cannot open it.
  explicit Font(const std::filesystem::path& path = kDefaultFontPath);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Extent of `text` at a pixel size of `size_px` [px per em].
  TextExtent measure(const std::string& text, int size_px);
  /// Draws `text` with its anchor at (x, y) [px]; `vertical` turns it 90 degrees counter-clockwise
  /// (read bottom to top), and then (x, y) is the centre of the text.
  void draw(Image& img, const std::string& text, double x, double y, int size_px, Rgb color,
            HAlign h = HAlign::Left, VAlign v = VAlign::Baseline, bool vertical = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace subgrade::render
