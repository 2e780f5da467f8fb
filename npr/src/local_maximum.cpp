#include "npr/local_maximum.h"

#include <algorithm>
#include <cmath>

namespace npr {

LocalMaximum maximumNear(const DensityFunction& f, const Ray& ray, double t, double d0, double h, double t0,
                         double t1) {
  constexpr int kPoints = 5;
  double ts[kPoints], ds[kPoints];
  for (int i = 0; i < kPoints; ++i) {
    ts[i] = std::clamp(t + 0.5 * h * double(i - 2), t0, t1);
    ds[i] = i == 2 ? d0 : f(ray.at(ts[i]));
  }
  const int b = int(std::max_element(ds, ds + kPoints) - ds);
  LocalMaximum best{ts[b], ds[b]};
  if (b == 0 || b == kPoints - 1) return best;
  // vertex of the parabola through (t[b-1], d[b-1]), (t[b], d[b]), (t[b+1], d[b+1]) at spacing s
  const double s = ts[b + 1] - ts[b], r = ts[b] - ts[b - 1];
  if (!(s > 0) || !(r > 0) || std::fabs(s - r) > 1e-12 * (std::fabs(s) + std::fabs(r))) return best;
  const double curvature = ds[b + 1] - 2 * ds[b] + ds[b - 1];
  if (!(curvature < 0)) return best;
  const double tv = ts[b] + 0.5 * s * (ds[b - 1] - ds[b + 1]) / curvature;
  const double dv = f(ray.at(tv));
  if (dv > best.density) best = {tv, dv};
  return best;
}

}  // namespace npr
