// Bounds of a density over the cells of a uniform grid of its support box, computed once (at
// parse time) so that each ray can skip, cell by cell, the space where no level it still looks
// for can be: the empty-space rejection of the interval crossing finder (interval_crossings.h).
#ifndef NPR_DENSITY_BOUND_GRID_H
#define NPR_DENSITY_BOUND_GRID_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "npr/bounded_density.h"

namespace npr {

class DensityBoundGrid {
 public:
  static constexpr int kMaxCellsPerAxis = 256;

  // n^3 cells (1 <= n <= kMaxCellsPerAxis) over `support` (lo < hi on every axis, finite).
  // `densities` holds one density per building thread (at least one): cells are shared out
  // among as many threads; each cell's bound is that of its box (widened by a relative 1e-9 so
  // that a ray piece rounded past a face stays covered). Throws std::invalid_argument.
  DensityBoundGrid(const std::vector<BoundedDensity*>& densities, const Box3& support, int n);

  const Box3& support() const { return support_; }
  int cellsPerAxis() const { return n_; }
  const DensityBound& cell(int i, int j, int k) const {
    return cells_[(std::size_t(k) * std::size_t(n_) + std::size_t(j)) * std::size_t(n_) + std::size_t(i)];
  }

  // The pieces of the ray over [t0, t1] inside the support, cell by cell in ray order:
  // visit(ta, tb, bound) with ta < tb; the walk stops early when visit returns false.
  template <class Visit>
  void walk(const Ray& ray, double t0, double t1, Visit&& visit) const;

 private:
  Box3 support_;
  int n_ = 1;
  std::vector<DensityBound> cells_;
};

template <class Visit>
void DensityBoundGrid::walk(const Ray& ray, double t0, double t1, Visit&& visit) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  const double lo[3] = {support_.lo.x, support_.lo.y, support_.lo.z};
  const double hi[3] = {support_.hi.x, support_.hi.y, support_.hi.z};
  // Clip to the support (slabs).
  double ta = t0, tb = t1;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (!(o[a] >= lo[a] && o[a] <= hi[a])) return;
      continue;
    }
    double e0 = (lo[a] - o[a]) / d[a], e1 = (hi[a] - o[a]) / d[a];
    if (e0 > e1) std::swap(e0, e1);
    ta = std::max(ta, e0);
    tb = std::min(tb, e1);
  }
  if (!(tb > ta)) return;
  // 3-D DDA: u_a(t) = (o_a + t d_a - lo_a) / h_a is the position in cells along axis a.
  int c[3], step[3];
  double tNext[3], tDelta[3];
  for (int a = 0; a < 3; ++a) {
    const double h = (hi[a] - lo[a]) / double(n_);
    const double u = (o[a] + ta * d[a] - lo[a]) / h;
    step[a] = d[a] > 0 ? 1 : (d[a] < 0 ? -1 : 0);
    // the cell the ray enters at ta: on a face, the one on the side it travels to
    const double fl = std::floor(u);
    c[a] = std::clamp(int(fl) - (step[a] < 0 && u == fl ? 1 : 0), 0, n_ - 1);
    if (step[a] == 0) {
      tNext[a] = tDelta[a] = kInf;
      continue;
    }
    const double face = lo[a] + double(step[a] > 0 ? c[a] + 1 : c[a]) * h;
    tNext[a] = (face - o[a]) / d[a];
    tDelta[a] = h / std::fabs(d[a]);
  }
  double t = ta;
  while (t < tb) {
    const int a = tNext[0] <= tNext[1] ? (tNext[0] <= tNext[2] ? 0 : 2) : (tNext[1] <= tNext[2] ? 1 : 2);
    const double tEnd = std::min(tb, tNext[a]);
    if (tEnd > t && !visit(t, tEnd, cell(c[0], c[1], c[2]))) return;
    t = std::max(t, tEnd);
    c[a] += step[a];
    if (c[a] < 0 || c[a] >= n_) return;
    tNext[a] += tDelta[a];
  }
}

}  // namespace npr

#endif
