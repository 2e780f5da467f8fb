#include "interval/interval.h"

namespace hfvox::interval {

namespace {

constexpr double kTwoPi = 6.283185307179586;
// Beyond this magnitude the crest test below cannot place x among the periods reliably (the
// quotient x / 2pi loses its fraction): sin and cos answer [-1, 1] there.
constexpr double kLargestReducible = 1e9;
// The bound of every computed sine or cosine: 1, and the few ulps a faithful libm may exceed it by.
constexpr double kUnitUp = 1.0 + 4 * DBL_EPSILON;

// Whether [lo, hi] holds a point phase + 2 pi k for some whole k, with a margin that makes the
// answer "yes" whenever rounding could place such a point inside.
bool holds_phase(double lo, double hi, double phase) {
  const double margin = 1e-12 * (1.0 + std::max(std::fabs(lo), std::fabs(hi)));
  const double k = std::ceil((lo - margin - phase) / kTwoPi);
  return phase + kTwoPi * k <= hi + margin;
}

// sin(x + shift) over a, where shift is 0 (sine) or pi/2 (cosine: its crests sit at 2 pi k, its
// troughs at pi + 2 pi k).
Interval periodic(const Interval& a, double crest, double trough, double (*f)(double)) {
  if (!a.finite()) return Interval::whole();  // sin and cos of +-inf are NaN
  if (a.width() >= kTwoPi || a.magnitude() > kLargestReducible) return {-kUnitUp, kUnitUp};
  Interval r = widen_ulps(ordered(f(a.lo), f(a.hi)), kLibmUlps);
  if (holds_phase(a.lo, a.hi, crest)) r.hi = kUnitUp;
  if (holds_phase(a.lo, a.hi, trough)) r.lo = -kUnitUp;
  return {std::max(r.lo, -kUnitUp), std::min(r.hi, kUnitUp)};
}

}  // namespace

Interval sin(const Interval& a) {
  constexpr double half_pi = 1.5707963267948966;
  return periodic(a, half_pi, -half_pi, [](double v) { return std::sin(v); });
}

Interval cos(const Interval& a) {
  constexpr double pi = 3.141592653589793;
  return periodic(a, 0.0, pi, [](double v) { return std::cos(v); });
}

Interval atan2(const Interval& y, const Interval& x) {
  const Interval all{-kPiUp, kPiUp};
  if (std::isnan(y.lo) || std::isnan(x.lo) || y.is_whole() || x.is_whole()) return Interval::whole();
  // The origin, or the branch cut along the negative x axis (where atan2 jumps from pi to -pi;
  // y = +-0 lies on it too), inside the box.
  if (x.lo <= 0.0 && y.lo <= 0.0 && y.hi >= 0.0) return all;
  // Otherwise atan2 is continuous on the box and has no critical point inside it: its extremes
  // lie on the boundary, and along each edge it is monotone, so they are at the corners.
  const double c[4] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi), std::atan2(y.hi, x.lo),
                       std::atan2(y.hi, x.hi)};
  Interval r{std::min(std::min(c[0], c[1]), std::min(c[2], c[3])),
             std::max(std::max(c[0], c[1]), std::max(c[2], c[3]))};
  if (std::isnan(r.lo) || std::isnan(r.hi)) return all;
  r = widen_ulps(r, kLibmUlps);
  return {std::max(r.lo, -kPiUp), std::min(r.hi, kPiUp)};
}

}  // namespace hfvox::interval
