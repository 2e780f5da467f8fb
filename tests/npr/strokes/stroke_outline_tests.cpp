// Which strokes a level map gives (thesis Figures 7 and 8): outlines, sides, caps, borders.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "level_maps.h"
#include "npr/stroke_pass.h"
#include "outlines.h"

namespace npr {
namespace {

using testing::LevelMap;

StrokeStyle oneLevel() {
  StrokeStyle style;
  style.levels.resize(1);
  return style;
}

StrokeStyle levels(int n) {
  StrokeStyle style;
  style.levels.resize(std::size_t(n));
  style.keep = 1.0;
  return style;
}

TEST(StrokeOutlines, ADiscGivesOneClosedOutlineOfLeftRightTopAndBottomStrokes) {
  const LevelMap map = LevelMap(80, 80).disc(40, 40, 20, 1);
  const auto strokes = extractStrokes(map.view(), oneLevel());
  const auto outlines = testing::outlinesOfLevel(strokes, 1);
  EXPECT_EQ(outlines.count, 1);
  EXPECT_EQ(outlines.closedCount, 1);
  EXPECT_GT(testing::countSide(strokes, 1, StrokeSide::Left), 3);
  EXPECT_GT(testing::countSide(strokes, 1, StrokeSide::Right), 3);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Top), 1);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Bottom), 1);
}

TEST(StrokeOutlines, ContourPointsLieOnTheDiscsBoundary) {
  const double radius = 20.0;
  const LevelMap map = LevelMap(80, 80).disc(40, 40, radius, 1);
  for (const Stroke& s : extractStrokes(map.view(), oneLevel())) {
    for (const StrokePoint& p : {s.start, s.end}) {
      // Boundary x on a pixel edge of a row through the disc: within a pixel of the circle.
      const double dy = p.y - 40.0;
      const double halfChord = std::sqrt(std::max(0.0, radius * radius - dy * dy));
      EXPECT_NEAR(std::abs(p.x - 40.0), halfChord, 1.0) << "point " << p.x << ", " << p.y;
    }
  }
}

TEST(StrokeOutlines, TwoDiscsGiveTwoClosedOutlines) {
  const LevelMap map = LevelMap(120, 60).disc(30, 30, 15, 1).disc(90, 30, 15, 1);
  const auto outlines = testing::outlinesOfLevel(extractStrokes(map.view(), oneLevel()), 1);
  EXPECT_EQ(outlines.count, 2);
  EXPECT_EQ(outlines.closedCount, 2);
}

TEST(StrokeOutlines, ARingGivesAnOuterAndAnInnerOutline) {
  LevelMap map = LevelMap(80, 80).disc(40, 40, 25, 1);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      if ((x + 0.5 - 40) * (x + 0.5 - 40) + (y + 0.5 - 40) * (y + 0.5 - 40) <= 100) map.set(x, y, 0);
  const auto outlines = testing::outlinesOfLevel(extractStrokes(map.view(), oneLevel()), 1);
  EXPECT_EQ(outlines.count, 2);
  EXPECT_EQ(outlines.closedCount, 2);
}

TEST(StrokeOutlines, AnEmptyMapGivesNoStrokesAndLeavesTheImageAlone) {
  const LevelMap map(64, 48);
  std::vector<float> pixels(64 * 48 * 4, 0.25f);
  const auto strokes = applyStrokePass(map.view(), levels(3), {pixels.data(), 64, 48});
  EXPECT_TRUE(strokes.empty());
  EXPECT_TRUE(std::all_of(pixels.begin(), pixels.end(), [](float v) { return v == 0.25f; }));
}

TEST(StrokeOutlines, AZeroSizedMapGivesNoStrokes) {
  EXPECT_TRUE(extractStrokes(LevelMapView{nullptr, 0, 0}, oneLevel()).empty());
}

// A trunk forking into two plumes: the gap between the plumes is outside, so no stroke
// crosses it; each plume has its own left and right line above the fork, and the notch gets
// a top line.
TEST(StrokeOutlines, TwoPlumesFromOneTrunkGiveTwoOutlinesAboveTheForkAndNoStrokeAcrossTheGap) {
  LevelMap map(100, 100);
  map.rectangle(30, 10, 45, 49, 1).rectangle(55, 10, 70, 49, 1).rectangle(30, 50, 70, 89, 1);
  const auto strokes = extractStrokes(map.view(), oneLevel());
  const double gapMiddle = 50.0;
  for (const Stroke& s : strokes) {
    if (std::max(s.start.y, s.end.y) >= 49.0) continue;  // at or below the notch
    EXPECT_FALSE(std::min(s.start.x, s.end.x) < gapMiddle && std::max(s.start.x, s.end.x) > gapMiddle)
        << "a stroke spans the gap at y " << s.start.y;
  }
  auto linesThroughRow = [&](StrokeSide side, double y) {
    int n = 0;
    for (const Stroke& s : strokes)
      n += s.side == side && std::min(s.start.y, s.end.y) <= y && std::max(s.start.y, s.end.y) > y ? 1 : 0;
    return n;
  };
  EXPECT_EQ(linesThroughRow(StrokeSide::Left, 30.0), 2);
  EXPECT_EQ(linesThroughRow(StrokeSide::Right, 30.0), 2);
  EXPECT_EQ(linesThroughRow(StrokeSide::Left, 70.0), 1);
  const auto outlines = testing::outlinesOfLevel(strokes, 1);
  EXPECT_EQ(outlines.count, 1);
  EXPECT_EQ(outlines.closedCount, 1);
  // The plumes' tops and the notch between them: three top lines.
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Top), 3);
}

TEST(StrokeOutlines, TwoPlumesThatNeverMeetGiveTwoOutlines) {
  LevelMap map(100, 100);
  map.rectangle(20, 10, 40, 99, 1).rectangle(60, 10, 80, 99, 1);
  const auto strokes = extractStrokes(map.view(), oneLevel());
  EXPECT_EQ(testing::outlinesOfLevel(strokes, 1).count, 2);
  // Rising from the image bottom: cut by the frame, so no bottom lines.
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Bottom), 0);
}

TEST(StrokeOutlines, LeftStrokesBulgeLeftRightStrokesRightTopUpAndBottomDown) {
  const LevelMap map = LevelMap(200, 200).disc(100, 100, 60, 1).disc(100, 100, 40, 2).disc(100, 100, 20, 3);
  const auto strokes = extractStrokes(map.view(), levels(3));
  ASSERT_FALSE(strokes.empty());
  for (const Stroke& s : strokes) {
    const StrokePoint m = testing::curveMiddle(s);
    const double cx = 0.5 * (s.start.x + s.end.x), cy = 0.5 * (s.start.y + s.end.y);
    switch (s.side) {
      case StrokeSide::Left: EXPECT_LT(m.x, cx); break;
      case StrokeSide::Right: EXPECT_GT(m.x, cx); break;
      case StrokeSide::Top: EXPECT_LT(m.y, cy); break;  // image y grows downward
      case StrokeSide::Bottom: EXPECT_GT(m.y, cy); break;
    }
  }
}

TEST(StrokeOutlines, BottomLinesCanBeLeftOut) {
  const LevelMap map = LevelMap(80, 80).disc(40, 40, 20, 1);
  StrokeStyle style = oneLevel();
  style.closeBottom = false;
  const auto strokes = extractStrokes(map.view(), style);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Bottom), 0);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Top), 1);
}

TEST(StrokeOutlines, DeeperLevelsSampleTheirContourMoreDensely) {
  // Three nested tall rectangles of the same height: spacing 6 gives 6, 3 and 2 rows.
  LevelMap map(100, 140);
  map.rectangle(10, 10, 89, 129, 1).rectangle(25, 10, 74, 129, 2).rectangle(40, 10, 59, 129, 3);
  StrokeStyle style = levels(3);
  const auto strokes = extractStrokes(map.view(), style);
  const int height = 120;
  for (int k = 1; k <= 3; ++k)
    EXPECT_NEAR(testing::countSide(strokes, k, StrokeSide::Left), double(height) / strokeRowSpacing(style, k), 1.0)
        << "level " << k;
  EXPECT_EQ(strokeRowSpacing(style, 1), 6);
  EXPECT_EQ(strokeRowSpacing(style, 2), 3);
  EXPECT_EQ(strokeRowSpacing(style, 3), 2);
}

TEST(StrokeOutlines, NoStrokeRunsAlongTheImageBorder) {
  // A band across the whole image: its left and right ends are the frame, not a contour.
  LevelMap map(60, 60);
  map.rectangle(0, 20, 59, 39, 1);
  const auto strokes = extractStrokes(map.view(), oneLevel());
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Left), 0);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Right), 0);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Top), 1);
  EXPECT_EQ(testing::countSide(strokes, 1, StrokeSide::Bottom), 1);
}

TEST(StrokeOutlines, AMapTouchingTheBorderGivesStrokesClippedToTheImageAndNoWritesOutside) {
  const int w = 40, h = 60;
  // Touches the left border (its widest rows start at x = 0) and reaches over the top border.
  const LevelMap map = LevelMap(w, h).disc(15.2, 5, 15, 1).disc(30, 50, 14, 1);
  StrokeStyle style = oneLevel();
  style.levels[0].width = 3.0f;
  const auto strokes = extractStrokes(map.view(), style);
  ASSERT_FALSE(strokes.empty());
  double reachLeft = 1e9, reachRight = -1e9;
  for (const Stroke& s : strokes) {
    for (const StrokePoint& p : {s.start, s.control, s.end}) {
      reachLeft = std::min(reachLeft, p.x - s.width / 2);
      reachRight = std::max(reachRight, p.x + s.width / 2);
    }
  }
  EXPECT_LT(reachLeft, 0.0);   // strokes reach past the left border...
  EXPECT_GT(reachRight, w);    // ... and past the right one
  const std::size_t guard = 4096;
  const float sentinel = -7.0f;
  std::vector<float> memory(guard + std::size_t(w) * h * 4 + guard, sentinel);
  float* pixels = memory.data() + guard;
  std::fill(pixels, pixels + std::size_t(w) * h * 4, 0.0f);
  drawStrokes(strokes, style, {pixels, w, h});
  EXPECT_TRUE(std::all_of(memory.begin(), memory.begin() + guard, [&](float v) { return v == sentinel; }));
  EXPECT_TRUE(std::all_of(memory.end() - guard, memory.end(), [&](float v) { return v == sentinel; }));
  float leftColumn = 0, rightColumn = 0;
  for (int y = 0; y < h; ++y) {
    leftColumn += pixels[(std::size_t(y) * w + 0) * 4 + 3];
    rightColumn += pixels[(std::size_t(y) * w + w - 1) * 4 + 3];
  }
  EXPECT_GT(leftColumn, 0.0f);
  EXPECT_GT(rightColumn, 0.0f);
}

}  // namespace
}  // namespace npr
