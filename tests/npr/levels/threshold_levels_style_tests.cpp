// Specification of npr_threshold's `edges`, `gradual` and `auto` as style data (media_style.h).
#include <gtest/gtest.h>

#include "npr/media_style.h"

namespace npr {
namespace {

ThresholdStyle levels(std::initializer_list<double> ts) {
  ThresholdStyle s;
  for (double t : ts) {
    ThresholdEntry e;
    e.threshold = t;
    e.colour = Rgbft{0.5f, 0.5f, 0.5f, 0, 0};
    s.entries.push_back(e);
  }
  return s;
}

std::string finalized(const ThresholdStyle& t) {
  MediaStyle m;
  m.threshold = t;
  return m.finalize();
}

TEST(ThresholdLevelsStyle, HardEdgesWithoutGradualKeepTheSearchAsItWas) {
  MediaStyle m;
  m.threshold = levels({0.2, 0.5});
  ASSERT_EQ(m.finalize(), "");
  EXPECT_FALSE(m.blendsLevels());
  EXPECT_FALSE(m.crossing.exactMaxDensity) << "the default look pays nothing for the new options";
  EXPECT_EQ(m.crossing.maxWindow, 0.0);
}

TEST(ThresholdLevelsStyle, GradualLevelsSearchTheMaximumExactlyInTheirRamps) {
  MediaStyle m;
  m.threshold = levels({0.2, 0.5});
  m.threshold->gradual = 0.1;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_TRUE(m.blendsLevels());
  EXPECT_DOUBLE_EQ(m.crossing.maxWindow, 0.05) << "half the ramp on either side of a threshold";
}

TEST(ThresholdLevelsStyle, SmoothEdgesSearchTheMaximumExactlyNearThresholds) {
  MediaStyle m;
  m.threshold = levels({0.2, 0.5, 0.6});
  m.threshold->edges = EdgeMode::Smooth;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_TRUE(m.blendsLevels());
  EXPECT_DOUBLE_EQ(m.crossing.maxWindow, 0.25 * (0.6 - 0.5)) << "a quarter of the narrowest gap";
  m.threshold->gradual = 0.04;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_DOUBLE_EQ(m.crossing.maxWindow, 0.02 + 0.25 * (0.6 - 0.5));
}

TEST(ThresholdLevelsStyle, ABoundedSpreadNarrowsTheSmoothEdgesWindowToItself) {
  MediaStyle m;
  m.threshold = levels({0.2, 0.5, 0.6});
  m.threshold->edges = EdgeMode::Smooth;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_DOUBLE_EQ(m.smoothWindow(), 0.025) << "no bound: a quarter of the narrowest gap";
  EXPECT_DOUBLE_EQ(m.smoothWindow(0.01), 0.01);
  EXPECT_DOUBLE_EQ(m.smoothWindow(0.5), 0.025) << "never wider than without a bound";
  EXPECT_DOUBLE_EQ(m.blendCrossing(0.01).maxWindow, 0.01);
  EXPECT_DOUBLE_EQ(m.blendCrossing(0.01).maxTolerance, m.crossing.maxTolerance);
  m.threshold->gradual = 0.04;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_DOUBLE_EQ(m.blendCrossing(0.01).maxWindow, 0.02 + 0.01) << "half the ramp is kept whole";
  m.threshold->edges = EdgeMode::Hard;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_EQ(m.smoothWindow(0.01), 0.0);
  EXPECT_DOUBLE_EQ(m.blendCrossing(0.01).maxWindow, 0.02);
}

TEST(ThresholdLevelsStyle, AGradualBelowZeroIsRefusedNamingItsValue) {
  ThresholdStyle t = levels({0.2, 0.5});
  t.gradual = -0.1;
  EXPECT_EQ(finalized(t), "npr_threshold: gradual must be 0 or more, not -0.1");
}

TEST(ThresholdLevelsStyle, AGradualWiderThanTheGapBetweenTwoThresholdsIsRefused) {
  ThresholdStyle t = levels({0.2, 0.5, 0.6});
  t.gradual = 0.15;
  EXPECT_EQ(finalized(t),
            "npr_threshold: gradual 0.15 is wider than the gap between thresholds 0.5 and 0.6 (entries 2 and 3): "
            "the levels' ramps would overlap");
  t.gradual = 0.1;  // exactly the gap: ramps touch
  EXPECT_EQ(finalized(t), "");
}

TEST(ThresholdLevelsStyle, AGradualThatWouldTintEmptySpaceIsRefused) {
  ThresholdStyle t = levels({0.05, 0.5});
  t.gradual = 0.12;
  const std::string e = finalized(t);
  EXPECT_NE(e.find("gradual 0.12 is more than twice the first threshold 0.05"), std::string::npos) << e;
}

TEST(ThresholdLevelsStyle, AutoLevelsOutsideOneTo32AreRefused) {
  for (int n : {0, 33, -1}) {
    ThresholdStyle t;
    t.automatic = AutoLevels{};
    t.automatic->count = n;
    EXPECT_EQ(finalized(t), "npr_threshold: auto needs 1 to 32 levels, not " + std::to_string(n));
  }
}

TEST(ThresholdLevelsStyle, AutoWithEntriesIsRefused) {
  ThresholdStyle t = levels({0.2});
  t.automatic = AutoLevels{};
  t.automatic->count = 3;
  EXPECT_EQ(finalized(t),
            "npr_threshold: auto 3 chooses the thresholds itself and cannot be combined with [threshold colour] entries");
}

TEST(ThresholdLevelsStyle, AnAutoBlockIsPendingUntilItsThresholdsAreChosen) {
  MediaStyle m;
  m.threshold = ThresholdStyle{};
  m.threshold->automatic = AutoLevels{};
  m.threshold->automatic->count = 3;
  ASSERT_EQ(m.finalize(), "");
  EXPECT_TRUE(m.autoPending());
  EXPECT_TRUE(m.thresholds.empty());
  const long sequence = m.sequence;
  ASSERT_EQ(m.chooseAutoThresholds({0.1, 0.2, 0.4}), "");
  EXPECT_FALSE(m.autoPending());
  EXPECT_EQ(m.thresholds, (std::vector<double>{0.1, 0.2, 0.4}));
  EXPECT_EQ(m.sequence, sequence) << "the frame pass keeps its parse order";
  // the default colours: rgb 0.25 at level 1 up to rgb 1 at level N
  EXPECT_FLOAT_EQ(m.threshold->entries[0].colour.red, 0.25f);
  EXPECT_FLOAT_EQ(m.threshold->entries[1].colour.green, 0.625f);
  EXPECT_FLOAT_EQ(m.threshold->entries[2].colour.blue, 1.0f);
}

TEST(ThresholdLevelsStyle, AutoColoursRampFromTheFirstToTheLastOrGoPerLevel) {
  MediaStyle m;
  m.threshold = ThresholdStyle{};
  m.threshold->automatic = AutoLevels{};
  m.threshold->automatic->count = 5;
  m.threshold->automatic->colours = {Rgbft{1, 0, 0, 0, 0}, Rgbft{0, 0, 1, 0, 0.5f}};
  ASSERT_EQ(m.finalize(), "");
  ASSERT_EQ(m.chooseAutoThresholds({0.1, 0.2, 0.3, 0.4, 0.5}), "");
  EXPECT_FLOAT_EQ(m.threshold->entries[0].colour.red, 1.0f);
  EXPECT_FLOAT_EQ(m.threshold->entries[2].colour.red, 0.5f);
  EXPECT_FLOAT_EQ(m.threshold->entries[2].colour.transmit, 0.25f);
  EXPECT_FLOAT_EQ(m.threshold->entries[4].colour.blue, 1.0f);

  MediaStyle p;
  p.threshold = ThresholdStyle{};
  p.threshold->automatic = AutoLevels{};
  p.threshold->automatic->count = 3;
  p.threshold->automatic->colours = {Rgbft{0.1f, 0, 0, 0, 0}, Rgbft{0.7f, 0, 0, 0, 0}, Rgbft{0.3f, 0, 0, 0, 0}};
  ASSERT_EQ(p.finalize(), "");
  ASSERT_EQ(p.chooseAutoThresholds({0.1, 0.2, 0.3}), "");
  EXPECT_FLOAT_EQ(p.threshold->entries[1].colour.red, 0.7f) << "N colours for N levels: one per level";
  EXPECT_FLOAT_EQ(p.threshold->entries[2].colour.red, 0.3f);
}

TEST(ThresholdLevelsStyle, AGradualTooWideForTheChosenThresholdsIsRefusedWhenTheyAreChosen) {
  MediaStyle m;
  m.threshold = ThresholdStyle{};
  m.threshold->automatic = AutoLevels{};
  m.threshold->automatic->count = 2;
  m.threshold->gradual = 0.2;
  ASSERT_EQ(m.finalize(), "") << "the thresholds are not known yet";
  const std::string e = m.chooseAutoThresholds({0.3, 0.4});
  EXPECT_NE(e.find("gradual 0.2 is wider than the gap between thresholds 0.3 and 0.4"), std::string::npos) << e;
}

TEST(ThresholdLevelsStyle, ALitBlockIsRefusedWithSmoothEdgesOrGradualLevels) {
  ThresholdStyle smooth = levels({0.2, 0.5});
  smooth.lit = LitStyle{};
  EXPECT_EQ(finalized(smooth), "");
  smooth.edges = EdgeMode::Smooth;
  EXPECT_EQ(finalized(smooth), "npr_threshold: a lit { } block cannot be combined with edges smooth");
  ThresholdStyle gradual = levels({0.2, 0.5});
  gradual.lit = LitStyle{};
  gradual.gradual = 0.1;
  EXPECT_EQ(finalized(gradual), "npr_threshold: a lit { } block cannot be combined with gradual 0.1");
}

}  // namespace
}  // namespace npr
