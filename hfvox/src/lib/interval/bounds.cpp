#include "lib/interval/bounds.h"

#include <algorithm>

namespace hfvox::lib::inclusion {

using interval::hull;

Interval divide_outside_eps(const Interval& n, const Interval& d) {
  const Pieces p = outside_eps(d);
  if (p.count == 0) return Interval::whole();
  Interval r = interval::divide(n, p.part[0]);
  if (p.count == 2) r = hull(r, interval::divide(n, p.part[1]));
  return r;
}

Interval lerp(const Interval& s, const Interval& a, const Interval& b) {
  auto at = [](double t, double u, double v) { return u + t * (v - u); };
  const double lo1 = at(s.lo, a.lo, b.lo), lo2 = at(s.hi, a.lo, b.lo);
  const double hi1 = at(s.lo, a.hi, b.hi), hi2 = at(s.hi, a.hi, b.hi);
  if (std::isnan(lo1) || std::isnan(lo2) || std::isnan(hi1) || std::isnan(hi2)) return Interval::whole();
  return {std::min(lo1, lo2), std::max(hi1, hi2)};
}

Interval hypot(const Interval& a, const Interval& b) {
  const Interval r{std::hypot(mag_min(a), mag_min(b)), std::hypot(mag_max(a), mag_max(b))};
  return interval::widen_ulps(r, interval::kLibmUlps);
}

namespace {

// The rounding error of detail::r_combine at |a| <= ma, |b| <= mb: the plain form a + b +- h
// rounds three times on terms of at most ma + mb each (and hypot once); the other form is
// accurate to a few ulps of its result, which is smaller.
double r_combine_error(double ma, double mb) { return 8 * DBL_EPSILON * (ma + mb) + 4 * DBL_MIN; }

template <double (*R)(double, double)>
Interval r_function(const Interval& a, const Interval& b) {
  const double ma = mag_max(a), mb = mag_max(b);
  // Beyond this a + b or the root may overflow (then inf - inf).
  constexpr double kLargest = 1e300;
  if (!(ma < kLargest && mb < kLargest)) return Interval::whole();
  return interval::widen_by({R(a.lo, b.lo), R(a.hi, b.hi)}, r_combine_error(ma, mb));
}

}  // namespace

Interval r_union(const Interval& a, const Interval& b) { return r_function<detail::r_union>(a, b); }
Interval r_intersection(const Interval& a, const Interval& b) { return r_function<detail::r_intersection>(a, b); }

}  // namespace hfvox::lib::inclusion
