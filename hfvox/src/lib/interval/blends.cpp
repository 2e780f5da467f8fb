// Inclusion functions of the blending set operations (lib/blends.cpp): the R-function's bound
// plus the displacement a0 / (1 + (f1/a1)^2 + (f2/a2)^2) repeated on intervals.
#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using interval::hull;

namespace {

Interval displacement(const Interval& f1, const Interval& f2, const Interval& a0, const Interval& a1,
                      const Interval& a2) {
  const Interval u = divide_outside_eps(f1, a1), v = divide_outside_eps(f2, a2);
  const Interval d = interval::divide(a0, Interval::point(1.0) + interval::sqr(u) + interval::sqr(v));
  return d.finite() ? d : hull(d, 0.0);  // fn takes a non-finite displacement as 0
}

template <Interval (*R)(const Interval&, const Interval&)>
Interval blend(IntervalRef* args, IntervalContext& ctx) {
  const Interval f1 = scalar(args, 0), f2 = scalar(args, 1);
  const Interval a0 = scalar(args, 2), a1 = scalar(args, 3), a2 = scalar(args, 4);
  const Interval r = R(f1, f2);
  const bool may_reject = may_be_tiny(a1) || may_be_tiny(a2);
  if (may_reject) ctx.may_raise(ErrorKind::Model);  // fn returns the R-function alone there
  if (is_tiny(a1) || is_tiny(a2)) return r;
  const Interval blended = r + displacement(f1, f2, a0, a1, a2);
  return may_reject ? hull(blended, r) : blended;
}

}  // namespace

Interval blend_uni(IntervalRef* args, int, IntervalContext& ctx) { return blend<r_union>(args, ctx); }
Interval blend_int(IntervalRef* args, int, IntervalContext& ctx) { return blend<r_intersection>(args, ctx); }

}  // namespace hfvox::lib::inclusion
