// How much of each cartoon level a ray's colour shows, for `edges smooth` and `gradual W`
// (npr_threshold; the thesis's first direction of future work: "a notched line ... has to be
// changed to a gradual line").
//
// A ray reaches level k when its maximum density m along the segment is >= Tk. Two things
// soften that step:
//   gradual W   level k's colour ramps in over densities [Tk - W/2, Tk + W/2]:
//                 ramp_k(m) = clamp((m - Tk + W/2) / W, 0, 1)      (W = 0: the step m >= Tk);
//   pixel slope the pixel is a unit square over which m changes linearly,
//                 m(u) = m0 + gx ux + gy uy,   u uniform in [-1/2, 1/2]^2,
//               (gx, gy: the change of m from one pixel to the next along x and y), and the
//               pixel shows the mean of ramp_k over it, which is what a pixel supersampled
//               infinitely often shows with a hard border.
// Level j's weight is then E[ramp_j] - E[ramp_{j+1}] (ramp_0 = 1, ramp_{n+1} = 0); weight 0
// belongs to what lies behind the media. The weights sum to 1 and are >= 0 when the ramps do
// not overlap (W <= the gap between neighbouring thresholds).
//
// The mean: s = gx ux + gy uy is the sum of two uniform variables on [-a, a] and [-b, b],
// a = |gx|/2, b = |gy|/2, whose distribution function and its integral are box splines:
//   F(x) = [p2(x+a+b) - p2(x+a-b) - p2(x-a+b) + p2(x-a-b)] / (4ab),   p2(x) = max(x,0)^2 / 2,
//   G(x) = [p3(x+a+b) - p3(x+a-b) - p3(x-a+b) + p3(x-a-b)] / (4ab),   p3(x) = max(x,0)^3 / 6,
// (G' = F; for b -> 0 they become the uniform [p1(x+a) - p1(x-a)] / (2a) and [p2 ...] / (2a)).
// Then P(m >= t) = 1 - F(t - m0), and
//   E[ramp_k] = 1 - (G(Tk + W/2 - m0) - G(Tk - W/2 - m0)) / W    (W > 0),
//   E[step_k] = 1 - F(Tk - m0)                                    (W = 0).
#ifndef NPR_LEVEL_BLEND_H
#define NPR_LEVEL_BLEND_H

#include <array>

#include "npr/media_style.h"
#include "npr/threshold_crossings.h"

namespace npr {

// The change of a ray's maximum density from one pixel to the next, along image x and y.
struct PixelSlope {
  double dx = 0, dy = 0;
};

// Share of the pixel where m >= t, for m0 at the pixel centre (1 - F(t - m0) above; with no
// slope the step m0 >= t).
double shareAtOrAbove(double m0, const PixelSlope& slope, double t);

// The mean over the pixel of ramp(m) = clamp((m - T + W/2) / W, 0, 1) (W = 0: the step).
double meanRamp(double m0, const PixelSlope& slope, double threshold, double width);

// weight[j], j = 0..count: the share of level j (0 = what lies behind). Without a slope
// (nullptr) the pixel is the single point m0.
struct LevelWeights {
  int count = 0;
  std::array<double, kMaxThresholdLevels + 1> weight{};
};
LevelWeights levelWeights(double m0, const PixelSlope* slope, const double* thresholds, int count,
                          double gradual);

// The colour the levels put over `behind`: sum_j weight[j] compositeOver(colour_j, behind),
// colour_j = thresholdLevelColour(style, j) (an entry's colour, or colour auto's smoke layer),
// with level 0 being `behind` itself.
Rgbft blendLevels(const LevelWeights& weights, const ThresholdStyle& style, const Rgbft& behind);

}  // namespace npr

#endif
