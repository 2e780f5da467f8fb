#include "lib/quartic.h"

#include <cmath>

namespace hfvox::lib::detail {

namespace {

constexpr double kLarge = 1e10;  // the original's LARGE_VAL: its stand-in for an overflowing quotient
constexpr double kPi = 3.1415926535897932384626433832795;

int sign(double x) { return x == 0 ? 0 : (x < 0 ? -1 : 1); }

// a / b with 0 / 0 = 0 and a quotient too large to change a (or b = 0) replaced by +-kLarge.
double safe_div(double a, double b) {
  if (b == 0) return a == 0 ? 0 : kLarge * sign(a);
  if (a == 0) return 0;
  if (a + b == a) return kLarge * sign(a) * sign(b);
  return a / b;
}

void push(Roots& r, double v) {
  if (r.count < 5) r.value[r.count++] = v;
}

Roots linear(double c1, double c0) {
  Roots r;
  if (c1 != 0) push(r, safe_div(-c0, c1));
  return r;
}

Roots quadratic(double c2, double c1, double c0) {
  if (c2 == 0) return linear(c1, c0);
  Roots r;
  const double d = c1 * c1 - 4 * c2 * c0;
  if (d == 0) {
    push(r, safe_div(-c1, 2 * c2));
  } else if (d > 0) {
    push(r, safe_div(-c1 + std::sqrt(d), 2 * c2));
    push(r, safe_div(-c1 - std::sqrt(d), 2 * c2));
  }
  return r;
}

Roots cubic(double c3, double c2, double c1, double c0) {
  if (c3 == 0) return quadratic(c2, c1, c0);
  Roots r;
  if (c2 == 0 && c1 == 0) {
    push(r, std::cbrt(safe_div(-c0, c3)));
    return r;
  }
  if (c0 == 0) {
    push(r, 0.0);
    const Roots q = quadratic(c3, c2, c1);
    for (int i = 0; i < q.count; ++i)
      if (q.value[i] != 0) push(r, q.value[i]);
    return r;
  }
  double k, p, q;
  if (c2 != 0) {
    k = safe_div(-c2, 3 * c3);
    p = safe_div(3 * c3 * c1 - c2 * c2, -3 * c3 * c3);
    q = safe_div(2 * c2 * c2 * c2 - 9 * c3 * c2 * c1 + 27 * c3 * c3 * c0, -27 * c3 * c3 * c3);
  } else {
    k = 0;
    p = safe_div(-c1, c3);
    q = safe_div(-c0, c3);
  }
  const double p3_27 = p * p / 27 * p;
  const double w = q / 4 * q - p3_27;
  if (w < 0) {
    const double a = std::acos(safe_div(q, 2 * std::sqrt(p3_27))) / 3;
    const double t = std::sqrt(p * 1.33333333333333);
    push(r, t * std::cos(a) + k);
    push(r, t * std::cos(a + 2.0 * kPi / 3.0) + k);
    push(r, t * std::cos(a + 4.0 * kPi / 3.0) + k);
  } else if (w == 0) {
    push(r, 2 * std::cbrt(q / 2) + k);
  } else {
    push(r, std::cbrt(q / 2 + std::sqrt(w)) + std::cbrt(q / 2 - std::sqrt(w)) + k);
  }
  return r;
}

}  // namespace

Roots quartic_roots(double c4, double c3, double c2, double c1, double c0) {
  Roots r;
  if (c0 == 0) {
    push(r, 0.0);
    const Roots c = cubic(c4, c3, c2, c1);
    for (int i = 0; i < c.count; ++i)
      if (c.value[i] != 0) push(r, c.value[i]);
    return r;
  }
  const double a3 = safe_div(c3, c4), a2 = safe_div(c2, c4), a1 = safe_div(c1, c4),
               a0 = safe_div(c0, c4);
  const Roots res = cubic(-8, 4 * a2, 8 * a0 - 2 * a1 * a3, a1 * a1 - a0 * (4 * a2 - a3 * a3));
  if (res.count == 0) return r;
  double hi = res.value[0];
  for (int i = 1; i < res.count; ++i)
    if (res.value[i] > hi) hi = res.value[i];
  const double hi2 = hi * hi;
  if (hi2 > a0) {
    const double b = std::sqrt(hi2 - a0);
    const double m = safe_div(a3 * hi - a1, 2 * b);
    const Roots q1 = quadratic(1, a3 / 2 + m, hi + b);
    const Roots q2 = quadratic(1, a3 / 2 - m, hi - b);
    for (int i = 0; i < q1.count; ++i) push(r, q1.value[i]);
    for (int i = 0; i < q2.count; ++i) push(r, q2.value[i]);
  }
  return r;
}

}  // namespace hfvox::lib::detail
