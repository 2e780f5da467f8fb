// Convolution surfaces with the Cauchy kernel 1 / (1 + S^2 r^2)^2 (McCormack and Sherstyuk;
// the original library's hfConv* by Ken Yoshikawa): the field is the kernel integrated over a
// skeleton of points, segments, arcs or triangles, minus the threshold T.
#include <cmath>

#include "lib/batch_call.h"
#include "lib/cauchy_segments.h"
#include "lib/common.h"
#include "lib/convolution_internals.h"
#include "lib/functions.h"

namespace hfvox::lib::detail {

double line_r_threshold(double s, double R, double l) {
  const double pT2 = 1.0 + s * s * R * R;
  const double qT2 = pT2 + s * s * l * l;
  return l / (2.0 * pT2 * qT2) + std::atan(s * l / std::sqrt(pT2)) / (2.0 * s * pT2 * std::sqrt(pT2));
}

// Rotation by the angle -angle (radians in `c`, `s`) about the unit axis (i, j, k), applied to v.
void rotate_about_axis(double i, double j, double k, double c, double s, const double* v, double* out) {
  const double one_c = 1.0 - c;
  out[0] = (c + i * i * one_c) * v[0] + (-k * s + i * j * one_c) * v[1] + (j * s + k * i * one_c) * v[2];
  out[1] = (k * s + i * j * one_c) * v[0] + (c + j * j * one_c) * v[1] + (-i * s + j * k * one_c) * v[2];
  out[2] = (-j * s + k * i * one_c) * v[0] + (i * s + j * k * one_c) * v[1] + (c + k * k * one_c) * v[2];
}

}  // namespace hfvox::lib::detail

namespace hfvox::lib::fn {

using namespace detail;

namespace {

constexpr int kX = 0;

}  // namespace

// hfConvPoint(x, vect, S, T): sum_k 1 / (1 + S_k^2 |x - p_k|^2)^2 - T, p_k = vect[3k..3k+2].
double conv_point(const ArrayRef* args, int, CallContext&) {
  const double* x = array(args, kX);
  const double* v = array(args, 1);
  const double* s = array(args, 2);
  const int n = size(args, 2);
  double f = 0.0;
  for (int k = 0; k < n; ++k) {
    const double dx = v[3 * k] - x[0], dy = v[3 * k + 1] - x[1], dz = v[3 * k + 2] - x[2];
    const double w = 1.0 + s[k] * s[k] * (dx * dx + dy * dy + dz * dz);
    f += 1.0 / (w * w);  // w >= 1; w = inf gives 0
  }
  return f - scalar(args, 3);
}

// hfConvLine(x, begin, end, S, T): segments begin_k -> end_k.
double conv_line(const ArrayRef* args, int, CallContext& ctx) {
  bool zero_length = false;
  const double f = cauchy_segments(array(args, 1), array(args, 2), array(args, 3), size(args, 3),
                                   array(args, kX), &zero_length);
  if (zero_length) ctx.raise(ErrorKind::Model, "hfConvLine: a segment has zero length");
  return f - scalar(args, 4);
}

// hfConvCurve(x, vect, S, T): the polyline vect_0 -> vect_1 -> ... -> vect_N, S_k for segment k.
// The original exits the process on a zero-length segment; we skip it and raise a model error.
double conv_curve(const ArrayRef* args, int, CallContext& ctx) {
  const double* v = array(args, 1);
  bool zero_length = false;
  const double f =
      cauchy_segments(v, v + 3, array(args, 2), size(args, 2), array(args, kX), &zero_length);
  if (zero_length) ctx.raise(ErrorKind::Model, "hfConvCurve: a segment has zero length");
  return f - scalar(args, 3);
}

namespace {

// The batch form of hfConvCurve and hfConvLine: with the skeleton (segments begin_k -> end_k,
// widths s) the same for every point, the segments are prepared once for the batch and the
// points go through the vector kernel; f - T into out. A zero-length segment is skipped and
// raises a model error at every point, as at each point of the per-point form.
void segments_batch(const double* begin, const double* end, const double* s, int nseg, const BatchArg& x,
                    const BatchArg& T, int n, double* out, BatchContext& ctx, const char* zero_length_what) {
  thread_local PreparedSegments segs;
  prepare_segments(begin, end, s, nseg, &segs);
  cauchy_points(segs, x.lanes[0], x.lanes[1], x.lanes[2], n, out, best_simd_level());
  for (int i = 0; i < n; ++i) out[i] -= T.at(0, i);
  if (segs.zero_length)
    for (int i = 0; i < n; ++i) ctx.raise(i, ErrorKind::Model, zero_length_what);
}

}  // namespace

void conv_curve_batch(const BatchArg* args, int nargs, int n, double* out, BatchContext& ctx) {
  if (args[kX].is_uniform() || !args[1].is_uniform() || !args[2].is_uniform()) {
    batch_per_point(conv_curve, args, nargs, n, out, ctx);
    return;
  }
  const double* v = args[1].uniform;
  segments_batch(v, v + 3, args[2].uniform, args[2].size, args[kX], args[3], n, out, ctx,
                 "hfConvCurve: a segment has zero length");
}

void conv_line_batch(const BatchArg* args, int nargs, int n, double* out, BatchContext& ctx) {
  if (args[kX].is_uniform() || !args[1].is_uniform() || !args[2].is_uniform() || !args[3].is_uniform()) {
    batch_per_point(conv_line, args, nargs, n, out, ctx);
    return;
  }
  segments_batch(args[1].uniform, args[2].uniform, args[3].uniform, args[3].size, args[kX], args[4], n, out, ctx,
                 "hfConvLine: a segment has zero length");
}

// hfConvLineR(x, begin, end, R): segments of kernel width S = 1/R for R < 1 (else 1), the sum
// clamped at 1 as it accumulates, minus the threshold the original derives from R and the last
// segment's length (the field value at distance R from that segment's midpoint plane).
double conv_line_r(const ArrayRef* args, int, CallContext& ctx) {
  const double* x = array(args, kX);
  const double* begin = array(args, 1);
  const double* end = array(args, 2);
  const double R = scalar(args, 3);
  const int n = size(args, 2) / 3;
  const double s = R < 1.0 ? 1.0 / R : 1.0;
  if (!std::isfinite(s)) {
    ctx.raise(ErrorKind::Model, "hfConvLineR: R must not be zero");
    return kRejected;
  }
  double f = 0.0, threshold = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* a = begin + 3 * k;
    const double* b = end + 3 * k;
    const double ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
    const double l = std::sqrt(ex * ex + ey * ey + ez * ez);
    if (!(l > 0.0)) {
      ctx.raise(ErrorKind::Model, "hfConvLineR: a segment has zero length");
      continue;
    }
    threshold = line_r_threshold(s, R, l);
    const double u[3] = {ex / l, ey / l, ez / l};
    if (f < 1.0) f = std::fmin(f + cauchy_segment(a, u, l, s, x), 1.0);
  }
  return f - threshold;
}

namespace {

// The Cauchy kernel over the arc r (cos t, sin t, 0), t in [0, th], at the point (x, y, z) of
// the arc's frame, with S^2 = s2: McCormack and Sherstyuk's closed form as the original codes it,
// with its two fractions over a common denominator so that x = 0 (a removable singularity
// where the original divides by zero) is no special case. The denominators are -(1 + s2 |x -
// arc end|^2) and -(b^2 - a^2 rho^2) < 0, never zero.
double arc_integral(double r, double s2, double th, double x, double y, double z) {
  const double a = 2.0 * r * s2;
  const double d2 = x * x + y * y + z * z;
  const double b = 1.0 + r * r * s2 + s2 * d2;
  const double p2 = -r * r * r * r * s2 * s2 + 2.0 * r * r * s2 * (s2 * (d2 - 2.0 * z * z) - 1.0) -
                    (1.0 + s2 * d2) * (1.0 + s2 * d2);
  const double p1 = std::sqrt(std::fabs(p2));
  const double p3 = p1 * p2;
  const double c = std::cos(th), sn = std::sin(th);
  const double D1 = a * x - b;
  const double D2 = a * (x * c + y * sn) - b;
  const double f1 = (a * b * y * (c - 1.0) + a * a * (x * x + y * y) * sn - a * b * x * sn) / (p2 * D1 * D2);
  double f2;
  if (p2 < 0.0) {
    f2 = 2.0 * b * (std::atan(-a * y / p1) + std::atan((a * y - (a * x + b) * std::tan(th / 2.0)) / p1)) / p3;
  } else {  // not reached for real input (p2 = a^2 rho^2 - b^2 < 0); kept as the original has it
    f2 = 2.0 * b * (std::atanh(a * y / p1) + std::atanh(((a * x + b) * std::tan(th / 2.0) - a * y) / p1)) / p3;
  }
  return f1 + f2;
}

}  // namespace


// hfConvArc(x, center, radius, theta, axis, angle, S, T): arcs of radius radius_k and opening
// theta_k degrees in the plane through center_k, turned by angle_k degrees about axis_k. The
// original's closed form integrates the kernel over the arc's angle (d theta, not the arc length
// r d theta); we keep its normalisation so that values agree.
// As in the original: the angle gets EPS added and each axis component too (to avoid a zero
// axis), arcs over 360 degrees are clamped, arcs over 180 degrees are split into a 180-degree
// arc and the rest turned by 180 degrees, and degrees become radians with PI = 3.141592 (the
// original's constant, kept so results agree). Like the original, the call writes the clamped
// theta (at most 180) and the incremented angle back into the caller's arrays: a second call
// with the same arrays turns its arcs by EPS more (both are in/out parameters).
double conv_arc(const ArrayRef* args, int, CallContext&) {
  constexpr double kPi = 3.141592;
  constexpr double rd = kPi / 180.0;
  const double* x = array(args, kX);
  const double* center = array(args, 1);
  const double* radius = array(args, 2);
  double* theta = array_inout(args, 3);
  const double* axis = array(args, 4);
  double* angle = array_inout(args, 5);
  const double* S = array(args, 6);
  const int n = size(args, 6);
  double f = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = radius[k];
    const double s2 = S[k] * S[k];
    angle[k] += kEps;
    const double ang = angle[k];
    double i = axis[3 * k] + kEps, j = axis[3 * k + 1] + kEps, kk = axis[3 * k + 2] + kEps;
    double len = std::sqrt(i * i + j * j + kk * kk);
    if (len < kEps) len = kEps;
    i /= len;
    j /= len;
    kk /= len;
    const double c = std::cos(rd * -ang), sn = std::sin(rd * -ang);
    const double rel[3] = {x[0] - center[3 * k], x[1] - center[3 * k + 1], x[2] - center[3 * k + 2]};
    double local[3];
    rotate_about_axis(i, j, kk, c, sn, rel, local);

    if (theta[k] > 360.0) theta[k] = 360.0;
    if (theta[k] > 180.0) {
      const double rest = (theta[k] - 180.0) * rd;
      theta[k] = 180.0;
      double turned[3];
      rotate_about_axis(0.0, 0.0, 1.0, std::cos(rd * -180.0), std::sin(rd * -180.0), local, turned);
      f += arc_integral(r, s2, rest, turned[0], turned[1], turned[2]);
    }
    f += arc_integral(r, s2, theta[k] * rd, local[0], local[1], local[2]);
  }
  return finite_or(f, 0.0) - scalar(args, 7);
}

namespace {

// One triangle's integral (the original's closed form: the triangle split at the foot b of the
// height from its vertex opposite the longest edge). Returns false for a degenerate triangle.
bool triangle_integral(const double* p1, const double* p2, const double* p3, double s,
                       const double* x, double* out) {
  auto dist = [](const double* a, const double* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
  };
  // Order the vertices so that the longest edge is a1-a2, as the original does.
  const double* a1 = p1;
  const double* a2 = p2;
  const double* a3 = p3;
  const double l0 = dist(p1, p2), l1 = dist(p2, p3), l2 = dist(p3, p1);
  if (l1 >= l2 && l1 > l0) {
    a1 = p2; a2 = p3; a3 = p1;
  } else if (l2 >= l1 && l2 > l0) {
    a1 = p3; a2 = p1; a3 = p2;
  }
  const double len0 = dist(a1, a2);
  const double e21[3] = {a2[0] - a1[0], a2[1] - a1[1], a2[2] - a1[2]};
  const double e13[3] = {a1[0] - a3[0], a1[1] - a3[1], a1[2] - a3[2]};
  const double tb = -(e21[0] * e13[0] + e21[1] * e13[1] + e21[2] * e13[2]) / (len0 * len0);
  const double b[3] = {a1[0] + tb * e21[0], a1[1] + tb * e21[1], a1[2] + tb * e21[2]};
  const double h = dist(a3, b);
  const double ul = dist(a2, b);
  if (!(len0 > 0.0) || !(h > 0.0) || !(ul > 0.0) || !std::isfinite(h)) return false;
  const double uu[3] = {(a2[0] - b[0]) / ul, (a2[1] - b[1]) / ul, (a2[2] - b[2]) / ul};
  const double vv[3] = {(a3[0] - b[0]) / h, (a3[1] - b[1]) / h, (a3[2] - b[2]) / h};
  const double d[3] = {x[0] - b[0], x[1] - b[1], x[2] - b[2]};
  const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double u = d[0] * uu[0] + d[1] * uu[1] + d[2] * uu[2];
  const double v = d[0] * vv[0] + d[1] * vv[1] + d[2] * vv[2];
  const double al1 = dist(a1, b), al2 = ul;

  const double g = v - h;
  const double m = al2 * g + u * h;
  const double kq = u * h - al1 * g;
  const double C2 = 1.0 / (s * s) + d2 - u * u;
  const double C = std::sqrt(C2);
  const double q = C2 - v * v;
  const double w = C2 - 2.0 * v * h + h * h;
  const double A = std::sqrt(al1 * al1 * w + h * h * (q + u * u) - 2.0 * al1 * h * u * g);
  const double B = std::sqrt(al2 * al2 * w + h * h * (q + u * u) + 2.0 * al2 * h * u * g);
  const double n1 = al1 + u, n2 = al2 - u;
  const double n3 = al1 * n1 + v * h, n4 = -al1 * u - g * h;
  const double n5 = -al2 * n2 - v * h, n6 = -al2 * u + g * h;
  const double arc1 = kq * (std::atan(n3 / A) + std::atan(n4 / A)) / A;
  const double arc2 = m * (std::atan(n5 / B) + std::atan(n6 / B)) / B;
  const double arc3 = v * (std::atan(n1 / C) + std::atan(n2 / C)) / C;
  *out = finite_or((arc1 + arc2 + arc3) / (2.0 * q * s), 0.0);
  return true;
}

}  // namespace

// hfConvTriangle(x, vect, S, T): triangles vect[9k .. 9k+8]. The original's closed form is S^3
// times the kernel's area integral (it integrates 1 / (1/S^2 + r^2)^2 and divides by S); kept.
double conv_triangle(const ArrayRef* args, int, CallContext& ctx) {
  const double* v = array(args, 1);
  const double* s = array(args, 2);
  const int n = size(args, 2);
  double f = 0.0;
  for (int k = 0; k < n; ++k) {
    double t;
    if (s[k] == 0.0) {
      ctx.raise(ErrorKind::Model, "hfConvTriangle: S must not be zero");
    } else if (triangle_integral(v + 9 * k, v + 9 * k + 3, v + 9 * k + 6, s[k], array(args, kX), &t)) {
      f += t;
    } else {
      ctx.raise(ErrorKind::Model, "hfConvTriangle: a triangle is degenerate (zero area)");
    }
  }
  return f - scalar(args, 3);
}

// hfConvMesh(x, vect, tri, S, T): triangle k has the vertices tri[3k..3k+2] (1-based indices
// into the vertex list vect), each as hfConvTriangle.
double conv_mesh(const ArrayRef* args, int, CallContext& ctx) {
  const double* v = array(args, 1);
  const int nv = size(args, 1) / 3;
  const double* tri = array(args, 2);
  const double* s = array(args, 3);
  const int n = size(args, 3);
  double f = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* p[3];
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      const double idx = tri[3 * k + c];
      // The original truncates the index toward zero.
      if (!(idx >= 1.0 && idx < nv + 1.0)) {
        ok = false;
        break;
      }
      p[c] = v + 3 * (static_cast<int>(idx) - 1);
    }
    if (!ok) {
      ctx.raise(ErrorKind::IndexRange, "hfConvMesh: a vertex index in tri is outside vect");
      continue;
    }
    double t;
    if (s[k] == 0.0) {
      ctx.raise(ErrorKind::Model, "hfConvMesh: S must not be zero");
    } else if (triangle_integral(p[0], p[1], p[2], s[k], array(args, kX), &t)) {
      f += t;
    } else {
      ctx.raise(ErrorKind::Model, "hfConvMesh: a triangle is degenerate (zero area)");
    }
  }
  return f - scalar(args, 4);
}

}  // namespace hfvox::lib::fn
