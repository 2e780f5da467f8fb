// cauchy_points for AVX-512: eight points per vector, one segment at a time (every lane does
// useful work, whatever the number of segments). Only called after a CPU check (simd_level.h);
// like cauchy_segments_avx2.cpp it works on raw rows and calls no inline C++ function, so no
// code compiled here for AVX-512 can be picked by the linker for code that runs without it.
#if !defined(__clang__)
#pragma GCC target("avx512f,avx512dq,avx512vl,avx2,fma")
#endif

// g++ 12's AVX-512 headers start masked operations from _mm512_undefined_pd(), which its
// -Wuninitialized then reports in every caller.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include "lib/cauchy_segments.h"

// SLEEF's 8-wide atan2 (max error 3.5 ulp), declared here as sleef.h declares it only when the
// compiler's flags enable AVX-512.
extern "C" __m512d Sleef_atan2d8_u35avx512f(__m512d y, __m512d x);

namespace hfvox::lib::detail {

namespace {

// One segment (a, u, l, s > 0) at eight points: its contribution, 0 where it overflowed.
inline __m512d segment_at(__m512d x0, __m512d x1, __m512d x2, __m512d ax, __m512d ay, __m512d az, __m512d ux,
                          __m512d uy, __m512d uz, __m512d l, __m512d sv) {
  const __m512d one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0), zero = _mm512_setzero_pd();
  const __m512d dx = _mm512_sub_pd(x0, ax), dy = _mm512_sub_pd(x1, ay), dz = _mm512_sub_pd(x2, az);
  const __m512d t = _mm512_fmadd_pd(dx, ux, _mm512_fmadd_pd(dy, uy, _mm512_mul_pd(dz, uz)));
  const __m512d hx = _mm512_fnmadd_pd(t, ux, dx), hy = _mm512_fnmadd_pd(t, uy, dy), hz = _mm512_fnmadd_pd(t, uz, dz);
  const __m512d s2 = _mm512_mul_pd(sv, sv);
  const __m512d h2 = _mm512_fmadd_pd(hx, hx, _mm512_fmadd_pd(hy, hy, _mm512_mul_pd(hz, hz)));
  const __m512d P = _mm512_fmadd_pd(s2, h2, one);
  const __m512d p = _mm512_sqrt_pd(P);
  const __m512d X = _mm512_fnmadd_pd(_mm512_mul_pd(s2, t), _mm512_sub_pd(l, t), P);
  const __m512d Y = _mm512_mul_pd(_mm512_mul_pd(sv, l), p);
  const __m512d r2 = _mm512_fmadd_pd(X, X, _mm512_mul_pd(Y, Y));
  const __m512d theta = Sleef_atan2d8_u35avx512f(Y, X);

  // w r2 with w = theta - sin(theta) cos(theta): directly theta r2 - X Y, or below |theta|
  // = 1/4 the Taylor series of (phi - sin phi) / 2, phi = 2 theta (see cauchy_segments.h).
  __m512d w_r2 = _mm512_fmsub_pd(theta, r2, _mm512_mul_pd(X, Y));
  const __mmask8 small = _mm512_cmp_pd_mask(_mm512_abs_pd(theta), _mm512_set1_pd(kSeriesBelow), _CMP_LT_OQ);
  if (small) {
    const __m512d phi = _mm512_add_pd(theta, theta), phi2 = _mm512_mul_pd(phi, phi);
    __m512d series = _mm512_set1_pd(kPhiMinusSinPhi[7]);
    for (int j = 6; j >= 0; --j) series = _mm512_fmadd_pd(series, phi2, _mm512_set1_pd(kPhiMinusSinPhi[j]));
    series = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(0.5), _mm512_mul_pd(phi, phi2)), series);
    w_r2 = _mm512_mask_mul_pd(w_r2, small, series, r2);
  }
  // F = (w r2 + 2 P Y) / (2 P s p r2).
  const __m512d twoP = _mm512_mul_pd(two, P);
  const __m512d num = _mm512_fmadd_pd(twoP, Y, w_r2);
  const __m512d den = _mm512_mul_pd(_mm512_mul_pd(twoP, _mm512_mul_pd(sv, p)), r2);
  const __m512d f = _mm512_div_pd(num, den);
  // A contribution that overflowed counts as 0 (f - f is 0 only for finite f).
  return _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(_mm512_sub_pd(f, f), zero, _CMP_EQ_OQ), f);
}

// The first `count` lanes (1 <= count).
inline __mmask8 lanes_below(int count) {
  return count >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << count) - 1);
}

}  // namespace

void cauchy_points_avx512_rows(const double* data, int padded, int nseg, const double* px, const double* py,
                               const double* pz, int n, double* out) {
  using F = PreparedSegments;
  auto row = [data, padded](int f) { return data + static_cast<long>(f) * padded; };
  const double *rax = row(F::kAx), *ray = row(F::kAy), *raz = row(F::kAz);
  const double *rux = row(F::kUx), *ruy = row(F::kUy), *ruz = row(F::kUz);
  const double *rl = row(F::kL), *rs = row(F::kS), *ract = row(F::kActive);

  for (int i = 0; i < n; i += 8) {
    const __mmask8 lanes = lanes_below(n - i);
    const __m512d x0 = _mm512_maskz_loadu_pd(lanes, px + i), x1 = _mm512_maskz_loadu_pd(lanes, py + i),
                  x2 = _mm512_maskz_loadu_pd(lanes, pz + i);
    __m512d sum = _mm512_setzero_pd();
    for (int k = 0; k < nseg; ++k) {
      if (ract[k] == 0.0) continue;
      const __m512d l = _mm512_set1_pd(rl[k]);
      if (rs[k] == 0.0) {  // s = 0: the integral is the length
        sum = _mm512_add_pd(sum, l);
        continue;
      }
      sum = _mm512_add_pd(sum, segment_at(x0, x1, x2, _mm512_set1_pd(rax[k]), _mm512_set1_pd(ray[k]),
                                          _mm512_set1_pd(raz[k]), _mm512_set1_pd(rux[k]), _mm512_set1_pd(ruy[k]),
                                          _mm512_set1_pd(ruz[k]), l, _mm512_set1_pd(rs[k])));
    }
    _mm512_mask_storeu_pd(out + i, lanes, sum);
  }
}

}  // namespace hfvox::lib::detail
