// Which strokes of the deeper levels are drawn: `keep`, `seed`, and frame coherence.
#include <gtest/gtest.h>

#include <set>
#include <tuple>
#include <vector>

#include "level_maps.h"
#include "npr/stroke_pass.h"

namespace npr {
namespace {

using testing::LevelMap;

StrokeStyle fourLevels(double keep, std::uint32_t seed = 1, bool coherent = true) {
  StrokeStyle style;
  style.levels.resize(4);
  style.keep = keep;
  style.seed = seed;
  style.coherent = coherent;
  return style;
}

using StrokeIdentity = std::tuple<int, std::uint64_t>;  // (level, contour key)

std::set<StrokeIdentity> keptDeeper(const std::vector<Stroke>& strokes) {
  std::set<StrokeIdentity> out;
  for (const Stroke& s : strokes)
    if (s.level >= 2 && s.kept) out.insert({s.level, s.key});
  return out;
}

// Share of strokes kept in either set that are kept in both (1 = the same kept set).
double sameShare(const std::set<StrokeIdentity>& a, const std::set<StrokeIdentity>& b) {
  std::size_t both = 0;
  for (const auto& id : a) both += b.count(id);
  const std::size_t either = a.size() + b.size() - both;
  return either == 0 ? 1.0 : double(both) / double(either);
}

TEST(StrokeKeep, KeepOneKeepsEveryStroke) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto strokes = extractStrokes(map.view(), fourLevels(1.0));
  ASSERT_FALSE(strokes.empty());
  for (const Stroke& s : strokes) EXPECT_TRUE(s.kept);
}

TEST(StrokeKeep, KeepZeroKeepsOnlyTheOuterLevel) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto strokes = extractStrokes(map.view(), fourLevels(0.0));
  int outer = 0;
  for (const Stroke& s : strokes) {
    EXPECT_EQ(s.kept, s.level == 1) << "level " << s.level;
    outer += s.level == 1;
  }
  EXPECT_GT(outer, 20);
  EXPECT_GT(int(strokes.size()), outer);  // the deeper levels did have strokes
}

TEST(StrokeKeep, OnDeeperLevelsAboutKeepOfTheStrokesAreKept) {
  const LevelMap map = testing::steamLevelMap(640, 480);
  for (bool coherent : {true, false}) {
    const auto strokes = extractStrokes(map.view(), fourLevels(0.6, 1, coherent));
    int deeper = 0, kept = 0;
    for (const Stroke& s : strokes)
      if (s.level >= 2) { ++deeper; kept += s.kept; }
    ASSERT_GT(deeper, 500);
    EXPECT_NEAR(double(kept) / deeper, 0.6, 0.05) << (coherent ? "coherent" : "incoherent");
  }
}

TEST(StrokeKeep, TheSameSeedGivesTheSameStrokes) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  for (bool coherent : {true, false}) {
    const auto a = extractStrokes(map.view(), fourLevels(0.6, 7, coherent));
    const auto b = extractStrokes(map.view(), fourLevels(0.6, 7, coherent));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].key, b[i].key);
      EXPECT_EQ(a[i].kept, b[i].kept);
      EXPECT_EQ(a[i].control.x, b[i].control.x);
    }
  }
}

TEST(StrokeKeep, AnotherSeedKeepsOtherStrokesOnTheDeeperLevelsOnly) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto a = extractStrokes(map.view(), fourLevels(0.6, 1));
  const auto b = extractStrokes(map.view(), fourLevels(0.6, 2));
  ASSERT_EQ(a.size(), b.size());  // same geometry
  int differ = 0, deeper = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].level == 1) { EXPECT_TRUE(a[i].kept && b[i].kept); continue; }
    ++deeper;
    differ += a[i].kept != b[i].kept;
  }
  // Independent choices with p = 0.6 differ in 2 * 0.6 * 0.4 = 48% of the strokes.
  EXPECT_GT(double(differ) / deeper, 0.3);
}

TEST(StrokeKeep, ShiftingTheMapSidewaysKeepsExactlyTheSameStrokesInCoherentMode) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto before = keptDeeper(extractStrokes(map.view(), fourLevels(0.6)));
  const auto after = keptDeeper(extractStrokes(map.shifted(1, 0).view(), fourLevels(0.6)));
  EXPECT_EQ(before, after);
}

TEST(StrokeKeep, ShiftingTheMapDownByOnePixelKeepsAlmostTheSameStrokesInCoherentMode) {
  const LevelMap map = testing::steamLevelMap(320, 240);
  const auto before = keptDeeper(extractStrokes(map.view(), fourLevels(0.6)));
  const auto after = keptDeeper(extractStrokes(map.shifted(0, 1).view(), fourLevels(0.6)));
  EXPECT_GT(sameShare(before, after), 0.85);
}

TEST(StrokeKeep, CoherentModeChangesFarFewerKeptStrokesUnderAShiftThanTheThesissRandomOrder) {
  // A small change that adds and removes a few strokes near the top of the picture: the
  // thesis's single random stream then reshuffles every later choice.
  const LevelMap map = testing::steamLevelMap(320, 240);
  const LevelMap moved = map.shifted(0, 1);
  const double coherent = sameShare(keptDeeper(extractStrokes(map.view(), fourLevels(0.6, 1, true))),
                                    keptDeeper(extractStrokes(moved.view(), fourLevels(0.6, 1, true))));
  const double incoherent = sameShare(keptDeeper(extractStrokes(map.view(), fourLevels(0.6, 1, false))),
                                      keptDeeper(extractStrokes(moved.view(), fourLevels(0.6, 1, false))));
  EXPECT_LT(incoherent, 0.6);
  EXPECT_GT(coherent, incoherent + 0.25);
}

}  // namespace
}  // namespace npr
