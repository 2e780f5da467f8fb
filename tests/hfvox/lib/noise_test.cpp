// The deterministic noise (lib/noise.h) and the functions built on it: hfA_NoiseP,
// hfA_Turbulence, hfNoiseG, hfA_NoiseG.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "call.h"
#include "lib/noise.h"

namespace hfvox::lib::testing {
namespace {

TEST(Noise, TheSameSeedGivesTheSameNoiseAndAnotherSeedAnother) {
  const NoiseTables a(42), b(42), c(43);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = 0.37 * i, y = 1.1 - 0.21 * i, z = 0.05 * i * i;
    EXPECT_EQ(a.gradient_noise(x, y, z), b.gradient_noise(x, y, z));
    differ += a.gradient_noise(x, y, z) != c.gradient_noise(x, y, z);
  }
  EXPECT_GT(differ, 90);
}

TEST(Noise, DefaultTablesUseTheDocumentedDefaultSeed) {
  const NoiseTables d, s(NoiseTables::kDefaultSeed);
  EXPECT_EQ(d.seed(), NoiseTables::kDefaultSeed);
  EXPECT_EQ(d.gradient_noise(0.3, 0.6, 0.9), s.gradient_noise(0.3, 0.6, 0.9));
}

TEST(Noise, IsExactlyZeroAtLatticePointsEvenFarOut) {
  const NoiseTables n;
  for (double v : {0.0, 1.0, -1.0, 17.0, -255.0, 256.0, 1e7, -1e7, 123456789.0, 4503599627370496.0}) {
    EXPECT_EQ(n.gradient_noise(v, 3.0, -2.0), 0.0) << v;
    EXPECT_EQ(n.gradient_noise(1.0, v, v), 0.0) << v;
  }
}

TEST(Noise, StaysInMinusOneToOneAndUsesMostOfThatRange) {
  const NoiseTables n(7);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  double lo = 0, hi = 0;
  for (int i = 0; i < 200000; ++i) {
    const double g = n.gradient_noise(u(rng), u(rng), u(rng));
    ASSERT_GE(g, -1.0);
    ASSERT_LE(g, 1.0);
    lo = std::min(lo, g);
    hi = std::max(hi, g);
  }
  EXPECT_LT(lo, -0.6);
  EXPECT_GT(hi, 0.6);
}

TEST(Noise, IsContinuousAtLargeCoordinates) {
  // The noise's gradient is bounded (|grad g| <= 13 with the 2/sqrt(3) scale), so steps of h
  // may change it by at most 13 h; at 1e7 the fractional part must still be resolved.
  const NoiseTables n;
  for (double base : {0.5, 1e7 + 0.25, -1e7 - 0.7, 3e9 + 0.1}) {
    for (double h : {1e-3, 1e-6}) {
      double prev = n.gradient_noise(base, 2.5, 0.3);
      for (int i = 1; i <= 200; ++i) {
        const double g = n.gradient_noise(base + i * h, 2.5, 0.3);
        ASSERT_LE(std::fabs(g - prev), 13 * h * 1.0001 + 1e-15) << base << " step " << i;
        prev = g;
      }
    }
  }
}

TEST(Noise, CrossesCellFacesContinuously) {
  const NoiseTables n(3);
  for (double face : {1.0, 255.0, 256.0, -1.0, 1e7}) {
    const double below = n.gradient_noise(std::nextafter(face, -1e300), 0.4, 0.7);
    const double at = n.gradient_noise(face, 0.4, 0.7);
    EXPECT_NEAR(below, at, 1e-9 * std::max(1.0, face));
  }
}

TEST(Noise, NonFiniteCoordinatesGiveZero) {
  const NoiseTables n;
  EXPECT_EQ(n.gradient_noise(INFINITY, 0.5, 0.5), 0.0);
  EXPECT_EQ(n.gradient_noise(NAN, 0.5, 0.5), 0.0);
}

TEST(NoiseP, IsTheGradientNoiseOfTheCallContext) {
  const NoiseTables n(99);
  EXPECT_EQ(Call("hfa_noisep", n).array({0.3, 1.7, -2.2}).run(), n.gradient_noise(0.3, 1.7, -2.2));
}

TEST(Turbulence, IsOneOctaveForTheThesisFrequencies) {
  const NoiseTables& n = default_noise();
  for (double freq : {1.5, 1.05}) {
    const std::vector<double> x = {0.3, -2.1, 1.7};
    const double t = Call("hfa_turbulence").array(x).scalar(freq).run();
    EXPECT_DOUBLE_EQ(t, std::fabs(n.gradient_noise(x[0] * freq, x[1] * freq, x[2] * freq)) / freq);
  }
}

TEST(Turbulence, SumsOctavesWhileTheFrequencyIsAtLeastOne) {
  const NoiseTables& n = default_noise();
  const std::vector<double> x = {0.3, -2.1, 1.7};
  const double t = Call("hfa_turbulence").array(x).scalar(5.0).run();
  double ref = 0;
  for (double f : {5.0, 2.5, 1.25}) ref += std::fabs(n.gradient_noise(x[0] * f, x[1] * f, x[2] * f)) / f;
  EXPECT_DOUBLE_EQ(t, ref);
  EXPECT_EQ(Call("hfa_turbulence").array(x).scalar(0.99).run(), 0.0) << "no octave below 1, as the original";
}

TEST(Turbulence, StaysInZeroToOneForTheThesisCallsEverywhere) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  for (double freq : {1.5, 1.05}) {
    double hi = 0;
    for (int i = 0; i < 50000; ++i) {
      const double t = Call("hfa_turbulence").array({u(rng), u(rng), u(rng)}).scalar(freq).run();
      ASSERT_GE(t, 0.0);
      ASSERT_LE(t, 1.0);
      hi = std::max(hi, t);
    }
    EXPECT_GT(hi, 0.3) << "the density varies";
  }
}

TEST(Turbulence, StaysInRangeAndContinuousAtLargeCoordinates) {
  double prev = Call("hfa_turbulence").array({1e7, 1e7, 1e7}).scalar(1.5).run();
  for (int i = 1; i <= 100; ++i) {
    const double d = i * 1e-6;
    const double t = Call("hfa_turbulence").array({1e7 + d, 1e7, 1e7 + d}).scalar(1.5).run();
    ASSERT_GE(t, 0.0);
    ASSERT_LE(t, 1.0);
    ASSERT_LE(std::fabs(t - prev), 13 * 1e-6 * std::sqrt(2.0) * 1.5 / 1.5 + 1e-15);
    prev = t;
  }
  EXPECT_EQ(Call("hfa_turbulence").array({2.0, 4.0, -6.0}).scalar(1.0).run(), 0.0)
      << "zero at lattice points";
}

TEST(NoiseG, IsGardnersSeriesProduct) {
  const std::vector<double> x = {0.4, -1.2, 2.0};
  const double amp = 2.5, freq = 0.7, phase = 1.4;
  auto series = [&](double v, double w) { return amp * std::sin(freq * v) + amp / 1.17 * std::sin(freq * v / 1.35 + phase * std::sin(freq * w)); };
  const double ref = series(x[0], x[2]) * series(x[1], x[0]) * series(x[2], x[1]);
  EXPECT_NEAR(Call("hfnoiseg").array(x).scalar(amp).scalar(freq).scalar(phase).run(), ref, 1e-14);
}

TEST(NoiseG, AttributeVersionIsNormalisedToZeroOne) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 2000; ++i) {
    const double v = Call("hfa_noiseg").array({u(rng), u(rng), u(rng)}).scalar(1.3).scalar(0.8).run();
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0);
  }
  EXPECT_DOUBLE_EQ(Call("hfa_noiseg").array({0, 0, 0}).scalar(1.3).scalar(0.8).run(), 0.5);
}

}  // namespace
}  // namespace hfvox::lib::testing
