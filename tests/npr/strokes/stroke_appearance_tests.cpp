// How strokes are drawn: anti-aliased coverage, width and colour per level, compositing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "level_maps.h"
#include "npr/stroke_pass.h"

namespace npr {
namespace {

using testing::LevelMap;

struct Image {
  Image(int w, int h, float r, float g, float b, float a) : width(w), height(h), pixels(std::size_t(w) * h * 4) {
    for (std::size_t i = 0; i < pixels.size(); i += 4) {
      pixels[i] = r; pixels[i + 1] = g; pixels[i + 2] = b; pixels[i + 3] = a;
    }
  }
  RgbaImageView view() { return {pixels.data(), width, height}; }
  const float* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * 4]; }
  double sumAlpha() const {
    double s = 0;
    for (std::size_t i = 3; i < pixels.size(); i += 4) s += pixels[i];
    return s;
  }
  int width, height;
  std::vector<float> pixels;
};

StrokeStyle styleWithWidth(float width) {
  StrokeStyle style;
  style.levels.resize(1);
  style.levels[0].width = width;
  return style;
}

Stroke straightStroke(double x0, double y0, double x1, double y1, float width) {
  Stroke s;
  s.start = {x0, y0};
  s.end = {x1, y1};
  s.control = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  s.width = width;
  return s;
}

// Over a transparent black image, an opaque stroke leaves its coverage in the alpha channel.
double coverageSum(const Stroke& s, int w = 120, int h = 40) {
  Image image(w, h, 0, 0, 0, 0);
  drawStrokes({s}, styleWithWidth(s.width), image.view());
  return image.sumAlpha();
}

TEST(StrokeDrawing, TheCoverageOfAHorizontalOnePixelStrokeSumsToAboutItsLength) {
  const double length = 60.0;
  const double sum = coverageSum(straightStroke(20.3, 20.5, 20.3 + length, 20.5, 1.0f));
  EXPECT_NEAR(sum, length, 1.2);  // the round caps add about 1 pixel
  // Per unit of length the coverage is exactly the width, wherever the stroke lies on the grid.
  const double shorter = coverageSum(straightStroke(20.3, 20.5, 20.3 + length / 2, 20.5, 1.0f));
  EXPECT_NEAR(sum - shorter, length / 2, 0.05);
  const double offGrid = coverageSum(straightStroke(20.3, 20.0, 20.3 + length, 20.0, 1.0f));
  EXPECT_NEAR(offGrid, sum, 0.05);
}

TEST(StrokeDrawing, CoveragePerUnitLengthEqualsTheWidthAlsoForFractionalAndThickStrokes) {
  for (float width : {0.5f, 1.5f, 3.0f}) {
    const double a = coverageSum(straightStroke(20.3, 20.2, 80.3, 20.2, width));
    const double b = coverageSum(straightStroke(20.3, 20.2, 50.3, 20.2, width));
    EXPECT_NEAR((a - b) / 30.0, width, 0.01) << "width " << width;
  }
}

TEST(StrokeDrawing, AStrokeCoversAboutAsMuchAtAnyAngle) {
  // Point-sampled coverage aliases a little (worst at 45 degrees, where every column samples
  // the profile at the same phase); it stays within 3% of the horizontal stroke's.
  const double l = 40.0;
  const double horizontal = coverageSum(straightStroke(20, 20.5, 20 + l, 20.5, 2.0f), 80, 80);
  for (double degrees = 5; degrees <= 90; degrees += 5) {
    const double a = degrees * 3.14159265358979 / 180;
    const double turned = coverageSum(straightStroke(20, 20, 20 + l * std::cos(a), 20 + l * std::sin(a), 2.0f), 80, 80);
    EXPECT_NEAR(turned, horizontal, 0.03 * horizontal) << degrees << " degrees";
  }
}

TEST(StrokeDrawing, PixelsFarFromEveryStrokeAreLeftAlone) {
  Image image(60, 60, 0.2f, 0.3f, 0.4f, 1.0f);
  const LevelMap map = LevelMap(60, 60).disc(30, 30, 10, 1);
  applyStrokePass(map.view(), styleWithWidth(2.0f), image.view());
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x) {
      const double r = std::hypot(x + 0.5 - 30, y + 0.5 - 30);
      if (std::abs(r - 10) < 5) continue;
      EXPECT_EQ(image.at(x, y)[0], 0.2f);
      EXPECT_EQ(image.at(x, y)[3], 1.0f);
    }
}

// Level 1: a black 1-pixel line around a big rectangle; level 2: a red 3-pixel line around an
// inner one, on white. Across a vertical edge the darkening adds up to the level's width.
TEST(StrokeDrawing, EachLevelIsDrawnWithItsOwnColourAndWidth) {
  LevelMap map(100, 100);
  map.rectangle(10, 10, 89, 89, 1).rectangle(40, 30, 59, 69, 2);
  StrokeStyle style;
  style.levels.resize(2);
  style.levels[0].colour = {0, 0, 0, 0, 0};
  style.levels[0].width = 1.0f;
  style.levels[1].colour = {1, 0, 0, 0, 0};
  style.levels[1].width = 3.0f;
  style.keep = 1.0;
  style.bend = 0.0;  // straight vertical strokes: a row crosses them at right angles
  Image image(100, 100, 1, 1, 1, 1);
  applyStrokePass(map.view(), style, image.view());
  for (int y = 35; y < 65; ++y) {
    double outer = 0, inner = 0;
    for (int x = 4; x < 17; ++x) outer += 1.0 - image.at(x, y)[0];   // black darkens red
    for (int x = 34; x < 47; ++x) inner += 1.0 - image.at(x, y)[1];  // red removes green
    EXPECT_NEAR(outer, 1.0, 0.1) << "row " << y;
    EXPECT_NEAR(inner, 3.0, 0.1) << "row " << y;
  }
  // Pixels under the middle of a level-2 stroke take its colour exactly.
  int fullyRed = 0;
  for (int y = 35; y < 65; ++y)
    for (int x = 34; x < 47; ++x) {
      const float* p = image.at(x, y);
      if (p[1] == 0.0f) {
        ++fullyRed;
        EXPECT_EQ(p[0], 1.0f);
        EXPECT_EQ(p[2], 0.0f);
      }
    }
  EXPECT_GT(fullyRed, 30);
}

TEST(StrokeDrawing, TransmitAndFilterLetTheBackgroundThroughAsPovRayDoes) {
  const Stroke s = straightStroke(10, 10.5, 50, 10.5, 3.0f);
  StrokeStyle style = styleWithWidth(3.0f);
  style.levels[0].colour = {1.0f, 0.5f, 0.0f, 0.2f, 0.3f};
  Image image(60, 20, 0.4f, 0.8f, 0.6f, 1.0f);
  drawStrokes({s}, style, image.view());
  const float* p = image.at(30, 10);  // fully covered
  const float bg[3] = {0.4f, 0.8f, 0.6f}, c[3] = {1.0f, 0.5f, 0.0f};
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(p[ch], (1 - 0.2f - 0.3f) * c[ch] + (0.2f * c[ch] + 0.3f) * bg[ch], 1e-6);
  EXPECT_FLOAT_EQ(p[3], 1.0f);
}

TEST(StrokeDrawing, OverATransparentBackgroundAStrokeKeepsItsColourAndGivesItsOpacity) {
  StrokeStyle style = styleWithWidth(3.0f);
  style.levels[0].colour = {0.2f, 0.4f, 0.6f, 0.0f, 0.5f};
  Image image(60, 20, 0, 0, 0, 0);
  drawStrokes({straightStroke(10, 10.5, 50, 10.5, 3.0f)}, style, image.view());
  const float* p = image.at(30, 10);
  EXPECT_NEAR(p[0], 0.2f, 1e-6);
  EXPECT_NEAR(p[1], 0.4f, 1e-6);
  EXPECT_NEAR(p[2], 0.6f, 1e-6);
  EXPECT_NEAR(p[3], 0.5f, 1e-6);
}

TEST(StrokeDrawing, JointsOfOneLevelAreNotBlendedTwice) {
  // Two half-transparent strokes meeting end to end: the shared joint is no darker than the
  // middle of either stroke.
  StrokeStyle style = styleWithWidth(3.0f);
  style.levels[0].colour = {0, 0, 0, 0, 0.5f};
  Image image(80, 20, 1, 1, 1, 1);
  drawStrokes({straightStroke(10, 10.5, 40, 10.5, 3.0f), straightStroke(40, 10.5, 70, 10.5, 3.0f)}, style,
              image.view());
  EXPECT_FLOAT_EQ(image.at(39, 10)[0], image.at(25, 10)[0]);
  EXPECT_FLOAT_EQ(image.at(25, 10)[0], 0.5f);
}

TEST(StrokeDrawing, DroppedStrokesAreNotDrawn) {
  Stroke s = straightStroke(10, 10.5, 50, 10.5, 2.0f);
  s.kept = false;
  EXPECT_EQ(coverageSum(s), 0.0);
}

TEST(StrokeDrawing, TheSameMapAndStyleGiveTheSamePixels) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  StrokeStyle style;
  style.levels = {{{0.05f, 0.05f, 0.05f, 0, 0}, 1.0f}, {{0.2f, 0.2f, 0.2f, 0, 0}, 2.0f},
                  {{0.3f, 0.3f, 0.3f, 0, 0}, 2.0f}, {{0.4f, 0.4f, 0.4f, 0, 0}, 3.0f}};
  Image a(320, 240, 1, 1, 1, 1), b(320, 240, 1, 1, 1, 1);
  applyStrokePass(map.view(), style, a.view());
  applyStrokePass(map.view(), style, b.view());
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, Image(320, 240, 1, 1, 1, 1).pixels);
}

}  // namespace
}  // namespace npr
