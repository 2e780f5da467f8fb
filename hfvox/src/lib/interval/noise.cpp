// Inclusion functions of the gradient noise (hfA_NoiseP) and turbulence (hfA_Turbulence) of
// lib/noise.h.
//
// Inside one lattice cell, with offsets r in [0, 1]^3, the noise is the polynomial
//   N(r) = sum_c W_c(r) d_c(r),  d_c(r) = G_c . (r - c),  W_c = w(cx, rx) w(cy, ry) w(cz, rz),
// w(1, v) = s(v) = v^2 (3 - 2v), w(0, v) = 1 - s(v), and g = clamp(N * 2/sqrt(3), -1, 1). Over a
// box we bound g by the mean-value form in each cell the box meets:
//   N(piece) is inside N(m) + sum_i dN/dr_i(piece) (r_i - m_i),  m the piece's centre,
// with the partial derivatives bounded over the piece:
//   dN/drx = s'(rx) sum_{cy,cz} w w (d_{1 cy cz} - d_{0 cy cz}) + sum_c W_c G_c.x,
// each sum a blend with weights in [0, 1] (bounds.h's lerp), the differences d_1 - d_0 linear
// in r (exact ranges). The width shrinks linearly with the box (quadratically around N(m)), so
// small boxes get narrow intervals. Boxes over more than a few cells get the range [-1, 1].
#include <algorithm>
#include <cmath>

#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"
#include "lib/noise.h"

namespace hfvox::lib::inclusion {

using interval::hull;
using Gradient = NoiseTables::Gradient;

namespace {

constexpr double kNoiseScale = 1.1547005383792515290;  // 2/sqrt(3), as lib/noise.cpp
// Cells a box may meet before the bound gives up and answers [-1, 1].
constexpr double kMaxCells = 8;
// The rounding of g at a point and of the bound itself: a few ulps of terms of size <= 2.
constexpr double kNoiseError = 1e-13;

double s_curve(double t) { return t * t * (3.0 - 2.0 * t); }
double s_slope(double t) { return 6.0 * t * (1.0 - t); }

double component(const Gradient& g, int axis) { return axis == 0 ? g.x : (axis == 1 ? g.y : g.z); }

// The range of G . (r - c) over the piece r (linear: exact up to rounding).
Interval dot_range(const Gradient& g, const Interval* r, int cx, int cy, int cz) {
  const int c[3] = {cx, cy, cz};
  Interval sum = Interval::point(0.0);
  for (int i = 0; i < 3; ++i) sum = sum + Interval::point(component(g, i)) * (r[i] - Interval::point(c[i]));
  return sum;
}

// One cell's piece: offsets r[i] within [0, 1], the cell's corner gradients.
struct Piece {
  Interval r[3];
  Gradient g[8];
};

// N at the offsets m (the formula of gradient_noise, without scale and clamp).
double noise_at(const Piece& p, const double* m) {
  double d[8];
  for (int c = 0; c < 8; ++c) {
    const double off[3] = {m[0] - (c & 1), m[1] - ((c >> 1) & 1), m[2] - ((c >> 2) & 1)};
    d[c] = p.g[c].x * off[0] + p.g[c].y * off[1] + p.g[c].z * off[2];
  }
  const double sx = s_curve(m[0]), sy = s_curve(m[1]), sz = s_curve(m[2]);
  auto lerp1 = [](double t, double a, double b) { return a + t * (b - a); };
  const double c0 = lerp1(sy, lerp1(sx, d[0], d[1]), lerp1(sx, d[2], d[3]));
  const double c1 = lerp1(sy, lerp1(sx, d[4], d[5]), lerp1(sx, d[6], d[7]));
  return lerp1(sz, c0, c1);
}

// v[cb][cc] blended with the weights of axes b and c.
Interval blend2(const Interval v[2][2], const Interval& sb, const Interval& sc) {
  return lerp(sc, lerp(sb, v[0][0], v[1][0]), lerp(sb, v[0][1], v[1][1]));
}

// dN/dr_a over the piece, from the ranges d[c] of the corners' dot products.
Interval partial(const Piece& p, const Interval* d, int a, const Interval* s, const Interval& slope) {
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  Interval diff[2][2], grad_a[2][2];
  for (int cb = 0; cb < 2; ++cb)
    for (int cc = 0; cc < 2; ++cc) {
      const int k0 = (cb << b) | (cc << c), k1 = k0 | (1 << a);
      diff[cb][cc] = d[k1] - d[k0];
      grad_a[cb][cc] = lerp(s[a], Interval::point(component(p.g[k0], a)), Interval::point(component(p.g[k1], a)));
    }
  return slope * blend2(diff, s[b], s[c]) + blend2(grad_a, s[b], s[c]);
}

Interval piece_range(const Piece& p) {
  Interval s[3], slope[3], d[8];
  double m[3];
  for (int i = 0; i < 3; ++i) {
    const Interval& r = p.r[i];
    s[i] = {s_curve(r.lo), s_curve(r.hi)};  // s increases on [0, 1]
    const double a = s_slope(r.lo), b = s_slope(r.hi);
    slope[i] = {std::min(a, b), (r.lo <= 0.5 && r.hi >= 0.5) ? 1.5 : std::max(a, b)};  // peak 1.5 at 1/2
    m[i] = r.mid();
  }
  for (int k = 0; k < 8; ++k) d[k] = dot_range(p.g[k], p.r, k & 1, (k >> 1) & 1, (k >> 2) & 1);
  Interval n = Interval::point(noise_at(p, m));
  for (int i = 0; i < 3; ++i) n = n + partial(p, d, i, s, slope[i]) * (p.r[i] - Interval::point(m[i]));
  return n;
}

}  // namespace

// g over the box (x, y, z) in lattice coordinates.
Interval gradient_noise_range(const NoiseTables& tables, const Interval* box) {
  const Interval all{-1.0, 1.0};
  if (!all_finite(box, 3)) return all;  // gradient_noise answers 0 there
  // Beyond 2^52 a cell's corner k + 1 is not representable apart from k (found by fuzz_interval:
  // a loop over such cells never ended): the documented range answers there.
  constexpr double kExactCells = 4503599627370496.0;
  double first[3], span[3], cells = 1;  // per axis: the first cell, how many the box meets
  for (int i = 0; i < 3; ++i) {
    if (!(std::fabs(box[i].lo) < kExactCells && std::fabs(box[i].hi) < kExactCells)) return all;
    first[i] = std::floor(box[i].lo);
    span[i] = std::floor(box[i].hi) - first[i] + 1;
    cells *= span[i];
  }
  if (!(cells <= kMaxCells)) return all;
  const long count[3] = {long(span[0]), long(span[1]), long(span[2])};
  Interval n;
  bool any = false;
  Piece p;
  for (long cz = 0; cz < count[2]; ++cz)
    for (long cy = 0; cy < count[1]; ++cy)
      for (long cx = 0; cx < count[0]; ++cx) {
        const double kx = first[0] + double(cx), ky = first[1] + double(cy), kz = first[2] + double(cz);
        const double k[3] = {kx, ky, kz};
        for (int i = 0; i < 3; ++i) {
          // v - floor(v) is exact, so these offsets are the ones fn computes.
          p.r[i] = {std::max(box[i].lo, k[i]) - k[i], std::min(box[i].hi, k[i] + 1.0) - k[i]};
        }
        tables.cell_gradients(kx, ky, kz, p.g);
        const Interval piece = piece_range(p);
        n = any ? hull(n, piece) : piece;
        any = true;
        if (n.lo * kNoiseScale <= -1.0 && n.hi * kNoiseScale >= 1.0) return all;
      }
  const Interval g = interval::widen_by(Interval::point(kNoiseScale) * n, kNoiseError);
  return clamp(g, -1.0, 1.0);
}

Interval a_noise_p(IntervalRef* args, int, IntervalContext& ctx) {
  return gradient_noise_range(ctx.noise(), array(args, 0));
}

// sum over f = freq, freq/2, ... while f >= 1 of |g(f x)| / f, in fn's order. For a freq
// that varies over the box: [0, 2], since the sum of 1/f over the octaves of any freq is below 2.
Interval a_turbulence(IntervalRef* args, int, IntervalContext& ctx) {
  const Interval* x = array(args, 0);
  const Interval freq = scalar(args, 1);
  if (!freq.is_point()) return freq.hi < 1.0 ? Interval::point(0.0) : Interval{0.0, 2.0 + 1e-12};
  double f = freq.lo;
  Interval t = Interval::point(0.0);
  if (!std::isfinite(f)) return t;
  for (; f >= 1.0; f *= 0.5) {
    const Interval fi = Interval::point(f);
    const Interval box[3] = {x[0] * fi, x[1] * fi, x[2] * fi};
    t = t + interval::divide(interval::abs(gradient_noise_range(ctx.noise(), box)), fi);
  }
  return t;
}

}  // namespace hfvox::lib::inclusion
