// Root isolation of threshold crossings with box bounds (method and guarantees in
// interval_crossings.h).
#include "npr/interval_crossings.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace npr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class IntervalSearch {
 public:
  IntervalSearch(BoundedDensity& d, const Ray& ray, const double* T, int count, double t0, double t1,
                 const IntervalCrossingOptions& opt)
      : d_(d), ray_(ray), T_(T), count_(count),
        reach_(std::max(0.0, opt.reachTolerance)),
        valueTol_(std::max(0.0, opt.valueTolerance)),
        tolT_(std::max(opt.depthTolerance, 1e-15) * (t1 - t0)),
        minLenT_(std::max(opt.minSegment, 1e-15) * (t1 - t0)) {}

  bool pending() const { return r_.level < count_; }

  // Densities are >= 0: levels at or below 0 are reached at the segment's start.
  void reachNonPositive(double t0) { reachAt(t0, 0.0); }

  // One piece of the segment whose start is the front (everything before it is settled).
  void piece(double a, double b) { top(a, b, bound(a, b)); }

  // A grid cell's piece [a, b] with the cell's precomputed bound C.
  void cell(double a, double b, const DensityBound& C) {
    reachAt(a, C.lo);
    if (!pending()) return;
    if (C.hi < level()) {  // nothing pending can be reached in this cell
      ++stats_.cellsSkipped;
      frontUpper_ = C.hi;
      return;
    }
    // Both bounds hold over the piece (it lies in the cell), so their intersection does too.
    DensityBound B = bound(a, b);
    const DensityBound both{std::max(B.lo, C.lo), std::min(B.hi, C.hi)};
    if (both.lo <= both.hi) B = both;
    top(a, b, B);
  }

  CrossingResult result() const { return r_; }
  const IntervalCrossingStats& stats() const { return stats_; }

 private:
  double level() const { return T_[r_.level] - reach_; }

  double value(double t) {
    ++stats_.values;
    const double v = d_.value(ray_.at(t));
    if (v > r_.maxDensity) r_.maxDensity = v;
    return v;
  }

  DensityBound bound(double a, double b) {
    ++stats_.bounds;
    return d_.bound(boxOf(ray_.at(a), ray_.at(b)));
  }

  // Every pending level that a density of at least v at t reaches is first reached at t.
  void reachAt(double t, double v) {
    if (v > r_.maxDensity) r_.maxDensity = v;
    while (pending() && v >= level()) r_.firstCrossing[std::size_t(r_.level++)] = t;
  }

  // A top-level piece: after a crossing the search goes on from it with the rest of this piece
  // as one new piece (one bound rules out the rest for the next level when it can), instead of
  // climbing back through the halves around the crossing.
  void top(double a, double b, const DensityBound& B) {
    restart_ = -kInf;
    piece(a, b, B);
    while (restart_ > -kInf && pending()) {
      const double from = restart_;
      restart_ = -kInf;
      if (from < b) piece(from, b, bound(from, b));
    }
  }

  // [a, b] with its bound B, for every level pending now or reached inside it.
  void piece(double a, double b, const DensityBound& B) {
    reachAt(a, B.lo);  // B.lo <= d(a)
    if (!pending()) return;
    if (B.hi < level()) {
      frontUpper_ = B.hi;
      return;
    }
    if (B.hi < level() + valueTol_ || b - a <= minLenT_) {
      settle(a, b, B);
      return;
    }
    const double m = 0.5 * (a + b);
    piece(a, m, bound(a, m));
    if (pending() && restart_ == -kInf) piece(m, b, bound(m, b));
  }

  // A piece decided by point values: its bound is within valueTolerance of the level, or it is
  // as short as the search goes.
  void settle(double a, double b, const DensityBound& B) {
    if (!(frontUpper_ < level())) {
      const double va = value(a);
      reachAt(a, va);
      frontUpper_ = va;
      if (!pending()) return;
    }
    if (!(b > a)) return;
    if (B.hi < level()) {
      frontUpper_ = B.hi;
      return;
    }
    // Now d(a) < level: a value reaching it brackets a crossing.
    const double vb = value(b);
    if (vb >= level()) {
      crossing(a, b, vb);
      return;
    }
    if (!(B.hi < level() + valueTol_)) {  // the bound is still wide here: look inside once more
      ++stats_.unsettled;
      const double m = 0.5 * (a + b);
      const double vm = value(m);
      if (vm >= level()) {
        crossing(a, m, vm);
        return;
      }
    }
    frontUpper_ = vb;
  }

  // d(lo) < level <= d(hi) = vhi: bisect to the depth tolerance and reach the level there; the
  // levels above are searched from there on (top()).
  void crossing(double lo, double hi, double vhi) {
    for (int i = 0; i < 200 && hi - lo > tolT_; ++i) {
      const double m = 0.5 * (lo + hi);
      const double vm = value(m);
      if (vm >= level()) {
        hi = m;
        vhi = vm;
      } else {
        lo = m;
      }
    }
    reachAt(hi, vhi);
    frontUpper_ = vhi;
    if (pending()) restart_ = hi;
  }

  BoundedDensity& d_;
  const Ray& ray_;
  const double* T_;
  int count_;
  double reach_, valueTol_, tolT_, minLenT_;
  double frontUpper_ = kInf;  // an upper bound of d at the front, +inf when unknown
  double restart_ = -kInf;    // where the search restarts after a crossing, or -inf
  CrossingResult r_;
  IntervalCrossingStats stats_;
};

bool validQuery(const Ray& ray, double t0, double t1, const double* T, int count) {
  if (!T || count < 1 || count > kMaxThresholdLevels) return false;
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(T[k]) || (k > 0 && !(T[k] > T[k - 1]))) return false;
  const double v[8] = {ray.origin.x, ray.origin.y, ray.origin.z, ray.direction.x,
                       ray.direction.y, ray.direction.z, t0, t1};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return t1 > t0;
}

}  // namespace

CrossingResult findIntervalCrossings(BoundedDensity& density, const DensityBoundGrid* grid, const Ray& ray,
                                     double t0, double t1, const double* thresholds, int count,
                                     const IntervalCrossingOptions& options, IntervalCrossingStats* stats) {
  if (!validQuery(ray, t0, t1, thresholds, count)) return CrossingResult();
  IntervalSearch s(density, ray, thresholds, count, t0, t1, options);
  s.reachNonPositive(t0);
  if (s.pending()) {
    if (grid) {
      grid->walk(ray, t0, t1, [&](double a, double b, const DensityBound& C) {
        s.cell(a, b, C);
        return s.pending();
      });
    } else {
      s.piece(t0, t1);
    }
  }
  if (stats) {
    const IntervalCrossingStats& st = s.stats();
    stats->bounds += st.bounds;
    stats->values += st.values;
    stats->cellsSkipped += st.cellsSkipped;
    stats->unsettled += st.unsettled;
  }
  return s.result();
}

}  // namespace npr
