#include "render/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>

using subgrade::render::ColorScale;
using subgrade::render::Rgb;
using subgrade::render::viridis;
using subgrade::render::viridisEntry;

TEST(Viridis, EndsAreThePublishedEndColours) {
  // matplotlib's viridis starts at #440154 and ends at #fde725.
  EXPECT_EQ(viridis(0.0), (Rgb{0x44, 0x01, 0x54}));
  EXPECT_EQ(viridis(1.0), (Rgb{0xfd, 0xe7, 0x25}));
  EXPECT_EQ(viridis(-3.0), viridis(0.0));
  EXPECT_EQ(viridis(7.0), viridis(1.0));
  EXPECT_EQ(viridis(std::nan("")), viridis(0.0));
}

TEST(Viridis, MiddleIsTheTableEntryAndLightnessRises) {
  // s = 128/255 hits entry 128 exactly (#21918c in the published table).
  EXPECT_EQ(viridis(128.0 / 255.0), (Rgb{0x21, 0x91, 0x8c}));
  // Perceptually ordered: luma increases monotonically along the map.
  double prev = -1.0;
  for (int k = 0; k < 256; ++k) {
    const auto e = viridisEntry(k);
    const double luma = 0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2];
    EXPECT_GT(luma, prev) << "entry " << k;
    prev = luma;
  }
}

TEST(ColorScale, MapsLinearlyAndClamps) {
  const ColorScale s(10.0, 30.0);
  EXPECT_DOUBLE_EQ(s.normalized(20.0), 0.5);
  EXPECT_DOUBLE_EQ(s.normalized(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.normalized(99.0), 1.0);
  EXPECT_EQ(s(30.0), viridis(1.0));
  const ColorScale flat(5.0, 5.0);  // widened to [5, 6]
  EXPECT_DOUBLE_EQ(flat.hi(), 6.0);
}
