// hfBezierVolume(x, l, m, n, bbox, w): a trivariate Bezier function over the box bbox
// (xmin, ymin, zmin, xmax, ymax, zmax) with l x m x n control values w, R-intersected with the
// box itself (so it is negative outside). As in the original, the second index runs along z and
// the third along y: w[i m n + j n + k] weighs B_i(u) B_j(w) B_k(v) for (u, v, w) the point's
// coordinates in the box, and B_i the Bernstein polynomials of degree l-1, m-1, n-1.
#include <cmath>

#include "lib/common.h"
#include "lib/functions.h"

namespace hfvox::lib::fn {

using namespace detail;

namespace {

constexpr int kMaxControl = 21;  // the original's binomial table ends at degree 20

double binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// B_i^n(t) = C(n, i) (1 - t)^(n - i) t^i, with the original's pow (so 0^0 = 1).
void bernstein_all(int count, double t, double* out) {
  const int n = count - 1;
  for (int i = 0; i < count; ++i) out[i] = binomial(n, i) * std::pow(1.0 - t, n - i) * std::pow(t, i);
}

}  // namespace

double bezier_volume(const ArrayRef* args, int, CallContext& ctx) {
  const double* x = array(args, 0);
  const double lv = scalar(args, 1), mv = scalar(args, 2), nv = scalar(args, 3);
  const double* box = array(args, 4);
  const double* w = array(args, 5);
  if (!(lv >= 1 && lv <= kMaxControl && mv >= 1 && mv <= kMaxControl && nv >= 1 && nv <= kMaxControl)) {
    ctx.raise(ErrorKind::Model, "hfBezierVolume: l, m and n must be between 1 and 21");
    return kRejected;
  }
  const int l = static_cast<int>(lv), m = static_cast<int>(mv), n = static_cast<int>(nv);
  if (size(args, 5) < l * m * n) {
    ctx.raise(ErrorKind::IndexRange, "hfBezierVolume: w holds fewer than l*m*n control values");
    return kRejected;
  }
  if (box[3] == box[0] || box[4] == box[1] || box[5] == box[2]) {
    ctx.raise(ErrorKind::Model, "hfBezierVolume: the bounding box is flat");
    return kRejected;
  }
  const double u = (x[0] - box[0]) / (box[3] - box[0]);
  const double v = (x[1] - box[1]) / (box[4] - box[1]);
  const double t = (x[2] - box[2]) / (box[5] - box[2]);
  double bu[kMaxControl], bz[kMaxControl], by[kMaxControl];
  bernstein_all(l, u, bu);
  bernstein_all(m, t, bz);
  bernstein_all(n, v, by);
  double value = 0.0;
  for (int i = 0; i < l; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < n; ++k) value += bu[i] * bz[j] * by[k] * w[i * m * n + j * n + k];
  const double sx = (box[3] - x[0]) * (x[0] - box[0]);
  const double sy = (box[4] - x[1]) * (x[1] - box[1]);
  const double sz = (box[5] - x[2]) * (x[2] - box[2]);
  return r_intersection(r_intersection(r_intersection(sx, sy), sz), value);
}

}  // namespace hfvox::lib::fn
