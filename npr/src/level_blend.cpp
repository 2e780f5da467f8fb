#include "npr/level_blend.h"

#include <algorithm>
#include <cmath>

namespace npr {
namespace {

double p1(double x) { return x > 0 ? x : 0; }
double p2(double x) { return x > 0 ? 0.5 * x * x : 0; }
double p3(double x) { return x > 0 ? x * x * x / 6.0 : 0; }

// s = gx ux + gy uy over the pixel: the sum of uniforms on [-a, a] and [-b, b], a >= b >= 0.
struct SlopeSpread {
  double a = 0, b = 0;
  explicit SlopeSpread(const PixelSlope& g) {
    a = 0.5 * std::fabs(g.dx);
    b = 0.5 * std::fabs(g.dy);
    if (b > a) std::swap(a, b);
  }
  bool none() const { return !(a > 0); }
  // Below this b/a the two-uniform formulas lose digits; the one-uniform limit is then within
  // (b/a)^2 of them.
  bool oneDimensional() const { return b < 1e-4 * a; }

  // F(x) = P(s <= x)
  double distribution(double x) const {
    if (x >= a + b) return 1;
    if (x <= -(a + b)) return 0;
    double f;
    if (oneDimensional())
      f = (p1(x + a) - p1(x - a)) / (2 * a);
    else
      f = (p2(x + a + b) - p2(x + a - b) - p2(x - a + b) + p2(x - a - b)) / (4 * a * b);
    return std::clamp(f, 0.0, 1.0);
  }
  // G(x) = integral of F from -infinity to x (= x beyond the support: the mean of s is 0)
  double integral(double x) const {
    if (x >= a + b) return x;
    if (x <= -(a + b)) return 0;
    if (oneDimensional()) return (p2(x + a) - p2(x - a)) / (2 * a);
    return (p3(x + a + b) - p3(x + a - b) - p3(x - a + b) + p3(x - a - b)) / (4 * a * b);
  }
};

double ramp(double m, double threshold, double width) {
  if (!(width > 0)) return m >= threshold ? 1.0 : 0.0;
  return std::clamp((m - threshold + 0.5 * width) / width, 0.0, 1.0);
}

}  // namespace

double shareAtOrAbove(double m0, const PixelSlope& slope, double t) {
  const SlopeSpread s(slope);
  if (s.none()) return m0 >= t ? 1.0 : 0.0;
  return 1.0 - s.distribution(t - m0);
}

double meanRamp(double m0, const PixelSlope& slope, double threshold, double width) {
  const SlopeSpread s(slope);
  if (s.none()) return ramp(m0, threshold, width);
  // A ramp much narrower than the spread over the pixel is a step (and its formula would
  // divide tiny differences by a tiny width).
  if (!(width > 1e-9 * (s.a + s.b))) return 1.0 - s.distribution(threshold - m0);
  const double hi = s.integral(threshold + 0.5 * width - m0);
  const double lo = s.integral(threshold - 0.5 * width - m0);
  return std::clamp(1.0 - (hi - lo) / width, 0.0, 1.0);
}

LevelWeights levelWeights(double m0, const PixelSlope* slope, const double* thresholds, int count,
                          double gradual) {
  LevelWeights w;
  w.count = std::clamp(count, 0, kMaxThresholdLevels);
  const PixelSlope flat;
  const PixelSlope& g = slope ? *slope : flat;
  double above = 1.0;  // E[ramp_j], ramp_0 = 1
  for (int j = 1; j <= w.count; ++j) {
    // Non-overlapping ramps are nested; min() keeps rounding from making a weight negative.
    const double next = std::min(above, meanRamp(m0, g, thresholds[j - 1], gradual));
    w.weight[std::size_t(j - 1)] = above - next;
    above = next;
  }
  w.weight[std::size_t(w.count)] = above;
  return w;
}

Rgbft blendLevels(const LevelWeights& weights, const ThresholdStyle& style, const Rgbft& behind) {
  double sum[5] = {0, 0, 0, 0, 0};
  auto add = [&sum](double w, const Rgbft& c) {
    sum[0] += w * c.red;
    sum[1] += w * c.green;
    sum[2] += w * c.blue;
    sum[3] += w * c.filter;
    sum[4] += w * c.transmit;
  };
  add(weights.weight[0], behind);
  const int n = std::min<int>(weights.count, int(style.entries.size()));
  for (int j = 1; j <= n; ++j) {
    const double w = weights.weight[std::size_t(j)];
    if (w > 0) add(w, compositeOver(thresholdLevelColour(style, j), behind));
  }
  Rgbft out;
  out.red = float(sum[0]);
  out.green = float(sum[1]);
  out.blue = float(sum[2]);
  out.filter = float(sum[3]);
  out.transmit = float(sum[4]);
  return out;
}

}  // namespace npr
