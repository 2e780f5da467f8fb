// The AVX2 + FMA versions of cauchy_segments (four segments per step) and of cauchy_points
// (four points per step). Only called after a CPU
// check (cauchy_segments.cpp), so this one file is compiled for AVX2 without changing the flags
// of the rest of the build. It calls no inline C++ function (it works on raw rows), so no inline
// function compiled here for AVX2 can be picked by the linker for code that runs without the
// check.
// g++ takes the target from this pragma; clang has none, and would pass __m256d arguments to
// SLEEF on the stack unless the whole file is compiled for AVX2, so hfvox/CMakeLists.txt gives
// this file -mavx2 -mfma under clang.
#if !defined(__clang__)
#pragma GCC target("avx2,fma")
#endif

#include <immintrin.h>

#include "lib/cauchy_segments.h"

// SLEEF's 4-wide atan2 (max error 3.5 ulp). sleef.h declares it only when the compiler's flags
// enable AVX2, which they do not for this project, so the prototype is repeated here.
extern "C" __m256d Sleef_atan2d4_u35avx2(__m256d y, __m256d x);

namespace hfvox::lib::detail {

namespace {

inline __m256d fmadd(__m256d a, __m256d b, __m256d c) { return _mm256_fmadd_pd(a, b, c); }
inline __m256d dot3(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz) {
  return fmadd(ax, bx, fmadd(ay, by, _mm256_mul_pd(az, bz)));
}

}  // namespace

double cauchy_segments_avx2_rows(const double* data, int padded, const double* x) {
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d two = _mm256_set1_pd(2.0);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d x0 = _mm256_set1_pd(x[0]), x1 = _mm256_set1_pd(x[1]), x2 = _mm256_set1_pd(x[2]);
  using F = PreparedSegments;
  auto row = [data, padded](int f) { return data + static_cast<long>(f) * padded; };
  const double *rax = row(F::kAx), *ray = row(F::kAy), *raz = row(F::kAz);
  const double *rux = row(F::kUx), *ruy = row(F::kUy), *ruz = row(F::kUz);
  const double *rl = row(F::kL), *rs = row(F::kS), *ract = row(F::kActive);
  __m256d sum = zero;

  for (int k = 0; k < padded; k += 4) {
    const __m256d ax = _mm256_loadu_pd(rax + k), ay = _mm256_loadu_pd(ray + k), az = _mm256_loadu_pd(raz + k);
    const __m256d ux = _mm256_loadu_pd(rux + k), uy = _mm256_loadu_pd(ruy + k), uz = _mm256_loadu_pd(ruz + k);
    const __m256d l = _mm256_loadu_pd(rl + k), sv = _mm256_loadu_pd(rs + k);
    const __m256d keep = _mm256_cmp_pd(_mm256_loadu_pd(ract + k), zero, _CMP_GT_OQ);

    const __m256d dx = _mm256_sub_pd(x0, ax), dy = _mm256_sub_pd(x1, ay), dz = _mm256_sub_pd(x2, az);
    const __m256d t = dot3(dx, dy, dz, ux, uy, uz);
    const __m256d hx = _mm256_fnmadd_pd(t, ux, dx), hy = _mm256_fnmadd_pd(t, uy, dy),
                  hz = _mm256_fnmadd_pd(t, uz, dz);
    const __m256d s2 = _mm256_mul_pd(sv, sv);
    const __m256d P = fmadd(s2, dot3(hx, hy, hz, hx, hy, hz), one);
    const __m256d p = _mm256_sqrt_pd(P);
    const __m256d X = _mm256_fnmadd_pd(_mm256_mul_pd(s2, t), _mm256_sub_pd(l, t), P);
    const __m256d Y = _mm256_mul_pd(_mm256_mul_pd(sv, l), p);
    const __m256d r2 = fmadd(X, X, _mm256_mul_pd(Y, Y));
    const __m256d theta = Sleef_atan2d4_u35avx2(Y, X);

    // theta - sin(theta) cos(theta): X Y / r2 is sin cos; below |theta| = 1/4 the Taylor series
    // of (phi - sin phi) / 2, phi = 2 theta, so that nothing cancels far from the segment.
    const __m256d phi = _mm256_add_pd(theta, theta);
    const __m256d phi2 = _mm256_mul_pd(phi, phi);
    __m256d series = _mm256_set1_pd(kPhiMinusSinPhi[7]);
    for (int i = 6; i >= 0; --i) series = fmadd(series, phi2, _mm256_set1_pd(kPhiMinusSinPhi[i]));
    series = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(0.5), _mm256_mul_pd(phi, phi2)), series);
    const __m256d abs_theta = _mm256_andnot_pd(_mm256_set1_pd(-0.0), theta);
    const __m256d small = _mm256_cmp_pd(abs_theta, _mm256_set1_pd(kSeriesBelow), _CMP_LT_OQ);
    // w r2, the direct form being theta r2 - X Y.
    const __m256d w_r2 = _mm256_blendv_pd(_mm256_fmsub_pd(theta, r2, _mm256_mul_pd(X, Y)),
                                          _mm256_mul_pd(series, r2), small);

    // F = (w r2 + 2 P Y) / (2 P s p r2): one division. For s = 0 the integral is l.
    const __m256d num = fmadd(_mm256_mul_pd(two, P), Y, w_r2);
    const __m256d den = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(two, P), _mm256_mul_pd(sv, p)), r2);
    const __m256d s_zero = _mm256_cmp_pd(sv, zero, _CMP_EQ_OQ);
    const __m256d f = _mm256_blendv_pd(_mm256_div_pd(num, den), l, s_zero);

    // Keep finite contributions of real segments (f - f is 0 only for finite f).
    const __m256d finite = _mm256_cmp_pd(_mm256_sub_pd(f, f), zero, _CMP_EQ_OQ);
    sum = _mm256_add_pd(sum, _mm256_and_pd(f, _mm256_and_pd(keep, finite)));
  }
  const __m128d lo = _mm256_castpd256_pd128(sum), hi = _mm256_extractf128_pd(sum, 1);
  const __m128d s2 = _mm_add_pd(lo, hi);
  return _mm_cvtsd_f64(_mm_add_sd(s2, _mm_unpackhi_pd(s2, s2)));
}

void cauchy_points_avx2_rows(const double* data, int padded, int nseg, const double* px, const double* py,
                             const double* pz, int n, double* out) {
  using F = PreparedSegments;
  auto row = [data, padded](int f) { return data + static_cast<long>(f) * padded; };
  const double *rax = row(F::kAx), *ray = row(F::kAy), *raz = row(F::kAz);
  const double *rux = row(F::kUx), *ruy = row(F::kUy), *ruz = row(F::kUz);
  const double *rl = row(F::kL), *rs = row(F::kS), *ract = row(F::kActive);
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), zero = _mm256_setzero_pd();

  for (int i = 0; i < n; i += 4) {
    // The last points: copied to a full vector (the unused lanes are at the origin).
    const int m = n - i < 4 ? n - i : 4;
    alignas(32) double bx[4] = {0, 0, 0, 0}, by[4] = {0, 0, 0, 0}, bz[4] = {0, 0, 0, 0}, res[4];
    for (int j = 0; j < m; ++j) {
      bx[j] = px[i + j];
      by[j] = py[i + j];
      bz[j] = pz[i + j];
    }
    const __m256d x0 = _mm256_load_pd(bx), x1 = _mm256_load_pd(by), x2 = _mm256_load_pd(bz);
    __m256d sum = zero;
    for (int k = 0; k < nseg; ++k) {
      if (ract[k] == 0.0) continue;
      const __m256d ux = _mm256_set1_pd(rux[k]), uy = _mm256_set1_pd(ruy[k]), uz = _mm256_set1_pd(ruz[k]);
      const __m256d l = _mm256_set1_pd(rl[k]), sv = _mm256_set1_pd(rs[k]);
      if (rs[k] == 0.0) {  // s = 0: the integral is the length
        sum = _mm256_add_pd(sum, l);
        continue;
      }
      const __m256d dx = _mm256_sub_pd(x0, _mm256_set1_pd(rax[k])), dy = _mm256_sub_pd(x1, _mm256_set1_pd(ray[k])),
                    dz = _mm256_sub_pd(x2, _mm256_set1_pd(raz[k]));
      const __m256d t = dot3(dx, dy, dz, ux, uy, uz);
      const __m256d hx = _mm256_fnmadd_pd(t, ux, dx), hy = _mm256_fnmadd_pd(t, uy, dy),
                    hz = _mm256_fnmadd_pd(t, uz, dz);
      const __m256d s2 = _mm256_mul_pd(sv, sv);
      const __m256d P = fmadd(s2, dot3(hx, hy, hz, hx, hy, hz), one);
      const __m256d p = _mm256_sqrt_pd(P);
      const __m256d X = _mm256_fnmadd_pd(_mm256_mul_pd(s2, t), _mm256_sub_pd(l, t), P);
      const __m256d Y = _mm256_mul_pd(_mm256_mul_pd(sv, l), p);
      const __m256d r2 = fmadd(X, X, _mm256_mul_pd(Y, Y));
      const __m256d theta = Sleef_atan2d4_u35avx2(Y, X);
      __m256d w_r2 = _mm256_fmsub_pd(theta, r2, _mm256_mul_pd(X, Y));
      const __m256d abs_theta = _mm256_andnot_pd(_mm256_set1_pd(-0.0), theta);
      const __m256d small = _mm256_cmp_pd(abs_theta, _mm256_set1_pd(kSeriesBelow), _CMP_LT_OQ);
      if (_mm256_movemask_pd(small)) {
        const __m256d phi = _mm256_add_pd(theta, theta), phi2 = _mm256_mul_pd(phi, phi);
        __m256d series = _mm256_set1_pd(kPhiMinusSinPhi[7]);
        for (int j = 6; j >= 0; --j) series = fmadd(series, phi2, _mm256_set1_pd(kPhiMinusSinPhi[j]));
        series = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(0.5), _mm256_mul_pd(phi, phi2)), series);
        w_r2 = _mm256_blendv_pd(w_r2, _mm256_mul_pd(series, r2), small);
      }
      const __m256d twoP = _mm256_mul_pd(two, P);
      const __m256d num = fmadd(twoP, Y, w_r2);
      const __m256d den = _mm256_mul_pd(_mm256_mul_pd(twoP, _mm256_mul_pd(sv, p)), r2);
      const __m256d f = _mm256_div_pd(num, den);
      const __m256d finite = _mm256_cmp_pd(_mm256_sub_pd(f, f), zero, _CMP_EQ_OQ);
      sum = _mm256_add_pd(sum, _mm256_and_pd(f, finite));
    }
    _mm256_store_pd(res, sum);
    for (int j = 0; j < m; ++j) out[i + j] = res[j];
  }
}

}  // namespace hfvox::lib::detail
