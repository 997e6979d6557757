#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace subgrade::render {

namespace {

struct Run {
  std::u32string text;
  int shift = 0;  // 0 normal, -1 subscript, +1 superscript
};

std::u32string decodeUtf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    char32_t cp = 0;
    int extra = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      cp = c & 0x1F;
      extra = 1;
    } else if ((c & 0xF0) == 0xE0) {
      cp = c & 0x0F;
      extra = 2;
    } else {
      cp = c & 0x07;
      extra = 3;
    }
    ++i;
    for (int k = 0; k < extra && i < s.size(); ++k, ++i)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i]) & 0x3F);
    out.push_back(cp);
  }
  return out;
}

std::vector<Run> splitRuns(const std::string& text) {
  const std::u32string s = decodeUtf8(text);
  std::vector<Run> runs(1);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((s[i] == U'_' || s[i] == U'^') && i + 1 < s.size() && s[i + 1] == U'{') {
      const auto close = s.find(U'}', i + 2);
      if (close != std::u32string::npos) {
        runs.push_back({s.substr(i + 2, close - i - 2), s[i] == U'_' ? -1 : 1});
        runs.push_back({});
        i = close;
        continue;
      }
    }
    runs.back().text.push_back(s[i]);
  }
  return runs;
}

}  // namespace

struct Font::Impl {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;

  // Coverage bitmap of a laid-out string: origin (left end of the baseline) at (origin_x,
  // origin_y).
  struct Coverage {
    int width = 0, height = 0, origin_x = 0, origin_y = 0, advance = 0;
    std::vector<std::uint8_t> a;
  };

  void setSize(int px) {
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(px, 1))) != 0) {
      throw IoError("FreeType: cannot set a pixel size of " + std::to_string(px));
    }
  }

  struct Placed {
    int x, y, w, h, pitch;
    std::vector<std::uint8_t> bits;
  };

  Coverage layout(const std::string& text, int size_px) {
    std::vector<Placed> glyphs;
    int pen = 0;
    for (const Run& run : splitRuns(text)) {
      const int px = run.shift == 0 ? size_px : static_cast<int>(std::lround(size_px * 0.72));
      const int rise = run.shift == 0
                           ? 0
                           : (run.shift < 0 ? -static_cast<int>(std::lround(size_px * 0.2))
                                            : static_cast<int>(std::lround(size_px * 0.38)));
      setSize(px);
      FT_UInt prev = 0;
      for (char32_t cp : run.text) {
        const FT_UInt gi = FT_Get_Char_Index(face, cp);
        if (prev != 0 && gi != 0 && FT_HAS_KERNING(face)) {
          FT_Vector k;
          FT_Get_Kerning(face, prev, gi, FT_KERNING_DEFAULT, &k);
          pen += static_cast<int>(k.x >> 6);
        }
        if (FT_Load_Glyph(face, gi, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) continue;
        const FT_GlyphSlot g = face->glyph;
        Placed p{pen + g->bitmap_left,
                 rise + g->bitmap_top,
                 static_cast<int>(g->bitmap.width),
                 static_cast<int>(g->bitmap.rows),
                 g->bitmap.pitch,
                 {}};
        p.bits.assign(g->bitmap.buffer,
                      g->bitmap.buffer + static_cast<std::size_t>(std::abs(p.pitch)) * p.h);
        glyphs.push_back(std::move(p));
        pen += static_cast<int>(g->advance.x >> 6);
        prev = gi;
      }
    }
    Coverage c;
    c.advance = pen;
    int x0 = 0, x1 = pen, top = 0, bottom = 0;  // top: max rows above baseline, bottom: max below
    for (const auto& g : glyphs) {
      x0 = std::min(x0, g.x);
      x1 = std::max(x1, g.x + g.w);
      top = std::max(top, g.y);
      bottom = std::max(bottom, g.h - g.y);
    }
    c.width = x1 - x0;
    c.height = top + bottom;
    c.origin_x = -x0;
    c.origin_y = top;
    c.a.assign(static_cast<std::size_t>(std::max(c.width, 0)) * std::max(c.height, 0), 0);
    for (const auto& g : glyphs) {
      for (int r = 0; r < g.h; ++r) {
        for (int col = 0; col < g.w; ++col) {
          const int X = c.origin_x + g.x + col;
          const int Y = c.origin_y - g.y + r;
          if (X < 0 || Y < 0 || X >= c.width || Y >= c.height) continue;
          auto& dst = c.a[static_cast<std::size_t>(Y) * c.width + X];
          dst = std::max(dst, g.bits[static_cast<std::size_t>(r) * std::abs(g.pitch) + col]);
        }
      }
    }
    return c;
  }
};

Font::Font(const std::filesystem::path& path) : m_impl(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&m_impl->lib) != 0) throw IoError("FreeType: cannot initialise the library");
  if (FT_New_Face(m_impl->lib, path.c_str(), 0, &m_impl->face) != 0) {
    FT_Done_FreeType(m_impl->lib);
    m_impl->lib = nullptr;
    throw IoError("FreeType: cannot open the font " + path.string());
  }
}

Font::~Font() {
  if (m_impl->face != nullptr) FT_Done_Face(m_impl->face);
  if (m_impl->lib != nullptr) FT_Done_FreeType(m_impl->lib);
}

TextExtent Font::measure(const std::string& text, int size_px) {
  const auto c = m_impl->layout(text, size_px);
  return {c.advance, c.origin_y, c.height - c.origin_y};
}

void Font::draw(Image& img, const std::string& text, double x, double y, int size_px, Rgb color,
                HAlign h, VAlign v, bool vertical) {
  const auto c = m_impl->layout(text, size_px);
  if (c.width <= 0 || c.height <= 0) return;
  // Capital height of DejaVu Sans is 0.729 em: anchors refer to capitals, not to the tallest glyph.
  const double cap = 0.729 * size_px;
  if (!vertical) {
    double left = x - c.origin_x;
    if (h == HAlign::Center) left -= c.advance / 2.0;
    if (h == HAlign::Right) left -= c.advance;
    double baseline = y;
    if (v == VAlign::Top) baseline = y + cap;
    if (v == VAlign::Middle) baseline = y + cap / 2.0;
    const int ox = static_cast<int>(std::lround(left));
    const int oy = static_cast<int>(std::lround(baseline)) - c.origin_y;
    for (int r = 0; r < c.height; ++r) {
      for (int col = 0; col < c.width; ++col) {
        const auto a = c.a[static_cast<std::size_t>(r) * c.width + col];
        if (a != 0) img.blend(ox + col, oy + r, color, a / 255.0);
      }
    }
    return;
  }
  // Turned 90 degrees counter-clockwise: column col of the text becomes row (height - col) of the
  // image.
  const double cx = x, cy = y;
  const double text_mid_x =
      c.origin_x + c.advance / 2.0;                  // centre of the advance box (in text coords)
  const double text_mid_y = c.origin_y - cap / 2.0;  // middle of the capitals
  for (int r = 0; r < c.height; ++r) {
    for (int col = 0; col < c.width; ++col) {
      const auto a = c.a[static_cast<std::size_t>(r) * c.width + col];
      if (a == 0) continue;
      const double X = cx + (r - text_mid_y);
      const double Y = cy - (col - text_mid_x);
      img.blend(static_cast<int>(std::lround(X)), static_cast<int>(std::lround(Y)), color,
                a / 255.0);
    }
  }
}

}  // namespace subgrade::render
