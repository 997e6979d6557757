#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace subgrade::render {

namespace {
constexpr double kViridis[kViridisSize][3] = {
#include "render/viridis_table.inc"
};

std::uint8_t toByte(double c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}
}  // namespace

std::array<double, 3> viridisEntry(int k) {
  SUBGRADE_ASSERT(k >= 0 && k < kViridisSize, "viridis index outside 0..255");
  return {kViridis[k][0], kViridis[k][1], kViridis[k][2]};
}

Rgb viridis(double s) {
  if (!(s >= 0.0)) s = 0.0;  // also catches NaN
  if (s > 1.0) s = 1.0;
  const double pos = s * (kViridisSize - 1);
  const int k = std::min(static_cast<int>(pos), kViridisSize - 2);
  const double f = pos - k;
  const auto mix = [&](int c) {
    return kViridis[k][c] + (kViridis[k + 1][c] - kViridis[k][c]) * f;
  };
  return {toByte(mix(0)), toByte(mix(1)), toByte(mix(2))};
}

ColorScale::ColorScale(double lo, double hi) : m_lo(lo), m_hi(hi > lo ? hi : lo + 1.0) {}

double ColorScale::normalized(double v) const {
  return std::clamp((v - m_lo) / (m_hi - m_lo), 0.0, 1.0);
}

}  // namespace subgrade::render
