// hfConvPoint's inclusion function: sum_k 1 / (1 + S_k^2 |x - p_k|^2)^2 - T repeated on
// intervals in fn's order (lib/convolution.cpp). The squared distance has each coordinate once
// and the kernel decreases in it, so each term is exact up to fn's rounding.
#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using interval::sqr;

Interval conv_point(IntervalRef* args, int, IntervalContext&) {
  const Interval* x = array(args, 0);
  const Interval* v = array(args, 1);
  const Interval* s = array(args, 2);
  const int n = size(args, 2);
  const Interval one = Interval::point(1.0);
  Interval f = Interval::point(0.0);
  for (int k = 0; k < n; ++k) {
    const Interval dx = v[3 * k] - x[0], dy = v[3 * k + 1] - x[1], dz = v[3 * k + 2] - x[2];
    const Interval w = one + sqr(s[k]) * (sqr(dx) + sqr(dy) + sqr(dz));
    if (w.is_whole()) return Interval::whole();  // 0 * inf: NaN
    f = f + interval::divide(one, {w.lo * w.lo, w.hi * w.hi});  // w >= 1
  }
  return f - scalar(args, 3);
}

}  // namespace hfvox::lib::inclusion
