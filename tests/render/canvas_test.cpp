#include "render/canvas.hpp"

#include <gtest/gtest.h>

using namespace subgrade::render;

TEST(NiceTicks, UsesRoundStepsInsideTheRange) {
  EXPECT_EQ(niceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = niceTicks(-0.93, 0.14, 5);
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.front(), -0.93);
  EXPECT_LE(t.back(), 0.14);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 0.25);  // 1.07 / 5 = 0.21 rounds up to 2.5 x 0.1
  EXPECT_TRUE(niceTicks(1.0, 1.0).empty());
}

TEST(TickLabel, HasJustEnoughDecimalsAndARealMinus) {
  EXPECT_EQ(tickLabel(0.5, 0.25), "0.50");
  EXPECT_EQ(tickLabel(-250.0, 250.0),
            "\u2212"
            "250");
  EXPECT_EQ(tickLabel(-0.0, 0.1), "0.0");
  EXPECT_EQ(tickLabel(0.475, 0.025), "0.475");
}

TEST(Canvas, FillsExactColoursAndDrawsLinesAndText) {
  Canvas cv(120, 80, 3);
  cv.fillRect({10, 10, 50, 40}, {12, 34, 56});
  cv.polyline({{60, 10}, {110, 70}}, 3.0, {200, 0, 0});
  cv.text("Ag 5", 60, 75, 14, {0, 0, 0});
  const Image img = cv.finish();
  ASSERT_EQ(img.width(), 120);
  ASSERT_EQ(img.height(), 80);
  // Inside the rectangle every sample has the fill: exact after the box filter.
  EXPECT_EQ(img.at(30, 25), (Rgb{12, 34, 56}));
  EXPECT_EQ(img.at(5, 5), (Rgb{255, 255, 255}));
  // On the line's middle (85, 40) red dominates.
  const Rgb mid = img.at(85, 40);
  EXPECT_GT(mid.r, 150);
  EXPECT_LT(mid.g, 100);
  // FreeType ink appears just above the baseline at y = 75, left of x = 100.
  bool ink = false;
  for (int y = 64; y < 76; ++y) {
    for (int x = 60; x < 100; ++x) ink = ink || img.at(x, y).r < 128;
  }
  EXPECT_TRUE(ink);
}

// Consecutive canvases reuse one GL context, remade when a canvas does not fit in it (wide, then
// tall, then small, then wide again): each must see only its own drawing, in its own corners.
TEST(Canvas, ConsecutiveCanvasesOfOtherShapesDrawOnlyTheirOwnPixels) {
  const int sizes[][2] = {{90, 30}, {30, 90}, {20, 20}, {90, 30}, {100, 100}};
  for (int k = 0; k < 5; ++k) {
    const int w = sizes[k][0], h = sizes[k][1];
    Canvas cv(w, h, 2);
    const Rgb c{static_cast<std::uint8_t>(40 * k), 100, 200};
    cv.fillRect({w - 5.0, h - 5.0, static_cast<double>(w), static_cast<double>(h)},
                c);  // bottom-right block
    const Image img = cv.finish();
    ASSERT_EQ(img.width(), w);
    ASSERT_EQ(img.height(), h);
    EXPECT_EQ(img.at(w - 1, h - 1), c) << "canvas " << k;
    EXPECT_EQ(img.at(w - 5, h - 5), c) << "canvas " << k;
    EXPECT_EQ(img.at(0, 0), (Rgb{255, 255, 255}))
        << "canvas " << k << ": drawing of an earlier one left";
    EXPECT_EQ(img.at(w - 6, h - 1), (Rgb{255, 255, 255})) << "canvas " << k;
    EXPECT_EQ(img.at(w - 1, h - 6), (Rgb{255, 255, 255})) << "canvas " << k;
  }
}
