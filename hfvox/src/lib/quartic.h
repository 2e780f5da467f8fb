// Real roots of polynomials up to degree 4, by the method and in the order of the original
// library's quartic.c (Ferrari's resolvent cubic, trigonometric cubic roots): the signed-distance
// set operations pick "the second root" etc. from this order, so it must be the same. Internal.
#pragma once

namespace hfvox::lib::detail {

struct Roots {
  int count = 0;
  double value[5] = {0, 0, 0, 0, 0};
};

// Real roots of c4 x^4 + c3 x^3 + c2 x^2 + c1 x + c0 = 0.
Roots quartic_roots(double c4, double c3, double c2, double c1, double c0);

}  // namespace hfvox::lib::detail
