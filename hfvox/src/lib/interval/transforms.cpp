// Inclusion functions of the space transformations (lib/transforms.cpp): every one returns 1
// and writes the intervals of the transformed point into xt. Each repeats its transformation's
// operations on intervals; where fn may instead leave xt unchanged (a rejected parameter), the
// new interval is the hull of both outcomes.
#include <algorithm>
#include <cmath>

#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using interval::hull;

namespace {

const Interval kOne = Interval::point(1.0);

// xt[i] = outcome[i] where fn goes ahead, unchanged where it may reject (`may_reject`) or
// certainly does (`certain`).
void write(Interval* xt, const Interval* outcome, bool may_reject, bool certain) {
  for (int i = 0; i < 3; ++i) {
    if (certain) continue;
    xt[i] = may_reject ? hull(xt[i], outcome[i]) : outcome[i];
  }
}

// Whether some factor may be tiny (|s| < EPS rejects the whole call) or is certainly.
void check_factors(const Interval* s, bool* may_reject, bool* certain) {
  *may_reject = *certain = false;
  for (int i = 0; i < 3; ++i) {
    *may_reject = *may_reject || may_be_tiny(s[i]);
    *certain = *certain || is_tiny(s[i]);
  }
}

}  // namespace

Interval scale3d(IntervalRef* args, int, IntervalContext& ctx) {
  Interval* xt = array_inout(args, 0);
  const Interval s[3] = {scalar(args, 1), scalar(args, 2), scalar(args, 3)};
  bool may_reject, certain;
  check_factors(s, &may_reject, &certain);
  if (may_reject) ctx.may_raise(ErrorKind::Model);
  Interval out[3];
  for (int i = 0; i < 3; ++i) out[i] = certain ? xt[i] : divide_outside_eps(xt[i], s[i]);
  write(xt, out, may_reject, certain);
  return kOne;
}

Interval shift3d(IntervalRef* args, int, IntervalContext&) {
  Interval* xt = array_inout(args, 0);
  for (int i = 0; i < 3; ++i) xt[i] = xt[i] - scalar(args, i + 1);
  return kOne;
}

namespace {

// (p, q) rotated by -theta: p' = p cos + q sin, q' = -p sin + q cos (transforms.cpp's
// rotate_pair), theta an interval. cos and sin of an infinite angle are NaN.
void rotate_pair(Interval* xt, int p, int q, const Interval& theta) {
  if (!theta.finite()) {
    xt[p] = xt[q] = Interval::whole();
    return;
  }
  const Interval c = interval::cos(theta), s = interval::sin(theta);
  const Interval a = xt[p] * c + xt[q] * s;
  const Interval b = -xt[p] * s + xt[q] * c;
  xt[p] = a;
  xt[q] = b;
}

}  // namespace

Interval rotate3d_x(IntervalRef* args, int, IntervalContext&) {
  rotate_pair(array_inout(args, 0), 1, 2, scalar(args, 1));
  return kOne;
}
Interval rotate3d_y(IntervalRef* args, int, IntervalContext&) {
  rotate_pair(array_inout(args, 0), 2, 0, scalar(args, 1));
  return kOne;
}
Interval rotate3d_z(IntervalRef* args, int, IntervalContext&) {
  rotate_pair(array_inout(args, 0), 0, 1, scalar(args, 1));
  return kOne;
}

namespace {

// The angle (1 - t) theta1 + t theta2, t = (xt[axis] - c1) / (c2 - c1); c2 = c1 rejects.
Interval twist(IntervalRef* args, IntervalContext& ctx, int axis, int p, int q) {
  Interval* xt = array_inout(args, 0);
  const Interval c1 = scalar(args, 1), c2 = scalar(args, 2);
  const Interval th1 = scalar(args, 3), th2 = scalar(args, 4);
  const Interval span = c2 - c1;
  const bool may_reject = intersects(c1, c2);
  const bool certain = c1.is_point() && c2.is_point() && c1.lo == c2.lo;
  if (may_reject) ctx.may_raise(ErrorKind::Model);
  if (certain) return kOne;
  const Interval t = interval::divide(xt[axis] - c1, span);
  Interval out[3] = {xt[0], xt[1], xt[2]};
  rotate_pair(out, p, q, (kOne - t) * th1 + t * th2);
  write(xt, out, may_reject, false);
  return kOne;
}

}  // namespace

Interval twist_x(IntervalRef* args, int, IntervalContext& ctx) { return twist(args, ctx, 0, 1, 2); }
Interval twist_y(IntervalRef* args, int, IntervalContext& ctx) { return twist(args, ctx, 1, 2, 0); }
Interval twist_z(IntervalRef* args, int, IntervalContext& ctx) { return twist(args, ctx, 2, 0, 1); }

Interval stretch3d(IntervalRef* args, int, IntervalContext& ctx) {
  Interval* xt = array_inout(args, 0);
  const Interval* x0 = array(args, 1);
  const Interval s[3] = {scalar(args, 2), scalar(args, 3), scalar(args, 4)};
  bool may_reject, certain;
  check_factors(s, &may_reject, &certain);
  if (may_reject) ctx.may_raise(ErrorKind::Model);
  Interval out[3];
  for (int i = 0; i < 3; ++i) out[i] = certain ? xt[i] : x0[i] + divide_outside_eps(xt[i] - x0[i], s[i]);
  write(xt, out, may_reject, certain);
  return kOne;
}

namespace {

// The taper's scale: s1 below c1, s2 above c2, interpolated between (c2 = c1 rejects there);
// a scale below EPS in magnitude becomes 1. The other two coordinates are divided by it.
Interval taper(IntervalRef* args, IntervalContext& ctx, int axis, int p, int q) {
  Interval* xt = array_inout(args, 0);
  const Interval c1 = scalar(args, 1), c2 = scalar(args, 2);
  const Interval s1 = scalar(args, 3), s2 = scalar(args, 4);
  const Interval v = xt[axis];
  Outcomes scale;
  bool may_reject = false, certain = false;
  const Truth below = less(v, c1), above = both(negate(below), greater(v, c2));
  if (possible(below)) scale.add(s1);
  if (possible(above)) scale.add(s2);
  const Truth between = both(negate(below), negate(greater(v, c2)));
  if (possible(between)) {
    may_reject = intersects(c1, c2);
    certain = between == Truth::Yes && c1.is_point() && c2.is_point() && c1.lo == c2.lo;
    if (may_reject) ctx.may_raise(ErrorKind::Model);
    const Interval vb{std::max(v.lo, c1.lo), std::min(v.hi, c2.hi)};  // c1 <= v <= c2 here
    if (!certain && vb.lo <= vb.hi) {
      const Interval t = interval::divide(vb - c1, c2 - c1);
      scale.add((kOne - t) * s1 + t * s2);
    }
  }
  if (certain || !scale.any()) return kOne;
  const Interval sc = scale.get();
  Interval used = sc;  // the scale after "below EPS becomes 1"
  if (may_be_tiny(sc)) {
    const Pieces big = outside_eps(sc);
    used = kOne;
    for (int i = 0; i < big.count; ++i) used = hull(used, big.part[i]);
  }
  Interval out[3] = {xt[0], xt[1], xt[2]};
  out[p] = divide_outside_eps(xt[p], used);
  out[q] = divide_outside_eps(xt[q], used);
  write(xt, out, may_reject, false);
  return kOne;
}

}  // namespace

Interval taper_x(IntervalRef* args, int, IntervalContext& ctx) { return taper(args, ctx, 0, 1, 2); }
Interval taper_y(IntervalRef* args, int, IntervalContext& ctx) { return taper(args, ctx, 1, 2, 0); }
Interval taper_z(IntervalRef* args, int, IntervalContext& ctx) { return taper(args, ctx, 2, 0, 1); }

namespace {

// The potentials of the space maps over r (cubic: (1 - r)^3 / (1 + r) for r <= 1, else no
// move) or r^2 (exp(-r^2)), as transforms.cpp computes them.
Interval cubic_weight(const Interval& r2) {
  const Interval r = interval::sqrt_nonneg(r2);
  Outcomes w;
  if (r.hi > 1.0) w.add(0.0);  // !(r <= 1): no move, the same as weight 0
  if (r.lo <= 1.0) {
    const Interval rr{r.lo, std::min(r.hi, 1.0)};
    const Interval m = kOne - rr;
    w.add(interval::divide(m * m * m, kOne + rr));
  }
  return w.get();
}

// For each source/target pair the point moves by -w (target - source); the pairs apply in
// turn, and a zero influence scale stops the call where it is (earlier pairs stay applied).
Interval space_map(IntervalRef* args, IntervalContext& ctx, bool cubic) {
  Interval* xt = array_inout(args, 0);
  const Interval* from = array(args, 1);
  const Interval* to = array(args, 2);
  const Interval* b = array(args, 3);
  const int n = size(args, 1);
  Interval cur[3] = {xt[0], xt[1], xt[2]};
  Interval stopped[3] = {xt[0], xt[1], xt[2]};  // hull of the points where fn may stop
  bool may_stop = false;
  for (int i = 0; i + 2 < n; i += 3) {
    Interval dt[3], u[3];
    bool zero_possible = false, zero_certain = false;
    for (int k = 0; k < 3; ++k) {
      dt[k] = to[i + k] - from[i + k];
      const Interval scale = b[i + k] * (kOne + interval::abs(dt[k]));
      zero_possible = zero_possible || scale.contains(0.0);
      zero_certain = zero_certain || (scale.lo == 0.0 && scale.hi == 0.0);
      u[k] = interval::divide(cur[k] - to[i + k], scale);
    }
    if (zero_possible) {
      ctx.may_raise(ErrorKind::Model);
      for (int k = 0; k < 3; ++k) stopped[k] = may_stop ? hull(stopped[k], cur[k]) : cur[k];
      may_stop = true;
      if (zero_certain) break;
    }
    const Interval r2 = interval::sqr(u[0]) + interval::sqr(u[1]) + interval::sqr(u[2]);
    const Interval w = cubic ? cubic_weight(r2) : interval::exp(-r2);
    for (int k = 0; k < 3; ++k) cur[k] = cur[k] - w * dt[k];
  }
  for (int k = 0; k < 3; ++k) xt[k] = may_stop ? hull(stopped[k], cur[k]) : cur[k];
  return kOne;
}

}  // namespace

Interval space_map_cubic(IntervalRef* args, int, IntervalContext& ctx) { return space_map(args, ctx, true); }
Interval space_map_exp(IntervalRef* args, int, IntervalContext& ctx) { return space_map(args, ctx, false); }

}  // namespace hfvox::lib::inclusion
