// Bounds shared by the arc and triangle convolutions (conv_arc.cpp, conv_triangles.cpp), whose
// closed forms are opaque: the field is the Cauchy kernel K(r) = 1 / (1 + s^2 r^2)^2
// integrated over a skeleton of measure mu (an arc's angle, a triangle's s^3 x area), so with
// d_min and d_max the smallest and largest distance from the box to the skeleton
//   mu K(d_max) <= F <= mu K(d_min)                                   (K decreases in r)
//   |F(x) - F(c)| <= mu M(d_min) |x - c|,  M(d) = max over r >= d of |K'(r)|   (mean value)
// and fn's value is F up to the closed form's rounding error. The second bound, around the
// box's centre c with fn's own value there, shrinks linearly with the box. Internal.
#pragma once

#include <algorithm>
#include <cmath>

#include "lib/library.h"

namespace hfvox::lib::inclusion {

// K(r) for the kernel width s.
inline double cauchy_kernel(double s, double r) {
  const double w = 1.0 + s * s * r * r;
  return 1.0 / (w * w);
}

// max over r >= d of |K'(r)| = 4 s^2 r / (1 + s^2 r^2)^3: the peak at s r = 1/sqrt(5), the
// value at d beyond it.
inline double cauchy_slope_bound(double s, double d) {
  s = std::fabs(s);
  const double u = s * d;
  constexpr double kPeakAt = 0.4472135954999579;  // 1/sqrt(5)
  if (u <= kPeakAt) return 1.0352166562499028 * s * (1 + 1e-12);  // 4/sqrt(5) (5/6)^3
  const double w = 1.0 + u * u;
  return 4.0 * s * u / (w * w * w) * (1 + 1e-12);
}

// The box's centre and the largest distance from it to a point of the box (rounded up).
struct BoxCentre {
  double c[3];
  double radius;
};
inline BoxCentre centre_of(const Interval* x) {
  BoxCentre b{};
  double r2 = 0;
  for (int i = 0; i < 3; ++i) {
    b.c[i] = x[i].mid();
    const double h = std::max(b.c[i] - x[i].lo, x[i].hi - b.c[i]);
    r2 += h * h;
  }
  b.radius = std::sqrt(r2) * (1 + 1e-9);
  return b;
}

// The two bounds above for a skeleton made of parts (an arc split at 180 degrees, one triangle
// or several): add() each part's |mu| and distances, then over_box() with fn's value at the
// centre f_c (NaN where unknown), measured in the orientation where mu > 0, the box's radius
// and the closed form's error allowance err.
class FieldBound {
 public:
  void add(double mu, double s, double d_min, double d_max) {
    mu = std::fabs(mu);
    lo_ += mu * cauchy_kernel(s, d_max);
    hi_ += mu * cauchy_kernel(s, d_min);
    slope_ += mu * cauchy_slope_bound(s, d_min);
  }
  double kernel_at_nearest() const { return hi_; }  // sum of |mu| K(d_min): the field's scale
  Interval over_box(double f_c, double radius, double err) const {
    const Interval geometric{lo_ - err, hi_ + err};
    if (!std::isfinite(f_c)) return geometric;
    const double spread = slope_ * radius + 2 * err;
    const Interval mean_value{f_c - spread, f_c + spread};
    // Both hold; they can only miss each other if err is too small, and then their hull is safer.
    return intersects(geometric, mean_value)
               ? Interval{std::max(geometric.lo, mean_value.lo), std::min(geometric.hi, mean_value.hi)}
               : interval::hull(geometric, mean_value);
  }

 private:
  double lo_ = 0, hi_ = 0, slope_ = 0;
};

}  // namespace hfvox::lib::inclusion
