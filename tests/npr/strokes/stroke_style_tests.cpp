// Bad style values and mismatched images are refused with a message that names them.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "level_maps.h"
#include "npr/stroke_pass.h"

namespace npr {
namespace {

StrokeStyle good() {
  StrokeStyle style;
  style.levels.resize(2);
  return style;
}

std::string errorOf(const StrokeStyle& style) { return strokeStyleError(style).value_or(""); }

TEST(StrokeStyleChecks, TheDefaultsWithEntriesAreAccepted) {
  EXPECT_FALSE(strokeStyleError(good()).has_value());
  const StrokeStyle defaults;
  EXPECT_EQ(defaults.spacing, 6.0);
  EXPECT_EQ(defaults.keep, 0.6);
  EXPECT_EQ(defaults.seed, 1u);
  EXPECT_TRUE(defaults.coherent);
}

TEST(StrokeStyleChecks, AStyleWithoutEntriesIsRefused) {
  EXPECT_NE(errorOf(StrokeStyle{}).find("at least one"), std::string::npos);
}

TEST(StrokeStyleChecks, EachBadValueIsNamedWithTheEntryAndTheValue) {
  StrokeStyle s = good();
  s.levels[1].width = 0.0f;
  EXPECT_NE(errorOf(s).find("entry 2: width 0"), std::string::npos) << errorOf(s);
  s = good();
  s.levels[0].width = -1.0f;
  EXPECT_NE(errorOf(s).find("entry 1: width -1"), std::string::npos) << errorOf(s);
  s = good();
  s.levels[0].colour.transmit = 1.5f;
  EXPECT_NE(errorOf(s).find("transmit 1.5"), std::string::npos) << errorOf(s);
  s = good();
  s.levels[0].colour.red = std::nanf("");
  EXPECT_NE(errorOf(s).find("colour"), std::string::npos) << errorOf(s);
  s = good();
  s.keep = 1.5;
  EXPECT_NE(errorOf(s).find("keep 1.5"), std::string::npos) << errorOf(s);
  s = good();
  s.spacing = 0.0;
  EXPECT_NE(errorOf(s).find("spacing 0"), std::string::npos) << errorOf(s);
  s = good();
  s.bend = -0.1;
  EXPECT_NE(errorOf(s).find("bend -0.1"), std::string::npos) << errorOf(s);
}

TEST(StrokeStyleChecks, ThePassThrowsTheStylesError) {
  const testing::LevelMap map = testing::LevelMap(20, 20).disc(10, 10, 5, 1);
  StrokeStyle s = good();
  s.keep = -1.0;
  try {
    extractStrokes(map.view(), s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keep -1"), std::string::npos) << e.what();
  }
}

TEST(StrokeStyleChecks, AnImageOfAnotherSizeThanTheMapIsRefusedNamingBothSizes) {
  const testing::LevelMap map(32, 24);
  std::vector<float> pixels(16 * 12 * 4);
  try {
    applyStrokePass(map.view(), good(), {pixels.data(), 16, 12});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("16x12"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("32x24"), std::string::npos) << e.what();
  }
}

TEST(StrokeStyleChecks, AStrokeOfALevelTheStyleDoesNotHaveIsRefused) {
  std::vector<float> pixels(8 * 8 * 4);
  Stroke s;
  s.level = 3;
  EXPECT_THROW(drawStrokes({s}, good(), {pixels.data(), 8, 8}), std::invalid_argument);
}

TEST(StrokeStyleChecks, LevelsAboveTheStylesCountAsItsTopLevel) {
  // A map with level 5 under a two-level style: both levels get outlines, nothing fails.
  const testing::LevelMap map = testing::LevelMap(40, 40).disc(20, 20, 10, 5);
  StrokeStyle s = good();
  s.keep = 1.0;
  const auto strokes = extractStrokes(map.view(), s);
  int level2 = 0;
  for (const Stroke& st : strokes) level2 += st.level == 2;
  EXPECT_GT(level2, 0);
}

}  // namespace
}  // namespace npr
