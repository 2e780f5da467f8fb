#include "stroke_raster.h"

#include <algorithm>
#include <cmath>

#include "npr/smoke_colour.h"
#include "stroke_grain.h"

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

double grain(BrushKind kind, double x, double y, std::uint64_t seed) {
  switch (kind) {
    case BrushKind::Pencil: return pencilGrain(x, y, seed);
    case BrushKind::Chalk: return chalkGrain(x, y, seed);
    default: return 1.0;
  }
}

}  // namespace

double strokeCoverage(double distance, double width) {
  if (width >= 1.0) return std::clamp(0.5 * width + 0.5 - distance, 0.0, 1.0);
  return width * std::clamp(1.0 - distance, 0.0, 1.0);
}

LevelCoverage::LevelCoverage(int width, int height) : LevelCoverage(width, height, 0, height) {}

LevelCoverage::LevelCoverage(int width, int height, int firstRow, int rows)
    : width_(width),
      height_(height),
      firstRow_(firstRow),
      rows_(rows),
      coverage_(std::size_t(width) * std::size_t(std::max(rows, 0)), 0.0f) {}

void LevelCoverage::rowSpan(double lo, double hi, int& first, int& last) const {
  pixelSpan(lo, hi, height_, first, last);  // as in the whole frame, then cut to the window
  first = std::max(first, firstRow_);
  last = std::min(last, firstRow_ + rows_ - 1);
}

void LevelCoverage::add(const Stroke& stroke, const StrokeLevelStyle& look, double inkRadius, std::uint64_t seed) {
  const std::vector<PathVertex> path = strokePath(stroke, look, inkRadius);
  if (look.brush.kind == BrushKind::Image && look.brush.image) {
    addDabs(path, stroke.width, look.brush);
    return;
  }
  for (std::size_t i = 1; i < path.size(); ++i) addSegment(path[i - 1], path[i], look.brush.kind, seed);
}

void LevelCoverage::raise(int x, int y, float cov) {
  const std::size_t i = std::size_t(y - firstRow_) * std::size_t(width_) + std::size_t(x);
  if (cov <= coverage_[i]) return;
  if (coverage_[i] == 0.0f) touched_.push_back(i);
  coverage_[i] = cov;
}

void LevelCoverage::addSegment(const PathVertex& a, const PathVertex& b, BrushKind kind, std::uint64_t seed) {
  const double r = coverageRadius(std::max(a.width, b.width));
  int x0, x1, y0, y1;
  pixelSpan(std::min(a.x, b.x) - r, std::max(a.x, b.x) + r, width_, x0, x1);
  rowSpan(std::min(a.y, b.y) - r, std::max(a.y, b.y) + r, y0, y1);
  const double abx = b.x - a.x, aby = b.y - a.y;
  const double abLength2 = abx * abx + aby * aby;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double apx = x + 0.5 - a.x, apy = y + 0.5 - a.y;
      const double t = abLength2 > 0.0 ? std::clamp((apx * abx + apy * aby) / abLength2, 0.0, 1.0) : 0.0;
      const double width = a.width + t * (b.width - a.width);
      const double dx = apx - t * abx, dy = apy - t * aby;
      double cov = strokeCoverage(std::sqrt(dx * dx + dy * dy), width);
      if (cov <= 0.0) continue;
      cov *= grain(kind, x + 0.5, y + 0.5, seed);
      raise(x, y, float(cov));
    }
  }
}

// Dabs every brush.spacing * nominalWidth pixels of arc length from the start, each centred on
// the centre line, its x axis along the line's direction there, its height the local width.
void LevelCoverage::addDabs(const std::vector<PathVertex>& path, double nominalWidth, const StrokeBrush& brush) {
  const double step = std::max(brush.spacing * nominalWidth, 0.25);
  const double length = path.back().along;
  std::size_t i = 1;
  for (double s = 0.0; s <= length + 1e-9; s += step) {
    while (i + 1 < path.size() && path[i].along < s) ++i;
    const PathVertex& a = path[i - 1];
    const PathVertex& b = path[i];
    const double piece = b.along - a.along;
    const double f = piece > 0.0 ? std::clamp((s - a.along) / piece, 0.0, 1.0) : 0.0;
    const double dx = b.x - a.x, dy = b.y - a.y, d = std::hypot(dx, dy);
    if (d == 0.0) continue;
    addDab(a.x + f * dx, a.y + f * dy, dx / d, dy / d, a.width + f * (b.width - a.width), *brush.image);
  }
}

void LevelCoverage::addDab(double cx, double cy, double tx, double ty, double width, const BrushImage& image) {
  // A dab thinner than a pixel is drawn one pixel high with its coverage scaled by its width,
  // as strokeCoverage does for thin lines.
  const double drawn = std::max(width, 1.0);
  const double weight = std::min(width, 1.0);
  if (weight <= 0.0) return;
  const double texel = drawn / image.height();  // pixels per texel
  const double hx = 0.5 * image.width() * texel, hy = 0.5 * drawn;
  const double ex = std::abs(tx) * hx + std::abs(ty) * hy, ey = std::abs(ty) * hx + std::abs(tx) * hy;
  int x0, x1, y0, y1;
  pixelSpan(cx - ex, cx + ex, width_, x0, x1);
  rowSpan(cy - ey, cy + ey, y0, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5 - cx, py = y + 0.5 - cy;
      const double along = px * tx + py * ty, across = -px * ty + py * tx;
      const double u = along / texel + 0.5 * image.width(), v = across / texel + 0.5 * image.height();
      const double cov = weight * image.sample(u, v, 1.0 / texel);
      if (cov > 0.0) raise(x, y, float(cov));
    }
}

void blendPixel(float* px, float c, const StrokeColour& colour) {
  const float opaque = 1.0f - colour.filter - colour.transmit;
  const float rgb[3] = {colour.red, colour.green, colour.blue};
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

void LevelCoverage::blendInto(const RgbaImageView& image, const StrokeColour& level, bool fromBackground,
                              const BackgroundView& background) const {
  for (std::size_t i : touched_) {
    float* px = image.pixels + 4 * i;
    StrokeColour colour = level;
    if (fromBackground) {
      const float own[5] = {px[0], px[1], px[2], 0.0f, 1.0f - px[3]};
      colour = layerOver(level, background.rgbft != nullptr ? background.rgbft + 5 * i : own);
    }
    blendPixel(px, coverage_[i], colour);
  }
}

void LevelCoverage::compositeInto(const RgbaImageView& image, const StrokeColour& level, bool fromBackground,
                                  const BackgroundView& background) {
  blendInto(image, level, fromBackground, background);
  for (std::size_t i : touched_) coverage_[i] = 0.0f;
  touched_.clear();
}

}  // namespace npr::detail
