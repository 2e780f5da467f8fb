// The Catmull-Rom cubic that stock POV-Ray's intp3 evaluates, written as weights of the four
// samples f(-1), f(0), f(1), f(2) at fraction t in [0,1] (internal to npr).
//   intp3: b = (fc-fa)/2, d = (fd-fb)/2, e = 2(fb-fc) + b + d, f = -3(fb-fc) - 2b - d,
//          value = ((e t + f) t + b) t + fb
// Collecting the coefficient of each sample gives (power basis, lowest degree first):
//   w(-1) = -t/2 + t^2 - t^3/2   = -t (1-t)^2 / 2
//   w( 0) = 1 - 5t^2/2 + 3t^3/2  = (1-t)(1 + t - 3t^2/2)
//   w( 1) = t/2 + 2t^2 - 3t^3/2
//   w( 2) = -t^2/2 + t^3/2       = -t^2 (1-t) / 2
#ifndef NPR_SRC_CATMULL_ROM_H
#define NPR_SRC_CATMULL_ROM_H

namespace npr {
namespace detail {

constexpr double kCatmullRomPower[4][4] = {
    {0.0, -0.5, 1.0, -0.5},
    {1.0, 0.0, -2.5, 1.5},
    {0.0, 0.5, 2.0, -1.5},
    {0.0, 0.0, -0.5, 0.5},
};

inline void catmullRomWeights(double t, double w[4]) {
  for (int o = 0; o < 4; ++o) {
    const double* a = kCatmullRomPower[o];
    w[o] = ((a[3] * t + a[2]) * t + a[1]) * t + a[0];
  }
}

}  // namespace detail
}  // namespace npr

#endif
