#include "render/image.hpp"

#include <gtest/gtest.h>

#include <string>

using subgrade::render::downsample;
using subgrade::render::encodePng;
using subgrade::render::Image;
using subgrade::render::Rgb;

namespace {
bool contains(const std::vector<std::uint8_t>& bytes, const std::string& tag) {
  return std::search(bytes.begin(), bytes.end(), tag.begin(), tag.end()) != bytes.end();
}
}  // namespace

TEST(Image, DownsampleKeepsUniformBlocksExactAndAveragesMixedOnes) {
  Image img(6, 3, {255, 255, 255});
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) img.set(x, y, {10, 20, 30});
  }
  img.set(3, 0, {0, 0, 0});  // one black sample out of nine in the right block
  const Image out = downsample(img, 3);
  ASSERT_EQ(out.width(), 2);
  ASSERT_EQ(out.height(), 1);
  EXPECT_EQ(out.at(0, 0), (Rgb{10, 20, 30}));
  // (8 * 255 + 0) / 9 = 226.67 -> 227 (rounded box filter).
  EXPECT_EQ(out.at(1, 0), (Rgb{227, 227, 227}));
}

TEST(Image, BlendMixesByCoverage) {
  Image img(1, 1, {200, 100, 0});
  img.blend(0, 0, {0, 200, 100}, 0.5);
  EXPECT_EQ(img.at(0, 0), (Rgb{100, 150, 50}));
}

TEST(Image, PngIsDeterministicRgbWithoutTimeOrTextChunks) {
  Image img(7, 5, {255, 255, 255});
  img.set(3, 2, {1, 2, 3});
  const auto a = encodePng(img);
  const auto b = encodePng(img);
  EXPECT_EQ(a, b);
  ASSERT_GT(a.size(), 33u);
  EXPECT_EQ(a[1], 'P');
  EXPECT_EQ(a[2], 'N');
  EXPECT_EQ(a[3], 'G');
  // IHDR width and height, big-endian, at bytes 16..23.
  EXPECT_EQ(a[19], 7);
  EXPECT_EQ(a[23], 5);
  EXPECT_FALSE(contains(a, "tIME"));
  EXPECT_FALSE(contains(a, "tEXt"));
  img.set(0, 0, {0, 0, 0});
  EXPECT_NE(encodePng(img), a);
}
