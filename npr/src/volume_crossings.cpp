// Exact and sampled threshold crossings in voxel volumes (see threshold_crossings.h). The
// exact search is cell_search.h's, over this volume's cells (axis_grid.h) with a min/max
// pyramid of 4^L-cell blocks built here from the samples each block's cells use.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "axis_grid.h"
#include "cell_polynomial.h"
#include "cell_search.h"
#include "npr/threshold_crossings.h"

namespace npr {

using detail::AxisGrid;
using detail::BoundLevel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBlockLog2 = 2;  // min/max blocks of 4^L cells per axis at level L

}  // namespace

struct VolumeCrossingFinder::Impl {
  const Volume* vol = nullptr;
  Interpolation mode = Interpolation::Trilinear;
  AxisGrid grid[3];
  detail::CellPolynomial poly{Interpolation::Trilinear};
  bool stockFloat = false;  // stock tricubic feeds float-rounded samples to its kernel
  std::vector<BoundLevel> levels;  // levels[0] = blocks of 4^1 cells, ...

  double sampleValue(std::size_t n) const {
    const double d = vol->density(n);
    return stockFloat ? double(float(d)) : d;
  }

  void build();
  CrossingResult exact(const Ray& ray, double t0, double t1, const double* T, int count,
                       const CrossingOptions& opt) const;
  CrossingResult sampled(const Ray& ray, double t0, double t1, const double* T, int count,
                         const CrossingOptions& opt) const;

  // The volume's cells as cell_search.h walks them.
  struct Cells {
    const Impl& impl;
    const AxisGrid& axis(int a) const { return impl.grid[a]; }
    const detail::CellPolynomial& polynomial() const { return impl.poly; }
    const std::vector<BoundLevel>& levels() const { return impl.levels; }
    double density(const Vec3& p) const { return lookupDensity(*impl.vol, impl.mode, p); }
    void gather(const long c[3], double S[4][4][4], double& smin, double& smax) const {
      const int m = impl.poly.stencil();
      const std::size_t nx = std::size_t(impl.grid[0].n), ny = std::size_t(impl.grid[1].n);
      std::size_t idx[3][4];
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < m; ++i) idx[a][i] = impl.grid[a].sample(c[a], detail::stencilOffset(impl.mode, i));
      for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j) {
          const std::size_t base = (idx[2][k] * ny + idx[1][j]) * nx;
          for (int i = 0; i < m; ++i) {
            const double v = impl.sampleValue(base + idx[0][i]);
            S[k][j][i] = v;
            smin = v < smin ? v : smin;
            smax = v > smax ? v : smax;
          }
        }
    }
  };
};

void VolumeCrossingFinder::Impl::build() {
  const int ns[3] = {vol->nx(), vol->ny(), vol->nz()};
  for (int a = 0; a < 3; ++a) grid[a] = detail::makeAxisGrid(vol->kind(), vol->cyclic(), mode, ns[a]);
  poly = detail::CellPolynomial(mode);
  const int m = poly.stencil();
  stockFloat = vol->kind() == Df3Kind::Stock && mode == Interpolation::Tricubic;

  // Level 1: for each block, the samples its cells' stencils touch form a product of three
  // per-axis index sets; the bound is the polynomial bound of their min and max.
  BoundLevel l1;
  l1.shift = kBlockLog2;
  const long bs = 1L << kBlockLog2;
  std::vector<std::vector<std::size_t>> sets[3];
  for (int a = 0; a < 3; ++a) {
    const long cells = grid[a].cellCount();
    l1.dims[a] = (cells + bs - 1) / bs;
    sets[a].resize(std::size_t(l1.dims[a]));
    for (long b = 0; b < l1.dims[a]; ++b) {
      auto& s = sets[a][std::size_t(b)];
      for (long mm = b * bs; mm < std::min(cells, (b + 1) * bs); ++mm) {
        const long c = grid[a].periodic ? mm : grid[a].cmin + mm;
        for (int i = 0; i < m; ++i) s.push_back(grid[a].sample(c, detail::stencilOffset(mode, i)));
      }
      std::sort(s.begin(), s.end());
      s.erase(std::unique(s.begin(), s.end()), s.end());
    }
  }
  const std::size_t nx = std::size_t(ns[0]), ny = std::size_t(ns[1]);
  l1.maxBound.resize(std::size_t(l1.dims[0] * l1.dims[1] * l1.dims[2]));
  for (long bz = 0; bz < l1.dims[2]; ++bz)
    for (long by = 0; by < l1.dims[1]; ++by)
      for (long bx = 0; bx < l1.dims[0]; ++bx) {
        double lo = kInf, hi = -kInf;
        for (std::size_t kz : sets[2][std::size_t(bz)])
          for (std::size_t ky : sets[1][std::size_t(by)]) {
            const std::size_t base = (kz * ny + ky) * nx;
            for (std::size_t kx : sets[0][std::size_t(bx)]) {
              const double v = sampleValue(base + kx);
              lo = v < lo ? v : lo;
              hi = v > hi ? v : hi;
            }
          }
        l1.maxBound[std::size_t((bz * l1.dims[1] + by) * l1.dims[0] + bx)] = poly.bound(lo, hi) + detail::kBoundMargin;
      }
  levels.push_back(std::move(l1));
  detail::addCoarserLevels(levels, kBlockLog2);
}

CrossingResult VolumeCrossingFinder::Impl::sampled(const Ray& ray, double t0, double t1,
                                                   const double* T, int count,
                                                   const CrossingOptions& opt) const {
  return detail::sampledCrossings([this](const Vec3& p) { return lookupDensity(*vol, mode, p); },
                                  ray, t0, t1, T, count, opt);
}

CrossingResult VolumeCrossingFinder::Impl::exact(const Ray& ray, double t0, double t1,
                                                 const double* T, int count,
                                                 const CrossingOptions& opt) const {
  CrossingResult r;
  // Densities are >= 0 everywhere (also outside the data), so these are reached at once.
  detail::reachLevelsAt(0.0, t0, T, count, std::max(0.0, opt.reachTolerance), r);
  if (r.level == count && !opt.exactMaxDensity) return r;

  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  // Clip the segment to the data's domain [0,1)^3 on non-periodic axes (density 0 outside).
  double ta = t0, tb = t1;
  for (int a = 0; a < 3; ++a) {
    if (grid[a].periodic) continue;
    if (d[a] == 0.0) {
      if (!(o[a] >= 0.0 && o[a] < 1.0)) return r;
      continue;
    }
    double e0 = (0.0 - o[a]) / d[a], e1 = (1.0 - o[a]) / d[a];
    if (e0 > e1) std::swap(e0, e1);
    ta = std::max(ta, e0);
    tb = std::min(tb, e1);
  }
  if (!(tb > ta)) return r;
  Cells cells{*this};
  detail::searchCells(cells, ray, ta, tb, t1 - t0, T, count, opt, r);
  return r;
}

std::string validateThresholds(const double* thresholds, int count) {
  if (count < 1) return "no thresholds given";
  if (count > kMaxThresholdLevels)
    return std::to_string(count) + " thresholds given, at most " +
           std::to_string(kMaxThresholdLevels) + " are supported";
  for (int k = 0; k < count; ++k) {
    if (!std::isfinite(thresholds[k]))
      return "threshold " + std::to_string(k + 1) + " is not a finite number";
    if (k > 0 && !(thresholds[k] > thresholds[k - 1]))
      return "threshold " + std::to_string(k + 1) + " (" + std::to_string(thresholds[k]) +
             ") is not greater than threshold " + std::to_string(k) + " (" +
             std::to_string(thresholds[k - 1]) + "): thresholds must increase strictly";
  }
  return {};
}

VolumeCrossingFinder::VolumeCrossingFinder(std::shared_ptr<const Volume> volume, Interpolation mode)
    : volume_(std::move(volume)), mode_(mode), impl_(new Impl) {
  if (!volume_ || volume_->sampleCount() == 0)
    throw std::invalid_argument("VolumeCrossingFinder needs a non-empty volume");
  impl_->vol = volume_.get();
  impl_->mode = mode;
  impl_->build();
}

VolumeCrossingFinder::~VolumeCrossingFinder() = default;

CrossingResult VolumeCrossingFinder::find(const Ray& ray, double t0, double t1,
                                          const double* thresholds, int count,
                                          const CrossingOptions& options) const noexcept {
  if (!detail::isSearchable(ray, t0, t1, thresholds, count)) return CrossingResult();
  if (options.method == CrossingMethod::Sampled)
    return impl_->sampled(ray, t0, t1, thresholds, count, options);
  return impl_->exact(ray, t0, t1, thresholds, count, options);
}

}  // namespace npr
