// outwardNormal and the central-difference gradient of any density (see density_gradient.h).
#include <cmath>

#include "npr/density_gradient.h"

namespace npr {

Vec3 outwardNormal(const Vec3& g) {
  const double length = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
  if (!(length > 0.0) || !std::isfinite(length)) return Vec3{};
  return (-1.0 / length) * g;
}

Vec3 CentralDifferenceGradient::operator()(const Vec3& p) const {
  const double h = h_;
  auto along = [&](const Vec3& e) { return (f_(p + h * e) - f_(p - h * e)) / (2.0 * h); };
  return Vec3{along(Vec3{1, 0, 0}), along(Vec3{0, 1, 0}), along(Vec3{0, 0, 1})};
}

}  // namespace npr
