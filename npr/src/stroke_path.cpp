#include "stroke_path.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace npr::detail {
namespace {

glm::dvec2 vec(const StrokePoint& p) { return {p.x, p.y}; }

glm::dvec2 bezier(const glm::dvec2& p0, const glm::dvec2& c, const glm::dvec2& p1, double t) {
  const double s = 1.0 - t;
  return s * s * p0 + 2.0 * s * t * c + t * t * p1;
}

}  // namespace

double taperFactor(double s, double taper) {
  if (taper <= 0.0) return 1.0;
  const double ramp = 0.5 * taper;
  return std::clamp(std::min(s, 1.0 - s) / ramp, 0.0, 1.0);
}

double inkWidthFactor(double curvature, double radius) {
  return std::clamp(std::cbrt(std::max(0.0, curvature) * radius), 0.5, 1.5);
}

double bezierCurvature(const Stroke& stroke, double t) {
  const glm::dvec2 p0 = vec(stroke.start), c = vec(stroke.control), p1 = vec(stroke.end);
  const glm::dvec2 d1 = 2.0 * ((1.0 - t) * (c - p0) + t * (p1 - c));
  const glm::dvec2 d2 = 2.0 * (p0 - 2.0 * c + p1);
  const double speed = glm::length(d1);
  if (speed == 0.0) return 0.0;
  return std::abs(d1.x * d2.y - d1.y * d2.x) / (speed * speed * speed);
}

std::vector<PathVertex> strokePath(const Stroke& stroke, const StrokeLevelStyle& look, double inkRadius) {
  const glm::dvec2 p0 = vec(stroke.start), c = vec(stroke.control), p1 = vec(stroke.end);
  const double controlLength = glm::length(c - p0) + glm::length(p1 - c);
  const int pieces = int(std::clamp(std::ceil(controlLength / 1.5), 1.0, 1024.0));
  std::vector<PathVertex> path(std::size_t(pieces) + 1);
  glm::dvec2 previous = p0;
  for (int i = 0; i <= pieces; ++i) {
    const double t = double(i) / pieces;
    const glm::dvec2 p = i == 0 ? p0 : bezier(p0, c, p1, t);
    PathVertex& v = path[std::size_t(i)];
    v.x = p.x;
    v.y = p.y;
    v.along = i == 0 ? 0.0 : path[std::size_t(i - 1)].along + glm::length(p - previous);
    v.width = stroke.width;
    if (look.brush.kind == BrushKind::Ink) v.width *= inkWidthFactor(bezierCurvature(stroke, t), inkRadius);
    previous = p;
  }
  const double length = path.back().along;
  if (look.taper > 0.0)
    for (PathVertex& v : path) v.width *= taperFactor(length > 0.0 ? v.along / length : 0.5, look.taper);
  return path;
}

}  // namespace npr::detail
