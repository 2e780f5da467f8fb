#include "lib/noise.h"

#include <algorithm>
#include <cmath>

namespace hfvox::lib {

namespace {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [-1, 1).
  double symmetric_unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53 * 2.0 - 1.0; }

 private:
  std::uint64_t state_;
};

// floor(v) mod 256 for any finite v, without integer overflow: fl / 256 and its floor are exact,
// so the difference is an exact integer in [0, 256).
inline int lattice_index(double fl) {
  return static_cast<int>(fl - 256.0 * std::floor(fl * (1.0 / 256.0)));
}

inline double s_curve(double t) { return t * t * (3.0 - 2.0 * t); }
inline double lerp(double t, double a, double b) { return a + t * (b - a); }

// 2/sqrt(3): maps the bound sqrt(3)/2 of unit-gradient 3-D noise to 1.
constexpr double kNoiseScale = 1.1547005383792515290;

}  // namespace

NoiseTables::NoiseTables(std::uint64_t seed) : seed_(seed) {
  SplitMix64 rng(seed);
  for (int i = 0; i < 256; ++i) {
    double x, y, z, n2;
    do {
      x = rng.symmetric_unit();
      y = rng.symmetric_unit();
      z = rng.symmetric_unit();
      n2 = x * x + y * y + z * z;
    } while (!(n2 > 1e-4 && n2 <= 1.0));
    const double inv = 1.0 / std::sqrt(n2);
    grad_[i] = {x * inv, y * inv, z * inv};
  }
  for (int i = 0; i < 256; ++i) perm_[i] = static_cast<std::uint16_t>(i);
  for (int i = 255; i >= 1; --i) {
    const int j = static_cast<int>(rng.next() % static_cast<std::uint64_t>(i + 1));
    std::swap(perm_[i], perm_[j]);
  }
  for (int i = 0; i < 256; ++i) {
    perm_[256 + i] = perm_[i];
    grad_[256 + i] = grad_[i];
  }
  for (int i = 0; i < 512; ++i) {
    perm32_[i] = perm_[i];
    gx_[i] = grad_[i].x;
    gy_[i] = grad_[i].y;
    gz_[i] = grad_[i].z;
  }
}

double NoiseTables::gradient_noise(double x, double y, double z) const {
  // Infinite or NaN coordinates (e.g. a huge point times a frequency) have no lattice cell.
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return 0.0;
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int bx0 = lattice_index(fx), by0 = lattice_index(fy), bz0 = lattice_index(fz);
  const int bx1 = (bx0 + 1) & 255, by1 = (by0 + 1) & 255, bz1 = (bz0 + 1) & 255;
  const double rx0 = x - fx, ry0 = y - fy, rz0 = z - fz;
  const double rx1 = rx0 - 1.0, ry1 = ry0 - 1.0, rz1 = rz0 - 1.0;

  const int i = perm_[bx0], j = perm_[bx1];
  const int b00 = perm_[i + by0], b10 = perm_[j + by0];
  const int b01 = perm_[i + by1], b11 = perm_[j + by1];

  const double sx = s_curve(rx0), sy = s_curve(ry0), sz = s_curve(rz0);
  auto dot = [this](int k, double a, double b, double c) {
    const Gradient& g = grad_[k];
    return a * g.x + b * g.y + c * g.z;
  };

  const double c0 = lerp(sy, lerp(sx, dot(b00 + bz0, rx0, ry0, rz0), dot(b10 + bz0, rx1, ry0, rz0)),
                         lerp(sx, dot(b01 + bz0, rx0, ry1, rz0), dot(b11 + bz0, rx1, ry1, rz0)));
  const double c1 = lerp(sy, lerp(sx, dot(b00 + bz1, rx0, ry0, rz1), dot(b10 + bz1, rx1, ry0, rz1)),
                         lerp(sx, dot(b01 + bz1, rx0, ry1, rz1), dot(b11 + bz1, rx1, ry1, rz1)));
  return std::clamp(lerp(sz, c0, c1) * kNoiseScale, -1.0, 1.0);
}

void NoiseTables::cell_gradients(double fx, double fy, double fz, Gradient out[8]) const {
  const int bx0 = lattice_index(fx), by0 = lattice_index(fy), bz0 = lattice_index(fz);
  const int bx1 = (bx0 + 1) & 255, by1 = (by0 + 1) & 255, bz1 = (bz0 + 1) & 255;
  const int i = perm_[bx0], j = perm_[bx1];
  const int row[4] = {perm_[i + by0], perm_[j + by0], perm_[i + by1], perm_[j + by1]};  // (cx, cy) = 00, 10, 01, 11
  for (int c = 0; c < 4; ++c) {
    out[c] = grad_[row[c] + bz0];
    out[c + 4] = grad_[row[c] + bz1];
  }
}

double NoiseTables::turbulence(const double* p, double freq) const {
  double t = 0.0;
  // The original halves freq until it drops below 1; a NaN or infinite freq gives no octaves.
  if (!std::isfinite(freq)) return 0.0;
  for (; freq >= 1.0; freq *= 0.5) {
    t += std::fabs(gradient_noise(p[0] * freq, p[1] * freq, p[2] * freq)) / freq;
  }
  return t;
}

void NoiseTables::turbulence_points(const double* px, const double* py, const double* pz, double freq, int n,
                                    double* out, detail::SimdLevel level) const {
  if (level == detail::SimdLevel::Avx512 && std::isfinite(freq)) {
    detail::turbulence_avx512({perm32_.data(), gx_.data(), gy_.data(), gz_.data()}, px, py, pz, freq, n, out);
    return;
  }
  for (int i = 0; i < n; ++i) {
    const double p[3] = {px[i], py[i], pz[i]};
    out[i] = turbulence(p, freq);
  }
}

}  // namespace hfvox::lib
