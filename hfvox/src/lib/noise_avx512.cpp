// NoiseTables::turbulence for AVX-512: eight points per vector, the lattice lookups as gathers.
// Every arithmetic step is the scalar code's (noise.cpp), in the same order and without fused
// multiply-adds (hfvox/CMakeLists.txt compiles this file with -ffp-contract=off), so the values
// are the scalar ones bit for bit. Only called after a CPU check (simd_level.h); it calls no
// inline C++ function of another file (see cauchy_points_avx512.cpp).
#if !defined(__clang__)
#pragma GCC target("avx512f,avx512dq,avx512vl,avx2,fma")
#endif

// g++ 12's AVX-512 headers start masked operations from _mm512_undefined_pd(), which its
// -Wuninitialized then reports in every caller.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include "lib/noise.h"

namespace hfvox::lib::detail {

namespace {

// 2/sqrt(3), as in noise.cpp.
constexpr double kNoiseScale = 1.1547005383792515290;

struct Cell {
  __m256i b0, b1;  // lattice indices i and (i + 1) & 255
  __m512d r0, r1;  // offsets v - floor(v) and that minus 1
};

inline Cell cell(__m512d v) {
  const __m512d fl = _mm512_roundscale_pd(v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  // floor(v) mod 256, exactly (noise.cpp's lattice_index).
  const __m512d wrapped = _mm512_sub_pd(
      fl, _mm512_mul_pd(_mm512_set1_pd(256.0),
                        _mm512_roundscale_pd(_mm512_mul_pd(fl, _mm512_set1_pd(1.0 / 256.0)),
                                             _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)));
  Cell c;
  c.b0 = _mm512_cvttpd_epi32(wrapped);
  c.b1 = _mm256_and_si256(_mm256_add_epi32(c.b0, _mm256_set1_epi32(1)), _mm256_set1_epi32(255));
  c.r0 = _mm512_sub_pd(v, fl);
  c.r1 = _mm512_sub_pd(c.r0, _mm512_set1_pd(1.0));
  return c;
}

inline __m512d s_curve(__m512d t) {
  return _mm512_mul_pd(_mm512_mul_pd(t, t), _mm512_sub_pd(_mm512_set1_pd(3.0), _mm512_mul_pd(_mm512_set1_pd(2.0), t)));
}
inline __m512d lerp(__m512d t, __m512d a, __m512d b) { return _mm512_add_pd(a, _mm512_mul_pd(t, _mm512_sub_pd(b, a))); }

inline __m256i perm(const NoiseRows& rows, __m256i k) { return _mm256_i32gather_epi32(rows.perm, k, 4); }

// G[k] . (a, b, c), as (a gx + b gy) + c gz.
inline __m512d dot(const NoiseRows& rows, __m256i k, __m512d a, __m512d b, __m512d c) {
  const __m512d gx = _mm512_i32gather_pd(k, rows.gx, 8), gy = _mm512_i32gather_pd(k, rows.gy, 8),
                gz = _mm512_i32gather_pd(k, rows.gz, 8);
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(a, gx), _mm512_mul_pd(b, gy)), _mm512_mul_pd(c, gz));
}

inline __m512d gradient_noise(const NoiseRows& rows, __m512d x, __m512d y, __m512d z) {
  // Non-finite coordinates have no lattice cell: 0 (their lanes computed at the origin).
  const __m512d zero = _mm512_setzero_pd();
  const __mmask8 finite = _mm512_cmp_pd_mask(_mm512_sub_pd(x, x), zero, _CMP_EQ_OQ) &
                          _mm512_cmp_pd_mask(_mm512_sub_pd(y, y), zero, _CMP_EQ_OQ) &
                          _mm512_cmp_pd_mask(_mm512_sub_pd(z, z), zero, _CMP_EQ_OQ);
  x = _mm512_maskz_mov_pd(finite, x);
  y = _mm512_maskz_mov_pd(finite, y);
  z = _mm512_maskz_mov_pd(finite, z);
  const Cell cx = cell(x), cy = cell(y), cz = cell(z);

  const __m256i i = perm(rows, cx.b0), j = perm(rows, cx.b1);
  const __m256i b00 = perm(rows, _mm256_add_epi32(i, cy.b0)), b10 = perm(rows, _mm256_add_epi32(j, cy.b0));
  const __m256i b01 = perm(rows, _mm256_add_epi32(i, cy.b1)), b11 = perm(rows, _mm256_add_epi32(j, cy.b1));
  const __m512d sx = s_curve(cx.r0), sy = s_curve(cy.r0), sz = s_curve(cz.r0);

  auto plane = [&](__m256i bz, __m512d rz) {
    return lerp(sy,
                lerp(sx, dot(rows, _mm256_add_epi32(b00, bz), cx.r0, cy.r0, rz),
                     dot(rows, _mm256_add_epi32(b10, bz), cx.r1, cy.r0, rz)),
                lerp(sx, dot(rows, _mm256_add_epi32(b01, bz), cx.r0, cy.r1, rz),
                     dot(rows, _mm256_add_epi32(b11, bz), cx.r1, cy.r1, rz)));
  };
  const __m512d c0 = plane(cz.b0, cz.r0), c1 = plane(cz.b1, cz.r1);
  __m512d v = _mm512_mul_pd(lerp(sz, c0, c1), _mm512_set1_pd(kNoiseScale));
  v = _mm512_min_pd(_mm512_max_pd(v, _mm512_set1_pd(-1.0)), _mm512_set1_pd(1.0));
  return _mm512_maskz_mov_pd(finite, v);
}

}  // namespace

void turbulence_avx512(const NoiseRows& rows, const double* px, const double* py, const double* pz,
                       double freq, int n, double* out) {
  for (int i = 0; i < n; i += 8) {
    const __mmask8 lanes = n - i >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (n - i)) - 1);
    const __m512d x = _mm512_maskz_loadu_pd(lanes, px + i), y = _mm512_maskz_loadu_pd(lanes, py + i),
                  z = _mm512_maskz_loadu_pd(lanes, pz + i);
    __m512d t = _mm512_setzero_pd();
    for (double f = freq; f >= 1.0; f *= 0.5) {
      const __m512d fv = _mm512_set1_pd(f);
      const __m512d g = gradient_noise(rows, _mm512_mul_pd(x, fv), _mm512_mul_pd(y, fv), _mm512_mul_pd(z, fv));
      t = _mm512_add_pd(t, _mm512_div_pd(_mm512_abs_pd(g), fv));
    }
    _mm512_mask_storeu_pd(out + i, lanes, t);
  }
}

}  // namespace hfvox::lib::detail
