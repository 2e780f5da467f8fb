// A closed interval [lo, hi] of doubles: what the interval evaluator answers for a box
// (hfvox.h's IntervalEvaluator). Bounds may be infinite; the whole line [-inf, +inf] also stands
// for "may be NaN". hfvox/src/interval/interval.h has the arithmetic on it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfvox {
namespace interval {

// In namespace interval, where the arithmetic on it lives (found by argument-dependent lookup);
// hfvox::Interval is the name to use.
struct Interval {
  double lo = 0.0, hi = 0.0;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr Interval whole() { return {-kInf, kInf}; }
  static constexpr Interval point(double v) { return {v, v}; }

  bool is_whole() const { return lo == -kInf && hi == kInf; }
  bool is_point() const { return lo == hi; }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi); }
  bool contains(double v) const { return lo <= v && v <= hi; }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * lo + 0.5 * hi; }
  double magnitude() const { return std::max(std::fabs(lo), std::fabs(hi)); }  // max |v|
};

}  // namespace interval

using interval::Interval;

}  // namespace hfvox
