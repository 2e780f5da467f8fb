// hfConvArc's inclusion function (lib/convolution.cpp). Each arc is turned into its frame as
// fn does (a rotation: distances are kept), split at 180 degrees as fn splits it, and bounded
// by kernel_bounds.h from the distances between the box and each part (the kernel integrated
// over the arc's angle: mu is the part's angle in radians) and fn's value at the box's centre.
// As fn, the call writes theta clamped to 180 and angle + EPS back.
//
// An axis + EPS shorter than EPS makes fn divide it by EPS instead of its length: its "rotation"
// is then a linear map M that does not keep distances, and the box's image lies within |M| r
// of the centre's image (|M| <= |c| + |s| L + |1 - c| L^2 for an axis of length L). Arcs whose
// parameters vary over the box get [0, their total angle]: the kernel is at most 1. An arc
// whose opening may be negative (the closed form is not the integral there) makes the result
// the whole line.
#include <algorithm>
#include <cmath>

#include "lib/common.h"
#include "lib/convolution_internals.h"
#include "lib/functions.h"
#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"
#include "lib/interval/kernel_bounds.h"

namespace hfvox::lib::inclusion {

using detail::kEps;

namespace {

constexpr double kPiOriginal = 3.141592;  // fn's degrees-to-radians constant
constexpr double kRd = kPiOriginal / 180.0;
// The closed form's error: well below 1e-9 of the field's scale in the tests against
// quadrature (tests/hfvox/lib/convolution_test.cpp), also far away.
constexpr double kArcRelError = 1e-8;

// |(a, b, c)| as std::hypot gives it, without its cost where the squares can neither overflow
// nor lose precision to underflow; the few ulps of the sum are within the distances' margins.
double norm3(double a, double b, double c) {
  const double s = a * a + b * b + c * c;
  if (s > 1e-280 && s < 1e280) return std::sqrt(s);
  return std::hypot(std::hypot(a, b), c);
}

// Where an arc of angle th (0 <= th <= pi) ends, as c = cos th and s = sin th: computed once for
// all the distances to it.
struct ArcEnd {
  double c, s;
};

// The smallest and largest distance from q (in the arc's frame) to the arc r (cos t, sin t, 0),
// t in [0, th] (r < 0 puts the arc on the opposite side: q is reflected instead).
void arc_distances(const double* q_in, double r, const ArcEnd& arc, double* near, double* far) {
  const double q[3] = {r < 0 ? -q_in[0] : q_in[0], r < 0 ? -q_in[1] : q_in[1], q_in[2]};
  const double ar = std::fabs(r);
  const double rho = norm3(q[0], q[1], 0.0);
  *far = norm3(rho + ar, q[2], 0.0) * (1 + 1e-12);
  // The circle's nearest point to q lies on the arc when q's direction is within the arc's
  // angle (th <= pi: on the left of t = 0 and on the right of t = th); near the ends, within a
  // margin, the circle's distance is taken (a lower bound of the arc's).
  const double margin = 1e-9 * rho;
  const bool within = q[1] >= -margin && q[0] * arc.s - q[1] * arc.c >= -margin;
  double d;
  if (rho == 0 || within) {
    d = norm3(rho - ar, q[2], 0.0);
  } else {  // an end is nearest
    d = std::min(norm3(q[0] - ar, q[1], q[2]), norm3(q[0] - ar * arc.c, q[1] - ar * arc.s, q[2]));
  }
  *near = d * (1 - 1e-12);
}

// Adds arc k's parts to `bound` for the box `box`; returns the radius of the box's image in the
// arc's frame (rounded up).
double add_arc_parts(const IntervalRef* args, int k, const BoxCentre& box, FieldBound* bound) {
  const double cx = array(args, 1)[3 * k].lo, cy = array(args, 1)[3 * k + 1].lo, cz = array(args, 1)[3 * k + 2].lo;
  const double r = array(args, 2)[k].lo, theta = array(args, 3)[k].lo, s = array(args, 6)[k].lo;
  const double ang = array(args, 5)[k].lo + kEps;
  double i = array(args, 4)[3 * k].lo + kEps, j = array(args, 4)[3 * k + 1].lo + kEps,
         kk = array(args, 4)[3 * k + 2].lo + kEps;
  const double len = std::max(std::sqrt(i * i + j * j + kk * kk), kEps);  // as fn
  i /= len;
  j /= len;
  kk /= len;
  const double c = std::cos(kRd * -ang), sn = std::sin(kRd * -ang);
  // A unit axis (up to rounding, which the distances' margins cover): a rotation.
  const double l = std::sqrt(i * i + j * j + kk * kk);
  const double radius = std::fabs(l - 1) < 1e-9
                            ? box.radius
                            : (std::fabs(c) + std::fabs(sn) * l + std::fabs(1 - c) * l * l) * box.radius * (1 + 1e-9);
  const double rel[3] = {box.c[0] - cx, box.c[1] - cy, box.c[2] - cz};
  double local[3];
  detail::rotate_about_axis(i, j, kk, c, sn, rel, local);
  // Each part in 8 pieces where the box is within a few radii (the integral is their sum, and
  // the pieces far from the box add their small kernel and slope): piece j is the arc [0, th/8]
  // seen from q turned by -j th/8 about the arc's axis.
  auto add_part = [&](const double* q, double th) {
    double near, far;
    arc_distances(q, r, {std::cos(th), std::sin(th)}, &near, &far);
    const int pieces = near - radius < 3 * std::fabs(r) ? 8 : 1;
    if (pieces == 1) {
      bound->add(th, s, std::max(0.0, near - radius), far + radius);
      return;
    }
    const double step = th / pieces;
    const ArcEnd piece{std::cos(step), std::sin(step)};
    double turned[3] = {q[0], q[1], q[2]};
    for (int j = 0; j < pieces; ++j) {
      if (j > 0) {  // turned by -step once more (the rounding of 8 turns is within the margins)
        const double x = turned[0], y = turned[1];
        turned[0] = piece.c * x + piece.s * y;
        turned[1] = -piece.s * x + piece.c * y;
      }
      arc_distances(turned, r, piece, &near, &far);
      bound->add(step, s, std::max(0.0, near - radius - 1e-12 * (std::fabs(r) + radius)),
                 far + radius + 1e-12 * (std::fabs(r) + radius));
    }
  };
  const double opening = std::min(theta, 360.0);
  if (opening > 180.0) {
    double turned[3];
    detail::rotate_about_axis(0.0, 0.0, 1.0, std::cos(kRd * -180.0), std::sin(kRd * -180.0), local, turned);
    add_part(turned, (opening - 180.0) * kRd);
    add_part(local, 180.0 * kRd);
  } else {
    add_part(local, opening * kRd);
  }
  return radius;
}

// fn's value for arc k alone at the point p (T = 0), or NaN.
double arc_at(const IntervalRef* args, int k, const double* p) {
  double x[3] = {p[0], p[1], p[2]};
  double center[3], axis[3];
  for (int i = 0; i < 3; ++i) {
    center[i] = array(args, 1)[3 * k + i].lo;
    axis[i] = array(args, 4)[3 * k + i].lo;
  }
  double radius = array(args, 2)[k].lo, theta = array(args, 3)[k].lo, angle = array(args, 5)[k].lo;
  double s = array(args, 6)[k].lo, t = 0.0;
  const ArrayRef refs[8] = {{x, 3}, {center, 3}, {&radius, 1}, {&theta, 1}, {axis, 3}, {&angle, 1}, {&s, 1}, {&t, 1}};
  CallContext call(nullptr);
  const double v = fn::conv_arc(refs, 8, call);
  return call.raised() ? NAN : v;
}

bool arc_is_constant(const IntervalRef* args, int k) {
  return all_points(array(args, 1) + 3 * k, 3) && array(args, 2)[k].is_point() && array(args, 3)[k].is_point() &&
         all_points(array(args, 4) + 3 * k, 3) && array(args, 5)[k].is_point() && array(args, 6)[k].is_point();
}

}  // namespace

Interval conv_arc(IntervalRef* args, int, IntervalContext&) {
  const Interval* x = array(args, 0);
  const int n = size(args, 6);
  Interval* theta = array_inout(args, 3);
  Interval* angle = array_inout(args, 5);
  bool whole = false;
  for (int k = 0; k < n; ++k) whole = whole || theta[k].lo < 0.0;
  Interval f = Interval::point(0.0);
  const bool finite_box = all_finite(x, 3);
  const BoxCentre box = centre_of(x);
  for (int k = 0; k < n && !whole; ++k) {
    const double opening = std::min(theta[k].hi, 360.0) * kRd;
    FieldBound bound;
    if (finite_box && arc_is_constant(args, k)) {
      const double radius = add_arc_parts(args, k, box, &bound);
      const double err = kArcRelError * bound.kernel_at_nearest() + 1e-300;
      f = f + bound.over_box(arc_at(args, k, box.c), radius, err);
    } else {
      const double err = kArcRelError * opening + 1e-300;
      f = f + Interval{-err, opening + err};
    }
  }
  // The new theta and angle (theta clamped at 360 then at 180; angle + EPS).
  for (int k = 0; k < n; ++k) {
    theta[k] = {std::min(theta[k].lo, 180.0), std::min(theta[k].hi, 180.0)};
    angle[k] = {angle[k].lo + kEps, angle[k].hi + kEps};
  }
  if (whole) return Interval::whole();
  // fn's sum of the arcs in order, a non-finite sum taken as 0 (finite_or), minus T.
  f = widen_rel(f, (n + 4) * DBL_EPSILON);
  if (!finite_box) f = interval::hull(f, 0.0);
  return f - scalar(args, 7);
}

}  // namespace hfvox::lib::inclusion
