// Specification of npr::FrameRecord: what npr media leave for the pass after tracing.
#include "npr/frame_record.h"

#include <gtest/gtest.h>

#include <cmath>

namespace npr {
namespace {

MediaStyle strokeStyle() {
  MediaStyle m;
  m.threshold = ThresholdStyle{};
  for (double t : {0.1, 0.5}) {
    ThresholdEntry e;
    e.threshold = t;
    m.threshold->entries.push_back(e);
  }
  m.strokes = StrokeMediaStyle{};
  StrokeEntry s;
  s.threshold = 0.1;
  s.look.width = 2.0f;
  s.look.colour = StrokeColour{1.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  m.strokes->entries.push_back(s);
  EXPECT_EQ(m.finalize(), "");
  return m;
}

CrossingResult reached(int level, double firstDepth) {
  CrossingResult r;
  r.level = level;
  for (int k = 0; k < level; ++k) r.firstCrossing[k] = firstDepth + k;
  return r;
}

TEST(FrameRecord, APixelRecordedTwiceKeepsTheDeeperLevelAndTheNearerDepths) {
  MediaStyle style = strokeStyle();
  FrameRecord frame(4, 3);
  frame.record(&style, 1, 2, reached(1, 5.0));
  frame.record(&style, 1, 2, reached(2, 7.0));
  ASSERT_EQ(frame.records().size(), 1u);
  const LevelRecord& r = *frame.records()[0];
  EXPECT_EQ(r.mergedLevel(1, 2), 2);
  EXPECT_FLOAT_EQ(r.depth(1, 2, 1), 5.0f);
  EXPECT_FLOAT_EQ(r.depth(1, 2, 2), 8.0f);
  EXPECT_EQ(r.mergedLevel(0, 0), 0);
  EXPECT_TRUE(std::isinf(r.depth(0, 0, 1)));
}

TEST(FrameRecord, PixelsOutsideTheFrameAreIgnored) {
  MediaStyle style = strokeStyle();
  FrameRecord frame(4, 3);
  frame.record(&style, 4, 0, reached(2, 1.0));
  frame.record(&style, -1, 0, reached(2, 1.0));
  frame.record(&style, 0, 3, reached(2, 1.0));
  EXPECT_TRUE(frame.records().empty());
}

TEST(FrameRecord, EachStyleHasItsOwnLevelMapInParseOrder) {
  MediaStyle first = strokeStyle(), second = strokeStyle();
  FrameRecord frame(2, 2);
  frame.record(&second, 0, 0, reached(1, 1.0));
  frame.record(&first, 1, 1, reached(2, 1.0));
  auto records = frame.records();
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(&records[0]->style(), &first) << "sorted by parse order, not by first record";
  EXPECT_EQ(records[0]->mergedLevel(0, 0), 0);
  EXPECT_EQ(records[1]->mergedLevel(0, 0), 1);
}

TEST(FrameRecord, LevelMapsSpeakEachBlocksOwnLevels) {
  MediaStyle style = strokeStyle();  // thresholds 0.1, 0.5; strokes at 0.1 only
  FrameRecord frame(3, 1);
  frame.record(&style, 1, 0, reached(1, 1.0));
  frame.record(&style, 2, 0, reached(2, 1.0));
  const LevelRecord& r = *frame.records()[0];
  EXPECT_EQ(r.thresholdLevels(), (std::vector<std::uint8_t>{0, 1, 2}));
  EXPECT_EQ(r.strokeLevels(), (std::vector<std::uint8_t>{0, 1, 1}));
}

TEST(FrameRecord, StoredBlocksLandWhereTheyWereTraced) {
  FrameRecord frame(4, 3);
  std::vector<float> block(2 * 2 * 5);
  for (std::size_t i = 0; i < block.size(); ++i) block[i] = float(i);
  frame.storePixels(1, 1, 2, 2, block.data());
  const auto& px = frame.pixels();
  EXPECT_EQ(px[(1 * 4 + 1) * 5 + 0], 0.0f);
  EXPECT_EQ(px[(1 * 4 + 2) * 5 + 0], 5.0f);
  EXPECT_EQ(px[(2 * 4 + 1) * 5 + 0], 10.0f);
  EXPECT_EQ(px[(2 * 4 + 2) * 5 + 4], 19.0f);
  EXPECT_EQ(px[(0 * 4 + 0) * 5 + 0], 0.0f);
}

TEST(FrameRecord, WithoutStrokesThePassLeavesTheImageAlone) {
  MediaStyle style;
  style.threshold = ThresholdStyle{};
  ThresholdEntry e;
  e.threshold = 0.2;
  style.threshold->entries.push_back(e);
  ASSERT_EQ(style.finalize(), "");
  FrameRecord frame(8, 8);
  for (int y = 2; y < 6; ++y)
    for (int x = 2; x < 6; ++x) frame.record(&style, x, y, reached(1, 1.0));
  const std::vector<float> before = frame.pixels();
  EXPECT_FALSE(frame.applyPass());
  EXPECT_EQ(frame.pixels(), before);
}

TEST(FrameRecord, StrokesAreDrawnOverTheStoredImageAndMakeItOpaqueWhereTheyCover) {
  MediaStyle style = strokeStyle();
  const int w = 40, h = 40;
  FrameRecord frame(w, h);
  std::vector<float> grey(std::size_t(w) * h * 5);
  for (std::size_t i = 0; i < std::size_t(w) * h; ++i) {
    grey[i * 5 + 0] = grey[i * 5 + 1] = grey[i * 5 + 2] = 0.5f;
    grey[i * 5 + 4] = 1.0f;  // fully transmitting: background seen through (alpha output)
  }
  frame.storePixels(0, 0, w - 1, h - 1, grey.data());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if ((x - 20) * (x - 20) + (y - 20) * (y - 20) < 100) frame.record(&style, x, y, reached(1, 1.0));
  EXPECT_TRUE(frame.applyPass());
  int red = 0, opaque = 0;
  const auto& px = frame.pixels();
  for (std::size_t i = 0; i < std::size_t(w) * h; ++i) {
    if (px[i * 5 + 0] > 0.9f && px[i * 5 + 1] < 0.1f) ++red;
    if (px[i * 5 + 4] < 0.1f) ++opaque;
  }
  EXPECT_GT(red, 20) << "the outline of the disc is drawn in its stroke colour";
  EXPECT_GT(opaque, 20) << "covered pixels stop transmitting";
  EXPECT_FLOAT_EQ(px[0 * 5 + 0], 0.5f) << "a pixel far from the disc is untouched";
  EXPECT_FLOAT_EQ(px[0 * 5 + 4], 1.0f);
}


TEST(FrameRecordChangedRows, ThePassReportsTheRowsItDrewOnAndNothingOutsideThemChanges) {
  MediaStyle style = strokeStyle();
  const int w = 60, h = 80;
  FrameRecord frame(w, h);
  std::vector<float> grey(std::size_t(w) * h * 5, 0.5f);
  frame.storePixels(0, 0, w - 1, h - 1, grey.data());
  for (int y = 30; y < 50; ++y)
    for (int x = 20; x < 40; ++x) frame.record(&style, x, y, reached(1, 1.0));
  EXPECT_EQ(frame.changedTop(), -1);
  ASSERT_TRUE(frame.applyPass());
  // The rows reach past the region by the strokes' bulge (their Bezier control points) and
  // half-width, not further.
  EXPECT_GE(frame.changedTop(), 20);
  EXPECT_LE(frame.changedTop(), 30);
  EXPECT_GE(frame.changedBottom(), 49);
  EXPECT_LE(frame.changedBottom(), 59);
  const auto& px = frame.pixels();
  for (int y = 0; y < h; ++y) {
    if (y >= frame.changedTop() && y <= frame.changedBottom()) continue;
    for (int x = 0; x < w; ++x) ASSERT_EQ(px[(std::size_t(y) * w + x) * 5], 0.5f) << x << "," << y;
  }
}

}  // namespace
}  // namespace npr
