// The voxel-centred interpolant at one point as per-axis stencil weights and their weighted sum
// (internal to npr). The extended DF3 lookup and the OpenVDB lookup share it, so the same
// samples give the same density bit for bit whichever file they come from.
//   nearest:   w = {1}                    (the sample whose voxel holds the point)
//   trilinear: w = {1 - f, f}             (samples c, c+1; f the fraction between their centres)
//   tricubic:  w = Catmull-Rom weights    (samples c-1 .. c+2, catmull_rom.h)
#ifndef NPR_SRC_STENCIL_WEIGHTS_H
#define NPR_SRC_STENCIL_WEIGHTS_H

#include "catmull_rom.h"
#include "npr/density_lookup.h"

namespace npr {
namespace detail {

inline void stencilWeights(Interpolation mode, double f, double w[4]) {
  if (mode == Interpolation::Nearest) {
    w[0] = 1.0;
  } else if (mode == Interpolation::Trilinear) {
    w[0] = 1.0 - f;
    w[1] = f;
  } else {
    catmullRomWeights(f, w);
  }
}

// sum_k w[2][k] (sum_j w[1][j] (sum_i w[0][i] sample(i, j, k))) over the m^3 stencil, summed in
// this order (x innermost), as the DF3 lookup always did.
template <class Sample>
double stencilSum(int m, const double w[3][4], Sample&& sample) {
  double density = 0.0;
  for (int k = 0; k < m; ++k) {
    double plane = 0.0;
    for (int j = 0; j < m; ++j) {
      double row = 0.0;
      for (int i = 0; i < m; ++i) row += w[0][i] * sample(i, j, k);
      plane += w[1][j] * row;
    }
    density += w[2][k] * plane;
  }
  return density;
}

}  // namespace detail
}  // namespace npr

#endif
