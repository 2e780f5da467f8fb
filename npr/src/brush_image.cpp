#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "npr/stroke_brush.h"

namespace npr {

BrushImage::BrushImage(int width, int height, std::vector<float> coverage) {
  if (width < 1 || height < 1 || coverage.size() != std::size_t(width) * std::size_t(height))
    throw std::invalid_argument("brush image of " + std::to_string(width) + " x " + std::to_string(height) +
                                " with " + std::to_string(coverage.size()) + " values");
  for (float& c : coverage) {
    if (!std::isfinite(c)) throw std::invalid_argument("brush image has a value that is not a finite number");
    c = std::clamp(c, 0.0f, 1.0f);
  }
  levels_.push_back({width, height, std::move(coverage)});
  // Each level averages the 2 x 2 texels of the one before that it covers (1 x 2 or 2 x 1 at
  // an odd edge), so every level keeps the image's mean coverage.
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& f = levels_.back();
    Level c{(f.width + 1) / 2, (f.height + 1) / 2, {}};
    c.values.resize(std::size_t(c.width) * std::size_t(c.height));
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        float sum = 0.0f;
        int n = 0;
        for (int j = 2 * y; j < std::min(2 * y + 2, f.height); ++j)
          for (int i = 2 * x; i < std::min(2 * x + 2, f.width); ++i, ++n)
            sum += f.values[std::size_t(j) * std::size_t(f.width) + std::size_t(i)];
        c.values[std::size_t(y) * std::size_t(c.width) + std::size_t(x)] = sum / float(n);
      }
    levels_.push_back(std::move(c));
  }
}

float BrushImage::bilinear(const Level& level, double u, double v) const {
  // Texel centres sit at i + 0.5; outside the image the coverage is 0.
  const double x = u - 0.5, y = v - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const int i = int(fx), j = int(fy);
  const double tx = x - fx, ty = y - fy;
  auto texel = [&](int a, int b) -> double {
    if (a < 0 || b < 0 || a >= level.width || b >= level.height) return 0.0;
    return level.values[std::size_t(b) * std::size_t(level.width) + std::size_t(a)];
  };
  const double top = texel(i, j) + tx * (texel(i + 1, j) - texel(i, j));
  const double bottom = texel(i, j + 1) + tx * (texel(i + 1, j + 1) - texel(i, j + 1));
  return float(top + ty * (bottom - top));
}

float BrushImage::sample(double u, double v, double texelsPerSample) const {
  if (u < 0.0 || v < 0.0 || u > width() || v > height()) return 0.0f;
  const double lod = std::clamp(std::log2(std::max(texelsPerSample, 1.0)), 0.0, double(levels_.size() - 1));
  const int k = std::min(int(lod), int(levels_.size()) - 1);
  // Each level spans the whole image: (u, v) scale by the level's own size (odd sizes round up).
  auto at = [&](int level) {
    const Level& l = levels_[std::size_t(level)];
    return bilinear(l, u * l.width / width(), v * l.height / height());
  };
  const float a = at(k);
  if (k + 1 >= int(levels_.size())) return a;
  const float b = at(k + 1);
  const float w = float(lod - k);
  return a + w * (b - a);
}

const char* brushKindName(BrushKind kind) {
  switch (kind) {
    case BrushKind::Plain: return "plain";
    case BrushKind::Pencil: return "pencil";
    case BrushKind::Ink: return "ink";
    case BrushKind::Chalk: return "chalk";
    case BrushKind::Image: return "image";
  }
  return "?";
}

}  // namespace npr
