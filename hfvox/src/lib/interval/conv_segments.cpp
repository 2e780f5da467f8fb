// Inclusion functions of the segment convolutions hfConvCurve, hfConvLine and hfConvLineR
// (lib/convolution.cpp, lib/cauchy_segments.h).
//
// One segment's field at x is F(t, h) = integral_0^l K(sqrt((t - tau)^2 + h^2)) dtau, with t the
// coordinate of x along the segment, h its distance from the segment's line and K(r) =
// 1 / (1 + s^2 r^2)^2 the kernel. K decreases in r and in |s|, so F decreases in h and in |s|,
// and F is symmetric about t = l/2 and decreases in |t - l/2| (the window [t - l, t] slides
// away from the kernel's peak). Over a box, t and h range over intervals (t is linear in x, and
// so is the vector from the line to x, whose components' ranges are exact); F's extremes over
// that rectangle are at (the t nearest l/2, the smallest h) and (the t farthest from it, the
// largest h). Both ranges shrink linearly with the box, so the bound converges to the point
// value. fn's own rounding of t and h (a few ulps of |x - a|) widens the ranges before F is
// evaluated, and F's relative rounding error (its terms are all positive, cauchy_segments.h)
// widens the result.
//
// A skeleton whose vertices vary over the box (not compile-time constants) gets a looser bound:
// the kernel at the smallest distance from the box to the segment's possible positions, times
// its greatest possible length.
#include <algorithm>
#include <cmath>

#include "lib/cauchy_segments.h"
#include "lib/convolution_internals.h"
#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using detail::kRejected;
using interval::hull;

namespace {

// F's relative rounding error, with room: its terms are positive, and theta - sin cos loses at
// most a factor 25 to cancellation (theta >= 1/4 there), so even with the vector kernels' atan2
// (SLEEF, 3.5 ulps) and fused multiply-adds it stays within a few hundred ulps.
constexpr double kFieldRelError = 1e-11;
// Beyond |s| (|x - a| + l) of this size F's intermediate squares may overflow, where fn takes
// the contribution as 0: only the natural bound [0, l] is used there.
constexpr double kOverflowScale = 1e70;
// Where F is so small that it is subnormal its relative error grows: an absolute margin.
constexpr double kUnderflow = 1e-300;

// A segment as prepare_segments (cauchy_segments.cpp) makes it from point vertices.
struct Segment {
  double a[3], u[3], l;
  bool active, zero_length;
};

Segment make_segment(const double* a, const double* b) {
  Segment g{};
  const double ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
  g.l = std::sqrt(ex * ex + ey * ey + ez * ez);
  g.zero_length = !(g.l > 0.0);
  g.active = g.l > 0.0 && std::isfinite(g.l);
  for (int i = 0; i < 3; ++i) g.a[i] = a[i];
  if (g.active) {
    g.u[0] = ex / g.l;
    g.u[1] = ey / g.l;
    g.u[2] = ez / g.l;
  }
  return g;
}

// The range of sum_i c[i] * d[i] over independent d[i] (exact up to the rounding of the sum).
Interval linear(const double* c, const Interval* d) {
  double lo = 0, hi = 0;
  for (int i = 0; i < 3; ++i) {
    if (c[i] == 0.0) continue;
    const double p = c[i] * d[i].lo, q = c[i] * d[i].hi;
    lo += std::min(p, q);
    hi += std::max(p, q);
  }
  return {lo, hi};
}

// F over the box x for one segment with fixed vertices.
Interval segment_range(const Segment& g, const Interval& s, const Interval* x) {
  const double natural_hi = g.l * (1 + kFieldRelError);
  Interval d[3];
  double extent = g.l;  // bounds |x - a| + l
  for (int i = 0; i < 3; ++i) {
    d[i] = x[i] - Interval::point(g.a[i]);
    extent += mag_max(d[i]);
  }
  if (!std::isfinite(extent) || mag_max(s) * extent > kOverflowScale) return {0.0, natural_hi};

  // fn computes t = d.u and the vector d - t u; their rounding errors are a few ulps of |d|.
  const double slack = 8 * DBL_EPSILON * extent;
  const Interval t = interval::widen_by(linear(g.u, d), slack);
  double h2_lo = 0, h2_hi = 0;
  for (int j = 0; j < 3; ++j) {
    double row[3];
    for (int i = 0; i < 3; ++i) row[i] = (i == j ? 1.0 : 0.0) - g.u[j] * g.u[i];
    const Interval hj = interval::widen_by(linear(row, d), slack);
    h2_lo += mag_min(hj) * mag_min(hj);
    h2_hi += mag_max(hj) * mag_max(hj);
  }
  h2_lo *= 1 - 4 * DBL_EPSILON;
  h2_hi *= 1 + 4 * DBL_EPSILON;

  const double mid = 0.5 * g.l;
  const double t_near = std::clamp(mid, t.lo, t.hi);
  const double t_far = std::fabs(t.lo - mid) > std::fabs(t.hi - mid) ? t.lo : t.hi;
  const double f_hi = detail::cauchy_segment_at(t_near, h2_lo, g.l, mag_min(s));
  const double f_lo = detail::cauchy_segment_at(t_far, h2_hi, g.l, mag_max(s));
  return {f_lo * (1 - kFieldRelError) - kUnderflow, std::min(f_hi * (1 + kFieldRelError) + kUnderflow, natural_hi)};
}

// The smallest distance between two boxes (0 where they meet).
double box_distance(const Interval* a, const Interval* b) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max({0.0, a[i].lo - b[i].hi, b[i].lo - a[i].hi});
    d2 += gap * gap;
  }
  return std::sqrt(d2) * (1 - 4 * DBL_EPSILON);
}

// F over the box x for a segment from anywhere in the box A to anywhere in B: between 0 and
// the longest possible length times the kernel at the smallest distance from x to the box
// around both ends (which holds every possible segment). *zero: the length may be 0.
Interval loose_segment_range(const Interval* A, const Interval* B, const Interval& s, const Interval* x,
                             bool* zero) {
  Interval e2 = Interval::point(0.0);
  Interval around[3];
  for (int i = 0; i < 3; ++i) {
    e2 = e2 + interval::sqr(B[i] - A[i]);
    around[i] = hull(A[i], B[i]);
  }
  const Interval len = interval::sqrt_nonneg(e2);
  *zero = *zero || !(len.lo > 0.0);
  const double r = box_distance(x, around), sr = mag_min(s) * r;
  const double kernel = 1.0 / ((1.0 + sr * sr) * (1.0 + sr * sr));
  const double hi = len.hi * kernel * (1 + kFieldRelError) + kUnderflow;
  return {0.0, std::isnan(hi) ? INFINITY : hi};
}

// sum over segment k from begin + 3k to end + 3k (kernel width s[k]) over the box x.
Interval segments_range(const Interval* begin, const Interval* end, const Interval* s, int n, const Interval* x,
                        bool* zero_length) {
  Interval f = Interval::point(0.0);
  for (int k = 0; k < n; ++k) {
    const Interval* A = begin + 3 * k;
    const Interval* B = end + 3 * k;
    if (all_points(A, 3) && all_points(B, 3)) {
      const double a[3] = {A[0].lo, A[1].lo, A[2].lo}, b[3] = {B[0].lo, B[1].lo, B[2].lo};
      const Segment g = make_segment(a, b);
      *zero_length = *zero_length || g.zero_length;
      if (g.active) f = f + segment_range(g, s[k], x);
    } else {
      f = f + loose_segment_range(A, B, s[k], x, zero_length);
    }
  }
  // fn adds the segments in its own order (vector lanes): all terms are non-negative, so its
  // sum is within a relative n ulps of ours.
  return widen_rel(f, (n + 4) * DBL_EPSILON);
}

}  // namespace

Interval conv_curve(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval* v = array(args, 1);
  bool zero_length = false;
  const Interval f = segments_range(v, v + 3, array(args, 2), size(args, 2), array(args, 0), &zero_length);
  if (zero_length) ctx.may_raise(ErrorKind::Model);
  return f - scalar(args, 3);
}

Interval conv_line(IntervalRef* args, int, IntervalContext& ctx) {
  bool zero_length = false;
  const Interval f =
      segments_range(array(args, 1), array(args, 2), array(args, 3), size(args, 3), array(args, 0), &zero_length);
  if (zero_length) ctx.may_raise(ErrorKind::Model);
  return f - scalar(args, 4);
}

// hfConvLineR: S = 1/R for R < 1 (else 1), the segments' sum clamped at 1 as it accumulates (a
// step that does not decrease in the running sum or in the segment's value, so the bounds
// accumulate the same way), minus a threshold fixed by R and the last segment's length. With a
// constant R and skeleton the threshold is one number, computed as fn does; otherwise the whole
// line (a rare use: R is a model constant).
Interval conv_line_r(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval R = scalar(args, 3);
  const int n = size(args, 2) / 3;
  const Interval* begin = array(args, 1);
  const Interval* end = array(args, 2);
  if (!R.is_point() || !all_points(begin, 3 * n) || !all_points(end, 3 * n)) {
    ctx.may_raise(ErrorKind::Model);
    return Interval::whole();
  }
  const double s = R.lo < 1.0 ? 1.0 / R.lo : 1.0;
  if (!std::isfinite(s)) {
    ctx.may_raise(ErrorKind::Model);
    return Interval::point(kRejected);
  }
  double f_lo = 0.0, f_hi = 0.0, threshold = 0.0;
  for (int k = 0; k < n; ++k) {
    double a[3], b[3];
    for (int i = 0; i < 3; ++i) {
      a[i] = begin[3 * k + i].lo;
      b[i] = end[3 * k + i].lo;
    }
    const Segment g = make_segment(a, b);
    if (g.zero_length) {
      ctx.may_raise(ErrorKind::Model);
      continue;
    }
    threshold = detail::line_r_threshold(s, R.lo, g.l);
    const Interval c = g.active ? segment_range(g, Interval::point(s), array(args, 0)) : Interval{0.0, INFINITY};
    if (f_lo < 1.0) f_lo = std::fmin(f_lo + c.lo, 1.0);
    if (f_hi < 1.0) f_hi = std::fmin(f_hi + c.hi, 1.0);
  }
  // The clamped sum's rounding: one ulp of at most 1 per step.
  const Interval f = interval::widen_by({f_lo, f_hi}, (n + 2) * DBL_EPSILON);
  return f - Interval::point(threshold);
}

}  // namespace hfvox::lib::inclusion
