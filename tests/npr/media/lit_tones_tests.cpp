// Specification of the lit cartoon levels' tones (npr/lit_tones.h) and of the checks of a
// `lit { }` block.
#include "npr/lit_tones.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace npr {
namespace {

Rgbft grey(float v, float filter = 0, float transmit = 0) { return Rgbft{v, v, v, filter, transmit}; }

bool same(const Rgbft& a, const Rgbft& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

ThresholdEntry level(double t, Rgbft lit, std::optional<Rgbft> shadow = std::nullopt) {
  ThresholdEntry e;
  e.threshold = t;
  e.colour = lit;
  e.shadow = shadow;
  return e;
}

LitStyle tones(int n) {
  LitStyle l;
  l.tones = n;
  return l;
}

TEST(LitTone, TwoTonesChangeAtTheTerminatorWhereTheNormalIsPerpendicularToTheLight) {
  EXPECT_EQ(litTone(-1.0, false, 2), 1);
  EXPECT_EQ(litTone(-1e-12, false, 2), 1);
  EXPECT_EQ(litTone(0.0, false, 2), 1) << "grazing light does not light";
  EXPECT_EQ(litTone(1e-12, false, 2), 2);
  EXPECT_EQ(litTone(1.0, false, 2), 2);
}

TEST(LitTone, NTonesCutTheLitSideIntoEqualBandsOfNDotL) {
  // tones 5: tone 1 for c <= 0, tone i for c in ((i-2)/4, (i-1)/4]
  for (int i = 2; i <= 5; ++i) {
    const double lo = (i - 2) / 4.0, hi = (i - 1) / 4.0;
    EXPECT_EQ(litTone(lo + 1e-9, false, 5), i) << "just above " << lo;
    EXPECT_EQ(litTone((lo + hi) / 2, false, 5), i);
    EXPECT_EQ(litTone(hi, false, 5), i) << "at " << hi;
  }
  EXPECT_EQ(litTone(1.5, false, 5), 5) << "a cosine above 1 (rounding) is the lit tone";
}

TEST(LitTone, PointsInShadowTakeTheShadowTone) {
  EXPECT_EQ(litTone(1.0, true, 2), 1);
  EXPECT_EQ(litTone(0.7, true, 4), 1);
}

TEST(LitTone, OneToneIsAlwaysToneOne) {
  for (double c : {-1.0, 0.0, 0.5, 1.0}) EXPECT_EQ(litTone(c, false, 1), 1);
}

TEST(LitTone, ANormalThatIsNotANumberGivesTheShadowTone) {
  EXPECT_EQ(litTone(std::nan(""), false, 3), 1);
}

TEST(LitToneColour, TwoTonesShowExactlyTheShadowColourOrExactlyTheLitColour) {
  const ThresholdEntry e = level(0.3, Rgbft{0.8f, 0.7f, 0.3f, 0.1f, 0.2f}, Rgbft{0.45f, 0.2f, 0.1f, 0.0f, 0.5f});
  EXPECT_TRUE(same(litToneColour(e, tones(2), 1), *e.shadow));
  EXPECT_TRUE(same(litToneColour(e, tones(2), 2), e.colour));
}

TEST(LitToneColour, ToneColoursAreEvenlySpacedFromShadowToLitOnAllFiveChannels) {
  const ThresholdEntry e = level(0.3, Rgbft{1.0f, 0.5f, 0.0f, 0.4f, 0.0f}, Rgbft{0.0f, 0.5f, 1.0f, 0.0f, 0.8f});
  const LitStyle l = tones(5);
  for (int i = 1; i <= 5; ++i) {
    const float w = float(i - 1) / 4.0f;
    const Rgbft c = litToneColour(e, l, i);
    EXPECT_FLOAT_EQ(c.red, w);
    EXPECT_FLOAT_EQ(c.green, 0.5f);
    EXPECT_FLOAT_EQ(c.blue, 1.0f - w);
    EXPECT_FLOAT_EQ(c.filter, 0.4f * w);
    EXPECT_FLOAT_EQ(c.transmit, 0.8f * (1.0f - w));
  }
  EXPECT_TRUE(same(litToneColour(e, l, 5), e.colour)) << "the top tone is the colour itself";
}

TEST(LitToneColour, OneToneIsTheLevelsColourUnlit) {
  const ThresholdEntry e = level(0.3, grey(0.8f, 0.1f, 0.2f), grey(0.2f));
  for (int t : {1, 2, 7}) EXPECT_TRUE(same(litToneColour(e, tones(1), t), e.colour));
}

TEST(LitToneColour, ALevelWithoutAShadowColourHasItsColourHalvedKeepingFilterAndTransmit) {
  const ThresholdEntry e = level(0.3, Rgbft{0.8f, 0.6f, 0.4f, 0.1f, 0.3f});
  const Rgbft s = shadowColourOf(e);
  EXPECT_FLOAT_EQ(s.red, 0.4f);
  EXPECT_FLOAT_EQ(s.green, 0.3f);
  EXPECT_FLOAT_EQ(s.blue, 0.2f);
  EXPECT_FLOAT_EQ(s.filter, 0.1f);
  EXPECT_FLOAT_EQ(s.transmit, 0.3f);
  EXPECT_TRUE(same(litToneColour(e, tones(2), 1), s));
}

TEST(LitToneColour, GoochTintsTheShadowToneCoolAndTheLitToneWarm) {
  const ThresholdEntry e = level(0.3, grey(0.8f), grey(0.4f));
  LitStyle l = tones(3);
  l.gooch = GoochTint{{1.0f, 0.9f, 0.7f}, {0.3f, 0.4f, 0.8f}};
  const Rgbft shadow = litToneColour(e, l, 1), middle = litToneColour(e, l, 2), lit = litToneColour(e, l, 3);
  EXPECT_FLOAT_EQ(shadow.red, 0.4f * 0.3f);
  EXPECT_FLOAT_EQ(shadow.blue, 0.4f * 0.8f);
  EXPECT_FLOAT_EQ(lit.red, 0.8f * 1.0f);
  EXPECT_FLOAT_EQ(lit.green, 0.8f * 0.9f);
  EXPECT_FLOAT_EQ(lit.blue, 0.8f * 0.7f);
  EXPECT_FLOAT_EQ(middle.red, 0.6f * 0.65f) << "halfway tone, halfway tint";
}

TEST(LitToneColour, AWhiteGoochTintChangesNothing) {
  const ThresholdEntry e = level(0.3, Rgbft{0.8f, 0.6f, 0.4f, 0, 0}, grey(0.1f));
  LitStyle plain = tones(4), white = tones(4);
  white.gooch = GoochTint{};
  for (int t = 1; t <= 4; ++t) EXPECT_TRUE(same(litToneColour(e, plain, t), litToneColour(e, white, t)));
}

ThresholdStyle block(std::initializer_list<ThresholdEntry> entries) {
  ThresholdStyle s;
  s.entries = entries;
  return s;
}

TEST(LitStyleCheck, AShadowColourWithoutLitIsRefusedNamingTheEntryAndTheKeyword) {
  MediaStyle m;
  m.threshold = block({level(0.1, grey(0.3f)), level(0.3, grey(0.8f), grey(0.4f))});
  const std::string e = m.finalize();
  EXPECT_NE(e.find("npr_threshold entry 2"), std::string::npos) << e;
  EXPECT_NE(e.find("'shadow'"), std::string::npos) << e;
  EXPECT_NE(e.find("lit"), std::string::npos) << e;
}

TEST(LitStyleCheck, FewerThanOneToneIsRefusedNamingTonesAndTheValue) {
  MediaStyle m;
  m.threshold = block({level(0.1, grey(0.3f))});
  m.threshold->lit = tones(0);
  const std::string e = m.finalize();
  EXPECT_NE(e.find("npr_threshold lit: tones 0"), std::string::npos) << e;
}

TEST(LitStyleCheck, ALightIndexBelowOneIsRefused) {
  MediaStyle m;
  m.threshold = block({level(0.1, grey(0.3f))});
  m.threshold->lit = tones(2);
  m.threshold->lit->light = 0;
  EXPECT_NE(m.finalize().find("npr_threshold lit: light 0"), std::string::npos);
}

TEST(LitStyleCheck, AShadowLevelBeyondTheBlocksLevelsIsRefused) {
  MediaStyle m;
  m.threshold = block({level(0.1, grey(0.3f)), level(0.3, grey(0.8f))});
  m.threshold->lit = tones(2);
  m.threshold->lit->shadowLevel = 3;
  EXPECT_NE(m.finalize().find("npr_threshold lit: shadow_level 3"), std::string::npos);
  m.threshold->lit->shadowLevel = 2;
  EXPECT_EQ(m.finalize(), "");
}

TEST(LitStyleCheck, CastingAShadowNeedsAThresholdBlock) {
  MediaStyle m;
  m.strokes = StrokeMediaStyle{};
  m.strokes->entries.push_back(StrokeEntry{0.1, {}});
  m.castsShadow = true;
  EXPECT_NE(m.finalize().find("npr_casts_shadow needs an npr_threshold"), std::string::npos);
}

TEST(LitStyleCheck, ALitBlockWithShadowColoursIsAccepted) {
  MediaStyle m;
  m.threshold = block({level(0.05, grey(0.3f), grey(0.15f)), level(0.3, grey(0.8f), grey(0.45f))});
  m.threshold->lit = tones(2);
  m.threshold->lit->castShadows = true;
  EXPECT_EQ(m.finalize(), "");
}

TEST(ShadowLevels, APointIsShadedByItsOwnLevelUnlessAShadowLevelIsChosen) {
  ThresholdStyle s = block({level(0.1, grey(0.3f)), level(0.3, grey(0.6f)), level(0.5, grey(0.9f))});
  s.lit = tones(2);
  EXPECT_EQ(selfShadowThreshold(s, 2), 0.3);
  EXPECT_EQ(castShadowThreshold(s), 0.1) << "other objects: the outermost level";
  s.lit->shadowLevel = 3;
  EXPECT_EQ(selfShadowThreshold(s, 1), 0.5);
  EXPECT_EQ(castShadowThreshold(s), 0.5);
}

TEST(ShadowLevels, TheMergedLevelOfAThresholdLevelFindsItsFirstCrossingAmongStrokeLevels) {
  MediaStyle m;
  m.threshold = block({level(0.1, grey(0.3f)), level(0.4, grey(0.6f))});
  m.strokes = StrokeMediaStyle{};
  for (double t : {0.05, 0.4, 0.6}) {
    StrokeEntry e;
    e.threshold = t;
    e.look.width = 1;
    m.strokes->entries.push_back(e);
  }
  ASSERT_EQ(m.finalize(), "");  // merged: 0.05 0.1 0.4 0.6
  EXPECT_EQ(mergedLevelOf(m, 0), 0);
  EXPECT_EQ(mergedLevelOf(m, 1), 2);
  EXPECT_EQ(mergedLevelOf(m, 2), 3);
}

}  // namespace
}  // namespace npr
