// The grid of density bounds (density_bound_grid.h): one bound per cell, built by as many
// threads as densities are given, each taking whole z-slices in turn.
#include "npr/density_bound_grid.h"

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>

namespace npr {

namespace {

// A cell's box, widened on each side by a relative 1e-9 of its size.
Box3 cellBox(const Box3& s, int n, int i, int j, int k) {
  const double idx[3] = {double(i), double(j), double(k)};
  const double lo[3] = {s.lo.x, s.lo.y, s.lo.z}, hi[3] = {s.hi.x, s.hi.y, s.hi.z};
  double bl[3], bh[3];
  for (int a = 0; a < 3; ++a) {
    const double h = (hi[a] - lo[a]) / double(n);
    bl[a] = lo[a] + idx[a] * h - 1e-9 * h;
    bh[a] = lo[a] + (idx[a] + 1.0) * h + 1e-9 * h;
  }
  return {{bl[0], bl[1], bl[2]}, {bh[0], bh[1], bh[2]}};
}

}  // namespace

DensityBoundGrid::DensityBoundGrid(const std::vector<BoundedDensity*>& densities, const Box3& support,
                                   int n)
    : support_(support), n_(n) {
  if (densities.empty()) throw std::invalid_argument("DensityBoundGrid needs at least one density");
  for (BoundedDensity* d : densities)
    if (!d) throw std::invalid_argument("DensityBoundGrid: a density is missing");
  if (n < 1 || n > kMaxCellsPerAxis)
    throw std::invalid_argument("DensityBoundGrid: " + std::to_string(n) + " cells per axis, expected 1.." +
                                std::to_string(kMaxCellsPerAxis));
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(support.lo[a]) || !std::isfinite(support.hi[a]) || !(support.lo[a] < support.hi[a]))
      throw std::invalid_argument("DensityBoundGrid: the support box is empty or not finite");
  cells_.resize(std::size_t(n) * std::size_t(n) * std::size_t(n));
  std::atomic<int> nextSlice{0};
  auto work = [&](BoundedDensity& d) {
    for (int k; (k = nextSlice.fetch_add(1)) < n;)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          cells_[(std::size_t(k) * std::size_t(n) + std::size_t(j)) * std::size_t(n) + std::size_t(i)] =
              d.bound(cellBox(support, n, i, j, k));
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < densities.size(); ++t) helpers.emplace_back(work, std::ref(*densities[t]));
  work(*densities[0]);
  for (std::thread& h : helpers) h.join();
}

}  // namespace npr
