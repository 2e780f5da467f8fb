// Analytic densities with exact box bounds, for the interval crossing finder's tests: a cone
// (levels are balls), a thin spherical shell (levels are shells), two cones side by side, and
// one with no useful bound at all. Each is also a DensityFunction, so the sampling finder can be
// run on the very same field.
#ifndef NPR_TESTS_ANALYTIC_BOUNDED_DENSITIES_H
#define NPR_TESTS_ANALYTIC_BOUNDED_DENSITIES_H

#include <algorithm>
#include <cmath>

#include "npr/bounded_density.h"
#include "npr/density_function.h"

namespace npr_test {

using namespace npr;

inline double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// The smallest and largest distance from c to the points of a box.
inline void distanceRange(const Vec3& c, const Box3& b, double& dmin, double& dmax) {
  double near2 = 0, far2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double lo = b.lo[a] - c[a], hi = b.hi[a] - c[a];
    const double n = lo > 0 ? lo : (hi < 0 ? -hi : 0.0);
    const double f = std::max(std::fabs(lo), std::fabs(hi));
    near2 += n * n;
    far2 += f * f;
  }
  dmin = std::sqrt(near2);
  dmax = std::sqrt(far2);
}

// d = peak * max(0, 1 - |p - c| / R): level T (T < peak) is the ball of radius R (1 - T / peak).
class ConeDensity : public BoundedDensity, public DensityFunction {
 public:
  ConeDensity(Vec3 c, double R, double peak = 1.0) : c_(c), R_(R), peak_(peak) {}
  double at(double r) const { return peak_ * std::max(0.0, 1.0 - r / R_); }
  double value(const Vec3& p) override { return at(length(p - c_)); }
  double operator()(const Vec3& p) const override { return at(length(p - c_)); }
  DensityBound bound(const Box3& b) override {
    double dmin, dmax;
    distanceRange(c_, b, dmin, dmax);
    return {at(dmax), at(dmin)};
  }
  // The level's ball radius.
  double radius(double T) const { return R_ * (1.0 - T / peak_); }
  const Vec3& centre() const { return c_; }

 private:
  Vec3 c_;
  double R_, peak_;
};

// d = max(0, 1 - | |p - c| - R | / w): level T is the shell R - w (1 - T) <= r <= R + w (1 - T).
class ShellDensity : public BoundedDensity, public DensityFunction {
 public:
  ShellDensity(Vec3 c, double R, double w) : c_(c), R_(R), w_(w) {}
  double at(double r) const { return std::max(0.0, 1.0 - std::fabs(r - R_) / w_); }
  double value(const Vec3& p) override { return at(length(p - c_)); }
  double operator()(const Vec3& p) const override { return at(length(p - c_)); }
  DensityBound bound(const Box3& b) override {
    double dmin, dmax;
    distanceRange(c_, b, dmin, dmax);
    const double devMax = std::max(std::fabs(dmin - R_), std::fabs(dmax - R_));
    const double devMin = (dmin <= R_ && R_ <= dmax) ? 0.0 : std::min(std::fabs(dmin - R_), std::fabs(dmax - R_));
    return {std::max(0.0, 1.0 - devMax / w_), std::max(0.0, 1.0 - devMin / w_)};
  }

 private:
  Vec3 c_;
  double R_, w_;
};

// The larger of two cones.
class TwoConesDensity : public BoundedDensity, public DensityFunction {
 public:
  TwoConesDensity(ConeDensity a, ConeDensity b) : a_(a), b_(b) {}
  double value(const Vec3& p) override { return std::max(a_.value(p), b_.value(p)); }
  double operator()(const Vec3& p) const override { return std::max(a_(p), b_(p)); }
  DensityBound bound(const Box3& box) override {
    const DensityBound x = a_.bound(box), y = b_.bound(box);
    return {std::max(x.lo, y.lo), std::max(x.hi, y.hi)};
  }
  ConeDensity& first() { return a_; }
  ConeDensity& second() { return b_; }

 private:
  ConeDensity a_, b_;
};

// A cone whose bound says nothing ([0, 1] on every box): the finder must fall back on values.
class UnboundedCone : public BoundedDensity {
 public:
  explicit UnboundedCone(ConeDensity cone) : cone_(cone) {}
  double value(const Vec3& p) override { return cone_.value(p); }
  DensityBound bound(const Box3& box) override {
    if (box.lo.x == box.hi.x && box.lo.y == box.hi.y && box.lo.z == box.hi.z) {
      const double v = cone_.value(box.lo);
      return {v, v};
    }
    return {0.0, 1.0};
  }

 private:
  ConeDensity cone_;
};

}  // namespace npr_test

#endif
