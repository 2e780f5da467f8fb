// Analytic scenes for the pen-and-ink tests: a pinhole camera as POV-Ray's perspective camera
// makes its rays, densities whose level surfaces and derivatives are known in closed form, and
// a tracer that gives each pixel's centre ray the sample of its first crossing (npr's crossing
// search and npr::sampleSurface, what the POV-Ray binding calls per pixel).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "npr/camera.h"
#include "npr/density_function.h"
#include "npr/density_jet.h"
#include "npr/ink_lines.h"
#include "npr/lit_tones.h"
#include "npr/media_style.h"
#include "npr/pixel_footprint.h"
#include "npr/surface_sample.h"
#include "npr/threshold_crossings.h"
#include "volume/volume.h"
#include "npr/world_width.h"

namespace npr::test {

using vol::Df3Format;
using vol::Df3Kind;
using vol::SampleType;
using vol::Volume;

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 unit(const Vec3& a) { return (1.0 / norm(a)) * a; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// location, look_at and a horizontal angle, as POV-Ray's `camera { location look_at angle sky }`
// leaves them (square pixels; sky y by default), and the rays npr::Camera makes with them as
// POV-Ray's perspective camera does (npr/camera.h): the ray through image point (u, v) (pixels,
// y down) is direction + (u / W - 1/2) right + (1/2 - v / H) up.
struct PinholeCamera {
  Vec3 eye, direction, right, up;
  int width = 0, height = 0;
  Camera camera;

  PinholeCamera(const Vec3& location, const Vec3& lookAt, double angleDegrees, int w, int h, const Vec3& sky = {0, 1, 0})
      : eye(location), width(w), height(h) {
    const Vec3 forward = unit(lookAt - location);
    const Vec3 r = unit(cross(sky, forward));  // left-handed, as POV-Ray: x right, y up, z in
    const Vec3 u = cross(forward, r);
    const double span = 2.0 * std::tan(angleDegrees * 3.14159265358979323846 / 360.0);
    direction = forward;
    right = span * r;
    up = (span * double(h) / double(w)) * u;
    camera.location = eye;
    camera.direction = direction;
    camera.right = right;
    camera.up = up;
  }
  Ray rayThrough(double u, double v) const { return cameraRay(camera, u / width - 0.5, 0.5 - v / height); }
  Ray ray(int x, int y) const { return footprint(x, y).centre; }
  PixelFootprint footprint(int x, int y) const { return cameraFootprint(camera, x, y, width, height); }
  // The image point (pixels) where point p projects.
  StrokePoint project(const Vec3& p) const {
    const Vec3 d = p - eye;
    const double depth = dot(d, unit(direction));
    const Vec3 onScreen = (1.0 / depth) * d - direction;  // in the plane at distance 1
    const double u = dot(onScreen, right) / dot(right, right), v = dot(onScreen, up) / dot(up, up);
    return {(u + 0.5) * width, (0.5 - v) * height};
  }
};

// An analytic density: value, closed-form jet, Lipschitz bound.
class AnalyticDensity : public DensityFunction, public DensityJetSource {
 public:
  using DensityJetSource::operator();
  double operator()(const Vec3& p) const override { return jet(p).value; }
  DensityJet operator()(const Vec3& p, double) const override { return jet(p); }
  virtual DensityJet jet(const Vec3& p) const = 0;
};

// The union (max) of balls: density 1 - |p - c| / R (0 beyond R), so level T is the sphere of
// radius (1 - T) R.
class Balls : public AnalyticDensity {
 public:
  struct Ball {
    Vec3 centre;
    double radius;
  };
  explicit Balls(std::vector<Ball> balls) : balls_(std::move(balls)) {}
  DensityJet jet(const Vec3& p) const override {
    DensityJet best;
    for (const Ball& b : balls_) {
      const Vec3 d = p - b.centre;
      const double r = norm(d), value = 1.0 - r / b.radius;
      if (value <= best.value || r == 0) continue;
      const Vec3 u = (1.0 / r) * d;
      best.value = value;
      best.gradient = (-1.0 / b.radius) * u;
      const double k = -1.0 / (b.radius * r);  // H = -(I - u u^T) / (R r)
      best.hessian = Symmetric3{k * (1 - u.x * u.x), -k * u.x * u.y, -k * u.x * u.z, k * (1 - u.y * u.y),
                                -k * u.y * u.z, k * (1 - u.z * u.z)};
    }
    return best;
  }
  double lipschitzBound() const override {
    double l = 0;
    for (const Ball& b : balls_) l = std::max(l, 1.0 / b.radius);
    return l;
  }

 private:
  std::vector<Ball> balls_;
};

// A ring about the y axis: density 1 - q / rho with q the distance to the circle of radius R in
// the xz plane, so level T is the torus of tube radius (1 - T) rho. Derivatives by the jet of
// central differences (only the normal is needed of it).
class Ring : public AnalyticDensity {
 public:
  Ring(double major, double rho) : major_(major), rho_(rho) {}
  double value(const Vec3& p) const {
    const double s = std::hypot(p.x, p.z) - major_;
    return std::max(0.0, 1.0 - std::hypot(s, p.y) / rho_);
  }
  double operator()(const Vec3& p) const override { return value(p); }
  using AnalyticDensity::operator();
  DensityJet jet(const Vec3& p) const override {
    struct F : DensityFunction {
      const Ring* ring;
      double operator()(const Vec3& q) const override { return ring->value(q); }
    } f;
    f.ring = this;
    return CentralDifferenceJet(f, 1e-5)(p, 1e-5);
  }
  double lipschitzBound() const override { return 1.0 / rho_; }
  double major() const { return major_; }

 private:
  double major_, rho_;
};

// A Gaussian bump on a floor seen from above: density 1/2 + (h(x, z) - y) / L with
// h = A exp(-(x^2 + z^2) / s^2), clamped to [0, 1], so level 1/2 is the surface y = h(x, z).
class Bump : public AnalyticDensity {
 public:
  Bump(double amplitude, double sigma, double scale) : a_(amplitude), s_(sigma), l_(scale) {}
  DensityJet jet(const Vec3& p) const override {
    const double s2 = s_ * s_, e = a_ * std::exp(-(p.x * p.x + p.z * p.z) / s2);
    DensityJet j;
    j.value = std::clamp(0.5 + (e - p.y) / l_, 0.0, 1.0);
    const double hx = -2.0 * p.x / s2 * e, hz = -2.0 * p.z / s2 * e;
    const double hxx = (4.0 * p.x * p.x / (s2 * s2) - 2.0 / s2) * e, hzz = (4.0 * p.z * p.z / (s2 * s2) - 2.0 / s2) * e;
    const double hxz = 4.0 * p.x * p.z / (s2 * s2) * e;
    j.gradient = Vec3{hx / l_, -1.0 / l_, hz / l_};
    j.hessian = Symmetric3{hxx / l_, 0, hxz / l_, 0, 0, hzz / l_};
    return j;
  }
  // |grad h| <= A sqrt(2/e) / s
  double lipschitzBound() const override { return std::hypot(a_ * std::sqrt(2.0 / std::exp(1.0)) / s_, 1.0) / l_; }

 private:
  double a_, s_, l_;
};

// A corrugated slope y = h(x) = s x + a sin(k x) (independent of z), density 1/2 + (h - y) / L:
// a cylinder curved only across x, so kappa_r = 0 exactly where h'' = 0, whatever the view.
class Corrugation : public AnalyticDensity {
 public:
  Corrugation(double slope, double amplitude, double wavenumber) : s_(slope), a_(amplitude), k_(wavenumber) {}
  DensityJet jet(const Vec3& p) const override {
    DensityJet j;
    const double h = s_ * p.x + a_ * std::sin(k_ * p.x);
    j.value = std::clamp(0.5 + (h - p.y), 0.0, 1.0);
    j.gradient = Vec3{s_ + a_ * k_ * std::cos(k_ * p.x), -1.0, 0.0};
    j.hessian.xx = -a_ * k_ * k_ * std::sin(k_ * p.x);
    return j;
  }
  double lipschitzBound() const override { return std::hypot(s_ + a_ * k_, 1.0); }
  double height(double x) const { return s_ * x + a_ * std::sin(k_ * x); }

 private:
  double s_, a_, k_;
};

struct TraceOptions {
  double threshold = 0.5;
  double far = 100.0;
  bool curvature = false;
  // lit tones: a light direction (unit, towards the light) and the number of tones (0: unlit)
  Vec3 toLight{0, 0, 0};
  int tones = 0;
};

// Level 1/2 up to `far` along the rays, with curvature or lit tones when asked.
inline TraceOptions upTo(double far, bool curvature = false) {
  TraceOptions o;
  o.far = far;
  o.curvature = curvature;
  return o;
}
inline TraceOptions litUpTo(double far, const Vec3& toLight, int tones) {
  TraceOptions o = upTo(far);
  o.toLight = toLight;
  o.tones = tones;
  return o;
}

// Every pixel's sample of level 1 (threshold `threshold`) where its centre ray first reaches it,
// with the density's closed-form jet or, when given, `jets` (at a step of half a pixel).
inline std::vector<SurfaceSample> traceSurfaces(const PinholeCamera& camera, const AnalyticDensity& density,
                                                const TraceOptions& options, const DensityJetSource* jets = nullptr) {
  std::vector<SurfaceSample> out(std::size_t(camera.width) * std::size_t(camera.height));
  CrossingOptions search;
  search.samples = 64;
  search.tolerance = 1e-9;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const Ray ray = camera.ray(x, y);
      const CrossingResult found = findFunctionCrossings(density, ray, 0.0, options.far, &options.threshold, 1, search);
      if (found.level < 1) continue;
      const double t = found.firstCrossing[0];
      const PixelFootprint footprint = camera.footprint(x, y);
      const Vec3 p = ray.at(t);
      const DensityJet jet = jets ? (*jets)(p, 0.5 * pixelSizeAt(footprint, ray, p).value_or(0.0)) : density.jet(p);
      SurfaceSample s = sampleSurface(ray, t, 1, jet, options.curvature, &footprint);
      if (options.tones > 0) s.tone = std::uint8_t(litTone(dot(s.normal.vec(), options.toLight), false, options.tones));
      out[std::size_t(y) * std::size_t(camera.width) + std::size_t(x)] = s;
    }
  return out;
}

// An analytic density sampled into an extended, non-cyclic float volume over the box [lo, hi]
// (voxel-centred: sample (i, j, k) at lo + (i + 1/2) (hi - lo) / n).
inline std::shared_ptr<Volume> sampledVolume(const AnalyticDensity& density, const Vec3& lo, const Vec3& hi, int n) {
  Df3Format format;
  format.kind = Df3Kind::Extended;
  format.type = SampleType::Float32;
  format.cyclic = false;
  auto v = std::make_shared<Volume>(n, n, n, format);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 p{lo.x + (i + 0.5) * (hi.x - lo.x) / n, lo.y + (j + 0.5) * (hi.y - lo.y) / n,
                     lo.z + (k + 0.5) * (hi.z - lo.z) / n};
        v->setDensity(i, j, k, density(p));
      }
  return v;
}

// As the POV-Ray binding traces a density file placed over the box [lo, hi]: rays mapped into
// the file's unit cube q = M p + b for the exact search, derivatives of the interpolant pulled
// back through the same map.
inline std::vector<SurfaceSample> traceVolumeSurfaces(const PinholeCamera& camera, std::shared_ptr<const Volume> volume,
                                                      Interpolation mode, const Vec3& lo, const Vec3& hi,
                                                      const TraceOptions& options) {
  const VolumeCrossingFinder finder(volume, mode);
  const VolumeJet cubeJet(volume, mode);
  Matrix3 m;
  m.m[0][0] = 1.0 / (hi.x - lo.x), m.m[1][1] = 1.0 / (hi.y - lo.y), m.m[2][2] = 1.0 / (hi.z - lo.z);
  const Vec3 b{-lo.x * m.m[0][0], -lo.y * m.m[1][1], -lo.z * m.m[2][2]};
  const AffineJet jet(cubeJet, m, b);
  std::vector<SurfaceSample> out(std::size_t(camera.width) * std::size_t(camera.height));
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const Ray ray = camera.ray(x, y);
      const Ray cube{m * ray.origin + b, m * ray.direction};
      const CrossingResult found = finder.find(cube, 0.0, options.far, &options.threshold, 1);
      if (found.level < 1) continue;
      const double t = found.firstCrossing[0];
      const PixelFootprint footprint = camera.footprint(x, y);
      const Vec3 p = ray.at(t);
      const double step = pixelSizeAt(footprint, ray, p).value_or(0.0);
      out[std::size_t(y) * std::size_t(camera.width) + std::size_t(x)] =
          sampleSurface(ray, t, 1, jet(p, 0.5 * step), options.curvature, &footprint);
    }
  return out;
}

// The distance from image point p to the nearest of `points`.
inline double nearest(const StrokePoint& p, const std::vector<StrokePoint>& points) {
  double best = 1e300;
  for (const StrokePoint& q : points) best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
  return best;
}

// The distance from image point p to the nearest segment.
inline double distanceToSegments(const StrokePoint& p, const std::vector<InkSegment>& segments) {
  double best = 1e300;
  for (const InkSegment& g : segments) {
    const double ax = g.to.x - g.from.x, ay = g.to.y - g.from.y, l2 = ax * ax + ay * ay;
    const double t = l2 > 0 ? std::clamp(((p.x - g.from.x) * ax + (p.y - g.from.y) * ay) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.x - g.from.x - t * ax, p.y - g.from.y - t * ay));
  }
  return best;
}

// A one-level cartoon (white at density 0.5), the style the frame-pass tests add lines to.
inline MediaStyle oneLevelCartoon() {
  MediaStyle m;
  m.threshold = ThresholdStyle{};
  ThresholdEntry e;
  e.threshold = 0.5;
  e.colour = Rgbft{1, 1, 1, 0, 0};
  m.threshold->entries.push_back(e);
  return m;
}

}  // namespace npr::test
