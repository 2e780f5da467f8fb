// Inclusion functions of the blob sums (lib/blobby.cpp). Each kernel is a function of the
// squared distance to its key point (exact over a box: each coordinate once) and does not
// increase with it, so each blob's term is bounded from the distance range; the terms are
// summed in fn's order.
#include <algorithm>
#include <cmath>

#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using detail::kRejected;
using interval::hull;
using interval::sqr;

namespace {

// |x - p_i|^2 as fn computes it: dx * dx + dy * dy + dz * dz.
Interval squared_distance(const Interval* x, const Interval& x0, const Interval& y0, const Interval& z0) {
  return sqr(x[0] - x0) + sqr(x[1] - y0) + sqr(x[2] - z0);
}

}  // namespace

// sum_i b_i exp(-a_i r_i^2) - T; a blob with b_i = 0 is skipped.
Interval blobby(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval* x = array(args, 0);
  const Interval *x0 = array(args, 1), *y0 = array(args, 2), *z0 = array(args, 3);
  const Interval *a = array(args, 4), *b = array(args, 5);
  const int n = size(args, 1);
  Interval f = Interval::point(0.0);
  for (int i = 0; i < n; ++i) {
    if (b[i].lo == 0.0 && b[i].hi == 0.0) continue;
    const Interval r2 = squared_distance(x, x0[i], y0[i], z0[i]);
    Interval term = b[i] * interval::exp(-a[i] * r2);
    if (b[i].contains(0.0)) term = hull(term, 0.0);  // the skipped blob
    f = f + term;
  }
  if (f.is_whole()) {  // terms of both signs that may overflow: fn's NaN check
    ctx.may_raise(ErrorKind::Model);
    return Interval::whole();
  }
  return f - scalar(args, 6);
}

namespace {

// Nishimura's kernel at r for the radius d: b (1 - 3 (r/d)^2) up to d/3, 1.5 b (1 - r/d)^2
// up to d, 0 beyond; every branch whose range of r meets the box's is taken.
Interval metaball_term(const Interval& r, const Interval& b, const Interval& d) {
  Outcomes out;
  if (d.lo <= 0.0) out.add(0.0);  // skipped
  if (d.hi <= 0.0) return out.get();
  const Interval dp{std::max(d.lo, DBL_TRUE_MIN), d.hi};
  const Interval third = interval::divide(dp, Interval::point(3.0));
  const Interval one = Interval::point(1.0);
  // r / d over the values of r that reach the branch.
  auto ratio = [&](double r_lo, double r_hi) { return interval::divide({std::max(r.lo, r_lo), std::min(r.hi, r_hi)}, dp); };
  if (possible(less_equal(r, third))) {
    const Interval rd = ratio(0.0, third.hi);
    out.add(b * (one - Interval::point(3.0) * rd * rd));
  }
  if (possible(both(greater(r, third), less(r, dp)))) {
    const Interval rd = ratio(third.lo, dp.hi);
    out.add(Interval::point(1.5) * b * (one - rd) * (one - rd));
  }
  if (possible(greater_equal(r, dp))) out.add(0.0);
  return out.get();
}

// Wyvill's kernel: 1 - 22 q/9 + 17 q^2/9 - 4 q^3/9, q = (r/d)^2, for r <= d; 1 for d = 0 (at
// the centre only); 0 beyond d. On q in [0, 1] it decreases, so it is bounded at the ends of
// q's range (widened by its rounding: a few ulps of terms of at most 22/9 + 17/9 + 4/9 + 1).
Interval soft_term(const Interval& r, const Interval& d) {
  Outcomes out;
  if (possible(greater(r, d))) out.add(0.0);
  if (!possible(less_equal(r, d))) return out.get();
  if (d.contains(0.0)) out.add(1.0);
  const Interval dp{std::max(d.lo, DBL_TRUE_MIN), d.hi};
  if (dp.lo <= dp.hi) {
    const Interval rd = interval::divide(r, dp);
    const Interval q = clamp(rd * rd, 0.0, 1.0);  // r <= d in this branch
    auto kernel = [](double v) { return 1.0 - 22.0 * v / 9.0 + 17.0 * v * v / 9.0 - 4.0 * v * v * v / 9.0; };
    out.add(monotone_abs(q, kernel, false, 64 * DBL_EPSILON));
  }
  return out.get();
}

}  // namespace

// sum_i m_i(r_i) - T.
Interval metaball(IntervalRef* args, int, IntervalContext&) {
  const Interval* x = array(args, 0);
  const Interval *x0 = array(args, 1), *y0 = array(args, 2), *z0 = array(args, 3);
  const Interval *b = array(args, 4), *d = array(args, 5);
  const int n = size(args, 1);
  Interval f = Interval::point(0.0);
  for (int i = 0; i < n; ++i) {
    const Interval r = interval::sqrt_nonneg(squared_distance(x, x0[i], y0[i], z0[i]));
    f = f + metaball_term(r, b[i], d[i]);
  }
  return f - scalar(args, 6);
}

// sum over the blobs within reach of their kernel, minus T.
Interval soft(IntervalRef* args, int, IntervalContext&) {
  const Interval* x = array(args, 0);
  const Interval *x0 = array(args, 1), *y0 = array(args, 2), *z0 = array(args, 3);
  const Interval* d = array(args, 4);
  const int n = size(args, 1);
  Interval f = Interval::point(0.0);
  for (int i = 0; i < n; ++i) {
    const Interval r = hypot(hypot(x[0] - x0[i], x[1] - y0[i]), x[2] - z0[i]);
    f = f + soft_term(r, d[i]);
  }
  return f - scalar(args, 5);
}

}  // namespace hfvox::lib::inclusion
