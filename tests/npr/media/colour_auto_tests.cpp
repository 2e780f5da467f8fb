// `colour auto`: the smoke's colour over what lies behind it, for bands and strokes; and how an
// entry's own stroke options and the block's combine.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "npr/frame_record.h"
#include "npr/media_style.h"
#include "npr/smoke_colour.h"

namespace npr {
namespace {

TEST(SmokeColour, OpacityIsOneMinusExpOfMinusAT) {
  EXPECT_DOUBLE_EQ(smokeOpacity(3.0, 0.0), 0.0);
  EXPECT_NEAR(smokeOpacity(3.0, 0.2), 1 - std::exp(-0.6), 1e-15);
  EXPECT_NEAR(smokeOpacity(0.5, 4.0), 1 - std::exp(-2.0), 1e-15);
  EXPECT_GT(smokeOpacity(3.0, 0.6), smokeOpacity(3.0, 0.3)) << "denser smoke hides more";
}

TEST(SmokeColour, TheLayerOverAColourIsTheSmokeColourMixedInByItsOpacity) {
  SmokeColour smoke;
  smoke.colour = {0.9f, 0.8f, 0.7f, 0.0f, 0.0f};
  smoke.opacityScale = 2.0;
  const double a = 1 - std::exp(-2.0 * 0.3);
  const float behind[5] = {0.1f, 0.2f, 0.9f, 0.0f, 0.0f};
  const StrokeColour out = layerOver(smokeLayerColour(smoke, 0.3), behind);
  EXPECT_NEAR(out.red, a * 0.9 + (1 - a) * 0.1, 1e-6);
  EXPECT_NEAR(out.green, a * 0.8 + (1 - a) * 0.2, 1e-6);
  EXPECT_NEAR(out.blue, a * 0.7 + (1 - a) * 0.9, 1e-6);
  EXPECT_NEAR(out.transmit, 0.0, 1e-6) << "over an opaque scene the result is opaque";
}

TEST(SmokeColour, ATransmittingSmokeColourLetsMoreOfTheBackgroundThrough) {
  SmokeColour smoke;
  smoke.colour = {1.0f, 1.0f, 1.0f, 0.0f, 0.5f};
  const float black[5] = {0, 0, 0, 0, 0};
  const double a = smokeOpacity(smoke.opacityScale, 0.4);
  EXPECT_NEAR(layerOver(smokeLayerColour(smoke, 0.4), black).red, 0.5 * a, 1e-6);
}

ThresholdStyle autoBands(bool blockAuto) {
  ThresholdStyle t;
  for (double th : {0.1, 0.4}) {
    ThresholdEntry e;
    e.threshold = th;
    e.colour = {0.2f, 0.2f, 0.2f, 0, 0};
    e.colourAuto = !blockAuto;
    t.entries.push_back(e);
  }
  t.colourAuto = blockAuto;
  t.smoke.colour = {1.0f, 1.0f, 1.0f, 0, 0};
  t.smoke.opacityScale = 4.0;
  return t;
}

TEST(ColourAutoBands, EachBandIsTheSmokesLayerAtItsOwnThreshold) {
  for (bool blockAuto : {true, false}) {
    MediaStyle m;
    m.threshold = autoBands(blockAuto);
    ASSERT_EQ(m.finalize(), "");
    for (int level : {1, 2}) {
      const double a = 1 - std::exp(-4.0 * m.threshold->entries[std::size_t(level - 1)].threshold);
      const Rgbft c = thresholdLevelColour(*m.threshold, level);
      const Rgbft red = compositeOver(c, Rgbft{1, 0, 0, 0, 0});
      EXPECT_NEAR(red.red, 1.0, 1e-6);
      EXPECT_NEAR(red.green, a, 1e-6) << "white smoke over red: (1, a, a)";
      EXPECT_NEAR(red.blue, a, 1e-6);
    }
  }
}

TEST(ColourAutoBands, ABandWithItsOwnColourKeepsIt) {
  MediaStyle m;
  m.threshold = autoBands(false);
  m.threshold->entries[0].colourAuto = false;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_FLOAT_EQ(thresholdLevelColour(*m.threshold, 1).red, 0.2f);
}

TEST(ColourAutoBands, ABandWithoutAColourNeedsTheBlocksColourAuto) {
  MediaStyle m;
  m.threshold = autoBands(false);
  m.threshold->entries[1].colourAuto = false;
  m.threshold->entries[1].colourGiven = false;
  EXPECT_NE(m.finalize().find("npr_threshold entry 2: no colour"), std::string::npos);
  m.threshold->colourAuto = true;
  EXPECT_EQ(m.finalize(), "");
}

TEST(ColourAutoBands, AnOpacityScaleOfZeroOrLessIsRefusedNamingIt) {
  for (double a : {0.0, -1.0}) {
    MediaStyle m;
    m.threshold = autoBands(true);
    m.threshold->smoke.opacityScale = a;
    const std::string e = m.finalize();
    EXPECT_NE(e.find("opacity_scale"), std::string::npos) << e;
  }
}

StrokeMediaStyle strokesAt(std::initializer_list<double> thresholds) {
  StrokeMediaStyle s;
  for (double t : thresholds) {
    StrokeEntry e;
    e.threshold = t;
    e.look.width = 2.0f;
    e.look.colour = {0, 0, 0, 0, 0};
    s.entries.push_back(e);
  }
  return s;
}

TEST(StrokeOptions, TheBlocksSettingsApplyToEveryLevelAndAnEntrysOwnWin) {
  MediaStyle m;
  m.strokes = strokesAt({0.1, 0.3});
  m.strokes->options.taper = 0.4;
  m.strokes->options.jitter = 1.5;
  m.strokes->options.brush = StrokeBrush{BrushKind::Pencil, nullptr, "", 0.25};
  m.strokes->entries[1].options.taper = 0.9;
  m.strokes->entries[1].options.brush = StrokeBrush{BrushKind::Ink, nullptr, "", 0.25};
  ASSERT_EQ(m.finalize(), "");
  const auto& levels = m.strokes->style.levels;
  EXPECT_EQ(levels[0].taper, 0.4);
  EXPECT_EQ(levels[0].jitter, 1.5);
  EXPECT_EQ(levels[0].brush.kind, BrushKind::Pencil);
  EXPECT_EQ(levels[1].taper, 0.9);
  EXPECT_EQ(levels[1].jitter, 1.5);
  EXPECT_EQ(levels[1].brush.kind, BrushKind::Ink);
  EXPECT_FALSE(usesBackground(m.strokes->style));
}

TEST(StrokeOptions, BlockColourAutoMakesEveryLevelTheSmokesLayerAtItsThreshold) {
  MediaStyle m;
  m.strokes = strokesAt({0.1, 0.3});
  m.strokes->entries[1].colourGiven = false;  // [T width W]: no colour of its own
  m.strokes->options.colourAuto = true;
  m.strokes->smoke.opacityScale = 2.0;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_TRUE(m.strokesNeedBackground());
  for (std::size_t k = 0; k < 2; ++k) {
    const StrokeLevelStyle& l = m.strokes->style.levels[k];
    EXPECT_TRUE(l.colourFromBackground);
    EXPECT_NEAR(1.0 - l.colour.transmit, 1 - std::exp(-2.0 * m.strokes->entries[k].threshold), 1e-6);
  }
}

TEST(StrokeOptions, AnEntryWithoutAColourNeedsColourAuto) {
  MediaStyle m;
  m.strokes = strokesAt({0.1});
  m.strokes->entries[0].colourGiven = false;
  EXPECT_NE(m.finalize().find("npr_strokes entry 1: no colour"), std::string::npos);
}

TEST(StrokeOptions, BadTaperJitterAndBrushSpacingAreNamedWithTheirValues) {
  auto error = [](auto set) {
    StrokeOptions o;
    set(o);
    return strokeOptionsError(o).value_or("");
  };
  EXPECT_NE(error([](StrokeOptions& o) { o.taper = 1.5; }).find("taper 1.5"), std::string::npos);
  EXPECT_NE(error([](StrokeOptions& o) { o.taper = -0.1; }).find("taper -0.1"), std::string::npos);
  EXPECT_NE(error([](StrokeOptions& o) { o.jitter = -1.0; }).find("jitter -1"), std::string::npos);
  EXPECT_NE(error([](StrokeOptions& o) { o.brush = StrokeBrush{BrushKind::Image, nullptr, "d.png", 0.25}; })
                .find("brush \"d.png\""), std::string::npos);
  EXPECT_EQ(error([](StrokeOptions& o) { o.taper = 1.0; o.jitter = 0.0; }), "");
}

// A 60 x 40 frame whose left half has a red wall behind the smoke and right half a blue one;
// the smoke's level-1 region is a band across the middle rows. Strokes of `colour auto`
// (white smoke) are reddish over red and bluish over blue, by the formula.
TEST(ColourAutoStrokes, OverAHalfRedHalfBlueWallStrokesAreReddishLeftAndBluishRight) {
  MediaStyle m;
  m.strokes = strokesAt({0.2});
  m.strokes->entries[0].look.width = 3.0f;
  m.strokes->options.colourAuto = true;
  m.strokes->smoke.opacityScale = 3.0;
  ASSERT_EQ(m.finalize(), "");
  const double a = 1 - std::exp(-3.0 * 0.2);
  const int w = 60, h = 40;
  FrameRecord frame(w, h);
  std::vector<float> traced(std::size_t(w) * h * 5, 0.0f);
  auto wall = [&](int x) { return x < w / 2 ? std::vector<float>{0.9f, 0.1f, 0.1f, 0, 0} : std::vector<float>{0.1f, 0.1f, 0.9f, 0, 0}; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto b = wall(x);
      std::copy(b.begin(), b.end(), traced.begin() + (std::size_t(y) * w + x) * 5);
    }
  frame.storePixels(0, 0, w - 1, h - 1, traced.data());
  CrossingResult in;
  in.level = 1;
  in.firstCrossing[0] = 1.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      frame.recordBackground(&m, x, y, wall(x).data());
      if (y >= 12 && y < 28 && x >= 4 && x < 56) frame.record(&m, x, y, in);
    }
  ASSERT_TRUE(frame.applyPass());
  int reddish = 0, bluish = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* p = &frame.pixels()[(std::size_t(y) * w + x) * 5];
      const auto b = wall(x);
      if (std::abs(p[1] - b[1]) < 1e-6f) continue;  // no stroke here
      // p = b + c a (1 - b) for some coverage c in (0, 1]: the same c in every channel
      const double ca = (p[1] - b[1]) / (1.0 - b[1]);
      EXPECT_LE(ca, a + 1e-5) << x << "," << y;
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(p[ch], b[ch] + ca * (1.0 - b[ch]), 1e-5) << x << "," << y;
      if (ca > a - 1e-5) {  // fully covered: exactly the smoke's layer over the wall
        if (x < w / 2 && p[0] > p[2] + 0.2) ++reddish;
        if (x >= w / 2 && p[2] > p[0] + 0.2) ++bluish;
      }
    }
  EXPECT_GT(reddish, 20);
  EXPECT_GT(bluish, 20);
}

TEST(ColourAutoStrokes, WhereNoRayRecordedTheBackgroundTheTracedPixelStandsForIt) {
  MediaStyle m;
  m.strokes = strokesAt({0.2});
  m.strokes->entries[0].look.width = 3.0f;
  m.strokes->options.colourAuto = true;
  ASSERT_EQ(m.finalize(), "");
  const int w = 40, h = 40;
  FrameRecord frame(w, h);
  std::vector<float> green(std::size_t(w) * h * 5, 0.0f);
  for (std::size_t i = 0; i < std::size_t(w) * h; ++i) green[i * 5 + 1] = 1.0f;
  frame.storePixels(0, 0, w - 1, h - 1, green.data());
  CrossingResult in;
  in.level = 1;
  in.firstCrossing[0] = 1.0;
  for (int y = 10; y < 30; ++y)
    for (int x = 10; x < 30; ++x) frame.record(&m, x, y, in);
  ASSERT_TRUE(frame.applyPass());
  const double a = smokeOpacity(m.strokes->smoke.opacityScale, 0.2);
  const float* p = &frame.pixels()[(std::size_t(20) * w + 9) * 5];  // on the left stroke
  EXPECT_NEAR(p[1], 1.0, 1e-6);
  EXPECT_GT(p[0], 0.3 * a) << "white smoke over green";
  EXPECT_NEAR(p[0], p[2], 1e-6);
}

}  // namespace
}  // namespace npr
