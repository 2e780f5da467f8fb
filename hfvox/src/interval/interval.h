// Closed intervals of doubles and the arithmetic on them that the interval evaluator and the
// library's inclusion functions share.
//
// What an interval promises. The evaluators compute in IEEE double with round-to-nearest. An
// inclusion function here answers "which values can the *computed* operation give for inputs
// in these intervals": for the correctly rounded operations (+, -, *, /, sqrt) rounding is
// monotone, so the computed value at any input lies between the computed values at the
// extremes and no outward rounding is needed (fl(a) <= fl(b) whenever a <= b). Functions that
// are only faithful (exp, log, sin, ... within an ulp or so, not necessarily monotone) widen
// their result by kLibmUlps units in the last place.
//
// Infinite bounds are allowed: [1, +inf] holds every value >= 1, +inf included. An operation
// whose endpoint arithmetic gives NaN (inf - inf, 0 * inf) answers whole(): the whole extended
// real line, which is also how "this value may be NaN" is written. Every operation on whole()
// answers whole() unless its result is bounded whatever its input, NaN included (a comparison);
// sin and cos of an interval with an infinite bound answer whole() too (sin(inf) is NaN).
#pragma once

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include "hfvox/interval.h"

namespace hfvox::interval {

// The ring operations.
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }

inline Interval operator+(const Interval& a, const Interval& b) {
  const double lo = a.lo + b.lo, hi = a.hi + b.hi;
  if (std::isnan(lo) || std::isnan(hi)) return Interval::whole();
  return {lo, hi};
}
inline Interval operator-(const Interval& a, const Interval& b) { return a + (-b); }

inline Interval operator*(const Interval& a, const Interval& b) {
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return Interval::whole();
  return {std::min(std::min(p1, p2), std::min(p3, p4)), std::max(std::max(p1, p2), std::max(p3, p4))};
}


// [a, b] from two values in either order; NaN in either gives whole().
inline Interval ordered(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return Interval::whole();
  return a <= b ? Interval{a, b} : Interval{b, a};
}
inline Interval hull(const Interval& a, const Interval& b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
inline Interval hull(const Interval& a, double v) { return hull(a, Interval::point(v)); }
inline bool intersects(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }

// Moves each bound outward by about k units in the last place of the bound (k * DBL_EPSILON
// relative), plus k * DBL_MIN so that a bound at or near 0 moves too. Infinite bounds stay.
inline double down_ulps(double v, int k) {
  if (!std::isfinite(v)) return v;
  return v - (std::fabs(v) * (k * DBL_EPSILON) + k * DBL_MIN);
}
inline double up_ulps(double v, int k) {
  if (!std::isfinite(v)) return v;
  return v + (std::fabs(v) * (k * DBL_EPSILON) + k * DBL_MIN);
}
inline Interval widen_ulps(const Interval& a, int k) { return {down_ulps(a.lo, k), up_ulps(a.hi, k)}; }
// Widens by an absolute amount (for results whose rounding error scales with something other
// than the result, e.g. a sum that cancels).
inline Interval widen_by(const Interval& a, double amount) { return {a.lo - amount, a.hi + amount}; }

// How far a libm or SLEEF function (error <= 1 ulp, not necessarily monotone) is trusted:
// a value between f(lo) and f(hi) of the exact function can be computed up to 1 ulp away on
// either side, and the endpoints themselves carry 1 ulp each; 4 covers both with room.
inline constexpr int kLibmUlps = 4;

// pi rounded up, then a few ulps more: every computed angle (atan, atan2, asin, acos) lies in
// [-kPiUp, kPiUp].
inline constexpr double kPiUp = 3.1415926535897940;

// x * x over a (tighter than a * a: one variable, not two).
inline Interval sqr(const Interval& a) {
  if (a.is_whole()) return a;  // NaN squared is NaN
  if (a.lo >= 0) return {a.lo * a.lo, a.hi * a.hi};
  if (a.hi <= 0) return {a.hi * a.hi, a.lo * a.lo};
  return {0.0, std::max(a.lo * a.lo, a.hi * a.hi)};
}

// Plain IEEE division (no HyperFun EPS rule): a divisor interval that holds 0 gives whole()
// (the quotient may be infinite of either sign, or NaN for 0/0).
inline Interval divide(const Interval& a, const Interval& b) {
  if (b.lo <= 0.0 && b.hi >= 0.0) return Interval::whole();
  const double q1 = a.lo / b.lo, q2 = a.lo / b.hi, q3 = a.hi / b.lo, q4 = a.hi / b.hi;
  if (std::isnan(q1) || std::isnan(q2) || std::isnan(q3) || std::isnan(q4)) return Interval::whole();
  return {std::min(std::min(q1, q2), std::min(q3, q4)), std::max(std::max(q1, q2), std::max(q3, q4))};
}

inline Interval abs(const Interval& a) {
  if (a.is_whole()) return a;
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return -a;
  return {0.0, std::max(-a.lo, a.hi)};
}
inline Interval min(const Interval& a, const Interval& b) {
  if (a.is_whole() || b.is_whole()) return Interval::whole();
  return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
}
inline Interval max(const Interval& a, const Interval& b) {
  if (a.is_whole() || b.is_whole()) return Interval::whole();
  return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}

// sqrt of the non-negative part (correctly rounded: exact bounds). The caller decides what a
// negative input means.
inline Interval sqrt_nonneg(const Interval& a) {
  if (a.is_whole()) return a;
  return {std::sqrt(std::max(a.lo, 0.0)), std::sqrt(std::max(a.hi, 0.0))};
}

// A function f that does not decrease (increase: true) or does not increase, evaluated at the
// ends with libm and widened by kLibmUlps. Each of f(lo), f(hi) may be +-inf.
template <class F>
inline Interval monotone(const Interval& a, F f, bool increasing) {
  if (a.is_whole()) return a;
  const double x = f(a.lo), y = f(a.hi);
  const Interval r = increasing ? ordered(x, y) : ordered(y, x);
  return widen_ulps(r, kLibmUlps);
}

inline Interval exp(const Interval& a) {
  if (a.is_whole()) return a;
  Interval r = monotone(a, [](double v) { return std::exp(v); }, true);
  r.lo = std::max(r.lo, 0.0);
  return r;
}
// log of the positive part (the caller handles a <= 0).
inline Interval log_pos(const Interval& a) {
  if (a.is_whole()) return a;
  return monotone({std::max(a.lo, DBL_TRUE_MIN), std::max(a.hi, DBL_TRUE_MIN)}, [](double v) { return std::log(v); },
                  true);
}
inline Interval atan(const Interval& a) {
  return monotone(a, [](double v) { return std::atan(v); }, true);
}

// sin and cos over an interval: the values at the ends, and +-1 where the interval holds a
// crest or a trough (checked with a margin, so a crest just outside counts as inside); whole()
// where a bound is infinite.
Interval sin(const Interval& a);
Interval cos(const Interval& a);
// atan2(y, x) over a box of (y, x): the angles of its corners, or [-pi, pi] when the box holds
// the origin or crosses the branch cut (x < 0, y changing sign); whole() for a whole() argument.
Interval atan2(const Interval& y, const Interval& x);

}  // namespace hfvox::interval
