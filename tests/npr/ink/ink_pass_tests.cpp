// Specification of pen and ink in the frame pass (npr/frame_record.h): what is recorded while
// tracing, and what the pass draws after it.
#include "npr/frame_record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>

#include "ink_scene.h"

namespace npr {
namespace {

MediaStyle cartoon() { return test::oneLevelCartoon(); }

MediaStyle withSilhouettes() {
  MediaStyle m = cartoon();
  LineStyle l;
  l.silhouettes = true;
  l.width = 1.5;
  m.threshold->lines.push_back(l);
  EXPECT_EQ(m.finalize(), "");
  return m;
}

CrossingResult reachedAt(double depth) {
  CrossingResult r;
  r.level = 1;
  r.firstCrossing[0] = depth;
  return r;
}

// The two balls of ink_lines_tests, traced into a frame: a white cartoon on black.
struct TracedFrame {
  test::PinholeCamera camera{{0, 0, -10}, {0, 0, 0}, 30.0, 80, 80};
  test::Balls density{{{{0, 0, 0}, 2.0}, {{0.5, -0.3, 10}, 8.0}}};
  std::vector<SurfaceSample> samples = test::traceSurfaces(camera, density, {});

  std::unique_ptr<FrameRecord> record(const MediaStyle& style, std::vector<int> order = {}) const {
    auto frame = std::make_unique<FrameRecord>(80, 80);
    std::vector<float> white(80 * 80 * 5, 0.0f);
    for (std::size_t i = 0; i < samples.size(); ++i)
      if (samples[i].level) std::fill_n(white.begin() + std::ptrdiff_t(i * 5), 3, 1.0f);
    frame->storePixels(0, 0, 79, 79, white.data());
    if (order.empty())
      for (int i = 0; i < 80 * 80; ++i) order.push_back(i);
    for (int i : order) {
      const SurfaceSample& s = samples[std::size_t(i)];
      if (!s.level) continue;
      frame->record(&style, i % 80, i / 80, reachedAt(s.cameraDistance));
      if (style.needsSurfaces()) frame->recordSurface(&style, i % 80, i / 80, s);
    }
    return frame;
  }
};

TEST(InkPass, AStyleWithoutLinesOrHatchingKeepsNoSurfacesAndNeedsNoFootprint) {
  MediaStyle m = cartoon();
  ASSERT_EQ(m.finalize(), "");
  EXPECT_FALSE(m.needsSurfaces());
  EXPECT_FALSE(m.needsFootprint());
  EXPECT_FALSE(m.needsFramePass());
  const TracedFrame traced;
  const std::unique_ptr<FrameRecord> frame = traced.record(m);
  EXPECT_EQ(frame->records()[0]->surfaces().samples, nullptr);
  EXPECT_FALSE(frame->applyPass());
}

TEST(InkPass, SilhouettesAreDrawnOverTheTracedImageAfterTracing) {
  const MediaStyle m = withSilhouettes();
  EXPECT_TRUE(m.needsFramePass());
  EXPECT_TRUE(m.needsSurfaces());
  EXPECT_FALSE(m.needsCurvature());
  const TracedFrame traced;
  const std::unique_ptr<FrameRecord> recorded = traced.record(m);
  FrameRecord& frame = *recorded;
  const std::vector<float> before = frame.pixels();
  ASSERT_TRUE(frame.applyPass());
  // Black ink on the white cartoon along the small ball's circle, nothing elsewhere.
  const double radius = std::tan(std::asin(0.1)) / test::norm(traced.camera.right) * 80;
  int inked = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x) {
      const std::size_t i = (std::size_t(y) * 80 + std::size_t(x)) * 5;
      const double r = std::hypot(x + 0.5 - 40, y + 0.5 - 40);
      if (std::fabs(r - radius) > 2.5) {
        EXPECT_EQ(frame.pixels()[i], before[i]) << x << "," << y;
      }
      inked += frame.pixels()[i] < 0.5f;
    }
  EXPECT_GT(inked, int(2 * 3.14 * radius));
  EXPECT_LE(frame.changedTop(), int(40 - radius));
  EXPECT_GE(frame.changedBottom(), int(40 + radius));
}

TEST(InkPass, ThePictureDoesNotDependOnTheOrderPixelsWereRecordedIn) {
  const MediaStyle m = withSilhouettes();
  const TracedFrame traced;
  std::vector<int> shuffled(80 * 80);
  for (int i = 0; i < 80 * 80; ++i) shuffled[std::size_t(i)] = i;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  const std::unique_ptr<FrameRecord> a = traced.record(m), b = traced.record(m, shuffled);
  a->applyPass();
  b->applyPass();
  EXPECT_EQ(a->pixels(), b->pixels());
}

TEST(InkPass, APixelRecordedTwiceKeepsTheSurfaceOfTheDeeperLevelOrTheNearerOne) {
  MediaStyle m = withSilhouettes();
  FrameRecord frame(2, 2);
  SurfaceSample s;
  s.level = 1;
  s.cameraDistance = 5;
  frame.recordSurface(&m, 0, 0, s);
  s.cameraDistance = 3;
  frame.recordSurface(&m, 0, 0, s);
  s.cameraDistance = 4;
  frame.recordSurface(&m, 0, 0, s);
  EXPECT_EQ(frame.records()[0]->surfaces().at(0, 0).cameraDistance, 3.0f);
  s.level = 2;
  s.cameraDistance = 9;
  frame.recordSurface(&m, 0, 0, s);
  EXPECT_EQ(frame.records()[0]->surfaces().at(0, 0).level, 2);
  frame.recordSurface(&m, 5, 0, s);  // outside: ignored
}

// A level region 40 pixels wide whose left half lies at depth 10 and right half at depth 20,
// with a perspective camera's pixel size s(t) = k t: strokes of world width 4 k 10 are 4 pixels
// wide on the left contour and 2 on the right.
TEST(InkPass, WorldWidthStrokesAreAsWideAsTheirDepthAsks) {
  MediaStyle m;
  m.strokes = StrokeMediaStyle{};
  StrokeEntry e;
  e.threshold = 0.5;
  const double k = 0.01;
  e.look.width = float(4 * k * 10);
  e.look.units.world = true;
  e.look.colour = StrokeColour{1, 1, 1, 0, 0};
  m.strokes->entries.push_back(e);
  m.strokes->style.keep = 1.0;
  m.strokes->style.bend = 0.0;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_TRUE(m.needsPixelScale());
  EXPECT_TRUE(m.needsFootprint());
  const int W = 100, H = 60;
  FrameRecord frame(W, H);
  std::vector<float> black(std::size_t(W) * H * 5, 0.0f);
  frame.storePixels(0, 0, W - 1, H - 1, black.data());
  PixelScale scale;
  scale.c = float(k * k);
  for (int y = 10; y < 50; ++y)
    for (int x = 30; x < 70; ++x) {
      frame.record(&m, x, y, reachedAt(x < 50 ? 10.0 : 20.0));
      frame.recordScale(&m, x, y, scale);
    }
  ASSERT_TRUE(frame.applyPass());
  auto inkAcross = [&](int x0, int x1) {  // the stroke's ink summed across a row, mid-height
    double sum = 0;
    for (int x = x0; x < x1; ++x) sum += frame.pixels()[(std::size_t(30) * W + std::size_t(x)) * 5];
    return sum;
  };
  EXPECT_NEAR(inkAcross(20, 40), 4.0, 0.3);
  EXPECT_NEAR(inkAcross(60, 80), 2.0, 0.3);
}

TEST(InkPass, ALinesBlockThatDrawsNothingOrHasABadWidthIsRefusedNamingTheKeyword) {
  MediaStyle m = cartoon();
  m.threshold->lines.push_back(LineStyle{});
  EXPECT_NE(m.finalize().find("silhouettes on"), std::string::npos);
  m = cartoon();
  LineStyle l;
  l.silhouettes = true;
  l.width = -1;
  m.threshold->lines.push_back(l);
  EXPECT_NE(m.finalize().find("width -1"), std::string::npos);
  m.threshold->lines[0].width = 1;
  m.threshold->lines[0].suggestiveThreshold = -2;
  EXPECT_NE(m.finalize().find("suggestive_threshold -2"), std::string::npos);
  m.threshold->lines[0].suggestiveThreshold = 0;
  m.threshold->lines[0].units.world = true;
  m.threshold->lines[0].units.minimum = -1;
  EXPECT_NE(m.finalize().find("minimum -1"), std::string::npos);
}

TEST(InkPass, HatchingNeedsALitBlockWithToneBelowTheBrightest) {
  MediaStyle m = cartoon();
  m.threshold->lit = LitStyle{};
  m.threshold->lit->tones = 1;
  m.threshold->lit->hatch = HatchStyle{};
  EXPECT_NE(m.finalize().find("hatch: needs lit tones 2"), std::string::npos);
  m.threshold->lit->tones = 3;
  EXPECT_EQ(m.finalize(), "");
  EXPECT_TRUE(m.needsSurfaces());
  m.threshold->lit->hatch->spacing = 0;
  EXPECT_NE(m.finalize().find("spacing 0"), std::string::npos);
}

}  // namespace
}  // namespace npr
