// Specification of level_blend.h: the share of a pixel each cartoon level covers when the ray's
// maximum density changes linearly across the pixel, and the colour ramps of `gradual W`.
#include "npr/level_blend.h"

#include <gtest/gtest.h>

#include <random>

namespace npr {
namespace {

// The mean of f(m) over the pixel, m = m0 + gx ux + gy uy, by a K x K grid of sub-samples.
template <class F>
double supersampled(double m0, PixelSlope g, F f, int K = 800) {
  double sum = 0;
  for (int i = 0; i < K; ++i)
    for (int j = 0; j < K; ++j) {
      const double ux = (i + 0.5) / K - 0.5, uy = (j + 0.5) / K - 0.5;
      sum += f(m0 + g.dx * ux + g.dy * uy);
    }
  return sum / (double(K) * K);
}

double step(double m, double t) { return m >= t ? 1.0 : 0.0; }
double ramp(double m, double t, double w) { return std::clamp((m - t + w / 2) / w, 0.0, 1.0); }

TEST(LevelBlend, APixelWithoutSlopeIsTheStepAtItsCentre) {
  EXPECT_EQ(shareAtOrAbove(0.5, PixelSlope{}, 0.5), 1.0);
  EXPECT_EQ(shareAtOrAbove(0.4999, PixelSlope{}, 0.5), 0.0);
  EXPECT_EQ(meanRamp(0.3, PixelSlope{}, 0.3, 0.0), 1.0);
}

TEST(LevelBlend, AnEdgeAlongAnImageAxisCoversTheLinearShare) {
  // m rises by 0.4 per pixel along x only: the border is a vertical line at x = (T - m0) / 0.4
  const PixelSlope g{0.4, 0.0};
  EXPECT_NEAR(shareAtOrAbove(0.5, g, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(shareAtOrAbove(0.5, g, 0.54), 0.4, 1e-12);
  EXPECT_NEAR(shareAtOrAbove(0.5, g, 0.4), 0.75, 1e-12);
  EXPECT_EQ(shareAtOrAbove(0.5, g, 0.71), 0.0);
  EXPECT_EQ(shareAtOrAbove(0.5, g, 0.29), 1.0);
}

TEST(LevelBlend, ASlantedEdgeCoversTheAreaOfThePixelOnItsHighSide) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> slope(-0.6, 0.6), offset(-0.5, 0.5);
  for (int n = 0; n < 40; ++n) {
    const PixelSlope g{slope(rng), slope(rng)};
    const double m0 = 0.5, t = 0.5 + offset(rng) * (std::fabs(g.dx) + std::fabs(g.dy));
    const double expected = supersampled(m0, g, [t](double m) { return step(m, t); });
    EXPECT_NEAR(shareAtOrAbove(m0, g, t), expected, 2e-3) << "slope " << g.dx << ", " << g.dy << " t " << t;
  }
}

TEST(LevelBlend, ANearlyAxisAlignedEdgeKeepsItsDigits) {
  // b/a = 1e-6: the one-uniform limit, within (b/a)^2 of the exact share
  const PixelSlope g{0.3, 3e-7};
  EXPECT_NEAR(shareAtOrAbove(0.5, g, 0.56), 0.3, 1e-9);
}

TEST(LevelBlend, AGradualRampIsLinearOverItsWidthWithoutSlope) {
  EXPECT_EQ(meanRamp(0.39, PixelSlope{}, 0.5, 0.2), 0.0);
  EXPECT_NEAR(meanRamp(0.45, PixelSlope{}, 0.5, 0.2), 0.25, 1e-12);
  EXPECT_NEAR(meanRamp(0.5, PixelSlope{}, 0.5, 0.2), 0.5, 1e-12);
  EXPECT_EQ(meanRamp(0.61, PixelSlope{}, 0.5, 0.2), 1.0);
}

TEST(LevelBlend, AGradualRampOverASlantedPixelIsItsMeanOverThePixel) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> slope(-0.3, 0.3), at(0.3, 0.7);
  for (int n = 0; n < 30; ++n) {
    const PixelSlope g{slope(rng), slope(rng)};
    const double m0 = at(rng), t = 0.5, w = n % 3 == 0 ? 0.02 : 0.15;
    const double expected = supersampled(m0, g, [t, w](double m) { return ramp(m, t, w); });
    EXPECT_NEAR(meanRamp(m0, g, t, w), expected, 1e-3) << "slope " << g.dx << ", " << g.dy << " m0 " << m0;
  }
}

TEST(LevelBlend, LevelWeightsAreNonNegativeAndSumToOne) {
  const double T[3] = {0.2, 0.5, 0.8};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> m(0.0, 1.0), slope(-0.5, 0.5);
  for (int n = 0; n < 200; ++n) {
    const PixelSlope g{slope(rng), slope(rng)};
    const LevelWeights w = levelWeights(m(rng), &g, T, 3, n % 2 ? 0.25 : 0.0);
    double sum = 0;
    for (int j = 0; j <= 3; ++j) {
      EXPECT_GE(w.weight[std::size_t(j)], 0.0);
      sum += w.weight[std::size_t(j)];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(LevelBlend, APixelOnOneBorderSharesItBetweenTheTwoLevels) {
  const double T[3] = {0.2, 0.5, 0.8};
  const PixelSlope g{0.1, 0.0};
  const LevelWeights w = levelWeights(0.51, &g, T, 3, 0.0);  // border T2 at x = -0.1
  EXPECT_NEAR(w.weight[1], 0.4, 1e-12);
  EXPECT_NEAR(w.weight[2], 0.6, 1e-12);
  EXPECT_EQ(w.weight[0], 0.0);
  EXPECT_EQ(w.weight[3], 0.0);
}

TEST(LevelBlend, BelowTheFirstRampTheRayShowsWhatLiesBehind) {
  const double T[2] = {0.2, 0.5};
  const LevelWeights w = levelWeights(0.14, nullptr, T, 2, 0.1);
  EXPECT_EQ(w.weight[0], 1.0);
  const LevelWeights half = levelWeights(0.2, nullptr, T, 2, 0.1);
  EXPECT_NEAR(half.weight[0], 0.5, 1e-12) << "level 1 fades in over [T1 - W/2, T1 + W/2]";
  EXPECT_NEAR(half.weight[1], 0.5, 1e-12);
}

TEST(LevelBlend, AFullWeightShowsExactlyThatLevelOverWhatLiesBehind) {
  ThresholdStyle style;
  style.entries.resize(2);
  style.entries[0].colour = Rgbft{0.2f, 0.3f, 0.4f, 0.0f, 0.5f};
  style.entries[1].colour = Rgbft{0.9f, 0.8f, 0.7f, 0.25f, 0.0f};
  const Rgbft behind{0.1f, 0.6f, 0.3f, 0.0f, 1.0f};
  const double T[2] = {0.2, 0.5};
  const LevelWeights w = levelWeights(0.6, nullptr, T, 2, 0.0);
  const Rgbft a = blendLevels(w, style, behind), b = compositeOver(style.entries[1].colour, behind);
  EXPECT_EQ(a.red, b.red);
  EXPECT_EQ(a.green, b.green);
  EXPECT_EQ(a.blue, b.blue);
  EXPECT_EQ(a.filter, b.filter);
  EXPECT_EQ(a.transmit, b.transmit);
}

TEST(LevelBlend, AHalfCoveredPixelIsTheMeanOfTheTwoComposites) {
  ThresholdStyle style;
  style.entries.resize(1);
  style.entries[0].colour = Rgbft{1.0f, 1.0f, 1.0f, 0.0f, 0.0f};
  const Rgbft behind{0.0f, 0.0f, 0.5f, 0.0f, 1.0f};
  const double T[1] = {0.5};
  const PixelSlope g{0.2, 0.0};
  const Rgbft c = blendLevels(levelWeights(0.5, &g, T, 1, 0.0), style, behind);
  EXPECT_NEAR(c.red, 0.5, 1e-6);
  EXPECT_NEAR(c.blue, 0.75, 1e-6);
  EXPECT_NEAR(c.transmit, 0.5, 1e-6);
}

TEST(LevelBlend, ColourAutoLevelsBlendTheSmokeLayersOfTheirThresholds) {
  ThresholdStyle style;
  style.entries.resize(2);
  style.entries[0].threshold = 0.2;
  style.entries[1].threshold = 0.5;
  style.colourAuto = true;
  const Rgbft behind{0.0f, 0.0f, 1.0f, 0.0f, 1.0f};
  const double T[2] = {0.2, 0.5};
  const PixelSlope g{0.2, 0.0};
  const Rgbft c = blendLevels(levelWeights(0.5, &g, T, 2, 0.0), style, behind);
  const Rgbft one = compositeOver(thresholdLevelColour(style, 1), behind);
  const Rgbft two = compositeOver(thresholdLevelColour(style, 2), behind);
  EXPECT_NEAR(c.red, 0.5 * (one.red + two.red), 1e-6) << "half the pixel at each level";
  EXPECT_NEAR(c.blue, 0.5 * (one.blue + two.blue), 1e-6);
  EXPECT_NE(one.red, two.red) << "the two layers differ, so the test can tell them apart";
}

}  // namespace
}  // namespace npr
