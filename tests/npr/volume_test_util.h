// Helpers of the volume-layer tests: volumes made from formulas, and the ground truth of a
// crossing by dense sampling of the lookup itself.
#ifndef NPR_TESTS_VOLUME_TEST_UTIL_H
#define NPR_TESTS_VOLUME_TEST_UTIL_H

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>

#include "npr/density_lookup.h"
#include "npr/threshold_crossings.h"
#include "npr/volume.h"

namespace npr_test {

using namespace npr;

inline Df3Format extendedFloat(bool cyclic) {
  Df3Format f;
  f.kind = Df3Kind::Extended;
  f.type = SampleType::Float32;
  f.cyclic = cyclic;
  return f;
}

inline Df3Format stockFormat(SampleType type) {
  Df3Format f;
  f.kind = Df3Kind::Stock;
  f.type = type;
  f.cyclic = false;
  return f;
}

// A volume whose sample (i,j,k) is density(x,y,z) at the point where the lookup of its kind
// puts that sample: voxel centres for extended files, i/N for stock files (the smooth modes).
inline std::shared_ptr<Volume> sampledVolume(int nx, int ny, int nz, const Df3Format& format,
                                             const std::function<double(double, double, double)>& density) {
  auto v = std::make_shared<Volume>(nx, ny, nz, format);
  const double s = format.kind == Df3Kind::Extended ? 0.5 : 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        v->setDensity(i, j, k, density((i + s) / nx, (j + s) / ny, (k + s) / nz));
  return v;
}

inline std::shared_ptr<Volume> randomVolume(int nx, int ny, int nz, const Df3Format& format,
                                            std::mt19937& rng) {
  auto v = std::make_shared<Volume>(nx, ny, nz, format);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t n = 0; n < v->sampleCount(); ++n) v->setDensity(n, u(rng));
  return v;
}

// First t among n evenly spaced samples t0..t1 (ends included) whose lookup reaches T.
inline double denseFirstReach(const Volume& v, Interpolation mode, const Ray& ray, double t0,
                              double t1, double T, int n) {
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + (t1 - t0) * double(i) / double(n);
    if (lookupDensity(v, mode, ray.at(t)) >= T) return t;
  }
  return std::numeric_limits<double>::infinity();
}

inline double denseMax(const Volume& v, Interpolation mode, const Ray& ray, double t0, double t1,
                       int n) {
  double m = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + (t1 - t0) * double(i) / double(n);
    m = std::max(m, lookupDensity(v, mode, ray.at(t)));
  }
  return m;
}

inline CrossingResult exactCrossings(const std::shared_ptr<Volume>& v, Interpolation mode,
                                     const Ray& ray, double t0, double t1,
                                     std::initializer_list<double> thresholds,
                                     CrossingOptions options = {}) {
  VolumeCrossingFinder finder(v, mode);
  std::vector<double> T(thresholds);
  return finder.find(ray, t0, t1, T.data(), int(T.size()), options);
}

inline const char* modeName(Interpolation m) {
  return m == Interpolation::Nearest ? "nearest" : (m == Interpolation::Trilinear ? "trilinear" : "tricubic");
}

}  // namespace npr_test

#endif
