#include "npr/density_lipschitz.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "axis_grid.h"

namespace npr {
namespace {

// max |s[sample(c, 1)] - s[sample(c, 0)]| along axis a over every cell c and every line.
double largestStep(const Volume& v, const detail::AxisGrid& g, int a) {
  const int n[3] = {v.nx(), v.ny(), v.nz()};
  const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * std::size_t(n[1])};
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  const long first = g.periodic ? 0 : g.cmin, last = g.periodic ? g.n - 1 : g.cmax;
  double largest = 0;
  for (int k = 0; k < n[c]; ++k)
    for (int j = 0; j < n[b]; ++j) {
      const std::size_t line = std::size_t(j) * stride[b] + std::size_t(k) * stride[c];
      for (long cell = first; cell <= last; ++cell) {
        const double d0 = v.density(line + g.sample(cell, 0) * stride[a]);
        const double d1 = v.density(line + g.sample(cell, 1) * stride[a]);
        const double step = std::fabs(d1 - d0);
        if (std::isnan(step)) return step;
        largest = std::max(largest, step);
      }
    }
  return largest;
}

}  // namespace

std::optional<Vec3> lipschitzBound(const Volume& volume, Interpolation mode) {
  if (mode != Interpolation::Trilinear || volume.sampleCount() == 0) return std::nullopt;
  const int n[3] = {volume.nx(), volume.ny(), volume.nz()};
  double L[3];
  for (int a = 0; a < 3; ++a) {
    const detail::AxisGrid g = detail::makeAxisGrid(volume.kind(), volume.cyclic(), mode, n[a]);
    L[a] = double(g.n) * largestStep(volume, g, a);
    if (!std::isfinite(L[a])) return std::nullopt;
  }
  return Vec3{L[0], L[1], L[2]};
}

double spreadBound(const Vec3& L, const Vec3& right, const Vec3& below) {
  auto change = [&L](const Vec3& o) { return L.x * std::fabs(o.x) + L.y * std::fabs(o.y) + L.z * std::fabs(o.z); };
  // a relative margin for the rounding of the offsets and of the densities compared
  return 0.5 * (change(right) + change(below)) * (1.0 + 1e-9) + 1e-12;
}

}  // namespace npr
