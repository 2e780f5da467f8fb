// Blending set operations (Pasko and Savchenko): the R-function union or intersection plus a
// displacement a0 / (1 + (f1/a1)^2 + (f2/a2)^2) that adds material (a0 > 0) or removes it
// (a0 < 0) near the edge where both arguments are small. The original documents the product
// (f1/a1)^2 (f2/a2)^2 but computes the sum; we follow the code.
#include <cmath>

#include "lib/common.h"
#include "lib/functions.h"

namespace hfvox::lib::fn {

using namespace detail;

namespace {

// a0 / (1 + (f1/a1)^2 + (f2/a2)^2), computed without overflow for huge f1/a1: the quotient
// then underflows to 0, its limit.
double displacement(double f1, double f2, double a0, double a1, double a2) {
  const double u = f1 / a1, v = f2 / a2;
  const double d = a0 / (1.0 + u * u + v * v);
  return std::isfinite(d) ? d : 0.0;
}

}  // namespace

// hfBlendUni(f1, f2, a0, a1, a2) = f1 + f2 + sqrt(f1^2 + f2^2) + displacement.
double blend_uni(const ArrayRef* args, int, CallContext& ctx) {
  const double f1 = scalar(args, 0), f2 = scalar(args, 1);
  const double a0 = scalar(args, 2), a1 = scalar(args, 3), a2 = scalar(args, 4);
  if (!(std::fabs(a1) >= kEps && std::fabs(a2) >= kEps)) {
    ctx.raise(ErrorKind::Model, "hfBlendUni: a1 or a2 is zero (|a| < 1e-6)");
    return r_union(f1, f2);
  }
  return r_union(f1, f2) + displacement(f1, f2, a0, a1, a2);
}

// hfBlendInt(f1, f2, a0, a1, a2) = f1 + f2 - sqrt(f1^2 + f2^2) + displacement.
double blend_int(const ArrayRef* args, int, CallContext& ctx) {
  const double f1 = scalar(args, 0), f2 = scalar(args, 1);
  const double a0 = scalar(args, 2), a1 = scalar(args, 3), a2 = scalar(args, 4);
  if (!(std::fabs(a1) >= kEps && std::fabs(a2) >= kEps)) {
    ctx.raise(ErrorKind::Model, "hfBlendInt: a1 or a2 is zero (|a| < 1e-6)");
    return r_intersection(f1, f2);
  }
  return r_intersection(f1, f2) + displacement(f1, f2, a0, a1, a2);
}

}  // namespace hfvox::lib::fn
