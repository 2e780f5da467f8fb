// Independent reference values for the convolution tests: the Cauchy kernel integrated
// numerically (Gauss-Legendre, long double) over segments, arcs and triangles.
#pragma once

#include <array>
#include <cmath>

namespace hfvox::lib::testing {

using Vec3 = std::array<long double, 3>;

inline long double cauchy_kernel(long double s, long double r2) {
  const long double w = 1.0L + s * s * r2;
  return 1.0L / (w * w);
}

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
inline const std::array<std::array<long double, 2>, 8>& gauss8() {
  static const std::array<std::array<long double, 2>, 8> g = {{
      {-0.9602898564975362316835608685694730L, 0.1012285362903762591525313543099622L},
      {-0.7966664774136267395915539364758304L, 0.2223810344533744705443559944262409L},
      {-0.5255324099163289858177390491892463L, 0.3137066458778872873379622019866013L},
      {-0.1834346424956498049394761423601840L, 0.3626837833783619829651504492771661L},
      {0.1834346424956498049394761423601840L, 0.3626837833783619829651504492771661L},
      {0.5255324099163289858177390491892463L, 0.3137066458778872873379622019866013L},
      {0.7966664774136267395915539364758304L, 0.2223810344533744705443559944262409L},
      {0.9602898564975362316835608685694730L, 0.1012285362903762591525313543099622L},
  }};
  return g;
}

// Integral over t in [t0, t1] of f(t), with `pieces` equal subintervals.
template <class F>
long double integrate(F f, long double t0, long double t1, int pieces) {
  long double sum = 0;
  const long double h = (t1 - t0) / pieces;
  for (int i = 0; i < pieces; ++i) {
    const long double mid = t0 + (i + 0.5L) * h;
    for (const auto& g : gauss8()) sum += g[1] * f(mid + 0.5L * h * g[0]);
  }
  return sum * 0.5L * h;
}

// The kernel integrated along the segment a -> b (arc length measure).
inline long double segment_integral(const Vec3& a, const Vec3& b, long double s, const Vec3& x,
                                    int pieces = 2048) {
  const Vec3 e = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const long double l = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  auto f = [&](long double t) {
    long double r2 = 0;
    for (int k = 0; k < 3; ++k) {
      const long double d = x[k] - (a[k] + t * e[k]);
      r2 += d * d;
    }
    return cauchy_kernel(s, r2);
  };
  return l * integrate(f, 0.0L, 1.0L, pieces);
}

}  // namespace hfvox::lib::testing
