// Sums of radial kernels around key points ("blobs"): Blinn's blobby model, Nishimura's
// metaballs and Wyvill's soft objects, as in the original library. Every kernel is finite for
// every finite input; the center and coefficient arrays have one entry per blob (checked when
// the call is compiled).
#include <cmath>

#include "lib/common.h"
#include "lib/functions.h"

namespace hfvox::lib::fn {

using namespace detail;

// hfBlobby(x, x0, y0, z0, a, b, T) = sum_i b_i exp(-a_i r_i^2) - T.
double blobby(const ArrayRef* args, int, CallContext& ctx) {
  const double* x = array(args, 0);
  const double *x0 = array(args, 1), *y0 = array(args, 2), *z0 = array(args, 3);
  const double *a = array(args, 4), *b = array(args, 5);
  const int n = size(args, 1);
  double f = 0.0;
  for (int i = 0; i < n; ++i) {
    if (b[i] == 0.0) continue;  // no contribution, even where exp overflows (0 * inf)
    const double dx = x[0] - x0[i], dy = x[1] - y0[i], dz = x[2] - z0[i];
    f += b[i] * std::exp(-a[i] * (dx * dx + dy * dy + dz * dz));
  }
  if (std::isnan(f)) {  // blobs of both signs overflowing: a negative a makes exp grow
    ctx.raise(ErrorKind::Model, "hfBlobby: the field overflows (a negative a makes exp(-a r^2) grow without bound)");
    return kRejected;
  }
  return f - scalar(args, 6);
}

// hfMetaball(x, x0, y0, z0, b, d, T) = sum_i m_i(r_i) - T with
//   m(r) = b (1 - 3 r^2/d^2) for r <= d/3, 1.5 b (1 - r/d)^2 for d/3 < r < d, 0 beyond;
// blobs with d <= 0 are skipped, as in the original.
double metaball(const ArrayRef* args, int, CallContext&) {
  const double* x = array(args, 0);
  const double *x0 = array(args, 1), *y0 = array(args, 2), *z0 = array(args, 3);
  const double *b = array(args, 4), *d = array(args, 5);
  const int n = size(args, 1);
  double f = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!(d[i] > 0.0)) continue;
    const double dx = x[0] - x0[i], dy = x[1] - y0[i], dz = x[2] - z0[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double rd = r / d[i];
    if (r <= d[i] / 3.0) {
      f += b[i] * (1.0 - 3.0 * rd * rd);
    } else if (r < d[i]) {
      f += 1.5 * b[i] * (1.0 - rd) * (1.0 - rd);
    }
  }
  return f - scalar(args, 6);
}

// hfSoft(x, x0, y0, z0, d, T) = sum over blobs with r <= d of
//   1 - 22 r^2/(9 d^2) + 17 r^4/(9 d^4) - 4 r^6/(9 d^6), minus T.
// A blob with d = 0 reaches only its centre, where the kernel's limit is 1.
double soft(const ArrayRef* args, int, CallContext&) {
  const double* x = array(args, 0);
  const double *x0 = array(args, 1), *y0 = array(args, 2), *z0 = array(args, 3);
  const double* d = array(args, 4);
  const int n = size(args, 1);
  double f = 0.0;
  for (int i = 0; i < n; ++i) {
    // r from hypot and the kernel in q = (r/d)^2, so that tiny radii do not underflow to 0/0.
    const double r = std::hypot(std::hypot(x[0] - x0[i], x[1] - y0[i]), x[2] - z0[i]);
    if (!(r <= d[i])) continue;
    if (d[i] == 0.0) {
      f += 1.0;
      continue;
    }
    const double q = (r / d[i]) * (r / d[i]);
    f += 1.0 - 22.0 * q / 9.0 + 17.0 * q * q / 9.0 - 4.0 * q * q * q / 9.0;
  }
  return f - scalar(args, 5);
}

}  // namespace hfvox::lib::fn
