#include "npr/pixel_footprint.h"

#include <cmath>

namespace npr {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// From p to the nearest point of the ray's line (any non-zero direction: no square root, as
// this runs for every ray of a smooth-edged media).
Vec3 toLine(const Ray& ray, const Vec3& p) {
  const Vec3 q = ray.origin + (dot(p - ray.origin, ray.direction) / dot(ray.direction, ray.direction)) * ray.direction;
  return q - p;
}

bool usable(const Vec3& d) {
  const double l2 = dot(d, d);
  return l2 > 0 && std::isfinite(l2);
}

// `ray` runs along the footprint's camera ray: the same direction (the angle between them,
// sin = |a x b| / (|a| |b|), within 1e-9), and its origin on the camera ray's line (within 1e-9
// of 1 + its distance to the camera ray's origin).
bool alongCameraRay(const PixelFootprint& f, const Ray& ray) {
  const Vec3& a = ray.direction;
  const Vec3& b = f.centre.direction;
  if (!usable(a) || !usable(b) || !usable(f.right.direction) || !usable(f.below.direction)) return false;
  const Vec3 axb = cross(a, b);
  if (!(dot(a, b) > 0) || dot(axb, axb) > 1e-18 * dot(a, a) * dot(b, b)) return false;
  const Vec3 off = toLine(f.centre, ray.origin), fromOrigin = ray.origin - f.centre.origin;
  const double scale = 1.0 + std::sqrt(dot(fromOrigin, fromOrigin));
  return dot(off, off) <= 1e-18 * scale * scale;
}

std::optional<PixelOffsets> offsetsOf(const PixelFootprint& f, const Vec3& p) {
  PixelOffsets o;
  o.right = toLine(f.right, p);
  o.below = toLine(f.below, p);
  if (!(dot(o.right, o.right) > 0) || !(dot(o.below, o.below) > 0)) return std::nullopt;
  return o;
}

}  // namespace

std::optional<PixelOffsets> offsetsAt(const PixelFootprint& f, const Ray& ray, const Vec3& p) {
  if (!alongCameraRay(f, ray)) return std::nullopt;
  return offsetsOf(f, p);
}

std::optional<std::array<PixelOffsets, 2>> offsetsAtEnds(const PixelFootprint& f, const Ray& ray, double t0, double t1) {
  if (!alongCameraRay(f, ray)) return std::nullopt;
  const std::optional<PixelOffsets> o0 = offsetsOf(f, ray.at(t0)), o1 = offsetsOf(f, ray.at(t1));
  if (!o0 || !o1) return std::nullopt;
  return std::array<PixelOffsets, 2>{*o0, *o1};
}

}  // namespace npr
