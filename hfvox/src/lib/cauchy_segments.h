// The convolution of line segments with the Cauchy kernel 1 / (1 + s^2 r^2)^2, summed over
// segments: the inner loop of hfConvCurve and hfConvLine. Internal to hfvox/src/lib.
//
// For a segment from a to b (length l, unit direction u) and a point x, with d = x - a,
// t = d.u, h^2 = |d - t u|^2 (squared distance to the segment's line), P = 1 + s^2 h^2,
// A = 1 + s^2 |x - a|^2 and Q = 1 + s^2 |x - b|^2, the integral over the segment is
//
//   F = [ t / A + (l - t) / Q + (atan(s t / p) + atan(s (l - t) / p)) / (s p) ] / (2 P),  p = sqrt(P)
//
// (Ken Yoshikawa's closed form in the original hfConvLine/hfConvCurve). It loses every digit on
// a segment's far extension, where its three terms cancel, and fails on the skeleton's line far
// away, where |d|^2 - t^2 goes negative. We evaluate the same function in a form whose terms are
// all non-negative. With
//   X = P - s^2 t (l - t),  Y = s l p,  theta = atan2(Y, X)  (= atan(s t/p) + atan(s (l-t)/p)),
// one has A Q = X^2 + Y^2 and t/A + (l-t)/Q = l (2P - X) / (X^2 + Y^2), so
//   F = [ (theta - sin(theta) cos(theta)) + 2 P Y / (X^2 + Y^2) ] / (2 P s p),
// with sin(theta) cos(theta) = X Y / (X^2 + Y^2). theta - sin cos = (phi - sin phi) / 2 for
// phi = 2 theta is computed by its Taylor series for |theta| < 1/4 (far from the segment), so
// nothing cancels. h^2 is a squared length (never negative). For s = 0 the integral is l. A contribution
// that overflows (points beyond ~1e75 / s) is taken as its limit 0.
#pragma once

#include <cstddef>
#include <vector>

#include "lib/simd_level.h"

namespace hfvox::lib::detail {

// theta - sin(theta) cos(theta) by its Taylor series in phi = 2 theta below this |theta|:
// (phi - sin phi) / 2 = (phi^3 / 2) sum_k kPhiMinusSinPhi[k] phi^(2k).
inline constexpr double kSeriesBelow = 0.25;
inline constexpr double kPhiMinusSinPhi[8] = {1.0 / 6,         -1.0 / 120,         1.0 / 5040,
                                              -1.0 / 362880,   1.0 / 39916800,     -1.0 / 6227020800.0,
                                              1.0 / 1307674368000.0, -1.0 / 355687428096000.0};
double theta_minus_sin_cos(double theta);

// One segment's integral (the formula above); l > 0 and the unit direction u are given.
double cauchy_segment(const double* a, const double* u, double l, double s, const double* x);
// The same from the point's coordinates along the segment, t, and its squared distance from the
// segment's line, h2 (what cauchy_segment computes them as).
double cauchy_segment_at(double t, double h2, double l, double s);

// The per-segment quantities that do not depend on the point, in structure-of-arrays form,
// padded to a multiple of 4 segments with inactive ones (active = 0).
struct PreparedSegments {
  enum Field { kAx, kAy, kAz, kUx, kUy, kUz, kL, kS, kActive, kFieldCount };
  int n = 0;          // segments
  int padded = 0;     // n rounded up to a multiple of 4
  bool zero_length = false;
  std::vector<double> data;  // kFieldCount rows of `padded` values
  const double* row(Field f) const { return data.data() + static_cast<std::size_t>(f) * padded; }
};

// Segment k runs from begin + 3k to end + 3k; s[k] is its kernel width parameter. Returns the
// sum over the n segments; a zero-length segment contributes nothing and sets *zero_length.
// The prepared segments are cached per thread (a few skeletons, compared by value), so a call
// with the same skeleton as a recent one neither allocates nor recomputes them.
double cauchy_segments(const double* begin, const double* end, const double* s, int n,
                       const double* x, bool* zero_length);

// The kernels on prepared segments: portable (libm) and AVX2 + FMA (SLEEF); cauchy_segments
// picks the AVX2 one when the CPU has it.
double cauchy_segments_scalar(const PreparedSegments& segs, const double* x);
double cauchy_segments_avx2(const PreparedSegments& segs, const double* x);
// The AVX2 kernel itself, on the raw rows of PreparedSegments (its file touches no inline C++
// code, see cauchy_segments_avx2.cpp).
double cauchy_segments_avx2_rows(const double* data, int padded, const double* x);

// The sum over the segments at n points at once (point i at (px[i], py[i], pz[i])), into
// out[0..n): for each point the sum of cauchy_segment over the active segments in order, as
// cauchy_segments_scalar adds them; the vector levels run 8 (AVX-512) or 4 (AVX2) points per
// vector, one segment at a time. `level` must be supported (simd_level.h).
void cauchy_points(const PreparedSegments& segs, const double* px, const double* py, const double* pz,
                   int n, double* out, SimdLevel level);
// The vector kernels on the raw rows of PreparedSegments (files of their own, see above).
void cauchy_points_avx2_rows(const double* data, int padded, int nseg, const double* px, const double* py,
                             const double* pz, int n, double* out);
void cauchy_points_avx512_rows(const double* data, int padded, int nseg, const double* px, const double* py,
                               const double* pz, int n, double* out);

void prepare_segments(const double* begin, const double* end, const double* s, int n,
                      PreparedSegments* out);

}  // namespace hfvox::lib::detail
