#include "stroke_raster.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace npr::detail {
namespace {

// Reach of a stroke's coverage from its centre line.
double coverageRadius(double width) { return width >= 1.0 ? 0.5 * width + 0.5 : 1.0; }

// Pixels whose centres (i + 0.5) lie in [lo, hi], clamped to 0..n-1; empty when first > last.
void pixelSpan(double lo, double hi, int n, int& first, int& last) {
  const double f = std::ceil(lo - 0.5);
  const double l = std::floor(hi - 0.5);
  first = int(std::clamp(f, 0.0, double(n)));
  last = int(std::clamp(l, -1.0, double(n - 1)));
}

glm::dvec2 bezier(const glm::dvec2& p0, const glm::dvec2& c, const glm::dvec2& p1, double t) {
  const double s = 1.0 - t;
  return s * s * p0 + 2.0 * s * t * c + t * t * p1;
}

}  // namespace

double strokeCoverage(double distance, double width) {
  if (width >= 1.0) return std::clamp(0.5 * width + 0.5 - distance, 0.0, 1.0);
  return width * std::clamp(1.0 - distance, 0.0, 1.0);
}

LevelCoverage::LevelCoverage(int width, int height)
    : width_(width), height_(height), coverage_(std::size_t(width) * std::size_t(height), 0.0f) {}

void LevelCoverage::add(const Stroke& stroke) {
  const glm::dvec2 p0(stroke.start.x, stroke.start.y);
  const glm::dvec2 c(stroke.control.x, stroke.control.y);
  const glm::dvec2 p1(stroke.end.x, stroke.end.y);
  // The control polygon bounds the curve's length; pieces of at most ~1.5 px keep the chord
  // error of the flattening far below a pixel for the bends strokes have.
  const double controlLength = glm::length(c - p0) + glm::length(p1 - c);
  const int pieces = int(std::clamp(std::ceil(controlLength / 1.5), 1.0, 1024.0));
  glm::dvec2 a = p0;
  for (int i = 1; i <= pieces; ++i) {
    const glm::dvec2 b = bezier(p0, c, p1, double(i) / pieces);
    addSegment(a.x, a.y, b.x, b.y, stroke.width);
    a = b;
  }
}

void LevelCoverage::addSegment(double ax, double ay, double bx, double by, double width) {
  const double r = coverageRadius(width);
  int x0, x1, y0, y1;
  pixelSpan(std::min(ax, bx) - r, std::max(ax, bx) + r, width_, x0, x1);
  pixelSpan(std::min(ay, by) - r, std::max(ay, by) + r, height_, y0, y1);
  const glm::dvec2 a(ax, ay);
  const glm::dvec2 ab = glm::dvec2(bx, by) - a;
  const double abLength2 = glm::dot(ab, ab);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const glm::dvec2 ap = glm::dvec2(x + 0.5, y + 0.5) - a;
      const double t = abLength2 > 0.0 ? std::clamp(glm::dot(ap, ab) / abLength2, 0.0, 1.0) : 0.0;
      const float cov = float(strokeCoverage(glm::length(ap - t * ab), width));
      const std::size_t i = std::size_t(y) * std::size_t(width_) + std::size_t(x);
      if (cov <= coverage_[i]) continue;
      if (coverage_[i] == 0.0f) touched_.push_back(i);
      coverage_[i] = cov;
    }
  }
}

void LevelCoverage::compositeInto(const RgbaImageView& image, const StrokeColour& colour) {
  const float opaque = 1.0f - colour.filter - colour.transmit;
  const float rgb[3] = {colour.red, colour.green, colour.blue};
  for (std::size_t i : touched_) {
    const float c = coverage_[i];
    coverage_[i] = 0.0f;
    float* px = image.pixels + 4 * i;
    // Premultiplied: the background shows through by 1 - c + c * (filter * rgb + transmit)
    // per channel and the stroke adds c * (1 - filter - transmit) * rgb (POV-Ray's rule).
    const float alpha = px[3];
    const float strokeOpacity = c * opaque;
    const float newAlpha = strokeOpacity + alpha * (1.0f - strokeOpacity);
    for (int ch = 0; ch < 3; ++ch) {
      const float through = 1.0f - c + c * (colour.filter * rgb[ch] + colour.transmit);
      const float premultiplied = px[ch] * alpha * through + strokeOpacity * rgb[ch];
      px[ch] = newAlpha > 0.0f ? premultiplied / newAlpha : 0.0f;
    }
    px[3] = newAlpha;
  }
  touched_.clear();
}

}  // namespace npr::detail
