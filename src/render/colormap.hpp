#pragma once
/// The viridis colour map (perceptually uniform) and a linear value-to-colour scale.
#include <array>

#include "render/image.hpp"

namespace subgrade::render {

/// Number of entries of the viridis table.
inline constexpr int kViridisSize = 256;

/// Entry k (0..255) of the viridis table, sRGB components in [0, 1].
std::array<double, 3> viridisEntry(int k);

/// Viridis at s in [0, 1] (clamped; NaN maps to 0): linear between table entries, rounded to 8
/// bits.
Rgb viridis(double s);

/// Maps values linearly from [lo, hi] (any unit) onto viridis [0, 1], clamping outside.
class ColorScale {
 public:
  /// Scale over [lo, hi]; hi <= lo is widened to [lo, lo + 1] so that a constant field still maps.
  ColorScale(double lo, double hi);
  double lo() const { return m_lo; }  ///< value at the map's start (unit of the data)
  double hi() const { return m_hi; }  ///< value at the map's end (unit of the data)
  /// Position in [0, 1] of value v on the map.
  double normalized(double v) const;
  /// Colour of value v.
  Rgb operator()(double v) const { return viridis(normalized(v)); }

 private:
  double m_lo;
  double m_hi;
};

}  // namespace subgrade::render
