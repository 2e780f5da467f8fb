// Inclusion functions of the attribute library's patterns, setters and toolbox functions
// (lib/attributes.cpp). Branches are followed with three-valued comparisons: each outcome the
// box may reach joins the result (and, for an in-out array, the element's new interval; an
// element fn may leave alone keeps its old interval in the hull).
#include <algorithm>
#include <cmath>

#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using detail::kEps;
using interval::hull;

namespace {

const Interval kOne = Interval::point(1.0);
const Interval kZero = Interval::point(0.0);

// out gets v where `write` holds: certainly, never or maybe.
void assign(Truth write, Interval& out, const Interval& v) {
  if (write == Truth::Yes) out = v;
  if (write == Truth::Maybe) out = hull(out, v);
}
void write_where(Truth write, Interval* out, const Interval* in, int n) {
  for (int i = 0; i < n; ++i) assign(write, out[i], in[i]);
}

}  // namespace

// (1 + sin(freq x)) / 2 mapped onto [min(c1, c2), max(c1, c2)].
Interval a_wave(IntervalRef* args, int, IntervalContext&) {
  const Interval x = scalar(args, 0), c1 = scalar(args, 1), c2 = scalar(args, 2);
  const Interval c = interval::divide(kOne + interval::sin(scalar(args, 3) * x), Interval::point(2.0));
  const Truth swap = greater(c1, c2);
  Outcomes out;
  if (possible(swap)) out.add(c * (c1 - c2) + c2);
  if (possible(negate(swap))) out.add(c * (c2 - c1) + c1);
  return out.get();
}

// Inside a cell's block on every axis: block_attr, else gap_attr (when both have one length).
Interval a_checker_board(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval* x = array(args, 0);
  const Interval* cube = array(args, 1);
  const Interval* gap = array(args, 2);
  Interval* out = array_inout(args, 3);
  if (size(args, 4) != size(args, 5)) return kOne;
  Truth inside = Truth::Yes;
  Truth rejects = Truth::No;
  for (int i = 0; i < 3; ++i) {
    const Interval period = gap[i] + cube[i];
    // fn stops at the first axis whose period is zero.
    const Truth zero = period.lo == 0.0 && period.hi == 0.0 ? Truth::Yes : (period.contains(0.0) ? Truth::Maybe : Truth::No);
    rejects = either(rejects, zero);
    if (zero == Truth::Yes) break;
    const Interval cell = interval::divide(x[i], period);
    Truth here = Truth::Maybe;
    if (period.is_point() && cell.finite() && std::floor(cell.lo) == std::floor(cell.hi)) {
      const Interval lo = period * Interval::point(std::floor(cell.lo));
      here = both(greater(x[i], lo), less(x[i], lo + cube[i]));
    }
    inside = both(inside, here);
  }
  if (possible(rejects)) ctx.may_raise(ErrorKind::DivisionByZero);
  const Truth writes = negate(rejects);
  for (int j = 0; j < size(args, 4); ++j) {
    const Interval block_attr = array(args, 4)[j], gap_attr = array(args, 5)[j];
    assign(writes, out[j], inside == Truth::Yes ? block_attr : (inside == Truth::No ? gap_attr : hull(block_attr, gap_attr)));
  }
  return kOne;
}

// Returns f1 | f2; where that is above -EPS writes out from attr1, attr2 or their combination
// by op (0: attr1, 1: attr2, 2: sum, 3: min, 4: max, else nothing).
Interval a_union(IntervalRef* args, int, IntervalContext&) {
  const Interval f1 = scalar(args, 0), f2 = scalar(args, 1);
  Interval* out = array_inout(args, 2);
  const Interval* c1 = array(args, 3);
  const Interval* c2 = array(args, 4);
  const Interval u = r_union(f1, f2);
  const Truth writes = greater(u, Interval::point(-kEps));
  if (!possible(writes)) return u;
  const Truth only1 = both(greater_equal(f1, kZero), less(f2, kZero));
  const Truth only2 = both(negate(only1), both(greater_equal(f2, kZero), less(f1, kZero)));
  const Truth combine = both(negate(only1), negate(only2));
  // The operation codes the box may give (fn: trunc of op clamped to [-1e9, 1e9], -1 for inf).
  const Interval op = scalar(args, 5);
  const double op_lo = op.finite() ? std::trunc(std::clamp(op.lo, -1e9, 1e9)) : -1.0;
  const double op_hi = op.finite() ? std::trunc(std::clamp(op.hi, -1e9, 1e9)) : 4.0;
  const int n = size(args, 2);
  for (int i = 0; i < n; ++i) {
    Outcomes v;
    if (possible(only1)) v.add(c1[i]);
    if (possible(only2)) v.add(c2[i]);
    bool keeps = writes == Truth::Maybe;
    if (possible(combine)) {
      for (int code = 0; code <= 4; ++code) {
        if (code < op_lo || code > op_hi) continue;
        if (code == 0) v.add(c1[i]);
        if (code == 1) v.add(c2[i]);
        if (code == 2) v.add(c1[i] + c2[i]);
        if (code == 3) v.add(interval::min(c1[i], c2[i]));
        if (code == 4) v.add(interval::max(c1[i], c2[i]));
      }
      keeps = keeps || op_lo < 0 || op_hi > 4 || (!op.finite());
    }
    if (!v.any()) continue;
    out[i] = keeps ? hull(out[i], v.get()) : v.get();
  }
  return u;
}

// s = (r, g, b) where f >= 0.
Interval a_set_color(IntervalRef* args, int, IntervalContext&) {
  const Interval rgb[3] = {scalar(args, 2), scalar(args, 3), scalar(args, 4)};
  write_where(greater_equal(scalar(args, 0), kZero), array_inout(args, 1), rgb, 3);
  return kOne;
}

// s = s1 (as many entries as both have) where f >= 0.
Interval a_set_attributes(IntervalRef* args, int, IntervalContext&) {
  write_where(greater_equal(scalar(args, 0), kZero), array_inout(args, 1), array(args, 2),
              std::min(size(args, 1), size(args, 2)));
  return kOne;
}

// t = (f - fmin) / (fmax - fmin); s = s1 below 0, s2 above 1, (1 - t) s1 + t s2 between.
// Returns t; fmin = fmax returns 0 and leaves s alone.
Interval a_lerp(IntervalRef* args, int, IntervalContext& ctx) {
  Interval* s = array_inout(args, 0);
  const Interval* s1 = array(args, 1);
  const Interval* s2 = array(args, 2);
  const Interval f = scalar(args, 3), fmin = scalar(args, 4), fmax = scalar(args, 5);
  Outcomes result;
  const bool may_reject = interval::intersects(fmin, fmax);
  const bool certain = may_reject && fmin.is_point() && fmax.is_point();
  if (may_reject) {
    ctx.may_raise(ErrorKind::DivisionByZero);
    result.add(0.0);
  }
  if (certain) return result.get();
  const Interval t = interval::divide(f - fmin, fmax - fmin);
  result.add(t);
  const Truth below = less(t, kZero), above = both(negate(below), greater(t, kOne));
  const Truth between = both(negate(below), negate(above));
  const Interval tb = clamp(t, 0.0, 1.0);
  const int n = size(args, 0);
  for (int i = 0; i < n; ++i) {
    Outcomes v;
    if (possible(below)) v.add(s1[i]);
    if (possible(above)) v.add(s2[i]);
    if (possible(between)) v.add((kOne - tb) * s1[i] + tb * s2[i]);
    s[i] = may_reject ? hull(s[i], v.get()) : v.get();
  }
  return result.get();
}

// f < a ? a : (f > b ? b : f).
Interval a_clamp(IntervalRef* args, int, IntervalContext&) {
  const Interval f = scalar(args, 0), a = scalar(args, 1), b = scalar(args, 2);
  Outcomes out;
  const Truth low = less(f, a);
  const Truth high = both(negate(low), greater(f, b));
  if (possible(low)) out.add(a);
  if (possible(high)) out.add(b);
  if (possible(both(negate(low), negate(high)))) out.add({std::max(f.lo, a.lo), std::min(f.hi, b.hi)});
  return out.get();
}

// Truncation toward zero: monotone.
Interval a_floor(IntervalRef* args, int, IntervalContext&) {
  const Interval a = scalar(args, 0);
  return {std::trunc(a.lo), std::trunc(a.hi)};
}

namespace {

// 1 where `one` holds, else 0.
Interval indicator(Truth one) {
  if (one == Truth::Yes) return kOne;
  if (one == Truth::No) return kZero;
  return {0.0, 1.0};
}

}  // namespace

// 0 where f < lo or f > hi (hfA_Pulse(f, hi, lo)), else 1.
Interval a_pulse(IntervalRef* args, int, IntervalContext&) {
  const Interval f = scalar(args, 0), hi = scalar(args, 1), lo = scalar(args, 2);
  return indicator(negate(either(less(f, lo), greater(f, hi))));
}

Interval a_step(IntervalRef* args, int, IntervalContext&) {
  return indicator(negate(less(scalar(args, 0), scalar(args, 1))));
}

// 1 above b, 0 below a, t^2 (3 - 2t) between (increasing on [0, 1]: its ends, widened by its
// rounding, a few ulps of at most 3).
Interval a_smooth_step(IntervalRef* args, int nargs, IntervalContext& ctx) {
  const int o = nargs == 6 ? 3 : 0;
  const Interval f = scalar(args, o), a = scalar(args, o + 1), b = scalar(args, o + 2);
  Outcomes out;
  const Truth above = greater(f, b);
  const Truth below = both(negate(above), less(f, a));
  if (possible(above)) out.add(1.0);
  if (possible(below)) out.add(0.0);
  const Truth between = both(negate(above), negate(below));
  if (possible(between)) {
    if (interval::intersects(a, b)) {
      ctx.may_raise(ErrorKind::DivisionByZero);
      out.add(1.0);
    }
    if (!(a.is_point() && b.is_point() && a.lo == b.lo)) {
      const Interval t = clamp(interval::divide(f - a, b - a), 0.0, 1.0);  // a <= f <= b here
      out.add(monotone_abs(t, [](double v) { return v * v * (3.0 - 2.0 * v); }, true, 16 * DBL_EPSILON));
    }
  }
  return out.get();
}

// a - trunc(a / b) b, plus b where that is negative. Where the quotient's integer part is the
// same over the box this is linear; elsewhere the remainder's range (|r| < |b|, and the
// rounding of n b, a few ulps of |a|).
Interval a_modulo(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval a = scalar(args, 0), b = scalar(args, 1);
  Outcomes out;
  if (b.contains(0.0)) {
    ctx.may_raise(ErrorKind::DivisionByZero);
    out.add(0.0);
    if (b.lo == 0.0 && b.hi == 0.0) return out.get();
  }
  const Interval q = interval::divide(a, b);
  Interval r;
  if (b.is_point() && q.finite() && std::trunc(q.lo) == std::trunc(q.hi)) {
    r = a - Interval::point(std::trunc(q.lo)) * b;
  } else {
    const double mb = mag_max(b), slack = 4 * DBL_EPSILON * mag_max(a);
    r = {-mb - slack, mb + slack};
  }
  if (r.lo < 0) out.add(Interval{r.lo, std::min(r.hi, 0.0)} + b);
  if (r.hi >= 0) out.add({std::max(r.lo, 0.0), r.hi});
  const Interval v = out.get();
  return v.finite() ? v : hull(v, 0.0);  // finite_or(a, 0)
}

}  // namespace hfvox::lib::inclusion
