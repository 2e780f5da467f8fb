// The exact crossing search through the cells of a voxel grid (internal to npr), shared by the
// DF3 finder (volume_crossings.cpp) and the OpenVDB finder (vdb_crossings.cpp).
//
// A 3-D DDA walks the cells the ray passes. Before each cell it tries to skip the largest
// block of a bound pyramid around it (levels[0]: blocks of 2^shift cells per axis, each
// coarser level a block of blocks, bounds = the max of their children) whose bound is below
// the lowest unreached threshold; in a cell it cannot skip it writes the density along the ray
// as a polynomial (cell_polynomial.h) and finds the first reach of each pending level
// (bernstein.h). Guarantees: threshold_crossings.h.
//
// A grid plugs in as `Cells`, which gives:
//   const AxisGrid& axis(int a)        per axis: n cells per unit of the ray's space, u = x n -
//                                      shift, cell c = floor(u), cells cmin..cmax (or periodic)
//   const CellPolynomial& polynomial()
//   const std::vector<BoundLevel>& levels()
//   void gather(const long c[3], double S[4][4][4], double& smin, double& smax)
//                                      the stencil samples of cell c, S[k][j][i], and their range
//   double density(const Vec3& p)      the lookup at a point of the ray's space (nearest mode's
//                                      segment ends)
#ifndef NPR_SRC_CELL_SEARCH_H
#define NPR_SRC_CELL_SEARCH_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "axis_grid.h"
#include "bernstein.h"
#include "cell_polynomial.h"
#include "npr/threshold_crossings.h"

namespace npr {
namespace detail {

constexpr double kBoundMargin = 1e-12;  // added to every bound: rounding of the interpolant

// One level of a bound pyramid: blocks of 2^shift cells per axis (counted from cmin).
struct BoundLevel {
  int shift = 0;
  long dims[3] = {1, 1, 1};
  std::vector<double> maxBound;
  double at(long bx, long by, long bz) const {
    return maxBound[std::size_t((bz * dims[1] + by) * dims[0] + bx)];
  }
};

// Adds coarser levels to `levels` (which holds the finest) until one block covers everything:
// each block of 2^log2 x 2^log2 x 2^log2 blocks takes the max of their bounds.
inline void addCoarserLevels(std::vector<BoundLevel>& levels, int log2) {
  const long bs = 1L << log2;
  while (levels.back().dims[0] > 1 || levels.back().dims[1] > 1 || levels.back().dims[2] > 1) {
    const BoundLevel& f = levels.back();
    BoundLevel c;
    c.shift = f.shift + log2;
    for (int a = 0; a < 3; ++a) c.dims[a] = (f.dims[a] + bs - 1) / bs;
    c.maxBound.assign(std::size_t(c.dims[0] * c.dims[1] * c.dims[2]), -std::numeric_limits<double>::infinity());
    for (long z = 0; z < f.dims[2]; ++z)
      for (long y = 0; y < f.dims[1]; ++y)
        for (long x = 0; x < f.dims[0]; ++x) {
          double& dst = c.maxBound[std::size_t(((z / bs) * c.dims[1] + y / bs) * c.dims[0] + x / bs)];
          dst = std::max(dst, f.at(x, y, z));
        }
    levels.push_back(std::move(c));
  }
}

// The checks of find(): thresholds valid (validateThresholds without its allocating message),
// a finite ray and a non-empty segment.
inline bool isSearchable(const Ray& ray, double t0, double t1, const double* thresholds, int count) {
  if (!thresholds || count < 1 || count > kMaxThresholdLevels) return false;
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(thresholds[k]) || (k > 0 && !(thresholds[k] > thresholds[k - 1]))) return false;
  const double v[8] = {ray.origin.x, ray.origin.y, ray.origin.z, ray.direction.x,
                       ray.direction.y, ray.direction.z, t0, t1};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return t1 > t0;
}

// Every level reached and nothing else wanted: neither the exact maximum nor the maximum near a
// threshold (CrossingOptions::maxWindow) beyond what searchCells' own done() test gives.
inline bool nothingLeftToFind(const CrossingResult& r, int count, const CrossingOptions& opt) {
  return r.level == count && !opt.exactMaxDensity && !(opt.maxWindow > 0);
}

// Clips [ta, tb] to the slab lo <= o + t d < hi of one axis. False when the ray runs parallel to
// the slab outside it (then [ta, tb] is left as it was).
inline bool clipToSlab(double o, double d, double lo, double hi, double& ta, double& tb) {
  if (d == 0.0) return o >= lo && o < hi;
  double e0 = (lo - o) / d, e1 = (hi - o) / d;
  if (e0 > e1) std::swap(e0, e1);
  ta = std::max(ta, e0);
  tb = std::min(tb, e1);
  return true;
}

// Every pending level that `density` reaches (with the reach tolerance) is reached at t.
inline void reachLevelsAt(double density, double t, const double* T, int count, double reachTol,
                          CrossingResult& r) {
  while (r.level < count && density >= T[r.level] - reachTol) r.firstCrossing[std::size_t(r.level++)] = t;
}

// The thesis's fixed-interval search (CrossingMethod::Sampled): N samples of density(p) at the
// interval midpoints t0 + (i + 1/2)(t1 - t0)/N.
template <class Density>
CrossingResult sampledCrossings(Density&& density, const Ray& ray, double t0, double t1,
                                const double* T, int count, const CrossingOptions& opt) {
  CrossingResult r;
  const int n = std::max(1, opt.samples);
  const double dt = (t1 - t0) / double(n);
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (double(i) + 0.5) * dt;
    const double d = density(ray.at(t));
    r.maxDensity = std::max(r.maxDensity, d);
    while (r.level < count && d >= T[r.level]) r.firstCrossing[std::size_t(r.level++)] = t;
    if (r.level == count) break;
  }
  return r;
}

// The search along [ta, tb] (inside the cells' domain), continuing r (levels it already holds
// stay reached). segLen = t1 - t0 of the whole query (the tolerance's unit).
template <class Cells>
void searchCells(Cells& cells, const Ray& ray, double ta, double tb, double segLen, const double* T,
                 int count, const CrossingOptions& opt, CrossingResult& r) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double reachTol = std::max(0.0, opt.reachTolerance);
  const bool wantMax = opt.exactMaxDensity;
  // Windows [Tk - w, Tk + w] in which the maximum is wanted exactly (maxWindow), and how exactly:
  // blocks that cannot raise it by more than `slack` are skipped, a cell's maximum is found to
  // `maxTol` (threshold_crossings.h, as the DF3 finder does).
  const double window = wantMax ? 0.0 : std::max(0.0, opt.maxWindow);
  const double slack = std::max(0.0, opt.maxTolerance), maxTol = std::max(slack, 1e-12);
  // Does (runningMax, hi] meet a window? Only the lowest window that ends above the running
  // maximum, `nextWindow` (kept by noteValue), can: the thresholds increase.
  int nextWindow = 0;
  auto windowReached = [&](double hi) { return window > 0 && nextWindow < count && hi >= T[nextWindow] - window; };
  const CellPolynomial& cp = cells.polynomial();
  const Interpolation mode = cp.mode();
  const std::vector<BoundLevel>& levels = cells.levels();
  const AxisGrid* grid[3] = {&cells.axis(0), &cells.axis(1), &cells.axis(2)};
  const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
  const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};

  const double tolT = std::max(opt.tolerance, 1e-15) * segLen;
  double U0[3], dU[3];
  int step[3];
  for (int a = 0; a < 3; ++a) {
    U0[a] = o[a] * double(grid[a]->n) - grid[a]->shift;
    dU[a] = d[a] * double(grid[a]->n);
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
    return grid[a]->periodic || (c >= grid[a]->cmin && c <= grid[a]->cmax);
  };

  long c[3];
  double tNext[3];
  bool fixedStart[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = cellAt(a, ta);
    if (!grid[a]->periodic) c[a] = std::clamp(c[a], grid[a]->cmin, grid[a]->cmax);
    tNext[a] = boundary(a, c[a]);
    fixedStart[a] = false;
  }
  double runningMax = 0, runningMaxAt = std::numeric_limits<double>::quiet_NaN();
  auto passWindows = [&] {  // the windows that end at or below the running maximum
    while (nextWindow < count && runningMax >= T[nextWindow] + window) ++nextWindow;
  };
  passWindows();
  auto noteValue = [&](double value, double t) {
    if (value > runningMax) {
      runningMax = value;
      runningMaxAt = t;
      passWindows();
    }
  };
  // Nearest is piecewise constant: the pieces are the open cell intervals along the ray, and
  // the segment's end points can belong to a cell the ray only touches there (e.g. tb exactly
  // on a face). Looking them up as well keeps "max over [ta, tb]" closed.
  auto reachAtPoint = [&](double t) {
    if (mode != Interpolation::Nearest || r.level >= count) return;
    const double dp = cells.density(ray.at(t));
    noteValue(dp, t);
    reachLevelsAt(dp, t, T, count, reachTol, r);
  };
  auto finish = [&]() {
    reachAtPoint(tb);
    if (runningMax > r.maxDensity) {
      r.maxDensity = runningMax;
      r.maxDepth = runningMaxAt;
    }
  };
  reachAtPoint(ta);
  auto skippable = [&](double bound) {
    if (r.level < count && bound >= T[r.level] - reachTol) return false;
    if (window > 0) return !(bound > runningMax + slack && windowReached(bound));
    if (r.level < count) return !wantMax || bound <= runningMax + slack;
    return bound <= runningMax + slack;  // only searching for the maximum now
  };
  // Nothing left to find: every level reached and the maximum above the last window.
  auto done = [&]() {
    return r.level == count && !wantMax && (window == 0 || runningMax >= T[count - 1] + window);
  };

  // The cell [t0c, t1c] of the ray, whose density along it is `poly`: its maximum where it may
  // raise the running maximum within a window, and the first reach of each pending level.
  auto searchPolynomial = [&](const Bernstein& poly, double t0c, double t1c) {
    noteValue(poly.first(), t0c);
    noteValue(poly.last(), t1c);
    if (poly.maxCoefficient() > runningMax + slack && (wantMax || windowReached(poly.maxCoefficient()))) {
      double sMax = 0;
      const double vMax = maxValue(poly, maxTol, &sMax);
      noteValue(vMax, t0c + sMax * (t1c - t0c));
    }

    // the first reach of each pending level
    const double len = t1c - t0c;
    Bernstein cur = poly;
    double sStart = 0;
    while (r.level < count) {
      const double level = T[r.level] - reachTol;
      if (cur.maxCoefficient() < level) break;
      const double span = len * (1.0 - sStart);
      const double bracketW = span > 0 ? tolT / span : 1.0;
      const double tangentW = std::min(bracketW, 0x1p-40);
      const double s = firstReach(cur, level, bracketW, tangentW);
      if (s < 0) break;
      const double sAbs = sStart + (1.0 - sStart) * s;
      r.firstCrossing[std::size_t(r.level++)] = t0c + sAbs * len;
      noteValue(cur.eval(s), t0c + sAbs * len);
      if (s > 0) {
        Bernstein left, right;
        cur.split(s, left, right);
        cur = right;
        sStart = sAbs;
      }
    }
  };

  const int topLevel = int(levels.size());
  double tc = ta;
  while (true) {
    // Skip the largest block around the current cell whose bound excludes what we look for.
    bool skipped = false;
    for (int L = topLevel - 1; L >= 0 && !skipped; --L) {
      const BoundLevel& lv = levels[std::size_t(L)];
      long mIdx[3], b[3];
      for (int a = 0; a < 3; ++a) {
        mIdx[a] = grid[a]->stored(c[a]);
        b[a] = mIdx[a] >> lv.shift;
      }
      if (!skippable(lv.at(b[0], b[1], b[2]))) continue;
      long lo[3], hi[3];
      double tExit = tb;
      double tAxis[3];
      for (int a = 0; a < 3; ++a) {
        const long first = b[a] << lv.shift;
        const long last = std::min(grid[a]->cellCount(), (b[a] + 1) << lv.shift) - 1;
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
      double S[4][4][4];  // [k][j][i]
      double smin = kInf, smax = -kInf;
      cells.gather(c, S, smin, smax);
      if (!skippable(cp.bound(smin, smax) + kBoundMargin)) {
        double f0[3], f1[3];
        for (int a = 0; a < 3; ++a) {
          const double uc = U0[a] + tc * dU[a], un = U0[a] + tn * dU[a];
          f0[a] = fixedStart[a] ? (step[a] > 0 ? 0.0 : 1.0) : std::clamp(uc - double(c[a]), 0.0, 1.0);
          f1[a] = exiting[a] ? (step[a] > 0 ? 1.0 : 0.0)
                             : (step[a] == 0 ? f0[a] : std::clamp(un - double(c[a]), 0.0, 1.0));
        }
        searchPolynomial(cp.alongRay(S, f0, f1), tc, tn);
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
  finish();
}

}  // namespace detail
}  // namespace npr

#endif
