#include "npr/pixel_footprint.h"

#include <cmath>

namespace npr {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(const Vec3& a) { return std::sqrt(dot(a, a)); }

std::optional<Vec3> unit(const Vec3& a) {
  const double l = length(a);
  if (!(l > 0) || !std::isfinite(l)) return std::nullopt;
  return (1.0 / l) * a;
}

// From p to the nearest point of the ray's line.
Vec3 toLine(const Ray& ray, const Vec3& u, const Vec3& p) {
  const Vec3 q = ray.origin + dot(p - ray.origin, u) * u;
  return q - p;
}

}  // namespace

std::optional<PixelOffsets> offsetsAt(const PixelFootprint& f, const Ray& ray, const Vec3& p) {
  const auto uc = unit(f.centre.direction), ur = unit(f.right.direction), ub = unit(f.below.direction);
  const auto u = unit(ray.direction);
  if (!uc || !ur || !ub || !u) return std::nullopt;
  // The same direction, and the ray's origin on the camera ray's line (to rounding).
  const double scale = 1.0 + length(ray.origin - f.centre.origin);
  if (length(*u - *uc) > 1e-9 || length(toLine(f.centre, *uc, ray.origin)) > 1e-9 * scale) return std::nullopt;
  PixelOffsets o;
  o.right = toLine(f.right, *ur, p);
  o.below = toLine(f.below, *ub, p);
  if (!(length(o.right) > 0) || !(length(o.below) > 0)) return std::nullopt;
  return o;
}

}  // namespace npr
