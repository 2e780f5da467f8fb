// Inclusion functions of the colour conversions hfA_RGBToHSV and hfA_HSVToRGB
// (lib/attributes.cpp), branch by branch on intervals.
#include <algorithm>
#include <cmath>

#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using interval::hull;

namespace {

const Interval kOne = Interval::point(1.0);
Interval p(double v) { return Interval::point(v); }

}  // namespace

// h from the channel that is the maximum: 60 (offset + (a - b) / delta), where |a - b| <=
// delta (so the ratio lies in [-1, 1], as fn computes it too); 0 for grey. s = delta / max.
Interval a_rgb_to_hsv(IntervalRef* args, int, IntervalContext&) {
  const Interval* rgb = array(args, 0);
  Interval* hsv = array_inout(args, 1);
  const Interval r = rgb[0], g = rgb[1], b = rgb[2];
  const Interval lo = interval::min(r, interval::min(g, b)), hi = interval::max(r, interval::max(g, b));
  const Interval delta{std::max(hi.lo - lo.hi, 0.0), std::max(hi.hi - lo.lo, 0.0)};  // >= 0 at every point
  Outcomes h;
  if (delta.lo <= 0.0) h.add(0.0);
  if (delta.hi > 0.0) {
    const Interval positive{std::max(delta.lo, DBL_TRUE_MIN), delta.hi};
    auto hue = [&](double offset, const Interval& a, const Interval& c) {
      const Interval ratio = clamp(interval::divide(a - c, positive), -1.0, 1.0);
      h.add((offset == 0.0 ? ratio : p(offset) + ratio) * p(60.0));
    };
    if (r.hi >= std::max(g.lo, b.lo)) hue(0.0, g, b);
    if (g.hi >= std::max(r.lo, b.lo)) hue(2.0, b, r);
    if (b.hi >= std::max(r.lo, g.lo)) hue(4.0, r, g);
  }
  Outcomes s;
  if (hi.lo <= 0.0) s.add(0.0);
  if (hi.hi > 0.0) s.add(interval::divide(delta, {std::max(hi.lo, DBL_TRUE_MIN), hi.hi}));
  hsv[0] = h.get();
  hsv[1] = s.get();
  hsv[2] = hi;
  return kOne;
}

// h wrapped into [0, 360] (taken as [0, 360] wherever the box leaves that range), then the
// three sectors of 120 degrees.
Interval a_hsv_to_rgb(IntervalRef* args, int, IntervalContext&) {
  const Interval* hsv = array(args, 0);
  Interval* rgb = array_inout(args, 1);
  const Interval s = hsv[1], v = hsv[2];
  Interval h = hsv[0];
  if (!(h.lo >= 0.0 && h.hi <= 360.0)) h = {0.0, 360.0};
  Outcomes c[3];
  const Truth first = less(h, p(120.0));
  const Truth second = both(negate(first), less(h, p(240.0)));
  const Truth third = both(negate(first), negate(second));
  auto sector = [&](double from, double to) { return Interval{std::max(h.lo, from), std::min(h.hi, to)}; };
  const Interval sixty = p(60.0);
  if (possible(first)) {
    const Interval x = sector(0.0, 120.0);
    c[0].add(interval::divide(p(120.0) - x, sixty));
    c[1].add(interval::divide(x, sixty));
    c[2].add(0.0);
  }
  if (possible(second)) {
    const Interval x = sector(120.0, 240.0);
    c[0].add(0.0);
    c[1].add(interval::divide(p(240.0) - x, sixty));
    c[2].add(interval::divide(x - p(120.0), sixty));
  }
  if (possible(third)) {
    const Interval x = sector(240.0, 360.0);
    c[0].add(interval::divide(x - p(240.0), sixty));
    c[1].add(0.0);
    c[2].add(interval::divide(p(360.0) - x, sixty));
  }
  for (int i = 0; i < 3; ++i) {
    const Interval ci = interval::min(c[i].get(), kOne);
    rgb[i] = (kOne - s + s * ci) * v;
  }
  return kOne;
}

}  // namespace hfvox::lib::inclusion
