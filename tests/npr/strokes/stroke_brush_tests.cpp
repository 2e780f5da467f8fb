// Stroke looks: taper, jitter, image brushes and the built-in pencil, ink and chalk.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "level_maps.h"
#include "npr/stroke_pass.h"

namespace npr {
namespace {

using testing::LevelMap;

// A transparent black image: after drawing an opaque stroke, alpha is its coverage.
struct Coverage {
  Coverage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * h * 4, 0.0f) {}
  RgbaImageView view() { return {pixels.data(), width, height}; }
  double at(int x, int y) const { return pixels[(std::size_t(y) * width + x) * 4 + 3]; }
  double column(int x) const {
    double s = 0;
    for (int y = 0; y < height; ++y) s += at(x, y);
    return s;
  }
  int width, height;
  std::vector<float> pixels;
};

StrokeStyle oneLevel(const StrokeLevelStyle& look) {
  StrokeStyle style;
  style.levels = {look};
  return style;
}

Stroke straight(double x0, double y0, double x1, double y1, float width) {
  Stroke s;
  s.start = {x0, y0};
  s.end = {x1, y1};
  s.control = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  s.width = width;
  return s;
}

Coverage draw(const Stroke& s, const StrokeLevelStyle& look, int w = 100, int h = 40) {
  Coverage c(w, h);
  drawStrokes({s}, oneLevel(look), c.view());
  return c;
}

// A brush whose coverage varies across the stroke only: row j of 16 has profile(j).
double profile(int row) { return 0.5 + 0.5 * std::sin(0.9 * row); }
std::shared_ptr<const BrushImage> stripedBrush(int width = 8) {
  std::vector<float> v;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < width; ++x) v.push_back(float(profile(y)));
  return std::make_shared<const BrushImage>(width, 16, v);
}

StrokeLevelStyle imageBrush(std::shared_ptr<const BrushImage> image, double spacing = 0.1) {
  StrokeLevelStyle look;
  look.brush.kind = BrushKind::Image;
  look.brush.image = std::move(image);
  look.brush.spacing = spacing;
  return look;
}

TEST(ImageBrush, AStrokesCrossSectionFollowsTheBrushImagesProfile) {
  // 16 px wide: one texel per pixel, pixel centres on texel centres.
  const StrokeLevelStyle look = imageBrush(stripedBrush());
  const Coverage c = draw(straight(10, 20, 90, 20, 16.0f), look);
  for (int x : {30, 50, 70})
    for (int row = 0; row < 16; ++row)
      EXPECT_NEAR(c.at(x, 12 + row), profile(row), 1e-4) << "column " << x << " row " << row;
  EXPECT_EQ(c.at(50, 11), 0.0) << "nothing beyond the stroke's width";
  EXPECT_EQ(c.at(50, 28), 0.0);
}

TEST(ImageBrush, TheBrushTurnsWithTheStroke) {
  // Going down the image, the brush's top row lies to the stroke's right (its left-hand side
  // seen along the direction of drawing is always the brush's top).
  const StrokeLevelStyle look = imageBrush(stripedBrush());
  const Coverage c = draw(straight(20, 5, 20, 75, 16.0f), look, 40, 80);
  for (int row = 0; row < 16; ++row) EXPECT_NEAR(c.at(27 - row, 40), profile(row), 1e-4) << "row " << row;
}

TEST(ImageBrush, ADabScaledDownIsAveragedNotPointSampled) {
  // A brush of 64 fine stripes (alternately 0 and 1) drawn 4 px wide: each pixel sees about
  // the mean, 0.5, not one stripe.
  std::vector<float> v;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) v.push_back(float(y % 2));
  const StrokeLevelStyle look = imageBrush(std::make_shared<const BrushImage>(64, 64, v));
  const Coverage c = draw(straight(10, 20, 90, 20, 4.0f), look);
  for (int y = 19; y <= 20; ++y) EXPECT_NEAR(c.at(50, y), 0.5, 0.05) << "row " << y;
}

TEST(ImageBrush, ThePyramidKeepsTheImagesMeanCoverage) {
  std::vector<float> v;
  for (int i = 0; i < 5 * 3; ++i) v.push_back(float(i % 4) / 3.0f);
  const BrushImage image(5, 3, v);
  double mean = 0;
  for (float x : v) mean += x / v.size();
  // The coarsest level of a 5 x 3 image is 1 x 1 and holds the mean of its 2 x 2 parents'
  // means (which weigh the odd edge more): within a few percent of the image's own mean.
  EXPECT_NEAR(image.sample(2.5, 1.5, 1e6), mean, 0.08);
  EXPECT_EQ(image.sample(-0.1, 1.0, 1.0), 0.0f) << "nothing outside the image";
}

TEST(Taper, TheWidthRisesAndFallsAlongAStrokeOfKnownLength) {
  // An 80 px straight stroke, 6 px wide, taper 0.5: the width grows linearly over the first
  // 20 px and shrinks over the last 20 px. Coverage summed down a column is the width there.
  StrokeLevelStyle look;
  look.taper = 0.5;
  const Coverage c = draw(straight(10, 20, 90, 20, 6.0f), look);
  for (int x = 12; x <= 88; x += 2) {
    const double s = (x + 0.5 - 10) / 80.0;
    const double expected = 6.0 * std::min({1.0, s / 0.25, (1 - s) / 0.25});
    EXPECT_NEAR(c.column(x), expected, 0.25) << "at x = " << x;
  }
  StrokeLevelStyle flat;
  EXPECT_NEAR(draw(straight(10, 20, 90, 20, 6.0f), flat).column(14), 6.0, 0.05) << "no taper: full width";
}

TEST(Taper, TaperOneIsASpindleWithItsWidestPointAtTheMiddle) {
  StrokeLevelStyle look;
  look.taper = 1.0;
  const Coverage c = draw(straight(10, 20, 90, 20, 6.0f), look);
  EXPECT_NEAR(c.column(50), 6.0, 0.3);
  EXPECT_NEAR(c.column(30), 3.0, 0.3);
  EXPECT_LT(c.column(11), 0.5);
}

StrokeStyle jittered(double jitter, bool coherent = true, std::uint32_t seed = 1) {
  StrokeStyle style;
  style.levels.resize(2);
  for (auto& l : style.levels) l.jitter = jitter;
  style.keep = 1.0;
  style.coherent = coherent;
  style.seed = seed;
  return style;
}

double distance(const StrokePoint& a, const StrokePoint& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Jitter, NoPointOfAStrokeMovesByMoreThanJ) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto still = extractStrokes(map.view(), jittered(0.0));
  const auto shaken = extractStrokes(map.view(), jittered(2.5));
  ASSERT_EQ(still.size(), shaken.size());
  double largest = 0, total = 0;
  for (std::size_t i = 0; i < still.size(); ++i)
    for (double t = 0; t <= 1.0; t += 0.125) {
      auto at = [t](const Stroke& s) {
        const double u = 1 - t;
        return StrokePoint{u * u * s.start.x + 2 * u * t * s.control.x + t * t * s.end.x,
                           u * u * s.start.y + 2 * u * t * s.control.y + t * t * s.end.y};
      };
      const double d = distance(at(still[i]), at(shaken[i]));
      largest = std::max(largest, d);
      total += d;
    }
  EXPECT_LE(largest, 2.5 + 1e-9);
  EXPECT_GT(largest, 2.0) << "the shake uses its range";
  EXPECT_GT(total / (still.size() * 9), 0.8) << "strokes do move";
}

TEST(Jitter, DrawnStrokesStayWithinJPlusHalfTheirWidthOfTheUnshakenCurve) {
  const LevelMap map = LevelMap(120, 120).disc(60, 60, 40, 1);
  StrokeStyle still = jittered(0.0), shaken = jittered(3.0);
  still.levels.resize(1);
  shaken.levels.resize(1);
  for (auto* s : {&still, &shaken}) s->levels[0].width = 2.0f;
  Coverage a(120, 120), b(120, 120);
  applyStrokePass(map.view(), still, a.view());
  applyStrokePass(map.view(), shaken, b.view());
  int drawn = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x) {
      if (b.at(x, y) <= 0.0) continue;
      ++drawn;
      // within J of a pixel the unshaken strokes cover: reach J + 1 px of anti-aliasing
      bool near = false;
      for (int j = -4; j <= 4 && !near; ++j)
        for (int i = -4; i <= 4 && !near; ++i)
          near = x + i >= 0 && x + i < 120 && y + j >= 0 && y + j < 120 && i * i + j * j <= 16 && a.at(x + i, y + j) > 0.0;
      EXPECT_TRUE(near) << "pixel " << x << "," << y;
    }
  EXPECT_GT(drawn, 200);
  EXPECT_NE(a.pixels, b.pixels);
}

// Each stroke's shake (points minus the unshaken ones), by its level and contour key.
std::map<std::pair<int, std::uint64_t>, std::vector<double>> shakes(const LevelMap& map, bool coherent) {
  const auto still = extractStrokes(map.view(), jittered(0.0, coherent));
  const auto shaken = extractStrokes(map.view(), jittered(2.0, coherent));
  std::map<std::pair<int, std::uint64_t>, std::vector<double>> out;
  for (std::size_t i = 0; i < still.size(); ++i)
    out[{still[i].level, still[i].key}] = {shaken[i].start.x - still[i].start.x, shaken[i].start.y - still[i].start.y,
                                           shaken[i].control.x - still[i].control.x, shaken[i].end.y - still[i].end.y};
  return out;
}

TEST(Jitter, WithCoherentOnEachStrokeShakesTheSameWayInTheNextFrameOfASidewaysMove) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto before = shakes(map, true);
  const auto after = shakes(map.shifted(1, 0), true);
  int both = 0;
  for (const auto& [id, shake] : before) {
    auto it = after.find(id);
    if (it == after.end()) continue;
    ++both;
    for (std::size_t c = 0; c < shake.size(); ++c)  // the same shake, up to rounding at another x
      EXPECT_NEAR(it->second[c], shake[c], 1e-9) << "level " << id.first << " key " << id.second;
  }
  EXPECT_GT(both, 0.95 * before.size()) << "the same contour places in both frames";
}

TEST(Jitter, WithCoherentOffAStrokeAddedAboveReshufflesTheShakesBelow) {
  LevelMap map = testing::steamLevelMap(320, 240);
  const auto before = shakes(map, false);
  map.rectangle(10, 2, 14, 6, 4);  // a small extra region near the top, on every level
  const auto after = shakes(map, false);
  int same = 0, both = 0;
  for (const auto& [id, shake] : before) {
    auto it = after.find(id);
    if (it == after.end()) continue;
    ++both;
    same += it->second == shake;
  }
  ASSERT_GT(both, 100);
  EXPECT_LT(double(same) / both, 0.2);
}

TEST(Jitter, TheSameMapAndSeedShakeAlikeAndAnotherSeedOtherwise) {
  const LevelMap map = testing::steamLevelMap(160, 120);
  const auto a = extractStrokes(map.view(), jittered(2.0, true, 5));
  const auto b = extractStrokes(map.view(), jittered(2.0, true, 5));
  const auto c = extractStrokes(map.view(), jittered(2.0, true, 6));
  ASSERT_EQ(a.size(), c.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start.x, b[i].start.x);
    differ += a[i].start.x != c[i].start.x;
  }
  EXPECT_GT(differ, int(a.size()) / 2);
}

StrokeLevelStyle builtIn(BrushKind kind) {
  StrokeLevelStyle look;
  look.brush.kind = kind;
  return look;
}

// Coverage along the centre row of a long horizontal 3 px stroke.
std::vector<double> centreLine(BrushKind kind) {
  const Coverage c = draw(straight(5, 20.5, 295, 20.5, 3.0f), builtIn(kind), 300, 40);
  std::vector<double> out;
  for (int x = 10; x < 290; ++x) out.push_back(c.at(x, 20));
  return out;
}

TEST(BuiltInBrushes, APencilLineIsGrainyButNeverBroken) {
  const auto line = centreLine(BrushKind::Pencil);
  const auto [lo, hi] = std::minmax_element(line.begin(), line.end());
  EXPECT_GE(*lo, 0.3 - 1e-6) << "graphite reaches every fibre";
  EXPECT_GT(*hi - *lo, 0.3) << "grainy";
  EXPECT_LT(*hi, 1.0 + 1e-6);
}

TEST(BuiltInBrushes, AChalkLineHasGapsAndMarksMostOfItsLength) {
  const auto line = centreLine(BrushKind::Chalk);
  const double gaps = double(std::count(line.begin(), line.end(), 0.0)) / line.size();
  const double marked = double(std::count_if(line.begin(), line.end(), [](double c) { return c > 0.5; })) / line.size();
  EXPECT_GT(gaps, 0.05);
  EXPECT_LT(gaps, 0.6);
  EXPECT_GT(marked, 0.3);
}

TEST(BuiltInBrushes, APlainLineIsSolidAlongItsLength) {
  for (double c : centreLine(BrushKind::Plain)) EXPECT_FLOAT_EQ(c, 1.0f);
}

TEST(BuiltInBrushes, TheGrainBelongsToThePaperAndTheSeed) {
  // The same stroke drawn twice gives the same grain; another seed another grain.
  EXPECT_EQ(centreLine(BrushKind::Pencil), centreLine(BrushKind::Pencil));
  StrokeStyle a = oneLevel(builtIn(BrushKind::Pencil)), b = a;
  b.seed = 2;
  Coverage ca(100, 40), cb(100, 40);
  drawStrokes({straight(5, 20.5, 95, 20.5, 3.0f)}, a, ca.view());
  drawStrokes({straight(5, 20.5, 95, 20.5, 3.0f)}, b, cb.view());
  EXPECT_NE(ca.pixels, cb.pixels);
}

// Coverage summed across a bowed stroke at its middle, i.e. its width there.
double widthAtMiddle(double bow, const StrokeLevelStyle& look, double rowSpacing) {
  Stroke s;
  s.start = {40.5, 40};
  s.end = {60.5, 40};
  s.control = {50.5, 40 - bow};
  s.width = 4.0f;
  StrokeStyle style = oneLevel(look);
  style.spacing = rowSpacing;
  Coverage c(100, 80);
  drawStrokes({s}, style, c.view());
  return c.column(50);
}

TEST(BuiltInBrushes, AnInkLineIsWiderInATightBendThanOnAFlatCurve) {
  const StrokeLevelStyle ink = builtIn(BrushKind::Ink);
  const double flat = widthAtMiddle(2, ink, 6), tight = widthAtMiddle(30, ink, 6);
  EXPECT_GT(tight, 1.5 * flat);
  // At the vertex of a Bezier with a 20 px chord and its control point h off the chord's
  // middle, the curvature is 4h / 20^2: the width is 4 * cbrt(kappa * 6), kept in [2, 6] px.
  for (double h : {2.0, 10.0, 30.0}) {
    const double kappa = 4 * h / 400.0;
    const double expected = 4.0 * std::clamp(std::cbrt(kappa * 6), 0.5, 1.5);
    EXPECT_NEAR(widthAtMiddle(h, ink, 6), expected, 0.2) << "bow " << h;
  }
}

}  // namespace
}  // namespace npr
