// hfBezierVolume's inclusion function (lib/bezier.cpp): the Bernstein sum repeated on
// intervals in fn's order (each power of an interval exact up to pow's rounding), then the
// R-intersections with the box's slabs. Control counts l, m, n that vary over the box (they
// change the sum's shape): the whole line.
#include <algorithm>
#include <cmath>

#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using detail::kRejected;
using interval::hull;

namespace {

constexpr int kMaxControl = 21;

double binomial(int n, int k) {  // as lib/bezier.cpp
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// v^k over v for a whole k >= 0 (pow(v, 0) = 1), widened for pow.
Interval power(const Interval& v, int k) {
  if (k == 0) return Interval::point(1.0);
  Interval r;
  if (k % 2 == 1) {
    r = {std::pow(v.lo, k), std::pow(v.hi, k)};
  } else {
    r = {std::pow(mag_min(v), k), std::pow(mag_max(v), k)};
  }
  return interval::widen_ulps(r, interval::kLibmUlps);
}

void bernstein_all(int count, const Interval& t, Interval* out) {
  const int n = count - 1;
  const Interval one_t = Interval::point(1.0) - t;
  for (int i = 0; i < count; ++i) out[i] = Interval::point(binomial(n, i)) * power(one_t, n - i) * power(t, i);
}

}  // namespace

Interval bezier_volume(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval* x = array(args, 0);
  const Interval lv = scalar(args, 1), mv = scalar(args, 2), nv = scalar(args, 3);
  const Interval* box = array(args, 4);
  const Interval* w = array(args, 5);
  Outcomes out;
  const Interval counts[3] = {lv, mv, nv};
  bool in_range = true, out_of_range = false;
  for (const Interval& c : counts) {
    in_range = in_range && c.lo >= 1 && c.hi <= kMaxControl;
    out_of_range = out_of_range || !(c.hi >= 1 && c.lo <= kMaxControl);
  }
  if (!in_range) {
    ctx.may_raise(ErrorKind::Model);
    out.add(kRejected);
  }
  if (out_of_range) return out.get();
  if (!lv.is_point() || !mv.is_point() || !nv.is_point()) {
    ctx.may_raise(ErrorKind::IndexRange);
    return Interval::whole();
  }
  const int l = static_cast<int>(lv.lo), m = static_cast<int>(mv.lo), n = static_cast<int>(nv.lo);
  if (size(args, 5) < l * m * n) {
    ctx.may_raise(ErrorKind::IndexRange);
    out.add(kRejected);
    return out.get();
  }
  Interval extent[3];
  bool flat_possible = false;
  for (int i = 0; i < 3; ++i) {
    flat_possible = flat_possible || interval::intersects(box[i + 3], box[i]);
    extent[i] = box[i + 3] - box[i];
  }
  if (flat_possible) {
    ctx.may_raise(ErrorKind::Model);
    out.add(kRejected);
    if (all_points(box, 6)) return out.get();  // certainly flat
  }
  const Interval u = interval::divide(x[0] - box[0], extent[0]);
  const Interval v = interval::divide(x[1] - box[1], extent[1]);
  const Interval t = interval::divide(x[2] - box[2], extent[2]);
  Interval bu[kMaxControl], bz[kMaxControl], by[kMaxControl];
  bernstein_all(l, u, bu);
  bernstein_all(m, t, bz);
  bernstein_all(n, v, by);
  Interval value = Interval::point(0.0);
  for (int i = 0; i < l; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < n; ++k) value = value + bu[i] * bz[j] * by[k] * w[i * m * n + j * n + k];
  const Interval sx = (box[3] - x[0]) * (x[0] - box[0]);
  const Interval sy = (box[4] - x[1]) * (x[1] - box[1]);
  const Interval sz = (box[5] - x[2]) * (x[2] - box[2]);
  out.add(r_intersection(r_intersection(r_intersection(sx, sy), sz), value));
  return out.get();
}

}  // namespace hfvox::lib::inclusion
