#include "lib/cauchy_segments.h"

#include <array>
#include <cmath>
#include <cstring>

namespace hfvox::lib::detail {

double theta_minus_sin_cos(double theta) {
  if (std::fabs(theta) < kSeriesBelow) {
    const double phi = 2.0 * theta, p2 = phi * phi;
    double sum = kPhiMinusSinPhi[7];
    for (int i = 6; i >= 0; --i) sum = sum * p2 + kPhiMinusSinPhi[i];
    return 0.5 * phi * p2 * sum;
  }
  return theta - std::sin(theta) * std::cos(theta);
}

double cauchy_segment(const double* a, const double* u, double l, double s, const double* x) {
  if (s == 0.0) return l;
  const double dx = x[0] - a[0], dy = x[1] - a[1], dz = x[2] - a[2];
  const double t = dx * u[0] + dy * u[1] + dz * u[2];
  const double hx = dx - t * u[0], hy = dy - t * u[1], hz = dz - t * u[2];
  return cauchy_segment_at(t, hx * hx + hy * hy + hz * hz, l, s);
}

double cauchy_segment_at(double t, double h2, double l, double s) {
  if (s == 0.0) return l;
  const double s2 = s * s;
  const double P = 1.0 + s2 * h2;
  const double p = std::sqrt(P);
  const double X = P - s2 * t * (l - t);
  const double Y = s * l * p;
  const double r2 = X * X + Y * Y;
  const double theta = std::atan2(Y, X);
  const double w = std::fabs(theta) < kSeriesBelow ? theta_minus_sin_cos(theta) : theta - X * Y / r2;
  const double f = (w * r2 + 2.0 * P * Y) / (2.0 * P * s * p * r2);
  return std::isfinite(f) ? f : 0.0;
}

void prepare_segments(const double* begin, const double* end, const double* s, int n,
                      PreparedSegments* out) {
  out->n = n;
  out->padded = (n + 3) / 4 * 4;
  out->zero_length = false;
  out->data.assign(static_cast<size_t>(PreparedSegments::kFieldCount) * out->padded, 0.0);
  double* d = out->data.data();
  auto at = [&](PreparedSegments::Field f, int k) -> double& { return d[static_cast<size_t>(f) * out->padded + k]; };
  for (int k = 0; k < out->padded; ++k) {
    // Padding and zero-length segments: a harmless unit segment whose result is discarded.
    at(PreparedSegments::kUx, k) = 1.0;
    at(PreparedSegments::kL, k) = 1.0;
    at(PreparedSegments::kS, k) = 1.0;
  }
  for (int k = 0; k < n; ++k) {
    const double* a = begin + 3 * k;
    const double* b = end + 3 * k;
    const double ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
    const double l = std::sqrt(ex * ex + ey * ey + ez * ez);
    at(PreparedSegments::kAx, k) = a[0];
    at(PreparedSegments::kAy, k) = a[1];
    at(PreparedSegments::kAz, k) = a[2];
    if (!(l > 0.0) || !std::isfinite(l)) {
      out->zero_length = out->zero_length || !(l > 0.0);
      continue;
    }
    at(PreparedSegments::kUx, k) = ex / l;
    at(PreparedSegments::kUy, k) = ey / l;
    at(PreparedSegments::kUz, k) = ez / l;
    at(PreparedSegments::kL, k) = l;
    at(PreparedSegments::kS, k) = s[k];
    at(PreparedSegments::kActive, k) = 1.0;
  }
}

double cauchy_segments_scalar(const PreparedSegments& segs, const double* x) {
  double sum = 0.0;
  for (int k = 0; k < segs.n; ++k) {
    if (segs.row(PreparedSegments::kActive)[k] == 0.0) continue;
    const double a[3] = {segs.row(PreparedSegments::kAx)[k], segs.row(PreparedSegments::kAy)[k],
                         segs.row(PreparedSegments::kAz)[k]};
    const double u[3] = {segs.row(PreparedSegments::kUx)[k], segs.row(PreparedSegments::kUy)[k],
                         segs.row(PreparedSegments::kUz)[k]};
    sum += cauchy_segment(a, u, segs.row(PreparedSegments::kL)[k], segs.row(PreparedSegments::kS)[k], x);
  }
  return sum;
}

double cauchy_segments_avx2(const PreparedSegments& segs, const double* x) {
  return cauchy_segments_avx2_rows(segs.data.data(), segs.padded, x);
}

void cauchy_points(const PreparedSegments& segs, const double* px, const double* py, const double* pz,
                   int n, double* out, SimdLevel level) {
  switch (level) {
    case SimdLevel::Avx512:
      cauchy_points_avx512_rows(segs.data.data(), segs.padded, segs.n, px, py, pz, n, out);
      return;
    case SimdLevel::Avx2:
      cauchy_points_avx2_rows(segs.data.data(), segs.padded, segs.n, px, py, pz, n, out);
      return;
    case SimdLevel::Scalar:
      for (int i = 0; i < n; ++i) {
        const double x[3] = {px[i], py[i], pz[i]};
        out[i] = cauchy_segments_scalar(segs, x);
      }
      return;
  }
}

namespace {

using Kernel = double (*)(const PreparedSegments&, const double*);

Kernel pick_kernel() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return cauchy_segments_avx2;
  return cauchy_segments_scalar;
}

// A few recently used skeletons per thread, each with the values it was prepared from.
struct CacheEntry {
  std::vector<double> key;  // begin[0..3n), end[0..3n) (unless it continues begin), s[0..n)
  bool polyline = false;
  PreparedSegments segs;
};
constexpr int kCacheSize = 4;

bool key_matches(const CacheEntry& e, const double* begin, const double* end, const double* s,
                 int n, bool polyline) {
  if (e.segs.n != n || e.polyline != polyline || e.key.empty()) return false;
  const double* k = e.key.data();
  const size_t head = polyline ? 3 * static_cast<size_t>(n) + 3 : 3 * static_cast<size_t>(n);
  if (std::memcmp(k, begin, head * sizeof(double)) != 0) return false;
  k += head;
  if (!polyline) {
    if (std::memcmp(k, end, 3 * static_cast<size_t>(n) * sizeof(double)) != 0) return false;
    k += 3 * static_cast<size_t>(n);
  }
  return std::memcmp(k, s, static_cast<size_t>(n) * sizeof(double)) == 0;
}

const PreparedSegments& prepared(const double* begin, const double* end, const double* s, int n) {
  thread_local std::array<CacheEntry, kCacheSize> cache;
  thread_local int next = 0;
  const bool polyline = end == begin + 3;
  for (const CacheEntry& e : cache)
    if (key_matches(e, begin, end, s, n, polyline)) return e.segs;
  CacheEntry& e = cache[next];
  next = (next + 1) % kCacheSize;
  e.polyline = polyline;
  const size_t head = polyline ? 3 * static_cast<size_t>(n) + 3 : 3 * static_cast<size_t>(n);
  e.key.assign(begin, begin + head);
  if (!polyline) e.key.insert(e.key.end(), end, end + 3 * static_cast<size_t>(n));
  e.key.insert(e.key.end(), s, s + n);
  prepare_segments(begin, end, s, n, &e.segs);
  return e.segs;
}

}  // namespace

double cauchy_segments(const double* begin, const double* end, const double* s, int n,
                       const double* x, bool* zero_length) {
  static const Kernel kernel = pick_kernel();
  if (n <= 0) return 0.0;
  const PreparedSegments& segs = prepared(begin, end, s, n);
  if (segs.zero_length) *zero_length = true;
  return kernel(segs, x);
}

}  // namespace hfvox::lib::detail
