#include "stroke_grain.h"

#include <algorithm>
#include <cmath>

#include "stroke_keep.h"

namespace npr::detail {
namespace {

double lattice(std::int64_t i, std::int64_t j, std::uint64_t seed) {
  return unitInterval(mixBits(mixBits(seed ^ std::uint64_t(i)) ^ std::uint64_t(j) * 0x9e3779b97f4a7c15ull));
}

double smoothstep(double e0, double e1, double x) {
  const double s = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace

double paperGrain(double x, double y, double cell, std::uint64_t seed) {
  const double gx = x / cell, gy = y / cell;
  const double fx = std::floor(gx), fy = std::floor(gy);
  const auto i = std::int64_t(fx), j = std::int64_t(fy);
  const double sx = smoothstep(0.0, 1.0, gx - fx), sy = smoothstep(0.0, 1.0, gy - fy);
  const double top = lattice(i, j, seed) + sx * (lattice(i + 1, j, seed) - lattice(i, j, seed));
  const double bottom = lattice(i, j + 1, seed) + sx * (lattice(i + 1, j + 1, seed) - lattice(i, j + 1, seed));
  return top + sy * (bottom - top);
}

double pencilGrain(double x, double y, std::uint64_t seed) {
  const double g = 0.6 * paperGrain(x, y, 1.3, seed) + 0.4 * paperGrain(x, y, 3.1, seed + 1);
  return 0.3 + 0.7 * g;
}

double chalkGrain(double x, double y, std::uint64_t seed) {
  const double g = 0.7 * paperGrain(x, y, 2.6, seed + 2) + 0.3 * paperGrain(x, y, 1.1, seed + 3);
  return smoothstep(0.35, 0.6, g);
}

}  // namespace npr::detail
