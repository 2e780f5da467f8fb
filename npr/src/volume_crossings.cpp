// Exact and sampled threshold crossings in voxel volumes (see threshold_crossings.h).
//
// Along the ray, inside one cell, each axis's fraction is affine in the cell-local parameter
// s in [0,1]: f_a(s) = f_a0 + (f_a1 - f_a0) s, with f_a0, f_a1 the fractions where the ray
// enters and leaves the cell. The interpolant is a tensor product
//     d(s) = sum_{i,j,k} S_ijk  w_i(f_x(s)) w_j(f_y(s)) w_k(f_z(s))
// with per-axis weights of degree p (nearest p = 0: w = 1; trilinear p = 1: w_0 = 1-f,
// w_1 = f; tricubic p = 3: Catmull-Rom, catmull_rom.h). Each composed weight w_i(f_a(s)) is a
// polynomial of degree p in s, with Bernstein coefficients W_a[i][q] (q = 0..p) given by its
// blossom at (f_a0 repeated p-q times, f_a1 repeated q times):
//     p = 1:  W[i] = ( w_i(f0), w_i(f1) )
//     p = 3:  g(x) = a0 + a1 x + a2 x^2 + a3 x^3  ->
//             W[0] = g(f0),                W[3] = g(f1),
//             W[1] = a0 + a1 (2f0+f1)/3 + a2 (f0^2+2 f0 f1)/3 + a3 f0^2 f1,
//             W[2] = a0 + a1 (f0+2f1)/3 + a2 (2 f0 f1+f1^2)/3 + a3 f0 f1^2.
// The product of three degree-p Bernstein polynomials has degree 3p and coefficients
//     b_m = sum_{qx+qy+qz=m} C(p,qx) C(p,qy) C(p,qz) / C(3p,m) * T[qx][qy][qz],
//     T[qx][qy][qz] = sum_{i,j,k} S_ijk W_x[i][qx] W_y[j][qy] W_z[k][qz]
// (trilinear: a cubic, whose b_1, b_2 are the averages of the three "mixed corner" values;
// tricubic: degree 9). bernstein.h then finds the first s where d(s) reaches a threshold.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "axis_grid.h"
#include "bernstein.h"
#include "catmull_rom.h"
#include "npr/threshold_crossings.h"

namespace npr {

using detail::AxisGrid;
using detail::Bernstein;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBlockLog2 = 2;  // min/max blocks of 4^L cells per axis at level L
constexpr double kBoundMargin = 1e-12;

double binomial(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * double(n - k + i) / double(i);
  return r;
}

double clamp01(double f) { return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f); }

}  // namespace

struct VolumeCrossingFinder::Impl {
  const Volume* vol = nullptr;
  Interpolation mode = Interpolation::Trilinear;
  AxisGrid grid[3];
  int m = 1;       // stencil samples per axis
  int p = 0;       // polynomial degree per axis
  bool stockFloat = false;  // stock tricubic feeds float-rounded samples to its kernel
  double productWeight[4][4][4];  // C(p,qx)C(p,qy)C(p,qz)/C(3p,qx+qy+qz)

  struct Level {
    int shift = 0;  // log2 of the block size in cells
    long dims[3] = {1, 1, 1};
    std::vector<double> maxBound;
    double at(long bx, long by, long bz) const {
      return maxBound[std::size_t((bz * dims[1] + by) * dims[0] + bx)];
    }
  };
  std::vector<Level> levels;  // levels[0] = blocks of 4^1 cells, ...

  double sampleValue(std::size_t n) const {
    const double d = vol->density(n);
    return stockFloat ? double(float(d)) : d;
  }

  void build();
  CrossingResult exact(const Ray& ray, double t0, double t1, const double* T, int count,
                       const CrossingOptions& opt) const;
  CrossingResult sampled(const Ray& ray, double t0, double t1, const double* T, int count,
                         const CrossingOptions& opt) const;
};

void VolumeCrossingFinder::Impl::build() {
  const int ns[3] = {vol->nx(), vol->ny(), vol->nz()};
  for (int a = 0; a < 3; ++a) grid[a] = detail::makeAxisGrid(vol->kind(), vol->cyclic(), mode, ns[a]);
  m = detail::stencilSize(mode);
  p = mode == Interpolation::Nearest ? 0 : (mode == Interpolation::Trilinear ? 1 : 3);
  stockFloat = vol->kind() == Df3Kind::Stock && mode == Interpolation::Tricubic;
  for (int x = 0; x <= p; ++x)
    for (int y = 0; y <= p; ++y)
      for (int z = 0; z <= p; ++z)
        productWeight[x][y][z] = binomial(p, x) * binomial(p, y) * binomial(p, z) /
                                 binomial(3 * p, x + y + z);

  // Level 1: for each block, the samples its cells' stencils touch form a product of three
  // per-axis index sets; the bound is their max (nearest, trilinear: convex combinations) or
  // max + kTricubicOvershoot (max - min) (tricubic, see density_lookup.h).
  Level l1;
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
        double bound = hi;
        if (mode == Interpolation::Tricubic) bound += kTricubicOvershoot * (hi - lo);
        l1.maxBound[std::size_t((bz * l1.dims[1] + by) * l1.dims[0] + bx)] = bound + kBoundMargin;
      }
  levels.push_back(std::move(l1));
  // Coarser levels: max of the children, until one block covers everything.
  while (levels.back().dims[0] > 1 || levels.back().dims[1] > 1 || levels.back().dims[2] > 1) {
    const Level& f = levels.back();
    Level c;
    c.shift = f.shift + kBlockLog2;
    for (int a = 0; a < 3; ++a) c.dims[a] = (f.dims[a] + bs - 1) / bs;
    c.maxBound.assign(std::size_t(c.dims[0] * c.dims[1] * c.dims[2]), -kInf);
    for (long z = 0; z < f.dims[2]; ++z)
      for (long y = 0; y < f.dims[1]; ++y)
        for (long x = 0; x < f.dims[0]; ++x) {
          double& dst = c.maxBound[std::size_t(((z / bs) * c.dims[1] + y / bs) * c.dims[0] + x / bs)];
          dst = std::max(dst, f.at(x, y, z));
        }
    levels.push_back(std::move(c));
  }
}

CrossingResult VolumeCrossingFinder::Impl::sampled(const Ray& ray, double t0, double t1,
                                                   const double* T, int count,
                                                   const CrossingOptions& opt) const {
  // The thesis's fixed-interval search: N samples at the interval midpoints.
  CrossingResult r;
  const int n = std::max(1, opt.samples);
  const double dt = (t1 - t0) / double(n);
  r.maxDensity = 0;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (double(i) + 0.5) * dt;
    const double d = lookupDensity(*vol, mode, ray.at(t));
    if (d > r.maxDensity) {
      r.maxDensity = d;
      r.maxDepth = t;
    }
    while (r.level < count && d >= T[r.level]) r.firstCrossing[std::size_t(r.level++)] = t;
    if (r.level == count) break;
  }
  return r;
}

CrossingResult VolumeCrossingFinder::Impl::exact(const Ray& ray, double t0, double t1,
                                                 const double* T, int count,
                                                 const CrossingOptions& opt) const {
  CrossingResult r;
  const double reachTol = std::max(0.0, opt.reachTolerance);
  const bool wantMax = opt.exactMaxDensity;
  // Windows [Tk - w, Tk + w] in which the maximum is wanted exactly (maxWindow).
  const double window = wantMax ? 0.0 : std::max(0.0, opt.maxWindow);
  // How exactly the maximum is wanted: blocks that cannot raise it by more than `slack` are
  // skipped, and a cell's maximum is found to `maxTol`.
  const double slack = std::max(0.0, opt.maxTolerance), maxTol = std::max(slack, 1e-12);
  auto meetsWindow = [&](double lo, double hi) {  // does (lo, hi] meet a window?
    for (int k = 0; k < count && window > 0; ++k)
      if (hi >= T[k] - window && lo < T[k] + window) return true;
    return false;
  };
  // Densities are >= 0 everywhere (also outside the data), so these are reached at once.
  while (r.level < count && T[r.level] - reachTol <= 0.0) r.firstCrossing[std::size_t(r.level++)] = t0;
  if (r.level == count && !wantMax && window == 0) return r;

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

  const double segLen = t1 - t0;
  const double tolT = std::max(opt.tolerance, 1e-15) * segLen;
  double U0[3], dU[3];
  int step[3];
  for (int a = 0; a < 3; ++a) {
    U0[a] = o[a] * double(grid[a].n) - grid[a].shift;
    dU[a] = d[a] * double(grid[a].n);
    step[a] = dU[a] > 0 ? 1 : (dU[a] < 0 ? -1 : 0);
  }
  // The cell containing u(t) on the side the ray travels to.
  auto cellAt = [&](int a, double t) {
    const double u = U0[a] + t * dU[a];
    const double fl = std::floor(u);
    long c = long(fl);
    if (step[a] < 0 && u == fl) --c;
    return c;
  };
  auto boundary = [&](int a, long c) {
    if (step[a] > 0) return (double(c + 1) - U0[a]) / dU[a];
    if (step[a] < 0) return (double(c) - U0[a]) / dU[a];
    return kInf;
  };
  auto inDomain = [&](int a, long c) {
    return grid[a].periodic || (c >= grid[a].cmin && c <= grid[a].cmax);
  };

  long c[3];
  double tNext[3];
  bool fixedStart[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = cellAt(a, ta);
    if (!grid[a].periodic) c[a] = std::clamp(c[a], grid[a].cmin, grid[a].cmax);
    tNext[a] = boundary(a, c[a]);
    fixedStart[a] = false;
  }
  double runningMax = 0, runningMaxAt = std::numeric_limits<double>::quiet_NaN();
  auto noteValue = [&](double value, double t) {
    if (value > runningMax) {
      runningMax = value;
      runningMaxAt = t;
    }
  };
  // Nearest is piecewise constant: the pieces are the open cell intervals along the ray, and
  // the segment's end points can belong to a cell the ray only touches there (e.g. t1 exactly
  // on a face). Looking them up as well keeps "max over [t0, t1]" closed.
  auto reachAtPoint = [&](double t) {
    if (mode != Interpolation::Nearest || r.level >= count) return;
    const double dp = lookupDensity(*vol, mode, ray.at(t));
    noteValue(dp, t);
    while (r.level < count && dp >= T[r.level] - reachTol) r.firstCrossing[std::size_t(r.level++)] = t;
  };
  auto finish = [&]() {
    reachAtPoint(tb);
    if (runningMax > r.maxDensity) {
      r.maxDensity = runningMax;
      r.maxDepth = runningMaxAt;
    }
    return r;
  };
  reachAtPoint(ta);
  auto skippable = [&](double bound) {
    if (r.level < count && bound >= T[r.level] - reachTol) return false;
    if (window > 0) return !(bound > runningMax + slack && meetsWindow(runningMax, bound));
    if (r.level < count) return !wantMax || bound <= runningMax + slack;
    return bound <= runningMax + slack;  // only searching for the maximum now
  };
  // Nothing left to find: every level reached and the maximum above the last window.
  auto done = [&]() {
    return r.level == count && !wantMax && (window == 0 || runningMax >= T[count - 1] + window);
  };

  const std::size_t nx = std::size_t(grid[0].n), ny = std::size_t(grid[1].n);
  const int topLevel = int(levels.size());
  double tc = ta;
  while (true) {
    // Skip the largest block around the current cell whose bound excludes what we look for.
    bool skipped = false;
    for (int L = topLevel - 1; L >= 0 && !skipped; --L) {
      const Level& lv = levels[std::size_t(L)];
      long mIdx[3], b[3];
      for (int a = 0; a < 3; ++a) {
        mIdx[a] = grid[a].stored(c[a]);
        b[a] = mIdx[a] >> lv.shift;
      }
      if (!skippable(lv.at(b[0], b[1], b[2]))) continue;
      long lo[3], hi[3];
      double tExit = tb;
      double tAxis[3];
      for (int a = 0; a < 3; ++a) {
        const long first = b[a] << lv.shift;
        const long last = std::min(grid[a].cellCount(), (b[a] + 1) << lv.shift) - 1;
        lo[a] = c[a] - (mIdx[a] - first);
        hi[a] = lo[a] + (last - first);
        tAxis[a] = step[a] > 0 ? boundary(a, hi[a]) : (step[a] < 0 ? boundary(a, lo[a]) : kInf);
        tExit = std::min(tExit, tAxis[a]);
      }
      if (tExit >= tb) return finish();
      for (int a = 0; a < 3; ++a) {
        if (step[a] != 0 && tAxis[a] <= tExit) {
          c[a] = step[a] > 0 ? hi[a] + 1 : lo[a] - 1;
          fixedStart[a] = true;
        } else {
          c[a] = std::clamp(cellAt(a, tExit), lo[a], hi[a]);
          fixedStart[a] = false;
        }
        if (!inDomain(a, c[a])) return finish();
        tNext[a] = boundary(a, c[a]);
      }
      tc = std::max(tc, tExit);
      skipped = true;
    }
    if (skipped) continue;

    double tn = std::min(std::min(tNext[0], tNext[1]), std::min(tNext[2], tb));
    if (tn < tc) tn = tc;
    bool exiting[3];
    for (int a = 0; a < 3; ++a) exiting[a] = step[a] != 0 && tNext[a] <= tn;

    if (tn > tc) {
      // ---- one cell: gather its stencil ----
      std::size_t idx[3][4];
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < m; ++i) idx[a][i] = grid[a].sample(c[a], detail::stencilOffset(mode, i));
      double S[4][4][4];  // [k][j][i]
      double smin = kInf, smax = -kInf;
      for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j) {
          const std::size_t base = (idx[2][k] * ny + idx[1][j]) * nx;
          for (int i = 0; i < m; ++i) {
            const double v = sampleValue(base + idx[0][i]);
            S[k][j][i] = v;
            smin = v < smin ? v : smin;
            smax = v > smax ? v : smax;
          }
        }
      double bound = smax;
      if (mode == Interpolation::Tricubic) bound += kTricubicOvershoot * (smax - smin);
      if (!skippable(bound + kBoundMargin)) {
        // ---- the density along the ray in Bernstein form ----
        Bernstein poly;
        poly.degree = 3 * p;
        if (p == 0) {
          poly.b[0] = S[0][0][0];
        } else {
          double W[3][4][4];  // [axis][stencil i][Bernstein q]
          for (int a = 0; a < 3; ++a) {
            const double uc = U0[a] + tc * dU[a], un = U0[a] + tn * dU[a];
            const double f0 = fixedStart[a] ? (step[a] > 0 ? 0.0 : 1.0) : clamp01(uc - double(c[a]));
            const double f1 = exiting[a] ? (step[a] > 0 ? 1.0 : 0.0)
                                         : (step[a] == 0 ? f0 : clamp01(un - double(c[a])));
            if (p == 1) {
              W[a][0][0] = 1.0 - f0;
              W[a][0][1] = 1.0 - f1;
              W[a][1][0] = f0;
              W[a][1][1] = f1;
            } else {
              for (int i = 0; i < 4; ++i) {
                const double* q = detail::kCatmullRomPower[i];
                W[a][i][0] = ((q[3] * f0 + q[2]) * f0 + q[1]) * f0 + q[0];
                W[a][i][1] = q[0] + q[1] * (2 * f0 + f1) / 3 + q[2] * (f0 * f0 + 2 * f0 * f1) / 3 +
                             q[3] * f0 * f0 * f1;
                W[a][i][2] = q[0] + q[1] * (f0 + 2 * f1) / 3 + q[2] * (2 * f0 * f1 + f1 * f1) / 3 +
                             q[3] * f0 * f1 * f1;
                W[a][i][3] = ((q[3] * f1 + q[2]) * f1 + q[1]) * f1 + q[0];
              }
            }
          }
          // T[qz][qy][qx] by contracting one axis at a time.
          double A[4][4][4], B[4][4][4], Tq[4][4][4];
          for (int k = 0; k < m; ++k)
            for (int j = 0; j < m; ++j)
              for (int qx = 0; qx <= p; ++qx) {
                double s = 0;
                for (int i = 0; i < m; ++i) s += S[k][j][i] * W[0][i][qx];
                A[k][j][qx] = s;
              }
          for (int k = 0; k < m; ++k)
            for (int qy = 0; qy <= p; ++qy)
              for (int qx = 0; qx <= p; ++qx) {
                double s = 0;
                for (int j = 0; j < m; ++j) s += A[k][j][qx] * W[1][j][qy];
                B[k][qy][qx] = s;
              }
          for (int qz = 0; qz <= p; ++qz)
            for (int qy = 0; qy <= p; ++qy)
              for (int qx = 0; qx <= p; ++qx) {
                double s = 0;
                for (int k = 0; k < m; ++k) s += B[k][qy][qx] * W[2][k][qz];
                Tq[qz][qy][qx] = s;
              }
          for (int i = 0; i <= poly.degree; ++i) poly.b[i] = 0;
          for (int qz = 0; qz <= p; ++qz)
            for (int qy = 0; qy <= p; ++qy)
              for (int qx = 0; qx <= p; ++qx)
                poly.b[qx + qy + qz] += productWeight[qx][qy][qz] * Tq[qz][qy][qx];
        }
        noteValue(poly.first(), tc);
        noteValue(poly.last(), tn);
        if (poly.maxCoefficient() > runningMax + slack && (wantMax || meetsWindow(runningMax, poly.maxCoefficient()))) {
          double sMax = 0;
          const double vMax = detail::maxValue(poly, maxTol, &sMax);
          noteValue(vMax, tc + sMax * (tn - tc));
        }

        // ---- first reach of each pending level inside this cell ----
        const double len = tn - tc;
        Bernstein cur = poly;
        double sStart = 0;
        while (r.level < count) {
          const double level = T[r.level] - reachTol;
          if (cur.maxCoefficient() < level) break;
          const double span = len * (1.0 - sStart);
          const double bracketW = span > 0 ? tolT / span : 1.0;
          const double tangentW = std::min(bracketW, 0x1p-40);
          const double s = detail::firstReach(cur, level, bracketW, tangentW);
          if (s < 0) break;
          const double sAbs = sStart + (1.0 - sStart) * s;
          r.firstCrossing[std::size_t(r.level++)] = tc + sAbs * len;
          noteValue(cur.eval(s), tc + sAbs * len);
          if (s > 0) {
            Bernstein left, right;
            cur.split(s, left, right);
            cur = right;
            sStart = sAbs;
          }
        }
        if (done()) break;
      }
    }
    if (tn >= tb) break;
    bool left = false;
    for (int a = 0; a < 3; ++a) {
      if (exiting[a]) {
        c[a] += step[a];
        fixedStart[a] = true;
        tNext[a] = boundary(a, c[a]);
        if (!inDomain(a, c[a])) left = true;
      } else {
        fixedStart[a] = false;
      }
    }
    if (left) break;
    tc = tn;
  }
  return finish();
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
  CrossingResult none;
  if (!thresholds || count < 1 || count > kMaxThresholdLevels) return none;
  for (int k = 0; k < count; ++k)  // validateThresholds without its (allocating) message
    if (!std::isfinite(thresholds[k]) || (k > 0 && !(thresholds[k] > thresholds[k - 1])))
      return none;
  const double v[8] = {ray.origin.x, ray.origin.y, ray.origin.z, ray.direction.x,
                       ray.direction.y, ray.direction.z, t0, t1};
  for (double x : v)
    if (!std::isfinite(x)) return none;
  if (!(t1 > t0)) return none;
  if (options.method == CrossingMethod::Sampled)
    return impl_->sampled(ray, t0, t1, thresholds, count, options);
  return impl_->exact(ray, t0, t1, thresholds, count, options);
}

}  // namespace npr
