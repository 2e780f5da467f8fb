// Crossings of a general density function by sampling with refinement
// (guarantees in threshold_crossings.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "npr/threshold_crossings.h"

namespace npr {
namespace {

struct Search {
  const DensityFunction& f;
  const Ray& ray;
  double t1;
  double tolT;     // depth tolerance
  double lipT;     // Lipschitz bound along the ray (per unit t), or +inf
  double maxSeen = 0, maxSeenAt = std::numeric_limits<double>::quiet_NaN();
  long evaluations = 0;

  double eval(double t) {
    const double d = f(ray.at(t));
    ++evaluations;
    if (d > maxSeen) {
      maxSeen = d;
      maxSeenAt = t;
    }
    return d;
  }

  // d(lo) < T <= d(hi): the first crossing in between, by bisection (d assumed continuous).
  double bisect(double lo, double hi, double T) {
    for (int i = 0; i < 200 && hi - lo > tolT; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (eval(mid) >= T)
        hi = mid;
      else
        lo = mid;
    }
    return hi;
  }

  // With a Lipschitz bound: the first t in [a, b] with d >= T, or -inf. da, db = d(a), d(b).
  // max over [a,b] <= (da + db + L (b - a)) / 2 (the two cones from the ends meet there).
  double lipschitzFirst(double a, double b, double da, double db, double T, int depth) {
    if (da >= T) return a;
    if ((da + db + lipT * (b - a)) * 0.5 < T) return -std::numeric_limits<double>::infinity();
    if (b - a <= tolT || depth > 60) {
      if (db >= T) return b;
      return 0.5 * (a + b);  // within tolerance of reaching T (see header)
    }
    const double mid = 0.5 * (a + b);
    const double dm = eval(mid);
    const double l = lipschitzFirst(a, mid, da, dm, T, depth + 1);
    if (l != -std::numeric_limits<double>::infinity()) return l;
    return lipschitzFirst(mid, b, dm, db, T, depth + 1);
  }

  // Golden-section search for the maximum of d on [a, b] (assumed unimodal).
  double peak(double a, double b, double& tPeak) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = eval(x1), f2 = eval(x2);
    for (int i = 0; i < 200 && b - a > tolT; ++i) {
      if (f1 < f2) {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + g * (b - a);
        f2 = eval(x2);
      } else {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - g * (b - a);
        f1 = eval(x1);
      }
    }
    tPeak = f1 > f2 ? x1 : x2;
    return std::max(f1, f2);
  }
};

}  // namespace

CrossingResult findFunctionCrossings(const DensityFunction& f, const Ray& ray, double t0,
                                     double t1, const double* T, int count,
                                     const CrossingOptions& opt) {
  CrossingResult r;
  if (!T || !validateThresholds(T, count).empty() || !(t1 > t0) || !std::isfinite(t0) ||
      !std::isfinite(t1))
    return r;
  if (opt.method == CrossingMethod::Sampled) {
    const int n = std::max(1, opt.samples);
    const double dt = (t1 - t0) / double(n);
    for (int i = 0; i < n && r.level < count; ++i) {
      const double t = t0 + (double(i) + 0.5) * dt;
      const double d = f(ray.at(t));
      if (d > r.maxDensity) {
        r.maxDensity = d;
        r.maxDepth = t;
      }
      while (r.level < count && d >= T[r.level]) r.firstCrossing[std::size_t(r.level++)] = t;
    }
    return r;
  }
  const double dirLen = std::sqrt(ray.direction.x * ray.direction.x +
                                  ray.direction.y * ray.direction.y +
                                  ray.direction.z * ray.direction.z);
  Search s{f, ray, t1, std::max(opt.tolerance, 1e-15) * (t1 - t0), f.lipschitzBound() * dirLen};
  const int n = std::max(opt.samples, 2);
  std::vector<double> ts(std::size_t(n) + 1), ds(std::size_t(n) + 1);
  for (int i = 0; i <= n; ++i) {
    ts[std::size_t(i)] = i == n ? t1 : t0 + (t1 - t0) * double(i) / double(n);
    ds[std::size_t(i)] = s.eval(ts[std::size_t(i)]);
  }
  const bool lipschitz = std::isfinite(s.lipT);
  // Levels are searched in order; level k+1 cannot be reached before level k's crossing.
  std::size_t from = 0;   // grid interval where the previous crossing lies
  double tFrom = t0, dFrom = ds[0];
  while (r.level < count) {
    const double level = T[r.level];
    double found = -std::numeric_limits<double>::infinity();
    for (std::size_t i = from; i < std::size_t(n) && found == -std::numeric_limits<double>::infinity(); ++i) {
      const double a = i == from ? tFrom : ts[i], da = i == from ? dFrom : ds[i];
      const double b = ts[i + 1], db = ds[i + 1];
      if (da >= level) {
        found = a;
      } else if (lipschitz) {
        found = s.lipschitzFirst(a, b, da, db, level, 0);
      } else if (db >= level) {
        found = s.bisect(a, b, level);
      } else if (i + 2 <= std::size_t(n) && db >= da && db >= ds[i + 2]) {
        // A local maximum of the samples at b: look for the peak between its neighbours.
        double tp;
        const double dp = s.peak(a, ts[i + 2], tp);
        if (dp >= level) found = s.bisect(a, tp, level);
      }
      if (found != -std::numeric_limits<double>::infinity()) {
        from = i;
        break;
      }
    }
    if (found == -std::numeric_limits<double>::infinity()) break;
    r.firstCrossing[std::size_t(r.level++)] = found;
    tFrom = found;
    dFrom = s.eval(found);
    // d(found) may be slightly below the level after bisection: the next level starts there.
  }
  if (opt.exactMaxDensity || opt.maxWindow > 0) {
    // The maximum: the highest sample's neighbourhood refined (assumed unimodal there).
    const std::size_t i = std::size_t(std::max_element(ds.begin(), ds.end()) - ds.begin());
    double tp;
    s.peak(ts[i == 0 ? 0 : i - 1], ts[std::min(i + 1, std::size_t(n))], tp);
  }
  r.maxDensity = s.maxSeen;
  r.maxDepth = s.maxSeenAt;
  return r;
}

}  // namespace npr
