// The library's deterministic noise: lattice gradient noise (Perlin 1985, the variant of Ebert et
// al., "Texturing and Modeling", which the original HyperFun library uses in hfA_NoiseP and
// hfA_Turbulence), with its tables made from a 64-bit seed instead of the C library's rand().
//
// Exactly what is computed:
//
// Tables, from the seed. A SplitMix64 stream: state = seed; for each draw
//     state += 0x9E3779B97F4A7C15; z = state;
//     z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9; z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
//     draw = z ^ (z >> 31).
//   1. 256 unit gradients G[0..255], in order. For each: draw three coordinates
//      c = (draw >> 11) * 2^-53 * 2 - 1 (uniform in [-1, 1)) and accept the vector when
//      1e-4 < |c|^2 <= 1 (rejection sampling: directions uniform on the sphere), then divide it
//      by its length.
//   2. A permutation P of 0..255: start from the identity and, for i = 255 down to 1, swap
//      P[i] with P[draw mod (i + 1)] (Fisher-Yates).
//   Both tables are repeated once (index k and k + 256 hold the same entry), as in the original.
//
// Noise g(x, y, z):
//   for each axis: i = floor(v) reduced to 0..255 (exactly, for any finite v), and the offset
//   r = v - floor(v) in [0, 1) (exact in double, so large coordinates such as 1e7 keep their
//   fractional part); the cell's corners are i and (i + 1) & 255 on each axis.
//   For the corner (cx, cy, cz) in {0, 1}^3 the gradient index is
//       P[P[P[ix + cx] + iy + cy] + iz + cz]        (ix + cx etc. taken & 255)
//   and its contribution is G[index] . (rx - cx, ry - cy, rz - cz).
//   The eight contributions are blended trilinearly with the weights s(r) = r^2 (3 - 2 r), the
//   original's s-curve, then scaled by 2 / sqrt(3), the largest magnitude 3-D gradient noise with
//   unit gradients reaches (at a cell centre, every gradient pointing at it), and clamped to
//   [-1, 1] against rounding. So g is continuous, in [-1, 1], and exactly 0 at lattice points.
//
// Turbulence (hfA_Turbulence, the original's formula, and the thesis's section 4.1):
//   t(x, freq) = sum over f = freq, freq/2, freq/4, ... while f >= 1 of |2 u(f x) - 1| / f,
//   where u = (1 + g) / 2 is the noise mapped to [0, 1], so each term is |g(f x)| / f. The
//   original applied |2 noise - 1| to a noise that is not in [0, 1]; we give the term the noise it
//   assumes. For 1 <= freq < 2 (the thesis's 1.5 and 1.05) this is one octave and t lies in
//   [0, 1/freq], inside [0, 1]; for freq < 1 there are no octaves and t = 0, as in the original.
#pragma once

#include <array>
#include <cstdint>

#include "lib/simd_level.h"

namespace hfvox::lib {

namespace detail {

// The tables in the form the AVX-512 kernel gathers from: 32-bit permutation entries and the
// gradients' coordinates in separate rows (512 entries each, repeated as above).
struct NoiseRows {
  const std::int32_t* perm;
  const double* gx;
  const double* gy;
  const double* gz;
};

// turbulence_points for AVX-512 (noise_avx512.cpp), freq finite: eight points per vector, the
// same operations in the same order as the scalar code, so the same values bit for bit.
void turbulence_avx512(const NoiseRows& rows, const double* px, const double* py, const double* pz,
                       double freq, int n, double* out);

}  // namespace detail

class NoiseTables {
 public:
  static constexpr std::uint64_t kDefaultSeed = 1;

  explicit NoiseTables(std::uint64_t seed = kDefaultSeed);

  std::uint64_t seed() const { return seed_; }

  // g(x, y, z) above: continuous, in [-1, 1], 0 at lattice points.
  double gradient_noise(double x, double y, double z) const;

  struct Gradient {
    double x, y, z;
  };
  // The gradients at the corners of the lattice cell whose lowest corner is (fx, fy, fz)
  // (whole numbers, e.g. floor(x)), as gradient_noise picks them: corner (cx, cy, cz) in
  // out[cx + 2 cy + 4 cz]. For bounds of g over a box (lib/interval/noise.cpp).
  void cell_gradients(double fx, double fy, double fz, Gradient out[8]) const;

  // t(p, freq) above, p a 3-D point.
  double turbulence(const double* p, double freq) const;

  // turbulence at n points, point i at (px[i], py[i], pz[i]), into out[0..n): the same values
  // as turbulence(), eight points at a time at level Avx512 (a supported level; Avx2 runs the
  // scalar code).
  void turbulence_points(const double* px, const double* py, const double* pz, double freq, int n,
                         double* out, detail::SimdLevel level) const;

 private:
  std::uint64_t seed_;
  std::array<std::uint16_t, 512> perm_{};
  std::array<Gradient, 512> grad_{};
  // The same tables as NoiseRows (for the vector kernels).
  std::array<std::int32_t, 512> perm32_{};
  std::array<double, 512> gx_{}, gy_{}, gz_{};
};

}  // namespace hfvox::lib
