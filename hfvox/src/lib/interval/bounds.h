// Small interval tools the inclusion functions share: reading arguments, widening for rounding,
// three-valued comparisons for branches, and bounds of a few shapes that recur (linear
// interpolation, monotone functions, the library's R-functions). Internal to hfvox/src/lib.
//
// Two ways to be sound about rounding are used throughout. (1) An interval evaluation that
// repeats fn's operations (+, -, *, /, sqrt) in fn's order is sound without widening: each of
// these is correctly rounded, hence monotone, so the rounded result at a point lies between the
// rounded results at the interval ends (interval.h's header). (2) A bound taken from the
// mathematics (a monotone function evaluated at the ends, a mean-value form) is widened by more
// than fn's rounding error.
#pragma once

#include <cfloat>
#include <cmath>

#include "lib/common.h"
#include "lib/library.h"

namespace hfvox::lib::inclusion {

using interval::Interval;

// ---- arguments ----
inline Interval scalar(const IntervalRef* args, int i) { return args[i].data[0]; }
inline const Interval* array(const IntervalRef* args, int i) { return args[i].data; }
inline Interval* array_inout(IntervalRef* args, int i) { return args[i].data; }
inline int size(const IntervalRef* args, int i) { return args[i].size; }

inline bool all_points(const Interval* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!a[i].is_point()) return false;
  return true;
}
inline bool all_points(const IntervalRef& a) { return all_points(a.data, a.size); }
inline bool all_finite(const Interval* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!a[i].finite()) return false;
  return true;
}

// x - center for a call (x, center, ...) whose first two arguments are 3-D points, as
// lib/common.h's rel().
struct Rel {
  Interval x, y, z;
};
inline Rel rel(const IntervalRef* args) {
  const Interval* x = array(args, 0);
  const Interval* c = array(args, 1);
  return {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
}

// ---- widening ----
// Each bound moved outward by rel times its own magnitude (a relative error bound of fn).
inline Interval widen_rel(const Interval& a, double rel) {
  return {a.lo - std::fabs(a.lo) * rel, a.hi + std::fabs(a.hi) * rel};
}
// x in [lo, hi] for a value known to lie there mathematically (e.g. a computed value that is
// clamped, or a ratio of |a| <= b).
inline Interval clamp(const Interval& a, double lo, double hi) {
  return {std::fmin(std::fmax(a.lo, lo), hi), std::fmax(std::fmin(a.hi, hi), lo)};
}
inline Interval intersect(const Interval& a, const Interval& b) {
  const Interval r{std::fmax(a.lo, b.lo), std::fmin(a.hi, b.hi)};
  return r.lo <= r.hi ? r : a;  // disjoint only through a rounding slip: keep the first
}

// ---- branches ----
// A comparison over intervals: true at every point, at none, or at some.
enum class Truth { No, Yes, Maybe };
inline Truth less(const Interval& a, const Interval& b) {
  if (a.hi < b.lo) return Truth::Yes;
  if (a.lo >= b.hi) return Truth::No;
  return Truth::Maybe;
}
inline Truth less_equal(const Interval& a, const Interval& b) {
  if (a.hi <= b.lo) return Truth::Yes;
  if (a.lo > b.hi) return Truth::No;
  return Truth::Maybe;
}
inline Truth greater(const Interval& a, const Interval& b) { return less(b, a); }
inline Truth greater_equal(const Interval& a, const Interval& b) { return less_equal(b, a); }
inline Truth both(Truth a, Truth b) {
  if (a == Truth::No || b == Truth::No) return Truth::No;
  return (a == Truth::Yes && b == Truth::Yes) ? Truth::Yes : Truth::Maybe;
}
inline Truth either(Truth a, Truth b) {
  if (a == Truth::Yes || b == Truth::Yes) return Truth::Yes;
  return (a == Truth::No && b == Truth::No) ? Truth::No : Truth::Maybe;
}
inline Truth negate(Truth a) { return a == Truth::Maybe ? a : (a == Truth::Yes ? Truth::No : Truth::Yes); }
inline bool possible(Truth t) { return t != Truth::No; }

// The hull of the outcomes that are possible, built one branch at a time.
class Outcomes {
 public:
  void add(const Interval& v) {
    r_ = any_ ? interval::hull(r_, v) : v;
    any_ = true;
  }
  void add(double v) { add(Interval::point(v)); }
  bool any() const { return any_; }
  Interval get() const { return any_ ? r_ : Interval::whole(); }

 private:
  Interval r_;
  bool any_ = false;
};

// The parts of a with |v| >= kEps (the library's "not tiny" divisors), at most two.
struct Pieces {
  Interval part[2];
  int count = 0;
};
inline Pieces outside_eps(const Interval& a) {
  Pieces p;
  if (a.lo <= -detail::kEps) p.part[p.count++] = {a.lo, std::fmin(a.hi, -detail::kEps)};
  if (a.hi >= detail::kEps) p.part[p.count++] = {std::fmax(a.lo, detail::kEps), a.hi};
  return p;
}
// Whether some v in a has !(|v| >= kEps) (the library's tiny()).
inline bool may_be_tiny(const Interval& a) { return a.lo < detail::kEps && a.hi > -detail::kEps; }
inline bool is_tiny(const Interval& a) { return a.lo > -detail::kEps && a.hi < detail::kEps; }
// n / d over the values of d with |d| >= kEps (whole() when there are none).
Interval divide_outside_eps(const Interval& n, const Interval& d);

// ---- shapes ----
// (1 - s) a + s b = a + s (b - a) for s in [0, 1], a and b independent: increasing in a and b,
// linear in s, so its range is at the ends. Exact up to rounding (widen the final result).
Interval lerp(const Interval& s, const Interval& a, const Interval& b);

// The smallest and largest |v| over a.
inline double mag_min(const Interval& a) {
  if (a.lo >= 0) return a.lo;
  if (a.hi <= 0) return -a.hi;
  return 0.0;
}
inline double mag_max(const Interval& a) { return a.magnitude(); }

// hypot(a, b) over a box (faithful libm: widened by a few ulps).
Interval hypot(const Interval& a, const Interval& b);

// The library's R-functions (detail::r_union, r_intersection: a + b +- sqrt(a^2 + b^2)), which
// do not decrease in either argument; widened by their rounding error, which is absolute
// (about 8 ulps of |a| + |b|) where the plain form is used. whole() where an argument may be
// infinite (inf - inf inside).
Interval r_union(const Interval& a, const Interval& b);
Interval r_intersection(const Interval& a, const Interval& b);

// f(v) over a for f that does not decrease (increasing) or does not increase, f computed with
// a rounding error of at most `abs_err` (the caller's bound): the values at the ends, widened.
template <class F>
inline Interval monotone_abs(const Interval& a, F f, bool increasing, double abs_err) {
  const Interval r = interval::ordered(f(increasing ? a.lo : a.hi), f(increasing ? a.hi : a.lo));
  return interval::widen_by(r, abs_err);
}

}  // namespace hfvox::lib::inclusion
